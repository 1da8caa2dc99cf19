#!/usr/bin/env python3
"""Entry point of `make debug`: the bench on a scenario (default: the V planks with footd in
lockstep) with one foot's firmware waiting for GDB before its first instruction. Prints the
gdb-multiarch command line to attach; the run goes on when GDB lets the foot run, and the
whole bench (other feet, physics, footd) waits whenever that foot is halted.

  make debug FOOT=LF SCENARIO=v_planks_host PORT=3333 DURATION=30

Outputs go to out/debug/ (run/ = the bench's logs, footd.log). Exit code: 0 the robot stood,
1 it fell, 2 a part is missing or a run failed."""
import argparse
import pathlib
import re
import shutil
import subprocess
import sys
import threading
import time

import yaml

ROOT = pathlib.Path(__file__).resolve().parent.parent
from sf_paper.runner import ELF, FOOTD, HIL_SIM, NODES, SCENARIOS, flash_feet  # noqa: E402

WAITING = re.compile(r"waiting for GDB on 127\.0\.0\.1:(\d+)")
# footd gives up after sync_timeout_s without a tick from the bench; at a breakpoint the bench
# sends none, for as long as the foot stays halted: 0 makes footd wait for ever.
FOOTD_SYNC_TIMEOUT_S = 0.0


def scenario_file(name_or_path, duration_s, out):
    path = pathlib.Path(name_or_path)
    if not path.exists():
        path = SCENARIOS / f"{name_or_path}.yaml"
    if not path.exists():
        raise SystemExit(f"make debug: no scenario '{name_or_path}' (a file, or one of "
                         f"{', '.join(sorted(p.stem for p in SCENARIOS.glob('*.yaml')))})")
    doc = yaml.safe_load(path.read_text())
    if duration_s is not None:
        doc["duration_s"] = float(duration_s)
    written = out / "scenario.yaml"
    written.write_text(yaml.safe_dump(doc, sort_keys=False))
    return written, doc.get("controller", {}).get("mode") == "host"


def forward_stderr(bench, foot, announce):
    """Copies the bench's messages to ours; prints the GDB command once the foot waits."""
    for line in bench.stderr:
        sys.stderr.write(line)
        m = WAITING.search(line)
        if m and not announce.is_set():
            announce.set()
            print(f"\nmake debug: foot {foot} is halted before its first instruction, waiting for GDB.\n"
                  f"Attach from another terminal:\n\n"
                  f"  gdb-multiarch {ELF} -ex 'target remote 127.0.0.1:{m.group(1)}'\n\n"
                  f"then e.g. 'break foot_cf_correct', 'continue', 'print *f', 'continue', 'detach'.\n"
                  f"While the foot is halted the bench and footd wait; 'monitor help' lists the "
                  f"emulator's commands.\n", flush=True)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--foot", default="LF", choices=NODES, help="the foot whose firmware waits for GDB")
    ap.add_argument("--scenario", default="v_planks_host", help="scenario name (hil_sim/scenarios) or file")
    ap.add_argument("--port", type=int, default=3333, help="GDB port on 127.0.0.1 (0: any free port)")
    ap.add_argument("--duration-s", type=float, help="virtual time of the run (default: the scenario's)")
    ap.add_argument("--controller", default="terrain_aware", choices=("terrain_aware", "standard"))
    ap.add_argument("--out", default=str(ROOT / "out" / "debug"), help="output folder")
    args = ap.parse_args(argv)
    missing = [str(p) for p in (HIL_SIM, FOOTD, ELF) if not p.exists()]
    if missing:
        print(f"make debug: not built: {', '.join(missing)} (make build)", file=sys.stderr)
        return 2
    if shutil.which("gdb-multiarch") is None:
        print("make debug: gdb-multiarch is not installed (make deps)", file=sys.stderr)
    out = pathlib.Path(args.out)
    run_dir = out / "run"
    shutil.rmtree(run_dir, ignore_errors=True)
    out.mkdir(parents=True, exist_ok=True)
    feet = flash_feet(out / "feet")
    scenario, host_mode = scenario_file(args.scenario, args.duration_s, out)
    bench = subprocess.Popen([str(HIL_SIM), "--scenario", str(scenario), "--out", str(run_dir),
                              "--feet", str(feet), "--gdb", f"{args.foot}={args.port}"],
                             stderr=subprocess.PIPE, text=True, cwd=ROOT)
    announce = threading.Event()
    forwarder = threading.Thread(target=forward_stderr, args=(bench, args.foot, announce), daemon=True)
    forwarder.start()
    footd = None
    try:
        if host_mode:
            while not (run_dir / "robot_bus.sock").exists():
                if bench.poll() is not None:
                    print("make debug: hil_sim exited before opening its sockets", file=sys.stderr)
                    return 2
                time.sleep(0.02)
            config = out / "footd.yaml"
            config.write_text(yaml.safe_dump({
                "links": {"bench_dir": str(run_dir)},
                "loop": {"clock": "lockstep", "sync_timeout_s": FOOTD_SYNC_TIMEOUT_S},
                "controller": {"mode": args.controller}}))
            with open(out / "footd.log", "w") as log:
                footd = subprocess.Popen([str(FOOTD), "--config", str(config)], stderr=log, cwd=ROOT)
        bench_rc = bench.wait()
        forwarder.join(timeout=5)
        footd_rc = footd.wait(timeout=60) if footd else 0
    except KeyboardInterrupt:
        print("\nmake debug: interrupted; stopping the bench and footd", file=sys.stderr)
        return 2
    finally:
        for proc in (bench, footd):
            if proc is not None and proc.poll() is None:
                proc.terminate()
                proc.wait(timeout=10)
    if footd_rc != 0:
        print(f"make debug: footd exited with {footd_rc} (see {out / 'footd.log'})", file=sys.stderr)
        return 2
    if bench_rc == 2:
        return 2
    print(f"make debug: the robot {'FELL' if bench_rc == 1 else 'stood'}; logs in {run_dir}", flush=True)
    return bench_rc


if __name__ == "__main__":
    sys.exit(main())
