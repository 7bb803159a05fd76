#!/bin/bash
# The speed-accuracy trade (issue 8 item 4): runs the Martin & Moyce dam break (n^2 = 2, the
# tutorial tutorials/fvp/damBreak) and the 6-layer water dam break with cylinders (DEM on,
# tutorials/fvpDem/damBreakCylinders) over the settings that cost time, and writes the table,
# the Pareto plots and the recommended settings into docs/speed-accuracy.md (the part between
# its "generated" markers; the text around it is kept).
#
#   dam break   a/dl (resolution), pressure tolerance, PISO correctors, maximum time step
#   cylinders   dl, pressure tolerance, PISO correctors, maximum time step, alpha_tm (DEM
#               steps per contact period, at dt_DEM = 1e-6 s) and the DEM sub-steps per fluid
#               step at a fixed contact stiffness (dt_DEM * alpha_tm fixed)
#
# Each run is the tutorial's own Allrun on a copy of the tutorial whose template carries the
# run's setting; everything else stays at the validated defaults. Runs are single-threaded
# (OMP_NUM_THREADS=1), JOBS at a time (default 2, one per core), the longest first; a run whose
# solver log says it ended is not run again, so an interrupted study resumes where it stopped.
# The time of a run is the solver's CPU time (user + sys, /usr/bin/time; one thread, so it is
# the wall time of a run alone on a core) beside its own wall time (its log's last line).
#
#   bench/runSpeedAccuracy.sh                        everything (about an hour on the 2-core machine)
#   STUDIES=damBreak bench/runSpeedAccuracy.sh       one study
#   RUNS="db-res20 db-tol1e-6" bench/runSpeedAccuracy.sh   chosen runs (ids: bench/speedAccuracy.py --list)
#   WORK=/tmp/sa OUT=/tmp/sa/report bench/runSpeedAccuracy.sh   elsewhere; OUT=docs by default
#   REPORT_ONLY=1 bench/runSpeedAccuracy.sh          redo the report from the runs in WORK
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bin="${OPENFVP_BIN:-$root/build/bin}"
WORK=${WORK:-/tmp/openfvp-speed-accuracy}
OUT=${OUT:-$root/docs}
JOBS=${JOBS:-2}
STUDIES=${STUDIES:-"damBreak cylinders"}
export OPENFVP_VALIDATION=${OPENFVP_VALIDATION:-$root/../shared/validation}
py=/usr/bin/python3
plan="$root/bench/speedAccuracy.py"

if [ ! -x /usr/bin/time ]; then
    echo "runSpeedAccuracy.sh: /usr/bin/time is missing: apt-get install time" >&2
    exit 2
fi
for tool in particleGen checkCase fvpFlow fvpDemFlow fvpDictionary; do
    if [ ! -x "$bin/$tool" ]; then
        echo "runSpeedAccuracy.sh: $bin/$tool is missing: build first (./Allrun or cmake --build build)," \
            "or set OPENFVP_BIN to the directory of the binaries" >&2
        exit 2
    fi
done

# The copies live in WORK/tutorials/<group>/<run>, outside the source tree: OPENFVP_ETC tells
# their Allrun where etc/RunFunctions is, which puts bin/ (fvpPlot, fvpDatLib.py) on PATH and
# PYTHONPATH (as for any tutorial copied out, docs/tutorials.md).
mkdir -p "$WORK/tutorials/fvp" "$WORK/tutorials/fvpDem"
export PATH="$bin:$PATH" OPENFVP_ETC="$root/etc"

