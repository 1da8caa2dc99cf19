"""Helpers of the paper-figure tests (test_fig*.py): where figures and numbers go, the host
controller section of a closed-loop scenario, and the per-foot reductions the figures plot.
The runs themselves and the metrics are tools/sf_paper (shared with `make run`)."""
import json
import pathlib

import matplotlib

matplotlib.use("Agg")  # files only: the tests run headless
import matplotlib.pyplot as plt  # noqa: E402
import yaml  # noqa: E402

from sf_paper import LEGS  # noqa: E402
from sf_paper.runner import SCENARIOS  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[2]
OUT = ROOT / "out" / "paper"
# The controller section of the default scenario (v_planks_host.yaml): footd in lockstep, the
# bench's joint damping under the WBC, and its base-state noise on the robot bus (what a real
# state estimator would leave). scenario_text(base, **HOST) makes a passive scenario's
# host-mode variant, from that scenario's own start unless a figure says why not.
_DEFAULT = yaml.safe_load((SCENARIOS / "v_planks_host.yaml").read_text())
HOST = {"controller": _DEFAULT["controller"], "robot_bus": _DEFAULT["robot_bus"]}


def run_dir(figure, name):
    """out/paper/<figure>_runs/<name>: one run's logs, kept next to the figure for a reader."""
    return OUT / f"{figure}_runs" / name


def save_figure(figure, numbers, fig):
    """Writes out/paper/<figure>.json (the plotted numbers) and <figure>.png; returns paths."""
    OUT.mkdir(parents=True, exist_ok=True)
    json_path, png_path = OUT / f"{figure}.json", OUT / f"{figure}.png"
    json_path.write_text(json.dumps(numbers, indent=2, sort_keys=True) + "\n")
    fig.tight_layout()
    fig.savefig(png_path, dpi=110)
    plt.close(fig)
    return json_path, png_path


def over_feet(metrics, key):
    """{mean, min, max} of one per-foot metric over the four feet."""
    values = [metrics[leg][key] for leg in LEGS]
    return {"mean": sum(values) / len(values), "min": min(values), "max": max(values)}


# Stance metrics start this long after footd's WBC has stood the robot up (BenchRun.stood_up_s):
# its CoM settles within ~1 s of the stand-up's end. When the WBC takes over depends on the
# feet and on the base estimate converging (~0.5 s on the bench's base state, ~1.2-1.9 s on
# footd's own estimate), so a fixed time would cut into the stand-up on one and not the other.
SETTLE_AFTER_STAND_UP_S = 1.5
# Runs last long enough for a 3 s stance window after the latest hand-over seen (1.9 s).
STANCE_DURATION_S = 8.5


def stance_settle_s(run):
    """Where the stance metrics of a closed-loop run start (simulated seconds)."""
    assert run.stood_up_s is not None, ("the WBC never took over", run.footd_log[-2000:])
    settle_s = run.stood_up_s + SETTLE_AFTER_STAND_UP_S
    duration_s = run.summary["sim_time_s"]
    assert duration_s - settle_s >= 2.5, (settle_s, duration_s)
    return settle_s


def feet_only(metrics):
    """The per-foot part of foot_metrics() (drops bookkeeping entries like _decode_errors)."""
    return {leg: metrics[leg] for leg in LEGS}
