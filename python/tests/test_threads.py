"""The GIL is released while planning; a Ctrl-C during a plan with a time limit lets the
plan return normally."""

import os
import signal
import subprocess
import sys
import threading
import time

import jitstar


def test_gil_is_released_while_planning():
    counter = [0]
    done = threading.Event()

    def count():
        while not done.is_set():
            counter[0] += 1

    worker = threading.Thread(target=count)
    worker.start()
    try:
        before = counter[0]
        # No iteration budget: the plan runs for its whole time limit.
        result = jitstar.plan(type="np", dim=4, time=0.5)
        during = counter[0] - before
    finally:
        done.set()
        worker.join()
    assert result["time_limit"] == 0.5
    # Holding the GIL, the plan would let the counting thread run not at all.
    assert during > 10000, during


def test_plans_in_threads_are_independent():
    results = {}

    def run(seed):
        results[seed] = jitstar.plan(type="rr", dim=3, seed=seed, max_iterations=200,
                                     planner="RRTConnect")

    # One at a time (OMPL's global seed is per process), each in its own thread.
    for seed in (1, 2):
        t = threading.Thread(target=run, args=(seed,))
        t.start()
        t.join()
    assert results[1]["problem"] != results[2]["problem"]


def test_ctrl_c_during_a_plan_returns_normally():
    script = (
        "import signal, sys, jitstar\n"
        "caught = []\n"
        "signal.signal(signal.SIGINT, lambda *a: caught.append(1))\n"
        "print('ready', flush=True)\n"
        "r = jitstar.plan(type='np', dim=4, time=1.0)\n"
        "print(r['time_limit'], r['elapsed'] >= 0.9, r['solved'], flush=True)\n"
        "print('caught', len(caught))\n")
    proc = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, env=os.environ.copy())
    assert proc.stdout.readline().strip() == "ready"
    time.sleep(0.3)  # into the plan
    proc.send_signal(signal.SIGINT)
    stdout, stderr = proc.communicate()
    assert proc.returncode == 0, stderr
    lines = stdout.split("\n")
    assert lines[0] == "1.0 True True", stdout + stderr
    assert lines[1] == "caught 1"
