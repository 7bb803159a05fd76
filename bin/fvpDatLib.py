"""Read OpenFVP postProcessing .dat files: '# title', '# Time [s]  col [unit] ...', then rows."""
import os
import re
import sys

import numpy as np


# False while a caller reports InputErrors itself (fvpPlot --live: as skipped redraws).
report_input_errors = True


class InputError(SystemExit):
    """Bad input: exit code 2, the text says what, where and how to fix."""

    def __init__(self, text):
        super().__init__(2)
        self.text = text

    def __str__(self):
        return self.text


def input_error(what, where, fix, app=None):
    """Refuse bad input as the applications do: what, where, how to fix on stderr; exit code 2."""
    app = app or os.path.basename(sys.argv[0])
    text = f"{app}: Input error: {what}\n  where: {where}\n  fix:   {fix}"
    if report_input_errors:
        sys.stderr.write(text + "\n")
    raise InputError(text)


def require_files(paths, fix):
    """Refuse (input_error) the first path that is not a readable file."""
    for p in paths:
        if not os.path.isfile(p):
            what = f"'{p}' is a directory, not a .dat file" if os.path.isdir(p) else f"no file '{p}'"
            input_error(what, p, fix)


def read_dat(path, complete_lines_only=False):
    """Return (names, units, data) with data[:, 0] the time. complete_lines_only: leave out a
    last line without its newline (a row the solver is writing: fvpPlot --live)."""
    header = None
    rows = []
    with open(path) as f:
        for number, line in enumerate(f, 1):
            if complete_lines_only and not line.endswith("\n"):
                break
            if line.startswith("#"):
                text = line[1:].strip()
                if text.startswith("Time"):
                    header = text
                continue
            if line.strip():
                try:
                    rows.append((number, [float(x) for x in line.split()]))
                except ValueError:
                    raise SystemExit(f"{path}:{number}: not a row of numbers: {line.strip()!r}")
    if header is None:
        input_error("no '# Time [s] ...' header line: not an OpenFVP .dat file", path,
                    "give a time series of a function object (postProcessing/<name>/<time>/*.dat)")
    # Columns are separated by two or more spaces; a column is 'name [unit]' or 'name'.
    cols = [c for c in re.split(r"\s{2,}", header) if c]
    names, units = [], []
    for c in cols:
        m = re.match(r"^(.*?)\s*\[(.*)\]$", c)
        names.append(m.group(1) if m else c)
        units.append(m.group(2) if m else "")
    for number, row in rows:
        if len(row) != len(names):
            raise SystemExit(f"{path}:{number}: {len(row)} values, but the header names "
                             f"{len(names)} columns")
    data = np.array([r for _, r in rows], dtype=float).reshape(-1, len(names))
    return names, units, data


def write_dat(path, title, names, units, data):
    with open(path, "w") as f:
        f.write(f"# {title}\n")
        cols = [f"{n} [{u}]" if u else n for n, u in zip(names, units)]
        f.write("# " + "  ".join(f"{c:<22}" for c in cols) + "\n")
        for row in data:
            f.write("  " + "  ".join(f"{v:<22.15g}" for v in row) + "\n")
