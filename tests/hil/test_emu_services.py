"""Foot services on the emulated MCU running the real foot.elf, with the foot standing under
load: an update begin erases the whole staging area while FootState keeps streaming (the
longest gap is measured and printed); a tare and a calibration save under load are refused
with their status codes; a foot whose config page A is bad boots from page B as the right
node and says so; a save is written back into the image file through its symlink, into the
other page of the A/B pair, with no temporary file left behind."""
import struct

import pytest

import emu_support as emu

from sf_flash import board
from sf_flash.config_page import newest_config, parse_page_with_sequence

STAGING_BYTES = 224 * 1024  # the staging area is as large as the application slot


@pytest.fixture(scope="module")
def built():
    if not emu.FOOT_ELF.exists() or not emu.RUNNER.exists():
        pytest.fail(f"{emu.FOOT_ELF} or {emu.RUNNER} not built (make build)")


def send_arg(t_s, name, values, counter=0):
    codec = emu.Codec()
    data = codec.encode(name, values, counter)
    return ["--send", f"{t_s:.6f} {codec.message(name).frame_id:03X}##1{data.hex().upper()}"]


def fresh_image(tmp_path, node="LF", name="foot.img"):
    path = tmp_path / name
    emu.flash(emu.FOOT_ELF, path, node)
    return path


def longest_gap_ms(times, start, end):
    inside = [t for t in times if start <= t <= end]
    assert inside, (start, end)
    edges = [start] + inside + [end]
    return 1000.0 * max(b - a for a, b in zip(edges, edges[1:]))


def test_update_begin_keeps_foot_state_streaming(built, tmp_path):
    image = fresh_image(tmp_path)
    begin_s = 0.5
    args = send_arg(begin_s, "FwUpdateControl_LF", {"Op": 0, "ImageSize": STAGING_BYTES, "ImageCrc32": 0})
    frames, summary = emu.run([image], 4.0, tmp_path / "update.log", *args, "--scenario", "static",
                              "--load-n", "250")
    decoded = emu.decode([f for f in frames if f[1] != 0x0A1])
    status = [(t, v) for t, n, v in decoded if n == "FwUpdateStatus_LF"]
    assert status[0][1]["State"] == 5  # erasing, answered at once
    receiving = [t for t, v in status if v["State"] == 1]
    assert receiving, status
    done_s = receiving[0]
    states = [t for t, n, v in decoded if n == "FootState_LF"]
    gap = longest_gap_ms(states, begin_s, done_s)
    before = longest_gap_ms(states, 0.2, begin_s)
    print(f"update begin of {STAGING_BYTES // 1024} KiB: erase took {done_s - begin_s:.3f} s, "
          f"longest FootState gap {gap:.2f} ms during it ({before:.2f} ms before)")
    assert gap <= 3.5  # 400 Hz on the 1 ms loop: 2 or 3 ms
    assert 2.4 <= done_s - begin_s <= 2.7  # 112 pages x 22 ms, one after the other
    foot = summary["feet"][0]
    assert foot["flash_erases"] == STAGING_BYTES // board.PAGE_SIZE
    assert foot["resets"] == 1 and foot["watchdog_resets"] == 0 and foot["lockups"] == 0
    loaded = [v["Force_Z"] for t, n, v in decoded if n == "FootState_LF" and begin_s < t < done_s]
    assert min(loaded) > 200.0  # the wrench kept coming through the erase
    data = image.read_bytes()
    staging = board.STAGING_ADDR - board.FLASH_BASE
    assert data[staging:staging + STAGING_BYTES] == b"\xff" * STAGING_BYTES
    assert newest_config(data)[0] == 1  # the config pages were not part of the erase


