#!/bin/bash
# FVP dam-break benchmark (issue 4 item 7): the paper's water column (0.06 m x 0.12 m, n^2 = 2)
# in its 0.26 m tank without the plate, at dl = 4, 2 and 1 mm, STEPS full PISO steps from rest
# (dt = 1e-4 s), REPEAT runs each; for every linear solver of the pressure equation.
# Reports particle-steps per second (median), the time split from the solver's profile
# (neighbours, assembly, pressure solve, viscous solve, other) and the PPE iterations per solve,
# as a Markdown table on stdout (docs/performance.md). VISCOUS selects the solvers of the
# implicit viscous system (default: the solver's default, jacobiCG), each to 1e-10 (METHOD §4.3).
# BLOCKS gives the iccg pressure solver's 'blocks' (block-Jacobi IC(0); default 1; ignored by
# the other solvers), shown as "iccg (B blocks)"; DOMAINS its 'domains' (1 or 2, shown as
# "iccg (2 domains)"). ORDERING gives the numberings of the PPE
# unknowns (pressureOrdering: bands, the default, or particles), shown after the solver.
# REUSE gives iccg's 'reuseFactor' and boomerAMG's 'reuseHierarchy' (true, the default: the
# step's preconditioner kept over its correctors; false: a new one per corrector), shown as
# "new preconditioner per corrector". PERF=1 also counts the solver's
# user-space instructions (perf stat; median), a measure of work the machine's load does not change.
#
#   bench/runFvpDamBreak.sh                         all spacings, iccg jacobiCG cholmod
#   SPACINGS="0.002" SOLVERS=iccg THREADS="1 2" REPEAT=5 STEPS=200 bench/runFvpDamBreak.sh
#   SPACINGS="0.001" SOLVERS=iccg VISCOUS="iccg jacobiCG" bench/runFvpDamBreak.sh
#   SPACINGS="0.001" SOLVERS=iccg BLOCKS="1 2 4" THREADS="1 2" REPEAT=5 STEPS=100 bench/runFvpDamBreak.sh
#   SPACINGS="0.001" SOLVERS=iccg DOMAINS="1 2" THREADS="1 2" REPEAT=5 STEPS=100 bench/runFvpDamBreak.sh
#   SPACINGS="0.002 0.001" SOLVERS=iccg BLOCKS="1 2" ORDERING="particles bands" REPEAT=1 STEPS=100 bench/runFvpDamBreak.sh
#   SPACINGS="0.002 0.001" SOLVERS=iccg REUSE="true false" PERF=1 REPEAT=5 STEPS=100 bench/runFvpDamBreak.sh
#   SPACINGS="0.001 0.0005" SOLVERS="iccg boomerAMG" REUSE="true false" PERF=1 REPEAT=1 STEPS=20 bench/runFvpDamBreak.sh
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bin="${OPENFVP_BIN:-$root/build/bin}"
SPACINGS=${SPACINGS:-"0.004 0.002 0.001"}
SOLVERS=${SOLVERS:-"iccg jacobiCG cholmod"}
VISCOUS=${VISCOUS:-"jacobiCG"}
BLOCKS=${BLOCKS:-"1"}
DOMAINS=${DOMAINS:-"1"}
ORDERING=${ORDERING:-"bands"}
REUSE=${REUSE:-"true"}
PERF=${PERF:-0}
THREADS=${THREADS:-"1"}
REPEAT=${REPEAT:-5}
STEPS=${STEPS:-200}
. "$root/bench/fvpDamBreakCase.sh"
work=$(mktemp -d /tmp/openfvp-bench-XXXXXX)
trap 'rm -rf "$work"' EXIT

