#!/usr/bin/env python3
"""Maps an `sf_emu_run --profile` file to firmware functions (ELF symbols via arm-none-eabi-nm).

usage: profile_report.py PROFILE ELF [--top N] [--sort cycles|stores|instructions]
Prints per function: instructions, stores and cycles per 1 ms tick (the run's virtual time
from the profile header), and its share of the total. A block is attributed to the function
whose [address, address + size) holds the block's first instruction.
"""
import argparse
import bisect
import pathlib
import shutil
import subprocess
import sys


def symbols(elf):
    tool = shutil.which("arm-none-eabi-nm")
    if tool is None:
        raise SystemExit("profile_report: arm-none-eabi-nm not found (install gcc-arm-none-eabi: make deps)")
    out = subprocess.run([tool, "-S", "--defined-only", str(elf)], capture_output=True, text=True, check=True).stdout
    syms = []
    for line in out.splitlines():
        parts = line.split()
        if len(parts) == 4 and parts[2] in "tTwW":
            syms.append((int(parts[0], 16) & ~1, int(parts[1], 16), parts[3]))
    syms.sort()
    return syms


def read_profile(path):
    virtual_s, blocks = None, []
    for line in pathlib.Path(path).read_text().splitlines():
        if line.startswith("# sf_emu_run profile: virtual_s"):
            virtual_s = float(line.split()[-1])
        elif line and not line.startswith("#"):
            pc, size, runs, insns, stores, cycles = line.split()
            blocks.append((int(pc, 16), int(runs), int(insns), int(stores), int(cycles)))
    if virtual_s is None or virtual_s <= 0:
        raise SystemExit(f"profile_report: {path}: no 'virtual_s' header (not an sf_emu_run --profile file?)")
    return virtual_s, blocks


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("profile")
    ap.add_argument("elf")
    ap.add_argument("--top", type=int, default=25)
    ap.add_argument("--sort", choices=("cycles", "stores", "instructions"), default="cycles")
    args = ap.parse_args()
    for path in (args.profile, args.elf):
        if not pathlib.Path(path).is_file():
            print(f"profile_report: {path} not found", file=sys.stderr)
            return 1
    virtual_s, blocks = read_profile(args.profile)
    syms = symbols(args.elf)
    starts = [s[0] for s in syms]
    per_fn = {}
    for pc, runs, insns, stores, cycles in blocks:
        i = bisect.bisect_right(starts, pc & ~0x08000000 if pc < 0x08000000 else pc) - 1
        name = f"?{pc:08x}"
        if i >= 0 and syms[i][0] <= pc < syms[i][0] + max(syms[i][1], 2):
            name = syms[i][2]
        acc = per_fn.setdefault(name, [0, 0, 0])
        acc[0] += runs * insns
        acc[1] += runs * stores
        acc[2] += runs * cycles
    ticks = virtual_s * 1000.0
    total = [sum(v[k] for v in per_fn.values()) for k in range(3)]
    key = ("instructions", "stores", "cycles").index(args.sort)
    print(f"{'function':32s} {'insn/tick':>10s} {'stores/tick':>11s} {'cycles/tick':>11s} {'%' + args.sort:>8s}")
    for name, v in sorted(per_fn.items(), key=lambda kv: -kv[1][key])[: args.top]:
        share = 100.0 * v[key] / total[key] if total[key] else 0.0
        print(f"{name[:32]:32s} {v[0] / ticks:10.1f} {v[1] / ticks:11.1f} {v[2] / ticks:11.1f} {share:7.1f}%")
    print(f"{'total':32s} {total[0] / ticks:10.1f} {total[1] / ticks:11.1f} {total[2] / ticks:11.1f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
