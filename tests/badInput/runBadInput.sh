#!/usr/bin/env bash
# Run one bad-input case and check that the application refuses it properly.
#
#   runBadInput.sh <caseDir> <binDir> <pluginDir> <makeTestState>
#
# <caseDir>/expected describes what must happen:
#   command: <app> [args...]     app is a program in <binDir>, else a script of the source
#                                tree's bin/ (fvpPlot, ...); args are split on white space
#   exit: <code>                 the exit status the app must return
#   match: <extended regex>      (one or more) must each match a line of stdout+stderr
#   nomatch: <extended regex>    (optional, any number) must match no line
# Blank lines and lines starting with '#' are ignored.
#
# The case is copied to a temporary directory (the copy is the working directory of the app).
# Control files (expected, particleGenFirst, nostate, corruptstate, truncatedstate, needsVtk,
# outside/) are not
# copied; the contents of outside/ are put beside the copy, i.e. outside the case directory.
# In every text file and in the command the placeholders are replaced:
#   @TEST_PLUGIN@   <pluginDir>/libtestSolverModule.so  (the testParticles solver module)
#   @NOREG_PLUGIN@  <pluginDir>/libnoRegistration.so    (exports no registration function)
#   @DUP_PLUGIN@    <pluginDir>/libduplicateModel.so    (registers fieldMinMax a second time)
#   @CASE@          absolute path of the case copy
# Then 0/state.fvp is written with <makeTestState>, unless the case has a file
#   particleGenFirst the initial state of a real solver: particleGen runs in the copy first
#                    (a harness error if it fails), so only the command's own errors count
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
absolute() { # absolute path without a trailing slash (no subshell: forks are slow)
    local p=$1
    [[ $p == /* ]] || p=$PWD/$p
    while [[ $p == */ && $p != / ]]; do p=${p%/}; done
    printf -v REPLY '%s' "$p"
}
[[ -d $1 ]] || die "case directory '$1' does not exist"
[[ -d $2 ]] || die "bin directory '$2' does not exist"
[[ -d $3 ]] || die "plugin directory '$3' does not exist"
absolute "$1"; caseDir=$REPLY
absolute "$2"; binDir=$REPLY
absolute "$3"; pluginDir=$REPLY
absolute "$4"; makeTestState=$REPLY
caseName=${caseDir##*/}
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
               expectedExit=${line#exit:}; expectedExit=${expectedExit//[[:space:]]/} ;;
    match:*)   re=${line#match:}; re=${re# }; matches+=("$re") ;;
    nomatch:*) re=${line#nomatch:}; re=${re# }; nomatches+=("$re") ;;
    *) die "$expectedFile:$lineNo: expected 'command:', 'exit:', 'match:' or 'nomatch:', found: $line" ;;
    esac
done <"$expectedFile"
[[ -n ${command// /} ]] || die "$expectedFile: no 'command:' line"
[[ $expectedExit =~ ^[0-9]+$ ]] || die "$expectedFile: 'exit:' must be a number, found '$expectedExit'"
[[ ${#matches[@]} -gt 0 ]] || die "$expectedFile: at least one 'match:' line is required"

# -- make the case copy ---------------------------------------------------------------------------
# $tmp holds the case copy, whatever outside/ holds, and (in .meta/) the harness's own files.
tmp=$(mktemp -d "${TMPDIR:-/tmp}/badInput.XXXXXX") || die "mktemp failed"
meta=$tmp/.meta
mkdir -p "$meta"
cleanup() {
    if [[ -n ${KEEP_BAD_INPUT_CASES:-} ]]; then
        echo "(kept the case copy in $tmp)"
    else
        rm -rf "$tmp"
    fi
}
trap cleanup EXIT

work=$tmp/$caseName
mkdir -p "$work"
cp -a "$caseDir/." "$work/" || die "cannot copy $caseDir"
rm -rf "$work/expected" "$work/particleGenFirst" "$work/nostate" "$work/corruptstate" \
    "$work/truncatedstate" "$work/needsVtk" "$work/outside"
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
escapeSed() { # quote \ & | for the replacement part of s|||
    local s=${1//\\/\\\\}
    s=${s//&/\\&}
    REPLY=${s//|/\\|}
}
sedScript=""
for pair in "TEST_PLUGIN=$testPlugin" "NOREG_PLUGIN=$noRegPlugin" "DUP_PLUGIN=$dupPlugin" "CASE=$work"; do
    escapeSed "${pair#*=}"
    sedScript+="s|@${pair%%=*}@|$REPLY|g;"
done
# Text files (grep -I skips binary ones) that hold a placeholder.
grep -rlIZ -e @TEST_PLUGIN@ -e @NOREG_PLUGIN@ -e @DUP_PLUGIN@ -e @CASE@ --exclude-dir=.meta "$tmp" |
    xargs -0 -r sed -i -e "$sedScript" || die "cannot substitute the placeholders"

# -- initial state --------------------------------------------------------------------------------
if [[ -e $caseDir/particleGenFirst ]]; then
    [[ -x $binDir/particleGen ]] || die "$caseName: particleGen is not a program in $binDir"
    (cd "$work" && CI=1 timeout 15 "$binDir/particleGen" >"$meta/particleGen.log" 2>&1) || {
        cat "$meta/particleGen.log"
        die "$caseName: particleGen failed on the case (particleGenFirst)"
    }
elif [[ -e $caseDir/nostate ]]; then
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
snapshot() { # one line per entry, sorted by path: md5 checksum (files) or kind, then the path
    (cd "$work" && find . -mindepth 1 \( -type f -exec md5sum {} + \) \
        -o \( -type d -printf '[directory]                       %p\n' \) \
        -o \( -type l -printf '[symlink to %l]  %p\n' \) \
        -o -printf '[other: %y]                      %p\n' | LC_ALL=C sort -b -k2)
}
snapshot >"$meta/before"

read -r -a argv <<<"$(substitute "$command")"
app=${argv[0]}
args=("${argv[@]:1}")
# The compiled applications are in <binDir>; the scripts (fvpPlot, fvpEnsemble,
# fvpEnsembleReduce, ...) in the source tree's bin/.
scriptDir=$(cd "$(dirname "${BASH_SOURCE[0]}")/../../bin" && pwd)
appDir=$binDir
[[ $app != */* && ! -x $binDir/$app && -x $scriptDir/$app ]] && appDir=$scriptDir
[[ $app != */* && -x $appDir/$app ]] || die "$caseName: '$app' is not a program in $binDir or $scriptDir"

start=${EPOCHREALTIME/./}
(cd "$work" && CI=1 timeout 15 "$appDir/$app" "${args[@]}") >"$meta/output" 2>&1
actualExit=$?
elapsed=$(( (${EPOCHREALTIME/./} - start) / 10000 ))
printf -v elapsed '%d.%02d' $((elapsed / 100)) $((elapsed % 100))

snapshot >"$meta/after"

# -- checks ---------------------------------------------------------------------------------------
failures=()
if [[ $actualExit -ne $expectedExit ]]; then
    note=""
    [[ $actualExit -eq 124 ]] && note=" (timed out after 15 s)"
    failures+=("exit code: expected $expectedExit, got $actualExit$note")
fi
mapfile -t outputLines <"$meta/output"
matchesSomeLine() { # bash's =~ is POSIX extended regex matching, like grep -E, line by line
    local l
    for l in "${outputLines[@]}"; do
        [[ $l =~ $1 ]] && return 0
    done
    return 1
}
for re in "${matches[@]}" "${nomatches[@]}"; do
    [[ x =~ $re ]]
    [[ $? -eq 2 ]] && die "$expectedFile: invalid regex: $re"
done
for re in "${matches[@]}"; do
    matchesSomeLine "$re" || failures+=("no output line matches: $re")
done
for re in "${nomatches[@]}"; do
    matchesSomeLine "$re" && failures+=("output must not match, but does: $re")
done
treeDiff=""
if [[ $(<"$meta/before") != "$(<"$meta/after")" ]]; then
    treeDiff=$(diff -u --label "case before the run" --label "case after the run" \
        "$meta/before" "$meta/after")
fi
[[ -z $treeDiff ]] || failures+=("the run changed the case directory (a failing run must leave no files behind)")

shown=$(substitute "$command")
echo "== badInput.$caseName:${shown//$pluginDir\//} (${elapsed} s, exit $actualExit)"
echo "-- output ------------------------------------------------------------------------"
for l in "${outputLines[@]}"; do
    printf '%s\n' "${l//$tmp\//}"
done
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
