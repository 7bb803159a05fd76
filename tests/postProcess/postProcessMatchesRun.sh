#!/bin/bash
# fvpPostProcess and centroidProbe on the saved times of short runs: the post-processed series
# equal the run's own at the same times, to the printed precision, for the centroid (DEM:
# 2 layers of tutorials/dem/cylinderCollapse) and three fluid function objects (FVP:
# tutorials/fvp/hydrostaticTank at dl = 2 mm); the output rule (postProcessing/<name>/<first
# time>/, no overwrite) and the refusals of objects that need solver state.
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
here="$(cd "$(dirname "$0")" && pwd)"
work=$(mktemp -d /tmp/openfvp-postprocess-XXXXXX)
trap 'rm -rf "$work"' EXIT
export OMP_NUM_THREADS=1
compare() { /usr/bin/python3 "$here/compareSeries.py" "$@"; }
fail() { echo "FAIL: $*" >&2; exit 1; }
# expectFailure <exit code> <regex> <command...>: the command fails with that code and says so.
expectFailure() {
    local code=$1 regex=$2; shift 2
    local rc=0
    "$@" > "$work/out.txt" 2>&1 || rc=$?
    cat "$work/out.txt"
    [ "$rc" -eq "$code" ] || fail "'$*' exited $rc, expected $code"
    grep -Eq "$regex" "$work/out.txt" || fail "'$*' does not say: $regex"
}

# -- DEM: the centroid (eq. 48) ----------------------------------------------------------------
dem=$work/dem
cp -r "$root/tutorials/dem/cylinderCollapse" "$dem"
cd "$dem"
sed -i "s/^      layers: .*/      layers: 2/" system/particleGenDict.yaml
sed -i -e "s/^endTime: .*/endTime: -0.98/" -e "s/^writeInterval: .*/writeInterval: 0.005/" \
    -e "/^  vtk:/,\$d" system/controlDict.yaml
particleGen > log.particleGen
demFlow > log.demFlow
ls -d -- -1 -0.995 -0.99 -0.985 -0.98 > /dev/null

# Every time from the start: the run's own output is there, so nothing is written.
before=$(find postProcessing -type f | sort | xargs md5sum)
expectFailure 2 "output directories .*postProcessing/centroid/-1.* exist already" fvpPostProcess
[ "$before" = "$(find postProcessing -type f | sort | xargs md5sum)" ] || fail "refusal wrote"

# From the second time: postProcessing/<name>/-0.995/, beside the run's -1/.
fvpPostProcess --time -0.995: | tee log.fvpPostProcess
grep -q "Skipped arrival (wallArrival): the arrival is detected after every DEM sub-step" log.fvpPostProcess
grep -q "Skipped overlap (overlapStats)" log.fvpPostProcess
compare postProcessing/centroid/-1/centroid.dat postProcessing/centroid/-0.995/centroid.dat 4
compare postProcessing/energy/-1/kineticEnergy.dat postProcessing/energy/-0.995/kineticEnergy.dat 2
[ "$(grep -vc '^#' postProcessing/centroid/-0.995/centroid.dat)" -eq 4 ] || fail "centroid: not 4 times"

# centroidProbe: the controlDict's centroid entry, or one given by --length.
centroidProbe --latestTime --overwrite | tee log.centroidProbe
compare postProcessing/centroid/-1/centroid.dat postProcessing/centroid/-0.98/centroid.dat
centroidProbe --time -0.99,-0.98 --length 0.26 --overwrite > log.centroidProbe2
compare postProcessing/centroid/-1/centroid.dat postProcessing/centroid/-0.99/centroid.dat 2
centroidProbe --time -0.99 --length 0.13 --overwrite > log.centroidProbe3
awk '!/^#/ {print $2}' postProcessing/centroid/-0.99/centroid.dat > half.txt
awk '$1 == "-0.99" {printf "%.12g\n", 2 * $2}' postProcessing/centroid/-1/centroid.dat > full.txt
[ "$(awk '{printf "%.12g\n", $1}' half.txt)" = "$(cat full.txt)" ] || fail "centroid with L/2 is not twice"

# Objects that need solver state are refused by name; so are unknown names.
expectFailure 2 "'overlap' \(overlapStats\) cannot run on saved time directories" \
    fvpPostProcess --func overlap --time -0.98
expectFailure 2 "unknown function object 'centriod'.*Did you mean 'centroid'" \
    fvpPostProcess --func centriod

# -- FVP: pressure probes, fluid statistics, a surface elevation ---------------------------------
fvp=$work/fvp
cp -r "$root/tutorials/fvp/hydrostaticTank" "$fvp"
cd "$fvp"
sed -i "s/^spacing: .*/spacing: 2.0e-3/" system/particleGenDict.yaml
sed -i -e "s/^endTime: .*/endTime: 0.01/" -e "s/writeInterval: 0.005\$/writeInterval: 0.0025/" \
    -e "s/^writeInterval: .*/writeInterval: 0.0025/" -e "/^  vtk:/,\$d" system/controlDict.yaml
particleGen > log.particleGen
fvpFlow > log.fvpFlow
fvpPostProcess --time 0.0025: | tee log.fvpPostProcess
grep -q "Skipped walls (wallForces): the forces are summed over the pair terms" log.fvpPostProcess
compare postProcessing/bottom/0/pressureProbes.dat postProcessing/bottom/0.0025/pressureProbes.dat 4
compare postProcessing/fluid/0/fluidStatistics.dat postProcessing/fluid/0.0025/fluidStatistics.dat 4
# A type that is not in controlDict, with coefficients from the command line.
fvpPostProcess --func surfaceElevation --coeffs '{points: [0.03], bulkFraction: 0.5}' --latestTime
elevation=$(awk '!/^#/ {print $2}' postProcessing/surfaceElevation/0.01/surfaceElevation.dat)
/usr/bin/python3 -c "import sys; e = float('$elevation'); sys.exit(0 if abs(e - 0.12) < 2.0e-3 else 1)" ||
    fail "surface elevation $elevation m, expected 0.12 m (the still depth) within dl"

# -- bad input -----------------------------------------------------------------------------------
mkdir -p "$work/empty/system"
cp system/controlDict.yaml "$work/empty/system/"
expectFailure 2 "no time directories with state files" fvpPostProcess --case "$work/empty"
expectFailure 2 "no time directory '0.5'" fvpPostProcess --time 0.5
expectFailure 2 "no time directory in the range 2:3" fvpPostProcess --time 2:3
echo "postProcess test: OK"
