"""Closed-loop walking runs for the HIL tests: the bench on a scenario (real firmware on four
emulated feet), footd in lockstep with a scripted velocity profile, and the figures a test
asserts on, computed from the bench's truth.csv (simulator truth, never seen by footd)."""
import csv
import json
import math
import pathlib
import subprocess
import time

from sf_paper.walking import FALL_HEIGHT_M, FALL_SINK_M, FALL_TILT_DEG
from sf_protocol.generated import FEET as LEGS  # leg order

ROOT = pathlib.Path(__file__).resolve().parents[2]

TRUTH_PERIOD_S = 0.0025  # truth.csv's row period (one control tick)
BASE_NOISE = ("robot_bus:\n  base_noise: {position_m: 0.0005, orientation_rad: 0.001, "
              "linear_velocity_mps: 0.005, angular_velocity_radps: 0.005}\n")


def scenario_text(name, duration_s, terrain, start="", seed=1):
    """A host-controlled scenario (YAML text) on the given terrain mapping."""
    text = (f"name: {name}\nseed: {seed}\nduration_s: {duration_s}\nterrain: {terrain}\n"
            "controller: {mode: host, host_timeout_s: 20, kd_nms_per_rad: 8}\n" + BASE_NOISE)
    return text + (f"start: {start}\n" if start else "")


def profile_yaml(segments):
    """footd's locomotion.profile from (t_s, ramp_s, vx, vy, wz[, walk]) tuples."""
    rows = []
    for s in segments:
        t, ramp, vx, vy, wz = s[:5]
        walk = s[5] if len(s) > 5 else True
        rows.append(f"    - {{t_s: {t}, ramp_s: {ramp}, vx_mps: {vx}, vy_mps: {vy}, wz_radps: {wz}, "
                    f"walk: {'true' if walk else 'false'}}}")
    return "  profile:\n" + "\n".join(rows) + "\n"


