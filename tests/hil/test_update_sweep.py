"""Power-cut sweep of a firmware update on one emulated foot (hil_sim/emu/update/
update_sweep.cpp): cuts spread over transfer, install, first boot and revert, and over the
update of a foot stuck in its bootloader (erased application slot); after each the foot boots
a valid image (old or new) or is in its bootloader, answering, and can be updated again.
make test runs 25 cuts; the full sweep (1000 cuts) runs in `make soak` and `make bench`
(update.cut_sweep_*)."""
import json
import subprocess

from emu_support import flash
from update_support import erase_application, release

CUTS = 25  # 5 per phase: ~20 s


def test_power_cuts_brick_no_foot(native_build, firmware_build, tmp_path):

    old, new = tmp_path / "old.img", tmp_path / "new.img"
    flash(firmware_build / "foot.elf", old, "LF")
    flash(release(firmware_build, tmp_path / "release", 0x000101), new, "LF")
    stuck = erase_application(old, tmp_path / "stuck.img")
    out = tmp_path / "sweep.json"
    proc = subprocess.run([str(native_build / "hil_sim" / "emu" / "sf_update_sweep"), "--old", old, "--new", new,
                           "--stuck", stuck, "--cuts", str(CUTS), "--json", out], capture_output=True, text=True,
                          timeout=600)
    print(proc.stdout)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    result = json.loads(out.read_text())
    assert result["cuts"] == CUTS and result["bricked"] == 0 and result["not_updatable"] == 0
    phases = result["phases"]
    assert set(phases) == {"transfer", "install", "first_boot", "revert", "bootloader"}
    assert all(p["in_bootloader"] == 0 for n, p in phases.items() if n != "bootloader")  # a valid image runs
    assert phases["transfer"]["ran_old"] == phases["transfer"]["cuts"]   # nothing installed yet
    assert phases["revert"]["ran_old"] == phases["revert"]["cuts"]       # the old image is back
    boot = phases["bootloader"]  # nothing to go back to: the new image, or still the bootloader
    assert boot["ran_old"] == 0 and boot["ran_new"] + boot["in_bootloader"] == boot["cuts"] > 0
    assert all(p["updatable"] == p["cuts"] for p in phases.values())
