"""Force metrics of the paper's Figs. 10-12."""
import numpy as np


def tangential_normal(force, normal):
    """Split forces (..., 3) into the component along the unit normal (F_perp, signed) and
    the magnitude of the tangential rest (F_par)."""
    force = np.asarray(force, dtype=float)
    normal = np.asarray(normal, dtype=float)
    normal = normal / np.linalg.norm(normal, axis=-1, keepdims=True)
    perp = np.sum(force * normal, axis=-1)
    par = np.linalg.norm(force - perp[..., None] * normal, axis=-1)
    return par, perp


def force_ratio(force, normal):
    """F_par / F_perp of each sample; NaN where the normal force is not positive (no
    contact), so means over a stance ignore unloaded samples."""
    par, perp = tangential_normal(force, normal)
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(perp > 0, par / perp, np.nan)
