#!/usr/bin/env bash
# Installs everything the project needs on a fresh Debian 12 machine, idempotently.
# Each step checks first and returns in well under a second when its part is present.
#   - Debian packages (cross compiler, test frameworks, Eigen, OSMesa + ffmpeg for the renderer,
#     clang + libFuzzer for the sanitizer and fuzzing tree build/sanitize, clang-format, ...)
#   - a project-local Python venv (.venv) with the pinned tools/requirements.txt, which also
#     brings Pinocchio, the QP solvers, the ANYmal URDF (cmeel wheels) and Unicorn
#   - the MuJoCo 2.2.2 C library, extracted from its cp310 wheel (pinned sha256) into .deps/
# A failing step names itself and stops the script (exit 1).
set -euo pipefail

ROOT=$(cd "$(dirname "$0")/.." && pwd)
VENV="$ROOT/.venv"
DEPS="$ROOT/.deps"
PYTHON_BIN=${PYTHON_BIN:-python3}

MUJOCO_VERSION=2.2.2
MUJOCO_WHEEL=mujoco-2.2.2-cp310-cp310-manylinux_2_17_x86_64.manylinux2014_x86_64.whl
MUJOCO_SHA256=a074ea3d63ecc504367df46aa73b3066cd9e7d7ebfe8a48261fba04a9ca232ea

APT_PACKAGES=(
  gcc-arm-none-eabi libnewlib-arm-none-eabi
  cmake ninja-build g++ make
  libeigen3-dev libgtest-dev googletest libcmocka-dev libbenchmark-dev
  nlohmann-json3-dev libyaml-cpp-dev libcli11-dev libfmt-dev
  can-utils libsocketcan-dev valgrind unzip tmux
  gdb-multiarch libosmesa6-dev ffmpeg
  clang libfuzzer-14-dev libomp-14-dev clang-format
)

step() { CURRENT_STEP="$1"; }
fail() { echo "deps: step '$CURRENT_STEP' failed: $*" >&2; exit 1; }
trap 'fail "command failed at line $LINENO"' ERR

step "debian packages"
missing=()
for pkg in "${APT_PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" || missing+=("$pkg")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "deps: installing Debian packages: ${missing[*]}"
  SUDO=""; [ "$(id -u)" = 0 ] || SUDO=sudo
  $SUDO apt-get update -qq || fail "apt-get update"
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${missing[@]}" >/dev/null \
    || fail "apt-get install ${missing[*]}"
fi

step "python venv"
if [ ! -x "$VENV/bin/python" ]; then
  echo "deps: creating $VENV"
  "$PYTHON_BIN" -m venv "$VENV" || fail "python3 -m venv (is python3-venv installed?)"
  "$VENV/bin/pip" install -q --upgrade pip >/dev/null || fail "pip upgrade"
fi
req_hash=$(sha256sum "$ROOT/tools/requirements.txt" | cut -d' ' -f1)
if [ "$(cat "$VENV/.requirements.sha256" 2>/dev/null)" != "$req_hash" ]; then
  echo "deps: installing Python packages from tools/requirements.txt (first time: a few minutes)"
  "$VENV/bin/pip" install -q --disable-pip-version-check -r "$ROOT/tools/requirements.txt" \
    || fail "pip install -r tools/requirements.txt"
  echo "$req_hash" > "$VENV/.requirements.sha256"
fi
CMEEL_PREFIX="$VENV/lib/python3.11/site-packages/cmeel.prefix"
[ -f "$CMEEL_PREFIX/lib/cmake/pinocchio/pinocchioConfig.cmake" ] \
  || fail "Pinocchio CMake config not found under $CMEEL_PREFIX"
[ -f "$CMEEL_PREFIX/share/example-robot-data/robots/anymal_c_simple_description/urdf/anymal.urdf" ] \
  || fail "ANYmal C URDF not found in example-robot-data"

