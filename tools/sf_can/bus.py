"""The ``sfbench`` python-can bus: a client of one bench bus socket.

How a run ends. The bench ends every run the same way: on the robot bus it sends
``LockstepEnd(Tick, Reason)`` (0 complete, 1 aborted; protocol/README.md) after the last tick,
then it closes both bus sockets. python-can's bus API has no end of stream (``recv`` returns a
message, ``None`` on a timeout, or raises), and its command-line tools that read a bus
(``can.logger``, ``can.viewer``) call ``recv`` until Ctrl-C (``KeyboardInterrupt``) or an
exception. So once every frame of the run has been delivered, ``recv`` raises:

- :class:`BenchEnded`, a ``SystemExit``, when the bench ended the run in order: the robot bus
  closed after ``LockstepEnd``, or the foot bus closed (it carries no end frame). A tool that
  loops on ``recv`` then ends as a filter ends at the end of its input: its ``finally`` blocks
  run (``can.logger`` flushes and closes its log file), no traceback, exit status 0 for a
  complete run; a run the bench aborted exits 1 with one line on stderr. The bus has shut
  itself down by then (further ``recv`` calls raise it again). A program catches it
  like any exception (``except BenchEnded as end``: ``end.reason``, ``end.last_tick``); a
  ``can.Notifier``'s receive thread ends with it quietly (``can.bridge``, which waits for
  Ctrl-C while its notifiers read, keeps running).
- ``can.CanOperationError`` when the robot bus closes without ``LockstepEnd``: the bench died or
  was killed, which is an error (traceback, exit 1), as is a socket error. The foot bus has no
  end frame, so its close alone cannot tell a dead bench from a finished run: the robot bus
  (or the bench's exit status) can.

A ``can.CanOperationError`` for the orderly end too would make ``can.logger`` print a traceback
and exit 1 after a complete, correctly recorded run; returning ``None`` forever would leave it
running forever.
"""
import functools
import pathlib
import select
import socket
import struct
import time

import can

from sf_protocol import Codec, FrameError
from sf_protocol.generated import LockstepEnd

CANFD_FRAME = struct.Struct("<IBBBB64s")  # Linux struct canfd_frame, 72 bytes
CANFD_BRS = 0x01
CANFD_ESI = 0x02
CAN_SFF_MASK = 0x7FF
CAN_EFF_FLAG = 0x80000000
ROBOT_BUS_SOCKET = "robot_bus.sock"  # the bench's name for its robot bus (hil_sim/README.md)


@functools.cache
def _codec():
    """The project's codec (protocol/foot_bus.dbc), loaded once per process (~0.5 s)."""
    return Codec()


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


class BenchEnded(SystemExit):
    """The bench ended the run in order; raised by ``recv`` after the run's last frame.

    ``reason`` is ``"complete"`` or ``"aborted"`` (the robot bus's ``LockstepEnd``), or
    ``"closed"`` (the foot bus closed: the end of the run, the foot bus has no end frame);
    ``last_tick`` is the ``LockstepEnd`` tick (``None`` on the foot bus). As a ``SystemExit``,
    uncaught it ends the program without a traceback: status 0, or 1 with this message on
    stderr if the run was aborted.
    """

    def __init__(self, channel, reason, last_tick=None):
        self.channel, self.reason, self.last_tick = str(channel), reason, last_tick
        super().__init__(str(self) if reason == "aborted" else 0)

    def __str__(self):
        if self.reason == "closed":
            return f"sfbench: the bench closed {self.channel} at the end of the run"
        return f"sfbench: the bench ended the run {self.reason} after tick {self.last_tick} ({self.channel})"


class SfBenchBus(can.BusABC):
    """A client of one bench bus; ``channel`` is the path of its socket (e.g.
    out/hil/flat/foot_bus.sock). The socket named robot_bus.sock is the robot bus, whose end
    is ``LockstepEnd``; see the module docstring for how a run ends."""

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
        self._robot_bus = pathlib.Path(self.channel).name == ROBOT_BUS_SOCKET
        self._lockstep_end_id = LockstepEnd.ID if self._robot_bus else None
        self._lockstep_end = None  # data of the LockstepEnd frame, once received
        self._end = None  # (reason, last_tick) once the bench has ended the run
        super().__init__(channel=channel, can_filters=can_filters, **kwargs)

    def _recv_internal(self, timeout):
        if self._end is not None:
            raise BenchEnded(self.channel, *self._end)
        if self._sock.fileno() < 0:
            raise can.CanOperationError(f"sfbench: {self.channel} is shut down")
        ready, _, _ = select.select([self._sock], [], [], timeout)
        if not ready:
            return None, False
        try:
            packet = self._sock.recv(CANFD_FRAME.size)
        except OSError as err:
            raise can.CanOperationError(f"sfbench: reading {self.channel} failed: {err}") from err
        if not packet:
            self._end = self._end_of_run()
            self.shutdown()  # nothing more will come; a tool that never shuts its bus down gets no warning
            raise BenchEnded(self.channel, *self._end)
        msg = unpack_canfd_frame(packet, channel=self.channel)
        if msg.arbitration_id == self._lockstep_end_id:
            self._lockstep_end = bytes(msg.data)
        return msg, False

    def _end_of_run(self):
        """(reason, last_tick) of a bus the bench has closed; raises if it died."""
        if not self._robot_bus:
            return "closed", None
        if self._lockstep_end is None:
            raise can.CanOperationError(
                f"sfbench: the bench closed {self.channel} without LockstepEnd: it died or was killed")
        try:
            _, end = _codec().decode(self._lockstep_end_id, self._lockstep_end, check_counter=False)
        except FrameError as err:
            raise can.CanOperationError(f"sfbench: a bad LockstepEnd on {self.channel}: {err}") from err
        return ("complete" if end["Reason"] == 0 else "aborted"), int(end["Tick"])

    def send(self, msg, timeout=None):
        if self._end is not None:
            raise can.CanOperationError(f"sfbench: the bench has ended the run on {self.channel}")
        packet = pack_canfd_frame(msg)
        _, ready, _ = select.select([], [self._sock], [], timeout)
        if not ready:
            raise can.CanOperationError("sfbench: send timed out")
        try:
            self._sock.send(packet)
        except OSError as err:
            raise can.CanOperationError(f"sfbench: writing {self.channel} failed: {err}") from err

    def fileno(self):
        return self._sock.fileno()

    def shutdown(self):
        super().shutdown()
        self._sock.close()
