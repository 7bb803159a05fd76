#!/bin/bash
# A neutrally buoyant cylinder (1000 kg/m^3, D = 10 dl, 69 particles) released at mid-depth in
# still water stays put: its centre moves less than one dl over 0.6 s. The water on the
# triangular lattice with pressureGradient pmin_corrected (tutorials/fvpDem/floatingCylinder,
# LATTICE=triangular): at the METHOD defaults (square lattice, pmin) the resting water's own
# circulation carries the body 4.8 mm (docs/validation/damBreakCylinders.md).
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
work=$(mktemp -d /tmp/openfvp-neutral-XXXXXX)
trap 'rm -rf "$work"' EXIT
cp -r "$root/tutorials/fvpDem/floatingCylinder/." "$work/"
cd "$work"
export OPENFVP_ETC="$root/etc" # the copy is outside the source tree
./Allclean
sed -i "/^  vtk:/,\$d" template/system/controlDict.yaml   # no VTU output (last function object)
DENSITIES=1000 END_TIME=0.6 LATTICE=triangular STRICT=1 ./Allrun
