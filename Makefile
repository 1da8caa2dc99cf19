# The one entry point. `make help` lists the targets.
SHELL := /bin/bash
.DEFAULT_GOAL := build
ROOT := $(CURDIR)
PY := $(ROOT)/.venv/bin/python
NATIVE := build/native
CROSS := build/firmware
SANITIZE := build/sanitize
JOBS ?= $(shell nproc)
# make walk-sweep's seeds (a variable: inside $(or ...) the commas would split the list)
SWEEP_SEEDS = $(or $(SEEDS),1$(comma)2$(comma)3)
comma := ,

# Paths found by tools/deps.sh (MuJoCo, cmeel prefix, Unicorn). On a fresh machine the file is
# missing: make builds it with deps.sh, then restarts and reads it.
.deps/env.mk: tools/deps.sh tools/requirements.txt
	@bash tools/deps.sh
include .deps/env.mk

CMAKE_COMMON := -G Ninja -DSF_PYTHON=$(PY)
NATIVE_ARGS := $(CMAKE_COMMON) -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=$(CMEEL_PREFIX) \
  -DMUJOCO_DIR=$(MUJOCO_DIR) -DUNICORN_DIR=$(UNICORN_DIR)
CROSS_ARGS := $(CMAKE_COMMON) -DCMAKE_BUILD_TYPE=MinSizeRel \
  -DCMAKE_TOOLCHAIN_FILE=$(ROOT)/cmake/arm-none-eabi.cmake
# clang + ASan/UBSan + libFuzzer coverage (cmake/sanitize.cmake); -O1 keeps stacks readable.
SANITIZE_ARGS := $(NATIVE_ARGS) -DCMAKE_BUILD_TYPE=Debug -DCMAKE_C_FLAGS_DEBUG="-O1 -g" \
  -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g" -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DSF_SANITIZE=ON

.PHONY: help deps build firmware sanitize-build sanitize test run bench soak walk-sweep fuzz debug clean protocol format format-check

help: ## list every target with one line each
	@grep -hE '^[a-z-]+:.*## ' $(MAKEFILE_LIST) | sed -E 's/^([a-z-]+):.*## (.*)/  make \1\t\2/' | expand -t 20

deps: ## install what is missing (Debian packages, .venv, MuJoCo 2.2.2, Pinocchio, Unicorn); quick when present
	@bash tools/deps.sh

# A tree is configured once: deps is order-only (it runs first, but does not make build.ninja
# out of date), and afterwards CMake re-runs itself when a CMakeLists.txt or cmake/ file changes.
$(NATIVE)/build.ninja: | deps
	@cmake -S . -B $(NATIVE) $(NATIVE_ARGS) >/dev/null
	@ln -sf $(NATIVE)/compile_commands.json compile_commands.json

$(CROSS)/build.ninja: | deps
	@cmake -S . -B $(CROSS) $(CROSS_ARGS) >/dev/null

$(SANITIZE)/build.ninja: | deps
	@cmake -S . -B $(SANITIZE) $(SANITIZE_ARGS) >/dev/null

build: deps $(NATIVE)/build.ninja firmware ## build the native tree (host, bench, tests) and the firmware
	@cmake --build $(NATIVE) -j $(JOBS)

firmware: deps $(CROSS)/build.ninja ## cross-build build/firmware/foot.elf (+ .bin, .map) and print its size
	@cmake --build $(CROSS) -j $(JOBS)
	@if [ -f $(CROSS)/foot.elf ]; then arm-none-eabi-size $(CROSS)/foot.elf; fi

sanitize-build: deps $(SANITIZE)/build.ninja ## build the sanitizer tree build/sanitize (unit/protocol tests, fuzz targets)
	@cmake --build $(SANITIZE) -j $(JOBS) --target sanitize

sanitize: sanitize-build ## unit and protocol tests under ASan + UBSan, then the short fuzz runs
	@$(PY) tools/run_tests.py --sanitize $(SANITIZE) --stage sanitize --stage fuzz

test: build sanitize-build ## the whole test bench: unit, vectors, sanitize, fuzz, HIL; ends with "N passed, N failed"
	@$(PY) tools/run_tests.py --native $(NATIVE) --sanitize $(SANITIZE)

run: build ## the main job: the bench's default scenario (V planks) with both controllers
	@$(PY) tools/run.py

bench: build ## run the benchmarks; JSON lines on stdout and in out/bench/results.jsonl
	@$(PY) tools/bench.py --native $(NATIVE) --cross $(CROSS)

soak: build ## the full power-cut sweep of a firmware update (1000 cuts, ~15 min): [CUTS=1000]
	@SF_NATIVE=$(NATIVE) SF_CROSS=$(CROSS) $(PY) tools/perf/bench_update.py --cuts $(or $(CUTS),1000)

walk-sweep: build ## the terrain walks, both controllers, several seeds: where each fell (3 min measured, 24 runs): [SEEDS=1,2,3 JOBS=2 WALKS=stones,... SPEED=1]
	@$(PY) tools/walk_sweep.py --seeds $(SWEEP_SEEDS) --jobs $(or $(JOBS),2) $(if $(WALKS),--walks $(WALKS)) \
	  --speed-scale $(or $(SPEED),1)

debug: build ## the bench with one foot's firmware waiting for GDB: [FOOT=LF SCENARIO=v_planks_host PORT=3333 DURATION=s]
	@$(PY) tools/debug.py --foot $(or $(FOOT),LF) --scenario $(or $(SCENARIO),v_planks_host) \
	  --port $(or $(PORT),3333) $(if $(DURATION),--duration-s $(DURATION))

fuzz: sanitize-build ## long fuzzing run (>= 10 M executions); fuzz.* lines in out/bench/results.jsonl
	@$(PY) tools/fuzz.py long --tree $(SANITIZE)

protocol: deps ## regenerate the DBC and the C/C++/Python protocol constants from protocol/sf_protocol.yaml
	@$(PY) protocol/codegen/gen_protocol.py

# Every checked-in C/C++ file but the generated protocol headers, for .clang-format.
FORMAT_FILES = $(shell git ls-files '*.c' '*.h' '*.cpp' '*.hpp' ':!protocol/c/include/sf/protocol.h' \
  ':!protocol/cpp/include/sf/protocol.hpp' ':!protocol/cpp/include/sf/protocol/*.hpp')

format: deps ## reformat every C/C++ file with .clang-format (in place)
	@clang-format -i $(FORMAT_FILES)

format-check: deps ## list the C/C++ files .clang-format would change; exit 1 if any (changes nothing)
	@out=$$(clang-format --dry-run -Werror $(FORMAT_FILES) 2>&1) || { \
	  echo "format-check: not formatted (make format):"; \
	  echo "$$out" | grep -oE '^[^: ]+\.(c|h|cpp|hpp):' | tr -d : | sort -u | sed 's/^/  /'; exit 1; }

clean: ## remove build/ and out/ (keeps .venv and .deps)
	rm -rf build out compile_commands.json
