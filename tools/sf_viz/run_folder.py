"""A finished bench run folder, read for replay: what is there, what is missing, what is cut.

Files (hil_sim/README.md, host/README.md "Command log"):
  truth.csv          400 Hz simulator truth: base pose, per foot contact, normal, wrench, ankle
  robot_bus.log      candump -L: JointState (joint angles), BaseState, torque commands, lockstep
  foot_bus.log       candump -L: FootState, Heartbeat, commands
  host_commands.csv  footd's per-tick log: contact set, normals used, commanded and measured
                     forces, plane fit
  summary.json       the bench's summary (fell, scenario file, buses)

Nothing here raises on a bad folder: every problem becomes one line in ``RunFolder.problems``
("missing ...", "cut ...") and the data that exists is returned.
"""
import csv
import json
import math
import pathlib

import numpy as np

from sf_protocol import FEET, Codec, FrameError, split_id
from sf_protocol.generated import JointState
from sf_analysis.estimation import base_source, frame_alignment

LEGS = FEET  # leg order of the protocol
JOINTS = ("HAA", "HFE", "KFE")


def read_candump(path, problems):
    """(t_s, can_id, data) of every well-formed line of a candump -L log; a malformed line
    (a log cut in the middle of a line) is counted into ``problems``."""
    frames, bad = [], 0
    with open(path, "r", errors="replace") as f:
        for line in f:
            try:
                if not line.endswith("\n"):
                    raise ValueError("the last line is cut")
                stamp, _iface, frame = line.split()
                t = float(stamp.strip("()"))
                if "##" in frame:
                    ident, payload = frame.split("##")
                    payload = payload[1:]  # the FD flags nibble
                else:
                    ident, payload = frame.split("#")
                frames.append((t, int(ident, 16), bytes.fromhex(payload)))
            except ValueError:
                bad += 1
    if bad:
        problems.append(f"cut or malformed: {bad} line(s) of {path.name} skipped")
    return frames


def read_csv_columns(path, problems, numeric_skip=()):
    """Columns of a CSV file with a header as {name: np.array}. Rows with the wrong number of
    fields (a file cut mid-row) are dropped and reported; text columns stay strings."""
    text = path.read_text(errors="replace")
    lines = text.split("\n")
    cut = 0
    if lines and lines[-1] == "":
        lines.pop()
    elif lines:
        lines.pop()  # no newline at the end: the last row was being written
        cut = 1
    rows = list(csv.reader(lines))
    if not rows:
        problems.append(f"empty: {path.name} has no header")
        return {}
    header, body = rows[0], rows[1:]
    good = [r for r in body if len(r) == len(header)]
    cut += len(body) - len(good)
    if cut:
        problems.append(f"cut: {cut} incomplete row(s) of {path.name} skipped")
    cols = {}
    for k, name in enumerate(header):
        values = [r[k] for r in good]
        if name in numeric_skip:
            cols[name] = np.asarray(values)
            continue
        try:
            cols[name] = np.asarray([float(v) for v in values], dtype=float)
        except ValueError:
            cols[name] = np.asarray(values)
    return cols


