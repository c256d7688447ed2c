#!/usr/bin/env bash
# Install the dependencies (scripts/setup.sh), then configure and build tiltrotor in ./build
# (Release, -O3, -march=native: a build for this machine, as the benchmarks in docs/PERFORMANCE.md were
# measured; CMake's own default is portable, TILTROTOR_NATIVE=OFF). Extra arguments are passed to the
# CMake configure step (e.g. -DTILTROTOR_NATIVE=OFF).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DTILTROTOR_NATIVE=ON "$@" >/dev/null
cmake --build build
