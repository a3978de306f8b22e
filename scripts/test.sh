#!/usr/bin/env bash
# Builds and runs the whole test suite (every test at 1 and at 2 threads).
#   scripts/test.sh              Release build in build/
#   scripts/test.sh --sanitize   AddressSanitizer + UndefinedBehaviorSanitizer build in build-sanitize/,
#                                the one-thread tests (memory errors and undefined behaviour do not
#                                depend on the thread count) except the mini spread, whose pipeline
#                                SpreadingCli.PauseAndRestartFromTheCommandLine also runs (it takes
#                                4 min under ASan; both keep CI under 30 minutes), and the
#                                three-layer spread, whose stages the set-up tests check
set -euo pipefail
cd "$(dirname "$0")/.."
dir=build
flags=(-DCMAKE_BUILD_TYPE=Release)
select=()
if [ "${1:-}" = "--sanitize" ]; then
  dir=build-sanitize
  flags=(-DCMAKE_BUILD_TYPE=RelWithDebInfo -DSPREADSIM_SANITIZE=ON)
  select=(-R '^threads1[.]' -E 'SpreadingRun[.](MiniSpread|ThreeLayers)')
fi
cmake -S . -B "$dir" "${flags[@]}" >/dev/null
cmake --build "$dir" -j"$(nproc)"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# One test at a time: the two-thread tests would otherwise fight over the cores.
ctest --test-dir "$dir" --output-on-failure "${select[@]}"
