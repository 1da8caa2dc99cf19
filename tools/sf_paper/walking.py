"""The paper's walking experiments (Sec. III, Figs. 9 and 13-18) on the HIL bench: ANYmal
trots under a fixed velocity profile with footd on its own state estimate, and the run's
logs are reduced to what the figures plot: the feet's forces split along the true terrain
normal, slip events, the estimator's drift and where the robot fell.

Walks (both controllers on the same terrain, profile and seed):
- ``v_planks``: the V planks in pitch (front feet on 30 deg, hind on 19 deg), trotting along
  the groove (+y) at 0.02 m/s, body level (tests/hil/test_footd_terrains.py says why).
- ``tube``: the 3 m sewer tube, 0.2 m/s along it from 0.4 m inside one end.
- ``stones``: the stones field (paper Fig. 5d), 0.15 m/s forward across it.
- ``blocks``: not one of the paper's walks but the terrain tests' (tests/hil/
  test_footd_terrains.py): trot in place, then 6 s forward at 0.15 m/s over the 15 cm blocks,
  so that `make walk-sweep` covers every terrain walk of `make test`.
"""
import dataclasses
import functools
import pathlib

import numpy as np

from sf_analysis.estimation import _join, _read, base_source, frame_alignment

from .results import LEGS, foot_series
from .runner import run_closed_loop, scenario_text


@dataclasses.dataclass(frozen=True)
class Walk:
    """One walking experiment: the bench scenario's overrides and footd's locomotion."""
    base: str                 # scenario file under hil_sim/scenarios
    overrides: dict           # top-level sections merged into it
    profile: tuple            # (t_s, ramp_s, vx, vy, wz, walk) segments
    trot_start_s: float       # where the first walking segment begins
    locomotion: dict = dataclasses.field(default_factory=dict)  # further locomotion keys

    def footd_config(self):
        rows = [{"t_s": t, "ramp_s": r, "vx_mps": vx, "vy_mps": vy, "wz_radps": wz, "walk": w}
                for t, r, vx, vy, wz, w in self.profile]
        return {"locomotion": {"profile": rows, **self.locomotion}}

    def at_speed(self, scale):
        """The same walk with every commanded velocity (vx, vy, wz) times `scale` (0: trotting
        in place on the same terrain, for the same time)."""
        if not 0.0 <= scale <= MAX_SPEED_SCALE:
            raise ValueError(f"speed scale must be in [0, {MAX_SPEED_SCALE:g}], not {scale!r}")
        profile = tuple((t, r, vx * scale, vy * scale, wz * scale, w) for t, r, vx, vy, wz, w in self.profile)
        return dataclasses.replace(self, profile=profile)


# Walk.at_speed's (and walk_sweep --speed-scale's) upper bound. The terrains are sized for the
# walks as they are: at 1x the tube walk covers ~2.1 m of the 2.6 m of tube ahead of its start
# and the stones walk ~1.1 m of 2.2 m of field, so above ~1.2x and ~1.9x respectively they run
# off their terrain before the run ends (the sweep then measures the flat floor beyond).
MAX_SPEED_SCALE = 2.0


_HOST = {"controller": {"mode": "host", "host_timeout_s": 20, "kd_nms_per_rad": 8},
         "robot_bus": {"base_noise": {"position_m": 0.0005, "orientation_rad": 0.001,
                                      "linear_velocity_mps": 0.005,
                                      "angular_velocity_radps": 0.005}}}
_POSTURE_TUBE = {"bend_rad": 0.6, "haa_left_rad": -0.15, "haa_right_rad": -0.15}

