"""The bus-load budget in protocol/README.md is what tools/busload.py computes from the DBC."""
import pathlib

import busload

README = (pathlib.Path(__file__).resolve().parents[3] / "protocol" / "README.md").read_text()


def total_percent(raw):
    return round(100 * sum(row[-1] for row in busload.budget(raw)), 2)


def test_readme_totals_match_the_model():
    assert f"**{total_percent('none'):.2f} %**" in README
    assert f"{total_percent('one'):.2f} %" in README
    assert f"{total_percent('all'):.2f} %" in README


def test_streaming_leaves_headroom_and_full_raw_on_all_feet_does_not_fit():
    assert total_percent("none") < 30.0
    assert total_percent("all") > 90.0


def test_frame_time_grows_with_length_and_falls_with_data_rate():
    assert busload.frame_time_s(48) > busload.frame_time_s(8)
    assert busload.frame_time_s(48, data_bps=2e6) > busload.frame_time_s(48, data_bps=5e6)
    # without rate switching an 8-byte FD frame is 34 + 112 bits worst case: 146 us at 1 Mbit/s
    assert abs(busload.frame_time_s(8, 1e6, 1e6) - 146e-6) < 1e-9
