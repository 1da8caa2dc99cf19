"""Fault injection on the emulated foot MCU running the real foot.elf: the firmware sees
ADC CRC errors, SPI bit errors, stuck and saturated sensors and an MCU reset the way it
would on the board, and reports them."""
import pytest

import emu_support as emu


@pytest.fixture(scope="module")
def image(tmp_path_factory):
    if not emu.FOOT_ELF.exists() or not emu.RUNNER.exists():
        pytest.fail(f"{emu.FOOT_ELF} or {emu.RUNNER} not built (make build)")
    path = tmp_path_factory.mktemp("faults") / "lf.img"
    emu.flash(emu.FOOT_ELF, path, "LF")
    return path


def run_with(image, tmp_path, *faults, duration_s=2.0, check_counter=True):
    args = []
    for fault in faults:
        args += ["--fault", fault]
    frames, summary = emu.run([image], duration_s, tmp_path / "f.log", "--load-n", 300, *args)
    decoded = emu.decode(frames, check_counter=check_counter)
    states = [(t, v) for t, n, v in decoded if n == "FootState_LF"]
    beats = [(t, v) for t, n, v in decoded if n == "Heartbeat_LF"]
    return states, beats, summary


def test_adc_crc_errors_are_counted_and_frames_dropped(image, tmp_path):
    states, beats, summary = run_with(image, tmp_path, "0.5@adc_crc=0.2")
    assert beats[-1][1]["AdcCrcErrors"] > 50
    assert beats[-1][1]["AdcOk"] == 1  # isolated bad frames are dropped, the ADC is not reset
    assert sum(v["WrenchValid"] for t, v in states if t > 1.0) > 0.9 * len([1 for t, _ in states if t > 1.0])


def test_spi_bit_errors_on_the_adc_bus_break_its_crc(image, tmp_path):
    _, beats, summary = run_with(image, tmp_path, "0.5@spi2_ber=0.001")
    assert beats[-1][1]["AdcCrcErrors"] > 0


def test_saturated_adc_never_passes_for_a_valid_wrench(image, tmp_path):
    # Every bridge at + full scale: the firmware flags saturation, and since the codes no
    # longer change it soon declares the ADC stuck; it never reports a plain valid wrench.
    states, _, _ = run_with(image, tmp_path, "1.0@adc_saturated")
    late = [v for t, v in states if t > 1.005]  # the frame averaging across the onset aside
    assert late and all(v["Saturated_Fz"] == 1 or v["WrenchValid"] == 0 for v in late)
    assert any(v["Saturated_Fz"] == 1 for v in late)
    assert all(v["Saturated_Fz"] == 0 and v["WrenchValid"] == 1 for t, v in states if 0.5 < t < 1.0)


def test_overload_beyond_the_range_sets_the_flag(image, tmp_path):
    frames, _ = emu.run([image], 1.5, tmp_path / "over.log", "--load-n", 1300)
    states = [v for t, n, v in emu.decode(frames) if n == "FootState_LF" and t > 0.5]
    assert states and all(v["Saturated_Fz"] == 1 for v in states)
    assert all(v["Saturated_Fxy"] == 0 for v in states)


def test_stuck_imu_is_detected(image, tmp_path):
    states, beats, _ = run_with(image, tmp_path, "1.0@sole_stuck")
    assert beats[-1][1]["ImuSoleFaults"] > 0
    assert any(v["Fault_ImuSole"] == 1 for t, v in states if t > 1.0)


def test_mcu_reset_reboots_the_firmware(image, tmp_path):
    _, beats, summary = run_with(image, tmp_path, "1.0@reset", duration_s=2.5, check_counter=False)
    assert summary["feet"][0]["resets"] == 2
    uptimes = [(t, v["Uptime_ms"]) for t, v in beats]
    after = [u for t, u in uptimes if t > 1.0]
    assert after and after[0] < 200  # counting again from the reset at 1.0 s
    assert beats[-1][1]["Reboots"] >= 1
