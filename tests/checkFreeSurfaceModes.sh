#!/bin/bash
# The free-surface growth rates docs/validation/hydrostatic.md ("The free-surface mode") and
# tutorials/fvp/hydrostaticTank/freeSurfaceModes.py's docstring quote, recomputed (--nx 10
# --ny 20, blend): pmin 0.090 sqrt(g/dl) = 6.3 1/s, pmin_corrected 0.109 = 7.7 1/s, both modes in
# the top two rows (the largest row displacement, 1.00, in row 0 or 1 from the top).
set -u
script="$1/tutorials/fvp/hydrostaticTank/freeSurfaceModes.py"
status=0
expect() { # gradient rate-substring top-rows-pattern
    local out gradient=$1 rate=$2 rows=$3
    out=$(/usr/bin/python3 "$script" --gradient "$gradient" 2>&1)
    if [[ "$out" == *"largest growth rate $rate"* && "$out" =~ $rows ]]; then
        echo "ok: $gradient: $(echo "$out" | tail -n 2 | tr '\n' ' ')"
    else
        echo "FAIL: $gradient: expected a rate '$rate' with a mode matching '$rows', got: $out"
        status=1
    fi
}
expect pmin "0.089" "from the top: 1\.00 "
expect pmin_corrected "0.109" "from the top: [0-9.]+ 1\.00 "
exit $status
