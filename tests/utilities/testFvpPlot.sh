#!/bin/bash
# bin/fvpPlot (matplotlib), in a scratch directory:
#  (a) a .dat written by real function objects (kineticEnergy and centroid of a short demFlow run
#      of two colliding discs) is plotted: the PNG is a valid PNG of the expected size with
#      drawn (non-white) and coloured (the line) pixels, for every column and for a chosen
#      column (-c) of two files on one plot; an unknown column is an error naming it;
#  (b) --live 0.2 started before the file exists waits for it (saying so once), skips redraws
#      that fail (a header being written, a row that is not numbers) without exiting, leaves out
#      a half-written last row, and redraws again once the file is whole: the PNG's modification
#      time changes at every stage, and the process is still running when it is killed by PID.
# Exit 77 (ctest SKIP_RETURN_CODE) without Debian's matplotlib.
#   testFvpPlot.sh <source root> <bin dir>
set -euo pipefail
root=$(cd "$1" && pwd); bin=$(cd "$2" && pwd)
py=/usr/bin/python3
"$py" -c 'import matplotlib, numpy' 2>/dev/null || {
    echo "testFvpPlot: SKIP: $py has no matplotlib/numpy (Debian python3-matplotlib)"
    exit 77
}
export PATH="$bin:$PATH" OMP_NUM_THREADS=1
plot=$root/bin/fvpPlot
work=$(mktemp -d /tmp/openfvp-fvpPlot-XXXXXX)
pid=""
cleanup() {
    [ -n "$pid" ] && kill "$pid" 2>/dev/null
    rm -rf "$work"
}
trap cleanup EXIT
fail() { echo "testFvpPlot: FAIL: $*"; exit 1; }

# checkPng <file>...: each a PNG (signature) of 840 x 540 pixels (fvpPlot's 7 x 4.5 in at
# 120 dpi) with drawn (non-white) pixels and coloured ones (the plotted lines are not grey).
checkPng() {
    "$py" - "$@" <<'EOF'
import sys
import matplotlib.image as mpimg
import numpy as np
w, h = 840, 540
for path in sys.argv[1:]:
    with open(path, "rb") as f:
        if f.read(8) != b"\x89PNG\r\n\x1a\n":
            sys.exit(f"{path}: not a PNG (no PNG signature)")
    img = mpimg.imread(path)
    if img.shape[:2] != (h, w):
        sys.exit(f"{path}: {img.shape[1]} x {img.shape[0]} pixels, expected {w} x {h}")
    rgb = img[:, :, :3]
    drawn = np.mean(np.any(rgb < 0.95, axis=2))                # axes, text, grid, lines
    colour = np.mean(rgb.max(axis=2) - rgb.min(axis=2) > 0.3)  # the plotted lines
    print(f"{path}: {w} x {h}, {100 * drawn:.1f} % drawn, {100 * colour:.2f} % coloured")
    if drawn < 0.01:
        sys.exit(f"{path}: almost blank ({100 * drawn:.2f} % non-white pixels)")
    if colour < 0.0005:
        sys.exit(f"{path}: no plotted line ({100 * colour:.3f} % coloured pixels)")
EOF
}

# -- (a) a real run's series -------------------------------------------------------------------
case=$work/collision
mkdir -p "$case/system" "$case/constant"
cat >"$case/system/particleGenDict.yaml" <<'EOF'
startTime: 0
domain: { min: [-0.05, -0.05], max: [0.05, 0.05] }
generators:
  left:  { type: disc, disc: { centre: [-0.00505, 0], diameter: 0.01, velocity: [0.5, 0] } }
  right: { type: disc, disc: { centre: [0.00505, 0], diameter: 0.01, velocity: [-0.5, 0] } }
EOF
cat >"$case/constant/demProperties.yaml" <<'EOF'
deltaT: 1.0e-6
gravity: [0, 0]
domain: { min: [-0.05, -0.05], max: [0.05, 0.05] }
bodies: { density: [2700] }
contact:
  normal: { type: linearSpring, linearSpring: { stepsPerPeriod: 100 } }
  damping: { type: restitution, restitution: { coefficient: 0.5 } }
  tangential: { type: none }
EOF
cat >"$case/system/controlDict.yaml" <<'EOF'
solver: demFlow
endTime: 4.0e-4
deltaT: 1.0e-5
maxDeltaT: 1.0e-5
writeControl: adjustableRunTime
writeInterval: 4.0e-4
functions:
  energy: { type: kineticEnergy, writeControl: timeStep, writeInterval: 1 }
  centre: { type: centroid, writeControl: timeStep, writeInterval: 1, centroid: { length: 0.1 } }
EOF
(cd "$case" && particleGen >log.particleGen 2>&1 && demFlow >log.demFlow 2>&1) ||
    { tail -20 "$case"/log.*; fail "the demFlow run failed"; }
