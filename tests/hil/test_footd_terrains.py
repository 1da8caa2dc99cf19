"""Closed loop on the bench's terrains: footd trots ANYmal with both controllers, the bench
running the real firmware on four emulated feet. No fall (base height, roll / pitch, from the
bench's truth), no failed solve.

Sewer tube (paper Fig. 5c; 1 m inner diameter, 3 m long): from 0.4 m inside one end, trot at
0.2 m/s for 11 s along the tube to 0.45 m before the other end, then stand (stepping out of
the tube's end is not part of it). The curved floor: body height and attitude follow the
terrain plane through the last footholds.

V planks (paper Fig. 9 / 13; pitch arrangement: front feet on the 30 deg plank, hind feet on
the 19 deg one): trot 11 s along the groove (+y) at 0.02 m/s (the bench's planks are 1.2 m
long), the body kept level (`locomotion.attitude.max_tilt_rad: 0`: with the default 0.35 rad
the reference pitches to the plane through the front and hind footholds and both controllers
fell within 0.7-2.4 s of trotting, measured).

Blocks (15 cm, 0.3 m square, under the left feet at the start): trot in place, then 6 s
forward at 0.15 m/s, so that the left front foot steps down off its block and the left hind
foot walks onto the front block's ground (a blind trot: the terrain under a swing foot is the
last stance footholds' plane; a late touch-down extends the leg until contact).

Stones (paper Fig. 5d): 10 s of trotting forward at 0.15 m/s over the field."""
import csv

import pytest

from sf_paper.walking import WALKS

import walk_support as ws

TUBE_START_X_M = -1.1  # the tube spans x in [-1.5, 1.5]
TUBE_PROFILE = [(3.0, 0.0, 0.0, 0.0, 0.0), (4.0, 1.0, 0.2, 0.0, 0.0), (15.0, 0.0, 0.0, 0.0, 0.0, False)]


# Seed 1 here, every walk to its end (`make walk-sweep` runs these scenarios and the paper's
# walks on other seeds, where some still fall: issue 12 open). A fall: base below 0.35 m,
# tilted over 30 deg, or sunk 0.2 m below its start (the bench's own fall). Over seeds 1-6, 4
# walks x 2 controllers, 43 of 48 walk; held-out seeds 7-9: 21 of 24. Still falling on some
# seeds: the stones (7 of 12 walk on 1-6, 4 of 6 on 7-9, 16 of 40 on 10-29: host/README.md)
# and the standard blocks walk (6 of 6, 2 of 3). What got them here, each measured over the
# same seeds: the CoM 0.42 m above the terrain plane while trotting, not at the standing
# height, 0.46 m (locomotion.height_m: the stones 11 of 18 on 1-9 and 16 of 40 on 10-29,
# against 7 and 7; the other walks 53 of 54 on 1-9); every loaded stance foot's
# contact constraint damped
# (locomotion.reactive.contact_damping_per_s 100; 21 of 48 walked without); the blocks reach 5
# cm into the ground (a sole pressed into a block's face at ground level was squeezed between
# the block's bottom face and the ground with 0.1-1.6 MN, a MuJoCo box-box artefact,
# hil_sim/world/src/terrain.cpp); a late touch-down reaches 0.2 m down at 0.8 m/s (it reached
# 0.12 m at 0.4 m/s: a foot stepping down off a 15 cm block hung 2 cm above the ground while
# the diagonal pair left standing let the body run to 0.33 m/s, and the terrain-aware blocks
# walk fell on 6 of seeds 1-6 and 2 of 7-9; 29 of 48 and 17 of 24 walked; host/README.md).


@pytest.mark.slow
@pytest.mark.parametrize("mode", ["terrain_aware", "standard"])
def test_trots_end_to_end_through_the_sewer_tube(hil_sim, native_build, feet_images, tmp_path, mode):
    scenario = ws.scenario_text(
        "tube_trot", 17.0, "{type: sewer_tube, tube_diameter_m: 1.0, tube_length_m: 3.0, friction: 0.7}",
        start=f"{{base_xy_m: [{TUBE_START_X_M}, 0.0], "
              "posture: {bend_rad: 0.6, haa_left_rad: -0.15, haa_right_rad: -0.15}}")
    footd, _, summary, rows = ws.run_walk(hil_sim, native_build, feet_images, tmp_path, scenario, mode,
                                          TUBE_PROFILE)
    health = ws.assert_walked(footd, summary, rows)
    assert health["walk"]["gait"] == "stand", health
    travelled = rows[-1][1] - rows[0][1]
    assert travelled > 2.0, f"the base travelled {travelled:.2f} m along the tube"
    ws.assert_slip_evidence(tmp_path / "out", after_s=3.0)


