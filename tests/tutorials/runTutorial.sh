#!/bin/bash
# Run a tutorial shortened in a scratch copy, and check its runs restart and thread bitwise.
#
#   runTutorial.sh [--keep DIR] <tutorialDir> [VAR=value...] [check...]
#       The fresh run. Environment variables (VAR=value) are passed to its Allrun; each check is
#       a file that must exist afterwards (relative to the copy). With --keep the copy is made
#       in DIR (replaced if it exists) and kept for the two modes below.
#   runTutorial.sh --restart DIR <run> [--no-contact-history]
#       <run> is a case directory of the kept copy (relative to it, "." for a plain case) that
#       the fresh run has run. Its run is repeated in a scratch copy from its first time to the
#       first time the fresh run wrote at least MIN_STEPS (default 100) steps later, or its last
#       time: half the steps (--max-steps), then restarted with startFrom: latestTime to the
#       end. The final state must equal the fresh run's state of that time bit for bit. For the
#       DEM solvers (demFlow, fvpDemFlow) the state the restart starts from must also hold a
#       non-empty contact history (dem.contacts.pairs/walls, read by stateEntries.py); with
#       --no-contact-history (a tutorial whose shortened run touches nothing) it must hold none.
#   runTutorial.sh --threads DIR <run>
#       The run repeated from its first time with OMP_NUM_THREADS=2 and
#       OPENFVP_PARALLEL_THRESHOLD=1 (every parallel loop threaded, even in a small case); the
#       state at the end (chosen as for --restart) must equal the fresh run's (OMP_NUM_THREADS=1)
#       bit for bit.
#
# The copy always starts clean: its Allclean (or, without one, cleanCase of etc/CleanFunctions)
# removes results copied from a run in the source tree, so startFrom: latestTime never restarts.
# A case without Allrun (a plain case directory such as tutorials/fvp/hydrostaticTank) is run as
# particleGen + the controlDict's solver, with END_TIME=<t> replacing its endTime.
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"

. "$root/tests/support/timeDirs.sh" # timeDirs CASE
timeIndex() { sed -n 's/^index: *//p' "$1/time.yaml" 2>/dev/null || echo 0; }

