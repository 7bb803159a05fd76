#!/usr/bin/python3
"""Measure the period of the standing-wave runs and compare it with linear water-wave theory
(shared/validation/README.md: "Standing wave or sloshing ... period within 2 %"); write
standingWave.png and results.md.

Theory (fluid_standing_wave_frequency.csv): mode n of a closed tank of length L, still depth h,
    k = n pi / L,   omega^2 = g k tanh(k h),   T = 2 pi / omega,
here L = 0.26 m, h = 0.12 m, n = 1 (lambda = 2 L): k = 12.0830 1/m, omega = 10.3039 rad/s,
T = 0.60979 s (the CSV's row; recomputed below with g = 9.81 m/s^2).

Measurement (primary, the check): eta(t) at the left wall (surfaceElevation `elevation`,
eta_0: the column of particles next to x = 0). Zero crossings of eta - c with a hysteresis of
half the signal's standard deviation (a crossing counts once the signal has gone past -/+ that
margin, so particle-scale jumps of the top particle do not add crossings; a sine has std
A/sqrt(2)), the crossing time by linear interpolation; c is the mean of eta over the whole half
periods between the first and the last crossing (iterated from the record's mean).
T_zc = 2 (t_last - t_first) / (crossings - 1), over every crossing of the record. Also reported
(not checked): the same without the first half period (crossings 2, 3, ...), which leaves out
the start-up transient of the released lattice. A
damped-sine fit
    eta = c + exp(-gamma t) (a cos omega t + b sin omega t)
(least squares, Levenberg-Marquardt from the zero-crossing estimate) gives a second period, the
damping ratio gamma/omega and the amplitude. The right wall (eta_2) is measured the same way.
Secondary (diagnostic): the mode-1 amplitude of the surface profile (surfaceElevation
`profile`, 13 stations x_k = (k + 1/2) L/13),
    a_1(t) = (2/13) sum_k eta_k cos(pi x_k / L),
which filters the higher modes and the particle noise of a single column; its period is
measured the same way. The first sample (t = 0) is dropped: the number density, hence the bulk
test, exists from the first step on.

    plotStandingWave.py --resolutions "24 48"
    STRICT=1 plotStandingWave.py ...     exit 1 when a left-wall zero-crossing period is more
                                         than 2 % off theory (or fewer than 2 periods are seen:
                                         5 crossings)
"""
import argparse
import glob
import os
import re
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

L, H, A, G = 0.26, 0.12, 0.0024, 9.81  # m, m, m, m/s^2 (template/system/particleGenDict.yaml)
TOLERANCE = 0.02
MIN_PERIODS = 2.0


def theory(length=L, depth=H, mode=1, g=G):
    k = mode * np.pi / length
    omega = np.sqrt(g * k * np.tanh(k * depth))
    return k, omega, 2.0 * np.pi / omega


def csv_period(length=L, depth=H, mode=1):
    path = os.path.join(reference, "fluid_standing_wave_frequency.csv")
    if not os.path.isfile(path):
        return float("nan")
    for line in open(path):
        if line.startswith("#") or line.startswith("L_m"):
            continue
        v = line.strip().split(",")
        if len(v) >= 6 and abs(float(v[0]) - length) < 1e-9 and abs(float(v[1]) - depth) < 1e-9 \
                and int(v[2]) == mode:
            return float(v[5])
    return float("nan")


def elevation(case, obj="elevation"):
    """Names, and time with the eta_k columns of every restart of the run in time order (NaN
    rows dropped)."""
    files = glob.glob(os.path.join(case, "postProcessing", obj, "*", "surfaceElevation.dat"))
    if not files:
        return None, None
    files.sort(key=lambda p: float(os.path.basename(os.path.dirname(p))))
    names, blocks = None, []
    for f in files:
        names, _, data = read_dat(f)
        blocks.append(data)
    data = np.concatenate(blocks)
    _, keep = np.unique(data[:, 0], return_index=True)  # a restart repeats its start time
    data = data[np.sort(keep)]
    data = data[np.all(np.isfinite(data), axis=1)]
    return names, data


