"""The ``sfbench`` python-can bus: a client of one bench bus socket."""
import select
import socket
import struct
import time

import can

CANFD_FRAME = struct.Struct("<IBBBB64s")  # Linux struct canfd_frame, 72 bytes
CANFD_BRS = 0x01
CANFD_ESI = 0x02
CAN_SFF_MASK = 0x7FF
CAN_EFF_FLAG = 0x80000000


def pack_canfd_frame(msg: can.Message) -> bytes:
    """The 72-byte ``struct canfd_frame`` of a python-can message (FD, 11-bit ID)."""
    if msg.is_extended_id:
        raise ValueError("the bench buses use 11-bit identifiers only")
    data = bytes(msg.data)
    flags = (CANFD_BRS if msg.bitrate_switch else 0) | (CANFD_ESI if msg.error_state_indicator else 0)
    return CANFD_FRAME.pack(msg.arbitration_id & CAN_SFF_MASK, len(data), flags, 0, 0,
                            data.ljust(64, b"\0"))


def unpack_canfd_frame(packet: bytes, channel=None, timestamp=None) -> can.Message:
    """A python-can message from one 72-byte ``struct canfd_frame``."""
    if len(packet) != CANFD_FRAME.size:
        raise ValueError(f"expected a {CANFD_FRAME.size}-byte canfd_frame, got {len(packet)} bytes")
    can_id, length, flags, _, _, data = CANFD_FRAME.unpack(packet)
    return can.Message(timestamp=time.time() if timestamp is None else timestamp,
                       arbitration_id=can_id & CAN_SFF_MASK, is_extended_id=bool(can_id & CAN_EFF_FLAG),
                       is_fd=True, bitrate_switch=bool(flags & CANFD_BRS),
                       error_state_indicator=bool(flags & CANFD_ESI), dlc=length,
                       data=data[:length], channel=channel)


class SfBenchBus(can.BusABC):
    """``channel`` is the path of a bench bus socket (e.g. out/hil/flat/foot_bus.sock)."""

    def __init__(self, channel, can_filters=None, connect_timeout=10.0, **kwargs):
        self._sock = socket.socket(socket.AF_UNIX, socket.SOCK_SEQPACKET)
        deadline = time.monotonic() + float(connect_timeout)
        while True:  # the bench may still be starting
            try:
                self._sock.connect(str(channel))
                break
            except (FileNotFoundError, ConnectionRefusedError) as err:
                if time.monotonic() > deadline:
                    self._sock.close()
                    raise can.CanInitializationError(
                        f"sfbench: no bench listening on {channel}: {err}") from err
                time.sleep(0.05)
        self.channel = str(channel)
        self.channel_info = f"HIL bench bus {channel}"
        self._can_protocol = can.CanProtocol.CAN_FD
        super().__init__(channel=channel, can_filters=can_filters, **kwargs)

    def _recv_internal(self, timeout):
        ready, _, _ = select.select([self._sock], [], [], timeout)
        if not ready:
            return None, False
        packet = self._sock.recv(CANFD_FRAME.size)
        if not packet:
            raise can.CanOperationError("sfbench: the bench closed the bus")
        return unpack_canfd_frame(packet, channel=self.channel), False

    def send(self, msg, timeout=None):
        packet = pack_canfd_frame(msg)
        _, ready, _ = select.select([], [self._sock], [], timeout)
        if not ready:
            raise can.CanOperationError("sfbench: send timed out")
        self._sock.send(packet)

    def fileno(self):
        return self._sock.fileno()

    def shutdown(self):
        super().shutdown()
        self._sock.close()
