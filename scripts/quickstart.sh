#!/usr/bin/env bash
# Quick start: installs what is missing, builds spreadsim (Release) and runs the default job.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)"
# The default job replaces its own last run; a job named on the command line does not.
if [ $# -eq 0 ]; then ./build/spreadsim run --overwrite; else ./build/spreadsim run "$@"; fi