echo "| dl [mm] | particles | solver | viscous solver | threads | particle-steps/s (median of $REPEAT) | neighbours | assembly | pressure solve | viscous solve | other | PPE iterations per solve | viscous iterations per solve | instructions (median) |"
echo "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"
for dl in $SPACINGS; do
    for solver in $SOLVERS; do
     for blocks in $([ "$solver" = iccg ] && echo "$BLOCKS" || echo 1); do
     for domains in $([ "$solver" = iccg ] && echo "$DOMAINS" || echo 1); do
     for reuse in $([ "$solver" = iccg ] || [ "$solver" = boomerAMG ] && echo "$REUSE" || echo true); do
      for viscous in $VISCOUS; do
       for ordering in $ORDERING; do
            c="$work/case"
            entries=() label=$solver
            if [ "$blocks" != 1 ]; then entries+=("blocks: $blocks"); label="$label ($blocks blocks)"; fi
            if [ "$domains" != 1 ]; then entries+=("domains: $domains"); label="$label ($domains domains)"; fi
            if [ "$reuse" != true ]; then
                key=$([ "$solver" = iccg ] && echo reuseFactor || echo reuseHierarchy)
                entries+=("$key: $reuse"); label="$label, new preconditioner per corrector"
            fi
            coeffs=""
            [ ${#entries[@]} -eq 0 ] || coeffs="{ $(IFS=,; echo "${entries[*]}" | sed 's/,/, /g') }"
            [ "$ordering" = bands ] || label="$label, $ordering order"
            makeDamBreakCase "$c" "$dl" "$solver" "$coeffs" "$viscous" "$STEPS"
            echo "pressureOrdering: $ordering" >> "$c/system/fvpSolution.yaml"
            # Repetitions outermost: the thread counts alternate, so that a change of the
            # machine's speed during the runs (15-35 % seen on this VM) hits them alike and
            # their ratio stays right.
            for r in $(seq "$REPEAT"); do
                for th in $THREADS; do
                    rm -rf "$c"/0.* "$c/postProcessing"
                    perf=()
                    [ "$PERF" = 1 ] && perf=(perf stat -x, -e instructions:u -o "$c/perf.$th.$r")
                    OMP_NUM_THREADS=$th "${perf[@]}" "$bin/fvpFlow" -c "$c" > "$c/log.$th.$r" 2>&1
                done
            done
        for th in $THREADS; do
            logs=()
            for r in $(seq "$REPEAT"); do logs+=("$c/log.$th.$r"); done
            /usr/bin/python3 - "$dl" "$label" "$viscous" "$th" "${logs[@]}" <<'PY'
import os, re, statistics, sys
dl, solver, viscous, th, logs = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4], sys.argv[5:]
rates, splits, iters, viters, instr, n = [], [], [], [], [], 0
for path in logs:
    text = open(path).read()
    rates.append(float(re.search(r"\(([0-9.e+]+) particle-steps per second\)", text).group(1)))
    n = int(re.search(r"particles: (\d+)", text).group(1))
    prof = dict((m.group(1).strip(), float(m.group(2))) for m in
                re.finditer(r"^(neighbours|assembly|pressure setup|pressure solve|viscous solve|solve|forces)\s+([0-9.]+)", text, re.M))
    # The preconditioner's setup (its own timer since 2026-12-21) counts as pressure solve.
    prof["pressure solve"] = prof.get("pressure solve", 0.0) + prof.pop("pressure setup", 0.0)
    total = float(re.search(r"^total\s+([0-9.]+)", text, re.M).group(1))
    other = total - sum(prof.get(k, 0.0) for k in ("neighbours", "assembly", "pressure solve", "viscous solve"))
    splits.append([prof.get("neighbours", 0) / total, prof.get("assembly", 0) / total,
                   prof.get("pressure solve", 0) / total, prof.get("viscous solve", 0) / total, other / total])
    for m in re.finditer(r"iters ([0-9/]+) res", text):
        iters += [int(x) for x in m.group(1).split("/")]
    # "visc iters" is the sum over the correctors' x and y solves of a step.
    viters += [int(m.group(1)) / 6.0 for m in re.finditer(r"visc iters (\d+)", text)]
    perf = path.replace("/log.", "/perf.")
    if os.path.exists(perf):
        instr += [int(l.split(",")[0]) for l in open(perf) if "instructions" in l]
k = rates.index(statistics.median_high(rates))
s = splits[k]
print(f"| {1000 * float(dl):g} | {n} | {solver} | {viscous} | {th} | {statistics.median(rates):.3g} | "
      + " | ".join(f"{100 * v:.0f} %" for v in s)
      + f" | {statistics.mean(iters):.1f} | {statistics.mean(viters):.1f} | "
      + (f"{statistics.median(instr):.4g} |" if instr else "– |"))
PY
        done
       done
      done
     done
     done
     done
    done
done
