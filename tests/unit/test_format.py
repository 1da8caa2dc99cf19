"""Every C/C++ file of the tree is formatted by the one `.clang-format` (`make format-check`;
`make format` fixes what this lists)."""
import pathlib
import subprocess

ROOT = pathlib.Path(__file__).resolve().parents[2]


def test_every_c_and_cpp_file_is_formatted():
    check = subprocess.run(["make", "-s", "format-check"], cwd=ROOT, capture_output=True, text=True,
                           timeout=300)
    assert check.returncode == 0, check.stdout + check.stderr