class RunFolder:
    """Loads what exists of one run folder. Attributes are None where a file is missing."""

    def __init__(self, folder, scenario=None):
        self.path = pathlib.Path(folder)
        self.problems = []
        self.truth = self.commands = self.joints = self.summary = None
        if not self.path.is_dir():
            self.problems.append(f"missing: run folder {self.path} does not exist")
            self.scenario = None
            return
        self.summary = self._json("summary.json")
        self.truth = self._csv("truth.csv", "simulator truth (robot pose)")
        self.commands = self._csv("host_commands.csv", "footd command log (overlays)",
                                  text=("phase", "mode", "plane_status"))
        self.joints = self._joint_states()
        self.to_world = self._estimate_frame()
        self.scenario = self._scenario(scenario)
        if self.summary and self.summary.get("fell"):
            self.problems.append("the robot fell in this run (summary.json: fell = true)")

    # --- loading ---------------------------------------------------------------------------
    def _file(self, name, what):
        p = self.path / name
        if not p.is_file():
            self.problems.append(f"missing: {name} ({what})")
            return None
        return p

    def _json(self, name):
        p = self._file(name, "bench summary")
        if p is None:
            return None
        try:
            return json.loads(p.read_text())
        except (ValueError, OSError) as err:
            self.problems.append(f"unreadable: {name} ({err})")
            return None

    def _csv(self, name, what, text=()):
        p = self._file(name, what)
        if p is None:
            return None
        cols = read_csv_columns(p, self.problems, numeric_skip=text)
        if not cols or len(next(iter(cols.values()))) == 0:
            self.problems.append(f"empty: {name} has no complete row")
            return None
        return cols

    def _estimate_frame(self):
        """(R, t) from footd's world frame W to the simulator's: footd runs on its own state
        estimate, whose W starts at the base with yaw zero (identity for older runs and for
        footd on the bench's base state; host_estimate.csv is optional)."""
        p = self.path / "host_estimate.csv"
        if self.truth is None or not p.is_file():
            return np.eye(3), np.zeros(3)
        est = read_csv_columns(p, self.problems)
        if not est:
            return np.eye(3), np.zeros(3)
        return frame_alignment(est, self.truth, base_source(self.path))

    def _joint_states(self):
        """Joint angles from the robot bus's JointState frames: {"t": (n,), "LF_HAA": (n,), ...}."""
        p = self._file("robot_bus.log", "robot bus: joint angles")
        if p is None:
            return None
        codec = Codec()
        series = {leg: ([], []) for leg in LEGS}
        for t, can_id, data in read_candump(p, self.problems):
            if split_id(can_id)[0] == JointState.TYPE:
                try:
                    name, v = codec.decode(can_id, data, check_counter=False)
                except FrameError:
                    continue
                leg = name.split("_")[1]
                series[leg][0].append(t)
                series[leg][1].append([v[f"Position_{j}"] for j in JOINTS])
        if not all(series[leg][0] for leg in LEGS):
            self.problems.append("missing: JointState frames of some legs in robot_bus.log")
            return None
        out = {}
        for leg in LEGS:
            ts, q = np.asarray(series[leg][0]), np.asarray(series[leg][1])
            out[f"{leg}_t"] = ts
            for k, j in enumerate(JOINTS):
                out[f"{leg}_{j}"] = q[:, k]
        return out

    def _scenario(self, given):
        if given:
            p = pathlib.Path(given)
            if p.is_file():
                return p
            self.problems.append(f"missing: scenario file {p}")
            return None
        candidates = []
        if self.summary and self.summary.get("scenario_file"):
            sf = pathlib.Path(self.summary["scenario_file"])
            candidates += [sf, pathlib.Path(__file__).resolve().parents[2] / sf]
        candidates.append(self.path.parent / f"{self.path.name}.scenario.yaml")
        for c in candidates:
            if c.is_file():
                return c
        self.problems.append("missing: the scenario file (summary.json's scenario_file, "
                             f"{self.path.name}.scenario.yaml beside the folder, or --scenario)")
        return None

    # --- queries ---------------------------------------------------------------------------
    def time_range(self):
        """(first, last) simulated time of the truth rows, or None."""
        if self.truth is None:
            return None
        return float(self.truth["t_s"][0]), float(self.truth["t_s"][-1])

    def truth_row(self, t):
        """Index of the last truth row at or before t."""
        ts = self.truth["t_s"]
        return max(0, int(np.searchsorted(ts, t + 1e-9, side="right")) - 1)

    def joint_angles(self, t):
        """{"LF_HAA": rad, ...} from the last JointState at or before t (empty without them)."""
        if self.joints is None:
            return {}
        out = {}
        for leg in LEGS:
            ts = self.joints[f"{leg}_t"]
            i = max(0, int(np.searchsorted(ts, t + 1e-9, side="right")) - 1)
            for j in JOINTS:
                out[f"{leg}_{j}"] = float(self.joints[f"{leg}_{j}"][i])
        return out

    def command_row(self, t):
        """Index of the footd tick at or before t, or None (no log, or t before its first)."""
        if self.commands is None:
            return None
        ts = self.commands["t_s"]
        i = int(np.searchsorted(ts, t + 1e-9, side="right")) - 1
        return i if i >= 0 else None


def vec(cols, prefix, i, names=("x", "y", "z")):
    """A 3-vector out of three columns prefix+name at row i (NaN-safe)."""
    return np.array([cols[f"{prefix}{n}"][i] for n in names], dtype=float)


def finite(v):
    return v is not None and all(math.isfinite(x) for x in v)