def test_tare_and_save_refused_under_load(built, tmp_path):
    image = fresh_image(tmp_path)
    before = image.read_bytes()
    args = send_arg(0.5, "FootCommand_LF", {"Command": 2, "Mode": 0, "StateRate_hz": 0, "RawRate_hz": 0})
    args += send_arg(0.6, "ParamRequest_LF", {"Op": 1, "ParamId": 0x0100, "Value": 900.0})
    args += send_arg(0.7, "ParamRequest_LF", {"Op": 2, "ParamId": 0, "Value": 0.0}, 1)
    frames, _ = emu.run([image], 2.0, tmp_path / "tare.log", *args, "--scenario", "static", "--load-n", "250")
    decoded = emu.decode([f for f in frames if f[1] not in (0x071, 0x081)])
    replies = [v for t, n, v in decoded if n == "ParamReply_LF"]
    assert [r["Status"] for r in replies] == [5, 5]  # refused_loaded, refused_loaded
    assert replies[0]["Value"] == 800.0  # the calibration in effect, unchanged
    beats = [v for t, n, v in decoded if n == "Heartbeat_LF" and t > 0.55]
    assert beats[-1]["LastCommand"] == 2 and beats[-1]["LastCommandStatus"] == 1
    assert beats[-1]["CommandsRefused"] == 1
    late = [v["Force_Z"] for t, n, v in decoded if n == "FootState_LF" and t > 1.5]
    assert min(late) > 200.0  # not tared to zero
    assert image.read_bytes() == before  # nothing saved


def test_bad_page_a_boots_from_b(built, tmp_path):
    image = fresh_image(tmp_path, "RH")
    data = bytearray(image.read_bytes())
    data[board.CONFIG_OFFSET + 30] ^= 0x5A  # page A: bad CRC; page B still holds RH
    image.write_bytes(bytes(data))
    frames, summary = emu.run([image], 0.6, tmp_path / "b.log")
    decoded = emu.decode(frames)
    assert summary["feet"][0]["node"] == 4
    beats = [v for t, n, v in decoded if n == "Heartbeat_RH"]
    assert beats and beats[-1]["ConfigPageB"] == 1 and beats[-1]["ConfigValid"] == 1
    states = [v for t, n, v in decoded if n == "FootState_RH"]
    assert states and states[-1]["Fault_Config"] == 0
    assert not any(n.endswith("_LF") for t, n, v in decoded)  # never the defaults' LF


def test_save_is_written_back_through_the_symlink(built, tmp_path):
    real = fresh_image(tmp_path, "LH", "lh-real.img")
    links = tmp_path / "feet"
    links.mkdir()
    link = links / "lh.img"
    link.symlink_to(real)
    args = send_arg(0.3, "ParamRequest_LH", {"Op": 1, "ParamId": 0x0010, "Value": 47.5})
    args += send_arg(0.4, "ParamRequest_LH", {"Op": 2, "ParamId": 0, "Value": 0.0}, 1)
    frames, _ = emu.run([link], 0.8, tmp_path / "save.log", *args, "--scenario", "static", "--load-n", "0")
    decoded = emu.decode([f for f in frames if f[1] != 0x083])
    assert [v["Status"] for t, n, v in decoded if n == "ParamReply_LH"] == [0, 0]
    # The save runs in the background too: its reply comes after the page erase, FootState
    # keeps its rate meanwhile.
    states = [t for t, n, v in decoded if n == "FootState_LH"]
    save_reply = [t for t, n, v in decoded if n == "ParamReply_LH"][1]
    gap = longest_gap_ms(states, 0.35, 0.6)
    print(f"config save (unloaded): answered {1000 * (save_reply - 0.4):.1f} ms after the request, "
          f"longest FootState gap {gap:.1f} ms")
    assert gap <= 3.5
    assert 0.022 <= save_reply - 0.4 <= 0.030
    assert link.is_symlink()
    data = real.read_bytes()
    page_b = parse_page_with_sequence(data[board.CONFIG_B_OFFSET:board.CONFIG_B_OFFSET + board.PAGE_SIZE])
    page_a = parse_page_with_sequence(data[board.CONFIG_OFFSET:board.CONFIG_OFFSET + board.PAGE_SIZE])
    assert page_b[0] == 3 and page_b[2] == 1 and page_b[1]["contact_on_n"] == 47.5
    assert page_a[2] == 0 and page_a[1]["contact_on_n"] == 40.0  # the previous config, kept
    assert newest_config(data)[3] == "B"
    leftovers = [p.name for folder in (tmp_path, links) for p in folder.iterdir() if p.name.endswith(".tmp")]
    assert leftovers == []
    assert struct.unpack_from("<I", data, 0)[0] != 0xFFFFFFFF  # the application is still there
