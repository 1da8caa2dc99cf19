"""One foot's update over a python-can bus: begin (background erase), chunks with a window of
a few frames in flight (the foot acknowledges each with NextOffset and resynchronises the
sender after a loss), commit (the foot verifies the CRC-32 and the image descriptor),
install (the foot journals the request and reboots into its bootloader, which swaps the
image in), then the check that the new image comes up, and its confirmation.
Protocol: protocol/README.md "FwUpdateControl / FwUpdateData / FwUpdateStatus"."""
import dataclasses
import struct
import time
import zlib

import can

from sf_protocol import NODE_IDS, Codec, FrameError
from sf_protocol.generated import (FwOp, FwState, FwUpdateControl, FwUpdateData, FwUpdateStatus, Heartbeat,
                                   ImagePhase, Node)

from .outcome import EXIT_BUS, EXIT_NO_ANSWER, EXIT_NOT_UP, UpdateError, refused

NODES = NODE_IDS
CHUNK = 8 * sum(1 for f in dataclasses.fields(FwUpdateData) if f.name.startswith("data"))  # 6 x u64
# Chunks in flight. The foot acknowledges once per 1 ms tick (the latest NextOffset); each
# chunk costs it ~0.5 ms of programming (6 double words), and its RX FIFO holds 3 frames.
WINDOW = 2
ST_RECEIVING, ST_VERIFIED, ST_ERROR, ST_ERASING, ST_INSTALLING = (
    FwState.RECEIVING, FwState.VERIFIED, FwState.ERROR, FwState.ERASING, FwState.INSTALLING)
OP_BEGIN, OP_COMMIT, OP_ABORT, OP_INSTALL, OP_CONFIRM = (
    FwOp.BEGIN, FwOp.COMMIT, FwOp.ABORT, FwOp.INSTALL, FwOp.CONFIRM)
PHASES = tuple(phase.name.lower() for phase in ImagePhase)


def version_text(major, minor, patch):
    return f"{int(major)}.{int(minor)}.{int(patch)}"


class FootLink:
    """Frames to and from one foot; decodes what it sends (E2E-checked)."""

    def __init__(self, bus, node_name, timeout_s, codec=None):
        self.bus, self.node, self.timeout_s = bus, node_name, timeout_s
        self.codec = codec or Codec()
        self.counters = {}
        self.ids = {m.id(Node[node_name]): m for m in (Heartbeat, FwUpdateStatus)}

    def send(self, message, values):
        """Sends `values` (a cantools signal dict) as this foot's `message` (a generated type)."""
        frame_id = message.id(Node[self.node])
        counter = self.counters.get(frame_id, 0)
        self.counters[frame_id] = (counter + 1) & 0xFF
        data = self.codec.encode(frame_id, values, counter)
        try:
            self.bus.send(can.Message(arbitration_id=frame_id, data=data, is_extended_id=False,
                                      is_fd=True, bitrate_switch=True))
        except can.CanError as e:
            raise UpdateError(f"{self.node}: cannot send on the bus: {e}", EXIT_BUS) from e

    def receive(self, wanted, deadline, accept=lambda v: True):
        """The next `wanted` message (Heartbeat or FwUpdateStatus, the generated types) of this
        foot that `accept`s, as a cantools signal dict."""
        while True:
            left = deadline - time.monotonic()
            if left <= 0:
                return None
            try:
                msg = self.bus.recv(min(left, 0.2))
            except (can.CanError, SystemExit) as e:
                raise UpdateError(f"{self.node}: the bus ended: {e}", EXIT_BUS) from e
            if msg is None or self.ids.get(msg.arbitration_id) != wanted:
                continue
            try:
                _, values = self.codec.decode(msg.arbitration_id, bytes(msg.data))
            except FrameError:
                continue  # e.g. the counter restarting after a reboot: the next one counts
            if accept(values):
                return values

    def expect(self, wanted, what, accept=lambda v: True, timeout_s=None):
        deadline = time.monotonic() + (timeout_s or self.timeout_s)
        values = self.receive(wanted, deadline, accept)
        if values is None:
            raise UpdateError(f"{self.node}: no answer: {what} (waited {timeout_s or self.timeout_s:.0f} s)",
                              EXIT_NO_ANSWER)
        return values

    def control(self, op, size=0, crc=0, allow_downgrade=False):
        self.send(FwUpdateControl, {"Op": op, "ImageSize": size, "ImageCrc32": crc,
                                      "AllowDowngrade": int(allow_downgrade)})

    def chunk(self, offset, data):
        words = struct.unpack("<6Q", data.ljust(CHUNK, b"\0"))
        values = {"Offset": offset, "Length": len(data)}
        values.update({f"Data{i}": w for i, w in enumerate(words)})
        self.send(FwUpdateData, values)


def heartbeat_text(hb):
    return (f"version {version_text(hb['FwVersionMajor'], hb['FwVersionMinor'], hb['FwVersionPatch'])}, "
            f"build 0x{int(hb['BuildId']):08X}, image {PHASES[int(hb['ImagePhase'])]}")


