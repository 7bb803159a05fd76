#!/bin/bash
# etc/RunFunctions and etc/CleanFunctions, with a fake application (a script on PATH) instead of
# a solver: runApplication writes log.<app>, skips an application whose log exists (and says so),
# runs it again with -o, names the log with -s, reports a failure with the application's exit
# code; getApplication reads the solver of system/controlDict.yaml (both spellings) and fails
# without one; cleanCase removes the time directories, postProcessing/, VTK/, render/, crash/,
# logs and plots and keeps system/, constant/ and everything else; cleanSubCases removes
# generated case directories and refuses case input.
#   testRunFunctions.sh <source root>
set -uo pipefail
root=$(cd "$1" && pwd)
work=$(mktemp -d /tmp/openfvp-runFunctions-XXXXXX)
trap 'rm -rf "$work"' EXIT
failures=0
fail() { echo "testRunFunctions: FAIL: $*"; failures=$((failures + 1)); }
check() { # check <description> <command...>: the command must succeed
    local what=$1; shift
    if "$@"; then echo "  ok: $what"; else fail "$what"; fi
}

# The fake application: appends its arguments to calls.txt, prints them, exits with $FAKE_EXIT.
mkdir -p "$work/bin"
cat >"$work/bin/fakeApp" <<'EOF'
#!/bin/bash
echo "fakeApp called with: $*" | tee -a calls.txt
echo "fakeApp on stderr" >&2
exit "${FAKE_EXIT:-0}"
EOF
chmod +x "$work/bin/fakeApp"
export PATH="$work/bin:$PATH"
. "$root/etc/RunFunctions"
. "$root/etc/CleanFunctions"

case=$work/case
mkdir -p "$case/system" "$case/constant"
cd "$case"
calls() { if [ -f calls.txt ]; then wc -l <calls.txt; else echo 0; fi; }

echo "runApplication"
out=$(runApplication fakeApp one two 2>&1); rc=$?
check "first run exits 0" [ "$rc" -eq 0 ]
check "first run says it runs" grep -q "^Running fakeApp on $case\$" <<<"$out"
check "first run writes log.fakeApp with stdout and stderr" \
    grep -qx "fakeApp called with: one two" log.fakeApp
check "log.fakeApp holds stderr too" grep -qx "fakeApp on stderr" log.fakeApp
check "the application ran once" [ "$(calls)" -eq 1 ]

cp log.fakeApp "$work/log.before"
out=$(runApplication fakeApp three 2>&1); rc=$?
check "second run (log exists) exits 0" [ "$rc" -eq 0 ]
check "second run says it skips and how to run again" \
    grep -q "^fakeApp already run on $case: remove log.fakeApp to run again\$" <<<"$out"
check "second run did not run the application" [ "$(calls)" -eq 1 ]
check "second run left log.fakeApp alone" cmp -s log.fakeApp "$work/log.before"

out=$(runApplication -o fakeApp four 2>&1); rc=$?
check "-o exits 0" [ "$rc" -eq 0 ]
check "-o ran the application again" [ "$(calls)" -eq 2 ]
check "-o rewrote log.fakeApp" grep -qx "fakeApp called with: four" log.fakeApp
check "-o: the old log's output is gone" eval '! grep -q "one two" log.fakeApp'

out=$(runApplication -s second fakeApp five 2>&1); rc=$?
check "-s second writes log.fakeApp.second" grep -qx "fakeApp called with: five" log.fakeApp.second
check "-s ran the application" [ "$(calls)" -eq 3 ]

out=$(FAKE_EXIT=3 runApplication -s failing fakeApp six 2>&1); rc=$?
check "a failing application's exit code is returned (3)" [ "$rc" -eq 3 ]
check "a failure is reported with the log's last lines" \
    grep -q "^fakeApp failed (exit 3); last lines of log.fakeApp.failing:" <<<"$out"
