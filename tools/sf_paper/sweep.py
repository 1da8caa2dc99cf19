"""The walking experiments over several seeds: every walk of sf_paper.walking.WALKS with both
controllers on each seed, and where each one fell. `make test` runs one seed of each walk;
a sweep says how far that result carries (on this bench a walk's outcome can turn on the
seed: measured, the terrain-aware blocks walk walked on 1 of seeds 1-9 with a late touch-down
reaching 0.12 m down at 0.4 m/s, on 8 of 9 with 0.2 m at 0.8 m/s, seed 1 falling in the first).

A run is reduced to {walk, mode, seed, fell_at_s, tilt20_s, end_s, footd_rc,
priority0_slack_s, priority0_slack_ticks, speed_scale}: fell_at_s from sf_paper.walking.fall_time_s (None:
walked to the end), tilt20_s the first time the base tilted more than 20 deg (the start of most
falls, None if never), end_s the run's simulated length, priority0_slack_* when and how long
footd's WBC could not meet its hard constraints (sf_paper.walking.priority0_slack: it came
before each of the 15 falls on seeds 1-9, 0.16-4.8 s before it), speed_scale the factor on
the walk's commanded velocities (1: the walk as `make test` runs it)."""
import concurrent.futures
import json
import pathlib

import numpy as np

from .walking import WALKS, fall_time_s, first_tilt_s, priority0_slack, run_walk

MODES = ("standard", "terrain_aware")
TILT_WARN_DEG = 20.0


def run_dir(out_dir, walk, mode, seed):
    """Where a sweep keeps the logs of one run."""
    return pathlib.Path(out_dir) / f"{walk}_{mode}_s{seed}"


def run_one(walk, mode, seed, out_dir, feet, speed_scale=1.0):
    """One walk of the sweep; returns its row."""
    run = run_walk(walk, mode, run_dir(out_dir, walk, mode, seed), feet, seed, speed_scale)
    slack_s, slack_ticks = priority0_slack(run.out)
    return {"walk": walk, "mode": mode, "seed": int(seed), "fell_at_s": fall_time_s(run.out),
            "tilt20_s": first_tilt_s(run.out, TILT_WARN_DEG), "end_s": float(run.summary["sim_time_s"]),
            "footd_rc": run.footd_rc, "priority0_slack_s": slack_s, "priority0_slack_ticks": slack_ticks,
            "speed_scale": float(speed_scale)}


def sweep(walks, seeds, out_dir, feet, jobs=2, speed_scale=1.0):
    """Runs every (walk, mode, seed), `jobs` at a time (each run is a bench and a footd
    process), the walks' commanded velocities times `speed_scale`; returns the rows in
    (walk, mode, seed) order."""
    for w in walks:
        if w not in WALKS:
            raise ValueError(f"unknown walk {w!r} (known: {', '.join(WALKS)})")
    cases = [(w, m, s) for w in walks for m in MODES for s in seeds]
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, int(jobs))) as pool:
        futures = [pool.submit(run_one, w, m, s, out_dir, feet, speed_scale) for w, m, s in cases]
        return [f.result() for f in futures]


def summarise(rows):
    """{"walked": n, "runs": n, "mean_time_to_fall_or_end_s": x, "falls_after_priority0_slack":
    n (falls that footd's priority 0 needed slack before), "by_walk": {walk: {mode: {"walked": n,
    "of": n}}}} of a sweep's rows."""
    by_walk = {}
    for r in rows:
        cell = by_walk.setdefault(r["walk"], {}).setdefault(r["mode"], {"walked": 0, "of": 0})
        cell["of"] += 1
        cell["walked"] += r["fell_at_s"] is None
    survived = [r["end_s"] if r["fell_at_s"] is None else r["fell_at_s"] for r in rows]
    after_slack = sum(r["fell_at_s"] is not None and r.get("priority0_slack_s") is not None and
                      r["priority0_slack_s"] <= r["fell_at_s"] for r in rows)
    return {"walked": sum(r["fell_at_s"] is None for r in rows), "runs": len(rows),
            "mean_time_to_fall_or_end_s": float(np.mean(survived)) if rows else None,
            "falls_after_priority0_slack": after_slack, "by_walk": by_walk}


def table(rows):
    """The rows as a text table, one line per (walk, mode), one column per seed: the fall
    time (s, first 20 deg tilt in brackets) or 'walks'."""
    seeds = sorted({r["seed"] for r in rows})
    lines = [f"{'walk':10s} {'controller':14s} " + " ".join(f"{'seed ' + str(s):>16s}" for s in seeds)]
    keys = sorted({(r["walk"], r["mode"]) for r in rows})
    cells = {(r["walk"], r["mode"], r["seed"]): r for r in rows}
    for walk, mode in keys:
        text = []
        for s in seeds:
            r = cells.get((walk, mode, s))
            if r is None:
                text.append("-")
            elif r["fell_at_s"] is None:
                text.append("walks")
            else:
                tilt = f" ({r['tilt20_s']:.2f})" if r["tilt20_s"] is not None else ""
                text.append(f"fell {r['fell_at_s']:.2f}{tilt}")
        lines.append(f"{walk:10s} {mode:14s} " + " ".join(f"{t:>16s}" for t in text))
    return "\n".join(lines)


def write(rows, path):
    """The sweep's rows and summary as JSON (written whole, then moved into place)."""
    path = pathlib.Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(".tmp")
    tmp.write_text(json.dumps({"runs": rows, "summary": summarise(rows)}, indent=1))
    tmp.replace(path)
