#!/usr/bin/env python3
"""Checks bench_quality's per-sequence spread columns against single-sequence runs.

check_spread.py FSG BENCH_QUALITY WORKDIR: synthesises two short kitchens, runs
bench_quality on each alone and on both together (one process), and checks that
the pair's "prec.min/md" is the minimum and the mean (the median of two) of the
single runs' precisions, and that a single run's spread is its own value twice.
"""
import os
import re
import shutil
import subprocess
import sys

TIMEOUT_SECONDS = 120


def run(cmd):
    return subprocess.run(cmd, check=True, capture_output=True, text=True, timeout=TIMEOUT_SECONDS).stdout


def full_rows(output):
    # "full           |  86.6    36.4 |   83.7/86.6   28.3/36.7 | ..."
    rows = re.findall(r"^full\s+\|\s+([\d.]+)\s+\S+\s+\|\s+([\d.]+)/([\d.]+)\s", output, re.M)
    return [tuple(float(x) for x in r) for r in rows]


def main():
    fsg, bench, work = sys.argv[1:4]
    shutil.rmtree(work, ignore_errors=True)
    suites = {name: os.path.join(work, name) for name in ("one", "two", "both")}
    for seed, alone in ((1, "one"), (2, "two")):
        for suite in (suites[alone], suites["both"]):
            run([fsg, "synth", os.path.join(suite, f"kitchen-s{seed}"), "--scene", "kitchen", "--seed", str(seed),
                 "--frames", "8", "--width", "160", "--height", "120"])
    out = run([bench, suites["one"], suites["two"], suites["both"], "--variant", "full"])
    rows = full_rows(out)
    if len(rows) != 3:
        sys.exit(f"expected 3 'full' rows, got {len(rows)}:\n{out}")
    (p1, min1, med1), (p2, min2, med2), (_, min_both, med_both) = rows
    problems = []
    if (min1, med1) != (p1, p1) or (min2, med2) != (p2, p2):
        problems.append("a one-sequence suite's min/median is not its own precision")
    if min_both != min(p1, p2):
        problems.append(f"min {min_both} != min({p1}, {p2})")
    if abs(med_both - (p1 + p2) / 2) > 0.051:  # each printed to one decimal
        problems.append(f"median {med_both} != mean({p1}, {p2})")
    if p1 == p2:
        problems.append("the two seeds give the same precision: the check cannot tell min from median")
    if problems:
        sys.exit("; ".join(problems) + "\n" + out)
    print(f"ok: precisions {p1} and {p2}; pair min/median {min_both}/{med_both}")


if __name__ == "__main__":
    main()
