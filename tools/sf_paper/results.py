"""Per-foot numbers of one run, from the foot-bus log (what the feet measured) and the bench's
truth (terrain normals, contact points, sole orientations)."""
import csv

import numpy as np

from sf_analysis import angle_deg, force_ratio, foot_states, normal_from_quaternion, \
    plane_fit_normal, quat_to_matrix

LEGS = ("LF", "RF", "LH", "RH")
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
    return t, per_leg


def foot_metrics(out, settle_s):
    """{leg: {ft_ratio_mean, ft_ratio_min, ft_ratio_max, normal_force_mean_n,
    normal_error_deg, normal_error_max_deg, plane_normal_error_deg, samples}} over the samples
    after `settle_s` with the foot in contact.

    - ft_ratio: F_par / F_perp of the force the foot measured (FootState, foot frame),
      split along the true terrain normal expressed in the foot frame.
    - normal_error: angle between the sensed sole normal (z axis of the FootState sole
      orientation) and the true terrain normal under the foot.
    - plane_normal_error: angle between the normal of the plane fitted through the four
      true contact points (the standard controller's estimate) and that true normal.
    """
    states, errors = foot_states(out / "foot_bus.log")
    t_truth, truth = _truth(out)
    result = {}
    for leg in LEGS:
        s = states[leg]
        keep = (s["t"] >= settle_s) & s["valid"] & (s["contact"] == 1)
        idx = np.clip(np.searchsorted(t_truth, s["t"][keep] - 1e-9), 0, len(t_truth) - 1)
        true_n = truth[leg]["normal"][idx]
        r_true = quat_to_matrix(truth[leg]["sole_q"][idx])
        n_foot = np.einsum("nji,nj->ni", r_true, true_n)   # true normal in the foot frame
        ratio = force_ratio(s["force"][keep], n_foot)
        perp = np.einsum("ni,ni->n", s["force"][keep], n_foot)
        sensed = normal_from_quaternion(s["quat"][keep])
        err = angle_deg(sensed, true_n)
        points = np.stack([truth[l]["point"][idx] for l in LEGS], 1)
        plane = np.array([plane_fit_normal(p) for p in points])
        plane_err = angle_deg(plane, true_n)
        finite = ratio[np.isfinite(ratio)]
        result[leg] = {
            "samples": int(keep.sum()),
            "ft_ratio_mean": float(np.mean(finite)) if finite.size else float("nan"),
            "ft_ratio_min": float(np.min(finite)) if finite.size else float("nan"),
            "ft_ratio_max": float(np.max(finite)) if finite.size else float("nan"),
            "normal_force_mean_n": float(np.mean(perp)) if perp.size else float("nan"),
            "normal_error_deg": float(np.mean(err)) if err.size else float("nan"),
            "normal_error_max_deg": float(np.max(err)) if err.size else float("nan"),
            "plane_normal_error_deg": float(np.mean(plane_err)) if err.size else float("nan"),
            "plane_normal_error_max_deg": float(np.max(plane_err)) if err.size else float("nan"),
        }
    result["_decode_errors"] = dict(errors)
    return result
