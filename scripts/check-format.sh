#!/usr/bin/env bash
# Checks that every tracked C++ and CUDA file is formatted by the repository's .clang-format
# (CI runs it first). To fix: git ls-files '*.cpp' '*.hpp' '*.cu' | xargs clang-format -i
set -euo pipefail
cd "$(dirname "$0")/.."
if ! git ls-files -z '*.cpp' '*.hpp' '*.cu' | xargs -0 clang-format --dry-run --Werror; then
  echo "check-format: the files above differ from .clang-format; fix with" >&2
  echo "  git ls-files '*.cpp' '*.hpp' '*.cu' | xargs clang-format -i" >&2
  exit 1
fi
echo "check-format: every C++ file is formatted"