energy=$case/postProcessing/energy/0/kineticEnergy.dat
centre=$case/postProcessing/centre/0/centroid.dat
[ -f "$energy" ] && [ -f "$centre" ] || fail "the run wrote no kineticEnergy.dat/centroid.dat"
rows=$(grep -vc '^#' "$energy")
[ "$rows" -ge 20 ] || fail "kineticEnergy.dat has $rows rows"

"$plot" "$energy" | tee "$work/out"
grep -qx "fvpPlot: wrote ${energy%.dat}.png" "$work/out" || fail "fvpPlot did not say where it wrote"
col=$(sed -n 's/^# *Time \[s\] \{2,\}\([^ []*\).*/\1/p' "$centre")
[ -n "$col" ] || fail "no first column name in the header of $centre"
"$plot" "$centre" "$centre" -c "$col" -l a -l b -t "$col" -o "$work/two.png" >/dev/null
checkPng "${energy%.dat}.png" "$work/two.png" || fail "the plots of the run's series"
if "$plot" "$energy" -c noSuchColumn -o "$work/bad.png" >"$work/out" 2>&1; then
    fail "an unknown column was accepted"
fi
grep -q "no column 'noSuchColumn' in .*kineticEnergy.dat" "$work/out" && grep -q "fix: .*use one of the columns" "$work/out" || { cat "$work/out"; fail "the message for an unknown column"; }
[ ! -e "$work/bad.png" ] || fail "a PNG was written for an unknown column"

# -- (b) --live -------------------------------------------------------------------------------
live=$work/live/postProcessing/energy/0/kineticEnergy.dat
png=$work/live.png
mkdir -p "$work/live"
"$plot" "$live" --live 0.2 -o "$png" >"$work/live.out" 2>&1 &
pid=$!
mtime() { if [ -f "$png" ]; then date -r "$png" +%s%N; else echo 0; fi; }
running() { kill -0 "$pid" 2>/dev/null || { cat "$work/live.out"; fail "fvpPlot --live exited $1"; }; }
# waitFor <what> <command...>: poll the command for up to 15 s
waitFor() {
    local what=$1 i; shift
    for i in $(seq 150); do
        "$@" && return 0
        running "while waiting for $what"
        sleep 0.1
    done
    cat "$work/live.out"; fail "timed out waiting for $what"
}
newPng() { [ "$(mtime)" != "$1" ]; }
said() { grep -q "$1" "$work/live.out"; }

waitFor "the waiting message" said "^fvpPlot: waiting for '$live'"
sleep 0.6                                      # three intervals without the file
running "before the file existed"
[ "$(grep -c "waiting for" "$work/live.out")" -eq 1 ] || { cat "$work/live.out"; fail "the waiting message is repeated"; }
[ ! -e "$png" ] || fail "a PNG was written before the file existed"

mkdir -p "$(dirname "$live")"
printf '# Kinetic energy of the bodies\n# Ti' >"$live"   # the header being written
waitFor "a skipped redraw (no header yet)" said "^fvpPlot: skipped a redraw (.*no '# Time \[s\] ...' header"
[ ! -e "$png" ] || fail "a PNG was written from a file without a header"

head -n 12 "$energy" >"$live"
waitFor "the first PNG" newPng 0
m1=$(mtime)
tail -n +13 "$energy" | head -n 5 >>"$live"
waitFor "a redraw after appending rows" newPng "$m1"
m2=$(mtime)
# half of the next row, without its newline: left out of the plot, the redraws go on
printf '%s' "$(tail -n +18 "$energy" | head -n 1 | cut -c1-20)" >>"$live"
waitFor "a redraw with a half-written last row" newPng "$m2"
running "on a half-written row"
printf '%s\n' "$(tail -n +18 "$energy" | head -n 1 | cut -c21-)" >>"$live"  # the row completed
echo "  0.001  oops" >>"$live"                   # a broken row: every redraw fails now
waitFor "a skipped redraw (a broken row)" said "^fvpPlot: skipped a redraw (.*not a row of numbers"
sleep 0.6
running "on a broken row"
head -n 20 "$energy" >"$live.new" && mv "$live.new" "$live"   # repaired
m4=$(mtime)
waitFor "a redraw after the repair" newPng "$m4"
running "after the repair"
checkPng "$png" || fail "the live plot after the repair"
kill "$pid"
wait "$pid" 2>/dev/null || true
pid=""
echo "--- fvpPlot --live output"
cat "$work/live.out"
[ "$(grep -c "^fvpPlot: wrote $png" "$work/live.out")" -eq 2 ] ||
    fail "--live should say 'wrote' for its first PNG and the first after the broken row only"
echo "testFvpPlot: OK"
