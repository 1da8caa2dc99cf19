"""The sensorized-feet wire protocol in Python: the DBC (via cantools) plus the E2E counter
and CRC of protocol/README.md.

>>> from sf_protocol import Codec
>>> codec = Codec()
>>> data = codec.encode("FootState_LF", values, counter=7)
>>> name, values = codec.decode(0x021, data)
"""
from .e2e import E2eReceiver, crc16_ccitt, e2e_crc, e2e_protect
from .codec import Codec, FrameError, DBC_PATH, NODE_IDS

__all__ = ["Codec", "FrameError", "E2eReceiver", "crc16_ccitt", "e2e_crc", "e2e_protect",
           "DBC_PATH", "NODE_IDS"]
