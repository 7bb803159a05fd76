#!/usr/bin/python3
"""Where a floating cylinder's pressure zero lies (docs/validation/damBreakCylinders.md, "The
floating body's missing buoyancy"), from the state files of a run of this tutorial.

  pressureProfile.py <case> [--times 0.75 1]      e.g. pressureProfile.py rho500

For each state time: the water away from the body (x < 0.03 m or x > 0.09 m, deeper than 10 mm
below its top particle) fitted by p = rho g s (y0 - y), printing the slope s and the level
(surfaceElevation's, the run's `level` function object, at that time) minus y0 in dl; the body's
centre below y0 in dl; inside the body, the fit of its particles with p > 0 (slope against
rho_w g, and where it reaches zero above the centre, in dl) and how many of its particles have
p = 0. Single snapshots of a bobbing body: rough. numpy only (/usr/bin/python3); the state
reader is tutorials/fvp/hydrostaticTank/relaxInitialState.py of the source tree.
"""
import argparse
import glob
import os
import sys

import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
for root in (os.path.join(here, "..", "..", ".."), os.environ.get("OPENFVP_ROOT", here)):
    if os.path.isfile(os.path.join(root, "tutorials", "fvp", "hydrostaticTank", "relaxInitialState.py")):
        sys.path.insert(0, os.path.join(root, "tutorials", "fvp", "hydrostaticTank"))
        break
from relaxInitialState import entry, read  # noqa: E402

RHO_G = 1000.0 * 9.81
DL = 2.0e-3
FLUID, SOLID = 0, 1


def level_at(case, t):
    rows = []
    for f in glob.glob(os.path.join(case, "postProcessing", "level", "*", "surfaceElevation.dat")):
        rows += [[float(v) for v in l.split()] for l in open(f) if l.strip() and l[0] != "#"]
    rows = np.array(rows)
    return np.nanmean(rows[np.argmin(abs(rows[:, 0] - t)), 1:])


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("case")
    ap.add_argument("--times", nargs="+", default=["0.75", "1"])
    a = ap.parse_args()
    for t in a.times:
        e = read(os.path.join(a.case, t, "state.fvp"))
        pos = np.frombuffer(entry(e, "particles/position")[3], "<f8").reshape(-1, 2)
        typ = np.frombuffer(entry(e, "particles/type")[3], "<i4")
        p = np.frombuffer(entry(e, "particles/pressure")[3], "<f8")
        far = (typ == FLUID) & ((pos[:, 0] < 0.03) | (pos[:, 0] > 0.09))
        deep = far & (pos[:, 1] < pos[far, 1].max() - 0.01)
        c = np.polyfit(pos[deep, 1], p[deep], 1)
        y0 = -c[1] / c[0]
        body = typ == SOLID
        yc = pos[body, 1].mean()
        wet = body & (p > 0)
        cb = np.polyfit(pos[wet, 1], p[wet], 1)
        print(f"t = {t} s: water slope {-c[0] / RHO_G:.3f} rho g, level - y0 = "
              f"{(level_at(a.case, float(t)) - y0) / DL:.2f} dl, y0 - body centre = "
              f"{(y0 - yc) / DL:.2f} dl; in the body: slope {-cb[0] / RHO_G:.2f} rho_w g, zero "
              f"{(-cb[1] / cb[0] - yc) / DL:.2f} dl above the centre, {int((body & (p == 0)).sum())}"
              f" of {int(body.sum())} particles at p = 0")


if __name__ == "__main__":
    main()