# -- the restart and thread checks of one run of a kept copy ---------------------------------
if [[ ${1:-} == --restart || ${1:-} == --threads ]]; then
    mode=${1#--} kept=$2 run=$3 contactHistory=${4:-}
    [[ -z $contactHistory || ($mode == restart && $contactHistory == --no-contact-history) ]] ||
        { echo "runTutorial: unknown option '$contactHistory'"; exit 2; }
    src=$kept/tutorials/x/case/$run
    [ -d "$src" ] || { echo "runTutorial: no run '$run' in $kept (did the fresh test run?)"; exit 1; }
    first=$(timeDirs "$src" | head -1) final=$(timeDirs "$src" | tail -1)
    [ -n "$first" ] && [ "$first" != "$final" ] || { echo "runTutorial: $src has no results"; exit 1; }
    # The end of the repeated run: the first time the fresh run wrote at least minSteps steps
    # after its start (steps land exactly on write times, so both runs take the same steps).
    minSteps=${MIN_STEPS:-100}
    firstIndex=$(timeIndex "$src/$first")
    for t in $(timeDirs "$src"); do
        final=$t
        (( $(timeIndex "$src/$t") - firstIndex >= minSteps )) && break
    done
    . "$root/etc/RunFunctions"
    solver=$(cd "$src" && getApplication)
    steps=$(( $(timeIndex "$src/$final") - firstIndex ))
    work=$(mktemp -d /tmp/openfvp-tutorial-$mode-XXXXXX)
    trap 'rm -rf "$work"' EXIT
    # The run's inputs: everything but its results (later times, logs, output).
    mkdir "$work/case"
    for f in "$src"/* "$src"/.[!.]*; do
        [ -e "$f" ] || continue
        n=$(basename "$f")
        [[ $n == log.* || $n == postProcessing || $n == VTK || $n == crash || $n == ensemble ]] && continue
        [[ $n =~ ^-?[0-9.]+(e[-+]?[0-9]+)?$ && $n != "$first" ]] && continue
        cp -r "$f" "$work/case/"
    done
    start=$SECONDS
    cd "$work/case"
    fvpDictionary system/controlDict.yaml endTime --set "$final" >/dev/null
    if [ "$mode" = restart ]; then
        half=$(( steps / 2 > 0 ? steps / 2 : 1 ))
        OMP_NUM_THREADS=1 "$solver" --max-steps "$half" >log.first 2>&1 ||
            { tail -20 log.first; echo "runTutorial: the first half failed"; exit 1; }
        mid=$(timeDirs . | tail -1)
        OMP_NUM_THREADS=1 "$solver" >log.restart 2>&1 ||
            { tail -20 log.restart; echo "runTutorial: the restart failed"; exit 1; }
        grep -q "^Starting from time $mid " log.restart ||
            { grep "^Starting from" log.restart; echo "runTutorial: the restart did not start from $mid"; exit 1; }
        what="$half of $steps steps, stopped at $mid, restarted from it"
        if [[ $solver == demFlow || $solver == fvpDemFlow ]]; then
            # The restart must carry contact history, else "bitwise including the contact
            # history" would hold vacuously: the state it starts from must hold some.
            entries=$(/usr/bin/python3 "$root/tests/tutorials/stateEntries.py" "$mid/state.fvp" dem.contacts.) ||
                { echo "runTutorial: cannot read $mid/state.fvp"; exit 1; }
            pairs=$(awk '$1 == "dem.contacts.pairs.normal" { print $3 }' <<<"$entries")
            walls=$(awk '$1 == "dem.contacts.walls.normal" { print $3 }' <<<"$entries")
            [[ -n $pairs && -n $walls ]] ||
                { echo "runTutorial: FAIL (restart): $run/$mid/state.fvp has no dem.contacts entries"; exit 1; }
            if [ -n "$contactHistory" ]; then
                if (( pairs + walls != 0 )); then
                    echo "runTutorial: FAIL (restart): the state $run/$mid holds a DEM contact history" \
                         "($pairs body-body, $walls body-wall contacts) but the test says it has none:" \
                         "remove --no-contact-history (tests/tutorials/CMakeLists.txt)"
                    exit 1
                fi
                what+=" without contact history (none expected: --no-contact-history)"
            elif (( pairs + walls == 0 )); then
                echo "runTutorial: FAIL (restart): the state $run/$mid the restart starts from holds no DEM" \
                     "contact history (dem.contacts.pairs: 0, dem.contacts.walls: 0), so the restart" \
                     "check would pass without testing it: restart later, or pass --no-contact-history" \
                     "if the run can have no contacts"
                exit 1
            else
                what+=" with the contact history of $pairs body-body and $walls body-wall contacts"
            fi
        fi
    else
        # Passive waiting: spinning threads cost much more than the tiny loops on a busy machine.
        OMP_NUM_THREADS=2 OMP_WAIT_POLICY=passive OPENFVP_PARALLEL_THRESHOLD=1 "$solver" >log.threads 2>&1 ||
            { tail -20 log.threads; echo "runTutorial: the 2-thread run failed"; exit 1; }
        what="$steps steps with 2 threads and every parallel loop threaded"
    fi
    [ "$(timeDirs . | tail -1)" = "$final" ] || { echo "runTutorial: ended at $(timeDirs . | tail -1), the fresh run at $final"; exit 1; }
    if ! cmp -- "./$final/state.fvp" "$src/$final/state.fvp"; then
        echo "runTutorial: FAIL ($mode): the final state $run/$final/state.fvp differs from the fresh run's ($what)"
        exit 1
    fi
    echo "runTutorial: OK ($mode of $run: $what; final state $final bitwise equal to the fresh run's, $((SECONDS - start)) s)"
    exit 0
fi

# -- the fresh run --------------------------------------------------------------------------
keep=""
if [[ ${1:-} == --keep ]]; then keep=$2; shift 2; fi
src=$1; shift
if [ -n "$keep" ]; then
    rm -rf "$keep"; mkdir -p "$keep"; work=$(cd "$keep" && pwd)
else
    work=$(mktemp -d /tmp/openfvp-tutorial-XXXXXX)
    trap 'rm -rf "$work"' EXIT
fi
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
            fvpDictionary system/controlDict.yaml endTime --set "$END_TIME" >/dev/null
        fi
        runApplication particleGen
        runApplication "$(getApplication)"' runTutorial "$work"
fi
for c in "${checks[@]}"; do
    [ -e "$c" ] || { echo "runTutorial: missing $c after Allrun"; exit 1; }
done
echo "runTutorial: OK ($src, $((SECONDS - start)) s)"
