#!/usr/bin/env bash
# Installs the Debian 12 packages debrisflow needs (only those missing), then
# configures and builds with a CMake preset. Idempotent: a second run only rebuilds
# what changed.
#   scripts/setup.sh [PRESET]      (default: release)
set -euo pipefail
cd "$(dirname "$0")/.."
preset="${1:-release}"

packages=(
  g++ make cmake pkg-config
  libeigen3-dev libyaml-cpp-dev libgtest-dev
  paraview paraview-dev python3-paraview
  xvfb xauth
  time                 # GNU time: the refusal test measures the resident memory
  python3-matplotlib   # scripts/compare_flume.py and scripts/figures.py plots
  ffmpeg               # the in-situ frames assembled into movies at the end of a run
  # ParaView's exported VTK targets name these (see docs/ARCHITECTURE.md, "Build")
  libfreetype-dev libx11-dev libglew-dev libxml2-dev libopenmpi-dev libboost-dev
  libhdf5-openmpi-dev libnetcdf-dev
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -q
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

jobs=$(nproc 2>/dev/null || echo 2)
cmake --preset "$preset" >/dev/null
cmake --build --preset "$preset" -j "$jobs"
