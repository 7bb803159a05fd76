#!/bin/bash
# Martin & Moyce (1952), n^2 = 2, at the coarsest resolution of the tutorial (a/dl = 20, the full
# 0.25 s): the surge front within 5 % RMS with the best gate shift dT in [0, 0.3] and the residual
# height at the back wall within a mean absolute difference of 0.02 (README §1.1 metrics,
# shared/validation). The finer resolutions run from tutorials/fvp/damBreak/Allrun.
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
work=$(mktemp -d /tmp/openfvp-dambreak-XXXXXX)
trap 'rm -rf "$work"' EXIT
cp -r "$root/tutorials/fvp/damBreak/." "$work/"
cd "$work"
export OPENFVP_ETC="$root/etc" # the copy is outside the source tree
rm -rf mm2-* mm1-* ko-*
sed -i "/^  vtk:/,\$d" template/system/controlDict.yaml   # no VTU output (last function object)
export OPENFVP_VALIDATION="${OPENFVP_VALIDATION:-$root/../shared/validation}"
CASES=mm2 RESOLUTIONS=20 DAMBREAK_STRICT=1 ./Allrun
