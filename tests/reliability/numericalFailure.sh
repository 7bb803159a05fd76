#!/bin/bash
# A numerical failure stops a real solver run with an error that names the particle, body or
# solver, the step and the time, after writing the last good state to crash/<time>/; nothing
# written earlier is changed.
#
#   numericalFailure.sh <binDir> <casesDir> <scenario>
#
# Scenarios (cases in <casesDir>):
#   ppe                fvpFlow, smallTank run to 0.004 s, then continued with a pressure solver
#                      limited to 1 iteration: the PPE does not converge in the next step
#   fluidLeavesDomain  fvpFlow, fallingBlock with leavingDomain: { fluid: stop }: water in free
#                      fall leaves the domain
#   fluidLost          fvpFlow, fallingBlock (fluid leaving is removed, the default): its whole
#                      bottom row leaves at once, more than leavingDomain.maxFraction (1 %)
#   bodyLeavesDomain   demFlow, fallingDisc: a disc in free fall leaves the DEM domain
#   coupledPpe         fvpDemFlow, sinkingCylinder run to 0.008 s, then the 1-iteration PPE
# The failing run must exit with 3 and print the message, where: (entity, step, time) and note:
# (the crash directory) lines; crash/<t>/ must hold a state at the last good time (the step
# before the failing one) and error.txt; no time directory may be later than that time, and a
# run continued from an earlier good run must leave that run's files unchanged. Then the failing
# run is repeated (it restarts from the latest time and fails again): every file of every time
# directory and of the first crash directory must be unchanged (md5), no time directory added,
# and the second last good state, in crash/<t>-2/, equal to the first.
set -euo pipefail
binDir=$(cd "$1" && pwd) casesDir=$(cd "$2" && pwd) scenario=$3
export PATH="$binDir:$PATH" OMP_NUM_THREADS=1 CI=1
work=$(mktemp -d /tmp/openfvp-numericalFailure-XXXXXX)
trap 'rm -rf "$work"' EXIT
fail() { echo "numericalFailure $scenario: FAIL: $*"; echo "-- output:"; cat "$work/out" 2>/dev/null; exit 1; }

