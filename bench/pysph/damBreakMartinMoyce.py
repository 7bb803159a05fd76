#!/usr/bin/python3
"""Martin & Moyce (1952) dam break, n^2 = 2, in PySPH (peer of OpenFVP's tutorials/fvp/damBreak mm2).

The same case as OpenFVP's mm2-<a/dl> (tutorials/fvp/damBreak): a water column of width
a = 0.05715 m and height n^2 a = 2a against the left wall of a tank 7a long with walls
floor/left/right, 3a high, open top; water rho = 1000 kg/m^3, mu = 1e-3 Pa s (nu = 1e-6 m^2/s),
g = 9.81 m/s^2, released from rest at t = 0, to t = 0.25 s.

Fluid particles on the same cell-centred lattice as OpenFVP's fluidBlock: x = (i + 1/2) dx,
y = (j + 1/2) dx, dx = a / res (res = 20: 20 x 40 = 800 particles). Walls: 4 layers of fixed
particles at the same spacing behind each wall face (x < 0, x > 7a, y < 0), as PySPH's
dam_break_2d.py (4 layers without --staggered-grid).

Scheme: PySPH's dam_break_2d.py default, WCSPHScheme (Tait EOS, gamma = 7, Hughes-Graham
correction on the walls, Ferrari's update of h, XSPH), WendlandQuintic kernel, h = 1.3 dx,
c0 = 10 sqrt(2 g n^2 a), artificial viscosity alpha = 0.1, beta = 0, PECIntegrator, adaptive
time step (CFL 0.3, start dt = 0.125 h / c0, the first 50 steps damped). Added here: the real
viscosity nu = 1e-6 (LaminarViscosity), which the example leaves out (nu = 0). All of these are
options (see --help).

Measured in a post-step callback every --sample-interval s (default 0.002 s, like OpenFVP's
surgeFront/columnHeight function objects), written to <output_dir>/frontHeight.csv:
  bulk particle  fluid particle with at least --bulk-fraction (default 0.5) of the neighbour
                 count n_int of an interior particle, counting fluid and wall particles within
                 the kernel radius 2 h0 = 2.6 dx (itself included; n_int = 21 on the lattice)
  front x_f      largest x of bulk particles (the wall face is x = 0); Z = x_f/a,
                 T = n t sqrt(g/a)
  height eta     largest y of bulk particles with x <= 2 dx (the floor is y = 0);
                 H = eta/(n^2 a), tau = t sqrt(g/a)
The callback's own time is reported apart ("callback time").

    /usr/bin/python3 damBreakMartinMoyce.py -d /tmp/pysph-db --disable-output
    /usr/bin/python3 damBreakMartinMoyce.py --res 40 --tf 0.1 -d /tmp/pysph-db40 --disable-output
Serial unless --openmp is given (PySPH's default).
"""
import os
import time

import numpy as np
from scipy.spatial import cKDTree

from pysph.base.kernels import WendlandQuintic
from pysph.base.utils import get_particle_array
from pysph.solver.application import Application
from pysph.sph.integrator import PECIntegrator
from pysph.sph.scheme import WCSPHScheme

A = 0.05715          # column width a [m] (2.25 in)
N2 = 2.0             # n^2 = column height / width
TANK = 7.0           # tank length / a
WALL_H = N2 + 1.0    # wall height / a (OpenFVP's tank: (n^2 + 1) a)
RHO0 = 1000.0        # kg/m^3
NU = 1.0e-6          # m^2/s (mu = 1e-3 Pa s)
G = 9.81             # m/s^2
GAMMA = 7.0
LAYERS = 4           # wall particle layers
END_TIME = 0.25      # s


