"""Rotations, normals and the plane fit of the standard controller (numpy)."""
import numpy as np


def quat_to_matrix(q):
    """Rotation matrix of a unit quaternion (w, x, y, z), Hamilton convention; q may be a
    (..., 4) array. Maps vectors of the rotated frame into the reference frame."""
    q = np.asarray(q, dtype=float)
    q = q / np.linalg.norm(q, axis=-1, keepdims=True)
    w, x, y, z = np.moveaxis(q, -1, 0)
    return np.stack([
        np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)], -1),
        np.stack([2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)], -1),
        np.stack([2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)], -1),
    ], -2)


def normal_from_quaternion(q):
    """Surface normal of a sole with orientation q (foot frame -> world): the foot's z axis
    expressed in the world frame."""
    return quat_to_matrix(q)[..., :, 2]


def angle_deg(a, b):
    """Angle between vectors (last axis), degrees."""
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    cos = np.sum(a * b, axis=-1) / (np.linalg.norm(a, axis=-1) * np.linalg.norm(b, axis=-1))
    return np.degrees(np.arccos(np.clip(cos, -1.0, 1.0)))


def plane_fit_normal(points):
    """Unit normal (z >= 0) of the least-squares plane through >= 3 points (n x 3), as the
    paper's standard controller uses. With fewer than 3 points the plane is undefined and
    the vertical (0, 0, 1) is returned, the controller's documented fallback."""
    p = np.asarray(points, dtype=float)
    if p.shape[0] < 3:
        return np.array([0.0, 0.0, 1.0])
    _, _, vt = np.linalg.svd(p - p.mean(axis=0))
    n = vt[-1]
    return n if n[2] >= 0 else -n
