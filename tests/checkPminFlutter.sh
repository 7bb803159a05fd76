#!/bin/bash
# The growth rates docs/validation/hydrostatic.md ("The flutter of the pmin gradient") and
# tutorials/fvp/hydrostaticTank/pminFlutter.py's docstring quote, recomputed: the triangular
# lattice flutters under pmin at 0.18 sqrt(g/dl) and is neutral under pmin_corrected; the square
# lattice diverges at 0.81 sqrt(g/dl) under both.
set -u
script="$1/tutorials/fvp/hydrostaticTank/pminFlutter.py"
status=0
expect() { # lattice gradient expected-substring
    local out
    out=$(/usr/bin/python3 "$script" --lattice "$1" --gradient "$2" 2>&1 | tail -n 1)
    if [[ "$out" == *"$3"* ]]; then
        echo "ok: $1 $2: $out"
    else
        echo "FAIL: $1 $2: expected '$3', got: $out"
        status=1
    fi
}
expect triangular pmin "largest growth rate 0.18"
expect triangular pmin "flutter"
expect triangular pmin_corrected "no growing mode"
expect square pmin "largest growth rate 0.80"
expect square pmin_corrected "largest growth rate 0.80"
exit $status
