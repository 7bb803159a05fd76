#!/usr/bin/python3
"""Hydrostatic tank against the analytic answer (issue 4 item 6, METHOD §13.3):
bottom pressure p(y = 0) = rho g h, residual velocity max |u| against 1e-3 sqrt(g h), force on
each side wall rho g h^2 / 2 and on the floor rho g h w (per unit depth), mean n/n0 drift.
Values are averaged over the last `--window` seconds (the pressure of a particle method is
noisy); the velocity is the largest over that window.

    checkHydrostatic.py [--depth 0.12] [--width 0.06] [--window 0.1] [--strict]
Writes results.md and hydrostatic.png; with --strict exits 1 when a check fails.
"""
import argparse
import os
import sys

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "..", "..", "bin"))
import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from fvpDatLib import read_dat  # noqa: E402


def load(case, obj, name):
    """The series of a function object over every start-time directory (a restarted run writes
    one per start): each directory's rows replace those of the earlier ones from its start on."""
    d = os.path.join(case, "postProcessing", obj)
    t, v = np.empty(0), np.empty(0)
    for start in sorted(os.listdir(d), key=float):
        f = [x for x in os.listdir(os.path.join(d, start)) if x.endswith(".dat")][0]
        names, _, data = read_dat(os.path.join(d, start, f))
        keep = t < float(start)
        t = np.concatenate([t[keep], data[:, 0]])
        v = np.concatenate([v[keep], data[:, names.index(name)]])
    return t, v


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--case", default=here)
    ap.add_argument("--depth", type=float, default=0.12)
    ap.add_argument("--width", type=float, default=0.06)
    ap.add_argument("--window", type=float, default=0.1)
    ap.add_argument("--rho", type=float, default=1000.0)
    ap.add_argument("--g", type=float, default=9.81)
    ap.add_argument("--strict", action="store_true")
    a = ap.parse_args()
    h, w, rho, g = a.depth, a.width, a.rho, a.g
    t, p = load(a.case, "bottom", "p_0")
    _, speed = load(a.case, "fluid", "maxSpeed")
    _, nn0 = load(a.case, "fluid", "n/n0")
    _, fl = load(a.case, "walls", "tank.left.pressure.Fx")
    _, fr = load(a.case, "walls", "tank.right.pressure.Fx")
    _, ff = load(a.case, "walls", "tank.floor.pressure.Fy")
    sel = t >= t[-1] - a.window
    checks = [
        ("bottom pressure p(0) / (rho g h)", np.mean(p[sel]) / (rho * g * h), 1.0, 0.01),
        ("left wall force / (rho g h^2/2)", -np.mean(fl[sel]) / (0.5 * rho * g * h * h), 1.0, 0.05),
        ("right wall force / (rho g h^2/2)", np.mean(fr[sel]) / (0.5 * rho * g * h * h), 1.0, 0.05),
        ("floor force / (rho g h w)", -np.mean(ff[sel]) / (rho * g * h * w), 1.0, 0.05),
        ("max |u| / (1e-3 sqrt(g h))", np.max(speed[sel]) / (1e-3 * np.sqrt(g * h)), None, 1.0),
        ("mean n/n0 (non-surface fluid)", np.mean(nn0[sel]), 1.0, 0.01),
    ]
    ok_all = True
    with open(os.path.join(a.case, "results.md"), "w") as out:
        out.write(f"Hydrostatic tank h = {h} m, w = {w} m, averaged over t >= {t[-1] - a.window:.3g} s\n\n")
        out.write("| quantity | value | target | tolerance | pass |\n|---|---|---|---|---|\n")
        for name, value, target, tol in checks:
            ok = value <= tol if target is None else abs(value - target) <= tol
            ok_all &= bool(ok)
            out.write(f"| {name} | {value:.4f} | {'<= ' + str(tol) if target is None else target} | "
                      f"{'' if target is None else tol} | {'yes' if ok else 'NO'} |\n")
    print(open(os.path.join(a.case, "results.md")).read())
    fig, ax = plt.subplots(1, 2, figsize=(10, 3.8))
    ax[0].plot(t, p / (rho * g * h))
    ax[0].axhline(1.0, color="k", lw=0.8)
    ax[0].set_xlabel("t [s]")
    ax[0].set_ylabel("p(y=0) / (rho g h)")
    ax[1].semilogy(t, np.maximum(speed, 1e-12))
    ax[1].axhline(1e-3 * np.sqrt(g * h), color="k", lw=0.8, ls="--", label="1e-3 sqrt(g h)")
    ax[1].set_xlabel("t [s]")
    ax[1].set_ylabel("max |u| [m/s]")
    ax[1].legend()
    fig.tight_layout()
    fig.savefig(os.path.join(a.case, "hydrostatic.png"), dpi=110)
    return 1 if (a.strict and not ok_all) else 0


if __name__ == "__main__":
    sys.exit(main())
