#!/usr/bin/env python3
"""Firmware update: the power-cut sweep (hil_sim/emu/update/update_sweep.cpp) and the
bootloader's size.

update.seconds_per_foot: virtual time of one foot's uncut update (begin to the new image
confirmed: erase, 48-byte chunks two in flight at the bus's rates, verification, install by
the bootloader's journalled swap, boot, confirm; _from_bootloader: the same for a foot stuck
in its bootloader). update.cut_sweep_cuts / _bricked /
_not_updatable: the sweep's cuts (target >= 1000) over transfer, install, first boot, revert
and the update of a foot stuck in its bootloader (erased application slot), and the feet
that afterwards answered neither from a valid image nor from the bootloader (target 0) or
took no update again (0).
update.boot_flash_bytes / update.boot_ram_bytes: boot.elf text + data and data + bss + stack.
`make soak` runs the same (--cuts, default 1000; SF_UPDATE_SWEEP_CUTS for make bench).
Reads $SF_NATIVE / $SF_CROSS (default build/native, build/firmware).
"""
import argparse
import json
import os
import pathlib
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tests" / "hil"))
from update_support import erase_application, release  # noqa: E402


def emit(name, value, unit, **extra):
    print(json.dumps({"name": name, "value": value, "unit": unit, **extra}), flush=True)


def boot_size(cross):
    out = subprocess.run(["arm-none-eabi-size", "-A", str(cross / "boot.elf")], capture_output=True, text=True,
                         check=True).stdout
    sizes = {parts[0]: int(parts[1]) for parts in (line.split() for line in out.splitlines()) if len(parts) >= 3
             and parts[1].isdigit()}
    flash = sum(sizes.get(s, 0) for s in (".isr_vector", ".text", ".ARM.exidx", ".data"))
    ram = sum(sizes.get(s, 0) for s in (".data", ".bss", ".stack"))
    return flash, ram


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--cuts", type=int, default=int(os.environ.get("SF_UPDATE_SWEEP_CUTS", 1000)))
    args = p.parse_args()
    native = pathlib.Path(os.environ.get("SF_NATIVE", ROOT / "build" / "native"))
    cross = pathlib.Path(os.environ.get("SF_CROSS", ROOT / "build" / "firmware"))
    flash_bytes, ram_bytes = boot_size(cross)
    emit("update.boot_flash_bytes", flash_bytes, "B", target="<= 32768 (its flash region)")
    emit("update.boot_ram_bytes", ram_bytes, "B")
    with tempfile.TemporaryDirectory() as tmp:
        tmp = pathlib.Path(tmp)
        old, new = tmp / "old.img", tmp / "new.img"
        flash = [sys.executable, str(ROOT / "tools" / "flash")]
        subprocess.run([*flash, str(cross / "foot.elf"), "--image", str(old), "--node", "LF"], check=True,
                       capture_output=True)
        subprocess.run([*flash, str(release(cross, tmp / "release", 0x000101)), "--image", str(new), "--node", "LF"],
                       check=True, capture_output=True)
        stuck = erase_application(old, tmp / "stuck.img")
        proc = subprocess.run([str(native / "hil_sim" / "emu" / "sf_update_sweep"), "--old", str(old), "--new",
                               str(new), "--stuck", str(stuck), "--cuts", str(args.cuts), "--json",
                               str(tmp / "sweep.json")],
                              capture_output=True, text=True)
        sys.stderr.write(proc.stdout + proc.stderr)
        result = json.loads((tmp / "sweep.json").read_text())
    emit("update.seconds_per_foot", round(result["update_s"], 3), "s (virtual)")
    emit("update.seconds_per_foot_from_bootloader", round(result["boot_update_s"], 3), "s (virtual)",
         note="a foot stuck in its bootloader (erased slot): the swap moves the new image's pages only")
    emit("update.cut_sweep_cuts", result["cuts"], "cuts", target=">= 1000", phases=result["phases"])
    emit("update.cut_sweep_bricked", result["bricked"], "feet", target="0")
    emit("update.cut_sweep_not_updatable", result["not_updatable"], "feet", target="0")
    return proc.returncode


if __name__ == "__main__":
    sys.exit(main())
