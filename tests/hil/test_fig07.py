"""Paper Fig. 7: maximum error of the terrain normal under each foot, the plane fitted through
the four contact points (the standard estimate) against the sensorized foot, on the blocks in
pitch (under the front feet) and roll (under the left feet) and the V planks in pitch and roll.

Passive runs (the bench holds the joints): the sensing chain alone, firmware on four emulated
feet. Writes out/paper/fig07.png and fig07.json."""
import pytest

from paper_support import feet_only, run_dir, save_figure
from sf_paper import LEGS, foot_metrics, run_passive, scenario_text

import matplotlib.pyplot as plt

# (label in the figure, scenario) in the paper's order 1..4
TERRAINS = (("blocks pitch", "blocks_front"), ("blocks roll", "blocks"),
            ("V pitch", "v_planks_pitch"), ("V roll", "v_planks_roll"))
DURATION_S = 4.0
SETTLE_S = 2.0  # the feet's complementary filters converge within ~1 s of standing
PLANE_OFF_DEG = 15.0  # issue 7: where the plane fit is at least this far off ...
SENSED_MAX_DEG = 2.0  # ... the sensorized foot must be within this


@pytest.fixture(scope="module")
def fig07(feet_images):
    numbers = {}
    for label, scenario in TERRAINS:
        run = run_passive(scenario_text(scenario, duration_s=DURATION_S),
                          run_dir("fig07", scenario), feet_images)
        assert not run.summary["fell"], (scenario, run.summary)
        metrics = feet_only(foot_metrics(run.out, SETTLE_S))
        numbers[label] = {
            "scenario": scenario,
            "feet": {leg: {"plane_fit_max_deg": m["plane_normal_error_max_deg"],
                           "sensorized_max_deg": m["normal_error_max_deg"],
                           "samples": m["samples"]} for leg, m in metrics.items()},
            "plane_fit_max_deg": max(m["plane_normal_error_max_deg"] for m in metrics.values()),
            "sensorized_max_deg": max(m["normal_error_max_deg"] for m in metrics.values()),
        }
    fig, ax = plt.subplots(figsize=(6, 3.5))
    x = range(len(TERRAINS))
    ax.bar([i - 0.2 for i in x], [numbers[t]["plane_fit_max_deg"] for t, _ in TERRAINS], 0.4,
           color="tab:blue", label="fitting plane")
    ax.bar([i + 0.2 for i in x], [numbers[t]["sensorized_max_deg"] for t, _ in TERRAINS], 0.4,
           color="tab:red", label="sensorized foot")
    ax.set_xticks(list(x), [f"{i + 1}: {t}" for i, (t, _) in enumerate(TERRAINS)])
    ax.set_ylabel("max normal error [deg]")
    ax.set_title("Fig. 7: terrain normal error (passive stance, emulated feet)")
    ax.legend()
    save_figure("fig07", {"settle_s": SETTLE_S, "duration_s": DURATION_S, "terrains": numbers},
                fig)
    return numbers


@pytest.mark.slow
def test_every_foot_reports_contact_samples_after_settling(fig07):
    for label, terrain in fig07.items():
        for leg in LEGS:
            assert terrain["feet"][leg]["samples"] > 100, (label, leg, terrain["feet"][leg])


@pytest.mark.slow
def test_sensorized_foot_within_2_deg_where_the_plane_fit_is_15_deg_off(fig07):
    checked = []
    for label, terrain in fig07.items():
        for leg, foot in terrain["feet"].items():
            if foot["plane_fit_max_deg"] >= PLANE_OFF_DEG:
                checked.append((label, leg))
                assert foot["sensorized_max_deg"] <= SENSED_MAX_DEG, (label, leg, foot)
    # The V planks put every foot on a 19 or 30 deg plank that the plane fit misses.
    assert {leg for label, leg in checked if label.startswith("V")} == set(LEGS), checked


@pytest.mark.slow
def test_sensorized_foot_beats_the_plane_fit_on_every_terrain(fig07):
    for label, terrain in fig07.items():
        assert terrain["sensorized_max_deg"] < terrain["plane_fit_max_deg"], (label, terrain)
