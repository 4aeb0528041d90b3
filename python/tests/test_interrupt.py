"""Ctrl-C (SIGINT) stops jitstar.plan and a campaign's warm-up within moments, raising
KeyboardInterrupt, long before their 30 s time limits."""

import os
import signal
import subprocess
import sys
import time

# Far below the 30 s budgets, far above the 0.1 s the calls take to stop (a loaded
# machine starts and ends processes slowly).
BOUND = 5.0


def interrupt(call, delay=1.0):
    """Runs `call` (Python source) in a python3 process, sends it SIGINT `delay` seconds
    after the call began; returns its output and the seconds from the signal to its end."""
    # Python's own Ctrl-C handler, also where this test runs with SIGINT ignored (a
    # background job of a shell: Python then leaves SIGINT ignored).
    script = (
        "import signal, sys\n"
        "signal.signal(signal.SIGINT, signal.default_int_handler)\n"
        "import jitstar\n"
        "print('ready', flush=True)\n"
        "try:\n"
        f"    {call}\n"
        "    print('finished')\n"
        "except KeyboardInterrupt:\n"
        "    print('interrupted')\n")
    proc = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, env=os.environ.copy())
    assert proc.stdout.readline().strip() == "ready", proc.communicate()
    time.sleep(delay)
    assert proc.poll() is None, proc.communicate()
    sent = time.monotonic()
    proc.send_signal(signal.SIGINT)
    stdout, stderr = proc.communicate(timeout=60)
    took = time.monotonic() - sent
    assert proc.returncode == 0, stderr
    return stdout.strip(), stderr, took


def test_ctrl_c_stops_a_plan():
    stdout, stderr, took = interrupt(
        "jitstar.plan(type='rr', dim=4, planner='JITstar', time=30.0)")
    assert stdout == "interrupted", stderr
    assert took < BOUND


def test_ctrl_c_stops_a_plan_of_another_planner():
    # Informed RRT* never stops before its time limit on its own.
    stdout, stderr, took = interrupt(
        "jitstar.plan(type='rr', dim=4, planner='InformedRRTstar', time=30.0)")
    assert stdout == "interrupted", stderr
    assert took < BOUND


def test_ctrl_c_stops_a_bench_warm_up(tmp_path):
    out = tmp_path / "campaign"
    stdout, stderr, took = interrupt(
        f"jitstar.bench(out={str(out)!r}, problems='rr4', planners='JITstar', runs=5, "
        "time=30.0, warmup=30.0, figures=False)")
    assert stdout == "interrupted", stderr
    assert took < BOUND
    assert not list((out / "runs").rglob("*.json"))
