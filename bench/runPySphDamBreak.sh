#!/bin/bash
# OpenFVP against PySPH (Debian's python3-pysph) on the Martin & Moyce (1952) dam break, n^2 = 2
# (performance issue, "peers": PySPH side by side): OpenFVP's tutorial case mm2-<RES>
# (tutorials/fvp/damBreak, a copy run by its Allrun) and bench/pysph/damBreakMartinMoyce.py
# (PySPH's WCSPH, dam_break_2d.py's default scheme) at equal resolution a/dl = RES, to END s,
# one thread each, REPEAT runs of each, alternating (the order swaps every repetition, so that
# a drift of the VM's speed hits both alike). Times: OpenFVP's own wall time from log.fvpFlow
# ("N steps in X s wall time"), PySPH's solve() time from the application (a warm-up run first
# compiles and caches PySPH's Cython kernels, in ~/.pysph; each run's setup is not timed).
# Prints a Markdown table (wall time of each run, medians, ratio of medians PySPH / OpenFVP,
# steps, particle-steps per second, accuracy of each against Martin & Moyce with the metrics of
# shared/validation/README.md §1) and writes $WORK/damBreakPySph.png (front and height of both
# against the experiment). FVP_DT="2.5e-4 ..." adds OpenFVP runs of the same tutorial with
# deltaT = maxDeltaT = each value (the tutorial's own is 1e-4 s; OpenFVP's Courant limit, 0.2,
# still applies), in the same alternation, as extra rows.
# Needs: apt-get install python3-pysph (with cython3, python3-mako).
#
#   bench/runPySphDamBreak.sh                             REPEAT=5 RES=20 END=0.25
#   REPEAT=1 END=0.05 bench/runPySphDamBreak.sh           a quick test
#   REPEAT=3 WORK=/tmp/pysph-bench bench/runPySphDamBreak.sh
#   FVP_DT=2.5e-4 bench/runPySphDamBreak.sh              also OpenFVP at deltaT = 2.5e-4 s
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bin="${OPENFVP_BIN:-$root/build/bin}"
REPEAT=${REPEAT:-5}
RES=${RES:-20}
END=${END:-0.25}
WORK=${WORK:-/tmp/pysph-bench}
FVP_DT=${FVP_DT:-}
py=/usr/bin/python3          # Debian's interpreter: numpy, scipy, matplotlib, pysph
app="$root/bench/pysph/damBreakMartinMoyce.py"

"$py" -c "import pysph" 2>/dev/null ||
    { echo "PySPH missing for $py: apt-get install -y python3-pysph cython3 python3-mako" >&2; exit 1; }
export PATH="$bin:$PATH" OMP_NUM_THREADS=1 OPENFVP_RENDER=off PYTHONDONTWRITEBYTECODE=1
export OPENFVP_VALIDATION="${OPENFVP_VALIDATION:-$root/../shared/validation}"

# The tutorial's copy runs outside the source tree: OPENFVP_ETC tells its Allrun where
# etc/RunFunctions is, which puts bin/ (fvpDatLib.py) on PATH and PYTHONPATH.
export OPENFVP_ETC="$root/etc"
if [ -e "$WORK" ] && [ ! -e "$WORK/.runPySphDamBreak" ]; then
    echo "WORK=$WORK exists and is not this script's: give another WORK" >&2; exit 1
fi
rm -rf "$WORK"
mkdir -p "$WORK/tutorials/fvp" "$WORK/runs"
touch "$WORK/.runPySphDamBreak"
tut="$WORK/tutorials/fvp/damBreak"
cp -r "$root/tutorials/fvp/damBreak" "$tut"
rm -rf "$tut"/mm2-* "$tut"/mm1-* "$tut"/ko-* "$tut"/damBreak*.png "$tut"/results.md
for dt in $FVP_DT; do  # copies with another time step: the template's deltaT and maxDeltaT
    cp -r "$tut" "$tut-dt$dt"
    sed -i -e "s|^deltaT:.*|deltaT: $dt|" -e "s|^maxDeltaT:.*|maxDeltaT: $dt|" \
        "$tut-dt$dt/template/system/controlDict.yaml"
done

runFvp() {  # runFvp r [dt]: the tutorial (or its copy with deltaT = dt)
    local t=$tut out="$WORK/runs/fvp-$1" label="OpenFVP"
    if [ -n "${2:-}" ]; then t=$tut-dt$2 out="$WORK/runs/fvp-dt$2-$1" label="OpenFVP (deltaT $2)"; fi
    rm -rf "$t/mm2-$RES"
    (cd "$t" && env -u DAMBREAK_STRICT CASES=mm2 RESOLUTIONS=$RES END_TIME=$END ./Allrun) \
        > "$out.allrun.log" 2>&1
    mkdir -p "$out"
    cp "$t/mm2-$RES/log.fvpFlow" "$out/"
    cp "$t/mm2-$RES/postProcessing/front/0/surgeFront.dat" \
       "$t/mm2-$RES/postProcessing/height/0/columnHeight.dat" "$out/"
    echo "  $label run $1: $(grep -o '[0-9]* steps in [0-9.]* s wall time' "$out/log.fvpFlow")" >&2
}

runAllFvp() {  # runAllFvp r
    runFvp "$1"
    for dt in $FVP_DT; do runFvp "$1" "$dt"; done
}

runPySph() {  # runPySph r
    local out="$WORK/runs/pysph-$1"
    "$py" "$app" --res "$RES" --tf "$END" -d "$out" --disable-output > "$WORK/runs/pysph-$1.log" 2>&1
    cp "$WORK/runs/pysph-$1.log" "$out/log"
    echo "  PySPH run $1: $(grep -o 'PYSPH [0-9]* steps in [0-9.]* s run time' "$out/log")" >&2
}

load0=$(cut -d" " -f1-3 /proc/loadavg)
echo "Warm-up: PySPH's Cython kernels compiled and cached (not timed)" >&2
"$py" "$app" --res "$RES" --tf 0.001 -d "$WORK/runs/pysph-warmup" --disable-output \
    > "$WORK/runs/pysph-warmup.log" 2>&1
fvpDirs=() pysphDirs=()
for r in $(seq "$REPEAT"); do
    if [ $((r % 2)) = 1 ]; then runAllFvp "$r"; runPySph "$r"; else runPySph "$r"; runAllFvp "$r"; fi
    fvpDirs+=("$WORK/runs/fvp-$r")
    pysphDirs+=("$WORK/runs/pysph-$r")
done
alt=()
for dt in $FVP_DT; do
    alt+=(--fvp-dt "$dt")
    for r in $(seq "$REPEAT"); do alt+=("$WORK/runs/fvp-dt$dt-$r"); done
done

echo "OpenFVP $(git -C "$root" rev-parse --short HEAD)$(git -C "$root" diff --quiet HEAD -- libcore libfvp applications 2>/dev/null || echo ' (with local changes)'),"\
     "PySPH $(dpkg-query -W -f='${Version}' python3-pysph 2>/dev/null || "$py" -c 'import pysph; print(pysph.__version__)'),"\
     "$(nproc --all) cores, $(date -u "+%Y-%m-%d %H:%M UTC"), load average at start $load0, at end $(cut -d" " -f1-3 /proc/loadavg)"
echo
"$py" "$root/bench/pysph/compareDamBreak.py" --res "$RES" --end "$END" --png "$WORK/damBreakPySph.png" \
    --fvp "${fvpDirs[@]}" --pysph "${pysphDirs[@]}" ${alt[@]+"${alt[@]}"}
