#!/usr/bin/python3
"""Table and plot of bench/runPySphDamBreak.sh: OpenFVP and PySPH on the Martin & Moyce n^2 = 2
dam break, wall times of every run, median, ratio, and the accuracy of each against the
experiment with the metrics of shared/validation/README.md §1 (the functions of
tutorials/fvp/damBreak/plotDamBreak.py).

    compareDamBreak.py --fvp RUN_DIR... --pysph RUN_DIR... --png out.png [--res 20] [--end 0.25]

An OpenFVP run directory holds log.fvpFlow, surgeFront.dat and columnHeight.dat; a PySPH run
directory holds frontHeight.csv and log (the application's output).
"""
import argparse
import os
import re
import statistics
import sys

here = os.path.dirname(os.path.abspath(__file__))
tutorial = os.path.join(here, "..", "..", "tutorials", "fvp", "damBreak")
sys.path.insert(0, tutorial)
sys.path.insert(0, os.path.join(here, "..", "..", "bin"))
import numpy as np  # noqa: E402
import plotDamBreak as pdb  # noqa: E402  (front_rms, best_shift, height_error, read_csv)
from fvpDatLib import read_dat  # noqa: E402

import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

FRONT, HEIGHT = "martin_moyce_n2_2_front_table2.csv", "martin_moyce_n2_2_height_table6.csv"


def fvp_run(d):
    text = open(os.path.join(d, "log.fvpFlow")).read()
    m = re.search(r"(\d+) steps in ([0-9.]+) s wall time", text)
    p = re.search(r"particles: (\d+) \((\d+) fluid", text)
    return dict(steps=int(m.group(1)), wall=float(m.group(2)), total=int(p.group(1)),
                fluid=int(p.group(2)))


def fvp_series(d):
    out = {}
    for name, x, y in (("surgeFront.dat", "T", "Z"), ("columnHeight.dat", "tau", "H")):
        names, _, data = read_dat(os.path.join(d, name))
        ok = np.isfinite(data[:, names.index(y)])
        out[x], out[y] = data[ok, names.index(x)], data[ok, names.index(y)]
    return out


def pysph_csv(d):
    lines = open(os.path.join(d, "frontHeight.csv")).read().splitlines()
    head = " ".join(line for line in lines if line.startswith("#"))
    rows = [line for line in lines if line and not line.startswith("#")]
    names = rows[0].split(",")
    data = np.array([[float(v) for v in r.split(",")] for r in rows[1:]])
    cols = {n: data[:, i] for i, n in enumerate(names)}
    m = re.search(r"steps (\d+) run time ([0-9.e+-]+) s callback time ([0-9.e+-]+) s", head)
    log = open(os.path.join(d, "log")).read()
    fluid = int(re.search(r"fluid particles: (\d+)", log).group(1))
    wall = int(re.search(r"wall particles: (\d+)", log).group(1))
    setup = float(re.search(r"Setup took: ([0-9.]+) secs", log).group(1))
    run = dict(steps=int(m.group(1)), wall=float(m.group(2)), callback=float(m.group(3)),
               fluid=fluid, total=fluid + wall, setup=setup)
    return run, cols


def accuracy(T, Z, tau, H, ref):
    Te, Ze, taue, He = ref
    rms0 = pdb.front_rms(T, Z, Te, Ze, 0.0)
    shift, rms = pdb.best_shift(T, Z, Te, Ze)
    hmean, hmax = pdb.height_error(tau, H, taue, He)
    return rms0, shift, rms, hmean, hmax


def pct(v):
    return "n/a" if not np.isfinite(v) else f"{100 * v:.1f} %"


