"""The host's state estimate against the bench's truth: footd's ``host_estimate.csv`` (what
the controller believed) joined with the bench's ``truth.csv`` (what happened), tick by tick.

The estimator's world frame W starts at the base with yaw zero (host/README.md, "State
estimation"); its pose is aligned to the truth once, at the first initialised tick (yaw and
origin: what no proprioceptive estimator can know), and every error below is measured from
there. Truth for contact is the simulator's sole-terrain contact; truth for slip is a sole in
contact whose body moves faster than ``slip_speed_mps`` over the terrain (the same sole body
the bench's SlipDetector, hil_sim/bench/src/slip.cpp, anchors; its event-level onsets are in
summary.json's feet_at_end.<leg>.slip_onset_s).

    .venv/bin/python -m sf_analysis.estimation RUN_DIR      (from tools/; prints JSON)
"""
import json
import math
import pathlib
import sys

import numpy as np

from sf_protocol import FEET as LEGS  # leg order of the protocol
VARIANTS = {"foot_sensor": "fs", "kinematics_only": "ko"}
SWING, STANCE, SLIP = 0, 1, 2
CONVERGE_S = 2.0


def base_source(run):
    """footd's estimation.base_source, from its configuration in the run folder."""
    import yaml
    cfg = pathlib.Path(run) / "footd.yaml"
    if not cfg.exists():
        return "estimate"
    doc = yaml.safe_load(cfg.read_text()) or {}
    return (doc.get("estimation") or {}).get("base_source", "estimate")


def _read(path):
    data = np.genfromtxt(path, delimiter=",", names=True, dtype=float, encoding="ascii")
    return np.atleast_1d(data)


def _quat_matrix(q):
    w, x, y, z = (q[:, i] for i in range(4))
    return np.stack([
        np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)], -1),
        np.stack([2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)], -1),
        np.stack([2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)], -1)], -2)


def _yaw(r):
    return np.arctan2(r[..., 1, 0], r[..., 0, 0])


def _join(est, truth):
    """Rows of both at the same instant: the host's tick k runs on the bench state at the
    tick's start, which truth.csv wrote as row k - 1 (at the end of the tick before)."""
    row = est["tick"].astype(np.int64) - 1
    keep = (row >= 0) & (row < len(truth))
    return est[keep], truth[row[keep]]


def _latency_ms(truth_on, est_on, dt_s, rising):
    """Mean delay from each truth transition (rising: touch-down) to the estimate's."""
    delays = []
    t = np.flatnonzero(np.diff(truth_on.astype(int)) == (1 if rising else -1)) + 1
    for k in t:
        window = est_on[k:k + 80] if rising else ~est_on[k:k + 80]
        hit = np.flatnonzero(window)
        if hit.size:
            delays.append(hit[0] * dt_s * 1e3)
    return (float(np.mean(delays)) if delays else None), len(t)


def frame_alignment(est, truth, source="estimate"):
    """(R, t) taking the estimator's W into the simulator's world, x_world = R x_W + t: yaw
    and origin matched at the first initialised tick. Identity when footd ran on the bench's
    base state (base_source bus: its W is the bench's world) or never initialised. `est` and
    `truth` are column mappings (structured arrays or dicts of arrays)."""
    eye = (np.eye(3), np.zeros(3))
    if source == "bus":
        return eye
    init = np.flatnonzero(np.asarray(est["initialised"], dtype=float) > 0.5)
    if init.size == 0:
        return eye
    i = int(init[0])
    k = int(est["tick"][i]) - 1
    if not 0 <= k < len(truth["t_s"]):
        return eye
    r_est = _quat_matrix(np.array([[est[f"base_q{c}"][i] for c in "wxyz"]], dtype=float))[0]
    r_tru = _quat_matrix(np.array([[truth[f"base_q{c}"][k] for c in "wxyz"]], dtype=float))[0]
    dyaw = _yaw(r_tru) - _yaw(r_est)
    c, s = math.cos(dyaw), math.sin(dyaw)
    rot = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    p_est = np.array([est[f"base_{c}_m"][i] for c in "xyz"], dtype=float)
    p_tru = np.array([truth[f"base_{c}_m"][k] for c in "xyz"], dtype=float)
    return rot, p_tru - rot @ p_est


