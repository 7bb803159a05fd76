#!/usr/bin/python3
"""Check the defaults that docs/userGuide.md shows against the parameter declarations.

  checkUserGuideDefaults.py <fvpInfo> <fvpDictionary> docs/userGuide.md

Only the YAML blocks marked as showing defaults are checked: a fenced block whose info string is

    ```yaml defaults <dictionary>

with <dictionary> one of the files below. Every entry of such a block is read with
fvpDictionary (the solvers' own YAML reader, so `on` stays a word) and compared with the default
that `fvpInfo --markdown` (docs/reference.md) declares for it: numbers by value, lists element by
element, words as text. A model entry (`kernel: { type: fvpAsin, fvpAsin: { reOverDl: 3.1 } }`)
is compared through its `type` with the declared default type and through its block with the
model's own parameters. Entries of a named-model map (`motion`, `functions`) are examples, not
defaults, and are skipped. An entry the code does not know, or declares without a default, is
an error as well. Exit 0 when everything matches, 1 with one line per mismatch, 2 on a usage error.
"""
import os
import re
import subprocess
import sys
import tempfile

# The reference section that declares each dictionary: a file section, or a solver module.
SECTIONS = {
    "system/controlDict.yaml": ("file", "system/controlDict.yaml"),
    "system/fvpSchemes.yaml": ("file", "system/fvpSchemes.yaml"),
    "system/fvpSolution.yaml": ("file", "system/fvpSolution.yaml"),
    "constant/fvpProperties.yaml": ("model", "solver", "fvpFlow"),
    "constant/demProperties.yaml": ("model", "solver", "demFlow"),
    "constant/couplingProperties.yaml": ("model", "solver", "fvpDemFlow"),
}


def parse_reference(text):
    """{section: {key: (type, default)}} from the Markdown of fvpInfo --markdown."""
    tables, family, current = {}, None, None
    for line in text.splitlines():
        m = re.match(r"^## Family `([^`]+)`", line)
        if m:
            family, current = m.group(1), None
            continue
        m = re.match(r"^## (\S+\.yaml)\s*$", line)
        if m:
            family, current = None, ("file", m.group(1))
            tables[current] = {}
            continue
        m = re.match(r"^### `([^`]+)`", line)
        if m and family:
            current = ("model", family, m.group(1))
            tables[current] = {}
            continue
        if current and line.startswith("| `"):
            cells = [c.strip() for c in line.split("|")]
            # | key | type | unit | default | allowed | description (may hold '|') |
            tables[current][cells[1].strip("`")] = (cells[2], cells[4])
    return tables


def normalise(value):
    """A comparable form: a float, a tuple of those for a flow list, else the stripped word."""
    v = value.strip()
    if v.startswith("[") and v.endswith("]"):
        inner = v[1:-1].strip()
        return tuple(normalise(x) for x in inner.split(",")) if inner else ()
    try:
        return float(v)
    except ValueError:
        return v.strip("'\"")


def same(a, b):
    if isinstance(a, float) and isinstance(b, float):
        return a == b or abs(a - b) <= 1e-12 * max(abs(a), abs(b))
    if isinstance(a, tuple) and isinstance(b, tuple):
        return len(a) == len(b) and all(same(x, y) for x, y in zip(a, b))
    return a == b


class Block:
    """One marked block, read with fvpDictionary."""

    def __init__(self, fvp_dictionary, text):
        self.tool = fvp_dictionary
        self.dir = tempfile.mkdtemp(prefix="openfvp-guide-")
        self.file = os.path.join(self.dir, "block.yaml")
        with open(self.file, "w") as f:
            f.write(text)

    def run(self, *args):
        r = subprocess.run([self.tool, self.file, *args], capture_output=True, text=True)
        return r.returncode, r.stdout.strip(), r.stderr.strip()

    def keys(self, path):
        rc, out, err = self.run(*([path] if path else []), "--keys")
        if rc != 0:
            if "has no keys" in err:
                return None  # a single value
            raise SystemExit(f"checkUserGuideDefaults: fvpDictionary cannot read a block: {err}")
        return out.splitlines()

    def value(self, path):
        return self.run(path)[1]

    def leaves(self, path=""):
        """(key path list, value text) of every single value and flow list."""
        keys = self.keys(path)
        if keys is None or (path and self.value(path).startswith("[")):
            yield path.split("/"), self.value(path)
            return
        for k in keys:
            yield from self.leaves(f"{path}/{k}" if path else k)

    def close(self):
        os.remove(self.file)
        os.rmdir(self.dir)


