"""The fault matrix: closed-loop standing runs (bench + footd in lockstep, the real firmware on
four emulated feet, V planks 30/19 deg) with one fault each, judged against the fault-free run
of the same controller and seed.

Each row says what is injected (a scenario ``faults:`` list), which foot must fall back, and
how fast. ``evaluate`` reduces a run to the row's figures and verdict; ``write_table`` writes
``out/faults/fault_matrix.json`` and ``.txt``. The tests are ``tests/hil/test_fault_matrix.py``.
"""
import csv
import dataclasses
import json
import pathlib
import re

from sf_paper.runner import run_closed_loop, scenario_text
from sf_protocol.generated import (BY_ID, NODE_MASK, ContactHint, FootState, Heartbeat, JointState,
                                   JointTorqueCmd, Node, TimeSync, TorsoImu)

ROOT = pathlib.Path(__file__).resolve().parents[2]
OUT = ROOT / "out" / "faults"
FAULT_AT_S = 3.0      # after the settle phase, the WBC's stand-up and the slip anchor (2 s)
DURATION_S = 5.0      # two seconds of the fault and its aftermath
HEIGHT_TOL_M = 0.02   # base height within 2 cm of the fault-free run, at every tick after FAULT_AT_S
# A foot whose data stops is dropped from the sensed normals within the supervisor's design
# bound: stale 3.2 FootState periods after its last frame (8 ms at 400 Hz: footd's
# feet.stale_after_ms default), seen at the next control tick (<= 2.5 ms later), and the last
# frame sent before the fault reaches footd up to one frame's airtime and queueing (< 0.5 ms)
# after the fault starts. (Was 10 ms, below that worst case: it held only for the feet's frame
# phase before the bootloader moved the application's start; measured 10.5-10.6 ms since.)
FALLBACK_S = 0.008 + 0.0025 + 0.0005

# One frame of every message type on either bus during standing (ID, DBC name, bus); a per-foot
# type by its LF instance.
MESSAGE_TYPES = [(i, BY_ID[i][0], BY_ID[i][1].BUS) for i in (
    TimeSync.ID, FootState.id(Node.LF), ContactHint.ID, Heartbeat.id(Node.LF),
    JointTorqueCmd.id(Node.LF), JointState.id(Node.LF), TorsoImu.ID)]
# Every ID of one node / of one per-foot type (a scenario fault's id_mask: the bits that must match).
NODE_ONLY_MASK = NODE_MASK
TYPE_ONLY_MASK = 0x7FF & ~NODE_MASK


@dataclasses.dataclass
class Row:
    """One fault of the matrix."""
    name: str
    what: str
    faults: list
    controllers: tuple = ("terrain_aware",)
    fallback_leg: str = ""          # the foot whose data the fault takes away
    fallback_bound_s: float = None  # assert the fallback within this (None: measured only)
    # The fault outlasts what footd bridges: the row checks that the safe mode (hold, then
    # damping) engages and is left again, and that the robot does not fall; its height
    # difference is measured, not bounded (the drives damp, the robot sags).
    safe_mode: bool = False

    def scenario(self):
        return scenario_text("v_planks_host", duration_s=DURATION_S, faults=self.faults)


