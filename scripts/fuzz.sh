#!/usr/bin/env bash
# Fuzz the YAML loaders (vehicle, scenario, controller, campaign, SITL servo map) and the SITL
# servo-packet decoder with libFuzzer for SECONDS
# (default 60), with ASan + UBSan (float-cast-overflow included) on the loaders' code; fails on any
# crash, sanitizer report, leak, hang (> 10 s per input) or out-of-memory (> 2 GB). Needs ./build
# (scripts/build.sh) and clang-14 with libclang-rt-14-dev (scripts/setup.sh installs both). The
# seed corpus is every configs/**/*.yaml, prefixed with the byte that selects its loader; findings
# are written to build/fuzz/findings/ (make each a regression test; TILTROTOR_FUZZ_VERBOSE=1
# build/fuzz/build/fuzz_config FILE prints why an input was refused).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
work=build/fuzz
rm -rf "$work/prefix" "$work/corpus" "$work/tmp"
mkdir -p "$work/corpus" "$work/findings" "$work/tmp"
export TMPDIR="$PWD/$work/tmp"  # the target's scratch mirrors of configs/ (one per process)
cmake --install build --prefix "$work/prefix" >/dev/null
cmake -S fuzz -B "$work/build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++-14 \
      -DCMAKE_PREFIX_PATH="$PWD/$work/prefix" >/dev/null
cmake --build "$work/build"
seed() {  # seed SELECTOR DIR: every YAML file of DIR with its selector byte in front
  local n=0
  for f in "$2"/*.yaml; do
    { printf "\\x$1"; cat "$f"; } >"$work/corpus/$1-$(basename "$f")"
    n=$((n + 1))
  done
  echo "fuzz: $n seeds from $2"
}
seed 00 configs/vehicles
seed 01 configs/scenarios
seed 02 configs/controllers
seed 03 configs/campaigns
seed 04 configs/sitl
# A 16-servo packet (magic 18458, 1200 Hz, frame 1, every output at 1500 us) for the decoder.
{ printf '\x05\x1a\x48\xb0\x04\x01\x00\x00\x00'; for _ in $(seq 16); do printf '\xdc\x05'; done; } >"$work/corpus/05-packet"
# -detect_leaks: LeakSanitizer at exit of every run; -timeout/-rss_limit_mb: a hang or memory blow-up
# is a finding. The corpus grows in $work/corpus (scratch, rebuilt from configs/ on every call).
# -entropic_scale_per_exec_time: mutate fast inputs more often. A mission scenario's seed designs
# its controllers on every load (lqr-corridor: about 0.5 s under ASan); without this, those seeds
# took most of the time (1 440 inputs in 60 s, against 22 534 with it, coverage features 7 684 and
# 9 479, measured in one run). It makes the run nondeterministic for a given -seed.
ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
  "$work/build/fuzz_config" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=16384 \
  -entropic_scale_per_exec_time=1 \
  -artifact_prefix="$work/findings/" -print_final_stats=1 "$work/corpus"
