#!/usr/bin/env bash
# Run one bad-input case and check that the application refuses it properly.
#
#   runBadInput.sh <caseDir> <binDir> <pluginDir> <makeTestState>
#
# <caseDir>/expected describes what must happen:
#   command: <app> [args...]     app is a program in <binDir>; args are split on white space
#   exit: <code>                 the exit status the app must return
#   match: <extended regex>      (one or more) must each match a line of stdout+stderr
#   nomatch: <extended regex>    (optional, any number) must match no line
# Blank lines and lines starting with '#' are ignored.
#
# The case is copied to a temporary directory (the copy is the working directory of the app).
# Control files (expected, nostate, corruptstate, truncatedstate, outside/) are not copied; the
# contents of outside/ are put beside the copy, i.e. outside the case directory. In every text
# file and in the command the placeholders are replaced:
#   @TEST_PLUGIN@   <pluginDir>/libtestSolverModule.so  (the testParticles solver module)
#   @NOREG_PLUGIN@  <pluginDir>/libnoRegistration.so    (exports no registration function)
#   @DUP_PLUGIN@    <pluginDir>/libduplicateModel.so    (registers fieldMinMax a second time)
#   @CASE@          absolute path of the case copy
# Then 0/state.fvp is written with <makeTestState>, unless the case has a file
#   nostate          no 0/ directory at all
#   corruptstate     a state file with one byte flipped
#   truncatedstate   a state file cut short (the file may hold the number of bytes kept)
# A listing of the tree with a checksum per file is taken before and after the run: a run that
# fails must not create, change or delete anything in the case.
#
# Exit status 0 when everything holds, 1 when a check failed, 2 on a harness error.
# Set KEEP_BAD_INPUT_CASES=1 to keep the temporary copy for inspection.
set -u

die() { echo "runBadInput.sh: $*" >&2; exit 2; }

