"""Helpers of the update tests: a release of the firmware with another version number (the
same code, its descriptor's version changed and the image stamped again, as a version bump
would build it), and the FootState gaps of a candump log."""
import shutil
import struct
import subprocess
import sys
import pathlib

ROOT = pathlib.Path(__file__).resolve().parents[2]
STAMP = ROOT / "firmware" / "boot" / "stamp_image.py"
UPDATE = ROOT / "tools" / "sf_update"
APP_ADDR, DESC_OFFSET = 0x0800_8000, 0x40
FLASH_ADDR, SLOT_BYTES = 0x0800_0000, 224 * 1024


def release(firmware_build, folder, version):
    """foot.elf (and boot.elf beside it) in folder with the descriptor version `version`."""
    folder.mkdir(parents=True, exist_ok=True)
    elf = folder / "foot.elf"
    shutil.copy(firmware_build / "foot.elf", elf)
    shutil.copy(firmware_build / "boot.elf", folder / "boot.elf")
    data = bytearray(elf.read_bytes())
    phoff, = struct.unpack_from("<I", data, 0x1C)
    phentsize, phnum = struct.unpack_from("<HH", data, 0x2A)
    for i in range(phnum):
        _t, off, _v, paddr, filesz = struct.unpack_from("<IIIII", data, phoff + i * phentsize)
        if paddr == APP_ADDR and filesz:
            struct.pack_into("<I", data, off + DESC_OFFSET + 0x0C, version)
            break
    else:
        raise AssertionError(f"{elf}: no segment at 0x{APP_ADDR:08X}")
    elf.write_bytes(data)
    subprocess.run([sys.executable, str(STAMP), str(elf)], check=True)
    return elf


def erase_application(image, out=None):
    """A target image (tools/flash) with its application slot erased, bootloader and config
    kept: a foot whose flash lost its image. Written to out (default: in place)."""
    data = bytearray(pathlib.Path(image).read_bytes())
    at = APP_ADDR - FLASH_ADDR
    data[at:at + SLOT_BYTES] = b"\xff" * SLOT_BYTES
    pathlib.Path(out or image).write_bytes(data)
    return pathlib.Path(out or image)


def mutated(elf, folder, what):
    """A copy of a release that a check refuses: `board` (its descriptor names another board,
    stamped again: only the board check fails) or `crc` (a code byte changed after the stamp:
    the image's own CRC-32 fails)."""
    folder.mkdir(parents=True, exist_ok=True)
    data = bytearray(elf.read_bytes())
    at = data.find(struct.pack("<I", 0x4D494653))  # the descriptor's magic "SFIM"
    if what == "board":
        struct.pack_into("<I", data, at + 0x08, 0x47340002)
    else:
        data[at + 0x100] ^= 0x01
    out = folder / "foot.elf"
    out.write_bytes(data)
    shutil.copy(elf.parent / "boot.elf", folder / "boot.elf")
    if what == "board":
        subprocess.run([sys.executable, str(STAMP), str(out)], check=True)
    return out


def sf_update(*args, timeout=240):
    return subprocess.run([sys.executable, str(UPDATE), *map(str, args)], capture_output=True, text=True,
                          timeout=timeout, cwd=ROOT)


def longest_gap_s(times, start, end):
    inside = sorted(t for t in times if start <= t <= end)
    if not inside:
        return end - start
    edges = [start] + inside + [end]
    return max(b - a for a, b in zip(edges, edges[1:]))
