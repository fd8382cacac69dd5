#!/usr/bin/env bash
# In-situ cost (a figure, not a test): the main job's case (the 2-D wet-bed flume,
# dp = 0.1 m) to 12 s with the pipelines called every 0.1 s simulated: all four with the
# maps every 2nd call (the case's render_every, as the main job runs), all four with the
# maps at every call, and the extracts alone; prints each run's wall time and the
# pipelines' share of it, as the solver measures it around the Catalyst calls.
#   bench/insitu_cost.sh [BUILD_DIR]     (default build/release)
set -euo pipefail
cd "$(dirname "$0")/.."
bin="${1:-build/release}/app/debrisflow"
[ -x "$bin" ] || { echo "no $bin: build first (scripts/setup.sh)"; exit 2; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
all="[erosion_depth, pore_pressure_ratio, yielded_phase, extracts]"
for run in "$all|2" "$all|1" "[extracts]|1"; do
  set=${run%|*} every=${run#*|}
  "$bin" run cases/usgs_entrainment_wet.yaml --out "$out/run" --force --quiet --set dp=0.1 --set time.end=12 \
    --set output.vtk=false --set insitu.every=0.1 --set insitu.render_every=$every \
    --set "insitu.pipelines=$set" >"$out/log" 2>&1 || { cat "$out/log"; exit 1; }
  wall=$(grep -o 'wall [0-9.]* s' "$out/log" | tail -1)
  share=$(grep -o 'in situ: .*wall time' "$out/log" | tail -1)
  echo "pipelines $set, render_every $every: $wall; $share"
done
