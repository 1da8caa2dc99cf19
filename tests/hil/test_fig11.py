"""Paper Fig. 11: F_par/F_perp of the standard against the terrain-aware controller standing
on the V planks in pitch and roll, in the sewer tube and on the stones. footd in lockstep with
the bench (host-mode variants of the passive scenarios), firmware on four emulated feet.
Writes out/paper/fig11.png and fig11.json."""
import pytest

from paper_support import (HOST, SETTLE_AFTER_STAND_UP_S, STANCE_DURATION_S, feet_only, over_feet, run_dir, save_figure,
                           stance_settle_s)
from sf_analysis.stones import stone_footholds
from sf_paper import LEGS, foot_metrics, run_closed_loop, scenario_text

import matplotlib.pyplot as plt

DURATION_S = STANCE_DURATION_S
MODES = ("standard", "terrain_aware")
# (label, scenario, overrides) in the paper's order 1..4; every run from the scenario's own
# start with the default scenario's robot-bus settings (paper_support.HOST), footd on its own
# state estimate. Measured (mean F_par/F_perp over the feet, standard -> terrain-aware):
# V pitch 0.451 -> 0.027. On the bench's base state (before the estimator): V pitch 0.441 ->
# 0.010, V roll 0.484 -> 0.031, sewer tube 0.501 -> 0.438. Stones (the field of paper Fig. 5d,
# every foot on a stone, issue 13): 0.351 -> 0.276, see the stones test below.
# In the tube the staves sit ~25 deg in roll under the feet, beyond the ankle's 15 deg roll
# stop, so the soles do not lie on the surface and the terrain-aware controller gains little.
# The finding is about the V planks; tube and stones are measured and plotted, and
# both controllers must stand there and solve every tick.
TERRAINS = (("V pitch", "v_planks_host", {}),
            ("V roll", "v_planks_roll", {}),
            ("sewer tube", "sewer_tube", {}),
            ("stones", "stones", {}))
V_PLANKS_FACTOR = 0.35  # issue 7: terrain-aware <= 0.35 x standard on the V planks
ON_STONE_SHARE_MIN = 0.8  # issue 13: most footholds on stones (measured 1.0, seeds 1-4 passive)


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
            if base == "stones":
                numbers[label][mode]["footholds"] = stone_footholds(run.out, settle_s)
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
@pytest.mark.parametrize("mode", MODES)
def test_on_the_stones_every_foot_stands_on_a_stone(fig11, mode):
    holds = fig11["stones"][mode]["footholds"]
    assert holds["on_stone_share"] >= ON_STONE_SHARE_MIN, holds
    assert holds["inclination_deg"]["median"] > 5.0, holds  # on flanks, not flat tops


@pytest.mark.slow
def test_on_the_stones_soles_on_their_edges_leave_no_normal_to_sense(fig11):
    """A measured deviation, named rather than absorbed. On the stones field of paper Fig. 5d
    (every stance sample on a stone; true inclination under the feet: median 18.6 deg
    standard, 14.9 deg terrain-aware, 5-29 deg by foot), the soles of RF and RH (standard) and
    of RF, LH and RH (terrain-aware) land on their edges on a stone's flank and stay there: their sensed normals are 23-43 deg off the stone's (the sensed normal
    is the sole's orientation; a sole not lying on the surface has none to give). The
    terrain-aware controller lowers F_par/F_perp only a little, 0.351 -> 0.276 on average over
    the feet (measured, seed 1), far from the V planks' factor."""
    ta = fig11["stones"]["terrain_aware"]["feet"]
    assert max(ta[leg]["normal_error_deg"] for leg in LEGS) > 10.0, ta
    assert _ratio(fig11, "stones", "terrain_aware") > \
        V_PLANKS_FACTOR * _ratio(fig11, "stones", "standard"), fig11["stones"]
