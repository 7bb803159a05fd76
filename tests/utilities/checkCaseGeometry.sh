#!/bin/bash
# checkCase on tutorial cases after particleGen, in scratch copies: the unchanged cases pass;
# a wall moved into the cylinder stack, a DEM step longer than the run's step and a fluid domain
# that cuts the tank are found, all of them in one run, with their locations; checkCase writes
# nothing into the case.
#   checkCaseGeometry.sh <source root> <bin dir>
set -euo pipefail
root=$1; bin=$(cd "$2" && pwd)
export PATH="$bin:$PATH" OMP_NUM_THREADS=1
work=$(mktemp -d /tmp/openfvp-checkCase-XXXXXX)
trap 'rm -rf "$work"' EXIT
fail() { echo "checkCaseGeometry: FAIL: $*"; exit 1; }
tree() { (cd "$1" && find . -type f -exec md5sum {} + | sort -k2); }

# expect <case> <exit> <regex>...: checkCase exits with <exit>, every regex matches its output,
# and the case is unchanged.
expect() {
    local dir=$1 code=$2; shift 2
    local before; before=$(tree "$dir")
    set +e
    checkCase --case "$dir" >"$work/out" 2>&1
    local rc=$?
    set -e
    cat "$work/out"
    [ "$rc" -eq "$code" ] || fail "checkCase --case $dir exited with $rc, expected $code"
    for re in "$@"; do
        grep -Eq -- "$re" "$work/out" || fail "no output line matches: $re"
    done
    [ "$before" = "$(tree "$dir")" ] || fail "checkCase changed the case $dir"
}

for t in dem/cylinderCollapse fvp/hydrostaticTank fvp/damBreakPlate; do
    d=$work/${t#*/}
    mkdir -p "$d"
    cp -r "$root/tutorials/$t/system" "$root/tutorials/$t/constant" "$d/"
    (cd "$d" && particleGen >log.particleGen)
    rm "$d/log.particleGen"
    expect "$d" 0 '^checkCase: no problems found$'
done

# Three problems at once in the DEM case.
d=$work/cylinderCollapse
fvpDictionary "$d/constant/demProperties.yaml" walls/left/start --set '[0.003, 0]'
fvpDictionary "$d/constant/demProperties.yaml" walls/left/end --set '[0.003, 0.26]'
fvpDictionary "$d/system/controlDict.yaml" maxDeltaT --set 5e-7
fvpDictionary "$d/system/controlDict.yaml" deltaT --set 5e-7
fvpDictionary "$d/system/controlDict.yaml" endTme --add 1   # a typo beside the real endTime
expect "$d" 2 \
    "^checkCase: Input error: unknown entry 'endTme' in system/controlDict\.yaml\. Did you mean 'endTime'\?$" \
    "^checkCase: Input error: body 0 \(bodyId 0, diameter 0\.01 m\) at \(0\.005, 0\.005\) m crosses the wall 'left' from \(0\.003, 0\) to \(0\.003, 0\.26\) m at t = -1 s by 0\.003 m$" \
    "where: constant/demProperties\.yaml \(key 'walls\.left'\)$" \
    "^checkCase: Input error: the DEM step deltaT 1e-06 s is longer than the run's step 5e-07 s \(maxDeltaT of system/controlDict\.yaml\)" \
    "^checkCase: Input error: body 22 \(bodyId 22, diameter 0\.01 m\) at \(0\.005, 0\.039641\) m crosses the wall 'left'" \
    '^checkCase: 5 problems found in '

# A fluid domain that leaves out the right part of the tank.
d=$work/hydrostaticTank
fvpDictionary "$d/constant/fvpProperties.yaml" domain --add '{ min: [-0.01, -0.01], max: [0.03, 0.2] }'
expect "$d" 2 \
    "^checkCase: Input error: fluid particle [0-9]+ at \([0-9.e-]+, [0-9.e-]+\) m lies outside the domain \(-0\.01, -0\.01\) to \(0\.03, 0\.2\) m$" \
    "where: constant/fvpProperties\.yaml:[0-9]+:1 \(key 'domain'\)$" \
    "^checkCase: \.\.\. and [0-9]+ more particles outside the domain$"
echo "checkCaseGeometry: OK"
