"""The touch-downs of a walk sweep's runs, and which of them came shortly before a fall.

A touch-down is a foot entering footd's contact set (host_commands.csv <LEG>_contact 0 -> 1)
while the robot walks (after AFTER_S). Per touch-down, from the bench's truth (truth.csv):
- tilt_deg: the true contact normal's angle from the vertical TILT_AT_S after it (footd's
  load ramp is 30 ms: by then the foot carries its share), None where the sole is not in
  contact then (it bounced or slid off);
- slide_m: how far the sole's contact slid over the surface in the SLIDE_OVER_S after it
  (<LEG>_slip_mps integrated).
A touch-down before a fall is one within BEFORE_FALL_S of the run's fall (walks.json
fell_at_s); touch-downs after the fall are left out.

Why: on the stones, is it the steep footholds that the walks fall on? Measured (make
walk-sweep WALKS=stones, seeds 1-9, 18 runs, 11 falls, the CoM walking at 0.46 m): of the
touch-downs on 40-50 deg, 8 of 25 came in the last second before a fall, of those on 0-30 deg 5-10 %, and of those whose
sole had left the surface again 50 ms on, 24 of 41. The sole does not lie on a stone's
surface (13-18 deg off its normal, the slip detector's tilt), so the normal the foot senses
(its sole's, 3.5 deg from the sole's true tilt while walking) and the stone's agree poorly
(correlation 0.2 at touch-down): a reaction to steep footholds cannot be built on it.

    .venv/bin/python -m sf_paper.touchdowns SWEEP_DIR   (from tools/; prints a table)
"""
import json
import pathlib
import sys

import numpy as np

from .results import LEGS
from .sweep import run_dir
from .walking import _csv

AFTER_S = 4.0  # the walks trot from 3 s on and start moving at 4 s (sf_paper.walking.WALKS)
TILT_AT_S = 0.05
SLIDE_OVER_S = 0.25
BEFORE_FALL_S = 1.0
TILT_BANDS_DEG = (0.0, 10.0, 20.0, 30.0, 40.0, 50.0, 90.0)


def touchdowns(out, after_s=AFTER_S):
    """[{leg, t_s, tilt_deg, slide_m}] of every touch-down of run directory `out` after
    after_s, in time order per leg."""
    cmd = _csv(pathlib.Path(out) / "host_commands.csv")
    tr = _csv(pathlib.Path(out) / "truth.csv")
    t_tr = tr["t_s"]
    dt_tr = np.diff(t_tr, prepend=t_tr[0])
    found = []
    for leg in LEGS:
        contact = cmd[f"{leg}_contact"] > 0.5
        rising = np.flatnonzero(contact[1:] & ~contact[:-1]) + 1
        slip = np.nan_to_num(tr[f"{leg}_slip_mps"], nan=0.0)
        for i in rising:
            t = float(cmd["t_s"][i])
            j = int(np.searchsorted(t_tr, t + TILT_AT_S))
            if t < after_s or j >= len(t_tr):
                continue
            tilt = None
            if tr[f"{leg}_contact"][j] > 0.5:
                tilt = float(np.degrees(np.arccos(np.clip(tr[f"{leg}_nz"][j], -1.0, 1.0))))
            window = slice(int(np.searchsorted(t_tr, t)), int(np.searchsorted(t_tr, t + SLIDE_OVER_S)))
            slide_m = float(np.sum(slip[window] * dt_tr[window]))
            found.append({"leg": leg, "t_s": t, "tilt_deg": tilt, "slide_m": slide_m})
    return found


def by_tilt(runs):
    """runs: [(touch-downs, fell_at_s or None)]. Returns one row per band of TILT_BANDS_DEG,
    {lo_deg, hi_deg, n, slide_mean_m, before_fall}, and one with lo_deg None for the
    touch-downs without a contact at TILT_AT_S; before_fall counts those within
    BEFORE_FALL_S of their run's fall (those after it are left out)."""
    kept = []
    for found, fell_at_s in runs:
        for td in found:
            if fell_at_s is None or td["t_s"] < fell_at_s:
                kept.append((td, fell_at_s is not None and fell_at_s - td["t_s"] < BEFORE_FALL_S))
    bands = list(zip(TILT_BANDS_DEG[:-1], TILT_BANDS_DEG[1:])) + [(None, None)]
    rows = []
    for lo, hi in bands:
        def in_band(tilt, lo=lo, hi=hi):
            return tilt is None if lo is None else tilt is not None and lo <= tilt < hi
        inside = [(td, late) for td, late in kept if in_band(td["tilt_deg"])]
        slides = [td["slide_m"] for td, _ in inside]
        rows.append({"lo_deg": lo, "hi_deg": hi, "n": len(inside),
                     "slide_mean_m": float(np.mean(slides)) if slides else None,
                     "before_fall": sum(late for _, late in inside)})
    return rows


def sweep_touchdowns(sweep_dir):
    """[(touch-downs, fell_at_s)] of every run of a sweep directory (its walks.json)."""
    sweep_dir = pathlib.Path(sweep_dir)
    runs = json.loads((sweep_dir / "walks.json").read_text())["runs"]
    return [(touchdowns(run_dir(sweep_dir, r["walk"], r["mode"], r["seed"])), r["fell_at_s"]) for r in runs]


def format_rows(rows):
    """by_tilt's rows as a text table."""
    lines = [f"{'true tilt':>12s} {'touch-downs':>12s} {'slide mean':>11s} {'< 1 s before a fall':>20s}"]
    for r in rows:
        band = "no contact" if r["lo_deg"] is None else f"{r['lo_deg']:.0f}-{r['hi_deg']:.0f} deg"
        slide = "-" if r["slide_mean_m"] is None else f"{100 * r['slide_mean_m']:.1f} cm"
        share = f"{r['before_fall']} ({100 * r['before_fall'] / r['n']:.0f} %)" if r["n"] else "-"
        lines.append(f"{band:>12s} {r['n']:12d} {slide:>11s} {share:>20s}")
    return "\n".join(lines)


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    if len(argv) != 1:
        print("usage: python -m sf_paper.touchdowns SWEEP_DIR", file=sys.stderr)
        return 2
    try:
        runs = sweep_touchdowns(argv[0])
    except (OSError, KeyError, ValueError) as e:  # no sweep there, or a run's logs are incomplete
        print(f"touchdowns: {argv[0]}: {e}", file=sys.stderr)
        return 1
    print(format_rows(by_tilt(runs)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
