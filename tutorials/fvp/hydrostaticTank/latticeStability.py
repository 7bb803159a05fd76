#!/usr/bin/python3
"""Linear stability of a particle lattice under the pmin gradient's repulsion (2D).

  latticeStability.py [--grid 49]

Under hydrostatic pressure the pmin gradient (METHOD §3.1c) carries, besides the exact gradient
of the linear field, an isotropic repulsion: every particle i is pushed away from each neighbour
j by (Delta/rho) (d/n0) w(r_ij)/r_ij along e_ij, with Delta = p_i - p_hat_i (3 rho g dl at r_e =
3.1 dl: the neighbour 3 dl above). Linearised about a lattice, the particles' displacements u
obey  u'' = -(Delta d / (rho n0 dl^2)) D(k) u  with the dimensionless dynamical matrix

    D(k) = sum_j (1 - cos k.R_j) J(R_j),   J = dF/dR,  F(R) = -(R/|R|) w(|R|)/|R|  (dl = 1).

The PPE holds every displacement that changes the number density at first order, so only the
modes with g(k).u = 0, g = sum_j w'(R_j) e_j sin(k.R_j), are free (both polarisations where
g = 0, e.g. at the zone boundary). A negative eigenvalue lambda of D restricted to those modes
grows at sigma^2 = -lambda d Delta / (rho n0 dl^2); for Delta = 3 rho g dl:
sigma^2 = -6 (lambda / n0) g / dl.

Prints min lambda/n0 over a grid of wave vectors for the square lattice of spacing dl and the
triangular lattice of the same area per particle (nearest neighbours a = dl (4/3)^(1/4)), for
the asin kernel of eq. 11 and the MPS kernel at r_e = 2.1 and 3.1 dl. Negative: the lattice is
unstable. The square lattice at r_e = 3.1 dl gives -0.108, sigma = sqrt(0.65 g/dl): the column
sliding of docs/validation/hydrostatic.md, cause 2. numpy only (/usr/bin/python3).
"""
import argparse

import numpy as np


def weight(kind, re):
    radius = 1.0 / np.sqrt(np.pi)
    if kind == "fvpAsin":
        return lambda r: np.where(r < re, np.arcsin(np.minimum(1.0, radius / np.maximum(r, radius)))
                                  - np.arcsin(radius / re), 0.0)
    return lambda r: np.where(r < re, re / np.maximum(r, 1e-12) - 1.0, 0.0)


def lattice(kind, re, half=8):
    if kind == "square":
        nodes = [(i, j) for i in range(-half, half + 1) for j in range(-half, half + 1)]
    else:
        a = (4.0 / 3.0) ** 0.25
        h = a * np.sqrt(3.0) / 2.0
        nodes = [((i + 0.5 * (j % 2)) * a, j * h) for i in range(-half, half + 1)
                 for j in range(-half, half + 1)]
    x = np.array(nodes, float)
    r = np.linalg.norm(x, axis=1)
    return x[(r > 1e-12) & (r < re)]


def most_negative(w, nodes, grid):
    r = np.linalg.norm(nodes, axis=1)
    e = nodes / r[:, None]
    eps = 1e-6

    def force(rv):
        d = np.linalg.norm(rv)
        return -rv / d * w(d) / d

    jac = np.zeros((len(nodes), 2, 2))
    for n, rv in enumerate(nodes):
        for axis in range(2):
            d = np.zeros(2)
            d[axis] = eps
            jac[n, :, axis] = (force(rv + d) - force(rv - d)) / (2 * eps)
    dw = (w(r + eps) - w(r - eps)) / (2 * eps)
    worst = np.inf
    for kx in np.linspace(-1.2 * np.pi, 1.2 * np.pi, grid):
        for ky in np.linspace(-1.2 * np.pi, 1.2 * np.pi, grid):
            k = np.array([kx, ky])
            if np.linalg.norm(k) < 1e-9:
                continue
            phase = nodes @ k
            dyn = ((1.0 - np.cos(phase))[:, None, None] * jac).sum(axis=0)
            g = (dw[:, None] * e * np.sin(phase)[:, None]).sum(axis=0)
            if np.linalg.norm(g) > 1e-8 * np.abs(dw).max():
                t = np.array([-g[1], g[0]]) / np.linalg.norm(g)
                value = t @ dyn @ t
            else:
                value = np.linalg.eigvalsh(dyn).min()
            worst = min(worst, value)
    return worst / w(r).sum()


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--grid", type=int, default=49, help="wave vectors per axis (default 49)")
    a = ap.parse_args()
    print("| kernel | r_e / dl | square: min lambda/n0 | triangular: min lambda/n0 |")
    print("|---|---|---|---|")
    for kernel in ("fvpAsin", "mps"):
        for re in (2.1, 3.1):
            w = weight(kernel, re)
            sq = most_negative(w, lattice("square", re), a.grid)
            tri = most_negative(w, lattice("triangular", re), a.grid)
            print(f"| {kernel} | {re} | {sq:+.3f} | {tri:+.3f} |")


if __name__ == "__main__":
    main()
