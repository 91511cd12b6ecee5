#!/usr/bin/env bash
# The README's main command: installs what is missing, builds, then runs the whole chain on the seed's
# scenes (Mouraille & Luding): dem_run -> stiffness_from_fabric -> continuum_wave -> wave_report, and
# prints the DEM speeds table and where the report is. Outputs go to out/ (or $1).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
out=${1:-"$here/out"}
"$here/scripts/setup.sh" "$here/build" >/dev/null
mkdir -p "$out/report"
bin="$here/build/apps"
scenes="$here/data/scenes"
t0=$(date +%s.%N)
echo "main job: stage times"

# stamp LABEL: prints the seconds since the previous stamp (where the main job spends its time).
t_prev=$t0
stamp() {
  local t
  t=$(date +%s.%N)
  printf '  %-34s %6.1f s\n' "$1" "$(echo "$t - $t_prev" | bc)"
  t_prev=$t
}

# chain NAME SCENE CONTINUUM [--set key=value ...]: every stage of one scene with the same overrides;
# CONTINUUM = yes|no (a spin has no Cauchy-continuum counterpart). $dem_only holds extra dem_run
# arguments (e.g. a longer record for the dispersion fit, which the continuum does not need).
chain() {
  local name=$1 scene=$2 continuum=$3
  shift 3
  # shellcheck disable=SC2086
  "$bin/dem_run" "$scenes/$scene.toml" -o "$out/$name.h5" --summary "$out/$name.json" -q "$@" ${dem_only:-}
  "$bin/stiffness_from_fabric" "$out/$name.h5" -o "$out/$name.stiffness.h5" --summary "$out/$name.stiffness.json" >/dev/null
  local report_args=(--stiffness "$out/$name.stiffness.h5")
  if [ "$continuum" = yes ]; then
    "$bin/continuum_wave" "$scenes/$scene.toml" --stiffness "$out/$name.stiffness.h5" -o "$out/$name.continuum.h5" \
      --summary "$out/$name.continuum.json" -q "$@"
    report_args+=(--continuum "$out/$name.continuum.h5")
  fi
  "$bin/wave_report" "$out/$name.h5" "${report_args[@]}" -o "$out/report/$name" >/dev/null
  stamp "$name"
}

"$bin/dem_run" "$scenes/seed_fig2_walls.toml" -o "$out/fig2_walls.h5" --summary "$out/fig2_walls.json" -q
"$bin/wave_report" "$out/fig2_walls.h5" -o "$out/report/fig2_walls" >/dev/null
stamp fig2_walls
"$bin/dem_run" "$scenes/seed_fig3_friction.toml" -o "$out/fig3_friction.h5" --summary "$out/fig3_friction.json" -q \
  --sweep material.mu=0,0.001,0.01,0.1,0.5
"$bin/wave_report" "$out/fig3_friction.h5" -o "$out/report/fig3_friction" >/dev/null
stamp "fig3_friction (5 runs)"
# Seed Fig. 4 (one layer shifted: a broadband pulse), recorded 1.6 ms so that the dispersion fit sees
# more than one period of the longest mode; the band-limited pulse (Hann over 13 layers, dominant
# wavelength > 10 layers, data/scenes/fig4_band_limited.toml) is the one a continuum can follow.
dem_only="--set time.duration=1.6e-3"
chain fig4_P seed_fig4_periodic yes --set 'perturbation.direction="z"'
chain fig4_S seed_fig4_periodic yes --set 'perturbation.direction="x"'
chain rotational seed_rotational no
dem_only=""
chain fig4_band_limited fig4_band_limited yes
# The same kick in a random polydisperse column: DEM long waves at the relaxed tensor's speeds, short
# waves scattered. P and S share one packing: the P run prepares it (compression and FIRE) and writes it
# to packing.reuse, the S run reads it back (the same inputs; a run that prepared and one that read start
# from the same stored numbers). Removed first, so that every main job prepares it once with this build.
packing="$out/random_column.packing.h5"
rm -f "$packing"
chain random_P random_column yes --set "packing.reuse=\"$packing\""
chain random_S random_column yes --set "packing.reuse=\"$packing\"" --set 'perturbation.direction="x"'
"$bin/wave_report" --gallery "$out/report" >/dev/null
t1=$(date +%s.%N)
/usr/bin/python3 "$here/scripts/speeds_table.py" "$out"/fig2_walls.json "$out"/fig3_friction.json \
  "$out"/fig4_P.json "$out"/fig4_S.json "$out"/fig4_band_limited.json "$out"/rotational.json \
  "$out"/random_P.json "$out"/random_S.json
printf 'whole chain in %.1f s; run files and JSON summaries in %s\n' "$(echo "$t1 - $t0" | bc)" "$out"
printf 'report: %s/report/index.html (opens offline in a browser)\n' "$out"
