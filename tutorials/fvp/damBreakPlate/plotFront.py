#!/usr/bin/python3
"""Plot the dam break released by the plate: front position x_f and residual column height eta
against t, written to <case>/front.png.

    plotFront.py [case]        (default: the directory of this script)

x_f is the surge front of the bulk fluid measured from the left wall (surgeFront, n >= 0.8 n0),
eta the height of the bulk fluid next to the left wall (columnHeight). The plate starts at t = 0,
so the gap under it is 2 m/s * t high (the plate is out of the water at t = 0.06 s): the column
leaves through it, not all at once as in the classical dam break. There is no experiment for this fluid-only case (the paper's headline is
the case with cylinders), so the plot shows the run alone with the geometry for scale.
"""
import glob
import os
import sys

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "..", "..", "bin"))
import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from fvpDatLib import read_dat  # noqa: E402

TANK, COLUMN_W, COLUMN_H, PLATE_SPEED = 0.26, 0.06, 0.12, 2.0


def series(case, obj, name, column):
    """Time and `column` of postProcessing/<obj>/*/<name>, joined over restarts."""
    dirs = glob.glob(os.path.join(case, "postProcessing", obj, "*", name))
    if not dirs:
        raise SystemExit(f"{case}: no postProcessing/{obj}/*/{name}: run the case first")
    dirs.sort(key=lambda p: float(os.path.basename(os.path.dirname(p))))
    t, y = np.zeros(0), np.zeros(0)
    for path in dirs:
        names, _, data = read_dat(path)
        if data.size == 0:
            continue
        if t.size:  # a restart overwrites the times it repeats
            keep = t < data[0, 0]
            t, y = t[keep], y[keep]
        t = np.concatenate([t, data[:, 0]])
        y = np.concatenate([y, data[:, names.index(column)]])
    return t, y


def main():
    case = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else here)
    t, xf = series(case, "front", "surgeFront.dat", "x_f")
    th, eta = series(case, "height", "columnHeight.dat", "eta")

    fig, (axf, axh) = plt.subplots(1, 2, figsize=(11, 4.3))
    axf.plot(t, xf, "-", label="front $x_f$ (bulk fluid)")
    axf.axhline(COLUMN_W, color="0.5", ls=":", lw=1, label="plate, x = 0.06 m")
    axf.axhline(TANK, color="k", ls="--", lw=1, label="right wall, x = 0.26 m")
    axf.set_xlabel("t (s)")
    axf.set_ylabel("$x_f$ (m)")
    axf.set_ylim(0, 0.28)
    axf.grid(alpha=0.3)
    axf.legend(fontsize=8, loc="lower right")

    axh.plot(th, eta, "-", label=r"residual height $\eta$ at the left wall")
    axh.plot(th, PLATE_SPEED * np.clip(th, 0, None), ":", color="0.5", lw=1,
             label="plate's lower edge, 2 m/s t")
    axh.axhline(COLUMN_H, color="k", ls="--", lw=1, label="initial height 0.12 m")
    axh.set_xlabel("t (s)")
    axh.set_ylabel(r"$\eta$ (m)")
    axh.set_ylim(0, 0.15)  # clips the plate's edge, out of the water from t = 0.06 s
    axh.grid(alpha=0.3)
    axh.legend(fontsize=8, loc="upper right")
    fig.suptitle("Dam break released by a plate pulled up at 2 m/s (no experimental reference)")
    fig.tight_layout()
    out = os.path.join(case, "front.png")
    fig.savefig(out, dpi=120)

    ok = np.isfinite(xf)
    if np.any(ok):
        reached = t[ok & (xf >= TANK - 0.005)]
        arrival = f"{reached[0]:.3f} s" if reached.size else "not within the run"
        print(f"front at t = {t[ok][-1]:.3f} s: {xf[ok][-1]:.4f} m; "
              f"reaches the right wall (x_f >= 0.255 m) at {arrival}")
    okh = np.isfinite(eta)
    if np.any(okh):
        print(f"residual height at t = {th[okh][-1]:.3f} s: {eta[okh][-1]:.4f} m")
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
