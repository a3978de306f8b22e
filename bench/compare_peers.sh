#!/usr/bin/env bash
# Side-by-side throughput of spreadsim, LIGGGHTS and LAMMPS on a shared workload, interleaved
# (each repeat runs every code at every process/thread count in turn), then medians and ratios.
# Not part of CI: a full pass at 20,000 steps takes about 12 minutes on 2 cores.
# Usage: bench/compare_peers.sh [cohesive-pack|cohesive-pile]
#   env: NSTEPS (20000), NPS ("1 2"), REPS (1), SPREADSIM (build/spreadsim)
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
W=${1:-cohesive-pack}
NSTEPS=${NSTEPS:-20000}; NPS=${NPS:-"1 2"}; REPS=${REPS:-1}
SPREADSIM=${SPREADSIM:-$ROOT/build/spreadsim}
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
