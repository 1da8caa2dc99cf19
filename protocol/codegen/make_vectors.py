#!/usr/bin/env python3
"""Writes protocol/vectors/vectors.json: golden frames (bytes plus decoded physical values)
for every message of the DBC, and sequences that exercise the counter wrap-around and every
decode error. Deterministic (fixed seed). Rerun after a change of protocol/sf_protocol.yaml
(and `make protocol`) and commit the result:

    .venv/bin/python protocol/codegen/make_vectors.py

The C (cmocka), C++ (GoogleTest) and Python (pytest) vector tests all check this file.
"""
import json
import math
import pathlib
import random
import struct

from sf_protocol import Codec  # noqa: E402
from sf_protocol.e2e import e2e_protect  # noqa: E402

OUT = pathlib.Path(__file__).resolve().parents[1] / "vectors" / "vectors.json"
JSON_SAFE_MAX = 2 ** 52  # physical values travel as JSON doubles


def raw_limits(sig):
    bits = sig.length
    lo_t, hi_t = (-(2 ** (bits - 1)), 2 ** (bits - 1) - 1) if sig.is_signed else (0, 2 ** bits - 1)
    lo = math.ceil((sig.minimum - sig.offset) / sig.scale - 1e-9)
    hi = math.floor((sig.maximum - sig.offset) / sig.scale + 1e-9)
    return max(lo, lo_t, -JSON_SAFE_MAX), min(hi, hi_t, JSON_SAFE_MAX)


# Signals and enum values added after the first vectors were cut. The random cases draw as
# they did before (added signals are 0, widened ranges keep their old maximum), so every
# existing vector stays byte for byte; the additions get cases of their own (added_cases).
ADDED_SIGNALS = {"LastCommand", "LastCommandStatus", "CommandsRefused", "ConfigPageB", "BuildId", "ImagePhase",
                 "AllowDowngrade"}
FIRST_MAXIMUM = {("ParamReply", "Status"): 4, ("FwUpdateStatus", "State"): 4, ("FwUpdateStatus", "Error"): 5,
                 ("FwUpdateControl", "Op"): 2}
# Physical ranges widened later (|value| limit the first vectors drew within).
FIRST_RANGE = {("JointState", f"Position_{j}"): 6.3 for j in ("HAA", "HFE", "KFE")}
# Messages added after the first vectors were cut: left out of the first random pass (which
# would shift every later draw) and given their cases at the end of added_cases.
ADDED_MESSAGES = {"TorsoImu"}


def random_values(msg, rng):
    values = {}
    family = msg.name.split("_")[0]
    for sig in msg.signals:
        if sig.name in ("E2eCounter", "E2eCrc"):
            continue
        if sig.name in ADDED_SIGNALS:
            values[sig.name] = 0
        elif sig.is_float:
            values[sig.name] = struct.unpack("<f", struct.pack("<f", rng.uniform(-1e3, 1e3)))[0]
        else:
            lo, hi = raw_limits(sig)
            hi = min(hi, FIRST_MAXIMUM.get((family, sig.name), hi))
            if (family, sig.name) in FIRST_RANGE:
                r = FIRST_RANGE[(family, sig.name)]
                lo = max(lo, math.ceil((-r - sig.offset) / sig.scale - 1e-9))
                hi = min(hi, math.floor((r - sig.offset) / sig.scale + 1e-9))
            values[sig.name] = rng.randint(lo, hi) * sig.scale + sig.offset
    return values


