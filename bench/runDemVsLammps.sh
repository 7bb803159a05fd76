#!/bin/bash
# demFlow against LAMMPS, side by side, on the 12-layer cylinder collapse
# (tutorials/dem/cylinderCollapse; docs/performance.md, "DEM: demFlow against LAMMPS").
#
#   bench/runDemVsLammps.sh
#
# Environment (all optional):
#   BIN=<repo>/build/bin   OpenFVP binaries (particleGen, demFlow), Release build
#   LMP=lmp                LAMMPS executable (Debian package lammps: /usr/bin/lmp)
#   RUNS=5                 timed repetitions of every configuration; the table gives medians
#   WORK=/tmp/demVsLammps  scratch directory (emptied first)
#   REDUCE=0               1: only redo the table from the runs already in $WORK
#   FORCED=0               1: also one run of demFlow with 2 threads and parallelThreshold 0
#                          (slow: an OpenMP fork/join per loop and DEM step, see performance.md)
#
# Timed configurations, interleaved within every repetition so that load from other jobs on
# the machine hits all of them alike:
#   ours1   demFlow, OMP_NUM_THREADS=1
#   lammps  LAMMPS serial (lmp without mpirun, OMP_NUM_THREADS=1), bench/lammps/in.cylinderCollapse
#   ours2   demFlow, OMP_NUM_THREADS=2 (parallelThreshold 256 > 66 bodies: serial loops)
# and single runs for the accuracy comparison:
#   lammpsPairWalls  LAMMPS with the pair's damping coefficient also on the walls
#   oursWrites       demFlow with the tutorial's writeInterval 0.1 (instead of 0.5): the same
#                    physics, different round-off (driver steps cut at other write times), as
#                    a yardstick for how far a single run is reproducible at all
#   ours2forced      (FORCED=1) demFlow, 2 threads, search.parallelThreshold 0
#
# Both codes run the same 2.5e6 steps of 1e-6 s (1e6 settling with the plate from t = -1 s,
# 1.5e6 collapse) with output reduced to the centroid every 5 ms, the right-wall arrival and a
# contact count every 10 ms. Times are those of the whole process (/usr/bin/time: wall, user,
# sys). Results: $WORK/results.md (also printed), logs in $WORK/<config>/run<k>/.
set -euo pipefail

ROOT="$(cd "$(dirname "$0")/.." && pwd)"
BIN="${BIN:-$ROOT/build/bin}"
LMP="${LMP:-$(command -v lmp || command -v lmp_serial || command -v lmp_stable || true)}"
RUNS="${RUNS:-5}"
WORK="${WORK:-/tmp/demVsLammps}"
FORCED="${FORCED:-0}"
REDUCE="${REDUCE:-0}"
LAYERS=12
CASE="$ROOT/tutorials/dem/cylinderCollapse"
LMPIN="$ROOT/bench/lammps/in.cylinderCollapse"

for exe in "$BIN/particleGen" "$BIN/demFlow"; do
    [ -x "$exe" ] || { echo "runDemVsLammps: no $exe (set BIN to the build's bin/)" >&2; exit 1; }
done
[ -n "$LMP" ] && [ -x "$(command -v "$LMP")" ] ||
    { echo "runDemVsLammps: no LAMMPS executable (apt-get install lammps, or set LMP)" >&2; exit 1; }
[ -x /usr/bin/time ] || { echo "runDemVsLammps: needs /usr/bin/time (apt-get install time)" >&2; exit 1; }

configs=(ours1 lammps ours2)
extras=(lammpsPairWalls oursWrites)
[ "$FORCED" = 1 ] && extras+=(ours2forced)

if [ "$REDUCE" != 1 ]; then
rm -rf "$WORK"
mkdir -p "$WORK"

# ---- our case: the tutorial's system/ and constant/, 12 layers, output reduced ----------------
template="$WORK/template"
mkdir -p "$template"
cp -r "$CASE/system" "$CASE/constant" "$template/"
sed -i "s/^      layers: .*/      layers: $LAYERS/" "$template/system/particleGenDict.yaml"
cat > "$template/system/controlDict.yaml" <<'EOF'
# bench/runDemVsLammps.sh: the tutorial's run with output reduced to what the comparison needs
solver: demFlow
startFrom: latestTime
endTime: 1.5
deltaT: 1.0e-3
maxDeltaT: 1.0e-3
writeControl: adjustableRunTime
writeInterval: 0.5
logInterval: 10                 # one log line (with the contact count) every 10 ms
functions:
  centroid:
    type: centroid
    writeControl: adjustableRunTime
    writeInterval: 0.005
    centroid: { length: 0.26 }
  arrival:
    type: wallArrival
    wallArrival: { wall: right, startTime: 0 }
EOF
(cd "$template" && "$BIN/particleGen" > log.particleGen 2>&1)
forcedTemplate="$WORK/templateForced"
cp -r "$template" "$forcedTemplate"
printf 'search:\n  parallelThreshold: 0     # bench: OpenMP loops even for 66 bodies\n' \
    >> "$forcedTemplate/constant/demProperties.yaml"

