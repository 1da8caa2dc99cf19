"""Fixtures of the HIL bench tests: the hil_sim binary and a runner for it."""
import pathlib
import subprocess

import pytest

from sf_paper import flash_feet

ROOT = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def hil_sim(native_build):
    exe = native_build / "hil_sim" / "bench" / "hil_sim"
    if not exe.exists():
        pytest.fail(f"{exe} not built (make build)")
    return exe


@pytest.fixture
def run_bench(hil_sim, tmp_path):
    """Runs hil_sim on a scenario file or YAML text; returns (completed process, out dir)."""
    def run(scenario, out_name="run", extra=(), timeout=120):
        path = pathlib.Path(scenario) if not str(scenario).lstrip().startswith("name:") else None
        if path is None:
            path = tmp_path / f"{out_name}.yaml"
            path.write_text(scenario)
        out = tmp_path / out_name
        proc = subprocess.run([str(hil_sim), "--scenario", str(path), "--out", str(out), *extra],
                              cwd=ROOT, capture_output=True, text=True, timeout=timeout)
        return proc, out
    return run


@pytest.fixture(scope="session")
def feet_images(firmware_build, tmp_path_factory):
    """The four feet flashed with the firmware ELF by tools/flash (LF.img .. RH.img)."""
    elf = firmware_build / "foot.elf"
    if not elf.exists():
        pytest.fail(f"{elf} not built (make build)")
    folder = flash_feet(tmp_path_factory.mktemp("feet"), elf)
    return folder
