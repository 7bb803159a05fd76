#!/bin/bash
# Poiseuille start-up (shared/validation README §5) at L/dl = 40, to tstar = 1 (steady): the L2
# error of the row velocities against the series must stay within 2 % of u_max at every
# tstar >= 0.02 (0.02, 0.05, 0.1, 0.2, 0.5, 1). L/dl = 40 is the coarsest resolution that meets
# it with zero-velocity wall particles (L/dl = 20 reaches 2.4 % near steady state,
# docs/validation/poiseuille.md); the tutorial runs 20, 40 and 80.
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
work=$(mktemp -d /tmp/openfvp-poiseuille-XXXXXX)
trap 'rm -rf "$work"' EXIT
cp -r "$root/tutorials/fvp/poiseuille/." "$work/"
cd "$work"
export OPENFVP_ETC="$root/etc" # the copy is outside the source tree
rm -rf poiseuille-* cell-*
sed -i "/^  vtk:/,\$d" template/system/controlDict.yaml   # no VTU output (last function object)
export OPENFVP_VALIDATION="${OPENFVP_VALIDATION:-$root/../shared/validation}"
RESOLUTIONS=40 STRICT=1 ./Allrun
