"""Many plans in one process do not grow its memory."""

import os

import jitstar


def rss_bytes():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")


def plan_many(count):
    for i in range(count):
        result = jitstar.plan(type="rr", dim=2, seed=1 + i % 7, max_iterations=30)
        assert result["planner"] == "JITstar"


def test_thousand_plans_do_not_grow_rss():
    plan_many(100)  # warm-up: allocator pools, OMPL's singletons, NumPy
    before = rss_bytes()
    plan_many(1000)
    grown = rss_bytes() - before
    # A leak of one plan's graph or path (kilobytes) times 1,000 would exceed this.
    assert grown < 4 * 1024 * 1024, f"RSS grew by {grown / 1e6:.1f} MB over 1,000 plans"