# One run: "<id> <study> <key=value>...", as bench/speedAccuracy.py --list prints them.
runOne() {
    local id=$1 study=$2
    shift 2
    local tutorial group
    case "$study" in
        damBreak) group=fvp tutorial=damBreak ;;
        cylinders) group=fvpDem tutorial=damBreakCylinders ;;
        *) echo "runSpeedAccuracy.sh: unknown study '$study'" >&2; return 2 ;;
    esac
    local d="$WORK/tutorials/$group/$id"
    local res=20 dl=2e-3 tol="" corr="" dt="" alpha="" dtdem="" seed=""
    local kv
    for kv in "$@"; do
        case "$kv" in
            res=*) res=${kv#res=} ;;
            dl=*) dl=${kv#dl=} ;;
            tol=*) tol=${kv#tol=} ;;
            corr=*) corr=${kv#corr=} ;;
            dt=*) dt=${kv#dt=} ;;
            alpha=*) alpha=${kv#alpha=} ;;
            dtdem=*) dtdem=${kv#dtdem=} ;;
            seed=*) seed=${kv#seed=} ;;
            *) echo "runSpeedAccuracy.sh: run $id: unknown setting '$kv'" >&2; return 2 ;;
        esac
    done
    local log
    log=$(ls "$d"/*/log.fvp*Flow 2>/dev/null | head -n 1 || true)
    if [ -n "$log" ] && grep -q "s wall time" "$log"; then
        echo "$id: done before ($log)"
        return 0
    fi
    # A run that did not end starts again from nothing (its time directories would resume it,
    # but its wall time would then be that of a part).
    rm -rf "$d"
    mkdir -p "$d"
    cp -r "$root/tutorials/$group/$tutorial/." "$d/"
    (cd "$d" && ./Allclean > /dev/null 2>&1 || true)
    local t="$d/template"
    if [ -n "$corr" ]; then echo "nCorrectors: $corr" >> "$t/system/fvpSchemes.yaml"; fi
    if [ -n "$tol" ]; then
        echo "pressure: { type: iccg, iccg: { tolerance: $tol } }" >> "$t/system/fvpSolution.yaml"
    fi
    if [ -n "$dt" ]; then
        sed -i "s/^deltaT: .*/deltaT: $dt/; s/^maxDeltaT: .*/maxDeltaT: $dt/" "$t/system/controlDict.yaml"
    fi
    if [ -n "$alpha" ]; then
        sed -i "s/stepsPerPeriod: [0-9.e+-]*/stepsPerPeriod: $alpha/" "$t/constant/demProperties.yaml"
    fi
    if [ -n "$dtdem" ]; then
        sed -i "s/^deltaT: .*/deltaT: $dtdem/" "$t/constant/demProperties.yaml"
    fi
    if [ -n "$seed" ]; then
        # The ensemble mode's perturbation (1e-8 m on the body centres): the chaos's noise floor.
        sed -i "s/^perturbation: .*/perturbation: { amplitude: 1e-8, seed: $seed }/" \
            "$t/system/particleGenDict.yaml"
    fi
    # The solvers through /usr/bin/time: their CPU time (user + sys) in <case>/time.solver,
    # which other work on the machine changes far less than the wall time.
    mkdir -p "$d/.timed"
    local app
    for app in fvpFlow fvpDemFlow; do
        printf '#!/bin/bash\nexec /usr/bin/time -f "%%e %%U %%S" -o "$PWD/time.solver" "%s" "$@"\n' \
            "$bin/$app" > "$d/.timed/$app"
        chmod +x "$d/.timed/$app"
    done
    local start rc=0
    start=$(date +%s)
    case "$study" in
        damBreak)
            (cd "$d" && PATH="$d/.timed:$PATH" OPENFVP_RENDER=off OMP_NUM_THREADS=1 CASES=mm2 RESOLUTIONS="$res" ./Allrun) \
                > "$d/log.Allrun" 2>&1 || rc=$?
            ;;
        cylinders)
            # The penetration between bodies (paper: below 1 % of D with alpha_tm = 300).
            printf '  overlap:\n    type: overlapStats\n' >> "$t/system/controlDict.yaml"
            (cd "$d" && PATH="$d/.timed:$PATH" OPENFVP_RENDER=off OMP_NUM_THREADS=1 LAYERS=6 DEM=on SPACING="$dl" \
                END_TIME="${CYLINDER_END:-0.5}" ./Allrun) > "$d/log.Allrun" 2>&1 || rc=$?
            ;;
    esac
    echo "$id: exit $rc after $(($(date +%s) - start)) s ($d/log.Allrun)"
    return "$rc"
}
export -f runOne
export WORK root bin

failed=0
if [ -z "${REPORT_ONLY:-}" ]; then
    # Longest first, JOBS at a time: the two cores stay busy until the end. A failed run does
    # not stop the others; the report leaves it out and the script exits 1.
    "$py" "$plan" --list --studies "$STUDIES" ${RUNS:+--runs "$RUNS"} |
        xargs -P "$JOBS" -L 1 bash -c 'runOne "$@"' runOne || failed=1
fi
"$py" "$plan" --report --work "$WORK" --out "$OUT" --studies "$STUDIES"
if [ "$failed" = 1 ]; then
    echo "runSpeedAccuracy.sh: some runs failed (the lines 'exit N' above; their log.Allrun)" >&2
    exit 1
fi
