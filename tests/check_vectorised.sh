#!/usr/bin/env bash
# Fails unless every batched contact law in the binary runs its loop on packed doubles with the
# whole law inlined: a role the compiler stopped inlining, or a branch in a role, silently turns
# PairBatch::evaluate back into scalar code at half the speed (that happened once, as
# the force loop grew). Packed square roots (sqrtpd) appear only in the vectorised loop.
# Usage: check_vectorised.sh BINARY
set -euo pipefail
objdump -d -C --no-show-raw-insn "$1" | awk '
  function close_law() { if (inside && (!packed || calls)) bad++; inside = 0 }
  /^[0-9a-f]+ <.*PairBatch::evaluate</ { close_law(); inside = 1; laws++; packed = 0; calls = 0; next }
  /^[0-9a-f]+ </ { close_law() }
  inside && /sqrtpd/ { packed = 1 }
  inside && /\tcall.*spreadsim::/ { calls++ }
  END {
    close_law()
    printf "%d batched laws, %d not vectorised or with calls left\n", laws, bad
    exit (laws == 0 || bad > 0)
  }'
