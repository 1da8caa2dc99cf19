"""Paper Fig. 9: surface inclinations while trotting on the V terrain (the walk of Figs. 13/14:
pitch arrangement, front feet on the 30 deg plank, hind feet on 19 deg), as the sensorized
feet measured them (their drift-corrected sensed normals, footd's command log), as the
standard controller's plane fit through the contact points gives them, and the truth under
each foot; front feet and hind feet, per controller from the trot's start to the run's end
or its fall. Assert: the feet's median error (angle to the true normal) is below the plane
fit's. Writes out/paper/fig09.png and fig09.json."""
import pytest

import matplotlib.pyplot as plt

import paper_walks
from paper_support import save_figure
from sf_paper.normals import error_stats, normal_tracks
from sf_paper.walking import WALKS, fall_time_s

PAIRS = {"front": ("LF", "RF"), "hind": ("LH", "RH")}
TROT_S = WALKS["v_planks"].trot_start_s


@pytest.fixture(scope="module")
def fig09(feet_images):
    numbers = {}
    fig, axes = plt.subplots(2, 2, figsize=(9, 5.5), sharex="col")
    for col, mode in enumerate(paper_walks.MODES):
        run = paper_walks.walk("v_planks", mode, 1, feet_images)
        end_s = fall_time_s(run.out) or run.summary["sim_time_s"]
        tracks = normal_tracks(run.out, TROT_S, end_s)
        numbers[mode] = {"window_s": [TROT_S, end_s],
                         **{pair: error_stats(tracks, legs) for pair, legs in PAIRS.items()}}
        for row, (pair, legs) in enumerate(PAIRS.items()):
            ax = axes[row][col]
            for leg, style in zip(legs, ("-", "--")):
                tr = tracks[leg]
                ax.plot(tr["t_s"], tr["true_incl_deg"], "k" + style, lw=1.5, label=f"truth {leg}")
                ax.plot(tr["t_s"], tr["feet_incl_deg"], style, color="tab:green", lw=0.8,
                        label=f"foot {leg}")
                ax.plot(tr["t_s"], tr["plane_incl_deg"], style, color="tab:red", lw=0.8,
                        label=f"plane fit at {leg}")
            ax.set_ylabel(f"{pair} feet: inclination [deg]")
            ax.set_title(f"{mode.replace('_', '-')}, {pair} (to {end_s:.1f} s)", fontsize=9)
            ax.legend(fontsize=6, ncol=2, loc="lower right")
        axes[1][col].set_xlabel("time [s]")
    fig.suptitle("Fig. 9: inclinations trotting on the V planks: sensorized feet vs plane fit")
    save_figure("fig09", {"walk": "v_planks", "seed": 1, "runs": numbers}, fig)
    return numbers


# Both controllers walk the V planks to the end on seed 1 (issue 12); their soles lie on the
# planks and the feet beat the plane fit with margin (measured: standard front 1.95 against
# 27.7 deg, hind 0.79 against 21.3; terrain-aware front 1.36 against 25.7, hind 1.10 against
# 23.3). (With an earlier WBC the standard walk stumbled first, front sensed normals 27 deg
# off, and the feet did not: 26.9 against 22.1 deg.)


@pytest.mark.slow
@pytest.mark.parametrize("mode", paper_walks.MODES)
@pytest.mark.parametrize("pair", list(PAIRS))
def test_feet_median_error_below_the_plane_fits(fig09, mode, pair):
    e = fig09[mode][pair]
    assert e["feet_error_deg"]["samples"] > 200, e
    assert e["feet_error_deg"]["median"] < e["plane_error_deg"]["median"], (mode, pair, e)
