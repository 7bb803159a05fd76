#!/usr/bin/python3
"""Regenerate the table of cases in README.md from the cases' `expected` files."""
import os

here = os.path.dirname(os.path.abspath(__file__))
rows = []
for c in sorted(os.listdir(os.path.join(here, "cases"))):
    lines = open(os.path.join(here, "cases", c, "expected")).read().splitlines()
    command = lines[0].split(":", 1)[1].strip()
    code = lines[1].split(":", 1)[1].strip()
    matches = [l.split(":", 1)[1].strip() for l in lines[2:] if l.startswith("match:")]
    cells = " · ".join("`" + m.replace("|", "\\|") + "`" for m in matches[:2])
    rows.append(f"| `{c}` | `{command}` | {code} | {cells} |")
readme = os.path.join(here, "README.md")
text = open(readme).read()
head = text[: text.index("| Case | Command | Exit | Must match |")]
open(readme, "w").write(head + "| Case | Command | Exit | Must match |\n|---|---|---|---|\n" + "\n".join(rows) + "\n")
