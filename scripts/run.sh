#!/usr/bin/env bash
# The README's main command: installs what is missing, builds, then runs the whole chain on the seed's
# scenes (Mouraille & Luding): dem_run -> stiffness_from_fabric -> continuum_wave -> wave_report, and
# prints the DEM speeds table and where the report is. Outputs go to out/ (or $1).
# The scenes' chains are independent, so they run side by side, as many at a time as there are cores
# (GW_JOBS overrides); each tool itself runs on one core. Stage times are each chain's own wall time.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
out=${1:-"$here/out"}
"$here/scripts/setup.sh" "$here/build" >/dev/null
mkdir -p "$out/report" "$out/logs"
bin="$here/build/apps"
scenes="$here/data/scenes"
logs="$out/logs"
jobs_max=${GW_JOBS:-$(nproc)}
t0=$(date +%s.%N)

# timed NAME CMD...: runs CMD with its output in logs/NAME.log, its wall time and exit code in logs/NAME.time.
# CMD runs in a subshell with errexit, outside any && or || list (where bash would ignore errexit), so
# that its first failing tool ends it.
timed() {
  local name=$1 t rc
  shift
  t=$(date +%s.%N)
  set +e
  (set -e; "$@") >"$logs/$name.log" 2>&1
  rc=$?
  set -e
  printf '%s %s\n' "$(echo "$(date +%s.%N) - $t" | bc)" "$rc" >"$logs/$name.time"
  return "$rc"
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
}

fig2_walls() {
  "$bin/dem_run" "$scenes/seed_fig2_walls.toml" -o "$out/fig2_walls.h5" --summary "$out/fig2_walls.json" -q
  "$bin/wave_report" "$out/fig2_walls.h5" -o "$out/report/fig2_walls" >/dev/null
}
fig3_friction() {
  "$bin/dem_run" "$scenes/seed_fig3_friction.toml" -o "$out/fig3_friction.h5" --summary "$out/fig3_friction.json" -q \
    --sweep material.mu=0,0.001,0.01,0.1,0.5
  "$bin/wave_report" "$out/fig3_friction.h5" -o "$out/report/fig3_friction" >/dev/null
}
# Seed Fig. 4 (one layer shifted: a broadband pulse), recorded 1.6 ms so that the dispersion fit sees
# more than one period of the longest mode; the band-limited pulse (Hann over 13 layers, dominant
# wavelength > 10 layers, data/scenes/fig4_band_limited.toml) is the one a continuum can follow.
fig4_P() { dem_only="--set time.duration=1.6e-3" chain fig4_P seed_fig4_periodic yes --set 'perturbation.direction="z"'; }
fig4_S() { dem_only="--set time.duration=1.6e-3" chain fig4_S seed_fig4_periodic yes --set 'perturbation.direction="x"'; }
rotational() { dem_only="--set time.duration=1.6e-3" chain rotational seed_rotational no; }
fig4_band_limited() { chain fig4_band_limited fig4_band_limited yes; }
# A 20 kHz tone burst from the bottom wall through the frictional column with the seed's dashpots
# (data/scenes/tone_burst_walls.toml): attenuation and velocities per frequency of the DEM against the
# exact layer chain and the Kelvin–Voigt continuum with the dashpots' affine viscosity (the affine tensor
# is exact for this Bravais lattice; the bulk, layers 20..160, away from the walls' contacts).
tone_burst() {
  "$bin/dem_run" "$scenes/tone_burst_walls.toml" -o "$out/tone_burst.h5" --summary "$out/tone_burst.json" -q
  "$bin/stiffness_from_fabric" "$out/tone_burst.h5" -o "$out/tone_burst.stiffness.h5" --volume layers:20..160 \
    --summary "$out/tone_burst.stiffness.json" >/dev/null
  "$bin/continuum_wave" "$scenes/tone_burst_walls.toml" --stiffness "$out/tone_burst.stiffness.h5" --tensor affine \
    --viscosity from-stiffness -o "$out/tone_burst.continuum.h5" --summary "$out/tone_burst.continuum.json" -q
  "$bin/wave_report" "$out/tone_burst.h5" --stiffness "$out/tone_burst.stiffness.h5" \
    --continuum "$out/tone_burst.continuum.h5" -o "$out/report/tone_burst" >/dev/null
}
# Sound against pressure in Hertz–Mindlin glass beads (data/scenes/hertz_fcc_pressure.toml): the periodic
# fcc column swept over four decades of pressure, P and S; the report fits the speeds' exponents (1/6).
hertz_fcc() {
  local pressures=packing.pressure=1e3,1e4,1e5,1e6
  "$bin/dem_run" "$scenes/hertz_fcc_pressure.toml" -o "$out/hertz_fcc_P.h5" --summary "$out/hertz_fcc_P.json" -q \
    --sweep "$pressures"
  "$bin/dem_run" "$scenes/hertz_fcc_pressure.toml" -o "$out/hertz_fcc_S.h5" --summary "$out/hertz_fcc_S.json" -q \
    --sweep "$pressures" --set 'perturbation.direction="x"'
  "$bin/wave_report" "$out/hertz_fcc_P.h5" -o "$out/report/hertz_fcc_P" >/dev/null
  "$bin/wave_report" "$out/hertz_fcc_S.h5" -o "$out/report/hertz_fcc_S" >/dev/null
}
# The same kick in a random polydisperse column: DEM long waves at the relaxed tensor's speeds, short
# waves scattered. P and S share one packing: the P run prepares it (compression and FIRE) and writes it
# to packing.reuse, the S run, after it, reads it back (the same inputs; a run that prepared and one that
# read start from the same stored numbers). Removed first, so that every main job prepares it once with
# this build.
packing="$out/random_column.packing.h5"
rm -f "$packing"
random_P() { chain random_P random_column yes --set "packing.reuse=\"$packing\""; }
random_S() { chain random_S random_column yes --set "packing.reuse=\"$packing\"" --set 'perturbation.direction="x"'; }
random_PS() {
  timed random_P random_P  # a failure ends the group here (errexit): random_S is not run
  timed random_S random_S
}