check "the report shows the log" grep -qx "fakeApp called with: six" <<<"$out"

echo "getApplication"
printf 'solver: fakeApp   # the module\nendTime: 1\n' >system/controlDict.yaml
check "solver: fakeApp" [ "$(getApplication)" = fakeApp ]
printf 'solver: { type: fvpFlow }\nendTime: 1\n' >system/controlDict.yaml
check "solver: { type: fvpFlow }" [ "$(getApplication)" = fvpFlow ]
printf 'solver:\n  type: demFlow\nendTime: 1\n' >system/controlDict.yaml
check "solver: block with type: demFlow" [ "$(getApplication)" = demFlow ]
printf 'endTime: 1\n' >system/controlDict.yaml
out=$(getApplication 2>&1); rc=$?
check "no solver: fails" [ "$rc" -ne 0 ]
check "no solver: says so" grep -q "getApplication: no 'solver:' in system/controlDict.yaml" <<<"$out"
printf 'solver: fvpDemFlow\n' >system/controlDict.yaml
check "without fvpDictionary (the sed fallback)" \
    [ "$(fvpDictionary() { return 127; }; getApplication)" = fvpDemFlow ]

echo "cleanCase"
rm -f calls.txt
mkdir -p -- 0 -1 0.05 1e-05 1.5 0.orig postProcessing/energy/0 VTK render crash/0.1 template/system \
    .0.2.writing .0.3.purging
touch 0/state.fvp 0.05/state.fvp postProcessing/energy/0/kineticEnergy.dat VTK/case.pvd \
    render/a.png crash/0.1/state.fvp log.particleGen plot.png results.md notes.txt Allrun Allclean \
    constant/fvpProperties.yaml 0.orig/state.fvp template/system/controlDict.yaml
cleanCase
for gone in 0 -1 0.05 1e-05 1.5 postProcessing VTK render crash log.particleGen log.fakeApp \
    log.fakeApp.second plot.png .0.2.writing .0.3.purging; do
    check "cleanCase removed $gone" [ ! -e "$gone" ]
done
for kept in system/controlDict.yaml constant/fvpProperties.yaml Allrun Allclean results.md \
    notes.txt 0.orig/state.fvp template/system/controlDict.yaml; do
    check "cleanCase kept $kept" [ -e "$kept" ]
done

echo "cleanSubCases"
mkdir -p mm2-20/system mm2-40/constant h48
cleanSubCases mm2-* h[0-9]* ko-*
for gone in mm2-20 mm2-40 h48; do
    check "cleanSubCases removed $gone (ko-* matched nothing)" [ ! -e "$gone" ]
done
mkdir -p 0.5
for refused in system constant template 0.5; do
    out=$(cleanSubCases "$refused" 2>&1); rc=$?
    check "cleanSubCases refuses $refused (exit $rc)" [ "$rc" -ne 0 ]
    check "cleanSubCases kept $refused" [ -d "$refused" ]
    check "cleanSubCases says why it refuses $refused" grep -q "^cleanSubCases: refusing" <<<"$out"
done

# Every tutorial's Allclean uses CleanFunctions, and every Allrun runs the solver of its
# controlDict (getApplication), not a name typed in the script.
echo "tutorials"
for t in "$root"/tutorials/*/*/; do
    n=${t#"$root"/tutorials/}
    check "${n%/}/Allclean sources CleanFunctions" \
        grep -q '^\. .*etc}\{0,1\}/CleanFunctions"\{0,1\}\( || .*\)\{0,1\}$' "$t/Allclean"
    check "${n%/}/Allrun runs \$(getApplication)" \
        eval "! grep -Eq 'runApplication +\"?(fvpFlow|demFlow|fvpDemFlow|fvpRun)' '$t/Allrun'"
done

if [ "$failures" -gt 0 ]; then
    echo "testRunFunctions: $failures check(s) failed"
    exit 1
fi
echo "testRunFunctions: OK"
