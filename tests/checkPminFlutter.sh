#!/bin/bash
# The growth rates docs/validation/hydrostatic.md ("A seed for the periodic column") and
# tutorials/fvp/hydrostaticTank/pminFlutter.py's docstring quote, recomputed: the triangular
# lattice flutters under pmin at 0.18 sqrt(g/dl) and is neutral under pmin_corrected; the square
# lattice diverges at 0.81 sqrt(g/dl) under both.
set -u
script="$1/tutorials/fvp/hydrostaticTank/pminFlutter.py"
status=0
expect() { # lattice gradient expected-substring...
    local out lattice=$1 gradient=$2 want
    shift 2
    out=$(/usr/bin/python3 "$script" --lattice "$lattice" --gradient "$gradient" 2>&1 | tail -n 1)
    for want in "$@"; do
        if [[ "$out" == *"$want"* ]]; then
            echo "ok: $lattice $gradient ('$want'): $out"
        else
            echo "FAIL: $lattice $gradient: expected '$want', got: $out"
            status=1
        fi
    done
}
expect triangular pmin "largest growth rate 0.18" "flutter"
expect triangular pmin_corrected "no growing mode"
expect square pmin "largest growth rate 0.80"
expect square pmin_corrected "largest growth rate 0.80"
exit $status
