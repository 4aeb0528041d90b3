#!/usr/bin/env python3
"""Renders benchmark figures like the paper's Fig. 3 from the curve files that
`jitstar bench` writes (FOLDER/<problem>.json): median cost over time with its 99 %
nonparametric confidence band (top), success over time with its Clopper-Pearson band
(bottom), every planner in one figure, log-scaled time axis. Writes FOLDER/<problem>.png.
For robot problems (runs whose metrics hold a sigma_profile, in RESULTS/results.json) it
also draws sigma_min along the path like the paper's Fig. 4 g-k: per arm, the median over
the solved runs of sigma_min at each fraction of the path's length, with the quartile
band, every planner in one figure: FOLDER/<problem>-sigma.png.

    python3 scripts/plot_benchmark.py RESULTS/figures
"""
import glob
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

STYLE = {
    "JITstar": ("#d62728", "-", 2.2),
    "JITstar-noJIT": ("#1f77b4", "-", 1.6),
    "JITstar-paper": ("#c49c94", "--", 1.4),
    "JITstar-noShortcut": ("#8c564b", ":", 1.4),
    "JITstar-noMP": ("#ff7f0e", "--", 1.6),
    "JITstar-edge": ("#ff9896", "--", 1.4),
    "JITstar-sample": ("#9467bd", "--", 1.4),
    "EITstar": ("#17becf", "-", 1.6),
    "AITstar": ("#2ca02c", "-", 1.4),
    "BITstar": ("#8c564b", "-", 1.4),
    "ABITstar": ("#e377c2", "-", 1.4),
    "InformedRRTstar": ("#7f7f7f", ":", 1.4),
    "RRTsharp": ("#bcbd22", ":", 1.4),
    "RRTConnect": ("#000000", ":", 1.4),
    "BLITstar": ("#aec7e8", "-", 1.4),
    "AORRTC": ("#17a2b8", "-.", 1.6),
}


def values(seq):
    return [math.nan if v is None else v for v in seq]


def plot(path):
    with open(path) as f:
        data = json.load(f)
    times = data["times"]
    fig, (ax_cost, ax_success) = plt.subplots(
        2, 1, figsize=(8, 7), sharex=True, gridspec_kw={"height_ratios": [2, 1]}
    )
    finite = [
        v
        for s in data["planners"].values()
        for key in ("median", "median_lower", "median_upper")
        for v in s[key]
        if v is not None
    ]
    top = max(finite) * 1.05 if finite else 1.0
    for name, s in data["planners"].items():
        color, style, width = STYLE.get(name, (None, "-", 1.2))
        median = values(s["median"])
        lower = values(s["median_lower"])
        # An infinite upper bound of a finite median: the band reaches the top.
        upper = [
            top if (u is None and m is not None) else (math.nan if u is None else u)
            for u, m in zip(s["median_upper"], s["median"])
        ]
        line = ax_cost.plot(times, median, style, color=color, lw=width, label=name)[0]
        ax_cost.fill_between(times, lower, upper, color=line.get_color(), alpha=0.15, lw=0)
        ax_success.plot(times, [100 * v for v in s["success"]], style, color=line.get_color(), lw=width)
        ax_success.fill_between(
            times,
            [100 * v for v in s["success_lower"]],
            [100 * v for v in s["success_upper"]],
            color=line.get_color(),
            alpha=0.12,
            lw=0,
        )
    runs = max((s["runs"] for s in data["planners"].values()), default=0)
    ax_cost.set_title(
        f"{data['problem']}: median cost with {int(round(100 * data['confidence']))} % "
        f"confidence band ({runs} runs)"
    )
    ax_cost.set_ylabel("cost (path length)")
    ax_cost.set_ylim(bottom=0.0, top=top)
    ax_cost.grid(True, which="both", alpha=0.3)
    ax_cost.legend(fontsize=8, ncol=2)
    ax_success.set_xscale("log")
    ax_success.set_xlim(times[0], times[-1])
    ax_success.set_ylim(0, 100)
    ax_success.set_ylabel("success [%]")
    ax_success.set_xlabel("time [s] (setup included)")
    ax_success.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    out = os.path.splitext(path)[0] + ".png"
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return out


def quantile(sorted_values, q):
    """The ceil(q (n - 1))-th smallest value, as the report's percentiles."""
    return sorted_values[math.ceil(q * (len(sorted_values) - 1))]


def plot_sigma(folder, problem, runs):
    by_planner = {}
    for r in runs:
        by_planner.setdefault(r["planner"], []).append(r["metrics"]["sigma_profile"])
    arms = max(len(p[0]) for p in by_planner.values())
    fig, axes = plt.subplots(arms, 1, figsize=(8, 3.2 * arms), sharex=True, squeeze=False)
    for name, profiles in by_planner.items():
        color, style, width = STYLE.get(name, (None, "-", 1.2))
        for arm in range(arms):
            ax = axes[arm][0]
            curves = [p[arm] for p in profiles if len(p) > arm]
            points = len(curves[0])
            xs = [k / (points - 1) for k in range(points)]
            columns = [sorted(c[k] for c in curves) for k in range(points)]
            median = [quantile(c, 0.5) for c in columns]
            line = ax.plot(xs, median, style, color=color, lw=width,
                           label=f"{name} ({len(curves)} paths)")[0]
            ax.fill_between(xs, [quantile(c, 0.25) for c in columns],
                            [quantile(c, 0.75) for c in columns],
                            color=line.get_color(), alpha=0.12, lw=0)
    for arm in range(arms):
        ax = axes[arm][0]
        ax.set_ylabel(f"sigma_min, arm {arm}" if arms > 1 else "sigma_min")
        ax.set_ylim(bottom=0.0)
        ax.grid(True, alpha=0.3)
    axes[0][0].set_title(f"{problem}: sigma_min along the path (median, quartile band)")
    axes[0][0].legend(fontsize=8, ncol=2)
    axes[-1][0].set_xlabel("fraction of the path's length")
    fig.tight_layout()
    out = os.path.join(folder, f"{problem}-sigma.png")
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return out


def plot_sigma_profiles(folder):
    results = os.path.join(os.path.dirname(os.path.abspath(folder)), "results.json")
    if not os.path.exists(results):
        return
    with open(results) as f:
        runs = json.load(f).get("runs", [])
    by_problem = {}
    for r in runs:
        if r.get("exact") and "sigma_profile" in r.get("metrics", {}):
            by_problem.setdefault(r["problem"], []).append(r)
    for problem, solved in sorted(by_problem.items()):
        plot_sigma(folder, problem, solved)


def main():
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    files = sorted(glob.glob(os.path.join(sys.argv[1], "*.json")))
    for path in files:
        plot(path)
    plot_sigma_profiles(sys.argv[1])
    return 0


if __name__ == "__main__":
    sys.exit(main())
