#!/usr/bin/python3
"""Linear stability of resting water on a particle lattice under the full pressure gradient (2D).

  pminFlutter.py [--lattice triangular|square] [--gradient pmin|pmin_corrected|repulsion]
                 [--size 10] [--dl 2e-3]

latticeStability.py keeps, of the pmin gradient under hydrostatic pressure, only its isotropic
repulsion (p_i - p^_i) (d/n0) sum_j (w/r) e_ij. This script keeps the whole acceleration

    a_i = -(d/n0) sum_j (p_j - p^_i) (w_ij/r_ij) e_ij - g,    p = rho g (H - y) at the current
                                                               positions, p^_i = min(p_i, p_j),

whose other part, the diff gradient of the linear field, g (d/n0) sum_j w e (e.y), is exact on
the lattice but not on a displaced one, and whose pair forces are not antisymmetric: its
Jacobian J is not symmetric, and eigenvalues lambda of u'' = lambda u can be complex, a growing
oscillation (flutter) that a symmetric analysis does not see. The pressure perturbation q of the
PPE holds the displacements to zero discrete divergence C (METHOD §3.2): u'' = P J u, P = I - G
(C G)^+ C on null(C), G the diff gradient of q. Growth rate sigma = max Re sqrt(lambda), printed
in sqrt(g/dl) and in 1/s at --dl. Periodic patch of --size x --size particles, dl = 1, Jacobian
by central differences.

--gradient pmin_corrected: B_i^-1 sum_j (p_j - p_i) (w/r) e_ij + the same repulsion, B_i =
sum_j w e (x) e (the form `pmin_corrected` of system/fvpSchemes.yaml): the linear field is exact
on any cloud, the repulsion stays. --gradient repulsion: the repulsion alone (the model of
latticeStability.py).

At r_e = 3.1 dl (asin kernel): the square lattice 0.81 sqrt(g/dl) (57 1/s at 2 mm, real: the
column sliding of docs/validation/hydrostatic.md, cause 2) with each form; the triangular lattice
0.18 sqrt(g/dl) (13 1/s, complex) with pmin and 0 (neutral) with pmin_corrected or the repulsion
alone (docs/validation/hydrostatic.md, "The flutter of the pmin gradient"). numpy only
(/usr/bin/python3).
"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import latticeStability  # noqa: E402

RE = 3.1
DIM = 2
weight = latticeStability.weight("fvpAsin", RE)


def patch(kind, size):
    if kind == "square":
        x = np.array([(i, j) for j in range(size) for i in range(size)], float)
        return x, np.array([size, size], float)
    a = (4.0 / 3.0) ** 0.25        # the square lattice's area per particle
    h = a * np.sqrt(3.0) / 2.0
    rows = size + size % 2         # an even number of rows tiles the period
    x = np.array([((i + 0.5 * (j % 2)) * a, j * h) for j in range(rows) for i in range(size)])
    return x, np.array([size * a, rows * h])


class Cloud:
    def __init__(self, x, period):
        d = x[None, :, :] - x[:, None, :]
        d -= period * np.round(d / period)
        r = np.sqrt((d ** 2).sum(-1))
        np.fill_diagonal(r, np.inf)
        self.inside = r < RE
        safe = np.where(self.inside, r, 1.0)
        self.w = np.where(self.inside, weight(r), 0.0)
        self.e = d / safe[:, :, None]
        self.dy = d[:, :, 1]
        self.wOverR = self.w / safe            # w / r, the pair factor of every operator


def acceleration(x, period, n0, form):
    c = Cloud(x, period)
    # p_j - p_i = -(y_j - y_i) (rho = g = 1); p^_i - p_i = min(0, min_j (p_j - p_i))
    dp = np.where(c.inside, -c.dy, 0.0)
    ref = np.minimum(0.0, np.where(c.inside, dp, np.inf).min(1))
    asym = (c.wOverR[:, :, None] * c.e).sum(1)              # sum_j (w/r) e_ij
    diff = ((dp * c.wOverR)[:, :, None] * c.e).sum(1)       # sum_j (p_j - p_i) (w/r) e_ij
    repulsion = (DIM / n0) * (-ref)[:, None] * asym
    if form == "pmin":
        grad = (DIM / n0) * diff + repulsion
    elif form == "pmin_corrected":
        b = np.einsum("ij,ijk,ijl->ikl", c.w, c.e, c.e)
        grad = np.linalg.solve(b, diff[:, :, None])[:, :, 0] + repulsion
    else:   # the repulsion alone, the hydrostatic part exact (latticeStability.py)
        grad = repulsion - np.array([0.0, 1.0])
    return -grad - np.array([0.0, 1.0])


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--lattice", choices=["triangular", "square"], default="triangular")
    ap.add_argument("--gradient", choices=["pmin", "pmin_corrected", "repulsion"], default="pmin")
    ap.add_argument("--size", type=int, default=10, help="particles per side of the patch")
    ap.add_argument("--dl", type=float, default=2e-3, help="spacing for the rate in 1/s, m")
    args = ap.parse_args()
    x0, period = patch(args.lattice, args.size)
    n = len(x0)
    c = Cloud(x0, period)
    n0 = c.w[0].sum()
    a0 = acceleration(x0, period, n0, args.gradient)
    assert np.abs(a0).max() < 1e-12, "the lattice at rest is not an equilibrium"
    eps = 1e-6
    jac = np.zeros((2 * n, 2 * n))
    for k in range(2 * n):
        xp, xm = x0.copy(), x0.copy()
        xp.flat[k] += eps
        xm.flat[k] -= eps
        jac[:, k] = ((acceleration(xp, period, n0, args.gradient)
                      - acceleration(xm, period, n0, args.gradient)) / (2 * eps)).ravel()
    # Divergence C (rows: particles, columns: displacement components) and the gradient G of a
    # pressure perturbation, both the diff operators of the lattice.
    ex = (DIM / n0) * c.wOverR * c.e[:, :, 0]
    ey = (DIM / n0) * c.wOverR * c.e[:, :, 1]
    gx, gy = ex - np.diag(ex.sum(1)), ey - np.diag(ey.sum(1))
    div = np.zeros((n, 2 * n))
    div[:, 0::2], div[:, 1::2] = gx, gy
    grad = np.zeros((2 * n, n))
    grad[0::2, :], grad[1::2, :] = gx, gy
    proj = np.eye(2 * n) - grad @ np.linalg.pinv(div @ grad, rcond=1e-10) @ div
    _, s, vt = np.linalg.svd(div)
    free = vt[np.sum(s > 1e-8 * s.max()):].T               # displacements with C u = 0
    lam = np.linalg.eigvals(free.T @ proj @ jac @ free)
    sigma = np.sqrt(lam.astype(complex))
    sigma = np.where(sigma.real < 0, -sigma, sigma)
    k = np.argmax(sigma.real)
    scale = np.sqrt(9.81 / args.dl)
    print(f"{args.lattice} lattice, {args.gradient}, {n} particles, n0 = {n0:.6f}, "
          f"{free.shape[1]} divergence-free modes")
    print(f"largest growth rate {sigma[k].real:.4f} sqrt(g/dl) = {sigma[k].real * scale:.2f} 1/s "
          f"at dl = {args.dl:g} m (lambda = {lam[k].real:+.4f} {lam[k].imag:+.4f}i: "
          f"{'flutter' if abs(lam[k].imag) > 1e-6 else 'divergence'})"
          if sigma[k].real > 1e-3 else "no growing mode (neutral)")


if __name__ == "__main__":
    main()
