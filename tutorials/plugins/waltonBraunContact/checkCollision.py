#!/usr/bin/python3
"""Check the binary collision against the Walton-Braun law (plugin/WaltonBraun.hpp):

    e   = sqrt(k_1/k_2)                          (the `restitution` of the law)
    t_c = (pi/2) sqrt(m_eff/k_1) (1 + e),        m_eff = m/2,  k_1 = m (2 pi/(alpha dt))^2

measured from the function objects of the run: e = |u| after / |u| before (maxSpeed of
kineticEnergy: the discs move equally and oppositely) and t_c = number of steps with a contact
(overlapStats) times the step. The inputs are read from the case's dictionaries. Writes
results.md; exits 1 when either differs from the law by more than 2 %.
"""
import math
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "bin"))
from fvpDatLib import read_dat  # noqa: E402

TOLERANCE = 0.02


def number(path, key):
    """The first `key: <number>` (block or flow style) of a dictionary."""
    with open(path) as f:
        m = re.search(r"\b" + key + r":\s*([-+0-9.eE]+)", f.read())
    if not m:
        raise SystemExit(f"checkCollision.py: no '{key}' in {path}")
    return float(m.group(1))


dem = "constant/demProperties.yaml"
with open(dem) as f:
    density = float(re.search(r"density:\s*\[\s*([-+0-9.eE]+)", f.read()).group(1))
dt = number(dem, "deltaT")
alpha = number(dem, "stepsPerPeriod")
e = number(dem, "restitution")
diameter = number("system/particleGenDict.yaml", "diameter")

m = density * math.pi * diameter**2 / 4          # kg/m, both discs
k1 = m * (2 * math.pi / (alpha * dt)) ** 2       # eq. 32 with the reference mass m
m_eff = m / 2
tc = 0.5 * math.pi * math.sqrt(m_eff / k1) * (1 + e)

names, _, energy = read_dat("postProcessing/energy/0/kineticEnergy.dat")
speed = energy[:, names.index("maxSpeed")]
names, _, overlap = read_dat("postProcessing/overlap/0/overlapStats.dat")
contacts = overlap[:, names.index("contacts")]
t = overlap[:, 0]
if contacts[-1] > 0 or contacts.max() == 0:
    raise SystemExit("checkCollision.py: the contact did not start and end within the run")
step = t[1] - t[0]
e_measured = speed[-1] / speed[0]
tc_measured = (contacts > 0).sum() * step

rows = [("restitution e", e, e_measured), ("contact time t_c [s]", tc, tc_measured)]
ok = True
with open("results.md", "w") as out:
    out.write("# Walton-Braun plugin: binary collision against the law\n\n")
    out.write(f"m = {m:.6g} kg/m, k_1 = {k1:.6g} N/m^2, k_2 = {k1 / e**2:.6g} N/m^2, "
              f"DEM step {dt:g} s, impact speed {2 * speed[0]:g} m/s\n\n")
    out.write("| quantity | law | measured | difference |\n|---|---|---|---|\n")
    for what, law, measured in rows:
        diff = measured / law - 1
        ok = ok and abs(diff) <= TOLERANCE
        out.write(f"| {what} | {law:.6g} | {measured:.6g} | {100 * diff:+.2f} % |\n")
    out.write(f"\n{'PASS' if ok else 'FAIL'} (tolerance {100 * TOLERANCE:g} %)\n")
with open("results.md") as f:
    print(f.read())
sys.exit(0 if ok else 1)
