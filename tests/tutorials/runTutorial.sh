#!/bin/bash
# Run a tutorial shortened in a scratch copy: runTutorial.sh <tutorialDir> <check...>
# Environment variables given after the directory (VAR=value) are passed to its Allrun.
# Each check is a file that must exist afterwards (relative to the copy).
#
# The copy always starts clean: its Allclean (or, without one, cleanCase of etc/CleanFunctions)
# removes results copied from a run in the source tree, so startFrom: latestTime never restarts.
# A case without Allrun (a plain case directory such as tutorials/fvp/hydrostaticTank) is run as
# particleGen + the controlDict's solver, with END_TIME=<t> replacing its endTime.
set -euo pipefail
src=$1; shift
root="$(cd "$(dirname "$0")/../.." && pwd)"
work=$(mktemp -d /tmp/openfvp-tutorial-XXXXXX)
trap 'rm -rf "$work"' EXIT
# The copy keeps its place relative to etc/ and bin/ through symbolic links.
mkdir -p "$work/tutorials/x"
ln -s "$root/etc" "$work/etc"; ln -s "$root/bin" "$work/bin"; ln -s "$root/build" "$work/build"
cp -r "$src" "$work/tutorials/x/case"
envs=(); checks=()
for a in "$@"; do
    if [[ "$a" == *=* ]]; then envs+=("$a"); else checks+=("$a"); fi
done
cd "$work/tutorials/x/case"
if [ -x ./Allclean ]; then
    ./Allclean >/dev/null 2>&1 || true
else
    (. "$work/etc/CleanFunctions" && cleanCase) >/dev/null 2>&1 || true
fi
start=$SECONDS
if [ -x ./Allrun ]; then
    env OPENFVP_VALIDATION="$root/../shared/validation" "${envs[@]}" ./Allrun
else
    env OPENFVP_VALIDATION="$root/../shared/validation" "${envs[@]}" bash -c '
        set -euo pipefail
        . "$1/etc/RunFunctions"
        if [ -n "${END_TIME:-}" ]; then
            sed -i "s/^endTime: .*/endTime: $END_TIME/" system/controlDict.yaml
        fi
        runApplication particleGen
        runApplication "$(getApplication)"' runTutorial "$work"
fi
for c in "${checks[@]}"; do
    [ -e "$c" ] || { echo "runTutorial: missing $c after Allrun"; exit 1; }
done
echo "runTutorial: OK ($src, $((SECONDS - start)) s)"
