"""Lockstep with a host over the robot bus, through the python-can `sfbench` interface."""
import json
import subprocess
import sys
import time

import can
import pytest

from sf_protocol.codec import Codec

HOST_SCENARIO = """name: lockstep
seed: 2
duration_s: {duration}
terrain: {{type: flat}}
controller: {{mode: host, host_timeout_s: {timeout}, kd_nms_per_rad: 8}}
"""


def start(hil_sim, tmp_path, text, extra=()):
    scenario = tmp_path / "s.yaml"
    scenario.write_text(text)
    out = tmp_path / "out"
    proc = subprocess.Popen([str(hil_sim), "--scenario", str(scenario), "--out", str(out), *extra],
                            stderr=subprocess.PIPE, text=True)
    return proc, out


def test_host_in_lockstep_drives_the_joints(hil_sim, tmp_path):
    """A minimal host: per LockstepSync, damping-mode commands for all legs, then Done."""
    proc, out = start(hil_sim, tmp_path, HOST_SCENARIO.format(duration=0.25, timeout=10))
    codec, counters, ticks = Codec(), {}, []

    def send(bus, name, values):
        msg = codec.message(name)
        counters[name] = (counters.get(name, -1) + 1) & 0xFF
        bus.send(can.Message(arbitration_id=msg.frame_id, is_fd=True, bitrate_switch=True,
                             is_extended_id=False, data=codec.encode(name, values, counters[name])))

    with can.Bus(interface="sfbench", channel=str(out / "robot_bus.sock")) as bus:
        while len(ticks) < 100:
            msg = bus.recv(timeout=10)
            assert msg is not None, "the bench stopped sending"
            name, values = codec.decode(msg.arbitration_id, bytes(msg.data))
            if name != "LockstepSync":
                continue
            tick = int(values["Tick"])
            assert values["SimTime_us"] == pytest.approx(tick * 2500, abs=1000)
            ticks.append(tick)
            for leg in ("LF", "RF", "LH", "RH"):
                send(bus, f"JointTorqueCmd_{leg}", {"Tick": tick, "Mode": 1})
            send(bus, "LockstepDone", {"Tick": tick})
    assert proc.wait(timeout=30) in (0, 1), proc.stderr.read()
    assert ticks == list(range(100))
    summary = json.loads((out / "summary.json").read_text())
    assert summary["mode"] == "host"
    assert summary["torque_commands"] == 400
    assert summary["stale_torque_commands"] == 0
    assert summary["robot_bus_bad_frames"] == 0
    # a robot whose drives only damp sinks: the host's commands, not the PD, were applied
    assert summary["min_base_height_change_m"] < -0.05


def test_a_silent_host_fails_the_run_loudly(hil_sim, tmp_path):
    proc, out = start(hil_sim, tmp_path, HOST_SCENARIO.format(duration=1.0, timeout=0.5))
    with can.Bus(interface="sfbench", channel=str(out / "robot_bus.sock")):
        rc = proc.wait(timeout=30)  # connected, but never answers
    assert rc == 2
    assert "no LockstepDone for tick 0" in proc.stderr.read()
    assert not (out / "summary.json").exists()


