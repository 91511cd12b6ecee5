#!/usr/bin/env bash
# The README's main command: installs what is missing, builds, then runs the seed's experiments
# (Mouraille & Luding) with dem_run and prints the wave-speed table. Outputs go to out/ (or $1).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
out=${1:-"$here/out"}
"$here/scripts/setup.sh" "$here/build" >/dev/null
mkdir -p "$out"
bin="$here/build/apps"
scenes="$here/data/scenes"
t0=$(date +%s.%N)
run() {  # name scene [--set ...]
  local name=$1 scene=$2
  shift 2
  "$bin/dem_run" "$scenes/$scene.toml" -o "$out/$name.h5" --summary "$out/$name.json" -q "$@"
}
run fig2_walls seed_fig2_walls
run fig3_friction seed_fig3_friction --sweep material.mu=0,0.001,0.01,0.1,0.5
run fig4_P seed_fig4_periodic --set 'perturbation.direction="z"'
run fig4_S seed_fig4_periodic --set 'perturbation.direction="x"'
run rotational seed_rotational
t1=$(date +%s.%N)
/usr/bin/python3 "$here/scripts/speeds_table.py" "$out"/fig2_walls.json "$out"/fig3_friction.json \
  "$out"/fig4_P.json "$out"/fig4_S.json "$out"/rotational.json
printf 'all runs in %.1f s; run files and JSON summaries in %s\n' "$(echo "$t1 - $t0" | bc)" "$out"
