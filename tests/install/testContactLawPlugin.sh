#!/bin/bash
# "Write your own contact law": install OpenFVP into a temporary prefix, build the tutorial's
# waltonBraun plugin against it with find_package(OpenFVP), run the tutorial's binary
# collision with the installed demFlow, and check that the log names the plugin's model and
# that the measured restitution and contact time match the law (the tutorial's
# checkCollision.py fails beyond 2 %).
set -euo pipefail
build_dir=$1
source_dir=$2
work=$(mktemp -d /tmp/openfvp-contactlaw-XXXXXX)
trap 'rm -rf "$work"' EXIT

cmake --install "$build_dir" --prefix "$work/prefix" > "$work/install.log"
# The copy keeps its place relative to etc/ and bin/ (RunFunctions, fvpDatLib.py).
mkdir -p "$work/tree/tutorials/plugins"
ln -s "$source_dir/etc" "$work/tree/etc"
ln -s "$source_dir/bin" "$work/tree/bin"
cp -r "$source_dir/tutorials/plugins/waltonBraunContact" "$work/tree/tutorials/plugins/case"
cd "$work/tree/tutorials/plugins/case"
./Allclean > /dev/null
# Only the installed OpenFVP: no build tree on PATH.
PATH=/usr/bin:/bin OPENFVP_PREFIX="$work/prefix" OMP_NUM_THREADS=1 ./Allrun

plugin="$PWD/plugin/build/libwaltonBraun.so"
grep "waltonBraun (plugin)" log.demFlow
"$work/prefix/bin/fvpInfo" --lib "$plugin" demNormalContact waltonBraun | tee fvpInfo.txt
grep -q "restitution" fvpInfo.txt
grep -q "^PASS" results.md
echo "contact-law plugin test: OK"
