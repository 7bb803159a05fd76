#!/bin/bash
# fvpRender end to end, headless: the floating-cylinder tank (fluid, one body, walls) from
# particleGen, converted by fvpToVTK, rendered coloured by type, by body and by a scalar; then
# checkFrames.py reads the PNGs. Fails (never skips) when this machine cannot render: the
# dependencies (etc/install-dependencies) include what rendering needs.
#   testRender.sh <source root>
set -euo pipefail
root=$1
work=$(mktemp -d /tmp/openfvp-render-XXXXXX)
trap 'rm -rf "$work"' EXIT
export PATH="$root/bin:$PATH"

fvpRender --check

case=$work/tank
. "$root/tests/render/tankSeries.sh"
makeTankSeries "$case" "$root"

pvd=$case/VTK/tank.pvd
out=$work/frames
fvpRender "$pvd" -c type --size 400 300 -o "$out/type.png"
fvpRender "$pvd" -c body --fluid-opacity 0.4 --size 400 300 -o "$out/body.png"
# faceNormal:x (pointing into the fluid) is +1 on the left wall and -1 on the right one: the
# scalar path, left red, right blue.
fvpRender "$pvd" -c faceNormal:x --scalar-types wall,dummy --size 400 300 -o "$out/normal.png"

# Bad input: a field the series lacks is an error naming the fields there are, and no PNG.
if fvpRender "$pvd" -c noSuchField -o "$out/bad.png" > "$work/bad.log" 2>&1; then
    echo "testRender: fvpRender accepted a missing field"; exit 1
fi
grep -q "no point array 'noSuchField'" "$work/bad.log" ||
    { echo "testRender: unexpected message:"; cat "$work/bad.log"; exit 1; }
[ ! -e "$out/bad.png" ] || { echo "testRender: a PNG was written for bad input"; exit 1; }

/usr/bin/python3 "$root/tests/render/checkFrames.py" "$out" 400 300
