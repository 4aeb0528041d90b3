#!/usr/bin/env python3
"""Pooled table of a robot campaign's results.json: per planner over all problems, the
number solved, median time to first solution, median first and final cost (a run without
an exact solution counts as infinity), the median over solved runs of each run's
smallest min sigma_min over its arms, and how many solved runs' paths hold a state that
collides when checked independently every 0.001 rad (fine_colliding_states; "n/a" for
campaigns without that check), with the deepest penetration among them. Medians as in
kpi.md (no averaging of the two middle values). A planner whose paths were simplified
(RRT-Connect: OMPL's path simplifier within the rest of the budget, re-validated; run
field "simplified") is marked "(simplified)": its c_init is the path as found, its
c_final the simplified one. Prints Markdown.

Usage: scripts/robot_summary.py RESULTS.json [--per-problem]
"""
import json
import lzma
import math
import sys


def median(values):
    """The median as kpi.md reports it (Planner Developer Tools): the sorted value at
    index ceil(0.5 (N - 1)), no averaging."""
    if not values:
        return math.inf
    ordered = sorted(values)
    return ordered[math.ceil(0.5 * (len(ordered) - 1))]


def fmt_time(t):
    if math.isinf(t):
        return "inf"
    return f"{t * 1e3:.3g} ms" if t < 1.0 else f"{t:.3g} s"


def fmt(x):
    return "inf" if math.isinf(x) else f"{x:.3g}"


def summarise(runs):
    by_planner = {}
    for r in runs:
        by_planner.setdefault(r["planner"], []).append(r)
    rows = []
    for planner, rs in by_planner.items():
        solved = [r for r in rs if r.get("exact")]
        inf = math.inf
        t_init = [r.get("initial_solution_time") if r.get("exact") else inf for r in rs]
        c_init = [r.get("initial_solution_cost") if r.get("exact") else inf for r in rs]
        c_final = [r.get("final_cost") if r.get("exact") else inf for r in rs]
        sigma = [
            min(r["metrics"]["min_sigma_min"])
            for r in solved
            if r.get("metrics") and r["metrics"].get("min_sigma_min")
        ]
        fine = [r["metrics"] for r in solved
                if r.get("metrics") and "fine_colliding_states" in r["metrics"]]
        colliding = [m for m in fine if m["fine_colliding_states"] > 0]
        deepest = max((-m["fine_min_clearance"] for m in colliding), default=0.0)
        label = planner + (" (simplified)" if any(r.get("simplified") for r in rs) else "")
        rows.append(
            (label, f"{len(solved)}/{len(rs)}", fmt_time(median(t_init)), fmt(median(c_init)),
             fmt(median(c_final)), fmt(median(sigma)),
             f"{len(colliding)}/{len(fine)}" if fine else "n/a",
             f"{deepest * 1e3:.2f}" if colliding else "-")
        )
    return rows


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    # The committed campaigns keep their raw runs compressed (results.json.xz).
    opener = lzma.open if sys.argv[1].endswith(".xz") else open
    with opener(sys.argv[1], "rt") as f:
        runs = json.load(f)["runs"]
    groups = {"all problems": runs}
    if "--per-problem" in sys.argv[2:]:
        groups = {}
        for r in runs:
            groups.setdefault(r["problem"], []).append(r)
    for name, rs in groups.items():
        print(f"\n{name}:\n")
        print("| planner | solved | t_init | c_init | c_final | min sigma_min "
              "| colliding at 0.001 rad | deepest [mm] |")
        print("| --- | --- | --- | --- | --- | --- | --- | --- |")
        for row in summarise(rs):
            print("| " + " | ".join(row) + " |")


if __name__ == "__main__":
    main()
