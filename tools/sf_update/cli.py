"""sf_update: update the firmware of one foot or of all four over the foot bus.

    python tools/sf_update build/firmware/foot.elf --bus out/hil/standing/foot_bus.sock --node LF
    python tools/sf_update foot.bin --interface socketcan --bus can0 --node all

For each foot, one after the other (the others keep streaming): read its heartbeat (version,
build ID), begin (the foot erases its staging area in the background), send the image in
48-byte chunks (resumable: --resume continues from the foot's NextOffset), commit (the foot
verifies CRC-32 and the image descriptor), install (the foot reboots into its bootloader,
which swaps the image in with a journal), then wait for the new image's heartbeat, check its
build ID and confirm it. A foot with no image it may start answers from its bootloader
(heartbeat `image bootloader`) and is updated the same way. The image is checked here
first, as the foot and its bootloader will check it; a refusal, here or by the foot, has
its own message and exit status:

  0 updated   1 installed, new version not up (reverted)   2 usage / unreadable file
  3 no answer 4 bus error
  11 bad_offset 12 too_large 13 flash 14 crc_mismatch 15 not_started 16 repeated
  17 wrong_board 18 truncated 19 not_application 20 downgrade 21 image_crc 22 unconfirmed
"""
import argparse
import os
import sys
import time

import can

from sf_protocol import Codec
from sf_protocol.generated import Heartbeat

from sf_flash.descriptor import DescriptorError, check, parse, version_text
from sf_flash.firmware import FirmwareError, load

from .outcome import EXIT_BUS, EXIT_BY_NAME, EXIT_OK, EXIT_USAGE, UpdateError, refused
from .session import NODES, FootLink, Update, heartbeat_text, version_text as hb_version


def parse_args(argv):
    p = argparse.ArgumentParser(prog="sf_update", description=__doc__.splitlines()[0],
                                epilog=__doc__.split("\n\n", 1)[1], formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("firmware", help="application ELF (build/firmware/foot.elf) or its .bin")
    p.add_argument("--bus", required=True, help="sfbench: the bench's foot_bus.sock; socketcan: the interface (can0)")
    p.add_argument("--interface", default="sfbench", help="python-can interface (default sfbench; or socketcan)")
    p.add_argument("--node", required=True, choices=[*NODES, "all"], help="the foot to update, or all (one at a time)")
    p.add_argument("--resume", action="store_true", help="continue an interrupted transfer from the foot's NextOffset")
    p.add_argument("--allow-downgrade", action="store_true", help="install an older version than the foot runs")
    p.add_argument("--no-local-check", action="store_true",
                   help="send the image even if it fails the local checks (to test the foot's refusals)")
    p.add_argument("--timeout-s", type=float, default=10.0, help="wall-clock wait for each answer (default 10)")
    p.add_argument("--progress", choices=("auto", "bar", "none"), default="auto",
                   help="progress bar on stderr (auto: when stderr is a terminal)")
    return p.parse_args(argv)


def load_image(args):
    """(image bytes from the slot's start, descriptor) or UpdateError."""
    try:
        fw = load(args.firmware, check_descriptor=not args.no_local_check)
    except FirmwareError as e:
        name = e.__cause__.code if isinstance(e.__cause__, DescriptorError) else None
        if "image too large" in str(e):
            raise UpdateError(f"{args.firmware}: refused (too_large): {e}", EXIT_BY_NAME["too_large"]) from e
        if name is not None:
            raise UpdateError(f"{args.firmware}: refused ({name}): {e.__cause__}", EXIT_BY_NAME[name]) from e
        raise UpdateError(f"{e}", EXIT_USAGE) from e
    if not fw.is_application and not args.no_local_check:
        raise refused("not_application", f"{args.firmware} (linked at 0x{fw.base:08X}, not in the application slot)")
    if fw.descriptor is None:  # unchecked: what it says, for the check after the install
        try:
            fw.descriptor = parse(fw.image)
        except DescriptorError:
            fw.descriptor = {"build_id": None, "version": 0}
    return fw.image, fw.descriptor


def progress_printer(mode, node):
    if mode == "none" or (mode == "auto" and not sys.stderr.isatty()):
        return None
    started = time.monotonic()

    def show(done, total):
        width = 30
        filled = width * done // total
        rate = done / max(time.monotonic() - started, 1e-6) / 1024
        end = "\n" if done >= total else ""
        print(f"\r{node} [{'#' * filled}{'.' * (width - filled)}] {100 * done // total:3d} % "
              f"{done / 1024:.1f}/{total / 1024:.1f} KiB {rate:.1f} KiB/s", end=end, file=sys.stderr, flush=True)
    return show


def update_foot(bus, node, image, desc, args, codec):
    link = FootLink(bus, node, args.timeout_s, codec)
    hb = link.expect(Heartbeat, "a heartbeat (is the foot on this bus?)")
    print(f"{node}: running {heartbeat_text(hb)}")
    up = Update(link, image, desc, args.allow_downgrade, progress_printer(args.progress, node))
    start = up.begin(args.resume)
    t0 = time.monotonic()
    up.transfer(start)
    print(f"{node}: sent {len(image) - start} bytes from offset {start} in {time.monotonic() - t0:.1f} s")
    up.commit()
    print(f"{node}: verified (CRC-32 0x{up.crc:08X}, image descriptor), installing")
    new = up.install(max(args.timeout_s, 60.0))
    print(f"{node}: updated: {heartbeat_text(new)}")
    want = desc.get("version")
    got = (int(new["FwVersionMajor"]) << 16) | (int(new["FwVersionMinor"]) << 8) | int(new["FwVersionPatch"])
    if want is not None and want and got != want:
        print(f"{node}: note: the heartbeat says {hb_version(new['FwVersionMajor'], new['FwVersionMinor'], new['FwVersionPatch'])}, "
              f"the image {version_text(want)}", file=sys.stderr)


def main(argv=None):
    args = parse_args(sys.argv[1:] if argv is None else argv)
    try:
        image, desc = load_image(args)
        if not args.no_local_check:
            check(image)  # the bootloader's checks, here before anything is sent
        nodes = list(NODES) if args.node == "all" else [args.node]
        codec = Codec()  # loaded before the bus is open: the bench's frames queue meanwhile
        try:
            bus = can.Bus(interface=args.interface, channel=args.bus, fd=True)
        except (can.CanError, OSError, ValueError) as e:
            raise UpdateError(f"cannot open the bus {args.bus} ({args.interface}): {e}", EXIT_BUS) from e
        with bus:
            for node in nodes:
                update_foot(bus, node, image, desc, args, codec)
    except DescriptorError as e:
        print(f"sf_update: error: {args.firmware}: refused ({e.code}): {e}", file=sys.stderr)
        return EXIT_BY_NAME.get(e.code, EXIT_USAGE)
    except UpdateError as e:
        print(f"sf_update: error: {e}", file=sys.stderr)
        return e.status
    return EXIT_OK
