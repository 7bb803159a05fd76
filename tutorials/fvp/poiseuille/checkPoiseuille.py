#!/usr/bin/python3
"""Poiseuille start-up against the series solution (shared/validation README §5):
body-force-driven plane Poiseuille flow between no-slip plates y = 0 and y = L, fluid at rest at
t = 0 (Morris, Fox & Zhu 1997):

    u(y,t) = F/(2 nu) y (L - y)
             - sum_n 4 F L^2 / (nu pi^3 (2n+1)^3) sin((2n+1) pi y/L) exp(-(2n+1)^2 pi^2 nu t/L^2)

Metric: L2 error of the row velocities, sqrt(mean_rows (u_sim - u)^2) / u_max with
u_max = F L^2 / (8 nu), at tstar = nu t / L^2 in {0.02, 0.05, 0.1, 0.2, 0.5, 1 (steady)};
tolerance 2 % for tstar >= 0.02 with at least 20 particles across.

    checkPoiseuille.py --cases poiseuille-20 poiseuille-40 [--strict]
Reads <case>/postProcessing/profile/0/velocityProfile.dat (the bin centres are in its title) and
<case>/constant/fvpProperties.yaml; writes results.md and poiseuille.png; checks the series
against fluid_poiseuille_startup.csv when $OPENFVP_VALIDATION (or ../shared/validation) has it.
With --strict exits 1 when an error exceeds the tolerance.
"""
import argparse
import os
import re
import sys

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "..", "..", "bin"))
import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from fvpDatLib import read_dat  # noqa: E402

L = 1.0e-3  # m, the gap (the cases' particleGenDict)
TSTARS = [0.02, 0.05, 0.1, 0.2, 0.5, 1.0]
PLOT_TSTARS = [0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1.0]
TOL = 0.02


def series(ystar, tstar, terms=200):
    """u / u_max of the start-up at ystar = y/L, tstar = nu t/L^2."""
    u = 4.0 * ystar * (1.0 - ystar)
    for n in range(terms):
        k = 2 * n + 1
        u = u - 32.0 / (np.pi**3 * k**3) * np.sin(k * np.pi * ystar) * np.exp(-(k * np.pi) ** 2 * tstar)
    return u


def check_reference_table():
    """Largest |series - CSV| over the tabulated points, or None without the file."""
    roots = [os.environ.get("OPENFVP_VALIDATION", ""), os.path.join(here, "..", "..", "..", "..", "shared", "validation")]
    for r in roots:
        f = os.path.join(r, "fluid_poiseuille_startup.csv")
        if r and os.path.isfile(f):
            lines = [x for x in open(f) if not x.startswith("#")]
            head = lines[0].strip().split(",")
            data = np.array([[float(v) for v in x.split(",")] for x in lines[1:] if x.strip()])
            worst = 0.0
            for c, name in enumerate(head[1:], start=1):
                ts = 50.0 if name == "steady" else float(name.split("_")[1])
                worst = max(worst, np.max(np.abs(series(data[:, 0], ts) - data[:, c])))
            return f, worst
    return None, None


def read_properties(case):
    text = open(os.path.join(case, "constant", "fvpProperties.yaml")).read()
    rho, mu = [float(v) for v in re.search(r"density:\s*([0-9.eE+-]+),\s*viscosity:\s*([0-9.eE+-]+)", text).groups()]
    force = float(re.search(r"gravity:\s*\[\s*([0-9.eE+-]+)", text).group(1))
    return mu / rho, force


