"""sf_emu_run, the standalone runner: candump log format, scripted motion (tilt ramp,
impacts) as the real firmware reports it, and clear errors for bad arguments."""
import re
import subprocess

import pytest

import emu_support as emu

LINE = re.compile(r"^\(\d+\.\d{6}\) can0 [0-9A-F]{3}##[0-9A-F]([0-9A-F]{2})*$")


@pytest.fixture(scope="module")
def image(tmp_path_factory):
    if not emu.FOOT_ELF.exists() or not emu.RUNNER.exists():
        pytest.fail(f"{emu.FOOT_ELF} or {emu.RUNNER} not built (make build)")
    path = tmp_path_factory.mktemp("runner") / "lf.img"
    emu.flash(emu.FOOT_ELF, path, "LF")
    return path


def test_candump_lines(image, tmp_path):
    emu.run([image], 0.3, tmp_path / "a.log")
    lines = (tmp_path / "a.log").read_text().splitlines()
    assert lines and all(LINE.match(line) for line in lines), lines[:3]
    stamps = [float(line[1:line.index(")")]) for line in lines]
    assert stamps == sorted(stamps)


def test_tilt_ramp_is_followed(image, tmp_path):
    frames, _ = emu.run([image], 3.5, tmp_path / "ramp.log", "--scenario", "tilt_ramp", "--roll-deg", 20,
                        "--pitch-deg", -10, "--ramp-s", 2.0)
    states = [(t, v) for t, n, v in emu.decode(frames) if n == "FootState_LF"]
    def at(t0):
        return min(states, key=lambda s: abs(s[0] - t0))[1]
    roll, pitch = emu.roll_pitch_deg(at(1.5))
    assert abs(roll - 15.0) < 1.5 and abs(pitch + 7.5) < 1.5  # mid-ramp: tracking with little lag
    roll, pitch = emu.roll_pitch_deg(at(3.4))
    assert abs(roll - 20.0) < 0.5 and abs(pitch + 10.0) < 0.5


def test_impacts_show_as_force_peaks(image, tmp_path):
    frames, _ = emu.run([image], 2.0, tmp_path / "imp.log", "--scenario", "impacts", "--load-n", 200,
                        "--impact-n", 400, "--impact-period-s", 0.5)
    states = [(t, v["Force_Z"]) for t, n, v in emu.decode(frames) if n == "FootState_LF" and t > 0.6]
    peaks = [max(f for t, f in states if k * 0.5 <= t < k * 0.5 + 0.05) for k in (2, 3)]
    quiet = [f for t, f in states if (t % 0.5) > 0.3]
    assert all(p > 450 for p in peaks), peaks
    assert all(abs(f - 200.0) < 10.0 for f in quiet)


@pytest.mark.parametrize("args, message", [
    (["--scenario", "cartwheel"], "unknown scenario"),
    (["--fault", "sole_who_am_i"], "needs =VALUE"),
    (["--fault", "XX:reset"], "node must be"),
    (["--send", "0.1 FFFF#00"], "identifier"),
    (["--quantum-us", "500"], "quantum"),
])
def test_bad_arguments_are_named(image, args, message):
    proc = subprocess.run([str(emu.RUNNER), "--image", str(image), "--duration-s", "0.01", *args],
                          capture_output=True, text=True)
    assert proc.returncode != 0
    assert message in proc.stderr + proc.stdout, proc.stderr


def test_four_feet_need_four_node_ids(image):
    proc = subprocess.run([str(emu.RUNNER), *sum((["--image", str(image)] for _ in range(4)), []),
                           "--duration-s", "0.01"], capture_output=True, text=True)
    assert proc.returncode != 0 and "both node 1" in proc.stderr
