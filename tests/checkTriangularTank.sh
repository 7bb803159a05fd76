#!/bin/bash
# docs/validation/hydrostatic.md: particleGen's `lattice: triangular` builds the tank that
# tutorials/fvp/hydrostaticTank/triangularTank.py built by hand (dl = 2 mm): the same positions,
# types and groups node by node; only the face normals of the floor nodes next to the corners
# differ (diagonal from particleGen, vertical from the script: 3 nodes).
#   checkTriangularTank.sh <source dir> <bin dir>
set -euo pipefail
src=$1 bin=$2
work=$(mktemp -d /tmp/openfvp-tritank-XXXXXX)
trap 'rm -rf "$work"' EXIT
for c in script gen; do
    cp -r "$src/tutorials/fvp/hydrostaticTank" "$work/$c"
    "$bin/fvpDictionary" "$work/$c/system/particleGenDict.yaml" spacing --set 2.0e-3 > /dev/null
done
"$bin/fvpDictionary" "$work/gen/system/particleGenDict.yaml" lattice --add triangular > /dev/null
(cd "$work/script" && "$bin/particleGen" > log.particleGen &&
    OPENFVP_ROOT="$src" /usr/bin/python3 triangularTank.py 0/state.fvp 0/state.fvp > /dev/null)
(cd "$work/gen" && "$bin/particleGen" > log.particleGen)
/usr/bin/python3 - "$src/tutorials/fvp/hydrostaticTank" "$work/script/0/state.fvp" \
    "$work/gen/0/state.fvp" <<'PY'
import sys
import numpy as np
sys.path.insert(0, sys.argv[1])
from relaxInitialState import entry, read  # noqa: E402


def load(path):
    e = read(path)
    get = lambda k, t: np.frombuffer(entry(e, k)[3], t)
    return (get("particles/position", "<f8").reshape(-1, 2), get("particles/type", "<i4"),
            get("particles/group", "<i4"), get("particles/faceNormal", "<f8").reshape(-1, 2),
            entry(e, "particles.lattice")[3].decode())


a, b = load(sys.argv[2]), load(sys.argv[3])
key = lambda pos: {tuple(np.round(p, 12)): i for i, p in enumerate(pos)}
ka, kb = key(a[0]), key(b[0])
fail = []
if set(ka) != set(kb):
    fail.append(f"positions differ: {len(set(ka) - set(kb))} only in the script's, "
                f"{len(set(kb) - set(ka))} only in particleGen's")
common = [(ka[k], kb[k]) for k in set(ka) & set(kb)]
types = sum(a[1][i] != b[1][j] for i, j in common)
groups = sum(a[2][i] != b[2][j] for i, j in common)
normals = sum(np.abs(a[3][i] - b[3][j]).max() > 1e-12 for i, j in common)
if types or groups:
    fail.append(f"{types} types and {groups} groups differ")
if normals != 3:
    fail.append(f"{normals} face normals differ, expected the 3 corner floor nodes")
if (a[4], b[4]) != ("triangular", "triangular"):
    fail.append(f"particles.lattice: script {a[4]!r}, particleGen {b[4]!r}")
print(f"{len(ka)} and {len(kb)} particles; {types} types, {groups} groups, {normals} normals differ")
if fail:
    print("FAIL: " + "; ".join(fail))
    sys.exit(1)
print("ok: particleGen's triangular tank is triangularTank.py's")
PY
