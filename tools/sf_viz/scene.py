"""What one instant of a run looks like: the robot's pose and the overlays of the paper's
Fig. 6, all from what the host used (footd's command log), shared by the renderer and the
MCAP exporter so both show the same arrows."""
import dataclasses
import math

import numpy as np

from .run_folder import JOINTS, LEGS, finite, vec as vec_w

FORCE_SCALE_M_PER_N = 0.004  # 150 N draws as a 0.6 m arrow
NORMAL_LENGTH_M = 0.45
PLANE_NORMAL_LENGTH_M = 0.75
# A foot's three arrows start at its contact point, side by side along the robot's heading
# (normal in the middle, commanded force in front, measured force behind): where they are
# parallel, as with the terrain-aware controller, they would otherwise hide each other.
SIDE_BY_SIDE_M = 0.045

# Fig. 6's colours (RGBA, 0..1). Commanded forces in a deep red, the plane-fit normal in the
# bright red of the paper, so the two reds stay apart.
COLOURS = {
    "sensed_normal": (0.10, 0.80, 0.10, 1.0),
    "commanded_force": (0.75, 0.02, 0.02, 1.0),
    "measured_force": (0.10, 0.35, 1.00, 1.0),
    "plane_normal": (1.00, 0.45, 0.45, 1.0),
    "plane": (1.00, 0.55, 0.55, 0.35),
}
LABELS = {
    "sensed_normal": "surface normal, sensed by the foot",
    "commanded_force": "contact force, commanded by the WBC",
    "measured_force": "contact force, measured by the foot",
    "plane_normal": "plane-fit normal (standard controller)",
    "plane": "plane fitted through the contacts",
}
RADII_M = {"sensed_normal": 0.011, "commanded_force": 0.013, "measured_force": 0.013,
           "plane_normal": 0.016}


@dataclasses.dataclass
class Arrow:
    kind: str  # a key of COLOURS
    leg: str   # LF .. RH, or "" for the plane normal
    start: np.ndarray
    end: np.ndarray


@dataclasses.dataclass
class Plane:
    centre: np.ndarray
    normal: np.ndarray
    half_x_m: float
    half_y_m: float


@dataclasses.dataclass
class Fig6:
    """The overlays at one tick, and the per-foot force ratio the host would see."""
    t_s: float
    mode: str
    phase: str
    arrows: list
    plane: Plane = None
    # leg -> |F_par| / |F_perp| of the foot's force against the true terrain normal (truth.csv,
    # the quantity of make run's table)
    ft_ratio: dict = dataclasses.field(default_factory=dict)


def plane_axes(normal):
    """In-plane x (world x projected; world y when the normal is near x) and y axes,
    the same frame sf_render uses for its rectangle."""
    n = normal / np.linalg.norm(normal)
    x = np.array([0.0, 1.0, 0.0]) if abs(n[0]) > 0.9 else np.array([1.0, 0.0, 0.0])
    x = x - x.dot(n) * n
    x /= np.linalg.norm(x)
    return x, np.cross(n, x)


def fig6(run, t):
    """The Fig. 6 overlays at time t (None without a command log row at or before t)."""
    c = run.commands
    i = run.command_row(t)
    if i is None:
        return None
    out = Fig6(float(c["t_s"][i]), str(c["mode"][i]), str(c["phase"][i]), [])
    if out.phase != "wbc":
        return out
    if run.truth is not None:
        out.ft_ratio = true_force_ratio(run, t)
    heading = heading_w(run, t)
    rot, shift = run.to_world  # footd's W (its state estimate's frame) -> the simulator's
    def vec(cols, prefix, row, names=("x", "y", "z"), point=False):  # noqa: E306
        v = rot @ vec_w(cols, prefix, row, names)
        return v + shift if point else v
    contacts = []
    for leg in LEGS:
        p = vec(c, f"{leg}_p", i, ("x_m", "y_m", "z_m"), point=True)
        in_contact = c[f"{leg}_contact"][i] == 1
        if in_contact and finite(p):
            contacts.append(p)
        n = vec(c, f"{leg}_sensed_n", i)
        if finite(n):
            out.arrows.append(Arrow("sensed_normal", leg, p, p + NORMAL_LENGTH_M * n))
        f_cmd = vec(c, f"{leg}_cmd_f", i, ("x_n", "y_n", "z_n"))
        if in_contact and finite(f_cmd):
            a = p + SIDE_BY_SIDE_M * heading
            out.arrows.append(Arrow("commanded_force", leg, a, a + FORCE_SCALE_M_PER_N * f_cmd))
        f_meas = vec(c, f"{leg}_meas_f", i, ("x_n", "y_n", "z_n"))
        if finite(f_meas):
            a = p - SIDE_BY_SIDE_M * heading
            out.arrows.append(Arrow("measured_force", leg, a, a + FORCE_SCALE_M_PER_N * f_meas))
    normal = vec(c, "plane_n", i)
    centre = vec(c, "plane_c", i, ("x_m", "y_m", "z_m"), point=True)
    if finite(normal) and finite(centre) and len(contacts) >= 3:
        x, y = plane_axes(normal)
        rel = np.array(contacts) - centre
        margin = 0.12
        out.plane = Plane(centre, normal, float(np.abs(rel @ x).max() + margin),
                          float(np.abs(rel @ y).max() + margin))
        out.arrows.append(Arrow("plane_normal", "", centre, centre + PLANE_NORMAL_LENGTH_M * normal))
    return out