T = FAULT_AT_S
ROWS = [
    Row("foot_bus_loss_5pct", "5 % frame loss on the foot bus",
        [{"bus": "foot", "kind": "drop", "probability": 0.05, "start_s": T}],
        controllers=("terrain_aware", "standard")),
    Row("foot_bus_corrupt_5pct", "5 % corrupt frames on the foot bus",
        [{"bus": "foot", "kind": "corrupt", "probability": 0.05, "start_s": T}],
        controllers=("terrain_aware", "standard")),
    Row("one_corrupt_frame_each_type", "one corrupt frame of each message type, both buses",
        [{"bus": bus, "kind": "corrupt", "id": i, "count": 1,
          "start_s": T + 0.1 * k} for k, (i, _, bus) in enumerate(MESSAGE_TYPES)]),
    Row("foot_dropout_50ms", "50 ms dropout of LF (every frame to and from it)",
        [{"bus": "foot", "kind": "drop", "id": int(Node.LF), "id_mask": NODE_ONLY_MASK, "start_s": T, "end_s": T + 0.05}],
        fallback_leg="LF", fallback_bound_s=FALLBACK_S),
    Row("foot_reboot", "LF MCU reboots mid-stance",
        [{"foot": "LF", "kind": "reset", "start_s": T}],
        controllers=("terrain_aware", "standard"), fallback_leg="LF", fallback_bound_s=FALLBACK_S),
    Row("wrong_who_am_i_after_reboot", "LF reboots and its sole IMU answers WHO_AM_I 0x70",
        [{"foot": "LF", "kind": "sole_who_am_i", "value": 0x70, "start_s": T},
         {"foot": "LF", "kind": "reset", "start_s": T}],
        fallback_leg="LF", fallback_bound_s=FALLBACK_S),
    Row("stuck_sole_imu", "LF sole IMU data registers freeze",
        [{"foot": "LF", "kind": "sole_stuck", "start_s": T}], fallback_leg="LF"),
    Row("adc_crc_1pct", "ADC frame CRC errors at 1 % on every foot",
        [{"foot": "all", "kind": "adc_crc", "value": 0.01, "start_s": T}]),
    Row("ft_saturation", "LF strain-gauge ADC saturated for 0.5 s",
        [{"foot": "LF", "kind": "adc_saturated", "start_s": T, "end_s": T + 0.5}]),
    Row("joint_state_loss_20pct", "20 % of the JointState frames lost",
        [{"bus": "robot", "kind": "drop", "id": JointState.id(0), "id_mask": TYPE_ONLY_MASK, "probability": 0.2, "start_s": T}],
        controllers=("terrain_aware", "standard")),
    Row("torso_imu_dropout_50ms", "torso IMU (TorsoImu) lost for 50 ms: the estimate runs on the legs",
        [{"bus": "robot", "kind": "drop", "id": TorsoImu.ID, "start_s": T, "end_s": T + 0.05}]),
    Row("torso_imu_loss_300ms", "torso IMU lost for 300 ms (beyond the 60 ms footd bridges): safe mode",
        [{"bus": "robot", "kind": "drop", "id": TorsoImu.ID, "start_s": T, "end_s": T + 0.3}],
        safe_mode=True),
    Row("foot_bus_off_100ms", "foot bus bus-off for 100 ms",
        [{"bus": "foot", "kind": "bus_off", "start_s": T, "end_s": T + 0.1}],
        controllers=("terrain_aware", "standard"), fallback_leg="LF", fallback_bound_s=FALLBACK_S),
    Row("foot_power_loss_200ms", "LF loses power for 200 ms",
        [{"foot": "LF", "kind": "power_loss", "start_s": T, "end_s": T + 0.2}],
        fallback_leg="LF", fallback_bound_s=FALLBACK_S),
]


def run(row, controller, out_dir, feet):
    """One closed-loop run of the row (or of the fault-free baseline, row None)."""
    text = scenario_text("v_planks_host", duration_s=DURATION_S) if row is None else row.scenario()
    return run_closed_loop(text, out_dir, feet, controller)


def base_heights(out_dir):
    """{t_s: base z} from truth.csv."""
    with open(pathlib.Path(out_dir) / "truth.csv") as f:
        return {round(float(r["t_s"]), 4): float(r["base_z_m"]) for r in csv.DictReader(f)}


_EVENT = re.compile(r"^\[\s*([0-9.]+)\] \w+\s+foot (\w\w): (stale|fault) \((.*)\)$")


def foot_events(footd_log, leg, since_s):
    """[(t_s, kind, reason)] of footd's stale and fault events for one foot after since_s."""
    out = []
    for line in footd_log.splitlines():
        m = _EVENT.match(line)
        if m and m.group(2) == leg and float(m.group(1)) >= since_s:
            out.append((float(m.group(1)), m.group(3), m.group(4)))
    return out


