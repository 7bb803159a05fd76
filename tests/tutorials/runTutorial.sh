#!/bin/bash
# Run a tutorial shortened in a scratch copy: runTutorial.sh <tutorialDir> <check...>
# Environment variables given after the directory (VAR=value) are passed to its Allrun.
# Each check is a file that must exist afterwards (relative to the copy).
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
./Allclean >/dev/null 2>&1 || true
env OPENFVP_VALIDATION="$root/../shared/validation" "${envs[@]}" ./Allrun
for c in "${checks[@]}"; do
    [ -e "$c" ] || { echo "runTutorial: missing $c after Allrun"; exit 1; }
done
echo "runTutorial: OK ($src)"
