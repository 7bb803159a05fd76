#!/usr/bin/python3
"""Replace the square lattice of the fluid in a state file by a relaxed ("packed") cloud.

  relaxInitialState.py <state.fvp in> <state.fvp out> [iterations=600] [jitter=0.2]

The experiment of docs/validation/hydrostatic.md ("Status", the initial state): the fluid
particles are jittered by up to `jitter` dl (uniform, seed 1) and then moved `iterations` times
down the gradient of the kernel sum, dr_i = -0.1 dl^2 grad C_i with
grad C_i = sum_j w(r_ij) r_ij / r_ij^2 over fluid, wall and dummy particles and three fixed
lattice rows above the free surface (so that the top row is not pushed out), each step capped
at 0.05 dl; wall and dummy particles stay where they are. The kernel is the FVP asin kernel of
eq. 11 at r_e = 3.1 dl. Prints |grad C| dl and the interior n/n0 of the result.

Reads and writes the native state format (libcore/io/StateFile.hpp) with the checksum of
tests/tutorials/stateEntries.py. numpy only (Debian's python3-numpy, /usr/bin/python3).
"""
import os
import shutil
import struct
import sys

import numpy as np

# The state-file helpers of the repository: next to this tutorial in the source tree, or, for a
# copy of the tutorial elsewhere, in $OPENFVP_ROOT (exported by etc/RunFunctions) or beside the
# OpenFVP binaries on PATH (<root>/build/bin).
_here = os.path.dirname(os.path.abspath(__file__))
_solver = shutil.which("fvpFlow")
for _root in [os.path.join(_here, "..", "..", ".."), os.environ.get("OPENFVP_ROOT", _here)] + (
        [os.path.join(os.path.dirname(os.path.realpath(_solver)), "..", "..")] if _solver else []):
    if os.path.isfile(os.path.join(_root, "tests", "tutorials", "stateEntries.py")):
        sys.path.insert(0, os.path.join(_root, "tests", "tutorials"))
        break
else:
    sys.exit("relaxInitialState.py: tests/tutorials/stateEntries.py of the OpenFVP source tree "
             "not found; run from the source tree, or put its build/bin on PATH "
             "(. <OpenFVP>/etc/RunFunctions)")
from stateEntries import MAGIC, crc64_xz  # noqa: E402

SIZES = {1: lambda c: 8, 2: lambda c: 8, 3: lambda c: c, 4: lambda c: 8 * c,
         5: lambda c: 8 * c, 6: lambda c: 4 * c, 7: lambda c: c}
FLUID = 0
RE = 3.1         # r_e / dl
N0 = 3.659293    # lattice n0 of the asin kernel at r_e = 3.1 dl (METHOD §2.2)


def read(path):
    data = open(path, "rb").read()
    (n,) = struct.unpack_from("<Q", data, 16)
    pos, out = 24, []
    for _ in range(n):
        (length,) = struct.unpack_from("<I", data, pos)
        key = data[pos + 4: pos + 4 + length].decode()
        pos += 4 + length
        kind, count = struct.unpack_from("<BQ", data, pos)
        pos += 9
        size = SIZES[kind](count)
        out.append([key, kind, count, data[pos:pos + size]])
        pos += size
    return out


def write(path, entries):
    body = bytearray(MAGIC) + struct.pack("<IIQ", 1, 0x01020304, len(entries))
    for key, kind, count, payload in entries:
        k = key.encode()
        body += struct.pack("<I", len(k)) + k + struct.pack("<BQ", kind, count) + payload
    body += struct.pack("<Q", crc64_xz(bytes(body)))
    open(path, "wb").write(body)


def entry(entries, key):
    return next(e for e in entries if e[0] == key)


def kernel(r, dl):
    radius = dl / np.sqrt(np.pi)
    return np.where(r < RE * dl, np.arcsin(np.minimum(1.0, radius / np.maximum(r, radius)))
                    - np.arcsin(radius / (RE * dl)), 0.0)


def pairs_within(x, cutoff):
    """All pairs (i < j) closer than cutoff, brute force (a few thousand points)."""
    i, j = np.triu_indices(len(x), k=1)
    d = np.linalg.norm(x[j] - x[i], axis=1)
    keep = d < cutoff
    return i[keep], j[keep]


def relax(x, movable, dl, iterations, jitter):
    rng = np.random.default_rng(1)
    top = x[movable, 1].max()
    xm = x[movable] + jitter * dl * rng.uniform(-1.0, 1.0, (movable.sum(), 2))
    columns = np.unique(np.round(x[movable, 0] / dl * 2) / 2 * dl)
    ghosts = np.array([(c, top + k * dl) for k in (1, 2, 3) for c in columns])
    fixed = np.vstack([x[~movable], ghosts])
    nm = len(xm)
    for it in range(iterations):
        allx = np.vstack([xm, fixed])
        if it % 25 == 0:  # candidates with a margin; a step moves at most 0.05 dl
            ci, cj = pairs_within(allx, (RE + 2.5) * dl)
        rij = allx[cj] - allx[ci]
        r = np.linalg.norm(rij, axis=1)
        f = (kernel(r, dl) / r**2)[:, None] * rij
        grad = np.zeros_like(allx)
        np.add.at(grad, ci, f)
        np.add.at(grad, cj, -f)
        g = grad[:nm] * dl
        step = -0.1 * dl * g
        length = np.linalg.norm(step, axis=1)
        step *= np.minimum(1.0, 0.05 * dl / np.maximum(length, 1e-300))[:, None]
        xm += step
        if it % 100 == 0 or it == iterations - 1:
            print(f"iteration {it}: max |grad C| dl = {np.abs(g).max():.3e}, "
                  f"rms = {np.sqrt((g**2).mean()):.3e}")
    out = x.copy()
    out[movable] = xm
    return out, top


def main():
    if len(sys.argv) not in (3, 4, 5):
        raise SystemExit(__doc__)
    iterations = int(sys.argv[3]) if len(sys.argv) > 3 else 600
    jitter = float(sys.argv[4]) if len(sys.argv) > 4 else 0.2
    entries = read(sys.argv[1])
    (n,) = struct.unpack("<q", entry(entries, "particles@count")[3])
    x = np.frombuffer(entry(entries, "particles/position")[3], dtype="<f8").reshape(n, 2)
    types = np.frombuffer(entry(entries, "particles/type")[3], dtype="<i4")
    (dl,) = struct.unpack("<d", entry(entries, "particles.spacing")[3])
    movable = types == FLUID
    y, top = relax(x, movable, dl, iterations, jitter)
    i, j = pairs_within(y, RE * dl)
    w = kernel(np.linalg.norm(y[j] - y[i], axis=1), dl)
    nd = np.zeros(n)
    np.add.at(nd, i, w)
    np.add.at(nd, j, w)
    interior = movable & (y[:, 1] < top - 4 * dl)
    print(f"interior fluid n/n0: mean {nd[interior].mean() / N0:.4f}, "
          f"min {nd[interior].min() / N0:.4f}, max {nd[interior].max() / N0:.4f}")
    entry(entries, "particles/position")[3] = y.astype("<f8").tobytes()
    write(sys.argv[2], entries)


if __name__ == "__main__":
    main()
