#!/bin/bash
# Scaling of the fluid step with N (issue 8 item 3): the benchmark dam break of
# bench/fvpDamBreak (the paper's water column in its tank, no plate) from rest at a series of
# spacings, STEPS full PISO steps each (3 correctors, implicit viscosity, dt = 1e-4 s), REPEAT
# runs per spacing. Reports per spacing: particles, the median wall time per step, the
# particle-steps per second, the PPE iterations per solve, the peak resident memory of the
# solver (GNU time) and the bytes per particle; then the exponent p of time per step ~ N^p
# between successive spacings and over the whole range (least squares on log-log), as a
# Markdown table on stdout (docs/performance.md, "Scaling with N").
#
#   bench/runScaling.sh                                   4 mm ... 0.085 mm (1e3 ... 1e6 particles)
#   SPACINGS="0.004 0.002 0.001 0.0005" STEPS=20 REPEAT=5 THREADS=1 bench/runScaling.sh
#   SOLVER=boomerAMG SPACINGS="0.004 0.002 0.001 0.0005" bench/runScaling.sh   the PPE by AMG
#
# Peak RSS is the whole process: libraries and start-up (some 20 MB) plus the solver's fields,
# neighbour lists, matrices and the last-good-state copy. "bytes per particle" divides all of
# it by N (dominated by the fixed part at small N); "bytes per added particle" is the increase
# from the previous row over the added particles: flat in N means memory linear in N.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bin="${OPENFVP_BIN:-$root/build/bin}"
SPACINGS=${SPACINGS:-"0.004 0.002 0.001 0.0005 0.00025 0.000125 0.000085"}
STEPS=${STEPS:-10}
REPEAT=${REPEAT:-5}
THREADS=${THREADS:-1}
SOLVER=${SOLVER:-iccg}
. "$root/bench/fvpDamBreakCase.sh"
work=$(mktemp -d /tmp/openfvp-scaling-XXXXXX)
trap 'rm -rf "$work"' EXIT

results="$work/results.txt"
for dl in $SPACINGS; do
    c="$work/case-$dl"
    makeDamBreakCase "$c" "$dl" "$SOLVER" "" jacobiCG "$STEPS"
    for r in $(seq "$REPEAT"); do
        rm -rf "$c"/0.* "$c/postProcessing"
        OMP_NUM_THREADS=$THREADS /usr/bin/time -f "%M" -o "$c/rss.$r" \
            "$bin/fvpFlow" -c "$c" > "$c/log.$r" 2>&1
        echo "$dl $c/log.$r $(cat "$c/rss.$r")" >> "$results"
    done
done

/usr/bin/python3 - "$results" "$STEPS" "$THREADS" "$SOLVER" <<'PY'
import math, re, statistics, sys
path, steps, threads, solver = sys.argv[1], int(sys.argv[2]), sys.argv[3], sys.argv[4]
runs = {}
for line in open(path):
    dl, log, rss = line.split()
    text = open(log).read()
    n = int(re.search(r"particles: (\d+)", text).group(1))
    wall = float(re.search(r"in ([0-9.]+) s wall time", text).group(1))
    iters = [int(x) for m in re.finditer(r"iters ([0-9/]+) res", text) for x in m.group(1).split("/")]
    runs.setdefault(float(dl), []).append((n, wall / steps, statistics.mean(iters), int(rss) * 1024))
rows = []
for dl in sorted(runs, reverse=True):
    r = runs[dl]
    n = r[0][0]
    t = statistics.median(x[1] for x in r)
    rss = statistics.median(x[3] for x in r)
    rows.append((dl, n, t, r[0][2], rss))
print(f"| dl [mm] | particles | wall time per step [s] (median of {len(runs[rows[0][0]])}) | "
      f"particle-steps/s | PPE iterations per solve | peak RSS [MB] | bytes per particle | "
      f"bytes per added particle (from the previous row) | exponent p of time per step from the "
      f"previous row |")
print("|---|---|---|---|---|---|---|---|---|")
prev = None
for dl, n, t, it, rss in rows:
    p = "" if prev is None else f"{math.log(t / prev[1]) / math.log(n / prev[0]):.2f}"
    added = "" if prev is None else f"{(rss - prev[2]) / (n - prev[0]):.0f}"
    print(f"| {1000 * dl:g} | {n} | {t:.4g} | {n / t:.3g} | {it:.1f} | {rss / 1e6:.0f} | "
          f"{rss / n:.0f} | {added} | {p} |")
    prev = (n, t, rss)
if len(rows) < 2:
    sys.exit(0)
xs = [math.log(r[1]) for r in rows]
ys = [math.log(r[2]) for r in rows]
mx, my = statistics.mean(xs), statistics.mean(ys)
slope = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sum((x - mx) ** 2 for x in xs)
print(f"\nPressure solver {solver}, threads: {threads}, {steps} steps per run. Least-squares exponent of time per step "
      f"over the whole range: N^{slope:.2f}.")
PY
