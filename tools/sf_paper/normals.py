"""Surface normals as footd saw them against the truth, tick by tick (Figs. 8 and 9): the
feet's drift-corrected sensed normals and the plane fit's normal from footd's command log
host_commands.csv, the true terrain normal under each foot from the bench's truth.csv.
footd's world frame W is turned onto the simulator's by the yaw and origin matched at its
first initialised tick (sf_analysis.estimation.frame_alignment); inclinations (the angle
from the vertical) need no alignment."""
import numpy as np

from sf_analysis.estimation import _join, _read, base_source, frame_alignment

from .results import LEGS


def _inclination_deg(n):
    n = n / np.linalg.norm(n, axis=-1, keepdims=True)
    return np.degrees(np.arccos(np.clip(n[:, 2], -1.0, 1.0)))


def _angle_deg(a, b):
    a = a / np.linalg.norm(a, axis=-1, keepdims=True)
    b = b / np.linalg.norm(b, axis=-1, keepdims=True)
    return np.degrees(np.arccos(np.clip(np.sum(a * b, axis=-1), -1.0, 1.0)))


def normal_tracks(out, t0_s=0.0, t1_s=np.inf):
    """{leg: {t_s, feet_incl_deg, plane_incl_deg, true_incl_deg, feet_error_deg,
    plane_error_deg, slope_a_deg}} over the ticks in [t0_s, t1_s] where the foot stands (in
    the WBC's contact set and in contact in the simulator) and its sensed normal is valid.
    Errors are angles between the normals (in the world, after the frame alignment)."""
    truth_all = _read(out / "truth.csv")
    rot, _ = frame_alignment(*_join(_read(out / "host_estimate.csv"), truth_all), base_source(out))
    est, tru = _join(_read(out / "host_commands.csv"), truth_all)
    window = (est["t_s"] >= t0_s) & (est["t_s"] <= t1_s) & np.isfinite(est["plane_nz"])
    plane = np.stack([est[f"plane_n{c}"] for c in "xyz"], -1) @ rot.T
    tracks = {}
    for leg in LEGS:
        keep = window & (est[f"{leg}_contact"] > 0.5) & (est[f"{leg}_sensed_valid"] > 0.5) & \
            (tru[f"{leg}_contact"] > 0.5)
        feet = np.stack([est[f"{leg}_sensed_n{c}"][keep] for c in "xyz"], -1) @ rot.T
        true_n = np.stack([tru[f"{leg}_n{c}"][keep] for c in "xyz"], -1)
        tracks[leg] = {
            "t_s": est["t_s"][keep],
            "feet_incl_deg": _inclination_deg(feet),
            "plane_incl_deg": _inclination_deg(plane[keep]),
            "true_incl_deg": _inclination_deg(true_n),
            "feet_error_deg": _angle_deg(feet, true_n),
            "plane_error_deg": _angle_deg(plane[keep], true_n),
            "slope_a_deg": tru["plank_a_slope_deg"][keep],
        }
    return tracks


def error_stats(tracks, legs):
    """Median and 90th percentile of the feet's and the plane fit's errors over `legs`."""
    out = {}
    for key in ("feet_error_deg", "plane_error_deg"):
        v = np.concatenate([tracks[l][key] for l in legs])
        out[key] = {"median": float(np.median(v)) if v.size else None,
                    "p90": float(np.percentile(v, 90)) if v.size else None,
                    "samples": int(v.size)}
    return out
