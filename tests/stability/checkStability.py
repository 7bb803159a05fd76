#!/usr/bin/python3
"""Judge one stability case (tests/stability/runStability.sh) and print its table row.

Outcomes:
  bounded   the run reached endTime with finite fields, the fluid and the body slower than
            2 sqrt(2 g H) (H the tank height), kinetic energy below the potential energy the
            scene holds, no fluid particle lost and the body at most 1 % of D inside the floor
            or a wall;
  refused   the run was refused before its time loop, with an error message (why);
  FAILED    anything else: a blow-up, a run stopped mid-way, an escape, a penetration.
Exit code 0 for bounded and refused, 1 for FAILED.
"""
import argparse
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.realpath(__file__)), "..", "..", "bin"))
import numpy as np  # noqa: E402

from fvpDatLib import read_dat  # noqa: E402

G = 9.81


def error_line(log):
    """The first line that states an error, for the table."""
    if not os.path.exists(log):
        return ""
    with open(log, errors="replace") as f:
        lines = f.read().splitlines()
    for i, line in enumerate(lines):
        low = line.lower()
        if "error" in low or "refus" in low:
            text = " ".join(l.strip() for l in lines[i:i + 2])
            return text[:160]
    return ""


def tank_of(case):
    """Tank width and height (m) and the number of bodies, from the case's dictionaries."""
    import re
    text = open(os.path.join(case, "system", "particleGenDict.yaml")).read()
    m = re.search(r"tank: \{ min: \[0, 0\], max: \[([0-9.e-]+), ([0-9.e-]+)\]", text)
    state = open(os.path.join(case, "log.particleGen"), errors="replace").read()
    b = re.search(r"wrote .*?: (\d+) bodies", state)
    return (float(m.group(1)), float(m.group(2))), int(b.group(1)) if b else 1


def series(case, fo, name):
    path = os.path.join(case, "postProcessing", fo, "0", name)
    return read_dat(path)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--name", required=True)
    ap.add_argument("--case", required=True)
    ap.add_argument("--status", type=int, required=True)
    ap.add_argument("--diameter", type=float, required=True)
    ap.add_argument("--settings", default="")
    a = ap.parse_args()
    D = a.diameter
    tank, bodies = tank_of(a.case)
    L = max(tank)
    run_log = os.path.join(a.case, "log.fvpDemFlow")
    gen_log = os.path.join(a.case, "log.particleGen")

    def row(outcome, details):
        print(f"| {a.name} | {a.settings or 'defaults'} | {outcome} | {details} |")
        return 0 if outcome in ("bounded", "refused") else 1

    if a.status != 0:
        started = os.path.exists(run_log) and "Starting time loop" in open(run_log, errors="replace").read()
        msg = error_line(run_log) or error_line(gen_log)
        if not started and msg:
            return row("refused", msg.replace("|", "/"))
        return row("FAILED", f"exit {a.status} {'after the start' if started else ''}: "
                             f"{msg or 'no error message'}".replace("|", "/"))

    problems = []
    names, _, body = series(a.case, "body", "centroid.dat")
    t, xc, yc = body[:, 0], body[:, names.index("x_aver/L")], body[:, names.index("y_aver/L")]
    fn, _, fluid = series(a.case, "fluid", "fluidStatistics.dat")
    count = fluid[:, fn.index("count")]
    umax = fluid[:, fn.index("maxSpeed")]
    ek = fluid[:, fn.index("kineticEnergy")]
    ep0 = fluid[0, fn.index("potentialEnergy")]
    en, _, energy = series(a.case, "energy", "kineticEnergy.dat")
    ek_body = energy[:, 1:].sum(axis=1) if energy.shape[1] > 2 else energy[:, 1]
    for label, arr in (("centroid", body), ("fluid statistics", fluid), ("body energy", energy)):
        if not np.all(np.isfinite(arr)):
            problems.append(f"non-finite {label}")
    vmax = 2.0 * math.sqrt(2.0 * G * L)
    body_speed = np.abs(np.diff(np.hypot(xc, yc)) / np.maximum(np.diff(t), 1e-30)).max() if len(t) > 1 else 0.0
    rho_body = None
    with open(os.path.join(a.case, "constant", "demProperties.yaml")) as f:
        for line in f:
            if "density:" in line:
                rho_body = float(line.split("[")[1].split("]")[0])
    m_body = bodies * rho_body * math.pi * D * D / 4.0
    e_bound = ep0 + m_body * G * max(yc[0], 0.0) + m_body * G * L
    ek_total = ek + np.interp(fluid[:, 0], energy[:, 0], ek_body)
    if umax.max() > vmax:
        problems.append(f"fluid speed {umax.max():.3g} m/s > {vmax:.3g}")
    if body_speed > vmax:
        problems.append(f"body speed {body_speed:.3g} m/s > {vmax:.3g}")
    if ek_total.max() > e_bound:
        problems.append(f"kinetic energy {ek_total.max():.3g} J/m > {e_bound:.3g}")
    if count.min() != count[0]:
        problems.append(f"fluid particles lost: {int(count[0] - count.min())}")
    # Penetration: the largest DEM overlap since the start (walls and bodies), and for a single
    # body its geometric distance to the floor and the side walls as well.
    on, _, overlap = series(a.case, "overlap", "overlapStats.dat")
    max_overlap = overlap[:, on.index("maxSinceStart")].max()
    if not np.isfinite(max_overlap) or max_overlap > 0.01:
        problems.append(f"penetration: overlap {max_overlap * 100:.2f} % of D")
    where = f"largest overlap {max_overlap * 100:.2f} % of D"
    if bodies == 1:
        gaps = {"floor": (yc - D / 2).min(), "left wall": (xc - D / 2).min(),
                "right wall": (tank[0] - xc - D / 2).min()}
        worst = min(gaps, key=gaps.get)
        if gaps[worst] < -0.01 * D:
            problems.append(f"penetration into the {worst}: {-gaps[worst] / D * 100:.2f} % of D")
        where += f", closest approach {gaps[worst] / D * 100:+.2f} % of D ({worst})"
    details = (f"t = {t[-1]:.3g} s, {bodies} bod{'y' if bodies == 1 else 'ies'}, fluid max |u| "
               f"{umax.max():.3g} m/s, body{'' if bodies == 1 else ' mean'} max speed "
               f"{body_speed:.3g} m/s, E_k max {ek_total.max() / e_bound * 100:.2g} % of the bound, "
               f"{where}, y_c {yc[0]:.4f} -> {yc[-1]:.4f} m")
    if problems:
        return row("FAILED", "; ".join(problems) + "; " + details)
    return row("bounded", details)


if __name__ == "__main__":
    sys.exit(main())
