#!/usr/bin/env python3
"""`make run`: the paper's main stance experiment on the HIL bench.

Flashes the firmware ELF onto four emulated feet, then runs the bench's default scenario
(ANYmal standing on the V planks, 30/19 deg) with the controller daemon in lockstep, first
with the standard controller (plane-fit normal, force minimisation) and then with the
terrain-aware one (sensed normals, gamma = 0.25). Prints one row per controller and foot,
and writes out/run/summary.json, out/run/forces.png, out/run/normals.png and every log of
both runs (candump logs of both buses, truth CSV, footd log and command log) under
out/run/<controller>/; then the pictures of the paper's Fig. 6 (fig06_<controller>.png, both
side by side in fig06.png), a video per controller (<controller>.mp4) and an MCAP recording
per run (<controller>/run.mcap, for Foxglove and PlotJuggler). Then the walking part: both
controllers trot along the V planks' groove on a fixed profile (sf_paper.walking.WALKS
["v_planks"]), with per controller the median and quartiles of F_par/F_perp over the stance
samples of the walk, the slip events and the estimator's drift (summary.json "walking";
out/run/walking/walking_forces.png, walking_lf.png; logs under out/run/walking/<controller>/).
"""
import argparse
import json
import pathlib
import sys
import threading
import time

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from sf_paper import LEGS, flash_feet, foot_metrics, run_closed_loop  # noqa: E402
from sf_paper.runner import SCENARIOS  # noqa: E402
from sf_paper.walk_plots import force_time_panel, scatter_panel  # noqa: E402
from sf_paper.walking import WALKS, run_walk, stance_forces, walk_numbers  # noqa: E402
from sf_viz.run_outputs import write_run_outputs  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parent.parent
CONTROLLERS = ("standard", "terrain_aware")


def progress(label, out, duration_s, stop):
    """Prints the simulated time reached (last row of the bench's truth CSV) every 2 s."""
    truth = out / "truth.csv"
    while not stop.wait(2.0):
        try:
            with open(truth, "rb") as f:
                f.seek(0, 2)
                f.seek(max(0, f.tell() - 4096))
                lines = f.read().splitlines()
            sim_s = float(lines[-2].split(b",", 1)[0])  # the last line may be half-written
        except (OSError, ValueError, IndexError):
            continue
        print(f"      {label}: {sim_s:5.1f} / {duration_s:.1f} s simulated", flush=True)


def run_controller(mode, scenario, out, feet, duration_s, step, steps):
    print(f"[{step}/{steps}] {mode}: bench + footd in lockstep on {scenario.name}", flush=True)
    stop = threading.Event()
    ticker = threading.Thread(target=progress, args=(mode, out, duration_s, stop), daemon=True)
    t0 = time.monotonic()
    ticker.start()
    try:
        run = run_closed_loop(scenario, out, feet, mode)
    finally:
        stop.set()
    print(f"      done in {time.monotonic() - t0:.1f} s wall: "
          f"{'FELL' if run.summary['fell'] else 'stood'}, footd exit {run.footd_rc}", flush=True)
    return run


def bar_chart(path, title, ylabel, series):
    """Grouped bars per foot: series is [(label, [value per foot in LEGS order]), ...]."""
    x = np.arange(len(LEGS))
    width = 0.8 / len(series)
    fig, ax = plt.subplots(figsize=(6, 3.5))
    for i, (label, values) in enumerate(series):
        ax.bar(x + (i - (len(series) - 1) / 2) * width, values, width, label=label)
    ax.set_xticks(x, LEGS)
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def plot(results, out):
    per_foot = lambda mode, key: [results[mode]["feet"][leg][key] for leg in LEGS]
    bar_chart(out / "forces.png", "Tangential-to-normal force ratio, V planks 30/19 deg",
              "F_par / F_perp (measured)",
              [(mode.replace("_", "-"), per_foot(mode, "ft_ratio_mean")) for mode in CONTROLLERS])
    bar_chart(out / "normals.png", "Surface normal estimate (terrain-aware run)",
              "normal error vs truth [deg]",
              [("plane fit", per_foot("terrain_aware", "plane_normal_error_deg")),
               ("sensorized foot", per_foot("terrain_aware", "normal_error_deg"))])


def table_header(text):
    print(text)
    print("-" * len(text))


