"""jitstar.bench: the KPI rows of a campaign, equal to the CLI's for the same budget;
Ctrl-C stops a campaign with KeyboardInterrupt."""

import csv
import os
import pathlib
import signal
import subprocess
import sys
import time

import jitstar
from conftest import run_cli

CAMPAIGN = dict(problems="np4,rr4@2", planners="JITstar,RRTConnect", runs=2,
                max_iterations=3000, time=30.0, warmup=0.0, figures=False)


def test_bench_rows_equal_the_clis(cli, tmp_path):
    out = tmp_path / "py"
    rows = jitstar.bench(out=str(out), **CAMPAIGN)
    assert sorted(r["planner"] for r in rows) == ["JITstar", "JITstar", "RRTConnect",
                                                  "RRTConnect"]
    assert all(r["runs"] == 2 for r in rows)
    assert all(isinstance(r["c_final_median"], float) for r in rows)
    jit = [r for r in rows if r["planner"] == "JITstar"]
    assert all(r["success_rate"] == 1.0 for r in jit)

    cli_out = tmp_path / "cli"
    run_cli(cli, "bench", "--problems", CAMPAIGN["problems"], "--planners",
            CAMPAIGN["planners"], "--runs", 2, "--max-iterations", 3000, "--time", 30,
            "--warmup", 0, "--no-figures", "--out", cli_out)
    with open(cli_out / "kpi.csv", newline="") as f:
        expected = list(csv.DictReader(f))
    assert len(expected) == len(rows)
    for got, want in zip(rows, expected):
        assert list(got.keys()) == list(want.keys())
        assert got["problem"] == want["problem"] and got["planner"] == want["planner"]
        # The iteration budget ends every run: the costs are the same; times are not.
        for key in ("runs", "success_rate", "c_init_median", "c_final_median",
                    "c_final_min", "c_final_max"):
            assert got[key] == type(got[key])(want[key]), key
    assert (out / "results.json").is_file()


def run_and_interrupt(out, campaign, ready):
    """Runs jitstar.bench(out=out, **campaign) in a python3 process, sends it SIGINT once
    ready() holds; returns its output and the run files stored."""
    # Python's own Ctrl-C handler, also where this test runs with SIGINT ignored (a
    # background job of a shell: Python then leaves SIGINT ignored).
    script = (
        "import signal\n"
        "signal.signal(signal.SIGINT, signal.default_int_handler)\n"
        "import jitstar\n"
        "try:\n"
        f"    jitstar.bench(out={str(out)!r}, **{campaign!r})\n"
        "    print('finished')\n"
        "except KeyboardInterrupt:\n"
        "    print('interrupted')\n")
    proc = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, env=os.environ.copy())
    while proc.poll() is None and not ready():
        time.sleep(0.05)
    assert proc.poll() is None, proc.communicate()
    proc.send_signal(signal.SIGINT)
    stdout, stderr = proc.communicate()
    assert proc.returncode == 0, stderr
    return stdout.strip(), stderr


def test_ctrl_c_in_the_warm_up_interrupts_a_bench(tmp_path):
    out = tmp_path / "campaign"
    # Each run and the warm-up take their whole 3 s (no iteration budget): the signal
    # arrives in the warm-up, and the campaign ends before its first run.
    stdout, stderr = run_and_interrupt(
        out, dict(problems="rr4", planners="JITstar", runs=50, time=3.0, warmup=3.0,
                  figures=False), lambda: (out / "runs").is_dir())
    assert stdout == "interrupted", stderr
    assert not list((out / "runs").rglob("*.json"))
    assert (out / "kpi.csv").is_file()


def test_ctrl_c_interrupts_a_bench(tmp_path):
    out = tmp_path / "campaign"
    runs = out / "runs" / "np4" / "JITstar"
    # Once a run is stored the campaign is in its loop.
    stdout, stderr = run_and_interrupt(
        out, dict(problems="np4", planners="JITstar", runs=500, time=0.5, warmup=0.0,
                  figures=False), lambda: runs.is_dir() and any(runs.glob("*.json")))
    assert stdout == "interrupted", stderr
    stored = len(list(runs.glob("*.json")))
    assert 1 <= stored < 500
    # The finished runs are reported.
    assert (out / "kpi.csv").is_file()
    assert "--resume" in stderr
