#!/usr/bin/env bash
# Side-by-side throughput of spreadsim, LIGGGHTS and LAMMPS on a shared workload, interleaved
# (each repeat runs every code at every process/thread count in turn), then medians and ratios.
# Not part of CI: a full pass at 20,000 steps takes about 12 minutes on 2 cores.
# Usage: bench/compare_peers.sh [cohesive-pack|cohesive-pile|spreading-liggghts]
#   env: NSTEPS (20000), NPS ("1 2"), REPS (1), SPREADSIM (build/spreadsim)
# spreading-liggghts (spreadsim and LIGGGHTS only, a whole spreading job per code and count, stage
# by stage; bench/spreading-liggghts/README.md): NPS, REPS, SPREADSIM, CASES ("a b"), KEEP (1: keep
# the run folders); NSTEPS does not apply.
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
W=${1:-cohesive-pack}
NSTEPS=${NSTEPS:-20000}; NPS=${NPS:-"1 2"}; REPS=${REPS:-1}
SPREADSIM=${SPREADSIM:-$ROOT/build/spreadsim}

# The spreading job of ../shared/bench/spreading-liggghts/ through its run.sh (preparation once,
# then the spread stage of each case) against its mirror bench/spreading-liggghts/: spreadsim
# prepares once (spreadsim prepare) and spreads each case from that preparation
# (--from-preparation), so that each stage has its own process and wall time, as in run.sh.
# Rates: particles x steps / wall time of the stage's process, the peer README's measure.
spreading_liggghts() {
  local job=$ROOT/../shared/bench/spreading-liggghts mine=$ROOT/bench/spreading-liggghts
  local cases=${CASES:-a b} c need=() sudo=""
  for c in $cases; do
    case $c in a|b) ;; *) echo "CASES: a and/or b, not '$c'" >&2; exit 1 ;; esac
  done
  command -v liggghts >/dev/null || need+=(liggghts)
  command -v mpirun >/dev/null || need+=(openmpi-bin)
  command -v bc >/dev/null || need+=(bc)
  if [ ${#need[@]} -gt 0 ]; then
    [ "$(id -u)" -eq 0 ] || sudo=sudo
    $sudo apt-get install -y -qq "${need[@]}" >/dev/null
  fi
  [ -x "$SPREADSIM" ] || { echo "build spreadsim first (scripts/test.sh)" >&2; exit 1; }
  [ -f "$job/run.sh" ] || { echo "$job/run.sh: not found" >&2; exit 1; }
  key() {  # a key set in the mirror's scenario.toml
    awk -F= -v k="$1" '$1 ~ "^" k "[ ]*$" {sub(/#.*/, "", $2); gsub(/[ "]/, "", $2); print $2; exit}' "$mine/scenario.toml"
  }
  local particles tmp results
  particles=$(key particles)
  tmp=$(mktemp -d "${TMPDIR:-/tmp}/spreading-liggghts.XXXXXX")
  results=$tmp/results; : >"$results"
  now() { date +%s.%N; }
  minus() { awk -v a="$1" -v b="$2" 'BEGIN {printf "%.3f", a - b}'; }
  plus() { awk -v a="$1" -v b="$2" 'BEGIN {printf "%.3f", a + b}'; }
  # A LIGGGHTS log's steps, and its loop rate: sum of steps x atoms (at each run's end) / loop time.
  loop_steps() { awk '/^Loop time of/ {s += $9} END {print s + 0}' "$1"; }
  loop_rate() { awk '/^Loop time of/ {t += $4; ps += $9 * $12} END {if (t > 0) printf "%.6g", ps / t; else print "nan"}' "$1"; }
  run_liggghts() {  # rep np
    local d=$tmp/liggghts-$1-np$2 c s w ps pw
    mkdir -p "$d"; cp -r "$job/." "$d/"; chmod -R u+w "$d"
    # The decks fix a 1 x 2 x 1 processor grid, which LIGGGHTS refuses for any other rank count.
    sed -i "s/^processors .*/processors 1 $2 1/" "$d/in.prep" "$d/in.spread"
    if ! NP=$2 CASES="$cases" "$d/run.sh" >"$d/run.out" 2>&1; then
      echo "LIGGGHTS failed at np=$2; the end of $d/run.out:" >&2; tail -n 20 "$d/run.out" >&2; exit 1
    fi
    ps=$(loop_steps "$d/log.prep"); pw=$(awk '$1 == "prep_wall_s" {print $2}' "$d/timings.txt")
    [ "$ps" -gt 0 ] || { echo "$d/log.prep: no 'Loop time' lines to count the steps" >&2; exit 1; }
    echo "LIGGGHTS $2 prep $ps $pw $(loop_rate "$d/log.prep")" | tee -a "$results"
    for c in $cases; do
      s=$(loop_steps "$d/log.spread_$c"); w=$(awk -v k="spread_${c}_wall_s" '$1 == k {print $2}' "$d/timings.txt")
      [ "$s" -gt 0 ] || { echo "$d/log.spread_$c: no 'Loop time' lines to count the steps" >&2; exit 1; }
      echo "LIGGGHTS $2 spread_$c $s $w $(loop_rate "$d/log.spread_$c")" | tee -a "$results"
      echo "LIGGGHTS $2 whole_$c $((ps + s)) $(plus "$pw" "$w")" | tee -a "$results"
    done
  }
  run_spreadsim() {  # rep np: one preparation, then each case's spread stage from it, as run.sh does
    local c scen out prep t0 t1 t2 ps pw total rate
    prep=$tmp/spreadsim-$1-np$2-preparation
    t0=$(now)
    "$SPREADSIM" prepare "$mine/scenario.toml" --threads "$2" --out "$prep" >"$prep.log" 2>&1 ||
      { echo "spreadsim failed (preparation, np=$2):" >&2; tail -n 20 "$prep.log" >&2; exit 1; }
    t1=$(now)
    pw=$(minus "$t1" "$t0")
    ps=$(sed -n 's/^prepared at t = .* (step \([0-9]*\)).*/\1/p' "$prep/log.txt" | tail -n 1)
    [ -n "$ps" ] || { echo "$prep/log.txt: no 'prepared at' line to count the preparation's steps" >&2; exit 1; }
    echo "spreadsim $2 prep $ps $pw" | tee -a "$results"
    for c in $cases; do
      scen=$mine/scenario.toml; [ "$c" = b ] && scen=$mine/scenario_oscillation.toml
      out=$tmp/spreadsim-$1-np$2-$c
      t1=$(now)
      "$SPREADSIM" run "$scen" --threads "$2" --out "$out" --from-preparation "$prep" >"$out.spread.log" 2>&1 ||
        { echo "spreadsim failed (spread stage, case $c, np=$2):" >&2; tail -n 20 "$out.spread.log" >&2; exit 1; }
      t2=$(now)
      read -r total rate < <(python3 -c 'import json, sys; m = json.load(open(sys.argv[1])); print(m["steps"], m["particle_steps_per_s"])' "$out/metrics.json")
      echo "spreadsim $2 spread_$c $((total - ps)) $(minus "$t2" "$t1") $rate" | tee -a "$results"
      echo "spreadsim $2 whole_$c $total $(plus "$pw" "$(minus "$t2" "$t1")")" | tee -a "$results"
    done
  }

  local rep np
  for rep in $(seq 1 "$REPS"); do
    for np in $NPS; do  # the codes' order alternates between repeats
      if [ $((rep % 2)) -eq 1 ]; then run_liggghts "$rep" "$np"; run_spreadsim "$rep" "$np"
      else run_spreadsim "$rep" "$np"; run_liggghts "$rep" "$np"; fi
    done
  done
  rates() {  # code np stage column: median, min, max of particles x steps / wall (column 0) or of that column
    awk -v c="$1" -v np="$2" -v st="$3" -v col="$4" -v p="$particles" \
      '$1 == c && $2 == np && $3 == st {v = col ? $col : p * $4 / $5; if (v != "" && v != "nan") print v}' "$results" |
      sort -g | awk '{v[NR] = $1} END {if (NR) print (NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2), v[1], v[NR]}'
  }
  local stages="prep" st m lo hi g glo ghi ws wg
  for c in $cases; do stages="$stages spread_$c"; done
  for c in $cases; do stages="$stages whole_$c"; done
  echo
  echo "spreading-liggghts, $particles particles, cases: $cases, $REPS repeat(s)"
  echo "median particle-steps/s [min-max] ($particles x steps / wall time of the stage's processes) and median wall time:"
  for np in $NPS; do
    for st in $stages; do
      read -r m lo hi <<<"$(rates spreadsim "$np" "$st" 0)" || true
      read -r g glo ghi <<<"$(rates LIGGGHTS "$np" "$st" 0)" || true
      ws=$(rates spreadsim "$np" "$st" 5 | cut -d' ' -f1); wg=$(rates LIGGGHTS "$np" "$st" 5 | cut -d' ' -f1)
      awk -v np="$np" -v st="$st" -v m="$m" -v lo="$lo" -v hi="$hi" -v g="$g" -v glo="$glo" -v ghi="$ghi" -v ws="$ws" -v wg="$wg" \
        'BEGIN {printf "  np=%s  %-8s  spreadsim %.3g [%.3g-%.3g] %6.0f s   LIGGGHTS %.3g [%.3g-%.3g] %6.0f s   ratio %s\n",
                np, st, m, lo, hi, ws, g, glo, ghi, wg, (g > 0 ? sprintf("%.2fx", m / g) : "n/a")}'
    done
  done
  echo "spread stage, time-step loop only (spreadsim: metrics.json particle_steps_per_s of the restarted run;"
  echo "LIGGGHTS: steps x atoms at the run's end / Loop time):"
  for np in $NPS; do
    for c in $cases; do
      m=$(rates spreadsim "$np" "spread_$c" 6 | cut -d' ' -f1); g=$(rates LIGGGHTS "$np" "spread_$c" 6 | cut -d' ' -f1)
      awk -v np="$np" -v st="spread_$c" -v m="$m" -v g="$g" \
        'BEGIN {printf "  np=%s  %-8s  spreadsim %.3g   LIGGGHTS %.3g   ratio %s\n", np, st, m, g, (g > 0 ? sprintf("%.2fx", m / g) : "n/a")}'
    done
  done
  for c in $cases; do
    m=$(rates spreadsim 1 "whole_$c" 0 | cut -d' ' -f1); lo=$(rates spreadsim 2 "whole_$c" 0 | cut -d' ' -f1)
    g=$(rates LIGGGHTS 1 "whole_$c" 0 | cut -d' ' -f1); hi=$(rates LIGGGHTS 2 "whole_$c" 0 | cut -d' ' -f1)
    [ -n "$m" ] && [ -n "$lo" ] && [ -n "$g" ] && [ -n "$hi" ] || continue
    awk -v c="$c" -v a="$m" -v b="$lo" -v x="$g" -v y="$hi" \
        'BEGIN {printf "whole run (%s), 2 against 1 thread/process: spreadsim %.2f, LIGGGHTS %.2f\n", c, b / a, y / x}'
  done
  if [ -n "${KEEP:-}" ]; then echo "runs kept in $tmp"; else rm -rf "$tmp"; fi
}
if [ "$W" = spreading-liggghts ]; then spreading_liggghts; exit 0; fi
PEERS=$ROOT/../shared/bench/cohesive-pack/peers
if ! command -v lmp >/dev/null || ! command -v liggghts >/dev/null; then
  sudo=""; [ "$(id -u)" -eq 0 ] || sudo=sudo
  $sudo apt-get install -y -qq lammps liggghts >/dev/null