def walking(out, feet, step, steps):
    """Both controllers trot along the V planks; returns summary.json's "walking" section."""
    walk = WALKS["v_planks"]
    section = {"walk": "v_planks", "trot_start_s": walk.trot_start_s,
               "duration_s": walk.overrides["duration_s"]}
    fig_s, axes_s = plt.subplots(1, 2, figsize=(8, 3.8), sharex=True, sharey=True)
    fig_t, axes_t = plt.subplots(2, 1, figsize=(7, 5), sharex=True)
    runs = {}
    for k, mode in enumerate(CONTROLLERS):
        print(f"[{step}/{steps}] walking {k + 1}/{len(CONTROLLERS)}: {mode} trots along the V "
              f"planks' groove ({section['duration_s']:.0f} s simulated)", flush=True)
        t0 = time.monotonic()
        run = runs[mode] = run_walk("v_planks", mode, out / mode, feet)
        n = walk_numbers(run, walk.trot_start_s)
        print(f"      done in {time.monotonic() - t0:.1f} s wall: "
              f"{'FELL at %.1f s' % n['fell_at_s'] if n['fell_at_s'] else 'walked to the end'}",
              flush=True)
        section[mode] = {k2: v for k2, v in n.items() if k2 != "slips"}
        section[mode]["slips"] = n["slips"][:50]
        forces = stance_forces(run.out, walk.trot_start_s, n["window_s"][1])
        scatter_panel(axes_s[k], forces, n["ratio"], mode)
        force_time_panel(axes_t[k], forces, "LF", mode, n["fell_at_s"])
    # a fall ends one walk early: compare the two over the window both walked as well
    end_s = min(section[mode]["window_s"][1] for mode in CONTROLLERS)
    section["common_window"] = {"window_s": [walk.trot_start_s, end_s], **{
        mode: walk_numbers(runs[mode], walk.trot_start_s, end_s)["ratio"] for mode in CONTROLLERS}}
    axes_t[-1].set_xlabel("time [s]")
    for fig, name in ((fig_s, "walking_forces.png"), (fig_t, "walking_lf.png")):
        fig.suptitle("walking on the V planks (30/19 deg), 0.02 m/s along the groove")
        fig.tight_layout()
        fig.savefig(out / name, dpi=110)
        plt.close(fig)
    print("walking on the V planks: F_par/F_perp over the stance samples from the trot's start "
          "to the end (or a fall); slips: sole sliding > 5 cm/s for 10 ms (truth)")
    table_header(f"{'walk':<5}{'controller':<14}{'window s':>12}{'p25':>8}{'median':>8}{'p75':>8}"
                 f"{'slips':>7}{'slid cm':>9}{'drift cm':>10}")
    for mode in CONTROLLERS:
        n = section[mode]
        r = n["ratio"]
        fmt = lambda v: f"{v:>8.3f}" if v is not None else f"{'-':>8}"
        print(f"{'walk':<5}{mode:<14}{n['window_s'][0]:>5.1f}-{n['window_s'][1]:<6.1f}"
              f"{fmt(r['p25'])}{fmt(r['median'])}{fmt(r['p75'])}{n['slip_events']:>7d}"
              f"{100 * n['slid_m']:>9.1f}{100 * n['estimator_drift_at_window_end_m']:>10.2f}"
              + (f"  fell at {n['fell_at_s']:.1f} s" if n["fell_at_s"] else ""))
    common = section["common_window"]
    print(f"over the window both walked ({common['window_s'][0]:.1f}-{common['window_s'][1]:.1f} s): "
          + ", ".join(f"{mode} median {common[mode]['median']:.3f} / p75 {common[mode]['p75']:.3f}"
                      for mode in CONTROLLERS))
    return section