writesTemplate="$WORK/templateWrites"
cp -r "$template" "$writesTemplate"
sed -i 's/^writeInterval: 0.5/writeInterval: 0.1/' "$writesTemplate/system/controlDict.yaml"

runOne() { # config run-index
    local cfg=$1 k=$2 dir="$WORK/$1/run$2"
    mkdir -p "$WORK/$cfg"
    case $cfg in
        ours1 | ours2 | ours2forced | oursWrites)
            case $cfg in
                ours2forced) cp -r "$forcedTemplate" "$dir" ;;
                oursWrites) cp -r "$writesTemplate" "$dir" ;;
                *) cp -r "$template" "$dir" ;;
            esac
            local threads=1
            case $cfg in ours2 | ours2forced) threads=2 ;; esac
            (cd "$dir" && OMP_NUM_THREADS=$threads /usr/bin/time -f "%e %U %S" -o time.txt \
                "$BIN/demFlow" > log.demFlow 2>&1)
            ;;
        lammps | lammpsPairWalls)
            mkdir -p "$dir"
            local wd=matched
            [ "$cfg" = lammps ] || wd=pair
            (cd "$dir" && OMP_NUM_THREADS=1 /usr/bin/time -f "%e %U %S" -o time.txt \
                "$LMP" -in "$LMPIN" -var layers $LAYERS -var walldamping $wd -var out . \
                -log log.lammps -screen none)
            ;;
    esac
    echo "  $cfg run $k: $(cut -d' ' -f1 "$dir/time.txt") s wall"
}

echo "demFlow: $BIN/demFlow;  LAMMPS: $(command -v "$LMP");  $RUNS runs each, in $WORK"
for ((k = 1; k <= RUNS; ++k)); do
    for cfg in "${configs[@]}"; do runOne "$cfg" "$k"; done
done
for cfg in "${extras[@]}"; do runOne "$cfg" 1; done

fi

# ---- reduce: medians, rates, accuracy ---------------------------------------------------------
python3 - "$WORK" "$RUNS" "${configs[*]}" "${extras[*]}" <<'EOF'
import math, os, re, statistics, sys

work, runs = sys.argv[1], int(sys.argv[2])
configs, extras = sys.argv[3].split(), sys.argv[4].split()
N, L = 66, 0.26
label = {"ours1": "demFlow, 1 thread", "ours2": "demFlow, 2 threads",
         "ours2forced": "demFlow, 2 threads, parallelThreshold 0 (1 run)",
         "oursWrites": "demFlow, writeInterval 0.1",
         "lammps": "LAMMPS serial", "lammpsPairWalls": "LAMMPS, pair damping on walls (1 run)"}
nruns = {c: runs for c in configs}
nruns.update({c: 1 for c in extras})

def run_dir(cfg, k=1): return os.path.join(work, cfg, f"run{k}")
def is_ours(cfg): return cfg.startswith("ours")
def read(cfg, name, k=1): return open(os.path.join(run_dir(cfg, k), name)).read()

def times(cfg, k):
    wall, user, sys_ = map(float, read(cfg, "time.txt", k).split()[:3])
    return wall, user + sys_

def table(text, cols):
    for line in text.splitlines():
        if line.strip() and not line.startswith("#"):
            yield [float(line.split()[c]) for c in cols]

def centroid(cfg, k=1):
    if is_ours(cfg):
        rows = table(read(cfg, "postProcessing/centroid/-1/centroid.dat", k), (0, 1, 2))
    else:
        rows = table(read(cfg, "centroid.dat", k), (1, 2, 3))
    return {round(t, 6): (x, y) for t, x, y in rows}

def arrival(cfg):
    if is_ours(cfg):
        for (t,) in table(read(cfg, "postProcessing/arrival/-1/wallArrival.dat"), (0,)):
            return t
    else:
        for t, gap in table(read(cfg, "rightGap.dat"), (1, 2)):
            if gap <= 0.0:
                return t
    return math.nan

def mean_contacts(cfg):
    if is_ours(cfg):
        s = [(int(a), int(b)) for a, b in re.findall(r"contacts (\d+) \+ (\d+) wall", read(cfg, "log.demFlow"))]
    else:
        s = [(p, w) for step, p, w in table(read(cfg, "contacts.dat"), (0, 2, 3)) if step > 0]
    return sum(p for p, _ in s) / len(s), sum(w for _, w in s) / len(s)

def steps_and_builds(cfg):
    if is_ours(cfg):
        log = read(cfg, "log.demFlow")
        n = int(re.search(r"dem\.forces\s+\S+\s+\S+\s+(\d+)", log).group(1))
        b = int(re.search(r"dem\.search\s+\S+\s+\S+\s+(\d+)", log).group(1))
    else:
        log = read(cfg, "log.lammps")
        n = sum(map(int, re.findall(r"Loop time of \S+ on \d+ procs for (\d+) steps", log)))
        b = sum(map(int, re.findall(r"Neighbor list builds = (\d+)", log)))
    return n, b

