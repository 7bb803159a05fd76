#!/bin/bash
# fvpRender through ParaView, headless: the floating-cylinder tank (fluid, one body, walls) from
# particleGen and fvpToVTK, drawn by bin/fvpPvRender.py's paraview.simple pipeline under
# Debian's pvbatch with the private copy of python3-paraview (etc/install-paraview-python),
# coloured by type, by body and by a scalar; checkFrames.py reads the PNGs as it does the VTK
# route's. Also: a bare pvbatch (no PYTHONPATH, as in `pvbatch render.py`) importing
# fvpRenderLib gets ParaView's VTK, not Debian's. Skips (77) only when pvbatch or the unpacked
# modules are absent; anything else that goes wrong fails.
#   testPvbatch.sh <source root>
set -euo pipefail
root=$1
export PATH="$root/bin:$PATH"

command -v pvbatch >/dev/null 2>&1 ||
    { echo "testPvbatch: SKIP: no pvbatch (Debian paraview)"; exit 77; }
site=$(/usr/bin/python3 "$root/bin/fvpParaViewPython.py" --site) ||
    { echo "testPvbatch: SKIP: python3-paraview not unpacked (etc/install-paraview-python)"
      exit 77; }

work=$(mktemp -d /tmp/openfvp-pvbatch-XXXXXX)
trap 'rm -rf "$work"' EXIT

check=$(fvpRender --pvbatch --check)
echo "$check"
case "$check" in *"ParaView 5."*"modules $site"*) ;;
    *) echo "testPvbatch: --check does not report ParaView from $site"; exit 1 ;; esac

# A bare pvbatch, as `pvbatch render.py` runs: fvpRenderLib must put ParaView's modules first.
cat > "$work/probe.py" <<PY
import sys
sys.path.insert(0, "$root/bin")
import fvpRenderLib
from vtkmodules.vtkCommonCore import vtkVersion
import vtkmodules
print("probe", vtkVersion.GetVTKVersion(), vtkmodules.__file__, fvpRenderLib.paraview_available())
PY
probe=$(env -u PYTHONPATH pvbatch "$work/probe.py" 2>&1 | grep '^probe ') ||
    { echo "testPvbatch: a bare pvbatch cannot import fvpRenderLib"; exit 1; }
echo "$probe"
case "$probe" in "probe 9.2."*" $site/vtkmodules/__init__.py True") ;;
    *) echo "testPvbatch: a bare pvbatch did not get ParaView's vtkmodules"; exit 1 ;; esac

case=$work/tank
. "$root/tests/render/tankSeries.sh"
makeTankSeries "$case" "$root"

# The three frames in one pvbatch (its start costs seconds), one scene after the other as a
# render.py with several series does; through bin/fvpPvbatch, the user's launcher.
pvd=$case/VTK/tank.pvd
out=$work/frames
cat > "$work/frames.py" <<PY
import fvpRenderLib
common = ["$pvd", "--backend", "paraview", "--size", "400", "300"]
fvpRenderLib.main(common + ["-c", "type", "-o", "$out/type.png"])
fvpRenderLib.main(common + ["-c", "body", "--fluid-opacity", "0.4", "-o", "$out/body.png"])
fvpRenderLib.main(common + ["-c", "faceNormal:x", "--scalar-types", "wall,dummy",
                            "-o", "$out/normal.png"])
PY
fvpPvbatch "$work/frames.py"

/usr/bin/python3 "$root/tests/render/checkFrames.py" "$out" 400 300
