#!/bin/bash
# The paper's criterion for its DEM parameters: in the 12-layer collapse (alpha_tm = 300) the
# penetration between bodies stays below 1 % of the diameter. Runs the tutorial case with 12
# layers (settling 1 s + collapse 1.5 s, no VTU output) and checks overlapStats' largest overlap.
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
work=$(mktemp -d /tmp/openfvp-overlap-XXXXXX)
trap 'rm -rf "$work"' EXIT
cp -r "$root/tutorials/dem/cylinderCollapse/system" "$root/tutorials/dem/cylinderCollapse/constant" "$work/"
cd "$work"
sed -i "s/^      layers: .*/      layers: 12/" system/particleGenDict.yaml
sed -i "/^  vtk:/,\$d" system/controlDict.yaml   # the VTU writer is the last function object
particleGen > log.particleGen
demFlow > log.demFlow
/usr/bin/python3 - <<'PY'
import glob
f = glob.glob("postProcessing/overlap/*/overlapStats.dat")[0]
rows = [l.split() for l in open(f) if not l.startswith("#")]
worst = max(float(r[2]) for r in rows)        # column 'max' (delta/D over pairs and walls)
end = float(rows[-1][0])
print(f"largest overlap over the 12-layer collapse: {worst:.5f} D (until t = {end} s)")
assert end >= 1.5 - 1e-9, "the run did not reach t = 1.5 s"
assert worst < 0.01, f"overlap {worst} D exceeds the paper's 1 % criterion"
PY
