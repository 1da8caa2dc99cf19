"""Paper Figs. 15 and 16: F_perp against F_par of every stance sample of all feet, with the
quartile lines of F_par / F_perp, walking on the stones (Fig. 15: the field of paper Fig. 5d,
0.15 m/s forward across it) and through the sewer tube (Fig. 16: 0.2 m/s along the 3 m tube),
both controllers on the same profile, terrain and seed (sf_paper.walking.WALKS), from the
trot's start to the run's end or a fall (the stones' walks fall on most seeds,
tests/hil/test_footd_terrains.py). On the stones, the share of stance samples on a stone and
the stones' true inclination under the feet are reported and the share asserted. Writes
out/paper/fig15.png, fig16.png and their JSON."""
import pytest

import matplotlib.pyplot as plt

import paper_walks
from paper_support import save_figure
from sf_analysis.stones import stone_footholds
from sf_paper.walk_plots import scatter_panel
from sf_paper.walking import WALKS, stance_forces, walk_numbers

FIGURES = {"fig15": ("stones", "Fig. 15: F_perp vs F_par walking on the stones (seed 1)"),
           "fig16": ("tube", "Fig. 16: F_perp vs F_par walking through the sewer tube (seed 1)")}
ON_STONE_SHARE_MIN = 0.8  # "most footholds on stones" (issue 13, point 7), with margin


def _figure(name, feet_images):
    walk, title = FIGURES[name]
    trot_s = WALKS[walk].trot_start_s
    numbers = {}
    fig, axes = plt.subplots(1, 2, figsize=(8, 3.8), sharex=True, sharey=True)
    for ax, mode in zip(axes, paper_walks.MODES):
        run = paper_walks.walk(walk, mode, 1, feet_images)
        n = walk_numbers(run, trot_s)
        if walk == "stones":
            n["footholds"] = stone_footholds(run.out, trot_s, n["window_s"][1])
        numbers[mode] = n
        forces = stance_forces(run.out, trot_s, n["window_s"][1])
        end = f"fell {n['fell_at_s']:.1f} s" if n["fell_at_s"] else f"to {n['window_s'][1]:.1f} s"
        scatter_panel(ax, forces, n["ratio"], mode, f"{mode.replace('_', '-')} ({end})")
    fig.suptitle(title)
    save_figure(name, {"walk": walk, "seed": 1, "runs": numbers}, fig)
    return numbers


@pytest.fixture(scope="module")
def fig15(feet_images):
    return _figure("fig15", feet_images)


@pytest.fixture(scope="module")
def fig16(feet_images):
    return _figure("fig16", feet_images)


@pytest.mark.slow
@pytest.mark.parametrize("mode", paper_walks.MODES)
def test_walking_on_the_stones_most_stance_samples_are_on_a_stone(fig15, mode):
    n = fig15[mode]
    assert n["footd_rc"] == 0 and n["ratio"]["samples"] > 500, n["ratio"]
    holds = n["footholds"]
    assert holds["on_stone_share"] >= ON_STONE_SHARE_MIN, holds
    assert holds["inclination_deg"]["median"] > 3.0, holds  # on the stones, not their tops only


@pytest.mark.slow
@pytest.mark.parametrize("mode", paper_walks.MODES)
def test_tube_scatter_has_the_walk(fig16, mode):
    n = fig16[mode]
    assert n["footd_rc"] == 0 and n["ratio"]["samples"] > 500, n["ratio"]