def crossings(t, y, margin):
    """Times where y changes sign, by linear interpolation, with hysteresis: after a crossing
    the signal must pass beyond -/+ margin on the other side before the next one counts."""
    out = []
    state = 0  # +1 above +margin, -1 below -margin, 0 not yet known
    last = None  # the last sign change since the signal left the margin band
    for k in range(1, len(y)):
        if y[k - 1] * y[k] < 0 or (y[k] == 0.0 and y[k - 1] != 0.0):
            last = t[k - 1] - y[k - 1] * (t[k] - t[k - 1]) / (y[k] - y[k - 1])
        if y[k] > margin and state <= 0:
            if state < 0 and last is not None:
                out.append(last)
            state = 1
        elif y[k] < -margin and state >= 0:
            if state > 0 and last is not None:
                out.append(last)
            state = -1
    return np.array(out)


def zero_crossing_period(t, eta):
    """(T, offset, crossing times). The offset is the mean of eta over the whole half periods
    between the first and last crossing (iterated from the mean of the record)."""
    c = eta.mean()
    tc = np.array([])
    for _ in range(5):
        y = eta - c
        tc = crossings(t, y, 0.5 * y.std())
        if len(tc) < 2:
            return float("nan"), c, tc
        inside = (t >= tc[0]) & (t <= tc[-1])
        c = np.trapz(eta[inside], t[inside]) / (t[inside][-1] - t[inside][0])
    return 2.0 * (tc[-1] - tc[0]) / (len(tc) - 1), c, tc


def damped_sine(p, t):
    c, a, b, w, g = p
    e = np.exp(-g * t)
    return c + e * (a * np.cos(w * t) + b * np.sin(w * t))


def fit_damped_sine(t, eta, omega0):
    """Least-squares c + exp(-gamma t)(a cos wt + b sin wt), Levenberg-Marquardt from omega0."""
    # Linear start for c, a, b at omega0, gamma = 0.
    M = np.column_stack([np.ones_like(t), np.cos(omega0 * t), np.sin(omega0 * t)])
    c, a, b = np.linalg.lstsq(M, eta, rcond=None)[0]
    p = np.array([c, a, b, omega0, 0.0])
    lam = 1e-3
    r = eta - damped_sine(p, t)
    cost = r @ r
    for _ in range(200):
        c, a, b, w, g = p
        e = np.exp(-g * t)
        cw, sw = np.cos(w * t), np.sin(w * t)
        J = np.column_stack([np.ones_like(t), e * cw, e * sw,
                             e * t * (-a * sw + b * cw),
                             -t * e * (a * cw + b * sw)])
        JtJ, Jtr = J.T @ J, J.T @ r
        step = np.linalg.solve(JtJ + lam * np.diag(np.diag(JtJ)), Jtr)
        q = p + step
        rq = eta - damped_sine(q, t)
        if rq @ rq < cost:
            p, r, cost, lam = q, rq, rq @ rq, lam / 3.0
            if np.max(np.abs(step[3:])) < 1e-12:
                break
        else:
            lam *= 10.0
            if lam > 1e12:
                break
    c, a, b, w, g = p
    return dict(offset=c, amplitude=np.hypot(a, b), omega=w, gamma=g,
                period=2.0 * np.pi / w, rms=np.sqrt(cost / len(t)))


def wall_time(case):
    path = os.path.join(case, "log.fvpFlow")
    if not os.path.isfile(path):
        return float("nan"), 0
    m = None
    for line in open(path):
        mm = re.search(r"^(\d+) steps in ([0-9.eE+-]+) s wall time", line)
        if mm:
            m = mm
    return (float(m.group(2)), int(m.group(1))) if m else (float("nan"), 0)


def measure(t, eta, omega0):
    T, c, tc = zero_crossing_period(t, eta)
    if len(tc) >= 3:
        fit = fit_damped_sine(t, eta, 2.0 * np.pi / T)
    else:  # less than a period: no fit worth reporting
        fit = {key: float("nan") for key in ("offset", "amplitude", "omega", "gamma", "period",
                                             "rms")}
    # Without the first half period (the start-up transient).
    late = 2.0 * (tc[-1] - tc[1]) / (len(tc) - 2) if len(tc) > 2 else float("nan")
    return dict(T=T, offset=c, crossings=tc, periods=max(len(tc) - 1, 0) / 2.0, fit=fit,
                late=late, latePeriods=max(len(tc) - 2, 0) / 2.0)


