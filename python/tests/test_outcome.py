"""What a plan says happened: solved only for an exact, re-validated path, the CLI's exit
status in the result, and the stop rules (stop=, cost_threshold=)."""

import pytest

import jitstar

WALLED_OFF = {
    "type": "custom",
    "bounds": [[-0.5, 0.5], [-0.5, 0.5]],
    "start": [-0.2, 0.0],
    "goal": [0.2, 0.0],
    "boxes": [{"center": [0.0, 0.0], "widths": [0.2, 1.0]}],
    "resolution": 0.001,
}


def test_an_approximate_path_is_not_solved():
    r = jitstar.plan(problem=WALLED_OFF, planner="RRTConnect", time=0.2)
    assert r["solved"] is False
    assert r["approximate"] is True
    assert r["goal_distance"] > 0
    assert r["outcome"] == "not solved"
    assert r["exit_status"] == 3
    assert r["final_cost"] is None


def test_a_solved_plan_carries_exit_status_zero():
    r = jitstar.plan(type="np", dim=4, max_iterations=3000)
    assert r["solved"] is True
    assert (r["outcome"], r["exit_status"], r["stopped_by"]) == ("solved", 0, "iterations")


def test_stop_first_and_cost_threshold():
    r = jitstar.plan(type="np", dim=4, time=20.0, stop="first")
    assert r["stopped_by"] == "first solution"
    assert r["elapsed"] < 10.0
    r = jitstar.plan(type="np", dim=4, time=20.0, cost_threshold=0.5)
    assert r["stopped_by"] == "cost threshold"
    assert r["final_cost"] <= 0.5
    assert r["stop"] == {"rule": "budget", "cost_threshold": 0.5}


@pytest.mark.parametrize("kwargs, expected", [
    ({"stop": "fast"}, "'stop' must be"),
    ({"cost_threshold": -1.0}, "'cost_threshold' must be"),
    ({"stop": "converged", "converge_window": 2.0}, "'converge_window' must be"),
])
def test_bad_stop_keywords(kwargs, expected):
    with pytest.raises(ValueError, match=expected):
        jitstar.plan(type="np", dim=2, time=0.05, **kwargs)