# The job pool: at most jobs_max groups at a time, the longest first.
groups=(random_PS fig4_band_limited fig3_friction fig4_P fig4_S tone_burst hertz_fcc rotational fig2_walls)
pids=()
for g in "${groups[@]}"; do
  while (($(jobs -rp | wc -l) >= jobs_max)); do wait -n || true; done
  if [ "$g" = random_PS ]; then random_PS & else timed "$g" "$g" & fi
  pids+=($!)
done
failed=0
for p in "${pids[@]}"; do wait "$p" || failed=1; done

echo "main job: stage times ($jobs_max chains at a time, each stage's own wall time)"
stages=(fig2_walls fig3_friction fig4_P fig4_S rotational fig4_band_limited tone_burst hertz_fcc random_P random_S)
for s in "${stages[@]}"; do
  label=$s
  [ "$s" = fig3_friction ] && label="fig3_friction (5 runs)"
  [ "$s" = hertz_fcc ] && label="hertz_fcc (P and S, 4 pressures)"
  if [ -f "$logs/$s.time" ]; then
    read -r secs rc <"$logs/$s.time"
    if [ "$rc" = 0 ]; then
      printf '  %-34s %6.1f s\n' "$label" "$secs"
    else
      printf '  %-34s failed (exit %s), its output:\n' "$label" "$rc"
      sed 's/^/    /' "$logs/$s.log"
      failed=1
    fi
  else
    printf '  %-34s not run (an earlier stage of its chain failed)\n' "$label"
  fi
done
((failed)) && { echo "main job: a stage failed (logs in $logs)" >&2; exit 1; }
"$bin/wave_report" --gallery "$out/report" >/dev/null
t1=$(date +%s.%N)
/usr/bin/python3 "$here/scripts/speeds_table.py" "$out"/fig2_walls.json "$out"/fig3_friction.json \
  "$out"/fig4_P.json "$out"/fig4_S.json "$out"/fig4_band_limited.json "$out"/rotational.json "$out"/tone_burst.json \
  "$out"/random_P.json "$out"/random_S.json "$out"/hertz_fcc_P.json "$out"/hertz_fcc_S.json
printf 'whole chain in %.1f s; run files and JSON summaries in %s\n' "$(echo "$t1 - $t0" | bc)" "$out"
printf 'report: %s/report/index.html (opens offline in a browser)\n' "$out"