class DamBreakMartinMoyce(Application):

    def add_user_options(self, group):
        group.add_argument("--res", type=int, default=20, dest="res",
                           help="a/dx, fluid particles across the column (default 20)")
        group.add_argument("--hdx", type=float, default=1.3, dest="hdx",
                           help="h/dx (default 1.3, as dam_break_2d.py)")
        group.add_argument("--c0-factor", type=float, default=10.0, dest="c0_factor",
                           help="c0 = factor * sqrt(2 g n^2 a) (default 10)")
        group.add_argument("--nu", type=float, default=NU, dest="nu",
                           help="kinematic viscosity (default 1e-6, water; 0 as the example)")
        group.add_argument("--bulk-fraction", type=float, default=0.5, dest="bulk_fraction",
                           help="bulk particles have >= this fraction of an interior "
                                "particle's neighbours within 2 h0 (default 0.5)")
        group.add_argument("--bulk-fraction-alt", type=float, default=0.8,
                           dest="bulk_fraction_alt",
                           help="a second fraction, written as x_f_alt, eta_alt (default 0.8: "
                                "like OpenFVP's n >= 0.8 n0, it leaves out the free-surface "
                                "layer too)")
        group.add_argument("--sample-interval", type=float, default=0.002,
                           dest="sample_interval",
                           help="time between front/height samples (default 0.002 s)")

    def consume_user_options(self):
        o = self.options
        self.res = o.res
        self.dx = A / o.res
        self.hdx = o.hdx
        self.h0 = o.hdx * self.dx
        self.c0 = o.c0_factor * np.sqrt(2.0 * G * N2 * A)
        self.nu = o.nu
        self.bulk_fraction = o.bulk_fraction
        self.bulk_fraction_alt = o.bulk_fraction_alt
        self.sample_interval = o.sample_interval
        self.rows = []
        self.next_sample = 0.0
        self.callback_time = 0.0

    def create_scheme(self):
        # The values here are placeholders: configure_scheme sets the ones that depend on
        # the options (c0, h0).
        return WCSPHScheme(
            ["fluid"], ["boundary"], dim=2, rho0=RHO0, c0=1.0, h0=1.0, hdx=1.3, gy=-G,
            alpha=0.1, beta=0.0, gamma=GAMMA, nu=NU, hg_correction=True, update_h=True)

    def configure_scheme(self):
        self.scheme.configure(c0=self.c0, h0=self.h0, hdx=self.hdx, nu=self.nu)
        dt = 0.125 * self.h0 / self.c0
        self.scheme.configure_solver(
            kernel=WendlandQuintic(dim=2), integrator_cls=PECIntegrator, tf=END_TIME, dt=dt,
            adaptive_timestep=True, n_damp=50, fixed_h=False, pfreq=1000000)

    def create_particles(self):
        dx, res = self.dx, self.res
        # Fluid: the cell-centred lattice of OpenFVP's fluidBlock [0, a] x [0, n^2 a].
        i, j = np.meshgrid(np.arange(res), np.arange(int(round(N2 * res))), indexing="ij")
        xf = ((i + 0.5) * dx).ravel()
        yf = ((j + 0.5) * dx).ravel()
        # Walls: LAYERS layers behind the faces x = 0 (left), x = 7a (right), y = 0 (floor);
        # the floor rows run under the side walls (corners filled).
        nx, ny = int(round(TANK * res)), int(round(WALL_H * res))
        k = np.arange(LAYERS)
        xs, ys = [], []
        # floor
        fx, fy = np.meshgrid(np.arange(-LAYERS, nx + LAYERS), k, indexing="ij")
        xs.append((fx + 0.5) * dx)
        ys.append(-(fy + 0.5) * dx)
        # left and right walls
        wk, wj = np.meshgrid(k, np.arange(ny), indexing="ij")
        xs.append(-(wk + 0.5) * dx)
        ys.append((wj + 0.5) * dx)
        xs.append(TANK * A + (wk + 0.5) * dx)
        ys.append((wj + 0.5) * dx)
        xb = np.concatenate([v.ravel() for v in xs])
        yb = np.concatenate([v.ravel() for v in ys])
        m = dx * dx * RHO0
        fluid = get_particle_array(name="fluid", x=xf, y=yf, h=self.h0, m=m, rho=RHO0)
        boundary = get_particle_array(name="boundary", x=xb, y=yb, h=self.h0, m=m, rho=RHO0)
        self.scheme.setup_properties([fluid, boundary])
        self.xb, self.yb = xb, yb
        self.radius = 2.0 * self.h0  # WendlandQuintic support (radius_scale 2)
        pts = np.column_stack([np.concatenate([xf, xb]), np.concatenate([yf, yb])])
        counts = cKDTree(pts).query_ball_point(pts[: xf.size], self.radius, return_length=True)
        self.n_interior = int(counts.max())
        print(f"fluid particles: {xf.size}  wall particles: {xb.size}  dx = {dx:.6g} m  "
              f"h0 = {self.h0:.6g} m  c0 = {self.c0:.6g} m/s  nu = {self.nu:g} m^2/s  "
              f"interior neighbour count (2 h0) = {self.n_interior}")
        return [fluid, boundary]

    def sample(self, t, fluid):
        x, y = fluid.x.copy(), fluid.y.copy()
        pts = np.column_stack([np.concatenate([x, self.xb]), np.concatenate([y, self.yb])])
        counts = cKDTree(pts).query_ball_point(pts[: x.size], self.radius, return_length=True)
        s = np.sqrt(G / A)
        row = [t]
        for frac in (self.bulk_fraction, self.bulk_fraction_alt):
            bulk = counts >= frac * self.n_interior
            xf = float(x[bulk].max()) if bulk.any() else float("nan")
            band = bulk & (x <= 2.0 * self.dx)
            eta = float(y[band].max()) if band.any() else float("nan")
            row += [xf, int(bulk.sum()), xf / A, np.sqrt(N2) * t * s,
                    eta, eta / (N2 * A), t * s]
        self.rows.append(row + [float(x.max())])

    def post_step(self, solver):
        if solver.t + 1e-12 < self.next_sample:
            return
        t0 = time.perf_counter()
        self.sample(solver.t, self.particles[0])
        while self.next_sample <= solver.t + 1e-12:
            self.next_sample += self.sample_interval
        self.callback_time += time.perf_counter() - t0

    def write_results(self, run_time):
        path = os.path.join(self.output_dir, "frontHeight.csv")
        steps = self.solver.count
        nf = self.particles[0].get_number_of_particles()
        with open(path, "w") as f:
            f.write(f"# PySPH WCSPH Martin & Moyce n^2 = 2, a/dx = {self.res}, fluid particles "
                    f"{nf}, bulk = >= {self.bulk_fraction:g} x {self.n_interior} neighbours "
                    f"within {self.radius:.6g} m\n")
            f.write(f"# steps {steps} run time {run_time:.6g} s callback time "
                    f"{self.callback_time:.6g} s\n")
            f.write("# x_f_alt ... tau_alt: the same with bulk = >= "
                    f"{self.bulk_fraction_alt:g} x {self.n_interior}; x_max over all fluid\n")
            f.write("t,x_f,bulk,Z,T,eta,H,tau,"
                    "x_f_alt,bulk_alt,Z_alt,T_alt,eta_alt,H_alt,tau_alt,x_max\n")
            for r in self.rows:
                f.write(",".join(f"{v:.10g}" for v in r) + "\n")
        print(f"PYSPH fluid particles {nf} wall particles {self.particles[1].get_number_of_particles()}")
        print(f"PYSPH {steps} steps in {run_time:.6g} s run time (callback {self.callback_time:.4g} s), "
              f"{nf * steps / run_time:.6g} particle-steps per second; results {path}")


if __name__ == "__main__":
    app = DamBreakMartinMoyce()
    app.setup()
    app.sample(0.0, app.particles[0])
    app.next_sample = app.sample_interval
    t0 = time.perf_counter()
    app.solve()
    run = time.perf_counter() - t0
    app.write_results(run)
