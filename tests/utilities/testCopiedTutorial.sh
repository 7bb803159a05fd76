#!/bin/bash
# A tutorial copied out of the source tree, as a user does (cp -r, no links back): its Allrun
# finds etc/RunFunctions through OPENFVP_ETC, its Python helper finds fvpDatLib through the
# PYTHONPATH that RunFunctions exports, and it writes its results; without OPENFVP_ETC the
# Allrun stops at once with a message that names the variable, and leaves the case untouched.
#   testCopiedTutorial.sh <source root>
set -uo pipefail
root=$(cd "$1" && pwd)
work=$(mktemp -d /tmp/openfvp-copiedTutorial-XXXXXX)
trap 'rm -rf "$work"' EXIT
failures=0
fail() { echo "testCopiedTutorial: FAIL: $*"; failures=$((failures + 1)); }

cp -r "$root/tutorials/fvp/hydrostaticTank" "$work/tank"
cd "$work/tank"
before=$(ls -A | sort)
if (env -u OPENFVP_ETC ./Allrun > log.noEtc 2>&1); then
    fail "Allrun without OPENFVP_ETC succeeded outside the source tree"
fi
grep -q "set OPENFVP_ETC" log.noEtc || fail "the message does not name OPENFVP_ETC: $(cat log.noEtc)"
rm log.noEtc
[ "$(ls -A | sort)" = "$before" ] || fail "the failed Allrun changed the case: $(ls -A)"

# A short coarse run (particleGen, checkCase, fvpFlow, checkHydrostatic.py; no frames).
if ! OPENFVP_ETC="$root/etc" OPENFVP_RENDER=off SPACING=2.0e-3 END_TIME=0.002 ./Allrun > log.Allrun 2>&1; then
    fail "Allrun with OPENFVP_ETC failed: $(tail -5 log.Allrun)"
fi
for f in log.particleGen log.fvpFlow results.md; do
    [ -s "$f" ] || fail "$f missing after Allrun"
done
grep -q "bottom pressure" results.md 2>/dev/null || fail "results.md has no table"

[ "$failures" -eq 0 ] && echo "testCopiedTutorial: all checks passed"
exit "$failures"