setup() { # setup <case>: copy, particleGen
    cp -r "$casesDir/$1/system" "$casesDir/$1/constant" "$work/"
    (cd "$work" && particleGen >log.particleGen 2>&1) || { cat "$work/log.particleGen"; exit 1; }
}
run() { # the exit code in $code, stdout + stderr in $work/out
    code=0
    (cd "$work" && "$solver" >out 2>&1) || code=$?
}
tree() { # md5 of every file of every time directory and of crash/
    (cd "$work" && for d in */ crash/*/; do
        n=${d%/}
        if [[ ${n#crash/} =~ ^-?[0-9.]+(e[-+]?[0-9]+)?(-[0-9]+)?$ ]]; then
            find "$n" -type f -exec md5sum {} +
        fi
    done | sort -k2)
}
expectLine() { grep -Eq -- "$1" "$work/out" || fail "no output line matches: $1"; }
onePressureIteration() {
    printf '# 1 iteration cannot reach 1e-12\npressure: { type: iccg, iccg: { tolerance: 1.0e-12, maxIterations: 1 } }\nviscous:  { type: iccg }\n' \
        >"$work/system/fvpSolution.yaml"
}
goodRunThen() { # run to the case's endTime, then set a later endTime
    run; [ "$code" -eq 0 ] || fail "the good run failed (exit $code)"
    sed -i "s|^endTime:.*|endTime: $1|" "$work/system/controlDict.yaml"
}

num='[0-9.e+-]+'
case $scenario in
ppe)
    solver=fvpFlow; setup smallTank; goodRunThen 0.01; onePressureIteration
    patterns=("^$solver: Numerical error: the pressure system did not converge: relative residual $num after 1 iterations \(tolerance 1\.0e-12\) in PISO corrector 1$"
              "^  where: pressure solver 'iccg', step 41, time 0\.0041 s$"
              "^  fix:   raise maxIterations in system/fvpSolution\.yaml"
              "^  note:  the last good state \(step 40, time 0\.004 s\) is in crash/0\.004/; it equals time directory 0\.004/, from which startFrom: latestTime restarts$") ;;
fluidLeavesDomain)
    solver=fvpFlow; setup fallingBlock
    echo 'leavingDomain: { fluid: stop }' >>"$work/constant/fvpProperties.yaml"
    patterns=("^$solver: Numerical error: particle [0-9]+ left the domain at \($num, -0\.016$num\) m$"
              "^  where: fluid particle [0-9]+, step [0-9]+, time 0\.0[56]$num s$"
              "^  fix:   enlarge the domain"
              "^  note:  the last good state \(step [0-9]+, time 0\.0[56]$num s\) is in (crash/0\.0[56][0-9]*)/; the last time directory written is 0\.0[46]/\. To continue from the last good state once the cause is fixed, copy it into the case: cp -r crash/(0\.0[56][0-9]*) \\2$") ;;
fluidLost)
    solver=fvpFlow; setup fallingBlock
    patterns=("^$solver: Numerical error: [0-9]+ fluid particles \($num % of the fluid\) have left the domain, more than leavingDomain\.maxFraction = 1 %; the last at \($num, -0\.016$num\) m$"
              "^  where: fluid, step [0-9]+, time 0\.0[56]$num s$"
              "^  fix:   raise the walls or enlarge the domain"
              "^  note:  the last good state \(step [0-9]+, time 0\.0[56]$num s\) is in (crash/0\.0[56][0-9]*)/") ;;
bodyLeavesDomain)
    solver=demFlow; setup fallingDisc
    patterns=("^$solver: Numerical error: body 0 left the domain \[0, 0\.1\] x \[0, 0\.1\] m: it is at \(0\.05, -$num\) m with velocity \(0, -$num\) m/s$"
              "^  where: body index 0 \(bodyId 0\), diameter 0\.01 m, step 101, time 0\.10096 s$"
              "^  fix:   check the walls that should hold it"
              "^  note:  the last good state \(step 100, time 0\.1 s\) is in crash/0\.1/; it equals time directory 0\.1/") ;;
coupledPpe)
    solver=fvpDemFlow; setup sinkingCylinder
    sed -i 's|^endTime:.*|endTime: 0.008|' "$work/system/controlDict.yaml"
    goodRunThen 0.02; onePressureIteration
    patterns=("^$solver: Numerical error: the pressure system did not converge: relative residual $num after 1 iterations"
              "^  where: pressure solver 'iccg', step 41, time 0\.0082 s$"
              "^  note:  the last good state \(step 40, time 0\.008 s\) is in crash/0\.008/; it equals time directory 0\.008/") ;;
*) echo "numericalFailure: unknown scenario '$scenario'"; exit 2 ;;
esac

before=$(tree)
run
[ "$code" -eq 3 ] || fail "exit code $code, expected 3 (numerical error)"
for p in "${patterns[@]}"; do expectLine "$p"; done
lastGood=$(grep -Eo 'is in crash/[^/]+' "$work/out" | head -1 | cut -d' ' -f3)
[ -f "$work/$lastGood/state.fvp" ] || fail "no $lastGood/state.fvp"
grep -q "^$solver: Numerical error: " "$work/$lastGood/error.txt" || fail "$lastGood/error.txt lacks the error"
lastGoodTime=$(sed -n 's/.*the last good state (step [0-9]*, time \([^ ]*\) s).*/\1/p' "$work/out")
awk -v t="$lastGoodTime" '$1 == "value:" { d = $2 - t; if (d < 0) d = -d; exit !(d <= 1e-9 * (1 + t)) }' \
    "$work/$lastGood/time.yaml" || fail "$lastGood/time.yaml is not at time $lastGoodTime"
# The failing step wrote no time directory: none is later than the last good state. A run that
# started from an earlier good run (ppe, coupledPpe) changed none of that run's files.
latest=$(cd "$work" && for d in */; do n=${d%/}; if [[ $n =~ ^-?[0-9.]+(e[-+]?[0-9]+)?$ ]]; then echo "$n"; fi; done | sort -g | tail -1)
awk -v a="$latest" -v b="$lastGoodTime" 'BEGIN { exit !(a <= b + 1e-12) }' ||
    fail "time directory $latest is later than the last good state ($lastGoodTime)"
if [ "$scenario" = ppe ] || [ "$scenario" = coupledPpe ]; then
    [ "$(tree | grep -v " $lastGood/")" = "$before" ] ||
        { diff <(echo "$before") <(tree) || true; fail "the failing run changed or added time directories"; }
fi

# Again: the restart fails the same way; nothing written before changes.
before=$(tree)
run
[ "$code" -eq 3 ] || fail "second run: exit code $code, expected 3"
expectLine "is in $lastGood-2/"
[ "$(tree | grep -v " $lastGood-2/")" = "$before" ] ||
    { diff <(echo "$before") <(tree) || true; fail "the second failing run changed what the first wrote"; }
cmp -s "$work/$lastGood/state.fvp" "$work/$lastGood-2/state.fvp" ||
    fail "the second last good state differs from the first"
# Once more from the last good state copied into the case, as the note says (cp -r crash/<t>
# <t>): the step that failed fails again at once, and its last good state is that time
# directory, under the same name (a time restored from a state differs from the directory's
# name in the last bits; it once got a second, 14-digit name).
if [ "$scenario" = fluidLeavesDomain ]; then
    t=${lastGood#crash/}
    cp -r "$work/$lastGood" "$work/$t"
    rm -f "$work/$t/error.txt"
    run
    [ "$code" -eq 3 ] || fail "run from the copied last good state: exit code $code, expected 3"
    expectLine "is in $lastGood-3/; it equals time directory $t/, from which startFrom: latestTime restarts"
fi
echo "numericalFailure $scenario: OK (exit 3; last good state in $lastGood/ and $lastGood-2/; earlier files unchanged)"
echo "-- output of the second failing run:"; cat "$work/out"
