#!/bin/bash
# The scripts of bin/ answer --help and -h with their usage (exit 0), and an unknown option with
# a usage error (exit 2): fvpPlot, fvpEnsemble, fvpEnsembleReduce, fvpRender.
#   testScriptHelp.sh <source root>
set -uo pipefail
bin=$(cd "$1/bin" && pwd)
failures=0
for s in fvpPlot fvpEnsemble fvpEnsembleReduce fvpRender; do
    for opt in --help -h; do
        out=$("$bin/$s" "$opt" 2>&1); rc=$?
        if [ "$rc" -ne 0 ] || ! grep -qi "usage\|$s -n" <<<"$out"; then
            echo "testScriptHelp: FAIL: $s $opt exited with $rc:"; echo "$out" | head -5
            failures=$((failures + 1))
        else
            echo "  ok: $s $opt"
        fi
    done
    out=$("$bin/$s" --no-such-option 2>&1); rc=$?
    if [ "$rc" -ne 2 ] || ! grep -qi "usage" <<<"$out"; then
        echo "testScriptHelp: FAIL: $s --no-such-option exited with $rc (expected 2 and a usage line):"
        echo "$out" | head -5
        failures=$((failures + 1))
    else
        echo "  ok: $s --no-such-option (exit 2)"
    fi
done
[ "$failures" -eq 0 ] || { echo "testScriptHelp: $failures check(s) failed"; exit 1; }
echo "testScriptHelp: OK"
