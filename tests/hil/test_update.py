"""Firmware updates on a running bench (passive mode: the bench holds the joints) with
tools/sf_update over the bench's foot bus socket, all in one bench run (one start-up, one
realtime run: the update tests' share of make test):

- RH's application slot is erased (a foot whose flash lost its image): its bootloader finds
  nothing to start and answers on the bus instead (Heartbeat ImagePhase bootloader, its own
  version and build ID: the CRC-32 of boot.bin) and refuses bad images with their codes.
- LF refuses a bad image too (its application), the old image keeps running.
- A transfer to RH is cut short (the tool killed, as a host that crashed); then
  `sf_update --node all --resume` updates LF (the robot keeps standing, RF and LH never stop
  streaming, LF streams until it reboots into the install), RF and LH from the start, and
  continues RH's transfer from the foot's NextOffset; RH's bootloader installs the image with
  its journal, after which RH runs the application and streams FootState.
And the tool's local refusals, each with its exit status."""
import json
import re
import shutil
import signal
import struct
import subprocess
import sys
import time
import zlib

import pytest

from emu_support import decode, read_log
from sf_flash.firmware import load
from update_support import ROOT, UPDATE, erase_application, longest_gap_s, mutated, release, sf_update

SCENARIO = """name: update
seed: 3
duration_s: {duration}
terrain: {{type: flat, friction: 0.8}}
controller: {{mode: passive}}
feet: {{images: {feet}}}
"""
NEW_VERSION = 0x000101  # 0.1.1
FEET = ("LF", "RF", "LH", "RH")


def feet_with_erased_slot(feet_images, folder, node):
    """A copy of the four feet's images, `node`'s application slot erased (bootloader, config kept)."""
    folder.mkdir()
    for n in FEET:
        shutil.copy(feet_images / f"{n}.img", folder / f"{n}.img")
    erase_application(folder / f"{node}.img")
    return folder


def interrupted_transfer(elf, sock, node, fraction):
    """sf_update killed once the foot has acknowledged `fraction` of the image; (percent, bar)."""
    proc = subprocess.Popen([sys.executable, str(UPDATE), str(elf), "--bus", str(sock), "--node", node,
                             "--progress", "bar"], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, cwd=ROOT)
    seen, text = 0, b""
    try:
        deadline = time.monotonic() + 120
        while seen < 100 * fraction and time.monotonic() < deadline:
            ch = proc.stderr.read(1)
            if not ch:
                break
            text += ch
            if text.endswith(b"KiB/s"):  # one bar line complete: "RH [###...]  30 % ... KiB/s"
                seen = int(re.findall(rb"\] +(\d+) %", text)[-1])
    finally:
        proc.send_signal(signal.SIGKILL)
        proc.wait(timeout=10)
    return seen, text.decode(errors="replace").rsplit("\r", 1)[-1]


