"""python-can interface ``sfbench`` for the HIL bench's simulated CAN FD buses.

The bench listens on one Unix SOCK_SEQPACKET socket per bus (``<run dir>/foot_bus.sock``,
``<run dir>/robot_bus.sock``); each packet is one Linux ``struct canfd_frame``. With this
package installed (``tools/deps.sh`` does it), every python-can tool works on a running bench
and ends when the bench ends the run (exit status 0 for a complete run, see
:mod:`sf_can.bus`)::

    python -m can.logger -i sfbench -c out/hil/flat/foot_bus.sock --fd -f foot.log
    python -m can.viewer -i sfbench -c out/hil/flat/robot_bus.sock

This folder is the package itself (as the other packages in tools/); the project's one
pyproject.toml (installed editable by tools/deps.sh) registers the ``sfbench`` entry point of
the ``can.interface`` group.
"""
from sf_can.bus import BenchEnded, SfBenchBus, pack_canfd_frame, unpack_canfd_frame

__all__ = ["BenchEnded", "SfBenchBus", "pack_canfd_frame", "unpack_canfd_frame"]
