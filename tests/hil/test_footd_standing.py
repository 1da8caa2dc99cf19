"""Closed loop: footd (host/) stands ANYmal on the V planks of the default scenario, the
bench running the real firmware on four emulated feet, in lockstep, for 10 s."""
import json
import math
import pathlib
import subprocess

import pytest

from walk_support import start_bench

ROOT = pathlib.Path(__file__).resolve().parents[2]
# Sliding below the friction limit (summary feet_at_end.<leg>.creep_m, hil_sim/bench/src/slip.hpp):
# measured < 0.5 mm per foot over 2..10 s where no foot slips; bounded at 1 mm.
CREEP_BOUND_M = 0.001


def run_closed_loop(hil_sim, native_build, feet_images, tmp_path, scenario, mode):
    out = tmp_path / "out"
    bench = start_bench(hil_sim, scenario, out, feet_images)
    config = tmp_path / "footd.yaml"
    config.write_text(f"links: {{bench_dir: {out}}}\ncontroller: {{mode: {mode}}}\n")
    footd = subprocess.run([str(native_build / "host" / "footd"), "--config", str(config)],
                           capture_output=True, text=True, timeout=600)
    bench.wait(timeout=120)
    return footd, bench, json.loads((out / "summary.json").read_text())


@pytest.mark.slow
@pytest.mark.parametrize("mode", ["terrain_aware", "standard"])
def test_controller_stands_ten_seconds_on_the_v_planks(
        hil_sim, native_build, feet_images, tmp_path, mode):
    scenario = ROOT / "hil_sim" / "scenarios" / "v_planks_host.yaml"
    footd, bench, summary = run_closed_loop(hil_sim, native_build, feet_images, tmp_path,
                                            scenario, mode)
    assert footd.returncode == 0, footd.stderr
    assert "the bench ended the run (complete) after 4000 ticks" in footd.stderr
    assert '"failed_solves": 0' in footd.stderr.splitlines()[-1]
    assert summary["sim_time_s"] == pytest.approx(10.0)
    assert summary["emulated_feet"] == 4
    assert not summary["fell"], summary
    assert bench.returncode == 0
    feet = summary["feet_at_end"]
    assert all(feet[leg]["in_contact"] for leg in ("LF", "RF", "LH", "RH"))
    # No foot slipping (README): terrain-aware, none; the standard controller's nearly
    # vertical forces on the 30 deg plank (F_par/F_perp ~tan 30 = 0.58 against 0.8) exceed
    # the pyramidal cone's mu / sqrt(2) = 0.57 where they point along the contact frame's
    # diagonal (hil_sim/README.md, "Contact model"): its front feet may slide, only at that
    # limit; its hind feet (19 deg) do not. They slide in stick-slip events (every ~0.4 s the
    # sole unloads for one tick and slips ~2 mm): 12 mm over 2..10 s on footd's own estimate
    # (below the 2 cm slip onset), 21 mm on the bench's base state (an onset), measured; so
    # their creep is not bounded here, their onset ratio is where they reach one.
    friction = summary["slip"]["friction"]
    for leg in ("LF", "RF", "LH", "RH"):
        f = feet[leg]
        if mode == "standard" and leg in ("LF", "RF"):
            if f["slip_onset_s"] >= 0:
                assert f["ratio_at_slip"] >= 0.95 * friction / math.sqrt(2), (leg, f)
            continue
        assert f["slip_onset_s"] < 0 and f["creep_m"] < CREEP_BOUND_M, (mode, leg, f)
    # Each foot carries a share of the weight (no foot unloaded, none carrying it alone).
    weight = summary["robot_mass_kg"] * 9.81
    for leg in ("LF", "RF", "LH", "RH"):
        assert 0.1 * weight < feet[leg]["normal_force_n"] < 0.5 * weight, (leg, feet[leg])
