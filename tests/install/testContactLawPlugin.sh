#!/bin/bash
# "Write your own contact law": install OpenFVP into a temporary prefix, build the tutorial's
# waltonBraun plugin against it with find_package(OpenFVP), run the tutorial's binary
# collision with the installed demFlow, and check that the log names the plugin's model and
# that the measured restitution and contact time match the law (the tutorial's
# checkCollision.py fails beyond 2 %). Then the same collision again from its initial state on 2
# threads with every parallel loop threaded (OMP_NUM_THREADS=2 OPENFVP_PARALLEL_THRESHOLD=1, as
# tests/tutorials/runTutorial.sh --threads does for the other tutorials): its final state must
# equal the one-thread run's bit for bit.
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

# -- 1 against 2 threads ----------------------------------------------------------------------
. "$source_dir/tests/support/timeDirs.sh" # timeDirs CASE
first=$(timeDirs . | head -1) final=$(timeDirs . | tail -1)
[ -n "$first" ] && [ "$first" != "$final" ] || { echo "contact-law plugin test: the run wrote no results"; exit 1; }
# The run's inputs only (the plugin through a link: libs: is relative to the case).
threads="$work/tree/tutorials/plugins/threads"
mkdir "$threads"
cp -r system constant "$first" "$threads/"
ln -s "$PWD/plugin" "$threads/plugin"
# Passive waiting: spinning threads cost much more than the tiny loops on a busy machine.
(cd "$threads" && PATH=/usr/bin:/bin OMP_NUM_THREADS=2 OMP_WAIT_POLICY=passive \
    OPENFVP_PARALLEL_THRESHOLD=1 "$work/prefix/bin/demFlow" > log.demFlow 2>&1) ||
    { tail -20 "$threads/log.demFlow"; echo "contact-law plugin test: the 2-thread run failed"; exit 1; }
grep -q "waltonBraun (plugin)" "$threads/log.demFlow"
[ "$(timeDirs "$threads" | tail -1)" = "$final" ] ||
    { echo "contact-law plugin test: the 2-thread run ended at $(timeDirs "$threads" | tail -1), the 1-thread run at $final"; exit 1; }
if ! cmp -- "$threads/$final/state.fvp" "$final/state.fvp"; then
    echo "contact-law plugin test: FAIL: the final state $final/state.fvp of the 2-thread run differs from the 1-thread run's"
    exit 1
fi
echo "contact-law plugin test: final state $final bitwise equal on 1 and 2 threads" \
     "($(sed -n 's/^index: *//p' "$final/time.yaml") steps, every parallel loop threaded)"
echo "contact-law plugin test: OK"
