"""sf_paper.touchdowns on a synthetic sweep: touch-downs from footd's contact set, the true
contact normal's tilt and the slide after each, the tilt bands and the falls they preceded."""
import json
import math

import numpy as np
import pytest

from sf_paper import touchdowns as td
from sf_paper.sweep import run_dir

LEGS = ("LF", "RF", "LH", "RH")
DT = 0.0025
N = 2400  # 6 s
TILT = math.radians(45.0)


def write_csv(path, columns):
    names = list(columns)
    rows = np.column_stack([columns[c] for c in names])
    path.write_text(",".join(names) + "\n" + "\n".join(",".join(f"{x:.6f}" for x in r) for r in rows) + "\n")


def write_run(out):
    """LF touches down at 4.5 s on a 45 deg flank and slides at 0.1 m/s for 0.1 s; RF stands
    throughout; LH touches down at 4.25 s and its sole is off the ground again 50 ms later;
    RH touches down at 2.5 s, before the walk."""
    out.mkdir(parents=True)
    t = np.arange(N) * DT
    k = np.arange(N)
    footd = {"LF": k >= 1800, "RF": np.ones(N, bool), "LH": k >= 1700, "RH": k >= 1000}
    cmd = {"t_s": t, **{f"{leg}_contact": footd[leg].astype(float) for leg in LEGS}}
    write_csv(out / "host_commands.csv", cmd)
    truth = {"t_s": t}
    for leg in LEGS:
        contact = footd[leg] & ~((leg == "LH") & (k >= 1705))
        truth[f"{leg}_contact"] = contact.astype(float)
        truth[f"{leg}_nz"] = np.where(leg == "LF", math.cos(TILT), 1.0) * np.ones(N)
        truth[f"{leg}_slip_mps"] = np.where((leg == "LF") & (k >= 1800) & (k < 1840), 0.1, 0.0)
    write_csv(out / "truth.csv", truth)


def test_touchdowns_read_the_true_tilt_and_slide_after_each(tmp_path):
    write_run(tmp_path / "run")
    found = {f["leg"]: f for f in td.touchdowns(tmp_path / "run")}
    assert set(found) == {"LF", "LH"}  # RF never touched down, RH before the walk
    assert found["LF"]["t_s"] == pytest.approx(4.5)
    assert found["LF"]["tilt_deg"] == pytest.approx(45.0, abs=1e-3)
    assert found["LF"]["slide_m"] == pytest.approx(0.01, rel=0.03)
    assert found["LH"]["tilt_deg"] is None and found["LH"]["slide_m"] == 0.0


def test_bands_count_the_touchdowns_within_a_second_before_their_runs_fall():
    lf = {"leg": "LF", "t_s": 4.5, "tilt_deg": 45.0, "slide_m": 0.02}
    lh = {"leg": "LH", "t_s": 4.25, "tilt_deg": None, "slide_m": 0.0}
    late = {"leg": "RF", "t_s": 5.5, "tilt_deg": 15.0, "slide_m": 0.0}  # after the fall: left out
    rows = td.by_tilt([([lf, lh, late], 5.0), ([dict(lf, slide_m=0.04), dict(lh, t_s=3.0)], None)])
    band = {r["lo_deg"]: r for r in rows}
    assert band[40.0]["n"] == 2 and band[40.0]["before_fall"] == 1
    assert band[40.0]["slide_mean_m"] == pytest.approx(0.03)
    assert band[None]["n"] == 2 and band[None]["before_fall"] == 1
    assert band[10.0]["n"] == 0 and band[10.0]["slide_mean_m"] is None
    assert sum(r["n"] for r in rows) == 4
    text = td.format_rows(rows)
    assert "40-50 deg" in text and "no contact" in text and "1 (50 %)" in text


def test_command_line_reads_a_sweep_and_refuses_what_is_not_one(tmp_path, capsys):
    write_run(run_dir(tmp_path, "stones", "standard", 1))
    (tmp_path / "walks.json").write_text(json.dumps(
        {"runs": [{"walk": "stones", "mode": "standard", "seed": 1, "fell_at_s": 5.0}]}))
    assert td.main([str(tmp_path)]) == 0
    assert "40-50 deg" in capsys.readouterr().out
    assert td.main([str(tmp_path / "nothing")]) == 1
    assert "walks.json" in capsys.readouterr().err
    assert td.main([]) == 2
