#!/bin/bash
# bin/fvpEnsemble reports members that fail: a copy of tutorials/dem/cylinderCollapse whose
# contact law is unknown to the solver (particleGen still succeeds) must end with exit 1 and
# name every failed member; the same case with a valid law and a few steps must succeed.
#   testEnsembleFailure.sh <source root> <bin dir>
set -euo pipefail
root=$1
export PATH="$2:$root/bin:$PATH"
work=$(mktemp -d /tmp/openfvp-ensemble-XXXXXX)
trap 'rm -rf "$work"' EXIT
fail() { echo "testEnsembleFailure: FAIL: $*"; exit 1; }

case=$work/case
mkdir -p "$case"
cp -r "$root/tutorials/dem/cylinderCollapse/system" "$root/tutorials/dem/cylinderCollapse/constant" "$case/"
grep -rl "@[A-Z_]*@" "$case" >/dev/null 2>&1 && fail "the tutorial's dictionaries have placeholders: adapt the test"
fvpDictionary "$case/system/controlDict.yaml" endTime --set -0.9999 > /dev/null

# A valid ensemble of two short members succeeds.
fvpEnsemble -n 2 -a 1e-8 -o "$work/good" "$case" > "$work/good.out" 2>&1 ||
    { cat "$work/good.out"; fail "a valid ensemble failed"; }
grep -q "fvpEnsemble: 2 members in" "$work/good.out" || { cat "$work/good.out"; fail "no summary line"; }

# An unknown contact-law model: the solver refuses it in every member.
sed -i '0,/type: *[A-Za-z]*Spring/s//type: noSuchSpring/' "$case/constant/demProperties.yaml"
grep -q noSuchSpring "$case/constant/demProperties.yaml" || fail "could not break the contact law"
if fvpEnsemble -n 3 -a 1e-8 -o "$work/bad" "$case" > "$work/bad.out" 2>&1; then
    cat "$work/bad.out"; fail "an ensemble whose members all fail exited 0"
fi
grep -q "3 of 3 members failed: member1 member2 member3" "$work/bad.out" ||
    { cat "$work/bad.out"; fail "the failed members are not named"; }
echo "testEnsembleFailure: OK"
