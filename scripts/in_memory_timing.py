#!/usr/bin/python3
"""Timings of the in-memory Python API (README, "Python"): Scene.valid on 10,000 Panda
configurations (batch, and a loop of single calls), and the cost of one jitstar.plan on
in-memory objects against the CLI on the same problem (iteration-limited, same seed).

    PYTHONPATH=build/python /usr/bin/python3 scripts/in_memory_timing.py [build/bin/jitstar]
"""

import os
import pathlib
import subprocess
import sys
import tempfile
import time

import numpy as np

import jitstar

ROOT = pathlib.Path(__file__).resolve().parents[1]
DATA = pathlib.Path(os.environ.get("JITSTAR_DATA_DIR") or ROOT.parent / "shared" / "data")
SCENE = DATA / "mbm/panda/box/scene0001.yaml"
REQUEST = DATA / "mbm/panda/box/request0001.yaml"
START = [0, -0.785, 0, -2.356, 0, 1.571, 0.785]
GOAL = [0.4534448383669427, 1.7628, 0.1941262264518609, -0.8667848896139277,
        -0.3798524112731043, 2.606927984171601, -0.1898611792470702]


def best(f, repeat):
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        f()
        times.append(time.perf_counter() - t0)
    return min(times), sorted(times)[len(times) // 2]


def main():
    cli = sys.argv[1] if len(sys.argv) > 1 else str(ROOT / "build/bin/jitstar")
    robot = jitstar.Robot("panda")
    scene = jitstar.Scene.load(str(SCENE))
    Q = np.random.default_rng(1).uniform(robot.lower_limits, robot.upper_limits, (10000, 7))
    scene.valid(robot, Q)  # the checker, built
    lo, med = best(lambda: scene.valid(robot, Q), 20)
    print("valid(Q), 10,000 configurations: %.3f ms (median %.3f), %.2f us per configuration"
          % (lo * 1e3, med * 1e3, lo / len(Q) * 1e6))
    rows = list(Q)
    lo1, med1 = best(lambda: [scene.valid(robot, q) for q in rows], 3)
    print("a loop of 10,000 valid(q) calls: %.1f ms (median %.1f), %.2f us per call"
          % (lo1 * 1e3, med1 * 1e3, lo1 / len(Q) * 1e6))
    print("valid fraction %.3f; batch %.1fx faster than the loop"
          % (scene.valid(robot, Q).mean(), lo1 / lo))

    # The request's robot (group panda_arm) and its two attempts.
    arm = jitstar.Robot("panda", group="panda_arm")
    for iterations in (1, 300):
        mem = lambda: jitstar.plan(robot=arm, scene=scene, start=START, goal=GOAL, attempts=2,
                                   max_iterations=iterations, seed=1, planner="JITstar")
        mem()
        repeat = 10 if iterations == 1 else 3
        lo_m, med_m = best(mem, repeat)
        with tempfile.TemporaryDirectory() as d:
            cmd = [cli, "plan", "--robot", "panda", "--scene", str(SCENE), "--request",
                   str(REQUEST), "--max-iterations", str(iterations), "--seed", "1",
                   "--planner", "JITstar", "--out", os.path.join(d, "r.json")]
            run = lambda: subprocess.run(cmd, check=False, stdout=subprocess.DEVNULL,
                                         stderr=subprocess.DEVNULL)
            run()
            lo_c, med_c = best(run, repeat)
        print("plan, %d iterations: in memory %.1f ms (median %.1f); CLI %.1f ms (median %.1f)"
              % (iterations, lo_m * 1e3, med_m * 1e3, lo_c * 1e3, med_c * 1e3))
    print("command:", " ".join(cmd))


if __name__ == "__main__":
    main()
