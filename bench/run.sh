#!/usr/bin/env bash
# Benchmarks (figures, not tests): dam breaks at fixed sizes, at 1 and 2 threads, the
# multi-phase case at the sizes of the 40k (2-D) and 50k (3-D) dam breaks (symplectic,
# with the dam breaks on the same scheme beside them, and the multi-phase cases' own
# particles with Newtonian materials, for the ratios printed last), and the 3-D
# USGS gate release (cases/usgs_gate_release.yaml, dp = 0.1 m, its first 200 steps). Each
# configuration runs REPEATS times, interleaved, and the median is reported (wall-clock
# on shared machines varies by tens of percent between runs).
#   bench/run.sh [BUILD_DIR]        (default build/release; scripts/setup.sh builds it)
#   QUICK=1 bench/run.sh            skips the largest sizes; REPEATS=N (default 3)
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build/release}"
bin="$build/bench/debrisflow-bench"
[ -x "$bin" ] || { echo "no $bin: build first (scripts/setup.sh)"; exit 2; }
repeats="${REPEATS:-3}"
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(free -g | awk '/Mem/{print $2}') GiB"
echo "build: $build, $repeats repeats each, median shown"
# case:dp:steps[:symplectic|cells] -- dp chosen for about 10k, 40k, 160k particles (2-D) and
# 50k, 200k, 1M (3-D), fluid + boundary; the dam breaks use Verlet unless the spec says
# symplectic (the multi-phase cases are symplectic in their files); "cells" and "walk" run
# the case with numerics.neighbour_search: cells (no Verlet lists) or walk (no lists and no
# masks, on half cells): the memory without them; "lagged" with numerics.rheology_update:
# lagged (the flume cases' viscoplastic step: the velocity gradient in the force pass)
sym=("dam_break_2d_bench:0.00222:200:symplectic" "dam_break_3d_bench:0.0165:50:symplectic"
     "multiphase_2d_bench:0.00235:200" "multiphase_3d_bench:0.0172:50"
     "multiphase_2d_bench:0.00235:200:lagged" "multiphase_3d_bench:0.0172:50:lagged"
     "multiphase_2d_newtonian_bench:0.00235:200" "multiphase_3d_newtonian_bench:0.0172:50")
runs=(
  "dam_break_2d_bench:0.0047:400" "dam_break_2d_bench:0.00222:400" "dam_break_2d_bench:0.0011:200"
  "dam_break_3d_bench:0.0165:100" "dam_break_3d_bench:0.0093:60" "dam_break_3d_bench:0.005:20"
  "${sym[@]}" "usgs_gate_release_3d:0.1:200"
  "dam_break_3d_bench:0.0165:100:cells" "dam_break_3d_bench:0.005:20:cells" "multiphase_3d_bench:0.0172:50:cells"
  "dam_break_3d_bench:0.0165:100:walk" "dam_break_3d_bench:0.005:20:walk"
)
if [ "${QUICK:-0}" = 1 ]; then
  runs=("dam_break_2d_bench:0.0047:400" "dam_break_2d_bench:0.00222:400" "dam_break_3d_bench:0.0165:100" "${sym[@]}"
        "dam_break_3d_bench:0.0165:100:cells")
fi
log=$(mktemp)
for r in $(seq "$repeats"); do
  for spec in "${runs[@]}"; do
    IFS=: read -r name dp steps scheme <<<"$spec"
    case_file="bench/cases/$name.yaml" extra=()
    if [ "$scheme" = cells ] || [ "$scheme" = walk ]; then
      extra=(--set numerics.neighbour_search="$scheme")
    elif [ "$scheme" = lagged ]; then
      extra=(--set numerics.rheology_update=lagged)
    elif [ -n "$scheme" ]; then
      extra=(--set numerics.integrator="$scheme")
    fi
    if [ "$name" = usgs_gate_release_3d ]; then  # the flume case itself, in 3-D
      case_file=cases/usgs_gate_release.yaml extra=(--set dimension=3)
    fi
    for t in 1 2; do
      line=$("$bin" "$case_file" --threads "$t" --steps "$steps" --set dp="$dp" "${extra[@]}")  # stops on failure
      echo "scheme=${scheme:-file} $line" >>"$log"
    done
  done
done
python3 - "$log" <<'PY'
import re, sys, statistics
rows = {}
for line in open(sys.argv[1]):
    f = dict(re.findall(r'(\w[\w-]*)=\s*([0-9.e+-]+)', line))
    scheme, name = line.split()[:2]
    name += ' (symplectic)' if scheme == 'scheme=symplectic' or name.startswith('multiphase') else ''
    name += ' (cells)' if scheme == 'scheme=cells' else ''
    name += ' (walk)' if scheme == 'scheme=walk' else ''
    name += ' (lagged)' if scheme == 'scheme=lagged' else ''
    key = (name, f['dp'], f['threads'])
    rate = float(re.search(r'([0-9.]+) Mparticle-steps/s', line).group(1))
    peak = float(re.search(r'peak=\s*([0-9.]+) MiB', line).group(1))
    rows.setdefault(key, {'n': int(float(f['particles'])), 'steps': f['steps'], 'rates': [], 'peak': peak, 'moving': []})
    rows[key]['rates'].append(rate)
    rows[key]['moving'].append(float(re.search(r'([0-9.]+) us/moving-particle-step', line).group(1)))
# us/moving: per step of a moving particle (fluid, mobilised sediment): a tank's walls cost
# little, and the small cases are mostly walls
print(f"{'case':45} {'dp':>8} {'thr':>3} {'particles':>9} {'steps':>5} {'Mp-steps/s':>10} {'us/p-step':>9} {'spread':>7} {'MiB':>7} {'B/part':>6} {'us/moving':>9}")
for (name, dp, t), r in rows.items():
    m = statistics.median(r['rates'])
    spread = (max(r['rates']) - min(r['rates'])) / m
    print(f"{name:45} {dp:>8} {t:>3} {r['n']:>9} {r['steps']:>5} {m:>10.3f} {1/m:>9.3f} {100*spread:>6.0f}% {r['peak']:>7.1f} {r['peak']*2**20/r['n']:>6.0f} {statistics.median(r['moving']):>9.3f}")
# the viscoplastic step over the Newtonian one, per particle-step (medians): against the
# same particles with Newtonian materials, and against the dam break of about that count
us = {(name, t): 1 / statistics.median(r['rates']) for (name, dp, t), r in rows.items()}
for d in ('2d', '3d'):
    for t in ('1', '2'):
        newt = us.get((f'multiphase_{d}_newtonian_bench (symplectic)', t))
        dam = us.get((f'dam_break_{d}_bench (symplectic)', t))
        for rheo in ('', ' (lagged)'):
            mp = us.get((f'multiphase_{d}_bench (symplectic){rheo}', t))
            if mp and newt and dam:
                print(f"multi-phase {d}{rheo or ' (current)'}, {t} thread(s): {mp / newt:.2f} times the same particles Newtonian, "
                      f"{mp / dam:.2f} times the dam break")
PY
rm -f "$log"
