"""Per-foot numbers of one run, from the foot-bus log (what the feet measured) and the bench's
truth (terrain normals, contact points, sole orientations)."""
import csv

import numpy as np

from sf_analysis import angle_deg, force_ratio, foot_states, normal_from_quaternion, \
    plane_fit_normal, quat_to_matrix
from sf_protocol import FEET as LEGS  # leg order of the protocol

TICK_S = 0.0025


def _truth(out):
    rows = list(csv.DictReader(open(out / "truth.csv")))
    t = np.array([float(r["t_s"]) for r in rows])
    col = lambda name: np.array([float(r[name]) for r in rows])
    per_leg = {}
    for leg in LEGS:
        per_leg[leg] = {
            "normal": np.stack([col(f"{leg}_n{a}") for a in "xyz"], -1),
            "point": np.stack([col(f"{leg}_p{a}_m") for a in "xyz"], -1),
            "sole_q": np.stack([col(f"{leg}_sole_q{a}") for a in "wxyz"], -1),
            "contact": col(f"{leg}_contact"),
        }
    return t, per_leg, col("plank_a_slope_deg")


def foot_series(out, settle_s=0.0):
    """Per-foot time series of the samples after `settle_s` with the foot in contact:
    ({leg: {t_s, ft_ratio, normal_force_n, force_n, normal_error_deg, plane_normal_error_deg,
    slope_a_deg}}, decode errors). Each array has one entry per FootState sample; the truth
    is the bench row of the same control tick (slope_a_deg: plank a, the variable-pitch ramp).
    The quantities are those of foot_metrics()."""
    states, errors = foot_states(out / "foot_bus.log")
    t_truth, truth, slope = _truth(out)
    series = {}
    for leg in LEGS:
        s = states[leg]
        keep = (s["t"] >= settle_s) & s["valid"] & (s["contact"] == 1)
        idx = np.clip(np.searchsorted(t_truth, s["t"][keep] - 1e-9), 0, len(t_truth) - 1)
        true_n = truth[leg]["normal"][idx]
        r_true = quat_to_matrix(truth[leg]["sole_q"][idx])
        n_foot = np.einsum("nji,nj->ni", r_true, true_n)   # true normal in the foot frame
        force = s["force"][keep]
        points = np.stack([truth[l]["point"][idx] for l in LEGS], 1)
        plane = np.array([plane_fit_normal(p) for p in points]).reshape(-1, 3)
        series[leg] = {
            "t_s": s["t"][keep],
            "ft_ratio": force_ratio(force, n_foot),
            "normal_force_n": np.einsum("ni,ni->n", force, n_foot),
            "force_n": np.linalg.norm(force, axis=-1),
            "normal_error_deg": angle_deg(normal_from_quaternion(s["quat"][keep]), true_n),
            "plane_normal_error_deg": angle_deg(plane, true_n),
            "slope_a_deg": slope[idx],
        }
    return series, errors


def foot_metrics(out, settle_s):
    """{leg: {ft_ratio_mean, ft_ratio_min, ft_ratio_max, normal_force_mean_n, force_mean_n,
    normal_error_deg, normal_error_max_deg, plane_normal_error_deg, samples}} over the samples
    after `settle_s` with the foot in contact.

    - ft_ratio: F_par / F_perp of the force the foot measured (FootState, foot frame),
      split along the true terrain normal expressed in the foot frame.
    - force_mean_n: mean magnitude of that force (the quantity gamma = 1 minimises).
    - normal_error: angle between the sensed sole normal (z axis of the FootState sole
      orientation) and the true terrain normal under the foot.
    - plane_normal_error: angle between the normal of the plane fitted through the four
      true contact points (the standard controller's estimate) and that true normal.
    """
    series, errors = foot_series(out, settle_s)
    mean = lambda a: float(np.mean(a)) if a.size else float("nan")
    peak = lambda a: float(np.max(a)) if a.size else float("nan")
    result = {}
    for leg in LEGS:
        s = series[leg]
        finite = s["ft_ratio"][np.isfinite(s["ft_ratio"])]
        result[leg] = {
            "samples": int(s["t_s"].size),
            "ft_ratio_mean": mean(finite),
            "ft_ratio_min": float(np.min(finite)) if finite.size else float("nan"),
            "ft_ratio_max": peak(finite),
            "normal_force_mean_n": mean(s["normal_force_n"]),
            "force_mean_n": mean(s["force_n"]),
            "normal_error_deg": mean(s["normal_error_deg"]),
            "normal_error_max_deg": peak(s["normal_error_deg"]),
            "plane_normal_error_deg": mean(s["plane_normal_error_deg"]),
            "plane_normal_error_max_deg": peak(s["plane_normal_error_deg"]),
        }
    result["_decode_errors"] = dict(errors)
    return result
