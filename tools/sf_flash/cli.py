"""tools/flash: flash a firmware ELF (or .bin) and the per-foot config page onto an emulated
foot (its 512 KiB flash image file), or print the openocd command for a real foot."""
import argparse
import os
import shlex
import sys
import tempfile
import zlib

from . import board
from .config_page import ConfigError, build_page, load_calibration, nominal_calibration, parse_page
from .firmware import FirmwareError, load

EPILOG = """
examples:
  tools/flash build/firmware/foot.elf --image out/feet/lf.img --node LF
  tools/flash build/firmware/foot.elf --image out/feet/rh.img --node RH --calibration cal/rh.yaml
  tools/flash build/firmware/foot.elf --real-foot --node LF      # prints the openocd command

The image file is the emulated MCU's whole flash (512 KiB): the application at offset 0, the
update staging area erased, the config page at 0x0807F800 (firmware/BOARD.md). It is written
to a temporary file and renamed into place, so a failed flash leaves the old image intact.
Without --node, an image that already holds a valid config page keeps it.
"""


def parse_args(argv):
    p = argparse.ArgumentParser(prog="tools/flash", description=__doc__.splitlines()[0],
                                epilog=EPILOG, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("firmware", help="firmware ELF (build/firmware/foot.elf) or raw .bin image")
    target = p.add_mutually_exclusive_group(required=True)
    target.add_argument("--image", help="emulated target: its flash image file (created if missing)")
    target.add_argument("--real-foot", action="store_true",
                        help="real foot on an ST-LINK: print the openocd commands (nothing is run)")
    p.add_argument("--node", choices=sorted(board.NODES, key=board.NODES.get),
                   help="which foot: LF, RF, LH, RH (written into the config page)")
    p.add_argument("--calibration", help="YAML/JSON file with 'matrix' (6x6) and 'offsets' (6); "
                                         "default: the firmware's nominal calibration")
    p.add_argument("--config-out", help="with --real-foot: where to write the config page .bin "
                                        "(default: next to the firmware, <node>_config.bin)")
    return p.parse_args(argv)


def config_for(args, old_image):
    """The config page to write: from --node/--calibration, else the image's existing one."""
    if args.node is None:
        if args.calibration:
            raise ConfigError("--calibration needs --node (the config page holds both)")
        kept = parse_page(old_image[board.CONFIG_OFFSET:board.CONFIG_OFFSET + board.PAGE_SIZE]) if old_image else None
        if kept is None:
            raise ConfigError("--node is required: the target has no valid config page to keep")
        node, cal = kept
        return build_page(node, cal), node, "kept the existing config page"
    cal = load_calibration(args.calibration) if args.calibration else nominal_calibration()
    node = board.NODES[args.node]
    source = f"calibration from {args.calibration}" if args.calibration else "nominal calibration"
    return build_page(node, cal), node, source


def write_atomically(path, data):
    folder = os.path.dirname(os.path.abspath(path))
    os.makedirs(folder, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=".flash-", suffix=".tmp", dir=folder)
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def flash_image(args, fw):
    old = None
    if os.path.exists(args.image):
        with open(args.image, "rb") as f:
            old = f.read()
        if len(old) != board.FLASH_SIZE:
            old = None  # not a flash image: its config page cannot be kept
    page, node, source = config_for(args, old)
    image = bytearray(b"\xff" * board.FLASH_SIZE)
    image[:len(fw.image)] = fw.image
    image[board.CONFIG_OFFSET:board.CONFIG_OFFSET + board.PAGE_SIZE] = page
    expect = zlib.crc32(image)
    write_atomically(args.image, bytes(image))
    with open(args.image, "rb") as f:
        back = f.read()
    got = zlib.crc32(back)
    if len(back) != board.FLASH_SIZE or got != expect:
        raise OSError(f"verify failed: {args.image} reads back CRC32 0x{got:08X}, wrote 0x{expect:08X}")
    name = {v: k for k, v in board.NODES.items()}[node]
    print(f"flashed {fw.path} -> {args.image}")
    print(f"  application: {len(fw.image)} bytes at 0x{board.FLASH_BASE:08X} "
          f"({100.0 * len(fw.image) / (board.APP_LIMIT - board.FLASH_BASE):.1f} % of the 256 KiB area), "
          f"reset vector 0x{fw.entry:08X}, CRC32 0x{zlib.crc32(fw.image):08X}")
    print(f"  config page: node {name} ({node}) at 0x{board.CONFIG_ADDR:08X}, {source}")
    print(f"  verified: read back {len(back)} bytes, CRC32 0x{got:08X} matches")


def flash_real(args, fw):
    if args.node is None:
        raise ConfigError("--node is required for a real foot (its config page is written too)")
    cal = load_calibration(args.calibration) if args.calibration else nominal_calibration()
    page = build_page(board.NODES[args.node], cal)
    out = args.config_out or os.path.join(os.path.dirname(os.path.abspath(args.firmware)),
                                          f"{args.node.lower()}_config.bin")
    write_atomically(out, page)
    program = fw.path if fw.path.endswith(".elf") or not fw.path.endswith(".bin") else f"{fw.path} 0x{board.FLASH_BASE:08X}"
    cmd = ["openocd", "-f", "interface/stlink.cfg", "-f", "target/stm32g4x.cfg",
           "-c", f"program {program} verify",
           "-c", f"program {out} 0x{board.CONFIG_ADDR:08X} verify reset exit"]
    print(f"config page for node {args.node} written to {out}")
    print("to flash a real foot (ST-LINK on its SWD header), run:")
    print("  " + " ".join(shlex.quote(c) for c in cmd))
    print("(not run here: this machine has no debug probe)")


def main(argv=None):
    args = parse_args(sys.argv[1:] if argv is None else argv)
    try:
        fw = load(args.firmware)
        if args.real_foot:
            flash_real(args, fw)
        else:
            flash_image(args, fw)
    except (FirmwareError, ConfigError) as e:
        print(f"flash: error: {e}", file=sys.stderr)
        if args.image:
            print(f"flash: {args.image} was not changed", file=sys.stderr)
        return 2
    except OSError as e:
        print(f"flash: error: {e}", file=sys.stderr)
        return 3
    return 0
