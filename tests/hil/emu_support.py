"""Helpers of the emulated-MCU tests: flash images with tools/flash, run sf_emu_run, read
its candump log, decode frames with the DBC (E2E checked) and orientations."""
import math
import os
import pathlib
import subprocess
import sys

from sf_protocol import FEET
from sf_protocol.codec import Codec

ROOT = pathlib.Path(__file__).resolve().parents[2]
NATIVE = pathlib.Path(os.environ.get("SF_NATIVE", ROOT / "build" / "native"))
CROSS = pathlib.Path(os.environ.get("SF_CROSS", ROOT / "build" / "firmware"))
RUNNER = NATIVE / "hil_sim" / "emu" / "sf_emu_run"
FOOT_ELF = CROSS / "foot.elf"
PROBE_ELF = NATIVE / "hil_sim" / "emu" / "emu_probe.elf"
FLASH = ROOT / "tools" / "flash"
NODES = FEET  # leg order of the protocol


def flash(elf, image, node="LF", calibration=None, check=True):
    cmd = [sys.executable, str(FLASH), str(elf), "--image", str(image), "--node", node]
    if calibration:
        cmd += ["--calibration", str(calibration)]
    return subprocess.run(cmd, capture_output=True, text=True, check=check, cwd=ROOT)


def run(images, duration_s, log, *args, timeout=300):
    """Runs the emulated feet; returns the parsed log [(t_s, id, data)] and the summary."""
    cmd = [str(RUNNER), "--duration-s", str(duration_s), "--log", str(log), "--summary"]
    for image in images:
        cmd += ["--image", str(image)]
    proc = subprocess.run(cmd + [str(a) for a in args], capture_output=True, text=True, timeout=timeout, cwd=ROOT)
    if proc.returncode != 0:
        raise AssertionError(f"sf_emu_run failed ({proc.returncode}): {proc.stderr}")
    import json
    return read_log(log), json.loads(proc.stdout.strip().splitlines()[-1])


def read_log(path):
    frames = []
    for line in pathlib.Path(path).read_text().splitlines():
        stamp, _iface, frame = line.split()
        ident, data = frame.split("#", 1)
        if data.startswith("#"):
            data = data[2:]  # "##F": CAN FD flags nibble
        frames.append((float(stamp.strip("()")), int(ident, 16), bytes.fromhex(data)))
    return frames


def decode(frames, names_prefix=None, check_counter=True):
    """[(t, name, values)] of every frame in the DBC, E2E (CRC and counter) checked."""
    codec = Codec()
    out = []
    for t, ident, data in frames:
        name, values = codec.decode(ident, data, check_counter=check_counter)
        if names_prefix is None or name.startswith(names_prefix):
            out.append((t, name, values))
    return out


def roll_pitch_deg(values, prefix="Sole"):
    """Roll and pitch of the reported quaternion (foot -> world), from the world vertical
    seen in the foot frame, so that the unobservable yaw does not enter."""
    w, x, y, z = (values[f"{prefix}Quat_{c}"] for c in "WXYZ")
    # third row of R(q): world z in foot coordinates = R^T e_z
    up = (2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y))
    roll = math.degrees(math.atan2(up[1], up[2]))
    pitch = math.degrees(math.atan2(-up[0], math.hypot(up[1], up[2])))
    return roll, pitch
