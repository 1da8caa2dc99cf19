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
fell within 0.7-2.4 s of trotting, measured)."""
import pytest

import walk_support as ws

TUBE_START_X_M = -1.1  # the tube spans x in [-1.5, 1.5]
TUBE_PROFILE = [(3.0, 0.0, 0.0, 0.0, 0.0), (4.0, 1.0, 0.2, 0.0, 0.0), (15.0, 0.0, 0.0, 0.0, 0.0, False)]


# Known failure (issue 12 open), recorded so a change that fixes it is noticed (strict).
V_PLANKS_STANDARD_FALLS = pytest.mark.xfail(strict=True, reason=(
    "standard controller rolls over (30 deg) at 4.38 s, 1.4 s into trotting (9.48 s before the "
    "drive-aware swing apex and the stance legs' exemption from the joint-limit rows), also on the "
    "bench's base state and with ideal joint velocities; standing, its front feet already slip at "
    "the cone limit on the 30 deg plank (test_footd_standing)"))


@pytest.mark.slow
@pytest.mark.parametrize("mode", ["terrain_aware", "standard"])
def test_trots_end_to_end_through_the_sewer_tube(hil_sim, native_build, feet_images, tmp_path, mode):
    scenario = ws.scenario_text(
        "tube_trot", 17.0, "{type: sewer_tube, tube_diameter_m: 1.0, tube_length_m: 3.0, friction: 0.7}",
        start=f"{{base_xy_m: [{TUBE_START_X_M}, 0.0], "
              "posture: {bend_rad: 0.6, haa_left_rad: -0.15, haa_right_rad: -0.15}}")
    footd, _, summary, rows = ws.run_walk(hil_sim, native_build, feet_images, tmp_path, scenario, mode,
                                          TUBE_PROFILE)
    assert footd.returncode == 0, footd.stderr[-3000:]
    assert ws.fall_reason(rows, after_s=0.5) is None, ws.fall_reason(rows, after_s=0.5)
    assert not summary["fell"], summary
    health = ws.health(footd.stderr)
    assert health["failed_solves"] == 0, health
    assert health["walk"]["gait"] == "stand", health
    travelled = rows[-1][1] - rows[0][1]
    assert travelled > 2.0, f"the base travelled {travelled:.2f} m along the tube"


V_PLANKS_START = "{posture: {bend_rad: 0.6, shank_tilt_front_rad: 0.0, shank_tilt_hind_rad: 0.5}}"
V_PLANKS_PROFILE = [(3.0, 0.0, 0.0, 0.0, 0.0), (3.5, 1.0, 0.0, 0.02, 0.0)]


@pytest.mark.slow
@pytest.mark.parametrize("mode", ["terrain_aware", pytest.param("standard", marks=V_PLANKS_STANDARD_FALLS)])
def test_trots_along_the_v_planks_groove(hil_sim, native_build, feet_images, tmp_path, mode):
    scenario = ws.scenario_text("v_planks_trot", 14.0,
                                "{type: v_planks, direction: pitch, slopes_deg: [30, 19], friction: 0.8}",
                                start=V_PLANKS_START)
    footd, _, summary, rows = ws.run_walk(hil_sim, native_build, feet_images, tmp_path, scenario, mode,
                                          V_PLANKS_PROFILE, extra_footd="  attitude: {max_tilt_rad: 0.0}\n")
    assert footd.returncode == 0, footd.stderr[-3000:]
    assert ws.fall_reason(rows, after_s=0.5) is None, ws.fall_reason(rows, after_s=0.5)
    assert not summary["fell"], summary
    health = ws.health(footd.stderr)
    assert health["failed_solves"] == 0, health
    assert health["walk"]["gait"] == "trot" and health["walk"]["steps"] > 50, health
    moved = rows[-1][2] - ws.at(rows, 3.0)[2]
    assert moved > 0.1, f"the base moved {moved:.2f} m along the groove"
