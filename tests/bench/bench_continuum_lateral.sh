#!/usr/bin/env bash
# continuum_wave on data/scenes/random_column.toml: the laterally uniform column (the default) against
# the 3-D column with one element across (continuum.lateral = "resolved", 25 nodes per cross-section at
# p = 4), alternated in one run so both see the same machine load. Prints a markdown table of the medians
# (process wall time, the solver's wall_seconds from the summary) and each setting's continuum P speeds
# (wave_report) against the relaxed Christoffel speed. docs/benchmarks.md, "Continuum: lateral resolution".
#   bench_continuum_lateral.sh APPS_DIR SOURCE_DIR [REPEATS=5] [WORK_DIR=bench_continuum_lateral]
set -euo pipefail
apps=$1 src=$2 repeats=${3:-5} work=${4:-bench_continuum_lateral}
scene="$src/data/scenes/random_column.toml"
mkdir -p "$work"
: >"$work/times.txt"
"$apps/dem_run" "$scene" -o "$work/rc.h5" -q
"$apps/stiffness_from_fabric" "$work/rc.h5" -o "$work/rc.stiffness.h5" >/dev/null
for ((r = 0; r < repeats; ++r)); do
  for mode in uniform resolved; do
    t0=$(date +%s.%N)
    "$apps/continuum_wave" "$scene" --stiffness "$work/rc.stiffness.h5" -o "$work/$mode.h5" \
      --summary "$work/$mode.$r.json" -q --set "continuum.lateral=\"$mode\""
    t1=$(date +%s.%N)
    echo "$mode $r $t0 $t1" >>"$work/times.txt"
  done
done
for mode in uniform resolved; do
  "$apps/wave_report" "$work/rc.h5" --stiffness "$work/rc.stiffness.h5" --continuum "$work/$mode.h5" \
    -o "$work/report_$mode" --no-figures >/dev/null
done
# Debian's interpreter (design.md §7): the first python3 on PATH may lack what this needs.
/usr/bin/python3 - "$work" "$repeats" <<'EOF'
import json, statistics, sys
work, repeats = sys.argv[1], int(sys.argv[2])
wall = {"uniform": [], "resolved": []}
for line in open(f"{work}/times.txt"):
    mode, _, t0, t1 = line.split()
    wall[mode].append(float(t1) - float(t0))
print("| continuum.lateral | n_dofs | steps (each sampled) | dt [s] | wall s (median) | solver s (median) | P peak [m/s] | P cross-corr. [m/s] |")
print("|---|---|---|---|---|---|---|---|")
for mode in ("uniform", "resolved"):
    runs = [json.load(open(f"{work}/{mode}.{r}.json")) for r in range(repeats)]
    report = json.load(open(f"{work}/report_{mode}/report.json"))
    ref = next(s["speed"] for s in report["speeds"] if s["source"] == "Christoffel (relaxed)" and s["wave"] == "P")
    cont = {s["method"]: s["speed"] for s in report["speeds"] if s["source"] == "continuum"}
    row = [mode, runs[0]["n_dofs"], runs[0]["n_probe_samples"], f"{runs[0]['dt']:.4e}",
           f"{statistics.median(wall[mode]):.2f}", f"{statistics.median(r['wall_seconds'] for r in runs):.2f}"]
    row += [f"{cont[m]:.4f} ({cont[m] / ref - 1:+.1e})" for m in ("peak", "cross_correlation")]
    print("| " + " | ".join(str(x) for x in row) + " |")
print(f"relaxed Christoffel P: {ref:.4f} m/s; {repeats} runs each, alternated")
EOF
