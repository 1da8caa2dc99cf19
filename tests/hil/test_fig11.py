"""Paper Fig. 11: F_par/F_perp of the standard against the terrain-aware controller standing
on the V planks in pitch and roll, in the sewer tube and on the stones. footd in lockstep with
the bench (host-mode variants of the passive scenarios), firmware on four emulated feet.
Writes out/paper/fig11.png and fig11.json."""
import pytest

from paper_support import (HOST, SETTLE_AFTER_STAND_UP_S, STANCE_DURATION_S, feet_only, over_feet, run_dir, save_figure,
                           stance_settle_s)
from sf_paper import LEGS, foot_metrics, run_closed_loop, scenario_text

import matplotlib.pyplot as plt

DURATION_S = STANCE_DURATION_S
MODES = ("standard", "terrain_aware")
# (label, scenario, overrides) in the paper's order 1..4; every run from the scenario's own
# start with the default scenario's robot-bus settings (paper_support.HOST), footd on its own
# state estimate. Measured (mean F_par/F_perp over the feet, standard -> terrain-aware):
# V pitch 0.451 -> 0.027, stones 0.123 -> 0.142 (RH on its sole's edge on a stone flank:
# 0.478 -> 0.477). On the bench's base state (before the estimator): V pitch 0.441 -> 0.010,
# V roll 0.484 -> 0.031, sewer tube 0.501 -> 0.438, stones 0.129 -> 0.014.
# In the tube the staves sit ~25 deg in roll under the feet, beyond the ankle's 15 deg roll
# stop, so the soles do not lie on the surface and the terrain-aware controller gains little.
# (The stones from 0.4 m back, where an older version of this test started, put three
# soles on flanks steeper than the ankle's range: 0.252 -> 0.269.)
# The finding is about the V planks; tube and stones are measured and plotted, and
# both controllers must stand there and solve every tick.
TERRAINS = (("V pitch", "v_planks_host", {}),
            ("V roll", "v_planks_roll", {}),
            ("sewer tube", "sewer_tube", {}),
            ("stones", "stones", {}))
V_PLANKS_FACTOR = 0.35  # issue 7: terrain-aware <= 0.35 x standard on the V planks


@pytest.fixture(scope="module")
def fig11(feet_images):
    numbers = {}
    for label, base, overrides in TERRAINS:
        scenario = scenario_text(base, duration_s=DURATION_S, **HOST,
                                 **overrides)
        numbers[label] = {"scenario": base, "overrides": overrides}
        for mode in MODES:
            run = run_closed_loop(scenario, run_dir("fig11", f"{base}_{mode}"), feet_images, mode)
            assert run.footd_rc == 0 and not run.summary["fell"], \
                (label, mode, run.summary["max_tilt_deg"], run.footd_log[-2000:])
            settle_s = stance_settle_s(run)
            metrics = feet_only(foot_metrics(run.out, settle_s))
            numbers[label][mode] = {"settle_s": settle_s, "ft_ratio": over_feet(metrics, "ft_ratio_mean"),
                                    "feet": metrics,
                                    "failed_solves": run.health.get("failed_solves")}
    fig, ax = plt.subplots(figsize=(6, 3.8))
    for k, (mode, color) in enumerate(zip(MODES, ("tab:blue", "tab:red"))):
        x = [i + (k - 0.5) * 0.4 for i in range(len(TERRAINS))]
        r = [numbers[label][mode]["ft_ratio"] for label, _, _ in TERRAINS]
        ax.bar(x, [v["mean"] for v in r], 0.4, color=color, label=mode.replace("_", "-"),
               yerr=[[v["mean"] - v["min"] for v in r], [v["max"] - v["mean"] for v in r]],
               capsize=3)
    ax.set_xticks(range(len(TERRAINS)), [f"{i + 1}: {t[0]}" for i, t in enumerate(TERRAINS)])
    ax.set_ylabel("F_par / F_perp (mean over feet)")
    ax.set_title("Fig. 11: standing, standard vs terrain-aware")
    ax.legend()
    save_figure("fig11", {"settle_after_stand_up_s": SETTLE_AFTER_STAND_UP_S, "duration_s": DURATION_S, "terrains": numbers},
                fig)
    return numbers


def _ratio(fig11, label, mode):
    return fig11[label][mode]["ft_ratio"]["mean"]


@pytest.mark.slow
@pytest.mark.parametrize("label", ["V pitch", "V roll"])
def test_terrain_aware_ratio_at_most_035_of_standard_on_the_v_planks(fig11, label):
    assert _ratio(fig11, label, "terrain_aware") <= \
        V_PLANKS_FACTOR * _ratio(fig11, label, "standard"), fig11[label]
    for leg in LEGS:  # and foot by foot, not only on average
        ta = fig11[label]["terrain_aware"]["feet"][leg]["ft_ratio_mean"]
        std = fig11[label]["standard"]["feet"][leg]["ft_ratio_mean"]
        assert ta <= V_PLANKS_FACTOR * std, (label, leg, ta, std)


@pytest.mark.slow
def test_both_controllers_solve_every_tick_on_every_terrain(fig11):
    for label, _, _ in TERRAINS:
        for mode in MODES:
            assert fig11[label][mode]["failed_solves"] == 0, (label, mode)


@pytest.mark.slow
def test_on_the_stones_a_sole_on_its_edge_leaves_no_normal_to_sense(fig11):
    """A measured deviation, named rather than absorbed. On the bench's base state the WBC
    took over at 0.50 s and rolled RH's sole flat onto a stone's flank: terrain-aware lowered
    F_par/F_perp 0.129 -> 0.014. On footd's own estimate it takes over at 0.78 s; RH's sole,
    landed on its edge, stays there in both runs (its sensed normal ~24 deg off the stone's),
    RH stays at ~0.48 with either controller, and the terrain-aware controller, aligning RH's
    force with that wrong normal, loads the other feet tangentially (0.02-0.045 against
    0.002-0.008): on average 0.142 against 0.123, no gain. The sensed normal is the sole's
    orientation; a sole not lying on the surface has none to give."""
    ta = fig11["stones"]["terrain_aware"]["feet"]
    assert ta["RH"]["normal_error_deg"] > 10.0, ta["RH"]
    assert _ratio(fig11, "stones", "terrain_aware") > 0.5 * _ratio(fig11, "stones", "standard"), \
        fig11["stones"]
