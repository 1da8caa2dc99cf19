"""tools/teleop in a real terminal (tmux) on a running bench: key presses make ANYmal trot
forward, and the screen shows footd's mode, gait, velocities and feet."""
import pathlib
import socket
import subprocess
import sys
import time

import pytest

import walk_support as ws

ROOT = pathlib.Path(__file__).resolve().parents[2]


def free_udp_port():
    s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    return port


def screen(session):
    return subprocess.run(["tmux", "capture-pane", "-p", "-t", session], check=True,
                          capture_output=True, text=True).stdout


def keys(session, *k):
    subprocess.run(["tmux", "send-keys", "-t", session, *k], check=True)


@pytest.mark.slow
def test_teleop_keys_drive_the_robot(hil_sim, native_build, feet_images, tmp_path):
    port = free_udp_port()
    scenario = tmp_path / "scenario.yaml"
    scenario.write_text(ws.scenario_text("teleop", 14.0, "{type: flat, friction: 0.8}"))
    out = tmp_path / "out"
    bench = ws.start_bench(hil_sim, scenario, out, feet_images, extra=["--realtime"])
    config = tmp_path / "footd.yaml"
    config.write_text(f"links: {{bench_dir: {out}}}\ncommand: {{udp_port: {port}}}\n")
    footd = subprocess.Popen([str(native_build / "host" / "footd"), "--config", str(config)],
                             stderr=subprocess.PIPE, text=True)
    session = f"sfteleop{bench.pid}"
    subprocess.run(["tmux", "new-session", "-d", "-s", session, "-x", "120", "-y", "20",
                    f"{sys.executable} {ROOT / 'tools' / 'teleop'} --port {port}"], check=True)
    try:
        time.sleep(4.0)  # the robot stands up (settle + 2 s)
        first = screen(session)
        keys(session, "t")          # trot
        keys(session, "w", "w", "w")  # 0.3 m/s forward
        time.sleep(5.0)
        walking = screen(session)
        keys(session, "x")
        assert footd.wait(timeout=60) == 0
        assert bench.wait(timeout=60) == 0
    finally:
        subprocess.run(["tmux", "kill-session", "-t", session], check=False)
        for p in (footd, bench):
            if p.poll() is None:
                p.kill()
    assert "mode terrain_aware" in first and "gait stand" in first, first
    assert "gait trot" in walking and "vx +0.30" in walking, walking
    assert "feet  LF" in walking, walking
    rows = ws.read_truth(out / "truth.csv")
    assert ws.fall_reason(rows, after_s=0.5) is None
    moved = rows[-1][1] - ws.at(rows, 4.0)[1]
    assert moved > 0.5, f"the base moved {moved:.2f} m forward"
    log = footd.stderr.read()
    assert "live commands take over" in log, log[-2000:]