def check_entry(tables, section, parts, value, where, prefix=()):
    """The problems of one entry (a list of messages), or [] when it matches. `prefix`: the key
    path above a model's block (for the messages)."""
    table = tables.get(section)
    if table is None:
        return [f"{where}: no reference section {section} in fvpInfo --markdown"]
    for i in range(len(parts)):
        if ".".join(parts[: i + 1]) not in table:
            continue
        kind, default = table[".".join(parts[: i + 1])]
        key = "/".join((*prefix, *parts[: i + 1]))
        if kind.startswith("named models"):
            return []  # examples (motion, functions), not defaults
        m = re.match(r"^model \((\w+)\)$", kind)
        rest = parts[i + 1:]
        if m:
            family = m.group(1)
            if rest == ["type"]:
                code = default[len("default type "):] if default.startswith("default type ") else None
                if code is None:
                    return [f"{where}: {key}/type: the guide shows '{value}' as the default, the code "
                            f"declares none ({default})"]
                if code != value:
                    return [f"{where}: {key}/type: the guide says {value}, the code's default is {code}"]
                return []
            if rest:
                return check_entry(tables, ("model", family, rest[0]), rest[1:], value, where,
                                   (*prefix, *parts[: i + 1], rest[0]))
        if rest:
            continue  # a block: its entries are declared as key.sub
        if not default.startswith("default "):
            return [f"{where}: {key}: the guide shows {value} as the default, the code declares "
                    f"no default ({default})"]
        code = default[len("default "):]
        if not same(normalise(value), normalise(code)):
            return [f"{where}: {key}: the guide says {value}, the code's default is {code}"]
        return []
    shown = "/".join((*prefix, *parts))
    return [f"{where}: {shown}: unknown entry (not declared in {'/'.join(section[1:])})"]


def main():
    if len(sys.argv) != 4:
        print(__doc__, file=sys.stderr)
        return 2
    fvp_info, fvp_dictionary, guide = sys.argv[1:]
    r = subprocess.run([fvp_info, "--markdown"], capture_output=True, text=True)
    if r.returncode != 0:
        print(f"checkUserGuideDefaults: fvpInfo --markdown failed ({r.returncode}): {r.stderr}")
        return 1
    tables = parse_reference(r.stdout)

    lines = open(guide).read().splitlines()
    problems, blocks, entries = [], 0, 0
    i = 0
    while i < len(lines):
        m = re.match(r"^```yaml\s+defaults(?:\s+(\S+))?\s*$", lines[i])
        if not m:
            i += 1
            continue
        start = i + 1
        end = start
        while end < len(lines) and not lines[end].startswith("```"):
            end += 1
        name = f"{os.path.basename(guide)}:{start}"
        dictionary = m.group(1)
        if dictionary not in SECTIONS:
            problems.append(f"{name}: a defaults block must name its dictionary, one of: "
                            f"{', '.join(SECTIONS)} (found {dictionary!r})")
            i = end + 1
            continue
        blocks += 1
        block = Block(fvp_dictionary, "\n".join(lines[start:end]) + "\n")
        try:
            found = 0
            for parts, value in block.leaves():
                found += 1
                # the line of the entry in the guide, for the message
                at = start + 1
                for k in range(start, end):
                    if re.search(rf"(^|[\s{{,]){re.escape(parts[-1])}:", lines[k]):
                        at = k + 1
                        if all(p in lines[k] for p in parts[-2:]):
                            break
                problems += check_entry(tables, SECTIONS[dictionary], parts, value,
                                        f"{os.path.basename(guide)}:{at}: {dictionary}")
            entries += found
            if found == 0:
                problems.append(f"{name}: the defaults block of {dictionary} has no entries")
        finally:
            block.close()
        i = end + 1
    if blocks == 0:
        problems.append(f"{guide}: no block marked '```yaml defaults <dictionary>'")
    for p in problems:
        print(p)
    if problems:
        print(f"checkUserGuideDefaults: FAIL: {len(problems)} problem(s) with the defaults shown in "
              f"{guide} (the code's: fvpInfo --markdown): fix the guide, or the declaration")
        return 1
    print(f"checkUserGuideDefaults: {entries} entries in {blocks} blocks match the code's defaults")
    return 0


if __name__ == "__main__":
    sys.exit(main())