WALKS = {
    "v_planks": Walk(
        "v_planks_host",
        {"duration_s": 14.0, **_HOST,
         "terrain": {"type": "v_planks", "direction": "pitch", "slopes_deg": [30, 19],
                     "friction": 0.8},
         "start": {"posture": {"bend_rad": 0.6, "shank_tilt_front_rad": 0.0,
                               "shank_tilt_hind_rad": 0.5}}},
        ((3.0, 0.0, 0.0, 0.0, 0.0, True), (3.5, 1.0, 0.0, 0.02, 0.0, True)), 3.0,
        {"attitude": {"max_tilt_rad": 0.0}}),
    "tube": Walk(
        "sewer_tube",
        {"duration_s": 17.0, **_HOST,
         "terrain": {"type": "sewer_tube", "tube_diameter_m": 1.0, "tube_length_m": 3.0,
                     "friction": 0.7},
         "start": {"base_xy_m": [-1.1, 0.0], "posture": _POSTURE_TUBE}},
        ((3.0, 0.0, 0.0, 0.0, 0.0, True), (4.0, 1.0, 0.2, 0.0, 0.0, True),
         (15.0, 0.0, 0.0, 0.0, 0.0, False)), 3.0),
    "stones": Walk(
        "stones",
        {"duration_s": 14.0, **_HOST, "terrain": {"stone_area_m": 3.0},
         "start": {"base_xy_m": [-0.7, 0.0]}},
        ((3.0, 0.0, 0.0, 0.0, 0.0, True), (4.0, 1.0, 0.15, 0.0, 0.0, True),
         (12.0, 0.0, 0.0, 0.0, 0.0, False)), 3.0),
    "blocks": Walk(
        "blocks",
        {"duration_s": 14.0, **_HOST},
        ((3.0, 0.0, 0.0, 0.0, 0.0, True), (5.0, 1.0, 0.15, 0.0, 0.0, True),
         (11.0, 1.0, 0.0, 0.0, 0.0, True)), 3.0),
}

# A slip event: the sole in contact sliding faster than SLIP_SPEED_MPS (truth.csv
# <LEG>_slip_mps: the contact patch over the surface, not the foot turning about its ankle)
# for at least SLIP_MIN_S.
SLIP_SPEED_MPS = 0.05
SLIP_MIN_S = 0.01
# A fall: base below FALL_HEIGHT_M over the terrain's lowest point under the start, or tilted
# more than FALL_TILT_DEG (as tests/hil/walk_support.fall_reason), or sunk more than FALL_SINK_M
# below its height at the start (the bench's own fall, summary.json `fell`, which the walking
# tests assert too). The last one is a robot down on its knees: measured on the V planks
# (standard, seed 1), LF slid down its plank, the base dropped 0.23 m in 0.3 s and stayed there
# 0.5 m up, level, with two soles turned over (110 deg), which the first two never counted.
FALL_HEIGHT_M = 0.35
FALL_TILT_DEG = 30.0
FALL_SINK_M = 0.2


def run_walk(name, mode, out, feet, seed=1, speed_scale=1.0):
    """Runs walk `name` with controller `mode` on `seed`, its commanded velocities times
    `speed_scale` (Walk.at_speed); returns the BenchRun."""
    if name not in WALKS:
        raise ValueError(f"unknown walk {name!r} (known: {', '.join(WALKS)})")
    walk = WALKS[name] if speed_scale == 1.0 else WALKS[name].at_speed(speed_scale)
    scenario = scenario_text(walk.base, **{**walk.overrides, "seed": int(seed)})
    return run_closed_loop(scenario, out, feet, mode, footd_config=walk.footd_config())


@functools.lru_cache(maxsize=32)
def _cached_read(path, mtime_ns):
    del mtime_ns  # part of the cache key only
    return _read(path)


def _csv(path):
    """A run's CSV log as a structured array, parsed once per file version."""
    path = pathlib.Path(path)
    return _cached_read(str(path), path.stat().st_mtime_ns)


def _truth(out):
    return _csv(pathlib.Path(out) / "truth.csv")


def base_tilt_deg(tr):
    """The base's tilt from upright (deg) per row of a truth log."""
    qx, qy = tr["base_qx"], tr["base_qy"]
    return np.degrees(np.arccos(np.clip(1 - 2 * (qx * qx + qy * qy), -1, 1)))


