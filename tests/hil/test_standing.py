"""Passive mode (PD hold by the bench): ANYmal stands 5 s on flat ground, the V planks, the
blocks, in the sewer tube and on the stones: it does not fall, the base settles by no more
than it measured (with margin), every sole keeps its contact and none slides (the bench's
slip detector, hil_sim/bench/src/slip.hpp: no slip, creep below the friction limit bounded),
and the soles lie flat on the surface except where the terrain is beyond the ankle's range."""
import json
import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
LEGS = ("LF", "RF", "LH", "RH")
# Measured over 2..5 s (impratio 1000): creep 0.07-0.37 mm per foot; bounded at 1 mm. On the
# stones (paper Fig. 5d: every sole on a stone's curved flank) up to 1.35 mm (RH): 2 mm there.
CREEP_BOUND_M = 0.001
CREEP_BOUND_STONES_M = 0.002
# scenario: (largest base tilt [deg], lowest base height change [m], soles not flat) with
# margin over what was measured (tilt 0.06 / 15.2 / 14.1 / 14.3 / 0.04 / 0.63 deg; height
# -0.013 / -0.074 / -0.069 / -0.025 / -0.002 / -0.010 m). The V and the blocks tilt the base
# by design (it is fitted to the terrain under the feet). Not flat: the tube's staves sit
# ~25 deg in roll under the feet against the ankle's 15 deg roll stop. On the stones every
# foot stands on a stone (12-20 deg flanks under the feet, seed 1): the base tilts 8.2 deg and
# sinks 6.7 cm as the PD-held legs settle, RF and RH rest on their soles' edges.
EXPECT = {
    "flat": (1.0, -0.03, []),
    "v_planks_pitch": (17.0, -0.10, []),
    "v_planks_roll": (16.0, -0.10, []),
    "blocks": (16.0, -0.05, []),
    "sewer_tube": (1.0, -0.02, ["LF", "RF", "LH", "RH"]),
    "stones": (9.0, -0.08, ["RF", "RH"]),
}


@pytest.mark.slow
@pytest.mark.parametrize("scenario", list(EXPECT))
def test_pd_hold_stands_five_seconds(run_bench, scenario):
    proc, out = run_bench(ROOT / "hil_sim" / "scenarios" / f"{scenario}.yaml", scenario)
    assert proc.returncode == 0, proc.stderr
    summary = json.loads((out / "summary.json").read_text())
    assert summary["sim_time_s"] == pytest.approx(5.0)
    assert summary["physics_step_s"] == pytest.approx(0.0005)
    max_tilt_deg, min_dz_m, not_flat = EXPECT[scenario]
    assert not summary["fell"]
    assert summary["max_tilt_deg"] < max_tilt_deg, summary["max_tilt_deg"]
    assert summary["min_base_height_change_m"] > min_dz_m, summary["min_base_height_change_m"]
    feet = summary["feet_at_end"]
    assert all(feet[leg]["in_contact"] for leg in LEGS)
    assert summary["verdict"]["slipped_feet"] == [], summary["verdict"]
    for leg in LEGS:
        bound = CREEP_BOUND_STONES_M if scenario == "stones" else CREEP_BOUND_M
        assert feet[leg]["creep_m"] < bound, (leg, feet[leg])
    assert summary["verdict"]["not_flat_feet"] == not_flat, summary["verdict"]
