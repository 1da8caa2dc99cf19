#!/usr/bin/env python3
"""Emulated foot MCU: real-time factors and the firmware's loop cost, from the emulator.

emu.rtf_1foot / emu.rtf_4feet: virtual seconds per wall second of sf_emu_run with the real
foot.elf (one foot standing; four feet trotting in lockstep, 100 us quanta); target for four
feet: >= 20 on one core. firmware.tick_cycles_mean / max: what the firmware measures with
DWT CYCCNT on the emulated MCU and reports in its heartbeat (the last heartbeat of the
one-foot run; emulated cycles per hil_sim/emu/src/cycle_model.hpp), target <= 8,500 per
1 ms tick, zero flash wait states (`--cycle-model m4`); the *_silicon variants add what the real
STM32G474 charges (`--cycle-model silicon`: flash wait states per FLASH_ACR through the ART
accelerator's prefetch and caches, conditional branches by direction, APB wait states;
hil_sim/emu/src/flash_timing.hpp), the same 8,500 target; the *_1cpi variants count one cycle
per instruction (the simpler model, a lower bound). emu.rtf_1foot_silicon: the silicon
model's real-time factor (one foot), to compare with emu.rtf_1foot in the same run.
emu.awake_cycles_mean / max: the emulator's own count of cycles from each wfi wake-up to
the next wfi (several per loop pass: the firmware also sleeps through its SPI DMA
transfers). Reads $SF_NATIVE / $SF_CROSS (default build/native, build/firmware).
"""
import json
import os
import pathlib
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parents[2]
from sf_protocol import FEET  # noqa: E402
TICK_TARGET = 8500
RTF_4FEET_TARGET = 20.0


def run(runner, images, duration_s, log, *args):
    cmd = [str(runner), "--duration-s", str(duration_s), "--log", str(log), "--summary", *map(str, args)]
    for image in images:
        cmd += ["--image", str(image)]
    out = subprocess.run(cmd, capture_output=True, text=True, check=True, cwd=ROOT).stdout
    return json.loads(out.strip().splitlines()[-1])


def last_heartbeat(log):
    from sf_protocol.codec import Codec
    from sf_protocol.generated import Heartbeat, Node
    codec, heartbeat_id = Codec(), Heartbeat.id(Node.LF)
    beat = None
    for line in pathlib.Path(log).read_text().splitlines():
        _, _, frame = line.split()
        ident, data = frame.split("#", 1)
        if int(ident, 16) == heartbeat_id:
            beat = codec.decode(heartbeat_id, bytes.fromhex(data[2:]), check_counter=False)[1]
    return beat


def main():
    native = pathlib.Path(os.environ.get("SF_NATIVE", ROOT / "build" / "native"))
    cross = pathlib.Path(os.environ.get("SF_CROSS", ROOT / "build" / "firmware"))
    runner, elf = native / "hil_sim" / "emu" / "sf_emu_run", cross / "foot.elf"
    for path in (runner, elf):
        if not path.exists():
            print(f"bench_emu: {path} not found: run `make build` first", file=sys.stderr)
            return 1
    with tempfile.TemporaryDirectory() as tmp:
        images = []
        for node in FEET:
            images.append(pathlib.Path(tmp) / f"{node}.img")
            subprocess.run([sys.executable, str(ROOT / "tools" / "flash"), str(elf), "--image", str(images[-1]),
                            "--node", node], check=True, capture_output=True, cwd=ROOT)
        one = run(runner, images[:1], 20.0, pathlib.Path(tmp) / "one.log", "--scenario", "static",
                  "--roll-deg", 10, "--load-n", 200)
        beat = last_heartbeat(pathlib.Path(tmp) / "one.log")
        run(runner, images[:1], 5.0, pathlib.Path(tmp) / "cpi.log", "--scenario", "static", "--roll-deg", 10,
            "--load-n", 200, "--cycle-model", "1cpi")
        beat_1cpi = last_heartbeat(pathlib.Path(tmp) / "cpi.log")
        silicon = run(runner, images[:1], 20.0, pathlib.Path(tmp) / "silicon.log", "--scenario", "static",
                      "--roll-deg", 10, "--load-n", 200, "--cycle-model", "silicon")
        beat_silicon = last_heartbeat(pathlib.Path(tmp) / "silicon.log")
        four = run(runner, images, 5.0, pathlib.Path(tmp) / "four.log", "--scenario", "gait")
    results = [
        ("emu.rtf_1foot", round(one["rtf"], 2), "x", None),
        ("emu.rtf_4feet", round(four["rtf"], 2), "x", RTF_4FEET_TARGET),
        ("emu.rtf_1foot_silicon", round(silicon["rtf"], 2), "x", None),
        ("firmware.tick_cycles_mean", beat["TickCyclesMean"], "cycles", TICK_TARGET),
        ("firmware.tick_cycles_max", beat["TickCyclesMax"], "cycles", TICK_TARGET),
        ("firmware.tick_cycles_mean_silicon", beat_silicon["TickCyclesMean"], "cycles", TICK_TARGET),
        ("firmware.tick_cycles_max_silicon", beat_silicon["TickCyclesMax"], "cycles", TICK_TARGET),
        ("firmware.tick_cycles_mean_1cpi", beat_1cpi["TickCyclesMean"], "cycles", None),
        ("firmware.tick_cycles_max_1cpi", beat_1cpi["TickCyclesMax"], "cycles", None),
        ("emu.awake_cycles_mean", round(one["feet"][0]["awake_mean"], 1), "cycles", None),
        ("emu.awake_cycles_max", one["feet"][0]["awake_max"], "cycles", None),
    ]
    for name, value, unit, target in results:
        record = {"name": name, "value": value, "unit": unit}
        if target is not None:
            record["target"] = target
            record["ok"] = value >= target if name.startswith("emu.rtf") else value <= target
        print(json.dumps(record))
    return 0


if __name__ == "__main__":
    sys.exit(main())
