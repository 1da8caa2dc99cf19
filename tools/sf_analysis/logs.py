"""candump logs of the bench buses, decoded with the DBC."""
import collections

import can
import numpy as np

from sf_protocol import Codec, FrameError

FOOT_NAMES = ("LF", "RF", "LH", "RH")


def read_candump(path):
    """Yields (timestamp_s, can_id, data) of every frame of a candump log (CAN FD too)."""
    with can.CanutilsLogReader(str(path)) as reader:
        for msg in reader:
            yield msg.timestamp, msg.arbitration_id, bytes(msg.data)


def foot_states(path):
    """Decodes every FootState frame of a foot-bus log into arrays per foot:
    {foot: {"t": (n,), "quat": (n, 4), "force": (n, 3), "torque": (n, 3),
            "contact": (n,), "valid": (n,)}}. Frames that fail a check are counted in
    ``errors`` (status -> count), never silently used."""
    codec = Codec()
    rows = {f: collections.defaultdict(list) for f in FOOT_NAMES}
    errors = collections.Counter()
    for t, can_id, data in read_candump(path):
        if can_id >> 4 != 0x2:
            continue
        try:
            name, v = codec.decode(can_id, data)
        except FrameError as err:
            errors[err.status] += 1
            continue
        r = rows[name.split("_")[1]]
        r["t"].append(t)
        r["quat"].append([v["SoleQuat_W"], v["SoleQuat_X"], v["SoleQuat_Y"], v["SoleQuat_Z"]])
        r["force"].append([v["Force_X"], v["Force_Y"], v["Force_Z"]])
        r["torque"].append([v["Torque_X"], v["Torque_Y"], v["Torque_Z"]])
        r["contact"].append(v["Contact"])
        r["valid"].append(bool(v["OrientationValid"]) and bool(v["WrenchValid"]))
    out = {f: {k: np.asarray(vals) for k, vals in r.items()} for f, r in rows.items()}
    return out, errors
