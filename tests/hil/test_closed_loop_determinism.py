"""Determinism of the closed loop: the bench and footd in lockstep give byte-identical logs
for the same scenario and seed, even when two runs compete for the CPU (the host's foot-bus
frames are taken at tick boundaries, never at whatever moment they happen to arrive)."""
import concurrent.futures
import hashlib

import pytest

from sf_paper import run_closed_loop, scenario_text


def digest(path):
    return hashlib.sha256(path.read_bytes()).hexdigest()


@pytest.mark.slow
def test_two_concurrent_closed_loop_runs_give_identical_logs(feet_images, tmp_path):
    text = scenario_text("v_planks_host", duration_s=3.0)
    with concurrent.futures.ThreadPoolExecutor(2) as pool:
        runs = list(pool.map(lambda name: run_closed_loop(text, tmp_path / name, feet_images,
                                                          "terrain_aware"), ("a", "b")))
    for run in runs:
        assert run.footd_rc == 0 and not run.summary["fell"], run.footd_log[-2000:]
    for log in ("foot_bus.log", "robot_bus.log", "truth.csv", "host_commands.csv", "host_estimate.csv"):
        assert digest(runs[0].out / log) == digest(runs[1].out / log), log
    assert runs[0].summary["estimator"] == runs[1].summary["estimator"]
    # the host's own frames are part of what must repeat: contact hints and time sync
    assert " 03F##" in (runs[0].out / "foot_bus.log").read_text()
