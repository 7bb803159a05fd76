#!/usr/bin/python3
"""Per-particle fields of a case's time directories, from their state files.

  particleHistory.py [--case .] [--particles I J ...]

Without --particles: for every time directory, the largest |u_x| and |u_y| of the fluid
particles (the periodic column's symmetry check of docs/validation/hydrostatic.md). With
--particles: for every time directory, each listed particle's position [mm], velocity [m/s],
n/n0, free-surface flag and pressure [Pa] (the corner dumps of the same page; write the case with
a short writeInterval). n0 is that of the triangular lattice at r_e = 3.1 dl (the cases of that
page). The state-file reader is relaxInitialState.py's; numpy only (/usr/bin/python3).
"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import latticeStability  # noqa: E402
from relaxInitialState import FLUID, read  # noqa: E402

KINDS = {1: "<f8", 2: "<i8", 4: "<f8", 5: "<i8", 6: "<i4"}
N0 = latticeStability.weight("fvpAsin", 3.1)(
    np.linalg.norm(latticeStability.lattice("triangular", 3.1), axis=1)).sum()


def fields(path):
    out = {}
    for key, kind, _, payload in read(path):
        if kind in KINDS:
            out[key] = np.frombuffer(payload, KINDS[kind])
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--case", default=".", help="case directory")
    ap.add_argument("--particles", type=int, nargs="*", default=[], help="particle indices")
    args = ap.parse_args()
    times = sorted((d for d in os.listdir(args.case)
                    if os.path.isfile(os.path.join(args.case, d, "state.fvp"))
                    and d.replace(".", "", 1).replace("e-", "", 1).isdigit()), key=float)
    for t in times:
        f = fields(os.path.join(args.case, t, "state.fvp"))
        if "particles/numberDensity" not in f:
            continue   # a state written before the first step has no n_i yet
        x = f["particles/position"].reshape(-1, 2)
        u = f["particles/velocity"].reshape(-1, 2)
        if not args.particles:
            fluid = f["particles/type"] == FLUID
            print(f"{t}: max |u_x| {np.abs(u[fluid, 0]).max():.2e}  "
                  f"max |u_y| {np.abs(u[fluid, 1]).max():.2e} m/s")
            continue
        n, surface, p = (f["particles/numberDensity"], f["particles/freeSurface"],
                         f["particles/pressure"])
        print(t + ": " + "  ".join(
            f"{i}: x {x[i, 0] * 1e3:.4f} y {x[i, 1] * 1e3:.4f} u {u[i, 0]:+.4f} {u[i, 1]:+.4f} "
            f"n/n0 {n[i] / N0:.3f} surface {surface[i]} p {p[i]:.1f}" for i in args.particles))


if __name__ == "__main__":
    main()
