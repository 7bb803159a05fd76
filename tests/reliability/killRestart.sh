#!/bin/bash
# Crash safety: kill -9 a real solver run at random moments and restart it each time.
#
#   killRestart.sh <binDir> <caseTemplate> <kills> <seed>
#
# The template (system/, constant/; logInterval 1) is pre-processed with particleGen, run once
# unbroken (the reference), then until <kills> runs have been killed mid-run: a fresh copy is
# started and killed with SIGKILL at a random moment — once its log shows a random step k, after
# a further random delay of up to two steps' wall time (seeded: the same seed gives the same
# sequence of k and delays; both are logged, with the step the run had actually reached: on a
# busy machine the kill lands later, mostly during a write, the moment that matters most) — and
# restarted with startFrom: latestTime until it finishes. A run counts as killed only when it
# died of the SIGKILL (wait status 137); one that had finished before its kill (k near the end,
# a late kill on a busy machine) is checked all the same but not counted, the upper bound of
# the delay is halved for the draws that follow, and another moment is drawn. At most
# <kills> + <kills>/2 + 2 runs are started; fewer than <kills> kills in them is a failure.
# Every kill must leave only complete time directories:
# each directory a restart could start from holds the same state file, bit for bit, as the
# reference's directory of that name, and the restarted run must end with the reference's final
# state, bit for bit. Hidden leftovers of interrupted writes (.<t>.writing) are allowed and
# counted (they show that kills hit a write); the restart removes them.
set -euo pipefail
binDir=$(cd "$1" && pwd) template=$(cd "$2" && pwd) kills=$3 seed=$4
export PATH="$binDir:$PATH" OMP_NUM_THREADS=1 CI=1
work=$(mktemp -d /tmp/openfvp-killRestart-XXXXXX)
trap 'rm -rf "$work"' EXIT

solver=$(sed -n 's/^solver:[[:space:]]*\([A-Za-z0-9_]*\).*/\1/p' "$template/system/controlDict.yaml")
[ -n "$solver" ] || { echo "killRestart: no solver in $template/system/controlDict.yaml"; exit 2; }

timeDirs() { # the directories a restart can start from: numeric names holding state.fvp
    local d n
    for d in "$1"/*/; do
        n=$(basename "$d")
        if [[ $n =~ ^-?[0-9.]+(e[-+]?[0-9]+)?$ && -f $d/state.fvp ]]; then echo "$n"; fi
    done | sort -g
}
nowMs() { echo $(( ${EPOCHREALTIME/./} / 1000 )); }

mkdir -p "$work/base"
cp -r "$template/system" "$template/constant" "$work/base/"
(cd "$work/base" && particleGen >log.particleGen 2>&1) ||
    { cat "$work/base/log.particleGen"; exit 1; }

cp -r "$work/base" "$work/reference"
t0=$(nowMs)
(cd "$work/reference" && "$solver" >"log.$solver" 2>&1) ||
    { tail -20 "$work/reference/log.$solver"; exit 1; }
runMs=$(( $(nowMs) - t0 ))
final=$(timeDirs "$work/reference" | tail -1)
steps=$(sed -n 's/^index: *//p' "$work/reference/$final/time.yaml")
stepMs=$(( runMs / (steps > 0 ? steps : 1) + 1 ))
echo "killRestart: $solver on $(basename "$template"): reference run $steps steps in $runMs ms," \
     "$(timeDirs "$work/reference" | wc -l) time directories, final time $final; seed $seed"

RANDOM=$seed
failures=0 leftovers=0 finishedEarly=0 killed=0 run=0
maxRuns=$(( kills + kills / 2 + 2 )) maxDelayMs=$(( 2 * stepMs ))
while (( killed < kills && run < maxRuns )); do
    run=$((run + 1))
    atStep=$(( 1 + (RANDOM * 32768 + RANDOM) % (steps > 1 ? steps - 1 : 1) ))
    delay=$(( (RANDOM * 32768 + RANDOM) % (maxDelayMs > 0 ? maxDelayMs : 1) ))
    c=$work/run$run
    cp -r "$work/base" "$c"
    (cd "$c" && exec "$solver" >"log.$solver" 2>&1) &
    pid=$!
    # Follow the log (tail ends with the solver) until step k shows.
    { tail -n +1 -F -s 0.01 --pid="$pid" "$c/log.$solver" 2>/dev/null || true; } | grep -Eqm1 "step +$atStep " || true
    sleep "$(printf '%d.%03d' $((delay / 1000)) $((delay % 1000)))"
    kill -KILL "$pid" 2>/dev/null || true
    status=0
    wait "$pid" 2>/dev/null || status=$?
    if [ "$status" -eq 137 ]; then # 128 + SIGKILL: the run died of the kill, mid-run
        killed=$((killed + 1))
        state="killed: kill $killed of $kills"
    else
        finishedEarly=$((finishedEarly + 1))
        maxDelayMs=$(( maxDelayMs / 2 ))
        state="had finished before the kill (exit $status), not counted; delay bound now $maxDelayMs ms"
    fi
    lastStep=$(grep -Eo "step +[0-9]+ " "$c/log.$solver" | tail -1 | tr -dc '0-9')
    state+=", after step ${lastStep:-0}"
    latest=$(timeDirs "$c" | tail -1)
    hidden=$(cd "$c" && ls -A | grep -c '^\.' || true)
    leftovers=$((leftovers + hidden))
    bad=""
    for t in $(timeDirs "$c"); do
        cmp -s "$c/$t/state.fvp" "$work/reference/$t/state.fvp" || bad+=" $t"
    done
    mv "$c/log.$solver" "$c/log.$solver.killed"
    restartOk=yes
    (cd "$c" && "$solver" >"log.$solver" 2>&1) || restartOk="no (exit $?)"
    endOk=yes
    [ "$(timeDirs "$c" | tail -1)" = "$final" ] && cmp -s "$c/$final/state.fvp" "$work/reference/$final/state.fvp" || endOk=no
    stale=$(cd "$c" && ls -A | grep -c '^\.' || true)
    line="run $run: at step $atStep + $delay ms ($state), latest time $latest, $hidden hidden leftover(s)"
    line+="; restart finished: $restartOk; final state identical: $endOk"
    if [ -n "$bad" ] || [ "$restartOk" != yes ] || [ "$endOk" != yes ] || [ "$stale" -ne 0 ]; then
        failures=$((failures + 1))
        echo "$line  FAIL${bad:+ (time directories that differ from the reference:$bad)}"
        [ "$stale" -eq 0 ] || echo "  $stale hidden leftover(s) remain after the restart"
        tail -5 "$c/log.$solver"
    else
        echo "$line"
    fi
    rm -rf "$c"
done
echo "killRestart: $killed of $kills runs killed mid-run and restarted, in $run runs ($finishedEarly" \
     "had finished before their kill), $leftovers hidden leftover(s) of interrupted writes, $failures failure(s)"
(( killed == kills )) || {
    echo "killRestart: FAIL: only $killed of the $kills runs were killed mid-run in $maxRuns runs:" \
         "the others finished before their kill (a machine too busy for the drawn kill moments?)"
    exit 1
}
[ "$failures" -eq 0 ]
