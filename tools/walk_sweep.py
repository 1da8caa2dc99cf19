#!/usr/bin/env python3
"""`make walk-sweep`: the terrain walks (sf_paper.walking.WALKS: the paper's V planks, sewer
tube and stones, and the terrain tests' blocks) with both controllers on several seeds, and
where each one fell.

Flashes the firmware ELF onto four emulated feet, runs every (walk, controller, seed) with the
bench and footd in lockstep (`--jobs` at a time), prints one line per walk and controller with
the fall time per seed (the first 20 deg tilt in brackets) or "walks", then the number that
walked and the mean time to a fall or the run's end. Writes <out>/walks.json and every run's
logs under <out>/<walk>_<controller>_s<seed>/. Exit status 0 whatever fell (a sweep measures);
1 when a run could not be made (a bench or footd failure, a bad argument).
"""
import argparse
import pathlib
import sys
import time

from sf_paper import flash_feet
from sf_paper.sweep import summarise, sweep, table, write
from sf_paper.walking import MAX_SPEED_SCALE, WALKS

ROOT = pathlib.Path(__file__).resolve().parent.parent


def seed_list(text):
    """'1,2,3' -> [1, 2, 3] (positive integers, each once)."""
    try:
        seeds = [int(s) for s in text.split(",") if s.strip()]
    except ValueError:
        raise argparse.ArgumentTypeError(f"seeds must be comma-separated integers, not {text!r}") from None
    if not seeds or any(s < 1 for s in seeds) or len(set(seeds)) != len(seeds):
        raise argparse.ArgumentTypeError(f"seeds must be distinct positive integers, not {text!r}")
    return seeds


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--seeds", type=seed_list, default=[1, 2, 3], help="comma-separated (default 1,2,3)")
    p.add_argument("--walks", default=",".join(WALKS), help=f"comma-separated of {', '.join(WALKS)}")
    p.add_argument("--jobs", type=int, default=2, help="runs at a time (each: a bench and a footd)")
    p.add_argument("--out", type=pathlib.Path, default=ROOT / "out" / "sweep")
    p.add_argument("--speed-scale", type=float, default=1.0,
                   help=f"every walk's commanded velocities times this, in [0, {MAX_SPEED_SCALE:g}] "
                        "(default 1; 0 trots in place on the same terrain)")
    a = p.parse_args(argv)
    walks = [w for w in a.walks.split(",") if w]
    unknown = [w for w in walks if w not in WALKS]
    if unknown or not walks:
        p.error(f"unknown walk(s) {', '.join(unknown) or '(none given)'}; known: {', '.join(WALKS)}")
    if a.jobs < 1:
        p.error("--jobs must be at least 1")
    if not 0.0 <= a.speed_scale <= MAX_SPEED_SCALE:  # also refuses nan
        p.error(f"--speed-scale must be in [0, {MAX_SPEED_SCALE:g}], not {a.speed_scale:g}")
    feet = flash_feet(a.out / "feet")
    t0 = time.monotonic()
    speed = "" if a.speed_scale == 1.0 else f", commanded velocities x{a.speed_scale:g}"
    print(f"walk sweep: {len(walks)} walks x 2 controllers x seeds {a.seeds}{speed}, {a.jobs} at a time", flush=True)
    try:
        rows = sweep(walks, a.seeds, a.out, feet, a.jobs, a.speed_scale)
    except RuntimeError as e:  # the bench or footd could not run
        print(f"walk sweep: {e}", file=sys.stderr)
        return 1
    write(rows, a.out / "walks.json")
    s = summarise(rows)
    print(table(rows))
    print(f"walked {s['walked']} of {s['runs']}, mean time to a fall or the end "
          f"{s['mean_time_to_fall_or_end_s']:.2f} s ({time.monotonic() - t0:.0f} s wall); {a.out / 'walks.json'}")
    print(f"footd's WBC needed slack in its priority 0 (hard constraints) before "
          f"{s['falls_after_priority0_slack']} of the {s['runs'] - s['walked']} falls")
    failed = [r for r in rows if r["footd_rc"] != 0]
    for r in failed:
        print(f"walk sweep: footd exited {r['footd_rc']} in {r['walk']} {r['mode']} seed {r['seed']}", file=sys.stderr)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
