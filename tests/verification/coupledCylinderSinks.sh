#!/bin/bash
# A heavy cylinder (2700 kg/m^3, D = 10 dl, 69 particles) released in still water sinks, comes
# to rest on the floor (speed below 1 % of sqrt(2 g D) over the last tenth of the run) and does
# not penetrate it (lowest point above -1 % D): tutorials/fvpDem/floatingCylinder, 0.5 s.
# The floating (500) and neutral (1000) cases are in that tutorial's Allrun and in
# docs/validation/damBreakCylinders.md (they do not pass yet).
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
work=$(mktemp -d /tmp/openfvp-cylinder-XXXXXX)
trap 'rm -rf "$work"' EXIT
cp -r "$root/tutorials/fvpDem/floatingCylinder/." "$work/"
cd "$work"
export OPENFVP_ETC="$root/etc" # the copy is outside the source tree
./Allclean
sed -i "/^  vtk:/,\$d" template/system/controlDict.yaml   # no VTU output (last function object)
DENSITIES=2700 END_TIME=0.5 STRICT=1 ./Allrun