def estimator_metrics(run_dir, slip_speed_mps=0.03):
    run = pathlib.Path(run_dir)
    est_all, truth_all = _read(run / "host_estimate.csv"), _read(run / "truth.csv")
    source = base_source(run)
    est, tru = _join(est_all, truth_all)
    init = est["initialised"] > 0.5
    if not init.any():
        return {"initialised": False}
    est, tru = est[init], tru[init]
    dt = float(np.median(np.diff(est["t_s"]))) if len(est) > 1 else 0.0025
    r_est = _quat_matrix(np.stack([est[f"base_q{c}"] for c in "wxyz"], -1))
    r_tru = _quat_matrix(np.stack([tru[f"base_q{c}"] for c in "wxyz"], -1))
    p_est = np.stack([est[f"base_{c}_m"] for c in "xyz"], -1)
    p_tru = np.stack([tru[f"base_{c}_m"] for c in "xyz"], -1)
    v_est = np.stack([est[f"base_v{c}_mps"] for c in "xyz"], -1)
    v_tru = np.stack([tru[f"base_v{c}_mps"] for c in "xyz"], -1)
    # The estimate's own W (origin and yaw zero at initialisation) onto the world: always
    # aligned at the first initialised tick, whichever frame the controller ran in.
    dyaw = _yaw(r_tru[0]) - _yaw(r_est[0])
    c, s = math.cos(dyaw), math.sin(dyaw)
    align = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    p_al = p_est @ align.T + (p_tru[0] - align @ p_est[0])
    pos_err = np.linalg.norm(p_al - p_tru, axis=1)
    yaw_err = np.remainder(_yaw(align @ r_est) - _yaw(r_tru) + math.pi, 2 * math.pi) - math.pi
    # Tilt: gravity in the base frame, estimated against true.
    z_est = r_est[:, 2, :]
    z_tru = r_tru[:, 2, :]
    tilt = np.degrees(np.arccos(np.clip(np.sum(z_est * z_tru, axis=1), -1.0, 1.0)))
    vel_err = np.linalg.norm(v_est @ align.T - v_tru, axis=1)
    settled = est["t_s"] >= est["t_s"][0] + CONVERGE_S
    out = {
        "initialised": True,
        "controller_base_source": source,
        "window_s": [float(est["t_s"][0]), float(est["t_s"][-1])],
        "position_drift_m": float(pos_err[-1]),
        "position_error_max_m": float(pos_err.max()),
        "yaw_drift_deg": float(math.degrees(abs(yaw_err[-1]))),
        "tilt_error_initial_deg": float(tilt[0]),
        # after the first CONVERGE_S (the tilt of a robot not quite still at start converges)
        "tilt_error_max_deg": float(tilt[settled].max()) if settled.any() else None,
        "tilt_error_mean_deg": float(tilt.mean()),
        "velocity_rmse_mps": float(np.sqrt(np.mean(vel_err ** 2))),
        "contact": {}, "slip": {},
    }
    sole = {l: np.stack([tru[f"{l}_sole_{c}_m"] for c in "xyz"], -1) for l in LEGS}
    # The soles' common creep over the window (each foot slid less than the bench's 2 cm slip
    # threshold, all alike): no proprioceptive estimator can see it, as the kinematics are
    # relative to the feet. The drift against the feet takes it out.
    creep = np.mean([sole[l][-1] - sole[l][0] for l in LEGS], axis=0)
    out["feet_creep_m"] = float(np.linalg.norm(creep))
    out["position_drift_vs_feet_m"] = float(np.linalg.norm(
        (p_al[-1] - p_al[0]) - ((p_tru[-1] - p_tru[0]) - creep)))
    for variant, tag in VARIANTS.items():
        per_leg = {}
        tp = fp = fn = truth_ticks = flagged = 0
        for l in LEGS:
            truth_on = tru[f"{l}_contact"] > 0.5
            state = est[f"{l}_{tag}_state"]
            est_on = state != SWING
            td, n_td = _latency_ms(truth_on, est_on, dt, True)
            lo, n_lo = _latency_ms(truth_on, est_on, dt, False)
            per_leg[l] = {"accuracy": float(np.mean(truth_on == est_on)), "touchdowns": n_td,
                          "touchdown_latency_ms": td, "liftoffs": n_lo, "liftoff_latency_ms": lo}
            # slip truth: sole speed over 4 ticks while in contact
            speed = np.zeros(len(tru))
            speed[4:] = np.linalg.norm(sole[l][4:] - sole[l][:-4], axis=1) / (4 * dt)
            slip_truth = truth_on & (speed > slip_speed_mps)
            slip_est = state == SLIP
            tp += int(np.sum(slip_truth & slip_est))
            fp += int(np.sum(~slip_truth & slip_est))
            fn += int(np.sum(slip_truth & ~slip_est))
            truth_ticks += int(slip_truth.sum())
            flagged += int(slip_est.sum())
        out["contact"][variant] = per_leg
        out["contact"][variant]["min_accuracy"] = min(v["accuracy"] for v in per_leg.values())
        out["slip"][variant] = {
            "truth_ticks": truth_ticks, "flagged_ticks": flagged,
            "precision": (tp / (tp + fp)) if tp + fp else None,
            "recall": (tp / (tp + fn)) if tp + fn else None}
    return out


def add_to_summary(run_dir):
    """Puts estimator_metrics into the run's summary.json (key "estimator"), when footd
    wrote an estimate log; returns the metrics (None without one)."""
    run = pathlib.Path(run_dir)
    if not (run / "host_estimate.csv").exists() or not (run / "truth.csv").exists():
        return None
    metrics = estimator_metrics(run)
    summary_path = run / "summary.json"
    summary = json.loads(summary_path.read_text())
    summary["estimator"] = metrics
    tmp = summary_path.with_suffix(".json.tmp")
    tmp.write_text(json.dumps(summary, indent=1) + "\n")
    tmp.replace(summary_path)
    return metrics


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: python -m sf_analysis.estimation RUN_DIR")
    print(json.dumps(estimator_metrics(sys.argv[1]), indent=1))
