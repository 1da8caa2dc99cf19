#!/usr/bin/env python3
"""The main job: flash four emulated feet, start the bench on its default scenario (ANYmal
standing on the V planks, 30/19 deg) and the controller daemon, run the standard and then the
terrain-aware controller, and print one table row per controller and foot.

Until the bench (hil_sim) and the daemon (host/footd) exist, it says which parts are
missing and exits non-zero; it never prints made-up numbers.
"""
import pathlib
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
NEEDED = {
    "firmware ELF (build/firmware/foot.elf)": ROOT / "build/firmware/foot.elf",
    "HIL bench (build/native/hil_sim/bench/hil_sim)": ROOT / "build/native/hil_sim/bench/hil_sim",
    "controller daemon (build/native/host/footd)": ROOT / "build/native/host/footd",
    "closed-loop runner (tools/run_paper.py)": ROOT / "tools/run_paper.py",
}


def main():
    missing = [name for name, path in NEEDED.items() if not path.exists()]
    if missing:
        print("make run: cannot run the default scenario yet; missing:", file=sys.stderr)
        for name in missing:
            print(f"  - {name}", file=sys.stderr)
        return 2
    sys.path.insert(0, str(ROOT / "tools"))
    import run_paper  # noqa: E402  (exists only once the bench issues land)
    return run_paper.main(sys.argv[1:])


if __name__ == "__main__":
    sys.exit(main())
