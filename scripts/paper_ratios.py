#!/usr/bin/env python3
"""Compares a benchmark's kpi.csv with the paper's Table I as ratios of medians:
JIT* / EIT* and JIT* / BIT* for t_init, c_init and c_final (below 1: JIT* is better).
Our EIT* is JITstar-noJIT (Debian's OMPL 1.5.2 has no EIT*); EITstar is used instead
when the CSV has it.

    python3 scripts/paper_ratios.py RESULTS/kpi.csv
"""
import csv
import math
import sys

# The paper's Table I medians: problem -> planner -> (t_init, c_init, c_final).
PAPER = {
    "np4": {"EIT*": (0.011, 1.453, 0.529), "BIT*": (0.094, 1.497, 0.691), "JIT*": (0.009, 1.260, 0.489)},
    "np8": {"EIT*": (0.064, 2.742, 1.898), "BIT*": (0.377, 2.689, 1.945), "JIT*": (0.027, 2.178, 1.488)},
    "np16": {"EIT*": (0.086, 4.663, 3.486), "BIT*": (0.303, 4.147, 3.484), "JIT*": (0.047, 3.439, 2.963)},
    "rr4": {"EIT*": (0.085, 2.146, 1.238), "BIT*": (0.173, 2.227, 1.508), "JIT*": (0.073, 1.983, 1.149)},
    "rr8": {"EIT*": (0.014, 2.537, 0.847), "BIT*": (0.068, 2.412, 1.003), "JIT*": (0.008, 2.086, 0.601)},
    "rr16": {"EIT*": (0.253, 5.762, 3.985), "BIT*": (3.871, 8.347, 8.347), "JIT*": (0.185, 4.544, 3.608)},
}
COLUMNS = ("t_init_median", "c_init_median", "c_final_median")


def ratio(a, b):
    if not (math.isfinite(a) and math.isfinite(b)) or b == 0:
        return "n/a"
    return f"{a / b:.2f}"


def main():
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    rows = {}
    with open(sys.argv[1]) as f:
        for row in csv.DictReader(f):
            rows[(row["problem"], row["planner"])] = [float(row[c]) for c in COLUMNS]
    print("| problem | vs | t_init ours (paper) | c_init ours (paper) | c_final ours (paper) |")
    print("|---|---|---|---|---|")
    for problem, paper in PAPER.items():
        jit = rows.get((problem, "JITstar"))
        if jit is None:
            continue
        eit = rows.get((problem, "EITstar")) or rows.get((problem, "JITstar-noJIT"))
        bit = rows.get((problem, "BITstar"))
        for label, ours, theirs in (("EIT*", eit, paper["EIT*"]), ("BIT*", bit, paper["BIT*"])):
            if ours is None:
                continue
            cells = [
                f"{ratio(jit[k], ours[k])} ({ratio(paper['JIT*'][k], theirs[k])})" for k in range(3)
            ]
            print(f"| {problem} | JIT* / {label} | " + " | ".join(cells) + " |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
