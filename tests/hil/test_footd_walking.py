"""Closed loop: footd trots ANYmal on flat ground from a scripted velocity profile, the bench
running the real firmware on four emulated feet, in lockstep, with both controllers.

One run per controller: stand up (3 s), trot in place for 20 s, forward at 0.3 m/s for 20 s
(a step in the command: footd's shaper rate-limits it), turn at 0.3 rad/s for 8 s, then walk
sideways (left) at 0.15 m/s for 8 s. Figures from the bench's truth (never seen by footd)."""
import math

import pytest

import walk_support as ws

IN_PLACE = (3.0, 23.0)  # s
FORWARD = (23.0, 43.0)
FORWARD_MPS = 0.3
TURN = (43.0, 51.0)
TURN_RADPS = 0.3
LATERAL = (51.0, 59.0)
LATERAL_MPS = 0.15
GAIT_PERIOD_S = 0.7  # footd's default trot cycle: speeds are averaged over whole cycles
PROFILE = [(3.0, 0.0, 0.0, 0.0, 0.0), (FORWARD[0], 0.0, FORWARD_MPS, 0.0, 0.0),
           (TURN[0], 0.0, 0.0, 0.0, TURN_RADPS), (LATERAL[0], 0.0, 0.0, LATERAL_MPS, 0.0)]


@pytest.fixture(scope="module", params=["terrain_aware", "standard"])
def flat_trot(request, hil_sim, native_build, feet_images, tmp_path_factory):
    tmp = tmp_path_factory.mktemp(f"trot_{request.param}")
    scenario = ws.scenario_text("flat_trot", LATERAL[1], "{type: flat, friction: 0.8}")
    return ws.run_walk(hil_sim, native_build, feet_images, tmp, scenario, request.param, PROFILE)


@pytest.mark.slow
def test_trots_without_falling_or_failed_solves(flat_trot):
    footd, bench, summary, rows = flat_trot
    assert footd.returncode == 0, footd.stderr[-3000:]
    assert ws.fall_reason(rows, after_s=0.5) is None, ws.fall_reason(rows, after_s=0.5)
    health = ws.health(footd.stderr)
    assert health["failed_solves"] == 0, health
    assert health["command"] == "torque", health
    walk = health["walk"]
    # Four steps (one per leg) per 0.7 s cycle for 56 s: ~320.
    assert walk["steps"] > 280, walk
    assert not summary["fell"], summary


@pytest.mark.slow
def test_trot_in_place_stays_put(flat_trot):
    _, _, _, rows = flat_trot
    start = ws.at(rows, IN_PLACE[0])
    drift = max(math.hypot(r[1] - start[1], r[2] - start[2]) for r in rows
                if IN_PLACE[0] <= r[0] <= IN_PLACE[1])
    assert drift < 0.2, f"xy drift {drift:.3f} m while trotting in place"


@pytest.mark.slow
def test_trots_forward_at_the_commanded_speed(flat_trot):
    _, _, _, rows = flat_trot
    start, mid, end = ws.at(rows, FORWARD[0]), ws.at(rows, FORWARD[1] - 10.0), ws.at(rows, FORWARD[1])
    heading = start[6]
    # Mean speed over the last 10 s along the start heading.
    dx, dy = end[1] - mid[1], end[2] - mid[2]
    speed = (dx * math.cos(heading) + dy * math.sin(heading)) / (end[0] - mid[0])
    assert abs(speed - FORWARD_MPS) <= 0.05, f"mean speed {speed:.3f} m/s"
    lateral = max(abs(-(r[1] - start[1]) * math.sin(heading) + (r[2] - start[2]) * math.cos(heading))
                  for r in rows if FORWARD[0] <= r[0] <= FORWARD[1])
    assert lateral < 0.3, f"lateral error {lateral:.3f} m"
    yaw_error = max(abs(math.atan2(math.sin(r[6] - heading), math.cos(r[6] - heading)))
                    for r in rows if FORWARD[0] <= r[0] <= FORWARD[1])
    assert math.degrees(yaw_error) < 10.0, f"yaw error {math.degrees(yaw_error):.1f} deg"


def along(rows, t0, t1, heading):
    """Mean velocity (forward, left) in the frame of `heading` between t0 and t1."""
    a, b = ws.at(rows, t0), ws.at(rows, t1)
    dx, dy, dt = b[1] - a[1], b[2] - a[2], b[0] - a[0]
    return ((dx * math.cos(heading) + dy * math.sin(heading)) / dt,
            (-dx * math.sin(heading) + dy * math.cos(heading)) / dt)


@pytest.mark.slow
def test_a_step_in_the_command_reaches_90_percent_within_2_s(flat_trot):
    _, _, _, rows = flat_trot
    heading = ws.at(rows, FORWARD[0])[6]
    t = FORWARD[0]
    while t < FORWARD[0] + 5.0:
        # Speed over the gait cycle centred on t (the trot sways within a cycle).
        if along(rows, t - GAIT_PERIOD_S / 2, t + GAIT_PERIOD_S / 2, heading)[0] >= 0.9 * FORWARD_MPS:
            break
        t += 0.05
    assert t - FORWARD[0] <= 2.0, f"90 % of the commanded speed after {t - FORWARD[0]:.2f} s"


@pytest.mark.slow
def test_turns_at_the_commanded_yaw_rate(flat_trot):
    _, _, _, rows = flat_trot
    a, b = ws.at(rows, TURN[1] - 5.0), ws.at(rows, TURN[1])
    yaw = math.atan2(math.sin(b[6] - a[6]), math.cos(b[6] - a[6]))
    rate = yaw / (b[0] - a[0])  # 5 s at 0.3 rad/s = 1.5 rad: no wrap
    assert abs(rate - TURN_RADPS) <= 0.05, f"mean yaw rate {rate:.3f} rad/s"
    # Turning on the spot: the base stays within a small circle.
    c = ws.at(rows, TURN[0])
    assert max(math.hypot(r[1] - c[1], r[2] - c[2]) for r in rows if TURN[0] <= r[0] <= TURN[1]) < 0.25


@pytest.mark.slow
def test_walks_sideways_at_the_commanded_speed(flat_trot):
    _, _, _, rows = flat_trot
    heading = ws.at(rows, LATERAL[0])[6]
    forward, left = along(rows, LATERAL[1] - 5.0, LATERAL[1], heading)
    assert abs(left - LATERAL_MPS) <= 0.05, f"mean lateral speed {left:.3f} m/s"
    assert abs(forward) <= 0.05, f"forward drift {forward:.3f} m/s while walking sideways"