fi
[ -x "$SPREADSIM" ] || { echo "build spreadsim first (scripts/test.sh)" >&2; exit 1; }
results=$(mktemp)
for rep in $(seq 1 "$REPS"); do
  for np in $NPS; do
    NSTEPS=$NSTEPS NPS=$np REPS=1 "$PEERS/run.sh" "$W" 2>/dev/null | tee -a "$results"
    rate=$("$SPREADSIM" bench "$W" --steps "$NSTEPS" --threads "$np" | awk '/^particle_steps_per_s:/ {print $2}')
    echo "spreadsim $np $rate" | tee -a "$results"
  done
done
median() {  # of the rates of code $1 at np $2, with min and max
  awk -v c="$1" -v np="$2" '$1==c && $2==np {print $3}' "$results" | sort -g |
    awk '{v[NR]=$1} END {if (NR) print (NR%2 ? v[(NR+1)/2] : (v[NR/2]+v[NR/2+1])/2), v[1], v[NR]}'
}
echo
echo "workload $W, $NSTEPS steps, $REPS repeat(s): median particle-steps/s [min-max]"
for np in $NPS; do
  for code in spreadsim LIGGGHTS LAMMPS; do
    read -r m lo hi <<<"$(median $code "$np")"
    printf "  %-9s np=%s  %.3g [%.3g-%.3g]\n" "$code" "$np" "$m" "$lo" "$hi"
  done
done
echo "ratios of medians (spreadsim / peer):"
for np in $NPS; do
  s=$(median spreadsim "$np" | cut -d' ' -f1)
  g=$(median LIGGGHTS "$np" | cut -d' ' -f1)
  l=$(median LAMMPS "$np" | cut -d' ' -f1)
  awk -v np="$np" -v s="$s" -v g="$g" -v l="$l" 'BEGIN {printf "  np=%s  vs LIGGGHTS %.2fx  vs LAMMPS %.2fx\n", np, s/g, s/l}'
done
s1=$(median spreadsim 1 | cut -d' ' -f1); s2=$(median spreadsim 2 | cut -d' ' -f1)
[ -n "$s1" ] && [ -n "$s2" ] && awk -v a="$s1" -v b="$s2" 'BEGIN {printf "spreadsim 2-thread speed-up: %.2f\n", b/a}'
rm -f "$results"