def num(v, f):
    return "n/a" if not np.isfinite(v) else format(v, f)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--fvp", nargs="+", required=True, help="the tutorial's runs")
    ap.add_argument("--fvp-dt", nargs="+", action="append", default=[], metavar="DT DIR",
                    help="DT, then the runs of the tutorial with deltaT = maxDeltaT = DT")
    ap.add_argument("--pysph", nargs="+", required=True)
    ap.add_argument("--png", required=True)
    ap.add_argument("--res", default="20")
    ap.add_argument("--end", type=float, default=0.25)
    args = ap.parse_args()
    ref = pdb.read_csv(FRONT) + pdb.read_csv(HEIGHT)

    # OpenFVP groups: (label, scheme, runs, series)
    groups = [("OpenFVP", "FVP, PISO (3 correctors), implicit pressure and viscosity, "
               "dt = 1e-4 s (the tutorial's)", args.fvp)]
    for alt in args.fvp_dt:
        groups.append((f"OpenFVP, deltaT {alt[0]}", f"the same, deltaT = maxDeltaT = {alt[0]} s "
                       "(Courant <= 0.2)", alt[1:]))
    fvp = [(label, scheme, [fvp_run(d) for d in dirs], [fvp_series(d) for d in dirs])
           for label, scheme, dirs in groups]
    pys, pser = zip(*[pysph_csv(d) for d in args.pysph])
    notes = []
    # Runs of one code should give the same answer (both are deterministic on one thread).
    for name, ser in [(g[0], g[3]) for g in fvp] + [("PySPH", pser)]:
        for k in ("Z", "H"):
            diff = max(float(np.nanmax(np.abs(x[k] - ser[0][k]))) if x[k].size == ser[0][k].size
                       else float("inf") for x in ser)
            if diff > 1e-9:
                notes.append(f"{name}: the runs differ in {k} by up to {diff:.3g}")
    for name, runs in [(g[0], g[2]) for g in fvp] + [("PySPH", pys)]:
        if len({r["steps"] for r in runs}) > 1:
            notes.append(f"{name}: step counts differ between runs: {[r['steps'] for r in runs]}")

    pmed = statistics.median(r["wall"] for r in pys)
    s = pser[-1]
    n = len(pys)
    rows = []
    for label, scheme, runs, ser in fvp:
        med = statistics.median(r["wall"] for r in runs)
        x = ser[-1]
        rows.append((label, scheme, runs[0], runs, med,
                     accuracy(x["T"], x["Z"], x["tau"], x["H"], ref), f"{pmed / med:.2f}"))
    fmed = rows[0][4]
    rows.append(("PySPH", "WCSPH (dam_break_2d's default), adaptive dt", pys[0], pys, pmed,
                 accuracy(s["T"], s["Z"], s["tau"], s["H"], ref), "1"))
    pa_alt = accuracy(s["T_alt"], s["Z_alt"], s["tau_alt"], s["H_alt"], ref)

    print(f"Martin & Moyce n^2 = 2, a/dl = {args.res}, end time {args.end:g} s, one thread each, "
          f"{n} runs each, alternating.\n")
    print("| code | scheme | fluid particles (all) | steps | mean dt [s] | wall time of each run [s] "
          "| median [s] | PySPH / this (ratio of medians) | ms per step | fluid particle-steps/s "
          "| front RMS, no shift | best shift dT | front RMS, shifted | height mean abs diff "
          "(max) |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for code, scheme, r, runs, med, acc, ratio in rows:
        rms0, shift, rms, hmean, hmax = acc
        if code == "OpenFVP":
            ratio = f"**{ratio}**"
        print(f"| {code} | {scheme} | {r['fluid']} ({r['total']}) | {r['steps']} | "
              f"{args.end / r['steps']:.3g} | {' '.join(format(x['wall'], '.2f') for x in runs)} | "
              f"{med:.2f} | {ratio} | {1000 * med / r['steps']:.2f} | "
              f"{r['fluid'] * r['steps'] / med:.3g} | {pct(rms0)} | {num(shift, '.3f')} | "
              f"{pct(rms)} | {num(hmean, '.3f')} ({num(hmax, '.3f')}) |")
    rms0, shift, rms, hmean, hmax = pa_alt
    print(f"| PySPH, bulk >= 0.8 n_int | the same runs, front and height without the surface layer "
          f"| | | | | | | | | {pct(rms0)} | {num(shift, '.3f')} | {pct(rms)} | "
          f"{num(hmean, '.3f')} ({num(hmax, '.3f')}) |")
    print()
    f, p = rows[0][2], pys[0]
    print(f"PySPH setup (kernels cached, no compilation) {statistics.median(r['setup'] for r in pys):.2f} s "
          f"per run, not in its wall times; its post-step front/height sampling "
          f"{statistics.median(r['callback'] for r in pys):.2f} s per run is in them (as OpenFVP's "
          f"function objects are in its wall time).")
    print(f"Steps PySPH / OpenFVP = {p['steps'] / f['steps']:.2f}; time per step PySPH / OpenFVP = "
          f"{(pmed / p['steps']) / (fmed / f['steps']):.2f}.")
    for note in notes:
        print(f"Note: {note}")

    Te, Ze, taue, He = ref
    fig, (axf, axh) = plt.subplots(1, 2, figsize=(11, 4.3))
    axf.plot(Te, Ze, "ko", label="Martin & Moyce (1952), Table 2")
    axh.plot(taue, He, "ko", label="Martin & Moyce (1952), Table 6")
    for k, (label, _, _, ser) in enumerate(fvp):
        fs, style = ser[-1], ("C0-" if k == 0 else f"C{k + 1}--")
        lw = 1.5 if k == 0 else 1
        name = f"OpenFVP a/dl = {args.res}" + ("" if k == 0 else f", deltaT = {args.fvp_dt[k - 1][0]} s")
        axf.plot(fs["T"], fs["Z"], style, lw=lw, label=f"{name} (n >= 0.8 n0)")
        axh.plot(fs["tau"], fs["H"], style, lw=lw, label=name)
    axf.plot(s["T"], s["Z"], "C3-", label=f"PySPH WCSPH a/dx = {args.res} (bulk >= 0.5 n_int)")
    axf.plot(s["T_alt"], s["Z_alt"], "C3:", lw=1, label="PySPH, bulk >= 0.8 n_int")
    axh.plot(s["tau"], s["H"], "C3-", label=f"PySPH WCSPH a/dx = {args.res}")
    axh.plot(s["tau_alt"], s["H_alt"], "C3:", lw=1, label="PySPH, bulk >= 0.8 n_int")
    axf.set_xlabel("T = n t (g/a)$^{1/2}$")
    axf.set_ylabel("Z = x / a")
    axf.set_xlim(0, 3.5 if args.end >= 0.2 else None)
    axf.set_ylim(0.8, 4.5 if args.end >= 0.2 else None)
    axh.set_xlabel(r"$\tau$ = t (g/a)$^{1/2}$")
    axh.set_ylabel("H = $\\eta$ / ($n^2$ a)")
    axh.set_xlim(0, 4)
    for ax in (axf, axh):
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    fig.suptitle(f"Martin & Moyce n$^2$ = 2: OpenFVP and PySPH at a/dl = {args.res}; wall time "
                 f"PySPH / OpenFVP = {pmed / fmed:.2f} (median of {n})", fontsize=10)
    fig.tight_layout()
    fig.savefig(args.png, dpi=120)
    print(f"\nPlot: {args.png}")


if __name__ == "__main__":
    main()
