"""Paper Fig. 10: the terrain-aware controller standing on the V planks (pitch, 30/19 deg) for
gamma in {0, 0.1, 0.25, 0.5, 1} (eq. 10's regularisation): F_par/F_perp (mean over the feet,
error bars min and max over the feet) and the normal force relative to its maximum over the
runs. footd in lockstep with the bench, firmware on four emulated feet.
Writes out/paper/fig10.png and fig10.json."""
import pytest

from paper_support import (HOST, SETTLE_AFTER_STAND_UP_S, STANCE_DURATION_S, feet_only, over_feet, run_dir, save_figure,
                           stance_settle_s)
from sf_paper import LEGS, foot_metrics, run_closed_loop, scenario_text

import matplotlib.pyplot as plt

GAMMAS = (0.0, 0.1, 0.25, 0.5, 1.0)
DURATION_S = STANCE_DURATION_S
# Noise of the mean F_par/F_perp over the feet across seeds (the seed drives the sensors'
# noise, the torso IMU's biases and the buses): seeds 1, 2, 3 with footd on its own state
# estimate (std over the seeds; means 0.0305 / 0.0273 / 0.0266 / 0.0912 / 0.362). A difference
# between two gammas of one seed counts when it exceeds 3 standard deviations of the difference.
RATIO_NOISE_SD = {0.0: 0.00002, 0.1: 0.00026, 0.25: 0.00070, 0.5: 0.00027, 1.0: 0.00346}
PAPER_GAMMA = 0.25  # the paper's choice; the ratio is lowest there


def _beyond_noise(fig10, low, high):
    """mean ratio at `high` minus at `low`, and 3 sd of that difference."""
    diff = fig10[high]["ft_ratio"]["mean"] - fig10[low]["ft_ratio"]["mean"]
    return diff, 3.0 * (RATIO_NOISE_SD[low] ** 2 + RATIO_NOISE_SD[high] ** 2) ** 0.5


FORCE_TOLERANCE = 0.01  # relative


@pytest.fixture(scope="module")
def fig10(feet_images):
    scenario = scenario_text("v_planks_host", duration_s=DURATION_S, **HOST)
    runs = {}
    for gamma in GAMMAS:
        run = run_closed_loop(scenario, run_dir("fig10", f"gamma_{gamma}"), feet_images,
                              "terrain_aware", gamma)
        assert run.footd_rc == 0 and not run.summary["fell"], (gamma, run.footd_log[-2000:])
        settle_s = stance_settle_s(run)
        metrics = feet_only(foot_metrics(run.out, settle_s))
        runs[gamma] = {
            "gamma": gamma,
            "settle_s": settle_s,
            "ft_ratio": over_feet(metrics, "ft_ratio_mean"),
            "normal_force_n": over_feet(metrics, "normal_force_mean_n"),
            "force_sum_n": sum(metrics[leg]["force_mean_n"] for leg in LEGS),
            "feet": metrics,
            "failed_solves": run.health.get("failed_solves"),
        }
    peak_n = max(r["normal_force_n"]["max"] for r in runs.values())
    for r in runs.values():
        r["normal_force_max_relative"] = r["normal_force_n"]["max"] / peak_n
    fig, ax = plt.subplots(figsize=(6, 3.8))
    means = [runs[g]["ft_ratio"]["mean"] for g in GAMMAS]
    below = [m - runs[g]["ft_ratio"]["min"] for g, m in zip(GAMMAS, means)]
    above = [runs[g]["ft_ratio"]["max"] - m for g, m in zip(GAMMAS, means)]
    ax.errorbar(GAMMAS, means, yerr=[below, above], marker="o", capsize=4,
                label="F_par / F_perp (mean, min-max over feet)")
    ax.plot(GAMMAS, [runs[g]["normal_force_max_relative"] for g in GAMMAS], "s--",
            color="tab:gray", label="max normal force / max over gammas")
    ax.set_xlabel("gamma (eq. 10)")
    ax.set_ylabel("ratio")
    ax.set_title("Fig. 10: terrain-aware on the V planks (30/19 deg, pitch)")
    ax.legend(fontsize=8)
    save_figure("fig10", {"settle_after_stand_up_s": SETTLE_AFTER_STAND_UP_S, "duration_s": DURATION_S,
                          "runs": [runs[g] for g in GAMMAS]}, fig)
    return runs


@pytest.mark.slow
def test_force_ratio_falls_as_gamma_falls_down_to_the_papers_gamma(fig10):
    """From gamma 1 down to 0.25 each step lowers the ratio by more than the noise."""
    steps = [g for g in GAMMAS if g >= PAPER_GAMMA]
    for low, high in zip(steps, steps[1:]):
        diff, noise = _beyond_noise(fig10, low, high)
        assert diff > noise, (low, high, diff, noise)
    assert fig10[PAPER_GAMMA]["ft_ratio"]["mean"] < 0.5 * fig10[1.0]["ft_ratio"]["mean"]


@pytest.mark.slow
def test_below_the_papers_gamma_the_ratio_falls_no_further(fig10):
    """The paper: lower gammas no longer reduce the tangential forces much. Here, with footd on
    its own estimate, gamma 0.1 leaves the ratio at 0.25's within the noise (0.0273 against
    0.0266) and gamma 0 a little above it (0.0305, beyond the noise: ~0.2 deg more off the
    normal). (On the bench's base state, where the WBC took over at 0.5 s instead of ~1.9 s,
    both rose to ~0.03 against 0.0105 at 0.25: the stance the robot settles into decides it.)"""
    for gamma in (g for g in GAMMAS if g < PAPER_GAMMA):
        diff, noise = _beyond_noise(fig10, PAPER_GAMMA, gamma)
        assert diff > -noise, (gamma, diff, noise)
        assert fig10[gamma]["ft_ratio"]["mean"] < 0.035, fig10[gamma]["ft_ratio"]


@pytest.mark.slow
def test_gamma_one_minimises_the_contact_forces(fig10):
    sums = {g: fig10[g]["force_sum_n"] for g in GAMMAS}
    for gamma, total in sums.items():
        assert sums[1.0] <= total * (1 + FORCE_TOLERANCE), (gamma, sums)


@pytest.mark.slow
def test_every_run_solves_every_tick(fig10):
    for gamma in GAMMAS:
        assert fig10[gamma]["failed_solves"] == 0, (gamma, fig10[gamma])
