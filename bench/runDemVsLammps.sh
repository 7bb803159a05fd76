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
#   FORCED=1               also run demFlow with 2 threads and search.parallelThreshold 0
#
# Configurations, interleaved within every repetition so that load from other jobs on the
# machine hits all of them alike:
#   demFlow 1 thread       OMP_NUM_THREADS=1
#   demFlow 2 threads      OMP_NUM_THREADS=2 (parallelThreshold 256 > 66 bodies: serial loops)
#   demFlow 2 thr. forced  OMP_NUM_THREADS=2, search.parallelThreshold 0 (OpenMP every sub-step)
#   LAMMPS serial          OMP_NUM_THREADS=1, lmp without mpirun, bench/lammps/in.cylinderCollapse
# plus one untimed-for-the-table LAMMPS run with the pair's damping on the walls
# (walldamping=pair) for the accuracy comparison.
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
FORCED="${FORCED:-1}"
LAYERS=12
CASE="$ROOT/tutorials/dem/cylinderCollapse"
LMPIN="$ROOT/bench/lammps/in.cylinderCollapse"

for exe in "$BIN/particleGen" "$BIN/demFlow"; do
    [ -x "$exe" ] || { echo "runDemVsLammps: no $exe (set BIN to the build's bin/)" >&2; exit 1; }
done
[ -n "$LMP" ] && [ -x "$(command -v "$LMP")" ] ||
    { echo "runDemVsLammps: no LAMMPS executable (apt-get install lammps, or set LMP)" >&2; exit 1; }
[ -x /usr/bin/time ] || { echo "runDemVsLammps: needs /usr/bin/time (apt-get install time)" >&2; exit 1; }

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

configs=(ours1 lammps ours2)
[ "$FORCED" = 1 ] && configs+=(ours2forced)

runOne() { # config run-index
    local cfg=$1 k=$2 dir="$WORK/$1/run$2"
    mkdir -p "$WORK/$cfg"
    case $cfg in
        ours1 | ours2 | ours2forced)
            if [ "$cfg" = ours2forced ]; then cp -r "$forcedTemplate" "$dir"; else cp -r "$template" "$dir"; fi
            local threads=1
            [ "$cfg" = ours1 ] || threads=2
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
runOne lammpsPairWalls 1

# ---- reduce: medians, rates, accuracy ---------------------------------------------------------
python3 - "$WORK" "$RUNS" "${configs[@]}" <<'EOF'
import math, os, re, statistics, sys

work, runs, configs = sys.argv[1], int(sys.argv[2]), sys.argv[3:]
N, L, steps = 66, 0.26, 2_500_000
label = {"ours1": "demFlow, 1 thread", "ours2": "demFlow, 2 threads",
         "ours2forced": "demFlow, 2 threads, parallelThreshold 0",
         "lammps": "LAMMPS serial (29 Sep 2021)"}

def run_dir(cfg, k): return os.path.join(work, cfg, f"run{k}")

def times(cfg, k):
    wall, user, sys_ = map(float, open(os.path.join(run_dir(cfg, k), "time.txt")).read().split()[:3])
    return wall, user + sys_

def ours_centroid(d):
    out = {}
    for line in open(os.path.join(d, "postProcessing/centroid/-1/centroid.dat")):
        if line.startswith("#") or not line.strip(): continue
        t, x, y = map(float, line.split()[:3]); out[round(t, 6)] = (x, y)
    return out

def lammps_centroid(d):
    out = {}
    for line in open(os.path.join(d, "centroid.dat")):
        if line.startswith("#") or not line.strip(): continue
        _, t, x, y = map(float, line.split()[:4]); out[round(t, 6)] = (x, y)
    return out

def ours_arrival(d):
    for line in open(os.path.join(d, "postProcessing/arrival/-1/wallArrival.dat")):
        if not line.startswith("#") and line.strip(): return float(line.split()[0])
    return math.nan

def lammps_arrival(d):
    for line in open(os.path.join(d, "rightGap.dat")):
        if line.startswith("#") or not line.strip(): continue
        _, t, gap = map(float, line.split()[:3])
        if gap <= 0.0: return t
    return math.nan

def ours_contacts(d):
    s = []
    for line in open(os.path.join(d, "log.demFlow")):
        m = re.search(r"contacts (\d+) \+ (\d+) wall", line)
        if m: s.append((int(m.group(1)), int(m.group(2))))
    return s

def lammps_contacts(d):
    s = []
    for line in open(os.path.join(d, "contacts.dat")):
        if line.startswith("#") or not line.strip(): continue
        step, _, p, w = line.split()[:4]
        if int(step) > 0: s.append((float(p), float(w)))
    return s

def ours_steps(d):
    m = re.search(r"dem\.forces\s+\S+\s+\S+\s+(\d+)", open(os.path.join(d, "log.demFlow")).read())
    return int(m.group(1)) if m else steps

def lammps_steps_and_builds(d):
    txt = open(os.path.join(d, "log.lammps")).read()
    n = sum(int(x) for x in re.findall(r"Loop time of \S+ on \d+ procs for (\d+) steps", txt))
    b = sum(int(x) for x in re.findall(r"Neighbor list builds = (\d+)", txt))
    return n, b

def ours_builds(d):
    m = re.search(r"dem\.search\s+\S+\s+\S+\s+(\d+)", open(os.path.join(d, "log.demFlow")).read())
    return int(m.group(1)) if m else -1

