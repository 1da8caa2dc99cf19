"""Paper Figs. 17 and 18: walking through the 3 m sewer tube (sf_paper.walking.WALKS["tube"]:
0.2 m/s along it from 0.4 m inside one end, then standing), both controllers on the same
profile and seed. Fig. 17: LF's lateral position y as footd estimated it (leg kinematics on
its base estimate) and as true, over the whole walk and over a 2 s stretch of it; Fig. 18: the
same for x and z. Slip events (the sole sliding over the stave, truth) are marked; the
estimator's drift (base position, estimate against truth) at the end of the walk is reported
per controller. A controller that falls (terrain-aware collapses in the tube today, a known
failure: tests/hil/test_footd_terrains.py) is plotted up to its fall. Writes
out/paper/fig17.png, fig18.png and their JSON."""
import numpy as np
import pytest

import matplotlib.pyplot as plt

import paper_walks
from paper_support import save_figure
from sf_paper.walk_plots import COLORS, label
from sf_paper.walking import WALKS, foot_tracks, walk_numbers

TROT_S = WALKS["tube"].trot_start_s
# Measured (seed 1, the stance feet's contact damped, the late touch-down reaching 0.2 m at
# 0.8 m/s): both controllers walk the tube to its end; the estimator drift at the end is 0.7 cm
# standard, 1.7 cm terrain-aware, and terrain-aware slips more (32 slip events over 1 cm, 0.95
# m slid over all events, against 0 and 0.35 m): the paper's directions (fewer, smaller slips;
# less drift) are not seen; measured and plotted, not asserted. (Before the contact damping,
# swing rows weighted 0.3: drift 2.8 / 2.4 cm, 105 events and 3.0 m against 38 and 1.1 m.
# With the swing rows weighted 1.0: 111 and 37
# events, drift 2.2 / 2.0 cm; before the stumble reflex: 120 events, 3.4 m, 1.8 cm;
# before the slip evidence was taken against the other stance feet one by one, terrain-aware
# fell at 12.88 s with 6.1 cm; before the stand -> trot centring, the drive-aware swing apex and
# the stance legs' exemption from the joint-limit rows: standard 4.7 cm, terrain-aware falling
# at 7.84 s.)
DRIFT_BOUND_M = 0.05
ZOOM_S = (7.0, 9.0)  # the short-period panel: 2 s of steady trotting


def _mark_slips(ax, slips, t0, t1):
    """Slip events that slid more than 1 cm (the many shorter ones are touch-down skids)."""
    for e in slips:
        if t0 <= e["start_s"] <= t1 and e["slid_m"] > 0.01:
            ax.axvline(e["start_s"], color="tab:orange" if e["leg"] == "LF" else "0.8", lw=0.8,
                       zorder=0)


@pytest.fixture(scope="module")
def tube(feet_images):
    numbers, tracks = {}, {}
    for mode in paper_walks.MODES:
        run = paper_walks.walk("tube", mode, 1, feet_images)
        n = walk_numbers(run, TROT_S)
        tr = foot_tracks(run.out, "LF")
        keep = tr["t_s"] <= n["window_s"][1]
        err = np.linalg.norm(tr["est_m"][keep] - tr["true_m"][keep], axis=1)
        n["lf_offset_m"] = tr["offset_m"]
        n["lf_error_end_m"] = float(err[-1])
        n["lf_error_max_m"] = float(err.max())
        n["travelled_m"] = float(tr["true_m"][keep][-1, 0] - tr["true_m"][keep][0, 0])
        numbers[mode] = n
        tracks[mode] = {k: (v[keep] if isinstance(v, np.ndarray) else v) for k, v in tr.items()}
    end_s = min(numbers[m]["window_s"][1] for m in paper_walks.MODES)  # the window both walked
    for mode in paper_walks.MODES:
        common = walk_numbers(paper_walks.walk("tube", mode, 1, feet_images), TROT_S, end_s)
        numbers[mode]["common_window"] = {k: common[k] for k in (
            "window_s", "slip_events", "slip_events_over_1cm", "slid_m", "estimator_drift_at_window_end_m")}
    fig17, ax17 = plt.subplots(2, 2, figsize=(9, 5.5))
    fig18, ax18 = plt.subplots(2, 2, figsize=(9, 5.5), sharex=True)
    for col, mode in enumerate(paper_walks.MODES):
        tr, n = tracks[mode], numbers[mode]
        t = tr["t_s"]
        zoom = (t >= ZOOM_S[0]) & (t <= ZOOM_S[1])
        for row, sel, (t0, t1) in ((0, slice(None), (t[0], t[-1])), (1, zoom, ZOOM_S)):
            ax = ax17[row][col]
            ax.plot(t[sel], tr["true_m"][sel, 1], "k-", lw=1.2, label="true")
            ax.plot(t[sel], tr["est_m"][sel, 1], "-", color=COLORS[mode], lw=0.9, label="estimated")
            _mark_slips(ax, n["slips"], t0, t1)
            ax.set_ylabel("LF y [m]")
            ax.set_title(f"{label(mode)}: {'whole walk' if row == 0 else '2 s'}; drift "
                         f"{100 * n['estimator_drift_at_window_end_m']:.1f} cm, "
                         f"{n['slip_events']} slips ({n['slip_events_over_1cm']} > 1 cm)", fontsize=8)
            ax.legend(fontsize=7, loc="upper right")
        for row, axis in ((0, 0), (1, 2)):
            ax = ax18[row][col]
            ax.plot(t, tr["true_m"][:, axis], "k-", lw=1.2, label="true")
            ax.plot(t, tr["est_m"][:, axis], "-", color=COLORS[mode], lw=0.9, label="estimated")
            _mark_slips(ax, n["slips"], t[0], t[-1])
            ax.set_ylabel(f"LF {'xyz'[axis]} [m]")
            ax.set_title(label(mode) + (f" (fell {n['fell_at_s']:.1f} s)" if n["fell_at_s"] else ""),
                         fontsize=8)
            ax.legend(fontsize=7, loc="upper right")
        ax17[1][col].set_xlabel("time [s]")
        ax18[1][col].set_xlabel("time [s]")
    fig17.suptitle("Fig. 17: LF foot y in the sewer tube, estimated vs true (slips > 1 cm: orange LF, grey others)",
                   fontsize=9)
    fig18.suptitle("Fig. 18: LF foot x and z in the sewer tube, estimated vs true", fontsize=9)
    save_figure("fig17", {"walk": "tube", "seed": 1, "runs": numbers}, fig17)
    save_figure("fig18", {"walk": "tube", "seed": 1, "runs": numbers}, fig18)
    return numbers


@pytest.mark.slow
def test_standard_walks_through_the_tube_with_a_bounded_drift(tube):
    n = tube["standard"]
    assert n["fell_at_s"] is None and n["travelled_m"] > 2.0, n
    assert n["estimator_drift_at_window_end_m"] < DRIFT_BOUND_M, n
    assert n["lf_error_end_m"] < DRIFT_BOUND_M, n


@pytest.mark.slow
def test_both_runs_report_slips_and_drift(tube):
    for mode in paper_walks.MODES:
        n = tube[mode]
        assert n["footd_rc"] == 0, (mode, n)
        assert n["estimator_drift_at_window_end_m"] is not None and n["slip_events"] >= 0, n
