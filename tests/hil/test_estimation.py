"""Closed loop on the robot's own sensors (issue 11): footd's base state is its contact-aided
InEKF on the torso IMU, the joint encoders and the feet; no truth base state reaches it.
Standing 30 s on flat ground and on the V planks (terrain-aware controller), the estimate
against the simulator's truth (summary.json "estimator", tools/sf_analysis/estimation.py):
position drift < 1 cm against the world and against the feet, tilt error < 0.5 deg once
converged, velocity RMSE < 0.01 m/s, the contact state right on >= 99 % of the ticks in both
contact variants. Measured (seed 1): drift 0.35 / 0.42 mm (flat / V planks), tilt 0.18 /
0.22 deg, velocity RMSE 1.5 / 3.0 mm/s."""
import json
import re

import pytest

from sf_paper import run_closed_loop, scenario_text

DURATION_S = 30.0
SCENARIOS = {
    "flat": scenario_text("flat", duration_s=DURATION_S,
                          controller={"mode": "host", "host_timeout_s": 10, "kd_nms_per_rad": 8}),
    # The bench also sends its base state here, for diagnosis only: footd compares its
    # estimate with it in the health line but does not use it.
    "v_planks": scenario_text("v_planks_host", duration_s=DURATION_S,
                              robot_bus={"base_state": "truth"}),
}


@pytest.fixture(scope="module", params=sorted(SCENARIOS))
def standing(request, feet_images, tmp_path_factory):
    out = tmp_path_factory.mktemp(f"estimation_{request.param}") / "run"
    return request.param, run_closed_loop(SCENARIOS[request.param], out, feet_images, "terrain_aware")


def last_health(log):
    line = [l for l in log.splitlines() if " health {" in l][-1]
    return json.loads(line.split(" health ", 1)[1])


@pytest.mark.slow
def test_stands_on_its_own_estimate_within_the_error_bounds(standing):
    name, run = standing
    assert run.footd_rc == 0 and not run.summary["fell"], run.footd_log[-3000:]
    health = last_health(run.footd_log)
    assert health["failed_solves"] == 0 and health["state_losses"] == 0, health
    est = run.summary["estimator"]
    assert est["controller_base_source"] == "estimate"
    assert est["window_s"][1] - est["window_s"][0] > DURATION_S - 3.0, est["window_s"]
    # Against the world and against the feet (the estimator's reference: a common creep of
    # the soles would be invisible to leg kinematics; on the V planks it is 0.2 mm in 30 s).
    assert est["position_drift_vs_feet_m"] < 0.01, est
    assert est["position_drift_m"] < 0.01, est
    assert est["tilt_error_max_deg"] < 0.5, est
    assert est["velocity_rmse_mps"] < 0.01, est
    assert est["yaw_drift_deg"] < 0.5, est
    for variant in ("foot_sensor", "kinematics_only"):
        assert est["contact"][variant]["min_accuracy"] >= 0.99, (variant, est["contact"][variant])
    # standing without a slip: nothing flagged as slipping
    assert est["slip"]["foot_sensor"]["flagged_ticks"] <= 0.01 * 4 * 400 * DURATION_S, est["slip"]


@pytest.mark.slow
def test_health_line_reports_the_estimator(standing):
    name, run = standing
    e = last_health(run.footd_log)["estimator"]
    assert e["source"] == "estimate" and e["initialised"] and not e["imu_lost"]
    assert e["imu_rejected"] == 0 and e["imu_losses"] == 0 and e["encoder_jumps"] == 0
    assert re.fullmatch(r"(\w\w:stance/stance ?){4}", e["contacts_fs_ko"]), e
    if name == "v_planks":  # the bench's diagnostic base state: the error against it
        vs = e["vs_bus_base_state"]
        assert vs["position_m"] < 0.01, vs
        assert vs["tilt_deg"] < 0.5, vs
    else:
        assert e["vs_bus_base_state"] is None
