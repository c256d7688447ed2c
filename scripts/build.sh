#!/usr/bin/env bash
# Install the dependencies (scripts/setup.sh), then configure and build tiltrotor in ./build
# (Release, -O3, -march=native). Extra arguments are passed to the CMake configure step.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
cmake --build build
