"""Pose goals through jitstar.plan: a task stage with a pose goal and goal_as_pose on a
joint-space stage report where the path ends, as the CLI does."""

import pytest

import jitstar
from conftest import cli_plan


def test_pose_goal_stage_reports_the_goal_error(panda, tasks):
    r = jitstar.plan(robot=panda, scene=tasks / "gpit" / "scene.yaml",
                     request=tasks / "gpit" / "request.yaml", max_iterations=600, seed=1)
    assert r["exact"]
    assert r["problem"]["goal"] is None
    assert r["problem"]["goal_pose"][0]["link"] == "panda_hand"
    assert r["goal_pose_error"][0]["position"] <= 1e-3
    assert len(r["goal_sigma_min"]) == 1
    assert r["goal_optimisation"] is True


def test_goal_as_pose_matches_the_cli(cli, tmp_path, panda, tasks):
    args = dict(robot="two-pandas", scene=tasks / "pwt" / "scene.yaml",
                request=tasks / "pwt" / "request2.yaml", max_iterations=400, seed=1,
                motion_performance=False)
    r = jitstar.plan(goal_as_pose=True, **args)
    c = cli_plan(cli, tmp_path, "--robot", "two-pandas", "--scene", args["scene"],
                 "--request", args["request"], "--max-iterations", "400", "--seed", "1",
                 "--no-motion-performance", "--goal-as-pose")
    assert r["problem"]["goal_as_pose"] is True
    assert len(r["goal_pose_error"]) == 2
    for e in r["goal_pose_error"]:
        assert e["position"] <= 1e-4 and e["orientation"] <= 1e-3
    assert r["final_cost"] == c["final_cost"]
    assert r["goal_pose_error"] == c["goal_pose_error"]


def test_goal_as_pose_needs_a_robot_and_a_bool(tasks):
    with pytest.raises(ValueError, match="'goal_as_pose' needs 'robot'"):
        jitstar.plan(type="np", dim=4, goal_as_pose=True)
    with pytest.raises(ValueError, match="'goal_as_pose' must be a bool"):
        jitstar.plan(robot="panda", scene=tasks / "gpit" / "scene.yaml",
                     request=tasks / "gpit" / "request.yaml", goal_as_pose=1)