def analyse(case, res, omega0):
    names, data = elevation(case)
    if data is None or len(data) < 3:
        print(f"plotStandingWave: no elevation series in {case}; skipped")
        return None
    data = data[data[:, 0] > 0.0]
    t = data[:, 0]
    out = dict(res=res, dl=H / res, t=t, eta=[data[:, names.index(f"eta_{k}")] for k in range(3)],
               end=t[-1])
    out["left"] = measure(t, out["eta"][0], omega0)
    out["right"] = measure(t, out["eta"][2], omega0)
    out["mode1"] = None
    pnames, pdata = elevation(case, "profile")
    if pdata is not None and len(pdata) >= 3:
        pdata = pdata[pdata[:, 0] > 0.0]
        cols = [n for n in pnames if n.startswith("eta_")]
        n = len(cols)
        x = (np.arange(n) + 0.5) * L / n  # template/system/controlDict.yaml: profile points
        eta = pdata[:, [pnames.index(c) for c in cols]]
        a1 = 2.0 / n * eta @ np.cos(np.pi * x / L)
        out["tp"], out["a1"] = pdata[:, 0], a1
        out["mode1"] = measure(pdata[:, 0], a1, omega0)
    out["wall"], out["steps"] = wall_time(case)
    return out


def pct(T, T0):
    return f"{100.0 * (T / T0 - 1.0):+.2f} %" if np.isfinite(T) else "-"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--resolutions", default="48", help="h/dl values, e.g. \"24 48\"")
    args = ap.parse_args()
    resolutions = [int(r) for r in args.resolutions.split()]
    strict = os.environ.get("STRICT", "0") not in ("", "0")

    k, omega0, T0 = theory()
    Tcsv = csv_period()
    print(f"linear theory: k = {k:.5f} 1/m, omega = {omega0:.5f} rad/s, T = {T0:.5f} s "
          f"(CSV: {Tcsv:.5f} s)")

    runs = [r for r in (analyse(os.path.join(here, f"h{res}"), res, omega0)
                        for res in resolutions) if r]
    fig, axes = plt.subplots(3, 1, figsize=(10, 10), sharex=True)
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    tt = np.linspace(0.0, max([r["end"] for r in runs] + [2.0 * T0]), 1000)
    panels = ((axes[0], "left", 1.0, "eta [mm], left wall (x = 0)"),
              (axes[1], "right", -1.0, "eta [mm], right wall (x = L)"),
              (axes[2], "mode1", 1.0, "mode-1 amplitude a_1 [mm]"))
    for ax, side, sign, ylabel in panels:
        ax.plot(tt, 1e3 * sign * A * np.cos(omega0 * tt), "k--", lw=1,
                label=f"linear theory, A cos(omega t), T = {T0:.4f} s")
        for n, r in enumerate(runs):
            c = colours[n % len(colours)]
            m = r[side]
            if m is None:
                continue
            t, y = {"left": (r["t"], r["eta"][0]), "right": (r["t"], r["eta"][2]),
                    "mode1": (r.get("tp"), r.get("a1"))}[side]
            ax.plot(t, 1e3 * y, color=c, lw=1.2,
                    label=f"h/dl = {r['res']} (dl = {1e3 * r['dl']:.2f} mm): "
                          f"T = {m['T']:.4f} s ({pct(m['T'], T0)})")
            ax.plot(m["crossings"], 1e3 * m["offset"] * np.ones_like(m["crossings"]), "o",
                    color=c, ms=3)
            if side == "left":
                ax.plot(r["t"], 1e3 * r["eta"][1], color=c, lw=0.8, alpha=0.4,
                        label=f"h/dl = {r['res']}: mid-tank x = L/2 (the node)")
        ax.set_ylabel(ylabel)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7, loc="upper right")
    axes[2].set_xlabel("t [s]")
    fig.suptitle(f"Standing wave, first mode: L = {L} m, h = {H} m, A = {1e3 * A:g} mm "
                 f"(A/h = {A / H:.3f}); dots: zero crossings")
    fig.tight_layout()
    fig.savefig(os.path.join(here, "standingWave.png"), dpi=120)

    ok = bool(runs)
    lines = ["# Standing wave (first mode): period against linear theory", "",
             f"L = {L} m, h = {H} m, mode 1 (lambda = 2L), A = {A} m (A/h = {A / H:.3f}, "
             f"kA = {k * A:.3f}), g = {G} m/s^2, the METHOD.md defaults (system/fvpSchemes.yaml), "
             "maxDeltaT = 1e-4 s.", "",
             f"Linear theory omega^2 = g k tanh(k h), k = pi/L = {k:.5f} 1/m: "
             f"omega = {omega0:.5f} rad/s, **T = {T0:.5f} s** "
             f"(fluid_standing_wave_frequency.csv: {Tcsv:.5f} s). Tolerance (the check): the "
             "left-wall zero-crossing period within 2 % over at least 2 periods.", "",
             "| h/dl | dl [mm] | periods seen | T, zero crossings of eta at the left wall [s] | "
             "error | within 2 % |",
             "|---|---|---|---|---|---|"]
    diag = ["", "Diagnostics (not checked):", "",
            "| h/dl | T left, sine fit [s] | error | T left, without the 1st half period [s] | "
            "error | T right wall [s] | error | T mode 1 [s] | error | T mode 1, sine fit [s] | "
            "error | T mode 1, without the 1st half period [s] | error | gamma/omega (mode 1) | "
            "a_1 fit [mm] | steps | wall time [s] |",
            "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in runs:
        le, ri, m1 = r["left"], r["right"], r["mode1"]
        e_l = le["T"] / T0 - 1.0
        passed = bool(np.isfinite(e_l) and abs(e_l) <= TOLERANCE and le["periods"] >= MIN_PERIODS)
        ok &= passed
        lines.append(f"| {r['res']} | {1e3 * r['dl']:.2f} | {le['periods']:.1f} | {le['T']:.5f} | "
                     f"{pct(le['T'], T0)} | {'yes' if passed else '**no**'} |")
        if m1 is not None:
            mode = (f"{m1['T']:.5f} | {pct(m1['T'], T0)} | {m1['fit']['period']:.5f} | "
                    f"{pct(m1['fit']['period'], T0)} | {m1['late']:.5f} | "
                    f"{pct(m1['late'], T0)} | {m1['fit']['gamma'] / m1['fit']['omega']:.4f} | "
                    f"{1e3 * m1['fit']['amplitude']:.2f}")
        else:
            mode = "- | - | - | - | - | - | - | -"
        diag.append(
            f"| {r['res']} | {le['fit']['period']:.5f} | {pct(le['fit']['period'], T0)} | "
            f"{le['late']:.5f} | {pct(le['late'], T0)} | {ri['T']:.5f} | {pct(ri['T'], T0)} | "
            f"{mode} | {r['steps']} | {r['wall']:.0f} |")
    lines += diag
    lines += ["", "Zero crossings with a hysteresis of half the signal's standard deviation; "
              "periods seen: (crossings - 1)/2, the check needs 2. Right wall: eta_2, the same "
              "way. Mode 1: a_1(t) = (2/13) sum_k eta_k cos(pi x_k/L) over the 13 profile "
              "stations. Without the 1st half period: crossings 2, 3, ... (the start-up "
              "transient left out). gamma/omega: the fitted damping ratio. Wall time from "
              "log.fvpFlow."]
    text = "\n".join(lines) + "\n"
    with open(os.path.join(here, "results.md"), "w") as f:
        f.write(text)
    print(text)
    if not runs:
        print("plotStandingWave: no runs found")
    if strict and not ok:
        print("plotStandingWave: the period is not within 2 % of linear theory (STRICT=1)")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
