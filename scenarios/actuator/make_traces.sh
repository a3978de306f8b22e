#!/usr/bin/env bash
# Writes synthetic encoder traces for `spreadsim actuator fit --batch`: one trace per row of the
# reference study's camera validation table, sampled as the testbed's controller records
# (8 kSa/s, 1.25 um counts, 0.5 um noise, 50 ms) at the measured frequency and amplitude, and a
# targets.csv with the target frequency and amplitude. The batch fit then reproduces the table's
# errors. These are stand-ins for the study's encoder data, which is not published.
# Usage: scenarios/actuator/make_traces.sh [SPREADSIM] [OUT_DIR] [CAMERA_CSV]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
spreadsim="${1:-$here/../../build/spreadsim}"
out="${2:-runs/actuator/traces}"
camera="${3:-$here/../../data/reference/camera_validation.csv}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
mkdir -p "$out"
echo "trace,f_target_hz,a_target_um" > "$out/targets.csv"
seed=0
grep -v '^#' "$camera" | tail -n +2 | while IFS=, read -r f_target f_real _ a_target a_real _; do
  seed=$((seed + 1))
  printf -v name "f%04d.csv" "$f_target"  # zero-padded: name order is frequency order
  "$spreadsim" actuator sample --frequency-hz "$f_real" --amplitude-um "$a_real" --duration-s 0.05 \
    --noise-um 0.5 --seed "$seed" --no-plots --out "$work/$seed" >/dev/null
  cp "$work/$seed/trace.csv" "$out/$name"
  echo "$name,$f_target,$a_target" >> "$out/targets.csv"
done
echo "traces and targets.csv written to $out"
