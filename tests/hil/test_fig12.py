"""Paper Fig. 12 (with Fig. 8's experiment): the front plank of the V ramps up at 1 deg/s from
19 deg under ANYmal standing with footd; the slope at which each controller starts to slip,
and F_par/F_perp of the front feet against that slope. Slip is the bench's (summary.json
feet_at_end.<leg>, hil_sim/bench/src/slip.hpp): the sole's contact patch sliding 2 cm over
the plank, tracked from 2 s into the run; a sole tipping onto its edge with the ankle at its
stop is reported apart, as "sole not flat" (dotted in the figure), and is not slip. Both runs
start from the scenario's own posture with the default scenario's base-state noise.
Measured (impratio 1000, pyramidal cone): the standard controller's front feet slip first
(LF at 31.6 deg, breaking away at F_par/F_perp 0.576, RF at 0.600, against the friction of
0.6; the pyramid's limit lies in [mu / sqrt(2), mu] by direction; RF's sole tips 0.15 deg of
ramp after LF's slip), then the robot tips over (~16 s,
the WBC failing to solve from then on); terrain-aware holds all 17 s (36 deg) with no foot
sliding more than 0.3 mm. Writes out/paper/fig12.png and fig12.json."""
import csv
import math

import numpy as np
import pytest

import paper_walks
from paper_support import save_figure
from sf_paper import LEGS, foot_series

import matplotlib.pyplot as plt

MODES = ("standard", "terrain_aware")
DURATION_S = paper_walks.VARIABLE_PITCH_DURATION_S  # the ramp reaches 36 deg
ANCHOR_S = 2.0  # SlipDetector::kAnchorS: the ratio is plotted from when slip is tracked
SLOPE_BIN_DEG = 0.5
FRICTION = 0.6  # variable_pitch.yaml
CREEP_BOUND_M = 0.002  # a foot that never slips: sliding path below the friction limit


def _first(feet, onset_key):
    """(leg, that foot's numbers) of the earliest onset of `onset_key`, or (None, None)."""
    hit = [(feet[leg][onset_key], leg) for leg in LEGS if feet[leg][onset_key] >= 0]
    return (min(hit)[1], feet[min(hit)[1]]) if hit else (None, None)


def _base_tilt_deg(out, t_s):
    """The base's tilt from the vertical in truth.csv's row at t_s."""
    with open(out / "truth.csv") as f:
        for row in csv.DictReader(f):
            if float(row["t_s"]) >= t_s:
                qx, qy = float(row["base_qx"]), float(row["base_qy"])
                return math.degrees(math.acos(max(-1.0, min(1.0, 1 - 2 * (qx * qx + qy * qy)))))
    return None


def _front_ratio_by_slope(series, until_s):
    """Mean F_par/F_perp of LF and RF (on the ramping plank) per SLOPE_BIN_DEG bin of the
    ramp's slope, up to `until_s`: {bin centre deg: ratio}."""
    slope = np.concatenate([series[l]["slope_a_deg"][series[l]["t_s"] <= until_s]
                            for l in ("LF", "RF")])
    ratio = np.concatenate([series[l]["ft_ratio"][series[l]["t_s"] <= until_s]
                            for l in ("LF", "RF")])
    bins = np.floor(slope / SLOPE_BIN_DEG).astype(int)
    return {float((b + 0.5) * SLOPE_BIN_DEG): float(np.nanmean(ratio[bins == b]))
            for b in np.unique(bins)}


