#!/usr/bin/env bash
# Quick start: installs what is missing, builds spreadsim (Release) and runs the default job.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)"
./build/spreadsim run "$@"