def load(case):
    path = os.path.join(case, "postProcessing", "profile", "0", "velocityProfile.dat")
    title = open(path).readline()
    centres = np.array([float(v) for v in title.split("bin centres (m):")[1].split()])
    _, _, data = read_dat(path)
    return centres, data[:, 0], data[:, 1:]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cases", nargs="+", required=True)
    ap.add_argument("--strict", action="store_true")
    a = ap.parse_args()
    os.chdir(here)
    table_file, table_dev = check_reference_table()
    results = {}
    for case in a.cases:
        nu, force = read_properties(case)
        umax = force * L * L / (8.0 * nu)
        y, t, u = load(case)
        res = int(round(L / (y[1] - y[0])))
        ts = nu * t / L**2
        errors = {}
        for tsr in TSTARS:
            k = np.argmin(np.abs(ts - tsr))
            if abs(ts[k] - tsr) < 1e-9 + 1e-6 * tsr:
                errors[tsr] = np.sqrt(np.mean((u[k] / umax - series(y / L, tsr)) ** 2))
        steady = ts[-1] >= 0.99  # the last profile is the steady one (within 5e-5 of it)
        results[case] = dict(res=res, y=y, ts=ts, u=u / umax, errors=errors, rows=len(y), steady=steady,
                             peak=np.max(u[-1]) / umax)
    # results.md
    out = ["# Poiseuille start-up: L2 error / u_max against the series", ""]
    out.append("Body-force-driven plane Poiseuille flow between no-slip plates y = 0 and y = L = 1 mm, "
               "periodic along x (shared/validation README §5). Error = sqrt(mean over the fluid rows of "
               "(u - u_series)^2) / u_max, u_max = F L^2 / (8 nu); tolerance 2 % for tstar >= 0.02.")
    out.append("")
    cols = [f"tstar = {t:g}" if t < 1 else "tstar = 1 (steady)" for t in TSTARS]
    out.append("| case | L/dl | fluid rows | " + " | ".join(cols) + " | u_max,sim / u_max |")
    out.append("|---|---|---|" + "---|" * len(TSTARS) + "---|")
    failed = []
    for case, r in results.items():
        cells = []
        for tsr in TSTARS:
            e = r["errors"].get(tsr)
            if e is None:
                cells.append("-")
            else:
                bad = e > TOL
                if bad:
                    failed.append(f"{case} tstar {tsr:g}: {100 * e:.2f} %")
                cells.append(f"{100 * e:.2f} %" + (" **FAIL**" if bad else ""))
        peak = f"{r['peak']:.4f}" if r["steady"] else "-"
        out.append(f"| {case} | {r['res']} | {r['rows']} | " + " | ".join(cells) + f" | {peak} |")
    out.append("")
    if table_file:
        out.append(f"Series (200 terms) against `{os.path.basename(table_file)}`: largest difference "
                   f"{table_dev:.1e} (the table's 6 decimals).")
    out.append("")
    out.append("Verdict: " + ("all errors within 2 %." if not failed else "above 2 %: " + "; ".join(failed) + "."))
    open("results.md", "w").write("\n".join(out) + "\n")
    print("\n".join(out))
    # poiseuille.png: profiles at several tstar, one panel per case
    n = len(results)
    converge = n > 1
    fig, axes = plt.subplots(1, n + converge, figsize=(4.2 * (n + converge), 4.2), squeeze=False)
    ys = np.linspace(0.0, 1.0, 201)
    colours = plt.cm.viridis(np.linspace(0.0, 0.9, len(PLOT_TSTARS)))
    for ax, (case, r) in zip(axes[0], results.items()):
        for c, tsr in zip(colours, PLOT_TSTARS):
            k = np.argmin(np.abs(r["ts"] - tsr))
            if abs(r["ts"][k] - tsr) > 1e-9 + 1e-6 * tsr:
                continue
            ax.plot(series(ys, tsr), ys, "-", color=c, lw=1.0)
            ax.plot(r["u"][k], r["y"] / L, "o", color=c, ms=3.0, label=f"tstar = {tsr:g}")
        ax.set_title(f"{case} (L/dl = {r['res']})")
        ax.set_xlabel("u / u_max")
        ax.set_xlim(0.0, 1.1)
        ax.grid(alpha=0.3)
    axes[0][0].set_ylabel("y / L")
    for ax in axes[0][1:n]:
        ax.set_yticklabels([])
    if converge:
        # Convergence with dl: L2 error against L/dl per tstar, with a first-order slope.
        ax = axes[0][n]
        res = np.array([r["res"] for r in results.values()], dtype=float)
        for c, tsr in zip(colours[1:], PLOT_TSTARS[1:]):
            e = [r["errors"].get(tsr, np.nan) for r in results.values()]
            ax.loglog(res, 100 * np.array(e), "o-", color=c, ms=3.0, label=f"tstar = {tsr:g}")
        ref = 100 * max(r["errors"].get(1.0, 0.0) for r in results.values())
        if ref > 0:
            ax.loglog(res, ref * res[0] / res, "k--", lw=0.8, label="~ dl")
        ax.axhline(100 * TOL, color="r", lw=0.8, ls=":", label="2 % tolerance")
        ax.set_xlabel("L / dl")
        ax.set_ylabel("L2 error / u_max (%)")
        ax.set_title("convergence")
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=7)
    axes[0][0].legend(loc="lower right", fontsize=7, title="dots: FVP, lines: series", title_fontsize=7)
    fig.suptitle("Poiseuille start-up, F = 2e-4 m/s^2, nu = 1e-6 m^2/s, L = 1 mm")
    fig.tight_layout()
    fig.savefig("poiseuille.png", dpi=130)
    if a.strict and failed:
        print("checkPoiseuille: L2 error above 2 % of u_max: " + "; ".join(failed), file=sys.stderr)
        sys.exit(1)


if __name__ == "__main__":
    main()