def is_ours(cfg): return cfg.startswith("ours")

rows, med = [], {}
for cfg in configs:
    w = [times(cfg, k)[0] for k in range(1, runs + 1)]
    c = [times(cfg, k)[1] for k in range(1, runs + 1)]
    d1 = run_dir(cfg, 1)
    cont = ours_contacts(d1) if is_ours(cfg) else lammps_contacts(d1)
    mean_contacts = sum(p + q for p, q in cont) / len(cont)
    n = ours_steps(d1) if is_ours(cfg) else lammps_steps_and_builds(d1)[0]
    med[cfg] = (statistics.median(w), statistics.median(c), mean_contacts, n)
ref_w, ref_c = med["ours1"][0], med["ours1"][1]
lw, lc = med["lammps"][0], med["lammps"][1]

out = []
out.append(f"12-layer cylinder collapse, {N} discs, {steps:.2e} steps of 1e-6 s; medians of {runs} runs "
           "(whole process, /usr/bin/time).\n")
out.append("| code | wall [s] | CPU user+sys [s] | LAMMPS/this, wall | LAMMPS/this, CPU | "
           "body-steps/s (wall) | mean contacts (pairs + walls) | contacts/s (wall) |")
out.append("|---|---:|---:|---:|---:|---:|---:|---:|")
for cfg in configs:
    w, c, mc, n = med[cfg]
    out.append(f"| {label[cfg]} | {w:.2f} | {c:.2f} | {lw / w:.2f} | {lc / c:.2f} | "
               f"{N * n / w:.3g} | {mc:.1f} | {mc * n / w:.3g} |")
out.append("")
out.append("All runs (wall / CPU s): " + "; ".join(
    f"{cfg}: " + ", ".join(f"{times(cfg, k)[0]:.1f}/{times(cfg, k)[1]:.1f}" for k in range(1, runs + 1))
    for cfg in configs))
ob = ours_builds(run_dir("ours1", 1)); ln, lb = lammps_steps_and_builds(run_dir("lammps", 1))
out.append(f"\nSteps: demFlow {med['ours1'][3]} DEM sub-steps, LAMMPS {ln}. "
           f"Contact-list rebuilds: demFlow {ob}, LAMMPS {lb} neighbour-list builds.")

# Determinism: every run of a configuration writes the same centroid series.
def same_series(cfg):
    f = (lambda k: ours_centroid(run_dir(cfg, k))) if is_ours(cfg) else (lambda k: lammps_centroid(run_dir(cfg, k)))
    first = f(1)
    return all(f(k) == first for k in range(2, runs + 1))
out.append("Repeated runs identical (centroid series): " +
           ", ".join(f"{cfg} {'yes' if same_series(cfg) else 'NO'}" for cfg in configs))
oc = {cfg: ours_centroid(run_dir(cfg, 1)) for cfg in configs if is_ours(cfg)}
if len(oc) > 1:
    out.append("demFlow 1 thread = 2 threads (centroid series): " +
               ", ".join(f"{cfg} {'yes' if oc[cfg] == oc['ours1'] else 'NO'}" for cfg in oc if cfg != "ours1"))

# Accuracy.
o = oc["ours1"]; lm = lammps_centroid(run_dir("lammps", 1)); lp = lammps_centroid(run_dir("lammpsPairWalls", 1))
oa, la, lpa = ours_arrival(run_dir("ours1", 1)), lammps_arrival(run_dir("lammps", 1)), lammps_arrival(run_dir("lammpsPairWalls", 1))
out.append("\nAccuracy (single runs; x_aver/L, y_aver/L of the disc centres, L = 0.26 m):\n")
out.append("| t [s] | demFlow x/L | LAMMPS x/L | demFlow y/L | LAMMPS y/L | LAMMPS (pair damping on walls) x/L, y/L |")
out.append("|---:|---:|---:|---:|---:|---:|")
for t in (-1.0, 0.0, 0.05, 0.1, 0.15, 0.3, 1.5):
    a, b, c = o[t], lm[t], lp[t]
    out.append(f"| {t:g} | {a[0]:.5f} | {b[0]:.5f} | {a[1]:.5f} | {b[1]:.5f} | {c[0]:.5f}, {c[1]:.5f} |")
def maxdiff(p, q, i, t1=0.15):
    ts = [t for t in p if 0.0 <= t <= t1 + 1e-9 and t in q]
    dev = max(abs(p[t][i] - q[t][i]) for t in ts)
    span = max(abs(p[t][i] - p[0.0][i]) for t in ts)
    return dev, dev / span
for name, q in (("LAMMPS", lm), ("LAMMPS, pair damping on walls", lp)):
    (dx, rx), (dy, ry) = maxdiff(o, q, 0), maxdiff(o, q, 1)
    out.append(f"\nmax |demFlow - {name}| for 0 <= t <= 0.15 s: x/L {dx:.2e} ({100 * rx:.1f} % of demFlow's "
               f"change of x/L since t = 0), y/L {dy:.2e} ({100 * ry:.1f} %)")
out.append(f"\nFirst arrival at the right wall: demFlow {oa:.6f} s (exact to one step), "
           f"LAMMPS {la:.5f} s, LAMMPS with pair damping on walls {lpa:.5f} s (sampled every 10 steps).")

open(os.path.join(work, "results.md"), "w").write("\n".join(out) + "\n")
print("\n".join(out))
EOF
