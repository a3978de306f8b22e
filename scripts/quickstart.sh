#!/usr/bin/env bash
# Quick start: installs what is missing, builds spreadsim (Release) and runs the default job.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)"
# `spreadsim` by name: the binary, scenarios, tools and reference tables under ~/.local (Debian's
# ~/.profile puts ~/.local/bin on PATH at the next login when it exists).
cmake --install build --prefix "$HOME/.local" >/dev/null
case ":$PATH:" in *":$HOME/.local/bin:"*) ;; *) echo "spreadsim is installed in $HOME/.local/bin: add it to PATH (export PATH=\"\$HOME/.local/bin:\$PATH\")";; esac
# The default job replaces its own last run; a job named on the command line does not.
if [ $# -eq 0 ]; then ./build/spreadsim run --overwrite; else ./build/spreadsim run "$@"; fi