med = {}
for cfg in configs + extras:
    w = [times(cfg, k)[0] for k in range(1, nruns[cfg] + 1)]
    c = [times(cfg, k)[1] for k in range(1, nruns[cfg] + 1)]
    med[cfg] = (statistics.median(w), statistics.median(c))
lw, lc = med["lammps"]

out = [f"12-layer cylinder collapse, {N} discs, 2.5e6 steps of 1e-6 s; medians of {runs} runs of the "
       "whole process (/usr/bin/time); ratio > 1: LAMMPS needs longer.\n",
       "| code | wall [s] | CPU user+sys [s] | LAMMPS/this (wall) | LAMMPS/this (CPU) | "
       "body-steps/s (wall) | mean contacts pairs + walls | contacts/s (wall) |",
       "|---|---:|---:|---:|---:|---:|---:|---:|"]
for cfg in configs + [c for c in extras if c in ("lammpsPairWalls", "ours2forced")]:
    w, c = med[cfg]
    n, _ = steps_and_builds(cfg)
    p, q = mean_contacts(cfg)
    out.append(f"| {label[cfg]} | {w:.2f} | {c:.2f} | {lw / w:.2f} | {lc / c:.2f} | {N * n / w:.3g} | "
               f"{p:.1f} + {q:.1f} | {(p + q) * n / w:.3g} |")
out.append("")
out.append("All runs, wall/CPU [s]: " + "; ".join(
    f"{cfg} " + ", ".join(f"{times(cfg, k)[0]:.1f}/{times(cfg, k)[1]:.1f}" for k in range(1, nruns[cfg] + 1))
    for cfg in configs + extras))
(on, ob), (ln, lb) = steps_and_builds("ours1"), steps_and_builds("lammps")
out.append(f"Steps: demFlow {on} DEM sub-steps, LAMMPS {ln}. Rebuilds of the contact candidates: "
           f"demFlow {ob}, LAMMPS {lb} neighbour-list builds.")

same = [f"{cfg} {'yes' if all(centroid(cfg, k) == centroid(cfg) for k in range(2, runs + 1)) else 'NO'}"
        for cfg in configs]
out.append("Repeated runs give the same centroid series: " + ", ".join(same) +
           f"; demFlow 2 threads = 1 thread: {'yes' if centroid('ours2') == centroid('ours1') else 'NO'}")

o, lm, lp, ow = centroid("ours1"), centroid("lammps"), centroid("lammpsPairWalls"), centroid("oursWrites")
out += ["", "Accuracy (single runs): x_aver/L and y_aver/L, the mean of the disc centres over L = 0.26 m.", "",
        "| t [s] | demFlow | LAMMPS | LAMMPS, pair damping on walls | demFlow, writeInterval 0.1 |",
        "|---:|---:|---:|---:|---:|"]
for t in (-1.0, 0.0, 0.05, 0.1, 0.15, 0.3, 0.5, 1.5):
    out.append(f"| {t:g} | " + " | ".join(f"{s[t][0]:.5f}, {s[t][1]:.5f}" for s in (o, lm, lp, ow)) + " |")
def maxdiff(q, i, t0, t1):
    ts = [t for t in o if t0 - 1e-9 <= t <= t1 + 1e-9 and t in q]
    return max(abs(o[t][i] - q[t][i]) for t in ts), max(abs(o[t][i] - o[0.0][i]) for t in ts)
out += ["", "| max over t of abs(demFlow - other) | x/L, 0..0.1 s | y/L, 0..0.1 s | x/L, 0..0.15 s | y/L, 0..0.15 s |",
        "|---|---:|---:|---:|---:|"]
for name, q in (("LAMMPS", lm), ("LAMMPS, pair damping on walls", lp), ("demFlow, writeInterval 0.1", ow)):
    cells = []
    for t1 in (0.1, 0.15):
        for i in (0, 1):
            d, span = maxdiff(q, i, 0.0, t1)
            cells.append(f"{d:.1e} ({100 * d / span:.1f} %)")
    out.append(f"| {name} | " + " | ".join(cells[k] for k in (0, 1, 2, 3)) + " |")
out.append("(in brackets: relative to demFlow's largest change of that coordinate since t = 0 in the interval)")
out.append(f"\nFirst arrival at the right wall [s]: demFlow {arrival('ours1'):.6f} (to one step), "
           f"demFlow writeInterval 0.1 {arrival('oursWrites'):.6f}, LAMMPS {arrival('lammps'):.5f}, "
           f"LAMMPS pair damping on walls {arrival('lammpsPairWalls'):.5f} (LAMMPS sampled every 10 steps).")

open(os.path.join(work, "results.md"), "w").write("\n".join(out) + "\n")
print("\n".join(out))
EOF