def quat_matrix(q):
    w, x, y, z = q
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


def heading_w(run, t):
    """The base's x axis projected on the horizontal (world x without truth)."""
    if run.truth is None:
        return np.array([1.0, 0.0, 0.0])
    tr, i = run.truth, run.truth_row(t)
    x = quat_matrix([tr[f"base_q{k}"][i] for k in "wxyz"])[:, 0]
    x[2] = 0.0
    return x / np.linalg.norm(x) if np.linalg.norm(x) > 1e-6 else np.array([1.0, 0.0, 0.0])


def true_force_ratio(run, t):
    """{leg: F_par / F_perp} of the ankle force against the true terrain normal, for the
    feet in contact (truth.csv; as make run's table, which uses the measured force)."""
    tr, i = run.truth, run.truth_row(t)
    out = {}
    for leg in LEGS:
        if tr[f"{leg}_contact"][i] != 1:
            continue
        f = quat_matrix([tr[f"{leg}_sole_q{k}"][i] for k in "wxyz"]) @ np.array(
            [tr[f"{leg}_f{k}_n"][i] for k in "xyz"])
        n = np.array([tr[f"{leg}_n{k}"][i] for k in "xyz"])
        perp = f.dot(n)
        if perp > 1.0:
            out[leg] = float(np.linalg.norm(f - perp * n) / perp)
    return out


def robot_pose(run, t):
    """(base position, base quaternion wxyz, {MuJoCo joint: rad}, plank slope) at time t,
    or None without truth rows."""
    if run.truth is None:
        return None
    tr, i = run.truth, run.truth_row(t)
    pos = np.array([tr["base_x_m"][i], tr["base_y_m"][i], tr["base_z_m"][i]])
    quat = np.array([tr[f"base_q{k}"][i] for k in "wxyz"])
    joints = run.joint_angles(t)
    for leg in LEGS:
        joints[f"{leg}_ANKLE_PITCH"] = math.radians(tr[f"{leg}_ankle_pitch_deg"][i])
        joints[f"{leg}_ANKLE_ROLL"] = math.radians(tr[f"{leg}_ankle_roll_deg"][i])
    return pos, quat, joints, float(tr["plank_a_slope_deg"][i])


def joint_names():
    return [f"{leg}_{j}" for leg in LEGS for j in JOINTS]


def fmt(v):
    return " ".join(f"{x:.6f}" for x in v)


def engine_commands(run, t, camera):
    """sf_render command lines for the pose and the overlays at t; camera is
    (azimuth_deg, elevation_deg, distance_m, lookat or None = follow the base)."""
    pose = robot_pose(run, t)
    if pose is None:
        return [], None
    pos, quat, joints, slope = pose
    az, el, dist, lookat = camera
    if lookat is None:
        lookat = (pos[0], pos[1], pos[2] - 0.15)
    lines = [f"base {fmt(pos)} {fmt(quat)}", f"slope {slope:.4f}",
             f"camera {fmt(lookat)} {dist:.4f} {az:.4f} {el:.4f}"]
    lines += [f"joint {name} {angle:.6f}" for name, angle in sorted(joints.items())]
    overlay = fig6(run, t) if run.commands is not None else None
    if overlay is not None:
        for a in overlay.arrows:
            if np.linalg.norm(a.end - a.start) < 1e-3:
                continue
            lines.append(f"arrow {fmt(a.start)} {fmt(a.end)} {RADII_M[a.kind]:.4f} "
                         f"{fmt(COLOURS[a.kind])}")
        if overlay.plane is not None:
            p = overlay.plane
            lines.append(f"plane {fmt(p.centre)} {fmt(p.normal)} {p.half_x_m:.4f} "
                         f"{p.half_y_m:.4f} {fmt(COLOURS['plane'])}")
    return lines, overlay
