"""python-can interface ``sfbench`` for the HIL bench's simulated CAN FD buses.

The bench listens on one Unix SOCK_SEQPACKET socket per bus (``<run dir>/foot_bus.sock``,
``<run dir>/robot_bus.sock``); each packet is one Linux ``struct canfd_frame``. With this
package installed (``tools/deps.sh`` does it), every python-can tool works on a running bench::

    python -m can.logger -i sfbench -c out/hil/flat/foot_bus.sock -f foot.log
    python -m can.viewer -i sfbench -c out/hil/flat/robot_bus.sock
"""
from sf_can.bus import SfBenchBus, pack_canfd_frame, unpack_canfd_frame

__all__ = ["SfBenchBus", "pack_canfd_frame", "unpack_canfd_frame"]
