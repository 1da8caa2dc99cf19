#!/usr/bin/env python3
"""Closed-loop walking: real-time factor and the whole footd tick, from one bench run.

bench.walk_rtf: simulated seconds per wall second of the bench (four emulated feet running
the real foot.elf, MuJoCo, the buses) and footd in lockstep while ANYmal trots forward at
0.3 m/s on flat ground (15 s simulated: stand up, then trot). control.tick_us_median / _p99:
footd's own compute time per control tick over that run (drain, supervision, model, walking
controller, WBC, command log, frames out; from its last health line, 10 us bins).
Reads $SF_NATIVE / $SF_CROSS (default build/native, build/firmware).
"""
import json
import os
import pathlib
import sys
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tests" / "hil"))
import walk_support as ws  # noqa: E402
from sf_paper import flash_feet  # noqa: E402

DURATION_S = 15.0


def emit(name, value, unit):
    print(json.dumps({"name": name, "value": round(value, 3), "unit": unit}), flush=True)


def main():
    native = pathlib.Path(os.environ.get("SF_NATIVE", ROOT / "build" / "native"))
    cross = pathlib.Path(os.environ.get("SF_CROSS", ROOT / "build" / "firmware"))
    with tempfile.TemporaryDirectory(prefix="sf_bench_walk_") as tmp:
        tmp = pathlib.Path(tmp)
        feet = flash_feet(tmp / "feet", cross / "foot.elf")
        scenario = ws.scenario_text("bench_walk", DURATION_S, "{type: flat, friction: 0.8}")
        t0 = time.monotonic()
        footd, _, summary, _ = ws.run_walk(native / "hil_sim" / "bench" / "hil_sim", native, feet, tmp,
                                           scenario, "terrain_aware", [(3.0, 0.0, 0.3, 0.0, 0.0)])
        wall = time.monotonic() - t0
    if footd.returncode != 0:
        sys.stderr.write(footd.stderr[-3000:])
        return 1
    health = ws.health(footd.stderr)
    emit("bench.walk_rtf", summary["sim_time_s"] / wall, "ratio")
    emit("control.tick_us_median", health["compute_us_median"], "us")
    emit("control.tick_us_p99", health["compute_us_p99"], "us")
    emit("control.walk_failed_solves", health["failed_solves"], "count")
    return 0


if __name__ == "__main__":
    sys.exit(main())
