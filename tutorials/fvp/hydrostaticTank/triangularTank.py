#!/usr/bin/python3
"""Rebuild the hydrostatic tank of a state file on the triangular lattice.

  triangularTank.py <state.fvp in> <state.fvp out> [--periodic] [--wall-top H] [--jitter A]

The experiment of docs/validation/hydrostatic.md ("The triangular lattice"): water 0.06 m wide
and 0.12 m deep in the tank of this tutorial (walls to 0.15 m, one wall and two dummy layers), on
the equilateral triangular lattice with the square lattice's area dl^2 per particle (nearest
neighbours a = dl (4/3)^(1/4), rows a sqrt(3)/2 apart, odd rows shifted by a/2). Fluid: the
lattice nodes inside the water; wall and dummies: the nodes of the first and the next two layers
outside it (the side walls zig-zag, the floor is straight), with the tank's groups and face
normals (diagonal at the floor's corners, as particleGen writes them). Every other per-particle
field is reset (velocity and pressure 0, no body). Run particleGen first (for the spacing and
the file's layout), then this script, and give the kernel `lattice: triangular`
(system/fvpSchemes.yaml), so that n0 is that of this lattice. numpy only (/usr/bin/python3).
particleGen makes the same tank itself with `lattice: triangular` in system/particleGenDict.yaml
(the same particles; only the face normals of three floor nodes at the corners differ,
diagonal there); this script adds the periodic column and the seeded jitter.

--periodic: no side walls; the water is 28 lattice columns wide (0.0602 m at dl = 2 mm; the
width printed), periodic along x, on the same floor. Give constant/fvpProperties.yaml
`periodic: [true, false]` and `domain: { min: [0, ymin], max: [W, 0.15] }` with the printed
W and ymin (what the script prints as `domain:`). It tells the floor's part in a mode from the
side walls' (docs/validation/hydrostatic.md, "The triangular lattice").

--jitter A: move every fluid particle by a uniform random offset in [-A, A] dl along each axis
(seeded, the same offsets on every run). The periodic column is exactly uniform along x, so
without it no mode that breaks that symmetry is ever seeded (docs/validation/hydrostatic.md,
"A seed for the periodic column").
"""
import argparse
import os
import struct
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from relaxInitialState import entry, read, write  # noqa: E402

ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
ap.add_argument("source", help="state file written by particleGen (0/state.fvp)")
ap.add_argument("target", help="state file to write (may be the source)")
ap.add_argument("--periodic", action="store_true", help="periodic along x, no side walls")
ap.add_argument("--wall-top", type=float, default=0.15,
                help="height of the side walls, m (default 0.15; 0.12 ends them at the water line)")
ap.add_argument("--jitter", type=float, default=0.0,
                help="random offset of the fluid particles, in dl (default 0: the exact lattice)")
args = ap.parse_args()
src, dst = args.source, args.target
e = read(src)
dl = struct.unpack('<d', entry(e, 'particles.spacing')[3])[0]
W, H, TOP = 0.06, 0.12, args.wall_top
a = dl * (4.0 / 3.0) ** 0.25
h = a * np.sqrt(3.0) / 2.0
if args.periodic:
    W = 28 * a   # a whole number of columns: the lattice tiles the period
pos, typ, grp, nrm = [], [], [], []
for k in range(-3, int(TOP / h) + 1):
    y = (k + 0.5) * h
    if y >= TOP:
        break
    off = 0.5 * a * (k % 2) + 0.25 * a   # odd rows shifted by a/2; a/4 centres the pattern
    for m in range(-6, int(W / a) + 8):
        x = m * a + off
        if args.periodic and not 0.0 <= x < W:
            continue
        if x <= -3 * a or x >= W + 3 * a:
            continue
        inside_x = 0.0 < x < W or args.periodic
        if y > 0 and inside_x:
            if y < H:
                pos.append((x, y)); typ.append(0); grp.append(-1); nrm.append((0, 0))
            continue
        if y < 0:   # floor rows (and the corners)
            t = 2 if k == -1 and (-a < x < W + a) else 3
            if args.periodic:
                n = (0, 1)
            elif x <= 0:
                n = (0.7071067811865476, 0.7071067811865476) if x <= -0.5 * a else (0, 1)
            elif x >= W:
                n = (-0.7071067811865476, 0.7071067811865476) if x >= W + 0.5 * a else (0, 1)
            else:
                n = (0, 1)
            pos.append((x, y)); typ.append(t); grp.append(0); nrm.append(n)
        elif x <= 0:
            t = 2 if x > -a else 3
            pos.append((x, y)); typ.append(t); grp.append(1); nrm.append((1, 0))
        else:
            t = 2 if x < W + a else 3
            pos.append((x, y)); typ.append(t); grp.append(2); nrm.append((-1, 0))
pos = np.array(pos); typ = np.array(typ, '<i4')
if args.jitter > 0.0:
    fluid = typ == 0
    pos[fluid] += args.jitter * dl * np.random.default_rng(1).uniform(-1.0, 1.0, (fluid.sum(), 2))
grp = np.array(grp, '<i4'); nrm = np.array(nrm, float)
n = len(typ)
print('particles', n, 'fluid', (typ == 0).sum(), 'wall', (typ == 2).sum(), 'dummy', (typ == 3).sum(),
      'fluid volume / (W H)', (typ == 0).sum() * dl * dl / (W * H))
if args.periodic:
    print(f'domain: {{ min: [0, {-3.5 * h:.9g}], max: [{W:.17g}, {TOP}] }}')
out = []
for key, kind, count, payload in e:
    if key == 'particles@count':
        payload = struct.pack('<Q', n)
    elif key in ('particles/position', 'particles/velocity', 'particles/faceNormal'):
        arr = pos if key.endswith('position') else (nrm if key.endswith('Normal') else np.zeros((n, 2)))
        payload = arr.astype('<f8').tobytes(); count = 2 * n
    elif key == 'particles/pressure':
        payload = np.zeros(n).tobytes(); count = n
    elif key == 'particles/type':
        payload = typ.tobytes(); count = n
    elif key == 'particles/group':
        payload = grp.tobytes(); count = n
    elif key == 'particles/bodyId':
        payload = (-np.ones(n, '<i8')).tobytes(); count = n
    elif key == 'particles.lattice':   # the solver checks its kernel's lattice against it
        payload = b'triangular'; count = len(payload)
    out.append([key, kind, count, payload])
write(dst, out)
