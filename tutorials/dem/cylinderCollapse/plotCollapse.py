#!/usr/bin/python3
"""Plot and tabulate the cylinder-collapse runs: x_aver/L and y_aver/L against t (eq. 48) for
each layer count with the ensemble band, the initial centroid against the geometric reference
(shared/validation/zhang2009_initial_com_geometry.csv), the arrival at the right wall (single run
and ensemble mean ± sd, min-max) and the largest overlap.

    plotCollapse.py 6 8 10 12
"""
import glob
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "bin"))
import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from fvpDatLib import read_dat  # noqa: E402

here = os.path.dirname(os.path.abspath(__file__))
reference = os.environ.get(
    "OPENFVP_VALIDATION",
    os.path.join(here, "..", "..", "..", "..", "shared", "validation"))


def column(path, name):
    names, _, data = read_dat(path)
    return data[:, 0], data[:, names.index(name)]


def arrival(case):
    files = glob.glob(os.path.join(case, "postProcessing", "arrival", "*", "wallArrival.dat"))
    for f in files:
        _, _, data = read_dat(f)
        if len(data):
            return data[0, 0]
    return float("nan")


def max_overlap(case):
    best = float("nan")
    for f in glob.glob(os.path.join(case, "postProcessing", "overlap", "*", "overlapStats.dat")):
        names, _, data = read_dat(f)
        if len(data):
            j = [k for k, n in enumerate(names) if n.startswith("max")][0]
            best = np.nanmax([best, data[:, j].max()])
    return best


def reference_rows():
    path = os.path.join(reference, "zhang2009_initial_com_geometry.csv")
    rows = {}
    if os.path.isfile(path):
        for line in open(path):
            if line.startswith("#") or line.startswith("layers"):
                continue
            v = line.strip().split(",")
            rows[int(v[0])] = (float(v[2]), float(v[3]))
    return rows


def main():
    layers = [int(a) for a in sys.argv[1:]] or [6, 8, 10, 12]
    ref = reference_rows()
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.5), sharex=True)
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    table = ["| layers | x/L(t=-1) | reference | y/L(t=-1) | reference | arrival (single) [s] | "
             "arrival, ensemble mean ± sd [min, max] [s] | members | max overlap/D |",
             "|---|---|---|---|---|---|---|---|---|"]
    for k, n in enumerate(layers):
        case = os.path.join(here, f"layers{n}")
        series = glob.glob(os.path.join(case, "postProcessing", "centroid", "*", "centroid.dat"))
        if not series:
            print(f"plotCollapse: no centroid series in {case}; skipped")
            continue
        series.sort(key=lambda p: float(os.path.basename(os.path.dirname(p))))
        t = np.concatenate([column(s, "x_aver/L")[0] for s in series])
        x = np.concatenate([column(s, "x_aver/L")[1] for s in series])
        y = np.concatenate([column(s, "y_aver/L")[1] for s in series])
        c = colours[k % len(colours)]
        keep = t >= 0
        axes[0].plot(t[keep], x[keep], color=c, label=f"{n} layers")
        axes[1].plot(t[keep], y[keep], color=c, label=f"{n} layers")
        reduced = os.path.join(case, "ensemble", "centroid.dat")
        members = sorted(glob.glob(os.path.join(case, "ensemble", "member*")))
        arrivals = [arrival(m) for m in members]
        arrivals = [a for a in arrivals if np.isfinite(a)]
        if os.path.isfile(reduced):
            names, _, data = read_dat(reduced)
            te = data[:, 0]
            sel = te >= 0
            for ax, q in ((axes[0], "x_aver/L"), (axes[1], "y_aver/L")):
                lo = data[:, names.index(f"min({q})")]
                hi = data[:, names.index(f"max({q})")]
                ax.fill_between(te[sel], lo[sel], hi[sel], color=c, alpha=0.2, linewidth=0)
        x0, y0 = x[0], y[0]
        rx, ry = ref.get(n, (float("nan"), float("nan")))
        ens = "-"
        if arrivals:
            a = np.array(arrivals)
            sd = a.std(ddof=1) if len(a) > 1 else 0.0
            ens = f"{a.mean():.4f} ± {sd:.4f} [{a.min():.4f}, {a.max():.4f}]"
        table.append(f"| {n} | {x0:.5f} | {rx:.5f} | {y0:.5f} | {ry:.5f} | {arrival(case):.4f} | "
                     f"{ens} | {len(members)} | {max_overlap(case):.5f} |")
    for ax, q in ((axes[0], "x_aver / L"), (axes[1], "y_aver / L")):
        ax.set_xlabel("t [s] (plate removed at t = 0)")
        ax.set_ylabel(q)
        ax.grid(True, alpha=0.3)
    axes[0].legend(fontsize=8)
    fig.suptitle("Collapse of cylinder layers: mass centre (eq. 48), band = ensemble min-max")
    fig.tight_layout()
    fig.savefig(os.path.join(here, "collapse.png"), dpi=120)
    with open(os.path.join(here, "results.md"), "w") as f:
        f.write("# Cylinder collapse: results\n\n" + "\n".join(table) + "\n")
    print("\n".join(table))


if __name__ == "__main__":
    main()
