#!/usr/bin/env python3
"""Entry point of `make run`: checks that the parts it needs are built, then runs
tools/run_paper.py (the default scenario with both controllers). A missing part is named
and the exit code is 2; no numbers are printed without a run behind them."""
import pathlib
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
NEEDED = {
    "firmware ELF (build/firmware/foot.elf)": ROOT / "build/firmware/foot.elf",
    "HIL bench (build/native/hil_sim/bench/hil_sim)": ROOT / "build/native/hil_sim/bench/hil_sim",
    "controller daemon (build/native/host/footd)": ROOT / "build/native/host/footd",
}


def main():
    missing = [name for name, path in NEEDED.items() if not path.exists()]
    if missing:
        print("make run: cannot run the default scenario; missing (make build):", file=sys.stderr)
        for name in missing:
            print(f"  - {name}", file=sys.stderr)
        return 2
    import run_paper
    return run_paper.main(sys.argv[1:])


if __name__ == "__main__":
    sys.exit(main())
