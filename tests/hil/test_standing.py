"""Passive mode (PD hold by the bench): ANYmal stands 5 s on flat ground and the V planks."""
import json
import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


@pytest.mark.slow
@pytest.mark.parametrize("scenario", ["flat", "v_planks_pitch", "v_planks_roll", "blocks",
                                      "sewer_tube", "stones"])
def test_pd_hold_stands_five_seconds(run_bench, scenario):
    proc, out = run_bench(ROOT / "hil_sim" / "scenarios" / f"{scenario}.yaml", scenario)
    assert proc.returncode == 0, proc.stderr
    summary = json.loads((out / "summary.json").read_text())
    assert summary["sim_time_s"] == pytest.approx(5.0)
    assert not summary["fell"]
    assert summary["physics_step_s"] == pytest.approx(0.0005)
    feet = summary["feet_at_end"]
    assert all(feet[leg]["in_contact"] for leg in ("LF", "RF", "LH", "RH"))