@pytest.fixture(scope="module")
def fig12(feet_images):
    numbers = {}
    for mode in MODES:
        run = paper_walks.variable_pitch(mode, feet_images)  # Fig. 8 reads the same runs
        feet = run.summary["feet_at_end"]
        slip_leg, slip = _first(feet, "slip_onset_s")
        tilt_leg, tilt = _first(feet, "sole_not_flat_onset_s")
        series, _ = foot_series(run.out, ANCHOR_S)
        until_s = slip["slip_onset_s"] + 1.0 if slip else DURATION_S
        first_event = None
        if slip or tilt:
            first_event = "slip" if slip and (not tilt or slip["slip_onset_s"] <=
                                               tilt["sole_not_flat_onset_s"]) else "sole not flat"
        numbers[mode] = {
            "feet": {leg: {k: v for k, v in feet[leg].items() if k not in ("contact_normal",)}
                     for leg in LEGS},
            "slip_leg": slip_leg,
            "slip_onset_s": slip["slip_onset_s"] if slip else None,
            "slope_at_slip_deg": slip["slope_at_slip_deg"] if slip else None,
            "ratio_at_slip": slip["ratio_at_slip"] if slip else None,
            "not_flat_leg": tilt_leg,
            "slope_at_not_flat_deg": tilt["slope_at_not_flat_deg"] if tilt else None,
            "first_event": first_event,
            "base_tilt_at_slip_deg": _base_tilt_deg(run.out, slip["slip_onset_s"]) if slip else None,
            "final_slope_deg": float(series["LF"]["slope_a_deg"][-1]),
            "front_ratio_by_slope": _front_ratio_by_slope(series, until_s),
            "fell": run.summary["fell"],
            "max_tilt_deg": run.summary["max_tilt_deg"],
            "verdict": run.summary["verdict"],
            "friction": run.summary["slip"]["friction"],
            "bench_rc": run.bench_rc,
            "footd_rc": run.footd_rc,
            "failed_solves": run.health.get("failed_solves"),
        }
    fig, ax = plt.subplots(figsize=(6, 3.8))
    for mode, color in zip(MODES, ("tab:blue", "tab:red")):
        curve = numbers[mode]["front_ratio_by_slope"]
        ax.plot(list(curve), list(curve.values()), color=color,
                label=f"{mode.replace('_', '-')} (front feet)")
        if numbers[mode]["slope_at_slip_deg"] is not None:
            ax.axvline(numbers[mode]["slope_at_slip_deg"], color=color, linestyle="--")
        if numbers[mode]["slope_at_not_flat_deg"] is not None:
            ax.axvline(numbers[mode]["slope_at_not_flat_deg"], color=color, linestyle=":")
    ax.set_xlabel("slope of the ramping plank [deg] (dashed: first slip; dotted: first sole "
                  "not flat)", fontsize=8)
    ax.set_ylabel("F_par / F_perp")
    ax.set_title("Fig. 12: variable pitch (1 deg/s from 19 deg, friction 0.6)")
    ax.legend()
    save_figure("fig12", {"duration_s": DURATION_S, "anchor_s": ANCHOR_S, "runs": numbers}, fig)
    return numbers


@pytest.mark.slow
def test_terrain_aware_run_completes_solving_every_tick_without_a_slip(fig12):
    ta = fig12["terrain_aware"]
    assert (ta["footd_rc"], ta["bench_rc"], ta["failed_solves"], ta["fell"]) == (0, 0, 0, False), ta
    assert ta["verdict"]["slipped_feet"] == [] and ta["verdict"]["not_flat_feet"] == [], ta
    for leg in LEGS:  # creep below the friction limit is bounded
        assert ta["feet"][leg]["creep_m"] < CREEP_BOUND_M, (leg, ta["feet"][leg])


@pytest.mark.slow
def test_the_standard_controller_slips_first_then_tips_over(fig12):
    std = fig12["standard"]
    assert std["first_event"] == "slip", std  # the patch slides before any sole tips
    assert std["footd_rc"] == 0, std  # footd runs to the bench's end, damping once it fails
    assert std["fell"] and std["bench_rc"] == 1 and not std["verdict"]["stood"], std
    assert {"LF", "RF"} <= set(std["verdict"]["slipped_feet"]), std
    assert std["base_tilt_at_slip_deg"] < 10.0, std  # standing when it slips: the fall follows
    # (With the WBC's joint-limit rows its relaxed level-1 solve also succeeds for a robot on
    # its side: failed_solves is 0 now, so it is no sign of the fall any more.)


@pytest.mark.slow
def test_slip_happens_at_the_friction_limit(fig12):
    """F_par/F_perp where the slide that reached 2 cm began (the break-away) lies between the
    pyramidal cone's limits: mu / sqrt(2) along the contact frame's diagonal and mu along its
    tangents (measured 0.576 and 0.600 for the front feet)."""
    std = fig12["standard"]
    assert std["friction"] == FRICTION
    assert FRICTION / math.sqrt(2) * 0.95 <= std["ratio_at_slip"] <= FRICTION * 1.05, std


@pytest.mark.slow
def test_terrain_aware_holds_a_steeper_slope_before_slipping(fig12):
    standard = fig12["standard"]["slope_at_slip_deg"]
    ta = fig12["terrain_aware"]
    held = ta["slope_at_slip_deg"] if ta["slope_at_slip_deg"] is not None \
        else ta["final_slope_deg"]  # never slipped: held at least the final slope
    assert held > standard, (held, standard, fig12)


@pytest.mark.slow
def test_terrain_aware_ratio_lower_at_every_slope_before_the_standard_slips(fig12):
    standard = fig12["standard"]["front_ratio_by_slope"]
    ta = fig12["terrain_aware"]["front_ratio_by_slope"]
    limit = fig12["standard"]["slope_at_slip_deg"]
    common = [s for s in standard if s in ta and s < limit]
    assert common, (standard, ta)
    for slope in common:
        assert ta[slope] < standard[slope], (slope, ta[slope], standard[slope])
