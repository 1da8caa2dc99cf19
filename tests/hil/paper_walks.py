"""Runs shared by the paper-figure tests, made once per pytest process (make test runs
tests/hil in one): the walks of tools/sf_paper/walking.py per (walk, controller, seed), and
the variable-pitch runs of Fig. 12 that Fig. 8 reads too. Runs are deterministic by seed, so
a figure reading another figure's run sees what a run of its own would give."""
import functools

from paper_support import HOST, run_dir
from sf_paper import run_closed_loop, scenario_text
from sf_paper.walking import run_walk

MODES = ("standard", "terrain_aware")
VARIABLE_PITCH_DURATION_S = 17.0  # the ramp reaches 36 deg


@functools.lru_cache(maxsize=None)
def walk(name, mode, seed, feet):
    """The BenchRun of walk `name` (sf_paper.walking.WALKS) under `mode` on `seed`; logs in
    out/paper/walks_runs/<name>_<mode>_s<seed>."""
    return run_walk(name, mode, run_dir("walks", f"{name}_{mode}_s{seed}"), feet, seed)


@functools.lru_cache(maxsize=None)
def variable_pitch(mode, feet):
    """The BenchRun of the variable-pitch experiment (Figs. 8 and 12) under `mode`."""
    scenario = scenario_text("variable_pitch", duration_s=VARIABLE_PITCH_DURATION_S, **HOST)
    return run_closed_loop(scenario, run_dir("fig12", mode), feet, mode)
