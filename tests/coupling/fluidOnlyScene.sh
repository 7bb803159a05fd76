#!/bin/bash
# A scene without bodies under fvpDemFlow runs the fluid alone: no constant/demProperties.yaml is
# needed, the log says that no PMS and no DEM run, and the results are bitwise those of fvpFlow
# (tutorials/fvp/hydrostaticTank at dl = 3 mm, 40 steps).
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
work=$(mktemp -d /tmp/openfvp-fluidonly-XXXXXX)
trap 'rm -rf "$work"' EXIT
for solver in fvpFlow fvpDemFlow; do
    d="$work/$solver"
    mkdir -p "$d"
    cp -r "$root/tutorials/fvp/hydrostaticTank/system" "$root/tutorials/fvp/hydrostaticTank/constant" "$d/"
    sed -i "s/^solver: .*/solver: $solver/; s/^endTime: .*/endTime: 0.004/" "$d/system/controlDict.yaml"
    sed -i "s/^spacing: .*/spacing: 3.0e-3/" "$d/system/particleGenDict.yaml"
    sed -i "/^  vtk:/,\$d" "$d/system/controlDict.yaml"
    (cd "$d" && particleGen > log.particleGen && "$solver" > "log.$solver")
done
[ ! -e "$work/fvpDemFlow/constant/demProperties.yaml" ]
grep -q "the scene has no bodies, so no PMS and no DEM" "$work/fvpDemFlow/log.fvpDemFlow" || {
    echo "fvpDemFlow's log does not say that it runs the fluid alone"; exit 1; }
status=0
for f in $(cd "$work/fvpFlow" && find postProcessing -name '*.dat'); do
    if ! cmp -s "$work/fvpFlow/$f" "$work/fvpDemFlow/$f"; then
        echo "differs from fvpFlow: $f"; status=1
    fi
done
[ "$status" -eq 0 ] && echo "fvpDemFlow without bodies = fvpFlow, bitwise ($(cd "$work/fvpFlow" && find postProcessing -name '*.dat' | wc -l) series)"
exit $status
