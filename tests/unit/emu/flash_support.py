"""Helpers of the tools/flash tests: run the tool, make a minimal Cortex-M ELF, hash a file."""
import hashlib
import pathlib
import struct
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parents[3]
FLASH = ROOT / "tools" / "flash"


def flash(*args):
    return subprocess.run([sys.executable, str(FLASH), *map(str, args)], capture_output=True, text=True, cwd=ROOT)


def flashed(elf, path, node):
    """Flashes elf into the image at path for node; the calling test fails if the tool does."""
    proc = flash(elf, "--image", path, "--node", node)
    assert proc.returncode == 0, proc.stderr
    return path


def arm_elf(path, size=1024, sp=0x20018000, entry=0x08000009, machine=40):
    """A minimal 32-bit little-endian ELF with one PT_LOAD segment at 0x0800_0000."""
    body = bytearray(b"\x00" * size)
    body[0:8] = struct.pack("<II", sp, entry)
    ehdr = struct.pack("<4sBBBBB7sHHIIIIIHHHHHH", b"\x7fELF", 1, 1, 1, 0, 0, b"\x00" * 7, 2, machine, 1,
                       entry, 52, 0, 0x05000400, 52, 32, 1, 40, 0, 0)
    phdr = struct.pack("<IIIIIIII", 1, 84, 0x08000000, 0x08000000, size, size, 5, 4)
    pathlib.Path(path).write_bytes(ehdr + phdr + body)
    return path


def digest(path):
    return hashlib.sha256(pathlib.Path(path).read_bytes()).hexdigest()
