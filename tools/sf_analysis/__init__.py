"""Analysis of bench runs: decode the candump logs with the DBC and compute the paper's
metrics (tangential-to-normal force ratio, normal errors, plane-fit normal)."""
from .geometry import angle_deg, normal_from_quaternion, plane_fit_normal, quat_to_matrix
from .metrics import force_ratio, tangential_normal
from .logs import read_candump, foot_states

__all__ = ["angle_deg", "normal_from_quaternion", "plane_fit_normal", "quat_to_matrix",
           "force_ratio", "tangential_normal", "read_candump", "foot_states"]
