"""The paper's stance experiments on the HIL bench: flash the feet, run the bench and footd
in lockstep, and reduce the logs to the paper's numbers (used by `make run` and tests/hil)."""
from .runner import BenchRun, flash_feet, run_closed_loop, run_passive, scenario_text
from .results import foot_metrics, foot_series, LEGS

__all__ = ["BenchRun", "flash_feet", "run_closed_loop", "run_passive", "scenario_text",
           "foot_metrics", "foot_series", "LEGS"]
