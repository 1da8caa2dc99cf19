"""tools/sf_analysis.stones and sf_paper.walking's reductions on a synthetic truth.csv: the
share of stance samples on a stone, slip events, falls and the ratio's quartiles."""
import math

import numpy as np
import pytest

from sf_analysis.stones import stone_footholds
from sf_paper.walking import fall_time_s, priority0_slack, ratio_stats, slip_events

LEGS = ("LF", "RF", "LH", "RH")
DT = 0.0025


def write_truth(path, n, leg_columns, base_z=0.55, tilt_rad=None):
    """truth.csv with the columns the reductions read; leg_columns(leg, k) -> dict; base_z a
    height or a function of time."""
    cols = ["t_s", "base_z_m", "base_qw", "base_qx", "base_qy", "base_qz"]
    per_leg = ["contact", "pz_m", "nx", "ny", "nz", "slip_mps"]
    cols += [f"{l}_{c}" for l in LEGS for c in per_leg]
    rows = []
    for k in range(n):
        tilt = tilt_rad(k * DT) if tilt_rad else 0.0
        z = base_z(k * DT) if callable(base_z) else base_z
        row = [k * DT, z, math.cos(tilt / 2), math.sin(tilt / 2), 0.0, 0.0]
        for leg in LEGS:
            v = {"contact": 1, "pz_m": 0.0, "nx": 0.0, "ny": 0.0, "nz": 1.0, "slip_mps": 0.0,
                 **leg_columns(leg, k)}
            row += [v[c] for c in per_leg]
        rows.append(",".join(f"{x:.6f}" for x in row))
    path.write_text(",".join(cols) + "\n" + "\n".join(rows) + "\n")


def test_share_on_stones_counts_contacts_above_the_ground(tmp_path):
    incl = math.radians(20)
    def legs(leg, k):  # LF on the ground, the others on a 20 deg flank 5 cm up; RH half in swing
        if leg == "LF":
            return {}
        return {"pz_m": 0.05, "nx": math.sin(incl), "nz": math.cos(incl),
                "contact": 0 if (leg == "RH" and k % 2) else 1}
    write_truth(tmp_path / "truth.csv", 400, legs)
    r = stone_footholds(tmp_path, settle_s=0.5)
    assert r["feet"]["LF"]["on_stone_share"] == 0.0
    assert r["feet"]["RF"]["on_stone_share"] == 1.0
    assert r["feet"]["RH"]["stance_samples"] == pytest.approx(r["feet"]["RF"]["stance_samples"] / 2, abs=1)
    assert r["on_stone_share"] == pytest.approx(2.5 / 3.5, abs=0.01)
    assert r["inclination_deg"]["median"] == pytest.approx(20.0, abs=1e-3)
    assert r["feet"]["LF"]["inclination_deg"] is None


def test_slip_events_need_contact_speed_and_duration(tmp_path):
    def legs(leg, k):
        if leg == "LF" and 100 <= k < 120:    # 50 ms at 0.2 m/s: one event, 1 cm slid
            return {"slip_mps": 0.2}
        if leg == "RF" and 200 <= k < 202:    # 5 ms: too short
            return {"slip_mps": 0.5}
        if leg == "LH" and 300 <= k < 340:    # fast, but in swing
            return {"slip_mps": 0.5, "contact": 0}
        return {}
    write_truth(tmp_path / "truth.csv", 400, legs)
    events = slip_events(tmp_path, 0.0, 1.0)
    assert [e["leg"] for e in events] == ["LF"]
    assert events[0]["start_s"] == pytest.approx(100 * DT)
    assert events[0]["slid_m"] == pytest.approx(0.01, rel=1e-3)
    assert slip_events(tmp_path, 0.5, 1.0) == []


def test_fall_time_from_tilt(tmp_path):
    write_truth(tmp_path / "truth.csv", 800, lambda leg, k: {},
                tilt_rad=lambda t: math.radians(40) if t >= 1.5 else 0.0)
    assert fall_time_s(tmp_path) == pytest.approx(1.5)
    write_truth(tmp_path / "truth.csv", 800, lambda leg, k: {})
    assert fall_time_s(tmp_path) is None


def test_fall_time_from_sinking_or_height(tmp_path):
    # Down on its knees: level, still 0.5 m up, but 0.25 m below where it started.
    write_truth(tmp_path / "truth.csv", 800, lambda leg, k: {}, base_z=lambda t: 0.75 if t < 1.2 else 0.5)
    assert fall_time_s(tmp_path) == pytest.approx(1.2)
    write_truth(tmp_path / "truth.csv", 800, lambda leg, k: {}, base_z=lambda t: 0.75 if t < 1.2 else 0.6)
    assert fall_time_s(tmp_path) is None  # 0.15 m lower: a step down, not a fall
    write_truth(tmp_path / "truth.csv", 800, lambda leg, k: {}, base_z=lambda t: 0.45 if t < 1.0 else 0.3)
    assert fall_time_s(tmp_path) == pytest.approx(1.0)  # below 0.35 m


def test_priority0_slack_from_the_command_log(tmp_path):
    # footd's command log: 'none' before the WBC runs, then slack on ticks 10-12 only.
    rows = ["t_s,tick,hqp0_slack_sq"] + [f"{k * DT:.4f},{k},none" for k in range(5)]
    rows += [f"{k * DT:.4f},{k},{50.0 if 10 <= k <= 12 else 0.2}" for k in range(5, 40)]
    (tmp_path / "host_commands.csv").write_text("\n".join(rows) + "\n")
    assert priority0_slack(tmp_path) == (pytest.approx(10 * DT), 3)
    assert priority0_slack(tmp_path, min_sq=100.0) == (None, 0)


def test_ratio_stats_ignore_unloaded_samples():
    perp = np.array([100.0, 100.0, 100.0, 100.0, 0.0, -5.0])
    par = np.array([10.0, 20.0, 30.0, 40.0, 50.0, 50.0])
    s = ratio_stats(par, perp)
    assert s["samples"] == 4
    assert s["median"] == pytest.approx(0.25)
    assert s["p25"] == pytest.approx(0.175) and s["p75"] == pytest.approx(0.325)
    assert ratio_stats(par[4:], perp[4:])["median"] is None