V_PLANKS_START = "{posture: {bend_rad: 0.6, shank_tilt_front_rad: 0.0, shank_tilt_hind_rad: 0.5}}"
V_PLANKS_PROFILE = [(3.0, 0.0, 0.0, 0.0, 0.0), (3.5, 1.0, 0.0, 0.02, 0.0)]


@pytest.mark.slow
@pytest.mark.parametrize("mode", ["terrain_aware", "standard"])
def test_trots_along_the_v_planks_groove(hil_sim, native_build, feet_images, tmp_path, mode):
    scenario = ws.scenario_text("v_planks_trot", 14.0,
                                "{type: v_planks, direction: pitch, slopes_deg: [30, 19], friction: 0.8}",
                                start=V_PLANKS_START)
    footd, _, summary, rows = ws.run_walk(hil_sim, native_build, feet_images, tmp_path, scenario, mode,
                                          V_PLANKS_PROFILE, extra_footd="  attitude: {max_tilt_rad: 0.0}\n")
    health = ws.assert_walked(footd, summary, rows)
    assert health["walk"]["gait"] == "trot" and health["walk"]["steps"] > 50, health
    moved = rows[-1][2] - ws.at(rows, 3.0)[2]
    assert moved > 0.1, f"the base moved {moved:.2f} m along the groove"
    ws.assert_slip_evidence(tmp_path / "out", after_s=3.0)


BLOCKS_PROFILE = WALKS["blocks"].profile  # make walk-sweep runs the same walk on other seeds


def sole_z(out, leg, t_s):
    """The true height of a sole at t_s (truth.csv)."""
    with open(out / "truth.csv") as f:
        row = min(csv.DictReader(f), key=lambda r: abs(float(r["t_s"]) - t_s))
    return float(row[f"{leg}_sole_z_m"])


def lowest_sole_z(out, leg, t0_s, t1_s):
    """The lowest true height of a sole over [t0_s, t1_s] (truth.csv): where its stances were,
    whatever the phase at any one instant (the sole's centre is 0.06 m above what it stands on)."""
    with open(out / "truth.csv") as f:
        return min(float(r[f"{leg}_sole_z_m"]) for r in csv.DictReader(f) if t0_s <= float(r["t_s"]) <= t1_s)


@pytest.mark.slow
@pytest.mark.parametrize("mode", ["terrain_aware", "standard"])
def test_trots_across_the_15cm_blocks(hil_sim, native_build, feet_images, tmp_path, mode):
    scenario = ws.scenario_text("blocks_trot", 14.0, "{type: blocks, block_height_m: 0.15}")
    footd, _, summary, rows = ws.run_walk(hil_sim, native_build, feet_images, tmp_path, scenario, mode,
                                          BLOCKS_PROFILE)
    health = ws.assert_walked(footd, summary, rows)
    out = tmp_path / "out"
    assert sole_z(out, "LF", 2.5) > 0.12, "LF did not start on its block"
    # On its block its sole is at 0.21 m, on the ground 0.06 m; it trots in place at the end.
    assert lowest_sole_z(out, "LF", 12.0, 14.0) < 0.1, "LF never stepped down off its block"
    moved = rows[-1][1] - ws.at(rows, 3.0)[1]
    assert moved > 0.5, f"the base moved {moved:.2f} m forward"


STONES_PROFILE = [(3.0, 0.0, 0.0, 0.0, 0.0), (4.0, 1.0, 0.15, 0.0, 0.0), (13.0, 0.0, 0.0, 0.0, 0.0)]


@pytest.mark.slow
@pytest.mark.parametrize("mode", ["terrain_aware", "standard"])
def test_trots_ten_seconds_over_the_stones(hil_sim, native_build, feet_images, tmp_path, mode):
    scenario = ws.scenario_text("stones_trot", 14.0, "{type: stones, stone_area_m: 3.0}",
                                start="{base_xy_m: [-0.7, 0.0]}")
    footd, _, summary, rows = ws.run_walk(hil_sim, native_build, feet_images, tmp_path, scenario, mode,
                                          STONES_PROFILE)
    health = ws.assert_walked(footd, summary, rows)
    assert health["walk"]["steps"] > 40, health
