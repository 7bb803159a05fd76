#!/bin/bash
# Fluid that leaves the domain is removed (leavingDomain.fluid: remove, the default) and the run
# goes on: fallingBlock with maxFraction 1 runs to 0.07 s while its two bottom rows fall out.
# Checks: exit 0, the step lines count the removed particles, the end-of-run summary gives the
# total, and a run stopped at 0.065 s and restarted from it ends bitwise with the straight run
# (the total survives the restart through the state).
#
#   fluidRemoved.sh <binDir> <casesDir>
set -euo pipefail
binDir=$(cd "$1" && pwd) casesDir=$(cd "$2" && pwd)
export PATH="$binDir:$PATH" OMP_NUM_THREADS=1 CI=1
work=$(mktemp -d /tmp/openfvp-fluidRemoved-XXXXXX)
trap 'rm -rf "$work"' EXIT
fail() { echo "fluidRemoved: FAIL: $*"; exit 1; }

setup() { # setup <dir> <endTime>
    mkdir -p "$1"
    cp -r "$casesDir/fallingBlock/system" "$casesDir/fallingBlock/constant" "$1/"
    echo 'leavingDomain: { maxFraction: 1 }' >>"$1/constant/fvpProperties.yaml"
    # Written every 5 ms, so that both runs write at 0.065 s (the restart's start).
    sed -i -e "s|^endTime:.*|endTime: $2|" -e "s|^writeInterval:.*|writeInterval: 0.005|" \
        "$1/system/controlDict.yaml"
    (cd "$1" && particleGen >log.particleGen 2>&1) || { cat "$1/log.particleGen"; exit 1; }
}
solve() { # solve <dir> <log>
    (cd "$1" && fvpFlow >"$2" 2>&1) || { tail -20 "$1/$2"; fail "fvpFlow in $1 exited with $?"; }
}

setup "$work/straight" 0.07
solve "$work/straight" log
grep -Eq 'left the domain [1-9][0-9]* \(total [0-9]+, last at \(' "$work/straight/log" ||
    fail "no step line reports fluid leaving the domain"
summary=$(grep -E '^Fluid that left the domain: [0-9]+ particles' "$work/straight/log") ||
    fail "no end-of-run summary line"
total=$(echo "$summary" | sed -E 's/^Fluid that left the domain: ([0-9]+) .*/\1/')
last=$(grep -Eo 'total [0-9]+' "$work/straight/log" | tail -1 | cut -d' ' -f2)
[ "$total" = "$last" ] || fail "summary total $total differs from the last step line's $last"
[ "$total" -gt 0 ] || fail "no particle removed"

setup "$work/restarted" 0.065
solve "$work/restarted" log.first
sed -i "s|^endTime:.*|endTime: 0.07|" "$work/restarted/system/controlDict.yaml"
solve "$work/restarted" log.second
grep -q "^$summary\$" "$work/restarted/log.second" ||
    fail "the restarted run's summary differs: $(grep '^Fluid that left' "$work/restarted/log.second")"
grep -q 'left the domain 0 (total [1-9]' "$work/restarted/log.second" ||
    fail "the restarted run did not start with the total of the first"
cmp -s "$work/straight/0.07/state.fvp" "$work/restarted/0.07/state.fvp" ||
    fail "the restarted run's 0.07/state.fvp differs from the straight run's"
echo "fluidRemoved: OK ($summary; restart bitwise)"
