#!/usr/bin/env bash
# The main job: sets up and builds (scripts/setup.sh), then runs the USGS flume over a
# wet erodible bed (cases/usgs_entrainment_wet.yaml: 2-D, dp = 0.03 m, the bed 4 particle
# layers, the first 6 s: about 10 minutes on 2 cores) with the in-situ maps and extracts,
# compares its gauges with the measured USGS hydrographs and says where everything is.
# Later options override: --set time.end=12 for the whole passage (about 20 minutes).
#   scripts/run_main.sh [extra debrisflow run options...]
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh release
out=runs/main
build/release/app/debrisflow run cases/usgs_entrainment_wet.yaml --out "$out" --force --set time.end=6 "$@"
/usr/bin/python3 scripts/compare_flume.py "$out" --plots "$out/comparison" >/dev/null
cat <<EOT

The run is in $out:
  images (in situ)   $out/insitu/*.png   phases and pore-pressure ratio in a window that follows
                     the front, erosion depth along the bed (every 0.2 s)
  movies (in situ)   $out/insitu/*.mp4   one per map (when ffmpeg is installed)
  summary            $out/insitu/summary.png   front, gauges against the USGS data, erosion profile
  extracts (in situ) $out/insitu/diagnostics.csv and $out/insitu/particles_*.vtp
  diagnostics        $out/diagnostics.csv   front, entrained volume, eroded length, gauges
  particles          $out/particles.pvd     (open in ParaView)
  comparison         $out/comparison/comparison.txt and *.png: the run's gauges against the
                     measured USGS gate-release hydrographs (a rigid bed: the wet bed is
                     expected to differ; docs/validation.md compares like with like)
EOT
cat "$out/comparison/comparison.txt"
