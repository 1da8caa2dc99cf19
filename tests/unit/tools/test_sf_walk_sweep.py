"""tools/walk_sweep.py and sf_paper.sweep without the bench: the sweep's summary, its table,
its JSON and its command line's refusals."""
import json
import subprocess
import sys

import pytest

from sf_paper.sweep import summarise, table, write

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
                                       (["--jobs", "0"], "at least 1")])
def test_bad_arguments_are_refused_before_anything_runs(root, tmp_path, args, why):
    r = subprocess.run([sys.executable, str(root / "tools" / "walk_sweep.py"), "--out", str(tmp_path), *args],
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 2 and why in r.stderr, r.stderr
    assert not (tmp_path / "feet").exists()