def test_updates_on_a_standing_bench(hil_sim, feet_images, firmware_build, tmp_path):
    feet = feet_with_erased_slot(feet_images, tmp_path / "feet", "RH")
    new = release(firmware_build, tmp_path / "release", NEW_VERSION)
    size = len(load(new).image)
    boot_id = zlib.crc32(load(firmware_build / "boot.elf", check_descriptor=False).image)
    scenario = tmp_path / "update.yaml"
    scenario.write_text(SCENARIO.format(duration=50.0, feet=feet))
    out = tmp_path / "out"
    bench = subprocess.Popen([str(hil_sim), "--scenario", str(scenario), "--out", str(out), "--realtime"],
                             stderr=subprocess.PIPE, text=True)
    try:
        sock = out / "foot_bus.sock"
        for _ in range(200):
            if sock.exists():
                break
            time.sleep(0.05)
        # Bad images the tool is told not to check: the feet refuse them, the application
        # (LF) as the bootloader (RH), each with its code; nothing they run is touched.
        refusals = [(node, what, sf_update(mutated(new, tmp_path / f"{node}_{what}", what), "--bus", sock,
                                           "--node", node, "--progress", "none", "--no-local-check", timeout=120))
                    for node, what in (("LF", "board"), ("RH", "crc"))]
        percent, bar = interrupted_transfer(new, sock, "RH", 0.3)
        upd = sf_update(new, "--bus", sock, "--node", "all", "--resume", "--progress", "none", timeout=180)
        _, stderr = bench.communicate(timeout=120)
    finally:
        if bench.poll() is None:
            bench.kill()
    print(*(r.stdout + r.stderr for _n, _w, r in refusals), bar, upd.stdout, upd.stderr, sep="\n")
    in_boot = f"RH: running version 0.1.0, build 0x{boot_id:08X}, image bootloader"
    for node, what, r in refusals:
        status, name = {"board": (17, "wrong_board"), "crc": (21, "image_crc")}[what]
        assert r.returncode == status, r.stdout + r.stderr
        assert f"{node}: refused ({name})" in r.stderr
        assert (in_boot if node == "RH" else "LF: running version 0.1.0") in r.stdout
    assert 30 <= percent < 100, bar
    assert upd.returncode == 0, upd.stdout + upd.stderr
    assert "LF: running version 0.1.0" in upd.stdout  # after the refusal: the old image still runs
    assert in_boot in upd.stdout  # after the refusals and the cut transfer: still the bootloader
    sent = {n: (int(a), int(b)) for n, a, b in re.findall(r"(\w\w): sent (\d+) bytes from offset (\d+)", upd.stdout)}
    assert set(sent) == set(FEET), upd.stdout
    assert all(sent[n] == (size, 0) for n in ("LF", "RF", "LH"))  # nothing to resume: from 0
    assert sent["RH"][1] > 0 and sum(sent["RH"]) == size  # resumed from the foot's NextOffset
    for node in FEET:
        assert re.search(rf"{node}: updated: version 0.1.1, build 0x[0-9A-F]+, image confirmed", upd.stdout)
    assert bench.returncode == 0, stderr  # stood
    summary = json.loads((out / "summary.json").read_text())
    assert not summary["fell"]
    end = summary["sim_time_s"]
    frames = decode(read_log(out / "foot_bus.log"), check_counter=False)

    def times(name):
        return [t for t, n, _v in frames if n == name]

    def beats(node):
        return [(t, v) for t, n, v in frames if n == f"Heartbeat_{node}"]

    # LF: streams through the transfer and the verification, then reboots into the bootloader
    updates = [(t, v) for t, n, v in frames if n == "FwUpdateStatus_LF"]
    begin_s = updates[0][0]
    installing_s = next(t for t, v in updates if v["State"] == 6)
    assert longest_gap_s(times("FootState_LF"), begin_s, installing_s) <= 0.010
    lf_back_s = next(t for t, v in beats("LF") if t > installing_s and v["ImagePhase"] == 3)
    for node in ("RF", "LH"):  # never stopped streaming while LF was updated
        assert longest_gap_s(times(f"FootState_{node}"), 1.0, lf_back_s) <= 0.010, node
    # RH: the bootloader (no FootState), then the new application streaming
    rh = beats("RH")
    assert rh[0][1]["ImagePhase"] == 6 and rh[0][1]["BuildId"] == boot_id
    boot_until_s = max(t for t, v in rh if v["ImagePhase"] == 6)
    rh_states = times("FootState_RH")
    assert rh_states and min(rh_states) > boot_until_s
    assert longest_gap_s(rh_states, min(rh_states), end) <= 0.010
    for node in FEET:
        last = beats(node)[-1][1]
        assert (last["FwVersionMajor"], last["FwVersionMinor"], last["FwVersionPatch"], last["ImagePhase"]) == \
            (0, 1, 1, 3), node
    print(f"LF: begin {begin_s:.2f} s, install {installing_s:.2f} s, confirmed {lf_back_s:.2f} s; RH: bootloader "
          f"until {boot_until_s:.2f} s, application streaming from {min(rh_states):.2f} s (of {end:.1f} s virtual)")


@pytest.mark.parametrize("mutate,status,message", [
    ("board", 17, "refused (wrong_board)"),
    ("crc", 21, "refused (image_crc)"),
    ("bootloader", 19, "refused (not_application)"),
])
def test_refusals_have_their_own_exit_status(firmware_build, tmp_path, mutate, status, message):
    """Checked before anything is sent (the foot makes the same checks: firmware_test_update)."""
    elf = release(firmware_build, tmp_path / "r", NEW_VERSION)
    if mutate == "bootloader":
        elf = tmp_path / "r" / "boot.elf"
    else:
        data = bytearray(elf.read_bytes())
        at = data.find(struct.pack("<I", 0x4D494653))
        struct.pack_into("<I", data, at + (0x08 if mutate == "board" else 0x14), 0x12345678)
        elf.write_bytes(data)
    upd = sf_update(elf, "--bus", tmp_path / "none.sock", "--node", "LF")
    assert upd.returncode == status, upd.stderr
    assert message in upd.stderr
