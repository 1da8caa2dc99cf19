"""Starts the bench (hil_sim) and the controller daemon (footd) for one experiment."""
import dataclasses
import json
import os
import pathlib
import re
import subprocess
import sys
import time

import yaml

from sf_analysis.estimation import add_to_summary
from sf_protocol import FEET

ROOT = pathlib.Path(__file__).resolve().parents[2]
NATIVE = pathlib.Path(os.environ.get("SF_NATIVE", ROOT / "build" / "native"))
HIL_SIM = NATIVE / "hil_sim" / "bench" / "hil_sim"
FOOTD = NATIVE / "host" / "footd"
ELF = pathlib.Path(os.environ.get("SF_CROSS", ROOT / "build" / "firmware")) / "foot.elf"
SCENARIOS = ROOT / "hil_sim" / "scenarios"
NODES = FEET  # leg order of the protocol


_STAND_UP = re.compile(r"\[\s*([0-9.]+)\]\s+info\s+feet down: WBC standing up to [0-9.]+ m over ([0-9.]+) s")


@dataclasses.dataclass
class BenchRun:
    """Where one run's outputs are and how it ended."""
    out: pathlib.Path
    summary: dict
    bench_rc: int
    footd_rc: int = 0
    footd_log: str = ""

    @property
    def stood_up_s(self):
        """Simulated time at which footd's WBC finished standing the robot up (its log line
        "feet down: WBC standing up to H m over D s" at time T gives T + D), or None if the
        WBC never took over. The WBC takes over once the feet are down and the base estimate
        has converged, which varies with the terrain and the estimator: metrics of the stance
        are taken from a time relative to this, not from a fixed time."""
        for line in self.footd_log.splitlines():
            m = _STAND_UP.search(line)
            if m:
                return float(m.group(1)) + float(m.group(2))
        return None

    @property
    def health(self):
        """footd's last health record (dict), or {} for a passive run."""
        for line in reversed(self.footd_log.splitlines()):
            if " health " in line:
                return json.loads(line.split(" health ", 1)[1])
        return {}


def flash_feet(folder, elf=ELF):
    """Flashes the firmware ELF onto four emulated feet (LF.img .. RH.img) with tools/flash."""
    folder = pathlib.Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    for node in NODES:
        subprocess.run([sys.executable, str(ROOT / "tools" / "flash"), str(elf), "--image",
                        str(folder / f"{node}.img"), "--node", node], check=True,
                       capture_output=True, cwd=ROOT)
    return folder


def scenario_text(base, **overrides):
    """A scenario file's YAML with top-level sections updated (dicts merge one level deep),
    e.g. scenario_text("v_planks_roll", controller={"mode": "host"}, duration_s=8)."""
    doc = yaml.safe_load((SCENARIOS / f"{base}.yaml").read_text())
    for key, value in overrides.items():
        if isinstance(value, dict) and isinstance(doc.get(key), dict):
            doc[key] = {**doc[key], **value}
        else:
            doc[key] = value
    return yaml.safe_dump(doc, sort_keys=False)


def _write_scenario(out, scenario):
    path = pathlib.Path(scenario) if not str(scenario).lstrip().startswith("name:") else None
    if path is None:
        path = out.parent / f"{out.name}.scenario.yaml"
        path.write_text(scenario)
    return path


def run_passive(scenario, out, feet, timeout_s=600):
    """The bench alone (PD hold): the sensing chain without a controller."""
    out = pathlib.Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    proc = subprocess.run([str(HIL_SIM), "--scenario", str(_write_scenario(out, scenario)),
                           "--out", str(out), "--feet", str(feet), "--quiet"],
                          capture_output=True, text=True, timeout=timeout_s, cwd=ROOT)
    if proc.returncode == 2:
        raise RuntimeError(f"hil_sim failed: {proc.stderr.strip()}")
    return BenchRun(out, json.loads((out / "summary.json").read_text()), proc.returncode)


def run_closed_loop(scenario, out, feet, mode, gamma=None, timeout_s=900, footd_config=None):
    """The bench with footd in lockstep. `scenario` is a file or YAML text whose controller
    mode is `host`; `mode` is footd's controller (standard or terrain_aware); `footd_config`
    adds top-level sections to footd's configuration (e.g. {"estimation": {...}}). The
    summary gains the state estimator's errors against truth ("estimator")."""
    out = pathlib.Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    bench = subprocess.Popen([str(HIL_SIM), "--scenario", str(_write_scenario(out, scenario)),
                              "--out", str(out), "--feet", str(feet), "--quiet"],
                             stderr=subprocess.PIPE, text=True, cwd=ROOT)
    deadline = time.monotonic() + 60
    while not (out / "robot_bus.sock").exists():
        if bench.poll() is not None:
            raise RuntimeError(f"hil_sim exited before opening its sockets: {bench.stderr.read()}")
        if time.monotonic() > deadline:
            bench.kill()
            raise RuntimeError("hil_sim did not open its sockets within 60 s")
        time.sleep(0.02)
    controller = {"mode": mode}
    if gamma is not None:
        controller["gamma"] = float(gamma)
    config = out / "footd.yaml"
    doc = {"links": {"bench_dir": str(out)}, "controller": controller}
    doc.update(footd_config or {})
    config.write_text(yaml.safe_dump(doc))
    try:
        footd = subprocess.run([str(FOOTD), "--config", str(config)], capture_output=True,
                               text=True, timeout=timeout_s, cwd=ROOT)
        bench_err = bench.communicate(timeout=120)[1]
    finally:
        if bench.poll() is None:
            bench.kill()
    (out / "footd.log").write_text(footd.stderr)
    if bench.returncode == 2:
        raise RuntimeError(f"hil_sim failed: {bench_err.strip()}\nfootd: {footd.stderr[-2000:]}")
    add_to_summary(out)
    return BenchRun(out, json.loads((out / "summary.json").read_text()), bench.returncode,
                    footd.returncode, footd.stderr)
