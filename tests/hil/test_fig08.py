"""Paper Fig. 8: the surface angle under the front feet during the changing-pitch experiment
(the Fig. 12 runs: the front plank ramps at 1 deg/s from 19 deg under ANYmal standing with
footd), as the sensorized feet measured it (LF, RF: their drift-corrected sensed normals in
footd's command log) and as the standard controller's plane fit through the contact points
saw it, against the plank's true slope. Per controller, up to the first slip or sole
tipping (Fig. 12) or the end. Writes out/paper/fig08.png and fig08.json."""
import numpy as np
import pytest

import matplotlib.pyplot as plt

import paper_walks
from paper_support import save_figure
from sf_paper.normals import error_stats, normal_tracks

FRONT = ("LF", "RF")
# Measured (front feet against the plank's slope): median 0.06 deg with either controller, at
# most 1.0 deg (standard, as it tips) / 0.25 deg; the plane fit 23.6 / 24.8 deg (median): it
# averages the ramping plank with the fixed one under the hind feet.
FEET_ANGLE_BOUND_DEG = 0.5
START_S = 2.0  # the WBC stands the robot up within ~2 s (Fig. 12's ANCHOR_S)


def _until_s(run):
    """The first slip or sole-not-flat onset of any foot, else the run's end."""
    onsets = [v for f in run.summary["feet_at_end"].values()
              for k, v in f.items() if k in ("slip_onset_s", "sole_not_flat_onset_s") and v >= 0]
    return min(onsets) if onsets else run.summary["sim_time_s"]


@pytest.fixture(scope="module")
def fig08(feet_images):
    numbers = {}
    fig, axes = plt.subplots(2, 1, figsize=(6.5, 5.5), sharex=True)
    for ax, mode in zip(axes, paper_walks.MODES):
        run = paper_walks.variable_pitch(mode, feet_images)
        until_s = _until_s(run)
        tracks = normal_tracks(run.out, START_S, until_s)
        t = np.concatenate([tracks[l]["t_s"] for l in FRONT])
        slope = np.concatenate([tracks[l]["slope_a_deg"] for l in FRONT])
        feet = np.concatenate([tracks[l]["feet_incl_deg"] for l in FRONT])
        plane = np.concatenate([tracks[l]["plane_incl_deg"] for l in FRONT])
        numbers[mode] = {
            "window_s": [START_S, until_s],
            "errors_vs_normal": error_stats(tracks, FRONT),
            "feet_angle_error_deg": {"median": float(np.median(np.abs(feet - slope))),
                                     "max": float(np.max(np.abs(feet - slope)))},
            "plane_angle_error_deg": {"median": float(np.median(np.abs(plane - slope))),
                                      "max": float(np.max(np.abs(plane - slope)))},
            "slope_range_deg": [float(slope.min()), float(slope.max())],
            "samples": int(t.size)}
        order = np.argsort(t)
        ax.plot(t[order], slope[order], "k-", lw=2, label="truth (front plank)")
        for leg, style in zip(FRONT, ("-", "--")):
            ax.plot(tracks[leg]["t_s"], tracks[leg]["feet_incl_deg"], style, color="tab:green",
                    lw=1, label=f"sensorized foot {leg}")
        ax.plot(tracks["LF"]["t_s"], tracks["LF"]["plane_incl_deg"], color="tab:red", lw=1,
                label="plane fit")
        ax.set_ylabel("surface angle [deg]")
        ax.set_title(f"{mode.replace('_', '-')} (to {until_s:.1f} s: "
                     f"{'first slip / tip' if until_s < run.summary['sim_time_s'] else 'end'})",
                     fontsize=9)
        ax.legend(fontsize=7, loc="upper left")
    axes[-1].set_xlabel("time [s] (ramp 1 deg/s from 19 deg)")
    fig.suptitle("Fig. 8: surface angle, plane fit vs sensorized feet (changing pitch)")
    save_figure("fig08", {"start_s": START_S, "runs": numbers}, fig)
    return numbers


@pytest.mark.slow
@pytest.mark.parametrize("mode", paper_walks.MODES)
def test_the_feet_follow_the_ramp_the_plane_fit_does_not(fig08, mode):
    n = fig08[mode]
    assert n["samples"] > 1000, n
    assert n["slope_range_deg"][1] - n["slope_range_deg"][0] > 5.0, n  # the ramp moved
    assert n["feet_angle_error_deg"]["median"] < FEET_ANGLE_BOUND_DEG, n
    assert n["feet_angle_error_deg"]["median"] < 0.5 * n["plane_angle_error_deg"]["median"], n