def evaluate(row, controller, fault_run, base_run):
    """The row's figures and verdict for one controller (a dict, one table row)."""
    s, b = fault_run.summary, base_run.summary
    z_fault, z_base = base_heights(fault_run.out), base_heights(base_run.out)
    dz = max((abs(z - z_base[t]) for t, z in z_fault.items() if t >= FAULT_AT_S and t in z_base), default=0.0)
    new_slips = sorted(set(s["verdict"]["slipped_feet"]) - set(b["verdict"]["slipped_feet"]))
    health = fault_run.health
    buses = s["buses"]
    counted = (sum(buses[k][c] for k in ("foot", "robot") for c in ("dropped", "corrupted", "delayed",
                                                                        "bus_off_lost"))
               + s["foot_faults_applied"])
    events = health.get("foot_events", {})
    logged = (health.get("decode_errors", 0) - base_run.health.get("decode_errors", 0) + health.get("bridged_state", 0) + health.get("state_losses", 0)
              + sum(events.get(k, 0) for k in ("stale", "reboots", "recommands", "clear_faults", "counter_reports"))
              + events.get("faults", 0) - base_run.health.get("foot_events", {}).get("faults", 0))
    fallback_s = None
    if row.fallback_leg:
        ev = foot_events(fault_run.footd_log, row.fallback_leg, FAULT_AT_S)
        fallback_s = round(ev[0][0] - FAULT_AT_S, 4) if ev else None
    checks = {
        "footd_ran_to_the_end": fault_run.footd_rc == 0 and "ended the run (complete)" in fault_run.footd_log,
        "stood": not s["fell"] and fault_run.bench_rc == 0,
    }
    if row.safe_mode:
        checks["safe_mode_entered_and_left"] = ("robot state lost" in fault_run.footd_log and
                                                "robot state back" in fault_run.footd_log)
    else:
        checks["height_within_2cm"] = dz <= HEIGHT_TOL_M
        checks["no_new_slip"] = not new_slips
    checks.update({
        "counted": counted > 0,
        "logged": logged > 0,
        "fallback": (fallback_s is not None and (row.fallback_bound_s is None or fallback_s <= row.fallback_bound_s))
        if row.fallback_leg else True,
    })
    return {
        "fault": row.name, "what": row.what, "controller": controller,
        "max_height_diff_m": round(dz, 6), "new_slips": new_slips,
        "degraded_feet": s["verdict"]["degraded_feet"],
        "fallback_leg": row.fallback_leg or None, "fallback_s": fallback_s,
        "fallback_bound_s": row.fallback_bound_s,
        "counted": counted, "logged": logged,
        "failed_solves": health.get("failed_solves"), "damping_ticks": health.get("damping_ticks"),
        "footd_rc": fault_run.footd_rc, "checks": checks, "verdict": "pass" if all(checks.values()) else "FAIL",
    }


def write_table(rows, out=OUT):
    """out/faults/fault_matrix.json (one entry per row and controller) and the same as text."""
    out.mkdir(parents=True, exist_ok=True)
    (out / "fault_matrix.json").write_text(json.dumps(rows, indent=2) + "\n")
    head = f"{'fault':30} {'controller':14} {'dz_mm':>7} {'fallback_ms':>11} {'counted':>8} {'logged':>7} " \
           f"{'damping':>7}  degraded  verdict"
    lines = [head, "-" * len(head)]
    for r in rows:
        fb = "-" if r["fallback_s"] is None else f"{r['fallback_s'] * 1e3:.1f}"
        lines.append(f"{r['fault']:30} {r['controller']:14} {r['max_height_diff_m'] * 1e3:7.2f} {fb:>11} "
                     f"{r['counted']:8} {r['logged']:7} {r['damping_ticks']!s:>7}  "
                     f"{','.join(r['degraded_feet']) or '-':8}  {r['verdict']}")
        if r["verdict"] != "pass":
            lines.append("    failed: " + ", ".join(k for k, v in r["checks"].items() if not v))
    (out / "fault_matrix.txt").write_text("\n".join(lines) + "\n")
    return out / "fault_matrix.json", out / "fault_matrix.txt"
