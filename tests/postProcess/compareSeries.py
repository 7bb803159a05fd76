#!/usr/bin/python3
"""compareSeries.py RUN.dat POST.dat: every line of the post-processed series POST.dat must be
the line of the in-run series RUN.dat at the same time, token for token (the printed
precision, 15 significant digits), and the headers must be equal. Prints the number of
compared times; exits 1 on the first difference.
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
run_header, run = read(run_file)
post_header, post = read(post_file)
if run_header[1:] != post_header[1:]:  # the title may name other start times; columns not
    sys.exit(f"compareSeries.py: the columns differ:\n  {run_header}\n  {post_header}")
if not post:
    sys.exit(f"compareSeries.py: {post_file} holds no line")
for t, values in post.items():
    if t not in run:
        sys.exit(f"compareSeries.py: time {t} of {post_file} is not in {run_file}")
    if values != run[t]:
        sys.exit(f"compareSeries.py: at time {t}\n  run:  {run[t]}\n  post: {values}")
print(f"{post_file}: {len(post)} times equal to the run's")
