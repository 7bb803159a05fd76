#!/bin/bash
# The 6-layer wet collapse of tutorials/fvpDem/damBreakCylinders (DEM on, dl = DL) from t = -1 s
# (the settling) to END, REPEAT times per configuration, the configurations alternating run by
# run so that a drift of the machine's speed hits them alike. A configuration is
# "threads:threshold:viscous": OMP_NUM_THREADS, OPENFVP_PARALLEL_THRESHOLD and the viscous
# solver ("-" for the default). Reports per configuration the wall time of each run
# (particleGen, checkCase and fvpDemFlow), its median, the solver's own wall time and its peak
# resident memory, as a Markdown table on stdout (docs/performance.md).
#
#   bench/runCoupledCase.sh                                   the default case, 5 runs (~30 min)
#   END=-0.95 REPEAT=2 CONFIGS="1:-:iccg 1:-:jacobiCG" bench/runCoupledCase.sh
#   END=-0.95 REPEAT=2 CONFIGS="1:-:- 2:256:- 2:1000:- 2:2000:- 2:4096:-" bench/runCoupledCase.sh
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bin="${OPENFVP_BIN:-$root/build/bin}"
END=${END:-1.0}
DL=${DL:-2e-3}
REPEAT=${REPEAT:-5}
CONFIGS=${CONFIGS:-"-:-:-"}
work=$(mktemp -d /tmp/openfvp-coupled-XXXXXX)
trap 'rm -rf "$work"' EXIT

template="$root/tutorials/fvpDem/damBreakCylinders/template"
for r in $(seq "$REPEAT"); do
    k=0
    for config in $CONFIGS; do
        IFS=: read -r threads threshold viscous <<<"$config"
        c="$work/case$k"
        rm -rf "$c" && mkdir -p "$c" && cp -r "$template/system" "$template/constant" "$c/"
        for kv in LAYERS=6 COLLISIONS=on DL="$DL"; do
            sed -i "s|@${kv%%=*}@|${kv#*=}|g" "$c"/system/*.yaml "$c"/constant/*.yaml
        done
        "$bin/fvpDictionary" "$c/system/controlDict.yaml" endTime --set "$END" > /dev/null
        [ "$viscous" = - ] || printf 'viscous: { type: %s }\n' "$viscous" > "$c/system/fvpSolution.yaml"
        env=()
        [ "$threads" = - ] || env+=("OMP_NUM_THREADS=$threads")
        [ "$threshold" = - ] || env+=("OPENFVP_PARALLEL_THRESHOLD=$threshold")
        start=$(date +%s.%N)
        "$bin/particleGen" -c "$c" > "$c/log.particleGen"
        "$bin/checkCase" -c "$c" > "$c/log.checkCase"
        env "${env[@]}" /usr/bin/time -f "%M" -o "$c/rss" "$bin/fvpDemFlow" -c "$c" > "$c/log.fvpDemFlow" 2>&1
        end=$(date +%s.%N)
        solver=$(sed -n 's/.* in \([0-9.]*\) s wall time.*/\1/p' "$c/log.fvpDemFlow")
        echo "$k $config $(echo "$end - $start" | bc) $solver $(cat "$c/rss")" >> "$work/runs.txt"
        k=$((k + 1))
    done
done

/usr/bin/python3 - "$work/runs.txt" "$END" "$DL" <<'PY'
import statistics, sys
runs = {}
for line in open(sys.argv[1]):
    k, config, total, solver, rss = line.split()
    runs.setdefault((int(k), config), []).append((float(total), float(solver), int(rss)))
print(f"6 layers, DEM, dl = {sys.argv[3]} m, t = -1 s to {sys.argv[2]} s\n")
print("| threads : threshold : viscous | wall of each run [s] | median [s] | solver median [s] | peak RSS [MB] |")
print("|---|---|---|---|---|")
for (k, config), r in sorted(runs.items()):
    print(f"| {config} | {', '.join(f'{x[0]:.1f}' for x in r)} | "
          f"**{statistics.median(x[0] for x in r):.1f}** | {statistics.median(x[1] for x in r):.1f} | "
          f"{max(x[2] for x in r) / 1024:.0f} |")
PY