step "project python packages"
# The project's own packages (sf_protocol, sf_flash, sf_can with its `sfbench` python-can
# interface, ...), editable from the one pyproject.toml: reinstalled only when pyproject.toml
# changed or this venv does not point at this checkout (a hash compare and one metadata
# lookup, ~0.1 s when present). Replaces the former .pth file and the separate sf_can install.
proj_hash=$( (sha256sum "$ROOT/pyproject.toml"; echo "$ROOT") | sha256sum | cut -d' ' -f1)
if [ "$(cat "$VENV/.project.sha256" 2>/dev/null)" != "$proj_hash" ] \
   || ! "$VENV/bin/python" -c 'import importlib.metadata as m; m.distribution("sensorized-feet")' 2>/dev/null; then
  echo "deps: installing the project's Python packages (pyproject.toml, editable) into $VENV"
  rm -f "$VENV/lib/python3.11/site-packages/sensorized_feet.pth"
  if "$VENV/bin/python" -c 'import importlib.metadata as m; m.distribution("sf-can")' 2>/dev/null; then
    "$VENV/bin/pip" uninstall -q -y sf-can >/dev/null || fail "pip uninstall sf-can (the former separate install)"
  fi
  out=$("$VENV/bin/pip" install -q --disable-pip-version-check --no-deps -e "$ROOT" 2>&1) \
    || { printf '%s\n' "$out" >&2; fail "pip install -e . (pyproject.toml)"; }
  echo "$proj_hash" > "$VENV/.project.sha256"
fi

step "unicorn"
UNICORN_DIR=$("$VENV/bin/python" -c 'import unicorn, os; print(os.path.dirname(unicorn.__file__))') \
  || fail "python package unicorn not importable"
[ -f "$UNICORN_DIR/include/unicorn/unicorn.h" ] || fail "unicorn headers missing in $UNICORN_DIR"

step "mujoco $MUJOCO_VERSION"
MJ_DIR="$DEPS/mujoco-$MUJOCO_VERSION"
if [ ! -f "$MJ_DIR/lib/libmujoco.so.$MUJOCO_VERSION" ] || [ ! -f "$MJ_DIR/include/mujoco/mujoco.h" ]; then
  echo "deps: fetching the MuJoCo $MUJOCO_VERSION C library from its wheel"
  tmp=$(mktemp -d)
  "$VENV/bin/pip" download -q --no-deps --only-binary=:all: --python-version 3.10 \
    --platform manylinux_2_17_x86_64 --platform manylinux2014_x86_64 \
    "mujoco==$MUJOCO_VERSION" -d "$tmp" || fail "pip download mujoco==$MUJOCO_VERSION"
  echo "$MUJOCO_SHA256  $tmp/$MUJOCO_WHEEL" | sha256sum -c --quiet - || fail "sha256 mismatch on $MUJOCO_WHEEL"
  rm -rf "$MJ_DIR.partial" && mkdir -p "$MJ_DIR.partial/lib" "$MJ_DIR.partial/include"
  (cd "$tmp" && unzip -q "$MUJOCO_WHEEL" 'mujoco/libmujoco.so*' 'mujoco/include/*') || fail "unzip wheel"
  cp "$tmp/mujoco/libmujoco.so.$MUJOCO_VERSION" "$MJ_DIR.partial/lib/"
  ln -sf "libmujoco.so.$MUJOCO_VERSION" "$MJ_DIR.partial/lib/libmujoco.so"
  cp -r "$tmp/mujoco/include/mujoco" "$MJ_DIR.partial/include/"
  rm -rf "$MJ_DIR" && mv "$MJ_DIR.partial" "$MJ_DIR"   # appears whole or not at all
  rm -rf "$tmp"
fi

step "environment file"
# One file the Makefile and the test runner read, so paths are computed once.
env_file="$DEPS/env.mk"
mkdir -p "$DEPS"
cat > "$env_file.tmp" <<EOF
CMEEL_PREFIX := $CMEEL_PREFIX
UNICORN_DIR := $UNICORN_DIR
MUJOCO_DIR := $MJ_DIR
EOF
mv "$env_file.tmp" "$env_file"
echo "deps: ok"
