#!/usr/bin/env bash
# Build the CLI and the unit tests with AddressSanitizer + UndefinedBehaviorSanitizer (GCC, -O1,
# float-cast-overflow included, every UBSan report fatal) in ./build-sanitize, then run the whole
# test suite and every shipped scenario under them. OpenMPI's own allocations that live until exit
# are suppressed for LeakSanitizer (scripts/lsan.supp); nothing of tiltrotor's is. Exits non-zero on
# any report. Slow: about 110 compilations at -O1 with instrumentation (tens of minutes on 2 cores),
# then the suite at ASan speed. Extra arguments go to ctest (e.g. -R CliLimits for a part).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
flags="-O1 -g -fno-omit-frame-pointer -fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=undefined"
cmake -S . -B build-sanitize -G Ninja -DCMAKE_BUILD_TYPE=None -DCMAKE_CXX_FLAGS="$flags" \
      -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined" \
      -DTILTROTOR_BUILD_BENCHMARKS=OFF -DTILTROTOR_BUILD_PYTHON=OFF -DTILTROTOR_TEST_TIMEOUT=3600 >/dev/null
cmake --build build-sanitize
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export LSAN_OPTIONS="suppressions=$PWD/scripts/lsan.supp:print_suppressions=0"
# The unit tests (the CLI tests run the sanitized CLI); the install-consumer test builds with the
# default flags and is not a sanitizer run.
# TILTROTOR_TEST_TIMEOUT=3600 and --timeout 1800 (the tests without the property): at ASan speed the
# slowest tests (the corridor grids, the controller benchmark) take 5-15 minutes, beyond the suite's 300 s.
ctest --test-dir build-sanitize --output-on-failure -j2 --timeout 1800 -E '^InstallConsumer|Mpi' "$@"
# The MPI runs with full (DWARF) stacks at every allocation: OpenMPI's plugins are dlclose'd before
# LeakSanitizer reports, so their frames are <unknown module>, and only the slow unwinder reaches the
# libmpi / libopen-pal frames below them that scripts/lsan.supp names (too slow for the whole suite).
ASAN_OPTIONS="$ASAN_OPTIONS:fast_unwind_on_malloc=0" ctest --test-dir build-sanitize --output-on-failure --timeout 1800 -R Mpi "$@"
cli=build-sanitize/bin/tiltrotor
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for s in configs/scenarios/*.yaml; do
  "$cli" simulate "$s" -q -o "$out/$(basename "$s" .yaml)"
done
echo "sanitize: the suite and $(ls configs/scenarios/*.yaml | wc -l) scenarios ran with no sanitizer report"