[[ $# -eq 4 ]] || die "usage: runBadInput.sh <caseDir> <binDir> <pluginDir> <makeTestState>"
caseDir=$(cd "$1" 2>/dev/null && pwd) || die "case directory '$1' does not exist"
binDir=$(cd "$2" 2>/dev/null && pwd) || die "bin directory '$2' does not exist"
pluginDir=$(cd "$3" 2>/dev/null && pwd) || die "plugin directory '$3' does not exist"
makeTestState=$4
caseName=$(basename "$caseDir")
expectedFile=$caseDir/expected

[[ -f $expectedFile ]] || die "$caseName: no 'expected' file in $caseDir"
[[ -x $makeTestState ]] || die "makeTestState '$makeTestState' is not an executable"

testPlugin=$pluginDir/libtestSolverModule.so
noRegPlugin=$pluginDir/libnoRegistration.so
dupPlugin=$pluginDir/libduplicateModel.so
for p in "$testPlugin" "$noRegPlugin" "$dupPlugin"; do
    [[ -f $p ]] || die "plugin '$p' is missing (build the targets testSolverModule, noRegistration, duplicateModel)"
done

# -- parse 'expected' ---------------------------------------------------------------------------
command=""
expectedExit=""
matches=()
nomatches=()
lineNo=0
while IFS= read -r line || [[ -n $line ]]; do
    lineNo=$((lineNo + 1))
    [[ -z ${line//[[:space:]]/} || $line =~ ^[[:space:]]*# ]] && continue
    case $line in
    command:*) [[ -z $command ]] || die "$expectedFile:$lineNo: second 'command:'"
               command=${line#command:} ;;
    exit:*)    [[ -z $expectedExit ]] || die "$expectedFile:$lineNo: second 'exit:'"
               expectedExit=$(echo "${line#exit:}" | tr -d '[:space:]') ;;
    match:*)   re=${line#match:}; re=${re# }; matches+=("$re") ;;
    nomatch:*) re=${line#nomatch:}; re=${re# }; nomatches+=("$re") ;;
    *) die "$expectedFile:$lineNo: expected 'command:', 'exit:', 'match:' or 'nomatch:', found: $line" ;;
    esac
done <"$expectedFile"
[[ -n ${command// /} ]] || die "$expectedFile: no 'command:' line"
[[ $expectedExit =~ ^[0-9]+$ ]] || die "$expectedFile: 'exit:' must be a number, found '$expectedExit'"
[[ ${#matches[@]} -gt 0 ]] || die "$expectedFile: at least one 'match:' line is required"

# -- make the case copy ---------------------------------------------------------------------------
tmp=$(mktemp -d "${TMPDIR:-/tmp}/badInput.XXXXXX") || die "mktemp failed"
meta=$(mktemp -d "${TMPDIR:-/tmp}/badInputMeta.XXXXXX") || die "mktemp failed"
cleanup() {
    if [[ -n ${KEEP_BAD_INPUT_CASES:-} ]]; then
        echo "(kept the case copy in $tmp)"
    else
        rm -rf "$tmp"
    fi
    rm -rf "$meta"
}
trap cleanup EXIT

work=$tmp/$caseName
mkdir -p "$work"
cp -a "$caseDir/." "$work/" || die "cannot copy $caseDir"
rm -rf "$work/expected" "$work/nostate" "$work/corruptstate" "$work/truncatedstate" "$work/outside"
if [[ -d $caseDir/outside ]]; then
    cp -a "$caseDir/outside/." "$tmp/" || die "cannot copy $caseDir/outside"
fi

substitute() {
    local s=$1
    s=${s//@TEST_PLUGIN@/$testPlugin}
    s=${s//@NOREG_PLUGIN@/$noRegPlugin}
    s=${s//@DUP_PLUGIN@/$dupPlugin}
    s=${s//@CASE@/$work}
    printf '%s' "$s"
}
escapeSed() { printf '%s' "$1" | sed -e 's/[\/&|]/\\&/g'; }
sedScript="s|@TEST_PLUGIN@|$(escapeSed "$testPlugin")|g;s|@NOREG_PLUGIN@|$(escapeSed "$noRegPlugin")|g;s|@DUP_PLUGIN@|$(escapeSed "$dupPlugin")|g;s|@CASE@|$(escapeSed "$work")|g"
while IFS= read -r -d '' f; do
    if grep -Iq . "$f" 2>/dev/null; then # text files only
        sed -i -e "$sedScript" "$f" || die "cannot substitute placeholders in $f"
    fi
done < <(find "$tmp" -type f -print0)

# -- initial state --------------------------------------------------------------------------------
if [[ -e $caseDir/nostate ]]; then
    :
elif [[ -e $caseDir/corruptstate ]]; then
    "$makeTestState" "$work/0/state.fvp" --corrupt || die "makeTestState --corrupt failed"
elif [[ -e $caseDir/truncatedstate ]]; then
    bytes=$(tr -cd '0-9' <"$caseDir/truncatedstate")
    "$makeTestState" "$work/0/state.fvp" --truncate ${bytes:+"$bytes"} ||
        die "makeTestState --truncate failed"
else
    "$makeTestState" "$work/0/state.fvp" || die "makeTestState failed"
fi

# -- snapshot, run, snapshot ----------------------------------------------------------------------
snapshot() { # one line per entry: checksum (or kind) and path
    (cd "$work" && find . -mindepth 1 -print0 | sort -z | while IFS= read -r -d '' p; do
        if [[ -L $p ]]; then
            echo "symlink -> $(readlink "$p")  $p"
        elif [[ -f $p ]]; then
            md5sum "$p"
        elif [[ -d $p ]]; then
            echo "directory                         $p"
        else
            echo "other                             $p"
        fi
    done)
}
snapshot >"$meta/before"

read -r -a argv <<<"$(substitute "$command")"
app=${argv[0]}
args=("${argv[@]:1}")
[[ $app != */* && -x $binDir/$app ]] || die "$caseName: '$app' is not a program in $binDir"

start=$(date +%s.%N)
(cd "$work" && CI=1 timeout 15 "$binDir/$app" "${args[@]}") >"$meta/output" 2>&1
actualExit=$?
elapsed=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.2f", b - a }')

snapshot >"$meta/after"

# -- checks ---------------------------------------------------------------------------------------
failures=()
if [[ $actualExit -ne $expectedExit ]]; then
    note=""
    [[ $actualExit -eq 124 ]] && note=" (timed out after 15 s)"
    failures+=("exit code: expected $expectedExit, got $actualExit$note")
fi
for re in "${matches[@]}"; do
    grep -Eq -- "$re" "$meta/output"
    rc=$?
    [[ $rc -eq 2 ]] && die "$expectedFile: invalid regex: $re"
    [[ $rc -eq 0 ]] || failures+=("no output line matches: $re")
done
for re in "${nomatches[@]}"; do
    grep -Eq -- "$re" "$meta/output"
    rc=$?
    [[ $rc -eq 2 ]] && die "$expectedFile: invalid regex: $re"
    [[ $rc -eq 1 ]] || failures+=("output must not match, but does: $re")
done
treeDiff=$(diff -u --label "case before the run" --label "case after the run" \
    "$meta/before" "$meta/after")
[[ -z $treeDiff ]] || failures+=("the run changed the case directory (a failing run must leave no files behind)")

echo "== badInput.$caseName: $(substitute "$command" | sed "s|$pluginDir/||g") (${elapsed} s, exit $actualExit)"
echo "-- output ------------------------------------------------------------------------"
sed "s|$tmp/||g" "$meta/output"
echo "----------------------------------------------------------------------------------"
if [[ ${#failures[@]} -eq 0 ]]; then
    echo "PASS: exit $actualExit, ${#matches[@]} match(es), tree unchanged"
    exit 0
fi
echo "FAIL: ${#failures[@]} check(s) failed in $caseDir"
for f in "${failures[@]}"; do
    echo "  - $f"
done
if [[ -n $treeDiff ]]; then
    echo "-- tree diff (- before, + after) -------------------------------------------------"
    echo "$treeDiff"
fi
exit 1
