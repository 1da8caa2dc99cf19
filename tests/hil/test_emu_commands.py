"""Host frames into the emulated foot running the real foot.elf: through FDCAN1's filters
and RX FIFO to the firmware, which answers on the bus (mode change, raw streaming,
parameter get, frames for another foot ignored)."""
import pytest

import emu_support as emu


@pytest.fixture(scope="module")
def image(tmp_path_factory):
    if not emu.FOOT_ELF.exists() or not emu.RUNNER.exists():
        pytest.fail(f"{emu.FOOT_ELF} or {emu.RUNNER} not built (make build)")
    path = tmp_path_factory.mktemp("cmd") / "lf.img"
    emu.flash(emu.FOOT_ELF, path, "LF")
    return path


def send_arg(t_s, name, values, counter=0):
    codec = emu.Codec()
    msg = codec.message(name)
    data = codec.encode(name, values, counter)
    return ["--send", f"{t_s:.6f} {msg.frame_id:03X}##1{data.hex().upper()}"]


def test_stream_raw_then_idle(image, tmp_path):
    args = send_arg(0.5, "FootCommand_LF", {"Command": 1, "Mode": 2, "StateRate_hz": 400, "RawRate_hz": 100})
    args += send_arg(1.0, "FootCommand_LF", {"Command": 1, "Mode": 0, "StateRate_hz": 400, "RawRate_hz": 100}, 1)
    frames, summary = emu.run([image], 1.5, tmp_path / "cmd.log", *args)
    decoded = emu.decode([f for f in frames if f[1] != 0x071])  # the host's own frames aside
    raw = [t for t, n, v in decoded if n == "RawImu_LF" or n == "RawAdc_LF"]
    states = [t for t, n, v in decoded if n == "FootState_LF"]
    assert raw and min(raw) > 0.5 and max(raw) < 1.01
    assert any(0.5 < t < 1.0 for t in states) and not any(t > 1.01 for t in states)
    beats = [v for t, n, v in decoded if n == "Heartbeat_LF"]
    assert beats[-1]["Mode"] == 0
    assert summary["feet"][0]["rx"] == 2


def test_frames_for_another_foot_are_filtered_out(image, tmp_path):
    args = send_arg(0.5, "FootCommand_RF", {"Command": 1, "Mode": 0, "StateRate_hz": 400, "RawRate_hz": 100})
    frames, summary = emu.run([image], 1.0, tmp_path / "rf.log", *args)
    states = [t for t, ident, _ in frames if ident == 0x021]
    assert any(t > 0.9 for t in states)  # LF still streams
    assert summary["feet"][0]["rx"] == 0