def test_can_logger_records_a_running_bench_and_ends_with_it(hil_sim, feet_images, tmp_path):
    """python -m can.logger on both buses records the whole run and exits 0 when the bench ends
    it (robot bus: LockstepEnd, then the close; foot bus: the close), without a traceback."""
    proc, out = start(hil_sim, tmp_path,
                      "name: logged\nduration_s: 3.0\nterrain: {type: flat}\n",
                      ["--realtime", "--feet", str(feet_images)])
    sockets = {bus: out / f"{bus}_bus.sock" for bus in ("robot", "foot")}
    deadline = time.monotonic() + 10
    while not all(s.exists() for s in sockets.values()) and time.monotonic() < deadline:
        time.sleep(0.05)
    loggers = {bus: subprocess.Popen([sys.executable, "-m", "can.logger", "-i", "sfbench", "-c", str(sock),
                                      "--fd", "-f", str(tmp_path / f"{bus}.log")],
                                     stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
               for bus, sock in sockets.items()}
    ends = {bus: (logger.wait(timeout=60), logger.communicate()[1]) for bus, logger in loggers.items()}
    assert proc.wait(timeout=30) == 0
    for bus, (rc, stderr) in ends.items():
        assert rc == 0 and "Traceback" not in stderr, f"{bus} bus logger: exit {rc}\n{stderr[-2000:]}"
    robot = list(can.LogReader(str(tmp_path / "robot.log")))
    # From the moment it connected (late on a loaded machine: this is a wall-clock run) the
    # logger has every frame the bench did not count as lost to it: a wall-clock client that
    # falls behind loses frames (the bench does not wait for it) and the bench counts each one
    # (summary sockets.robot.overflow). Each ID's E2E counter (byte 0) steps by one except
    # where such frames went missing; a repeat reads as 255 lost.
    counters = {}
    for m in robot:
        counters.setdefault(m.arbitration_id, []).append(m.data[0])
    lost = {can_id: sum((b - a - 1) % 256 for a, b in zip(seq, seq[1:])) for can_id, seq in counters.items()}
    overflow = json.loads((out / "summary.json").read_text())["sockets"]["robot"]["overflow"]
    assert sum(lost.values()) <= overflow, ({f"0x{k:03x}": v for k, v in lost.items() if v}, overflow)
    assert len(counters.get(0x200, [])) >= 100, ends["robot"][1][-2000:]  # >= 0.25 s of ticks
    assert {m.arbitration_id for m in robot} >= {0x200, 0x221, 0x232}  # sync, joints, torso IMU
    assert robot[-1].arbitration_id == 0x202  # LockstepEnd: the last frame of the run
    foot = list(can.LogReader(str(tmp_path / "foot.log")))
    assert {m.arbitration_id for m in foot} >= {0x021, 0x022, 0x023, 0x024}


def test_can_viewer_shows_the_feet_of_a_running_bench(hil_sim, feet_images, tmp_path):
    """python -m can.viewer (a curses program) in a real terminal (tmux) on the foot bus; it
    exits 0 when the bench closes the bus at the end of the run."""
    proc, out = start(hil_sim, tmp_path, "name: viewed\nduration_s: 6.0\nterrain: {type: flat}\n",
                      ["--realtime", "--feet", str(feet_images)])
    sock = out / "foot_bus.sock"
    deadline = time.monotonic() + 10
    while not sock.exists() and time.monotonic() < deadline:
        time.sleep(0.05)
    session, status, stderr = f"sfview{proc.pid}", tmp_path / "viewer.status", tmp_path / "viewer.stderr"
    subprocess.run(["tmux", "new-session", "-d", "-s", session, "-x", "160", "-y", "30",
                    f"{sys.executable} -m can.viewer -i sfbench -c {sock} 2>{stderr}; echo $? >{status}"],
                   check=True)
    try:
        time.sleep(3.0)
        screen = subprocess.run(["tmux", "capture-pane", "-p", "-t", session], check=True,
                                capture_output=True, text=True).stdout
        assert proc.wait(timeout=30) == 0
        deadline = time.monotonic() + 10
        while not (status.exists() and status.read_text().strip()) and time.monotonic() < deadline:
            time.sleep(0.1)
    finally:
        subprocess.run(["tmux", "kill-session", "-t", session], check=False)
    assert "Count" in screen and "Data" in screen, screen
    for foot_state_id in ("0x021", "0x022", "0x023", "0x024"):
        assert foot_state_id in screen, screen
    assert status.exists(), "can.viewer still running after the bench ended the run"
    assert status.read_text().strip() == "0" and stderr.read_text() == "", stderr.read_text()
