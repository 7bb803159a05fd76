# Sourced by the FVP benchmarks (runFvpDamBreak.sh, runScaling.sh): one place that turns the
# template bench/fvpDamBreak into a case.
#
#   makeDamBreakCase <dir> <dl> <pressure solver> <pressure coefficients> <viscous solver> <steps>
#
# <pressure coefficients> is a YAML flow map for the pressure solver's block ("" for none, e.g.
# "{ blocks: 2 }"); the viscous system is solved to 1e-10 (METHOD §4.3). Needs $root and $bin.
makeDamBreakCase() {
    local dir=$1 dl=$2 solver=$3 coeffs=$4 viscous=$5 steps=$6
    rm -rf "$dir"
    cp -r "$root/bench/fvpDamBreak" "$dir"
    sed -i "s/@DL@/$dl/" "$dir/system/particleGenDict.yaml"
    if [ -n "$coeffs" ]; then coeffs=", $solver: $coeffs"; fi
    sed -i "s/@SOLVER@/$solver$coeffs/; s/@VISCOUS@/$viscous/g" "$dir/system/fvpSolution.yaml"
    sed -i "s/@END@/$(awk -v s="$steps" 'BEGIN{printf "%.10g", s*1e-4}')/" \
        "$dir/system/controlDict.yaml"
    "$bin/particleGen" -c "$dir" > "$dir/log.particleGen"
}