def start_bench(hil_sim, scenario_path, out, feet_images, extra=()):
    """Starts hil_sim on a scenario file and waits until its bus sockets are open."""
    bench = subprocess.Popen([str(hil_sim), "--scenario", str(scenario_path), "--out", str(out),
                              "--feet", str(feet_images), "--quiet", *extra],
                             stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 60
    while not (out / "robot_bus.sock").exists():
        assert bench.poll() is None, bench.stderr.read()
        assert time.monotonic() < deadline, "the bench never opened its sockets"
        time.sleep(0.05)
    return bench


def controller_yaml(mode, extra=""):
    """footd's controller section: the mode and any further keys (YAML flow text)."""
    return f"controller: {{mode: {mode}{', ' + extra if extra else ''}}}\n"


def run_walk(hil_sim, native_build, feet_images, tmp_path, scenario, mode, segments, extra_footd="",
             extra_controller=""):
    """Runs bench + footd; returns (footd process, bench process, summary, truth rows)."""
    path = tmp_path / "scenario.yaml"
    path.write_text(scenario)
    out = tmp_path / "out"
    bench = start_bench(hil_sim, path, out, feet_images)
    config = tmp_path / "footd.yaml"
    config.write_text(f"links: {{bench_dir: {out}}}\n{controller_yaml(mode, extra_controller)}"
                      "locomotion:\n" + profile_yaml(segments) + extra_footd)
    footd = subprocess.run([str(native_build / "host" / "footd"), "--config", str(config)],
                           capture_output=True, text=True, timeout=900)
    bench.wait(timeout=120)
    summary = json.loads((out / "summary.json").read_text())
    return footd, bench, summary, read_truth(out / "truth.csv")


def assert_walked(footd, summary, rows):
    """The walk's common checks (footd exit 0, no fall after 0.5 s, no failed solve); returns
    footd's last health line."""
    assert footd.returncode == 0, footd.stderr[-3000:]
    assert fall_reason(rows, after_s=0.5) is None, fall_reason(rows, after_s=0.5)
    assert not summary["fell"], summary
    health_line = health(footd.stderr)
    assert health_line["failed_solves"] == 0, health_line
    return health_line


def read_truth(path):
    """Base pose per row: t, x, y, z, roll, pitch, yaw (rad)."""
    rows = []
    with open(path, newline="") as f:
        for r in csv.DictReader(f):
            qw, qx, qy, qz = (float(r[k]) for k in ("base_qw", "base_qx", "base_qy", "base_qz"))
            roll = math.atan2(2 * (qw * qx + qy * qz), 1 - 2 * (qx * qx + qy * qy))
            pitch = math.asin(max(-1.0, min(1.0, 2 * (qw * qy - qz * qx))))
            yaw = math.atan2(2 * (qw * qz + qx * qy), 1 - 2 * (qy * qy + qz * qz))
            rows.append((float(r["t_s"]), float(r["base_x_m"]), float(r["base_y_m"]),
                         float(r["base_z_m"]), roll, pitch, yaw))
    return rows


def fall_reason(rows, ground_z=0.0, after_s=0.0):
    """The first fall (sf_paper.walking's FALL_*: base below FALL_HEIGHT_M above ground_z,
    |roll| or |pitch| over FALL_TILT_DEG, or the base FALL_SINK_M below its start)."""
    z0 = rows[0][3] if rows else 0.0
    tilt_rad = math.radians(FALL_TILT_DEG)
    for t, _, _, z, roll, pitch, _ in rows:
        if t < after_s:
            continue
        if z - ground_z < FALL_HEIGHT_M:
            return f"base height {z - ground_z:.3f} m at t = {t:.2f} s"
        if z - z0 < -FALL_SINK_M:
            return f"base {z0 - z:.3f} m below its start at t = {t:.2f} s"
        if abs(roll) > tilt_rad or abs(pitch) > tilt_rad:
            return f"roll {math.degrees(roll):.1f} / pitch {math.degrees(pitch):.1f} deg at t = {t:.2f} s"
    return None


def at(rows, t_s):
    """The row nearest to t_s."""
    return min(rows, key=lambda r: abs(r[0] - t_s))


def health(footd_stderr):
    """footd's last health line as a dict."""
    line = [l for l in footd_stderr.splitlines() if " health {" in l][-1]
    return json.loads(line[line.index("{"):])


def slip_detection(out, after_s, p_slip=0.5, slide_mps=0.05):
    """The contact estimator's slip evidence against the bench's truth, per stance tick after
    after_s (footd and truth both in contact): (precision, recall, true slide ticks) of
    "p_slip > p_slip" (host_estimate.csv, foot-sensor variant) for "the contact patch slides
    faster than slide_mps" (truth.csv)."""
    def by_time(name):
        with open(out / name, newline="") as f:
            return {round(float(r["t_s"]), 4): r for r in csv.DictReader(f)}
    estimate, commands, truth = by_time("host_estimate.csv"), by_time("host_commands.csv"), by_time("truth.csv")
    true_pos = false_pos = false_neg = 0
    for t, e in estimate.items():
        tr = truth.get(round(round(t / TRUTH_PERIOD_S) * TRUTH_PERIOD_S, 4))  # the physics step it saw
        h = commands.get(t)
        if t < after_s or tr is None or h is None:
            continue
        for leg in LEGS:
            if h[f"{leg}_contact"] != "1" or tr[f"{leg}_contact"] != "1":
                continue
            said = float(e[f"{leg}_fs_p_slip"]) > p_slip
            slid = float(tr[f"{leg}_slip_mps"]) > slide_mps
            true_pos += said and slid
            false_pos += said and not slid
            false_neg += slid and not said
    return (true_pos / max(1, true_pos + false_pos), true_pos / max(1, true_pos + false_neg),
            true_pos + false_neg)


# The slip evidence's floor on a walk (precision / recall per stance tick). Measured, seeds 1-6,
# with the stance feet's contact damping (locomotion.reactive.contact_damping_per_s): V planks
# terrain-aware 0.40-0.43 / 0.76-0.78, standard 0.51-0.64 / 0.80-0.92, tube terrain-aware
# 0.44-0.59 / 0.95-0.98, standard 0.30-0.34 / 0.95-0.96. Without the damping the standard tube
# walk read 0.55-0.56 / 0.97: the damping cut its true sliding ticks from ~1650 to ~950 while
# the estimator's false calls (the ankle centre moving as the sole rolls on the curved floor)
# rose from ~1300 to ~2000. Against the mean of the other stance feet it was 0.21 on the V
# planks, 0.05 trotting on flat ground.
SLIP_PRECISION_MIN, SLIP_RECALL_MIN = 0.25, 0.7


def assert_slip_evidence(out, after_s):
    """Most stance ticks the contact estimator calls slipping slide, and most slides are seen."""
    precision, recall, slides = slip_detection(out, after_s)
    assert slides > 100, f"only {slides} stance ticks slide: nothing to judge the slip evidence on"
    assert precision >= SLIP_PRECISION_MIN and recall >= SLIP_RECALL_MIN, (
        f"slip evidence per stance tick: precision {precision:.2f}, recall {recall:.2f} over {slides} sliding ticks")