def main(argv=()):
    parser = argparse.ArgumentParser(prog="make run", description=__doc__.splitlines()[0])
    parser.add_argument("--scenario", default=str(SCENARIOS / "v_planks_host.yaml"),
                        help="closed-loop scenario (controller mode host)")
    parser.add_argument("--out", default=str(ROOT / "out" / "run"), help="output folder")
    parser.add_argument("--settle-s", type=float, default=1.5,
                        help="metrics use the samples from this long after footd's WBC has "
                             "stood the robot up (it takes over once the feet are down and "
                             "its state estimate has converged)")
    args = parser.parse_args(list(argv))
    scenario = pathlib.Path(args.scenario)
    if not scenario.is_file():
        print(f"make run: scenario file {scenario} not found", file=sys.stderr)
        return 2
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    import yaml
    duration_s = float(yaml.safe_load(scenario.read_text()).get("duration_s", 0.0))

    steps = 4 + len(CONTROLLERS)
    print(f"[1/{steps}] flashing build/firmware/foot.elf onto LF, RF, LH, RH", flush=True)
    feet = flash_feet(out / "feet")
    results, failures = {}, []
    for i, mode in enumerate(CONTROLLERS):
        run = run_controller(mode, scenario, out / mode, feet, duration_s, i + 2, steps)
        if run.summary["fell"] or run.footd_rc != 0 or run.bench_rc != 0:
            failures.append(f"{mode}: fell={run.summary['fell']} footd={run.footd_rc} "
                            f"bench={run.bench_rc} (logs in {out / mode})")
        settle_s = (run.stood_up_s or 0.0) + args.settle_s
        metrics = foot_metrics(out / mode, settle_s)
        decode_errors = metrics.pop("_decode_errors")
        health = run.health
        results[mode] = {
            "feet": metrics,
            "fell": run.summary["fell"],
            "foot_bus_load": run.summary["buses"]["foot"]["load"],
            "robot_bus_load": run.summary["buses"]["robot"]["load"],
            "foot_frame_decode_errors": decode_errors,
            "wbc_compute_us_mean": health.get("compute_us_mean"),
            "wbc_compute_us_max": health.get("compute_us_max"),
            "failed_solves": health.get("failed_solves"),
            "estimator": run.summary.get("estimator"),
            "settle_s": settle_s,
        }

    print(f"[{steps - 2}/{steps}] results (from {args.settle_s:.1f} s after the stand-up, "
          f"t >= {max(r['settle_s'] for r in results.values()):.1f} s; "
          f"normals vs MuJoCo truth)")
    table_header(f"{'controller':<14}{'foot':<6}{'F_par/F_perp':>13}{'normal err':>12}"
                 f"{'plane err':>11}{'bus load':>10}{'WBC us':>9}")
    for mode in CONTROLLERS:
        r = results[mode]
        for leg in LEGS:
            f = r["feet"][leg]
            print(f"{mode:<14}{leg:<6}{f['ft_ratio_mean']:>13.3f}{f['normal_error_deg']:>10.2f} d"
                  f"{f['plane_normal_error_deg']:>9.2f} d{100 * r['foot_bus_load']:>8.1f} %"
                  f"{r['wbc_compute_us_mean'] or float('nan'):>9.1f}")
    print("state estimate vs truth (footd runs on its own estimate: torso IMU + encoders + feet)")
    for mode in CONTROLLERS:
        e = results[mode]["estimator"] or {}
        if not e.get("initialised"):
            print(f"{mode:<14}not initialised")
            continue
        acc = e["contact"]
        print(f"{mode:<14}drift {100 * e['position_drift_m']:.2f} cm (vs feet "
              f"{100 * e['position_drift_vs_feet_m']:.2f} cm), yaw {e['yaw_drift_deg']:.2f} d, "
              f"tilt {e['tilt_error_max_deg'] or float('nan'):.2f} d, v RMSE "
              f"{1000 * e['velocity_rmse_mps']:.1f} mm/s, contact right "
              f"{100 * acc['foot_sensor']['min_accuracy']:.1f} % (foot sensor) / "
              f"{100 * acc['kinematics_only']['min_accuracy']:.1f} % (kinematics only)")
    walk_section = walking(out / "walking", feet, steps - 1, steps)
    summary = {"scenario": str(scenario.relative_to(ROOT) if scenario.is_relative_to(ROOT)
                               else scenario),
               "settle_after_stand_up_s": args.settle_s, **results, "walking": walk_section}
    tmp = out / "summary.json.tmp"
    tmp.write_text(json.dumps(summary, indent=2) + "\n")
    tmp.replace(out / "summary.json")
    plot(results, out)
    print(f"wrote {out / 'summary.json'}, {out / 'forces.png'}, {out / 'normals.png'}")
    print(f"[{steps}/{steps}] Fig. 6 pictures, videos and MCAP recordings", flush=True)
    for path in write_run_outputs(out, CONTROLLERS):
        print(f"wrote {path}")
    print(f"open {out / 'fig06.png'} to see both controllers on the V planks, and "
          f"{out / 'terrain_aware' / 'run.mcap'} in Foxglove (README: 'Looking at a run')")
    for f in failures:
        print(f"make run: {f}", file=sys.stderr)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
