"""Paper Fig. 12 (with Fig. 8's experiment): the front plank of the V ramps up at 1 deg/s from
19 deg under ANYmal standing with footd; the slope at which each controller starts to slip,
and F_par/F_perp of the front feet against that slope. Slip is the bench's (summary.json
feet_at_end.<leg>.slip_onset_s / slope_at_slip_deg, hil_sim/bench/src/slip.hpp): a sole
sliding 2 cm over the surface under it from where it stood 2 s into the run, once footd's
hand-over to the WBC has settled. Writes out/paper/fig12.png and fig12.json."""
import numpy as np
import pytest

from paper_support import HOST, run_dir, save_figure
from sf_paper import LEGS, foot_series, run_closed_loop, scenario_text

import matplotlib.pyplot as plt

MODES = ("standard", "terrain_aware")
DURATION_S = 17.0  # the ramp reaches 36 deg; terrain-aware slips at ~33
ANCHOR_S = 2.0  # SlipDetector::kAnchorS: the ratio is plotted from when slip is tracked
SLOPE_BIN_DEG = 0.5
# The stance of v_planks_host (front shanks upright, hind shanks leaning back): the scenario's
# own (0.2/0.3 rad, made for passive runs) puts the standard controller's front ankles out of
# their ROM at the hand-over and it falls within a second, before any slope is tested.
START = {"posture": {"bend_rad": 0.6, "shank_tilt_front_rad": 0.0, "shank_tilt_hind_rad": 0.5}}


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
    scenario = scenario_text("variable_pitch", duration_s=DURATION_S, start=START,
                             **HOST)
    numbers = {}
    for mode in MODES:
        run = run_closed_loop(scenario, run_dir("fig12", mode), feet_images, mode)
        feet = run.summary["feet_at_end"]
        slipped = {leg: feet[leg] for leg in LEGS if feet[leg]["slip_onset_s"] >= 0}
        first = min(slipped.values(), key=lambda f: f["slip_onset_s"]) if slipped else None
        series, _ = foot_series(run.out, ANCHOR_S)
        until_s = first["slip_onset_s"] + 1.0 if first else DURATION_S
        numbers[mode] = {
            "feet": {leg: {k: feet[leg][k] for k in ("slip_onset_s", "slope_at_slip_deg",
                                                      "slide_max_m")} for leg in LEGS},
            "slip_onset_s": first["slip_onset_s"] if first else None,
            "slope_at_slip_deg": first["slope_at_slip_deg"] if first else None,
            "final_slope_deg": float(series["LF"]["slope_a_deg"][-1]),
            "front_ratio_by_slope": _front_ratio_by_slope(series, until_s),
            "fell": run.summary["fell"],
        }
    fig, ax = plt.subplots(figsize=(6, 3.8))
    for mode, color in zip(MODES, ("tab:blue", "tab:red")):
        curve = numbers[mode]["front_ratio_by_slope"]
        ax.plot(list(curve), list(curve.values()), color=color,
                label=f"{mode.replace('_', '-')} (front feet)")
        if numbers[mode]["slope_at_slip_deg"] is not None:
            ax.axvline(numbers[mode]["slope_at_slip_deg"], color=color, linestyle="--")
    ax.set_xlabel("slope of the ramping plank [deg] (dashed: first slip)")
    ax.set_ylabel("F_par / F_perp")
    ax.set_title("Fig. 12: variable pitch (1 deg/s from 19 deg, friction 0.6)")
    ax.legend()
    save_figure("fig12", {"duration_s": DURATION_S, "anchor_s": ANCHOR_S, "runs": numbers}, fig)
    return numbers


@pytest.mark.slow
def test_the_standard_controller_slips_on_the_ramp(fig12):
    assert fig12["standard"]["slope_at_slip_deg"] is not None, fig12["standard"]["feet"]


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