def first_tilt_s(out, tilt_deg, after_s=0.5):
    """Simulated time the base first tilted more than tilt_deg (after after_s), or None."""
    tr = _truth(out)
    bad = (tr["t_s"] >= after_s) & (base_tilt_deg(tr) > tilt_deg)
    return float(tr["t_s"][np.argmax(bad)]) if bad.any() else None


def priority0_slack(out, min_sq=1.0):
    """(first time, ticks) footd's WBC could not meet its priority 0 (dynamics, contact rows,
    friction cones, torque and joint limits: squared slack above min_sq, from footd's command
    log), or (None, 0). Measured (make walk-sweep, seeds 1-3): 12 of the 13 falls came 0.1-5.4 s
    after its onset (the 13th 10 ms before it); the 11 walks that did not fall had at most 38
    ticks of it, 8 of them none. Solving those ticks with dynamics and limits kept hard
    (`controller.relax_contact_motion`) fell as often: the slack goes with a fall, it does not
    cause it."""
    cmd = _csv(pathlib.Path(out) / "host_commands.csv")
    bad = np.nan_to_num(cmd["hqp0_slack_sq"], nan=0.0) > min_sq
    return (float(cmd["t_s"][np.argmax(bad)]) if bad.any() else None), int(bad.sum())


def fall_time_s(out, ground_z_m=0.0, after_s=0.5):
    """Simulated time of the first fall (see FALL_*), or None."""
    tr = _truth(out)
    z = tr["base_z_m"]
    bad = (tr["t_s"] >= after_s) & ((z - ground_z_m < FALL_HEIGHT_M) | (base_tilt_deg(tr) > FALL_TILT_DEG) |
                                    (z - z[0] < -FALL_SINK_M))
    return float(tr["t_s"][np.argmax(bad)]) if bad.any() else None


def slip_events(out, t0_s, t1_s):
    """[{leg, start_s, duration_s, slid_m, peak_mps}] of the slip events in [t0_s, t1_s]."""
    tr = _truth(out)
    t = tr["t_s"]
    dt = float(np.median(np.diff(t)))
    events = []
    for leg in LEGS:
        on = (tr[f"{leg}_contact"] > 0.5) & (tr[f"{leg}_slip_mps"] > SLIP_SPEED_MPS) & \
             (t >= t0_s) & (t <= t1_s)
        edges = np.diff(np.concatenate([[0], on.astype(int), [0]]))
        for a, b in zip(np.flatnonzero(edges == 1), np.flatnonzero(edges == -1)):
            if (b - a) * dt < SLIP_MIN_S:
                continue
            speed = tr[f"{leg}_slip_mps"][a:b]
            events.append({"leg": leg, "start_s": float(t[a]), "duration_s": float((b - a) * dt),
                           "slid_m": float(speed.sum() * dt), "peak_mps": float(speed.max())})
    return sorted(events, key=lambda e: e["start_s"])


def ratio_stats(par, perp):
    """Median and quartiles of F_par / F_perp over samples with F_perp > 0."""
    keep = perp > 0
    ratio = par[keep] / perp[keep]
    if not ratio.size:
        return {"samples": 0, "p25": None, "median": None, "p75": None}
    q25, q50, q75 = np.percentile(ratio, [25, 50, 75])
    return {"samples": int(ratio.size), "p25": float(q25), "median": float(q50), "p75": float(q75)}


@functools.lru_cache(maxsize=16)
def _stance_series(out, mtime_ns):
    """foot_series of a whole run, decoded once per log version (decoding a walk's foot-bus
    log takes seconds; the figures cut several windows from it)."""
    del mtime_ns  # part of the cache key only
    return foot_series(pathlib.Path(out), 0.0)[0]


def stance_forces(out, t0_s, t1_s):
    """{leg: {t_s, par_n, perp_n}}: every stance FootState sample in [t0_s, t1_s], the force the
    foot measured split along the true terrain normal under it (results.foot_series)."""
    series = _stance_series(str(out), (out / "foot_bus.log").stat().st_mtime_ns)
    forces = {}
    for leg in LEGS:
        s = series[leg]
        keep = (s["t_s"] >= t0_s) & (s["t_s"] <= t1_s)
        perp = s["normal_force_n"][keep]
        par = np.sqrt(np.maximum(s["force_n"][keep] ** 2 - perp ** 2, 0.0))
        forces[leg] = {"t_s": s["t_s"][keep], "par_n": par, "perp_n": perp}
    return forces


