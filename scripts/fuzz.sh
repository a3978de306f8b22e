#!/usr/bin/env bash
# Builds the libFuzzer targets of spreadsim's file readers (clang++, AddressSanitizer and
# UndefinedBehaviorSanitizer) in build-fuzz/ and runs each from its seeds (with libFuzzer's seed 1)
# for a fixed time. Any crash, sanitizer report, allocation over the memory limit or exception
# other than spreadsim's own refusal fails the script and leaves the input in build-fuzz/findings/.
# What a target found to be new stays in build-fuzz/corpus/ and seeds the next run.
#   scripts/fuzz.sh                          every target for 30 s (CI)
#   scripts/fuzz.sh stl tiff                 only those targets
#   SECONDS_EACH=3600 scripts/fuzz.sh tiff   one target for an hour
#   RUNS=20000 scripts/fuzz.sh               a fixed number of inputs each instead
set -euo pipefail
cd "$(dirname "$0")/.."
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(scenario particle_table vtp_frame stl tiff actuator_trace checkpoint)
seconds_each=${SECONDS_EACH:-30}
runs=${RUNS:--1}
[ "$runs" = -1 ] || seconds_each=0
dir=build-fuzz
cmake -S . -B "$dir" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DSPREADSIM_FUZZ=ON -DSPREADSIM_TESTS=OFF -DSPREADSIM_BENCHMARKS=OFF -DSPREADSIM_NATIVE=OFF \
  -DSPREADSIM_MPI=OFF >/dev/null
cmake --build "$dir" -j"$(nproc)" --target fuzzers

# Seeds: generated files of every kind, then the repository's own scenarios and tables.
seeds="$dir/seeds"
rm -rf "$seeds"
"$dir/fuzz/fuzz_seeds" "$seeds"
find scenarios -name '*.toml' -exec cp --backup=numbered {} "$seeds/scenario/" \;
find scenarios data -name '*.csv' -size -64k -exec cp --backup=numbered {} "$seeds/particle_table/" \;

export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
mkdir -p "$dir/findings"
for target in "${targets[@]}"; do
  corpus="$dir/corpus/$target"
  mkdir -p "$corpus"
  if [ "$runs" = -1 ]; then echo "fuzz: $target (${seconds_each} s)"; else echo "fuzz: $target ($runs inputs)"; fi
  if ! "$dir/fuzz/fuzz_$target" "$corpus" "$seeds/$target" -seed=1 -runs="$runs" \
       -max_total_time="$seconds_each" -timeout=10 -rss_limit_mb=6144 -print_final_stats=1 \
       -artifact_prefix="$dir/findings/$target-" > "$dir/fuzz_$target.log" 2>&1; then
    tail -n 60 "$dir/fuzz_$target.log"
    echo "fuzz: $target found a defect; its input is in $dir/findings/ (rerun: $dir/fuzz/fuzz_$target FILE)" >&2
    exit 1
  fi
  grep -E '^stat::(number_of_executed_units|peak_rss_mb)' "$dir/fuzz_$target.log" | tr '\n' ' '
  echo
done
echo "fuzz: no defects in ${targets[*]}"