def added_cases(codec, rng):
    """The command status, config page B, refused parameter and erasing update state."""
    cases = []
    for node in ("LF", "RH"):
        name = f"Heartbeat_{node}"
        values = random_values(codec.message(name), rng)
        values.update({"LastCommand": 2, "LastCommandStatus": 1, "CommandsRefused": 255, "ConfigPageB": 1})
        cases.append({"name": f"{name}/tare_refused_config_page_b",
                      "frames": [ok_frame(codec, name, values, rng.randint(0, 255))]})
    values = random_values(codec.message("Heartbeat_RF"), rng)
    values.update({"LastCommand": 1, "LastCommandStatus": 2, "CommandsRefused": 3, "ConfigPageB": 0})
    cases.append({"name": "Heartbeat_RF/set_mode_bad_argument",
                  "frames": [ok_frame(codec, "Heartbeat_RF", values, rng.randint(0, 255))]})
    cases.append({"name": "ParamReply_LH/refused_loaded", "frames": [ok_frame(
        codec, "ParamReply_LH", {"Op": 1, "ParamId": 0x0102, "Value": 12.5, "Status": 5}, rng.randint(0, 255))]})
    cases.append({"name": "FwUpdateStatus_RF/erasing", "frames": [ok_frame(
        codec, "FwUpdateStatus_RF", {"State": 5, "NextOffset": 0, "Error": 0}, rng.randint(0, 255))]})
    hb = codec.message("Heartbeat_LF")
    raw = bytearray(codec.encode("Heartbeat_LF", random_values(hb, rng), 7))
    status = hb.get_signal_by_name("LastCommandStatus")
    raw[status.start // 8] |= 0xF << (status.start % 8)  # 15: not a defined status
    cases.append({"name": "error/range_command_status", "frames": [
        frame(codec, hb.frame_id, e2e_protect(hb.frame_id, raw, 8), "range")]})
    cases.append({"name": "ParamReply_RF/busy", "frames": [ok_frame(
        codec, "ParamReply_RF", {"Op": 2, "ParamId": 0, "Value": 0.0, "Status": 6}, rng.randint(0, 255))]})
    cases.extend(update_cases(codec, rng))
    cases.extend(torso_imu_cases(codec, rng))
    return cases


def torso_imu_cases(codec, rng):
    """TorsoImu (added after the update messages): a random case and a saturated standing one."""
    cases = []
    for name in sorted(ADDED_MESSAGES):
        msg = codec.message(name)
        cases.append({"name": f"{name}/random", "frames": [
            ok_frame(codec, name, random_values(msg, rng), rng.randint(0, 255))]})
    imu = {"Tick": 4000, "AngRate_X": 0.0123, "AngRate_Y": -7.8539, "AngRate_Z": 1e-6,
           "SpecForce_X": -0.51234, "SpecForce_Y": 0.0, "SpecForce_Z": 9.80665,
           "Saturated_Gyro": 1, "Saturated_Accel": 0, "DeviceError": 0}
    cases.append({"name": "TorsoImu/standing_gyro_saturated",
                  "frames": [ok_frame(codec, "TorsoImu", imu, rng.randint(0, 255))]})
    return cases


def update_cases(codec, rng):
    """The install / confirm ops, the descriptor refusals and the image fields of the heartbeat."""
    cases = []
    values = random_values(codec.message("Heartbeat_LH"), rng)
    values.update({"BuildId": 0xD8A533AB, "ImagePhase": 2})
    cases.append({"name": "Heartbeat_LH/trial_image_build_id",
                  "frames": [ok_frame(codec, "Heartbeat_LH", values, rng.randint(0, 255))]})
    for op, name in ((3, "install"), (4, "confirm")):
        cases.append({"name": f"FwUpdateControl_RF/{name}", "frames": [ok_frame(
            codec, "FwUpdateControl_RF", {"Op": op, "ImageSize": 0, "ImageCrc32": 0, "AllowDowngrade": 0},
            rng.randint(0, 255))]})
    cases.append({"name": "FwUpdateControl_LF/begin_allow_downgrade", "frames": [ok_frame(
        codec, "FwUpdateControl_LF", {"Op": 0, "ImageSize": 36368, "ImageCrc32": 0x1546BF77, "AllowDowngrade": 1},
        rng.randint(0, 255))]})
    for error in range(6, 13):
        cases.append({"name": f"FwUpdateStatus_LH/error_{error}", "frames": [ok_frame(
            codec, "FwUpdateStatus_LH", {"State": 3, "NextOffset": 4096, "Error": error}, rng.randint(0, 255))]})
    cases.append({"name": "FwUpdateStatus_RH/installing", "frames": [ok_frame(
        codec, "FwUpdateStatus_RH", {"State": 6, "NextOffset": 36368, "Error": 0}, rng.randint(0, 255))]})
    return cases


def frame(codec, can_id, data, expect, values=None):
    entry = {"id": can_id, "data": bytes(data).hex(), "expect": expect}
    if values is not None:
        entry["values"] = values
    return entry


def ok_frame(codec, name, values, counter):
    msg = codec.message(name)
    data = codec.encode(name, values, counter)
    _, decoded = Codec(codec.dbc_path).decode(msg.frame_id, data)
    return frame(codec, msg.frame_id, data, "ok", decoded)


def main():
    codec = Codec()
    rng = random.Random(20200501)
    cases = []
    for msg in sorted(codec.db.messages, key=lambda m: m.frame_id):
        if msg.name in ADDED_MESSAGES:
            continue
        counter = rng.randint(0, 255)
        cases.append({"name": f"{msg.name}/random", "frames": [
            ok_frame(codec, msg.name, random_values(msg, rng), counter)]})

    state = codec.message("FootState_LF")
    base = random_values(state, rng)
    base.update({"SoleQuat_W": 1.0, "SoleQuat_X": 0.0, "SoleQuat_Y": 0.0, "SoleQuat_Z": 0.0,
                 "Contact": 1, "OrientationValid": 1, "WrenchValid": 1})
    seq = lambda counters: [ok_frame(codec, "FootState_LF", base, c) for c in counters]

    cases.append({"name": "counter/wrap_around", "frames": seq([253, 254, 255, 0, 1])})
    cases.append({"name": "counter/lost_frames_accepted", "frames": seq([10, 12, 16])})
    rep = seq([5, 5])
    rep[1]["expect"] = "repeated"
    rep[1].pop("values")
    cases.append({"name": "counter/repeated", "frames": rep})
    jump = seq([5, 20, 21])
    jump[1]["expect"] = "counter_jump"
    jump[1].pop("values")
    cases.append({"name": "counter/jump_then_resync", "frames": jump})

    good = bytearray(codec.encode("FootState_LF", base, 42))
    bad = bytearray(good)
    bad[20] ^= 0x10
    cases.append({"name": "error/bad_crc", "frames": [frame(codec, state.frame_id, bad, "crc")]})
    wrong_id = 0x022  # same bytes under RF's ID: the CRC covers the ID
    cases.append({"name": "error/crc_covers_id", "frames": [frame(codec, wrong_id, good, "crc")]})
    cases.append({"name": "error/wrong_length", "frames": [
        frame(codec, state.frame_id, good[:32], "length")]})
    cases.append({"name": "error/unknown_id", "frames": [frame(codec, 0x7FF, good[:8], "unknown_id")]})

    contact = state.get_signal_by_name("Contact")
    raw = bytearray(good)
    bitpos = contact.start
    raw[bitpos // 8] |= 0x3 << (bitpos % 8)  # Contact = 3: not a defined state
    cases.append({"name": "error/range_enum", "frames": [
        frame(codec, state.frame_id, e2e_protect(state.frame_id, raw, 43), "range")]})
    qw = state.get_signal_by_name("SoleQuat_W")
    raw = bytearray(good)
    raw[qw.start // 8: qw.start // 8 + 2] = struct.pack("<h", -32768)  # |q_w| > 1
    cases.append({"name": "error/range_quaternion", "frames": [
        frame(codec, state.frame_id, e2e_protect(state.frame_id, raw, 44), "range")]})
    preq = codec.message("ParamRequest_LF")
    data = bytearray(codec.encode("ParamRequest_LF", {"Op": 1, "ParamId": 3, "Value": 0.0}, 1))
    val = preq.get_signal_by_name("Value")
    data[val.start // 8: val.start // 8 + 4] = struct.pack("<f", float("nan"))
    cases.append({"name": "error/range_float_nan", "frames": [
        frame(codec, preq.frame_id, e2e_protect(preq.frame_id, data, 2), "range")]})

    cases += added_cases(codec, random.Random(20261218))

    doc = {"dbc": "protocol/foot_bus.dbc",
           "e2e": "byte 0 counter, bytes 1-2 CRC-16/CCITT-FALSE LE over id_lo, id_hi, byte 0, bytes 3..",
           "expect_values": "physical values; compare with tolerance 1e-9 relative",
           "cases": cases}
    tmp = OUT.with_suffix(".tmp")
    tmp.write_text(json.dumps(doc, indent=1) + "\n")
    tmp.replace(OUT)
    print(f"wrote {OUT} ({len(cases)} cases)")


if __name__ == "__main__":
    main()
