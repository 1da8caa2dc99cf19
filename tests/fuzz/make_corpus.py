#!/usr/bin/env python3
"""Writes the checked-in seed corpora of the frame fuzz targets (tests/fuzz/corpus/<target>/)
from the golden vectors (protocol/vectors/vectors.json) and a few command sequences made with
the protocol's Python codec. Deterministic; rerun after a DBC or vector change and commit:

    .venv/bin/python tests/fuzz/make_corpus.py

Record format (tests/fuzz/fuzz_frames.h): flags (bit 0: the harness protects the frame), ID
little-endian (2 bytes), length, payload. Every vector frame is written twice: as it is and
flagged for protection, so mutations of its payload get past the CRC to the value checks.
The YAML parser targets are seeded with the example files themselves (see CMakeLists.txt)
plus the few edge cases in their corpus folders.
"""
import json
import pathlib
import re
import shutil
import struct

ROOT = pathlib.Path(__file__).resolve().parents[2]
from sf_protocol import Codec  # noqa: E402
from sf_protocol.generated import BY_ID, MsgType, Node  # noqa: E402

CORPUS = ROOT / "tests" / "fuzz" / "corpus"
PROTECT = 0x01
ROBOT_BUS_FIRST_ID = min(i for i, (_, msg, _) in BY_ID.items() if msg.BUS == "robot")
TO_FOOT_TYPES = {MsgType.TimeSync, MsgType.ContactHint, MsgType.FootCommand,    # host -> foot(s)
                 MsgType.ParamRequest, MsgType.FwUpdateControl, MsgType.FwUpdateData}
FROM_FOOT_TYPES = {MsgType.FootState, MsgType.Heartbeat, MsgType.ParamReply}    # read by the driver
NODE_LF, NODE_ALL = Node.LF, Node.ALL


def record(can_id, data, flags=0):
    return bytes([flags]) + struct.pack("<H", can_id) + bytes([len(data)]) + bytes(data)


def write(target, name, frames):
    folder = CORPUS / target
    folder.mkdir(parents=True, exist_ok=True)
    (folder / (re.sub(r"[^A-Za-z0-9_.-]", "_", name) + ".bin")).write_bytes(b"".join(frames))


def for_firmware(can_id):
    return can_id < ROBOT_BUS_FIRST_ID and (can_id >> 4) in TO_FOOT_TYPES \
        and (can_id & 0xF) in (NODE_LF, NODE_ALL)


def for_host(can_id):
    return can_id >= ROBOT_BUS_FIRST_ID or (can_id >> 4) in FROM_FOOT_TYPES


def command_sequences(codec):
    """Host -> LF sessions a fuzzer would take long to find: mode, tare, parameters, update."""
    seq = {}
    enc = lambda name, values, counter: record(codec.message(name).frame_id,
                                               codec.encode(name, values, counter))
    seq["set_mode_stream_then_hint"] = [
        enc("TimeSync", {"HostTime_us": 123456789}, 0),
        enc("FootCommand_LF", {"Command": 1, "Mode": 1, "StateRate_hz": 400, "RawRate_hz": 0}, 0),
        enc("ContactHint", {"Hint_LF": 2, "Hint_RF": 1}, 0),
        enc("FootCommand_ALL", {"Command": 1, "Mode": 2, "StateRate_hz": 100, "RawRate_hz": 250}, 0)]
    seq["tare_reboot_clear"] = [
        enc("FootCommand_LF", {"Command": 2}, 1), enc("FootCommand_LF", {"Command": 4}, 2),
        enc("FootCommand_LF", {"Command": 3}, 3)]
    seq["params_get_set_save"] = [
        enc("ParamRequest_LF", {"Op": 0, "ParamId": 0x0003}, 0),
        enc("ParamRequest_LF", {"Op": 1, "ParamId": 0x0010, "Value": 80.0}, 1),
        enc("ParamRequest_LF", {"Op": 1, "ParamId": 0x0105, "Value": -2.5}, 2),
        enc("ParamRequest_LF", {"Op": 1, "ParamId": 0x0200, "Value": 2.0}, 3),
        enc("ParamRequest_LF", {"Op": 2}, 4)]
    chunk = {f"Data{i}": 0x0102030405060708 * (i + 1) for i in range(6)}
    seq["fw_update_begin_data_commit"] = [
        enc("FwUpdateControl_LF", {"Op": 0, "ImageSize": 96, "ImageCrc32": 0x12345678}, 0),
        enc("FwUpdateData_LF", dict(chunk, Offset=0, Length=48), 0),
        enc("FwUpdateData_LF", dict(chunk, Offset=48, Length=48), 1),
        enc("FwUpdateControl_LF", {"Op": 1}, 1),
        enc("FwUpdateControl_LF", {"Op": 2}, 2)]
    return seq


def main():
    codec = Codec()
    vectors = json.loads((ROOT / "protocol" / "vectors" / "vectors.json").read_text())
    for target in ("fuzz_protocol_frame", "fuzz_firmware_rx", "fuzz_host_frames"):
        shutil.rmtree(CORPUS / target, ignore_errors=True)
    for case in vectors["cases"]:
        frames = [(f["id"], bytes.fromhex(f["data"])) for f in case["frames"]]
        for flags, suffix in ((0, ""), (PROTECT, ".protected")):
            recs = [record(i, d, flags) for i, d in frames]
            write("fuzz_protocol_frame", case["name"] + suffix, recs)
            fw = [record(i, d, flags) for i, d in frames if for_firmware(i)]
            if fw:
                write("fuzz_firmware_rx", case["name"] + suffix, fw)
            host = [record(i, d, flags) for i, d in frames if for_host(i)]
            if host:
                write("fuzz_host_frames", case["name"] + suffix, host)
    for name, frames in command_sequences(codec).items():
        write("fuzz_firmware_rx", name, frames)
        write("fuzz_protocol_frame", name, frames)
    count = sum(1 for _ in CORPUS.rglob("*.bin"))
    print(f"wrote {count} seeds under {CORPUS.relative_to(ROOT)}")


if __name__ == "__main__":
    main()
