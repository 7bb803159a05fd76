#!/usr/bin/python3
"""Growth rates of a resting water column with a free surface, one PISO step linearised (2D).

  freeSurfaceModes.py [--nx 10] [--ny 20] [--gradient pmin|pmin_corrected] [--source blend|div_proj]
                      [--seeded-run T]

pminFlutter.py linearises the bulk; this script the whole column: a strip of --nx columns of the
triangular lattice (periodic along x), --ny fluid rows on a floor of one wall and two dummy rows
(dummies in n_i only, METHOD §5.3), a free surface on top (n_i < beta n0: p = 0, METHOD §5.1).
The step is METHOD §6.3 with one corrector and no viscosity: r* = r + dt u, u~ = u + dt g, the
PPE of eq. 20 (kappa_L = 1) with the source --source (blend: gamma --gamma), negative pressure
clipped, u' = u~ - dt grad p in the form --gradient, r' = r + dt u'. The base is the column
settled under that step with a velocity damping (the lattice's top rows are not an equilibrium);
the Jacobian of the undamped step about it is taken by central differences over every fluid
position and velocity, and its eigenvalues mu give the growth rates ln|mu| / dt, printed in
sqrt(g/dl) and in 1/s at dl = 2 mm, with the largest mode's displacement by row from the top.
Units dl = g = rho = 1, dt = 0.007 sqrt(dl/g) (1e-4 s at 2 mm). numpy only (/usr/bin/python3);
--ny 20 takes about a minute, --ny 40 about eight.

Numbers (docs/validation/hydrostatic.md, "The free-surface mode"), --nx 10, blend: pmin 0.090
sqrt(g/dl) = 6.3 1/s, pmin_corrected 0.109 = 7.7 1/s, the same at --ny 20 and 40, both in the
top two rows. The Jacobian shows no growing bulk mode under pmin, where pminFlutter.py's
periodic patch finds the 12.7 1/s flutter and the seeded runs grow at every depth (below).

--seeded-run T: instead of the Jacobian, move every fluid particle of the settled column by a
seeded random offset of at most 0.01 dl along each axis and run the undamped step for T seconds
(at dl = 2 mm), printing the rms speed of rows 0, 1, 2, 5, 10 and 15 below the top every 0.05 s.
It reproduces what fvpFlow does with the seeded periodic column (pmin: the bulk grows at about
9 1/s; pmin_corrected: the bulk stays, the top rows grow slowly), which the Jacobian about the
exact settled lattice does not; likely because p^_i ties there between neighbours at the same
height, so the step is not differentiable and central differences average its branches.
"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import latticeStability  # noqa: E402

RE = 3.1                      # r_e / dl
RADIUS = 1.0 / np.sqrt(np.pi)  # R of the asin kernel, dl
FLUID, WALL, DUMMY = 0, 2, 3
GRAVITY = np.array([0.0, -1.0])
weight = latticeStability.weight("fvpAsin", RE)


class Column:
    def __init__(self, nx, ny):
        self.a = (4.0 / 3.0) ** 0.25          # the square lattice's area per particle
        self.rowHeight = self.a * np.sqrt(3.0) / 2.0
        self.period = nx * self.a
        x, kind = [], []
        for k in range(-3, ny):               # rows -1 (wall), -2 and -3 (dummy), 0.. fluid
            for m in range(nx):
                x.append(((m + 0.5 * (k % 2) + 0.25) * self.a, (k + 0.5) * self.rowHeight))
                kind.append(FLUID if k >= 0 else (WALL if k == -1 else DUMMY))
        self.x0 = np.array(x)
        kind = np.array(kind)
        self.fluid = kind == FLUID
        self.inPressure = kind != DUMMY       # the pressure sums: fluid and wall
        self.n0 = weight(np.linalg.norm(latticeStability.lattice("triangular", RE), axis=1)).sum()

    def pairs(self, x):
        d = x[None, :, :] - x[:, None, :]
        d[:, :, 0] -= self.period * np.round(d[:, :, 0] / self.period)
        r = np.sqrt((d ** 2).sum(-1))
        np.fill_diagonal(r, np.inf)
        near = r < RE
        return d, np.where(near, r, 1.0), near, np.where(near, weight(r), 0.0)


def step(col, xf, uf, args, source):
    """One PISO step (one corrector) of the fluid positions xf and velocities uf."""
    n0, dt = col.n0, args.dt
    x = col.x0.copy()
    x[col.fluid] = xf
    u = np.zeros_like(x)
    u[col.fluid] = uf
    xs = x.copy()
    xs[col.fluid] = xf + dt * uf
    d, r, near, w = col.pairs(xs)
    surface = (w.sum(1) < args.beta * n0) & col.inPressure
    ut = u.copy()
    ut[col.fluid] += dt * GRAVITY
    both = col.inPressure[:, None] & col.inPressure[None, :]
    wOverR = w / r
    du = ut[None, :, :] - ut[:, None, :]
    rhs = (2.0 / n0) * np.where(both, (du * d).sum(-1) / r * wOverR, 0.0).sum(1) / dt
    if source == "blend":
        nStart = col.pairs(x)[3].sum(1)
        rhs -= args.gamma / dt ** 2 * (nStart - n0) / n0
    coef = np.where(both, (2.0 / (RADIUS * n0)) * wOverR, 0.0)
    unknown = np.where(col.inPressure & ~surface)[0]
    lap = coef[np.ix_(unknown, unknown)] - np.diag(coef[unknown].sum(1))
    p = np.zeros(len(x))
    p[unknown] = np.linalg.solve(lap, rhs[unknown])
    p = np.maximum(p, 0.0)
    dp = np.where(both, p[None, :] - p[:, None], 0.0)
    ref = np.minimum(0.0, np.where(both & near, dp, np.inf).min(1))    # p^_i - p_i
    e = (wOverR / r)[:, :, None] * d * both[:, :, None]                 # (w/r) e_ij
    diffSum = (dp[:, :, None] * e).sum(1)
    repulsion = (2.0 / n0) * (-ref)[:, None] * e.sum(1)
    grad = (2.0 / n0) * diffSum + repulsion
    if args.grad == "pmin_corrected":
        unit = d / r[:, :, None]
        b = np.einsum("ij,ijk,ijl->ikl", w * both, unit, unit)
        regular = np.linalg.eigvalsh(b)[:, 0] >= 0.2 * n0 / 2.0
        corrected = np.zeros_like(grad)
        corrected[regular] = np.linalg.solve(b[regular], diffSum[regular][:, :, None])[:, :, 0]
        grad = np.where(regular[:, None], corrected + repulsion, grad)
    un = ut[col.fluid] - dt * grad[col.fluid]
    return xf + dt * un, un, surface


def seededRun(col, xf, args):
    rows = np.round(xf[:, 1] / col.rowHeight - 0.5).astype(int)
    depths = [k for k in (0, 1, 2, 5, 10, 15) if k <= rows.max()]
    x = xf + 0.01 * np.random.default_rng(1).uniform(-1.0, 1.0, xf.shape)
    u = np.zeros_like(x)
    stepsPerSecond = 1e4 * 0.007 / args.dt          # dt = 1e-4 s at 2 mm
    scale = np.sqrt(9.81 * 0.002)                   # sqrt(g dl) at 2 mm, m/s
    print("t [s] at 2 mm, rms speed [m/s] of the rows " +
          ", ".join(f"top-{k}" if k else "top" for k in depths) + ":")
    for s in range(1, int(round(args.seeded_run * stepsPerSecond)) + 1):
        x, u, _ = step(col, x, u, args, args.source)
        if s % int(round(0.05 * stepsPerSecond)) == 0:
            rms = [np.sqrt((u[rows == rows.max() - k] ** 2).sum(1).mean()) * scale for k in depths]
            print(f"  {s / stepsPerSecond:.2f}  " + "  ".join(f"{v:.1e}" for v in rms), flush=True)


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--nx", type=int, default=10, help="lattice columns (periodic)")
    ap.add_argument("--ny", type=int, default=20, help="fluid rows")
    ap.add_argument("--gradient", dest="grad", choices=["pmin", "pmin_corrected"],
                    default="pmin")
    ap.add_argument("--source", choices=["blend", "div_proj"], default="blend",
                    help="PPE source (the settling always uses blend)")
    ap.add_argument("--gamma", type=float, default=0.01, help="blend's gamma")
    ap.add_argument("--beta", type=float, default=0.97, help="surface test n_i < beta n0")
    ap.add_argument("--dt", type=float, default=0.007, help="time step, sqrt(dl/g)")
    ap.add_argument("--settle", type=int, default=2000, help="damped settling steps")
    ap.add_argument("--seeded-run", type=float, default=0.0,
                    help="seed the settled column and run it for this many seconds at 2 mm")
    args = ap.parse_args()
    col = Column(args.nx, args.ny)
    xf, uf = col.x0[col.fluid].copy(), np.zeros((col.fluid.sum(), 2))
    for _ in range(args.settle):
        xf, uf, surface = step(col, xf, uf, args, "blend")
        uf *= 0.995
    for _ in range(400):
        xf, uf, surface = step(col, xf, uf, args, "blend")
        uf *= 0.98
    uf[:] = 0.0
    drift = np.abs(step(col, xf, uf, args, args.source)[1]).max()
    nf = len(xf)
    print(f"settled column: {nf} fluid particles, {surface[col.fluid].sum()} on the free "
          f"surface; velocity after one undamped step {drift:.1e} sqrt(g dl)")
    if args.seeded_run > 0.0:
        seededRun(col, xf, args)
        return
    eps = 1e-7
    jac = np.zeros((4 * nf, 4 * nf))
    for k in range(4 * nf):
        plus = [xf.copy(), uf.copy()]
        minus = [xf.copy(), uf.copy()]
        part, kk = (0, k) if k < 2 * nf else (1, k - 2 * nf)
        plus[part].flat[kk] += eps
        minus[part].flat[kk] -= eps
        xp, up, _ = step(col, *plus, args, args.source)
        xm, um, _ = step(col, *minus, args, args.source)
        jac[:, k] = np.concatenate([((xp - xm) / (2 * eps)).ravel(),
                                    ((up - um) / (2 * eps)).ravel()])
    mu, vectors = np.linalg.eig(jac)
    rate = np.log(np.abs(mu)) / args.dt
    order = np.argsort(-rate)
    top = order[0]
    print(f"largest growth rate {rate[top]:.4f} sqrt(g/dl) = "
          f"{rate[top] * np.sqrt(9.81 / 0.002):.2f} 1/s at dl = 2 mm "
          f"({'oscillating' if abs(mu[top].imag) > 1e-9 else 'monotonic'})")
    dx = np.abs(vectors[:2 * nf, top]).reshape(nf, 2)
    rows = np.round(xf[:, 1] / col.rowHeight - 0.5).astype(int)
    size = np.array([np.sqrt((dx[rows == k] ** 2).sum())
                     for k in range(rows.max(), rows.min() - 1, -1)])
    size /= size.max()
    print("its displacement by row from the top:", " ".join(f"{s:.2f}" for s in size[:8]), "...")


if __name__ == "__main__":
    main()