class Update:
    """The update of one foot with one image (bytes from the slot's start, descriptor dict)."""

    def __init__(self, link, image, descriptor, allow_downgrade=False, progress=None):
        self.link, self.image, self.desc = link, image, descriptor
        self.allow_downgrade, self.progress = allow_downgrade, progress or (lambda done, total: None)
        self.crc = 0

    def status(self, what, accept=lambda v: True, timeout_s=None):
        return self.link.expect(FwUpdateStatus, what, accept, timeout_s)

    def begin(self, resume):
        self.crc = zlib.crc32(self.image)
        if resume:
            st = None
            for _attempt in range(3):  # a probe: refused, the answer carries NextOffset
                self.link.chunk(0xFFFFFFF8, b"")
                st = self.link.receive(FwUpdateStatus, time.monotonic() + 1.0)
                if st is not None:
                    break
            if st is None:
                st = self.status("NextOffset probe")
            if int(st["State"]) == ST_RECEIVING and int(st["NextOffset"]) <= len(self.image):
                return int(st["NextOffset"])
        # The foot's E2E check drops the first frame of a new sender whose counter does not
        # follow the last one it saw (a counter jump: it re-synchronises on it), so a begin
        # without an answer is sent again: the next one is in sequence.
        st = None
        for _attempt in range(3):
            self.link.control(OP_BEGIN, len(self.image), self.crc, self.allow_downgrade)
            st = self.link.receive(FwUpdateStatus, time.monotonic() + min(1.0, self.link.timeout_s))
            if st is not None:
                break
        if st is None:
            st = self.status("begin")
        if int(st["State"]) == ST_ERROR:
            raise refused(st["Error"], self.link.node)
        # A status the host missed (a loaded machine reading its socket late) is asked for
        # again: the answer to a probe chunk carries the state.
        deadline = time.monotonic() + (len(self.image) // 2048 + 1) * 0.022 * 4 + self.link.timeout_s
        while int(st["State"]) == ST_ERASING:
            got = self.link.receive(FwUpdateStatus, min(deadline, time.monotonic() + 1.0))
            if got is not None:
                st = got
            elif time.monotonic() >= deadline:
                raise UpdateError(f"{self.link.node}: no answer: erase of the staging area", EXIT_NO_ANSWER)
            else:
                self.link.chunk(0xFFFFFFF8, b"")
        if int(st["State"]) != ST_RECEIVING:
            raise refused(st["Error"], self.link.node)
        return 0

    def transfer(self, start):
        """Chunks from start to the end, WINDOW in flight, resent from NextOffset after a loss."""
        size, acked, sent = len(self.image), start, start
        stalls = 0
        while acked < size:
            while sent < size and sent - acked < WINDOW * CHUNK:
                self.link.chunk(sent, self.image[sent:sent + CHUNK])
                sent = min(sent + CHUNK, size)
            st = self.link.receive(FwUpdateStatus, time.monotonic() + 1.0)
            if st is None:
                stalls += 1
                if stalls > 5:
                    raise UpdateError(f"{self.link.node}: no answer to the data chunks", EXIT_NO_ANSWER)
                sent = acked  # resend the window
                continue
            stalls = 0
            if int(st["State"]) == ST_ERROR:
                raise refused(st["Error"], self.link.node)
            if int(st["State"]) != ST_RECEIVING:
                raise refused(5, self.link.node)
            nxt = int(st["NextOffset"])
            if nxt > acked:
                acked = nxt
                self.progress(acked, size)
            if int(st["Error"]) == 1:  # a chunk was lost: go on from the foot's NextOffset
                sent = acked
        # statuses of the last window's chunks may still come: commit answers after them

    def commit(self):
        st = None
        for _attempt in range(3):  # a missed answer: commit again (the foot verifies again)
            self.link.control(OP_COMMIT)
            st = self.link.receive(FwUpdateStatus, time.monotonic() + max(self.link.timeout_s / 2, 3.0),
                                   lambda v: int(v["State"]) in (ST_VERIFIED, ST_ERROR))
            if st is not None:
                break
        if st is None:
            raise UpdateError(f"{self.link.node}: no answer: verification", EXIT_NO_ANSWER)
        if int(st["State"]) != ST_VERIFIED:
            raise refused(st["Error"], self.link.node)

    def install(self, boot_timeout_s):
        """Install, wait for the new image's heartbeat, confirm it; returns that heartbeat."""
        self.link.control(OP_INSTALL)
        deadline = time.monotonic() + min(self.link.timeout_s, 5.0)
        st = self.link.receive(FwUpdateStatus, deadline, lambda v: int(v["State"]) in (ST_INSTALLING, ST_ERROR))
        if st is not None and int(st["State"]) == ST_ERROR:
            raise refused(st["Error"], self.link.node)
        # (a missed `installing` status: the foot has rebooted; its new heartbeat tells)
        hb = self.link.expect(Heartbeat, "the new image's heartbeat after the install",
                              lambda v: int(v["ImagePhase"]) in (2, 3, 5) and v["Uptime_ms"] < 60000,
                              boot_timeout_s)
        if int(hb["BuildId"]) != self.desc["build_id"] or int(hb["ImagePhase"]) == 5:
            raise UpdateError(f"{self.link.node}: the new image did not come up: {heartbeat_text(hb)} "
                              f"(expected build 0x{self.desc['build_id']:08X})", EXIT_NOT_UP)
        if int(hb["ImagePhase"]) == 2:
            self.link.control(OP_CONFIRM)
            hb = self.link.expect(Heartbeat, "the confirmation of the new image",
                                  lambda v: int(v["ImagePhase"]) == 3, 10.0)
        return hb
