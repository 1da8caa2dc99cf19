"""`make run` end to end (tools/run_paper.py): both controllers stand on the default scenario
and summary.json holds the promised numbers for every controller and foot."""
import json
import math
import re

import pytest

import run_paper


@pytest.mark.slow
def test_make_run_writes_the_table_numbers_for_both_controllers(tmp_path, capsys):
    assert run_paper.main(["--out", str(tmp_path)]) == 0
    summary = json.loads((tmp_path / "summary.json").read_text())
    for mode in ("standard", "terrain_aware"):
        assert not summary[mode]["fell"]
        assert summary[mode]["foot_frame_decode_errors"] == {}
        assert 0.15 < summary[mode]["foot_bus_load"] < 0.30
        for leg in ("LF", "RF", "LH", "RH"):
            foot = summary[mode]["feet"][leg]
            for key in ("ft_ratio_mean", "normal_error_deg", "plane_normal_error_deg"):
                assert math.isfinite(foot[key]), (mode, leg, key)
            assert foot["samples"] > 1500  # 5 s after settling at 400 Hz
    for leg in ("LF", "RF", "LH", "RH"):
        std, ta = summary["standard"]["feet"][leg], summary["terrain_aware"]["feet"][leg]
        assert ta["ft_ratio_mean"] <= 0.35 * std["ft_ratio_mean"], leg
        assert ta["normal_error_deg"] <= 2.0 <= 15.0 <= ta["plane_normal_error_deg"], leg
    for png in ("forces.png", "normals.png", "fig06.png", "fig06_standard.png",
                "fig06_terrain_aware.png"):
        assert (tmp_path / png).stat().st_size > 10_000
    for mode in ("standard", "terrain_aware"):  # Fig. 6 video and the Foxglove recording
        assert (tmp_path / f"{mode}.mp4").stat().st_size > 10_000
        assert (tmp_path / mode / "run.mcap").stat().st_size > 100_000
        assert (tmp_path / mode / "host_commands.csv").stat().st_size > 100_000
    table = capsys.readouterr().out
    rows = re.findall(r"^(standard|terrain_aware) +(LF|RF|LH|RH) ", table, re.MULTILINE)
    assert sorted(rows) == sorted((m, leg) for m in ("standard", "terrain_aware")
                                  for leg in ("LF", "RF", "LH", "RH")), table
    for mode in ("standard", "terrain_aware"):  # the estimator line of each controller
        assert re.search(rf"^{mode} +drift [0-9.]+ cm \(vs feet", table, re.MULTILINE), table
    walking = summary["walking"]  # issue 13, point 9: both controllers trot on the V planks
    assert walking["walk"] == "v_planks"
    for mode in ("standard", "terrain_aware"):
        w = walking[mode]
        assert w["ratio"]["samples"] > 200, (mode, w["ratio"])
        assert w["ratio"]["p25"] <= w["ratio"]["median"] <= w["ratio"]["p75"], (mode, w["ratio"])
        assert w["slip_events"] >= 0 and math.isfinite(w["estimator_drift_at_window_end_m"]), w
        assert re.search(rf"^walk +{mode} +[0-9.]+-[0-9.]+ +[0-9.]+ +[0-9.]+ +[0-9.]+ +[0-9]+ ",
                         table, re.MULTILINE), table
    for png in ("walking_forces.png", "walking_lf.png"):
        assert (tmp_path / "walking" / png).stat().st_size > 10_000
