"""Where the feet stood on the stones field (paper Fig. 5d): the share of stance samples on a
stone and the stones' true inclination under the feet, from the bench's truth.csv.

A stance sample is a truth.csv row with the sole in contact (the simulator's contact list).
It is on a stone when the contact point lies more than ON_STONE_ABOVE_GROUND_M above the
ground plane (z = 0; the stones rise 7.5-12.5 cm above it, hil_sim/world/src/terrain.cpp):
a sole on the ground between the stones has its contact at z = 0, one on a stone's flank
as low as 1 cm would stand on a 50+ deg slope.

    .venv/bin/python -m sf_analysis.stones RUN_DIR [SETTLE_S]   (from tools/; prints JSON)
"""
import json
import sys

import numpy as np

from sf_protocol import FEET as LEGS  # leg order of the protocol

ON_STONE_ABOVE_GROUND_M = 0.01


def _quantiles(values):
    if not values.size:
        return None
    q25, q50, q75 = np.percentile(values, [25, 50, 75])
    return {"p25": float(q25), "median": float(q50), "p75": float(q75),
            "max": float(values.max())}


def stone_footholds(run_dir, settle_s=0.0, until_s=None):
    """{"on_stone_share", "stance_samples", "inclination_deg" (of the true normal under the
    feet on stones: p25, median, p75, max), "feet": {leg: the same per foot}} over the
    truth rows with t >= settle_s (and t <= until_s)."""
    data = np.genfromtxt(f"{run_dir}/truth.csv", delimiter=",", names=True, dtype=float,
                         encoding="ascii")
    t = data["t_s"]
    window = (t >= settle_s) & (t <= (until_s if until_s is not None else np.inf))
    feet, all_on, all_incl, total = {}, 0, [], 0
    for leg in LEGS:
        stance = window & (data[f"{leg}_contact"] > 0.5)
        on = stance & (data[f"{leg}_pz_m"] > ON_STONE_ABOVE_GROUND_M)
        incl = np.degrees(np.arccos(np.clip(data[f"{leg}_nz"][on], -1.0, 1.0)))
        n = int(stance.sum())
        feet[leg] = {"stance_samples": n, "on_stone_share": float(on.sum() / n) if n else None,
                     "inclination_deg": _quantiles(incl)}
        all_on += int(on.sum())
        total += n
        all_incl.append(incl)
    return {"stance_samples": total, "on_stone_share": all_on / total if total else None,
            "inclination_deg": _quantiles(np.concatenate(all_incl)), "feet": feet,
            "on_stone_above_ground_m": ON_STONE_ABOVE_GROUND_M}


if __name__ == "__main__":
    if len(sys.argv) not in (2, 3):
        sys.exit("usage: python -m sf_analysis.stones RUN_DIR [SETTLE_S]")
    print(json.dumps(stone_footholds(sys.argv[1], float(sys.argv[2]) if len(sys.argv) == 3
                                     else 0.0), indent=1))
