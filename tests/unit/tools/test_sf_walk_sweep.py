"""tools/walk_sweep.py and sf_paper.sweep without the bench: the sweep's summary, its table,
its JSON and its command line's refusals."""
import json
import subprocess
import sys

import pytest

from sf_paper.sweep import summarise, table, write
from sf_paper.walking import MAX_SPEED_SCALE, WALKS

ROWS = [
    {"walk": "tube", "mode": "standard", "seed": 1, "fell_at_s": None, "tilt20_s": None, "end_s": 17.0,
     "footd_rc": 0, "priority0_slack_s": 9.0, "priority0_slack_ticks": 3},
    {"walk": "tube", "mode": "standard", "seed": 2, "fell_at_s": 12.5, "tilt20_s": 12.25, "end_s": 17.0,
     "footd_rc": 0, "priority0_slack_s": 12.0, "priority0_slack_ticks": 400},
    {"walk": "tube", "mode": "terrain_aware", "seed": 1, "fell_at_s": 6.0, "tilt20_s": None, "end_s": 17.0,
     "footd_rc": 0, "priority0_slack_s": None, "priority0_slack_ticks": 0},
]


def test_summary_counts_the_walks_and_the_mean_time_to_a_fall_or_the_end():
    s = summarise(ROWS)
    assert s["walked"] == 1 and s["runs"] == 3
    assert s["mean_time_to_fall_or_end_s"] == pytest.approx((17.0 + 12.5 + 6.0) / 3)
    assert s["by_walk"]["tube"]["standard"] == {"walked": 1, "of": 2}
    assert s["by_walk"]["tube"]["terrain_aware"] == {"walked": 0, "of": 1}
    assert s["falls_after_priority0_slack"] == 1  # the walk that did not fall does not count


def test_table_has_a_column_per_seed_and_a_line_per_walk_and_controller():
    lines = table(ROWS).splitlines()
    assert "seed 1" in lines[0] and "seed 2" in lines[0]
    standard = next(l for l in lines if "standard" in l)
    assert "walks" in standard and "fell 12.50 (12.25)" in standard
    aware = next(l for l in lines if "terrain_aware" in l)
    assert "fell 6.00" in aware and aware.rstrip().endswith("-")  # seed 2 not run


def test_json_is_written_whole(tmp_path):
    path = tmp_path / "sweep" / "walks.json"
    write(ROWS, path)
    doc = json.loads(path.read_text())
    assert doc["runs"] == ROWS and doc["summary"]["walked"] == 1
    assert not list(path.parent.glob("*.tmp"))


@pytest.mark.parametrize("args, why", [(["--seeds", "1,x"], "comma-separated integers"),
                                       (["--seeds", "0"], "distinct positive"),
                                       (["--seeds", "2,2"], "distinct positive"),
                                       (["--walks", "moon"], "unknown walk"),
                                       (["--jobs", "0"], "at least 1"),
                                       (["--speed-scale", "-0.5"], "--speed-scale must be in"),
                                       (["--speed-scale", "2.5"], "--speed-scale must be in"),
                                       (["--speed-scale", "nan"], "--speed-scale must be in")])
def test_bad_arguments_are_refused_before_anything_runs(root, tmp_path, args, why):
    r = subprocess.run([sys.executable, str(root / "tools" / "walk_sweep.py"), "--out", str(tmp_path), *args],
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 2 and why in r.stderr, r.stderr
    assert not (tmp_path / "feet").exists()


def test_a_walk_at_another_speed_scales_every_commanded_velocity_and_nothing_else():
    stones = WALKS["stones"]
    assert any(vx for _, _, vx, _, _, _ in stones.profile)  # it walks forward
    half = stones.at_speed(0.5)
    for (t, r, vx, vy, wz, w), (t2, r2, vx2, vy2, wz2, w2) in zip(stones.profile, half.profile):
        assert (t2, r2, w2) == (t, r, w)
        assert (vx2, vy2, wz2) == pytest.approx((0.5 * vx, 0.5 * vy, 0.5 * wz))
    assert half.overrides == stones.overrides and half.locomotion == stones.locomotion
    in_place = stones.at_speed(0.0).footd_config()["locomotion"]["profile"]
    assert all(row["vx_mps"] == row["vy_mps"] == row["wz_radps"] == 0.0 for row in in_place)
    assert [row["walk"] for row in in_place] == [w for *_, w in stones.profile]  # still trots
    for bad in (-0.1, MAX_SPEED_SCALE + 0.1, float("nan")):
        with pytest.raises(ValueError, match="speed scale"):
            stones.at_speed(bad)
