#!/usr/bin/env bash
# Installs the Debian packages spreadsim builds with, only those that are missing (idempotent).
# pybind11-dev and python3-dev build `import spreadsim` (python/), python3-pytest tests it; chromium
# renders `spreadsim report`'s page in its test (tests/test_report.cpp).
set -euo pipefail
packages=(build-essential cmake pkg-config libtomlplusplus-dev libcli11-dev nlohmann-json3-dev
          libgtest-dev libgmock-dev libbenchmark-dev libopenmpi-dev openmpi-bin libpng-dev zlib1g-dev libtiff-dev libfftw3-dev python3 python3-matplotlib python3-numpy python3-vtk9
          pybind11-dev python3-dev python3-pytest
          clang clang-format libclang-rt-dev libomp-dev chromium)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all packages present"
  exit 0
fi
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
echo "install-deps: installing ${missing[*]}"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
