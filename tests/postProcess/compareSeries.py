#!/usr/bin/python3
"""compareSeries.py RUN.dat POST.dat [MIN]: at every time of both series, the line of the
post-processed series POST.dat must be the line of the in-run series RUN.dat, token for token
(the printed precision, 15 significant digits), and the column headers must be equal. At least
MIN times (default 1) must be common (the run may write less often than the time directories). Prints the
number of compared times; exits 1 on the first difference.
"""
import sys


def read(path):
    header, rows = [], {}
    with open(path) as f:
        for line in f:
            if line.startswith("#"):
                header.append(line.rstrip("\n"))
            elif line.strip():
                tokens = line.split()
                rows[tokens[0]] = tokens[1:]
    return header, rows


run_file, post_file = sys.argv[1], sys.argv[2]
minimum = int(sys.argv[3]) if len(sys.argv) > 3 else 1
run_header, run = read(run_file)
post_header, post = read(post_file)
if run_header[1:] != post_header[1:]:  # the title may name other start times; columns not
    sys.exit(f"compareSeries.py: the columns differ:\n  {run_header}\n  {post_header}")
common = [t for t in post if t in run]
if len(common) < minimum:
    sys.exit(f"compareSeries.py: {post_file} and {run_file} have {len(common)} common times")
for t in common:
    if post[t] != run[t]:
        sys.exit(f"compareSeries.py: at time {t}\n  run:  {run[t]}\n  post: {post[t]}")
print(f"{post_file}: {len(common)} of {len(post)} times compared, equal to the run's")