def walk_numbers(run, t0_s, t1_s=None):
    """The figures' numbers of one walk over [t0_s, t1_s] (t1_s: the run's end or the fall):
    F_par/F_perp statistics (all feet), slip events, estimator drift."""
    fell_s = fall_time_s(run.out)
    end_s = run.summary["sim_time_s"] if t1_s is None else t1_s
    if fell_s is not None:
        end_s = min(end_s, fell_s)
    forces = stance_forces(pathlib.Path(run.out), t0_s, end_s)
    par = np.concatenate([forces[l]["par_n"] for l in LEGS])
    perp = np.concatenate([forces[l]["perp_n"] for l in LEGS])
    events = slip_events(run.out, t0_s, end_s)
    est = run.summary.get("estimator") or {}
    return {"window_s": [t0_s, end_s], "fell_at_s": fell_s,
            "ratio": ratio_stats(par, perp),
            "ratio_by_foot": {l: ratio_stats(forces[l]["par_n"], forces[l]["perp_n"]) for l in LEGS},
            "slip_events": len(events), "slid_m": float(sum(e["slid_m"] for e in events)),
            "slip_events_over_1cm": sum(e["slid_m"] > 0.01 for e in events),
            "slips": events,
            "estimator_drift_m": est.get("position_drift_m"),
            "estimator_drift_at_window_end_m": base_drift_m(run.out, end_s),
            "estimator_drift_vs_feet_m": est.get("position_drift_vs_feet_m"),
            "failed_solves": run.health.get("failed_solves"),
            "footd_rc": run.footd_rc}


def foot_tracks(out, leg):
    """{t_s, est_m (n, 3), true_m (n, 3), offset_m}: the foot's position as footd estimated it
    (the contact point its WBC uses, the ankle centre from leg kinematics on the base
    estimate, host_commands.csv) turned into the simulator's world (frame alignment at the
    first initialised tick) and the true sole position (truth.csv). The sole body's origin
    and the ankle centre differ by a fixed offset in the foot: the median difference over the
    first ALIGN_S of the WBC's ticks is taken out (offset_m, reported), as the frames are aligned
    once there; what remains is the estimate's error growing over the walk."""
    truth = _truth(out)
    rot, shift = frame_alignment(*_join(_csv(out / "host_estimate.csv"), truth), base_source(out))
    cmd, tru = _join(_csv(out / "host_commands.csv"), truth)
    est = np.stack([cmd[f"{leg}_p{c}_m"] for c in "xyz"], -1) @ rot.T + shift
    true = np.stack([tru[f"{leg}_sole_{c}_m"] for c in "xyz"], -1)
    ok = np.all(np.isfinite(est), axis=1) & np.isfinite(cmd["plane_nz"])  # the WBC's ticks
    t, est, true = cmd["t_s"][ok], est[ok], true[ok]
    first = t <= t[0] + ALIGN_S
    offset = np.median(est[first] - true[first], axis=0)
    return {"t_s": t, "est_m": est - offset, "true_m": true, "offset_m": offset.tolist()}


def base_drift_m(out, t_s):
    """|estimated - true| base position at t_s (the frames aligned at the first initialised
    tick, as sf_analysis.estimation)."""
    est, tru = _join(_csv(out / "host_estimate.csv"), _truth(out))
    rot, shift = frame_alignment(est, tru, base_source(out))
    k = int(np.argmin(np.abs(est["t_s"] - t_s)))
    p_est = rot @ np.array([est[f"base_{c}_m"][k] for c in "xyz"]) + shift
    p_tru = np.array([tru[f"base_{c}_m"][k] for c in "xyz"])
    return float(np.linalg.norm(p_est - p_tru))


ALIGN_S = 0.5
