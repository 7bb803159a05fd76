#!/usr/bin/python3
"""Compare the dam-break runs with the experiments (shared/validation/README.md §1) and write
damBreak_<case>.png and results.md.

Metrics (README §1.1; issue 4 item 6):
  front   RMS of (Z_sim - Z_exp) / Z_exp at the tabulated points with 0.8 <= T <= 3.3, without a
          shift and with the best single shift dT in [0, 0.3] added to the simulated times (the
          hand-lifted gate delays the experimental front); tolerance 5 % with the shift
          (Martin & Moyce), 10 % for Koshizuka & Oka (README §1.2).
  height  mean and max |H_sim - H_exp| at the tabulated points with tau <= 2.5 (mean <= 0.02).
T = n t sqrt(g/a) for the front, tau = t sqrt(g/a) for the height (no n), H = eta / (n^2 a).

    plotDamBreak.py --cases "mm2 mm1 ko" --resolutions "20 40 80"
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

reference = os.environ.get(
    "OPENFVP_VALIDATION", os.path.join(here, "..", "..", "..", "..", "shared", "validation"))

CASES = {
    "mm2": dict(title="Martin & Moyce (1952), $n^2 = 2$, a = 0.05715 m",
                front=["martin_moyce_n2_2_front_table2.csv"],
                extra=["martin_moyce_n2_2_front_lethe_digitised.csv"],
                height="martin_moyce_n2_2_height_table6.csv"),
    "mm1": dict(title="Martin & Moyce (1952), $n^2 = 1$, a = 0.05715 m",
                front=["martin_moyce_n2_1_front.csv"],
                extra=["martin_moyce_n2_1_front_trixi_digitised.csv"],
                height="martin_moyce_n2_1_height.csv"),
    "ko": dict(title="Koshizuka & Oka (1996), $n^2 = 2$, L = 0.146 m",
               front=["koshizuka_oka_1996_front.csv"], extra=[], height=None, tolerance=0.10),
}
FRONT_TOL, HEIGHT_TOL = 0.05, 0.02


def read_csv(name):
    path = os.path.join(reference, name)
    rows = [line.split(",") for line in open(path) if line.strip() and not line.startswith("#")]
    data = np.array([[float(v) for v in r[:2]] for r in rows[1:]])
    return data[:, 0], data[:, 1]


def series(case_dir, obj, x, y):
    path = os.path.join(case_dir, "postProcessing", obj, "0", obj_file(obj))
    names, _, data = read_dat(path)
    ok = np.isfinite(data[:, names.index(y)])
    return data[ok, names.index(x)], data[ok, names.index(y)]


def obj_file(obj):
    return {"front": "surgeFront.dat", "height": "columnHeight.dat"}[obj]


def front_rms(T, Z, Te, Ze, shift):
    sel = (Te >= 0.8) & (Te <= 3.3)
    if not np.any(sel) or T.size < 2:
        return float("nan")
    Ts = T + shift
    inside = sel & (Te <= Ts[-1]) & (Te >= Ts[0])
    if not np.any(inside):
        return float("nan")
    Zs = np.interp(Te[inside], Ts, Z)
    if np.count_nonzero(inside) < np.count_nonzero(sel):
        return float("nan")  # the run ended before the last tabulated point
    return float(np.sqrt(np.mean(((Zs - Ze[inside]) / Ze[inside]) ** 2)))


def best_shift(T, Z, Te, Ze):
    shifts = np.linspace(0.0, 0.3, 61)
    rms = [front_rms(T, Z, Te, Ze, s) for s in shifts]
    if all(np.isnan(rms)):
        return float("nan"), float("nan")
    k = int(np.nanargmin(rms))
    return float(shifts[k]), float(rms[k])


def height_error(tau, H, taue, He):
    sel = (taue <= 2.5) & (taue <= tau[-1])
    if np.count_nonzero(sel) < np.count_nonzero(taue <= 2.5):
        return float("nan"), float("nan")
    d = np.abs(np.interp(taue[sel], tau, H) - He[sel])
    return float(np.mean(d)), float(np.max(d))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cases", default="mm2 mm1 ko")
    ap.add_argument("--resolutions", default="20 40 80")
    ap.add_argument("--suffix", default="",
                    help="case directories <case>-<a/dl><suffix> (Allrun's LATTICE=triangular: "
                         "-triangular); the plots and the table get the suffix too")
    args = ap.parse_args()
    rows = []
    failed = False
    for c in args.cases.split():
        spec = CASES[c]
        fig, (axf, axh) = plt.subplots(1, 2, figsize=(11, 4.3))
        Te, Ze = read_csv(spec["front"][0])
        axf.plot(Te, Ze, "ko", label="experiment (" + spec["front"][0].split("_front")[0] + ")")
        for e in spec["extra"]:
            Tx, Zx = read_csv(e)
            axf.plot(Tx, Zx, "k^", mfc="none", ms=5, label="experiment, other digitisation")
        if spec["height"]:
            taue, He = read_csv(spec["height"])
            axh.plot(taue, He, "ko", label="experiment")
        for res in args.resolutions.split():
            d = os.path.join(here, f"{c}-{res}{args.suffix}")
            if not os.path.isdir(d):
                continue
            T, Z = series(d, "front", "T", "Z")
            tau, H = series(d, "height", "tau", "H")
            shift, rms_shift = best_shift(T, Z, Te, Ze)
            rms0 = front_rms(T, Z, Te, Ze, 0.0)
            hmean, hmax = (height_error(tau, H, taue, He) if spec["height"]
                           else (float("nan"), float("nan")))
            line, = axf.plot(T, Z, "-", label=f"OpenFVP a/dl = {res}")
            if np.isfinite(shift):
                axf.plot(T + shift, Z, "--", color=line.get_color(), lw=0.8,
                         label=f"  shifted by dT = {shift:.3f}")
            axh.plot(tau, H, "-", color=line.get_color(), label=f"OpenFVP a/dl = {res}")
            ok_front = np.isfinite(rms_shift) and rms_shift <= spec.get("tolerance", FRONT_TOL)
            ok_height = (not spec["height"]) or (np.isfinite(hmean) and hmean <= HEIGHT_TOL)
            failed |= not (ok_front and ok_height)
            rows.append((c, res, rms0, shift, rms_shift, hmean, hmax, ok_front and ok_height))
        axf.set_xlabel("T = n t (g/a)$^{1/2}$")
        axf.set_ylabel("Z = x / a")
        axf.set_xlim(0, 3.5)
        axf.grid(alpha=0.3)
        axf.legend(fontsize=7)
        axh.set_xlabel(r"$\tau$ = t (g/a)$^{1/2}$")
        axh.set_ylabel("H = $\\eta$ / ($n^2$ a)")
        axh.set_xlim(0, 4)
        axh.grid(alpha=0.3)
        axh.legend(fontsize=7)
        fig.suptitle(spec["title"])
        fig.tight_layout()
        fig.savefig(os.path.join(here, f"damBreak_{c}{args.suffix}.png"), dpi=120)
        plt.close(fig)

    table = os.path.join(here, f"results{args.suffix}.md")
    with open(table, "w") as out:
        out.write("| case | a/dl | front RMS, no shift | best shift dT | front RMS, shifted "
                  "(<= 5 %; ko <= 10 %) | height mean abs diff (<= 0.02) | height max abs diff | pass |\n")
        out.write("|---|---|---|---|---|---|---|---|\n")
        for c, res, rms0, shift, rms, hmean, hmax, ok in rows:
            out.write(f"| {c} | {res} | {100 * rms0:.1f} % | {shift:.3f} | {100 * rms:.1f} % | "
                      f"{hmean:.3f} | {hmax:.3f} | {'yes' if ok else 'NO'} |\n")
    print(open(table).read())
    return 1 if failed and os.environ.get("DAMBREAK_STRICT") else 0


if __name__ == "__main__":
    sys.exit(main())
