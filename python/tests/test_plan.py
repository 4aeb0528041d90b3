"""jitstar.plan and jitstar.problem against the CLI: the same fields, and for the same
seed and iteration budget the same costs and paths."""

import json

import numpy as np
import pytest

import jitstar
from conftest import SHARED_DATA, cli_plan, run_cli

# Fields that measure time: they differ from run to run.
TIMED = {"elapsed", "cpu_time", "initial_solution_time", "cost_history", "refine_time"}


def assert_same_result(py, cli):
    assert list(py.keys()) == list(cli.keys())
    for key in cli:
        if key in TIMED:
            continue
        if key == "path":
            assert isinstance(py["path"], np.ndarray)
            assert py["path"].dtype == np.float64
            assert py["path"].shape == (len(cli["path"]), len(cli["path"][0]))
            assert np.array_equal(py["path"], np.array(cli["path"]))
        elif key == "attempts":  # each attempt's elapsed time differs
            untimed = [[{k: v for k, v in a.items() if k not in TIMED} for a in r[key]]
                       for r in (py, cli)]
            assert untimed[0] == untimed[1], key
        else:
            assert py[key] == cli[key], key


def test_planners_lists_jitstar():
    names = jitstar.planners()
    assert "JITstar" in names
    assert "RRTConnect" in names
    assert all(isinstance(n, str) for n in names)


def test_version():
    assert jitstar.__version__.count(".") == 2
    assert jitstar.version.startswith("jitstar " + jitstar.__version__)


@pytest.mark.parametrize("args", [
    dict(type="np", dim=4, seed=1, max_iterations=400),
    dict(type="rr", dim=3, seed=7, max_iterations=300),
    dict(type="rr-pdt", dim=2, seed=4, max_iterations=600, planner="JITstar-noJIT"),
    dict(type="np", dim=2, seed=5, max_iterations=200, planner="RRTConnect"),
])
def test_plan_equals_cli(cli, tmp_path, args):
    cli_args = []
    for key, value in args.items():
        cli_args += ["--" + key.replace("_", "-"), value]
    expected = cli_plan(cli, tmp_path, *cli_args)
    result = jitstar.plan(**args)
    assert result["exact"] is True
    assert_same_result(result, expected)
    assert result["final_cost"] == expected["final_cost"]


def test_plan_with_params_equals_cli(cli, tmp_path):
    expected = cli_plan(cli, tmp_path, "--max-iterations", 300, "--seed", 4,
                        "--param", "batch_size=40", "--param", "use_jit_sample=0")
    result = jitstar.plan(max_iterations=300, seed=4,
                          params={"batch_size": 40, "use_jit_sample": False})
    assert_same_result(result, expected)
    # The parameters change the run.
    assert jitstar.plan(max_iterations=300, seed=4)["samples"] != result["samples"]


def test_problem_equals_cli(cli):
    expected = json.loads(run_cli(cli, "problem", "--type", "rr", "--dim", 3,
                                  "--seed", 11).stdout)
    assert jitstar.problem(type="rr", dim=3, seed=11) == expected


def test_plan_problem_dict_and_file_equal_cli(cli, tmp_path):
    problem = jitstar.problem(type="rr", dim=3, seed=7)
    path = tmp_path / "problem.json"
    path.write_text(json.dumps(problem))
    expected = cli_plan(cli, tmp_path, "--problem", path, "--max-iterations", 2500)
    assert_same_result(jitstar.plan(problem=problem, max_iterations=2500), expected)
    assert_same_result(jitstar.plan(problem=str(path), max_iterations=2500), expected)
    assert_same_result(jitstar.plan(problem=path, max_iterations=2500), expected)


def test_repeated_plans_are_repeatable():
    first = jitstar.plan(type="rr", dim=4, seed=2, max_iterations=300)
    other = jitstar.plan(type="rr", dim=4, seed=3, max_iterations=300)
    again = jitstar.plan(type="rr", dim=4, seed=2, max_iterations=300)
    assert first["final_cost"] == again["final_cost"]
    assert np.array_equal(first["path"], again["path"])
    assert other["problem"] != first["problem"]


def test_robot_plan_equals_cli(cli, tmp_path, tasks, panda):
    args = dict(robot=panda, scene=str(tasks / "gpit" / "scene.yaml"),
                request=str(tasks / "gpit" / "request.yaml"), max_iterations=1500)
    expected = cli_plan(cli, tmp_path, "--robot", args["robot"], "--scene", args["scene"],
                        "--request", args["request"], "--max-iterations", 1500)
    result = jitstar.plan(**args)
    assert result["exact"] is True
    assert result["problem"]["type"] == "robot"
    assert result["path"].shape[1] == len(result["joint_names"]) == 7
    assert_same_result(result, expected)


def test_robot_plan_without_motion_performance(tasks, panda):
    result = jitstar.plan(robot=panda, scene=tasks / "gpit" / "scene.yaml",
                          request=tasks / "gpit" / "request.yaml", max_iterations=1500,
                          motion_performance=False, resolution=0.05)
    assert result["motion_performance"] is False
    assert result["danger_field"] is None
    assert result["problem"]["resolution"] == 0.05
    assert result["exact"] is True


def test_robot_plan_motion_check(tasks, panda):
    args = dict(robot=panda, scene=tasks / "gpit" / "scene.yaml",
                request=tasks / "gpit" / "request.yaml", max_iterations=800,
                motion_performance=False)
    assert jitstar.plan(**args)["problem"]["motion_check"] == "certified"
    result = jitstar.plan(motion_check="resolution", **args)
    assert result["problem"]["motion_check"] == "resolution"
    assert result["exact"] is True
    with pytest.raises(ValueError, match="'motion_check' must be 'certified' or 'resolution'"):
        jitstar.plan(motion_check="fine", **args)
    with pytest.raises(ValueError, match="'motion_check' needs 'robot'"):
        jitstar.plan(type="rr", dim=2, motion_check="certified")


def test_robot_plan_mesh_check(tasks, panda):
    args = dict(robot=panda, scene=tasks / "gpit" / "scene.yaml",
                request=tasks / "gpit" / "request.yaml", max_iterations=800,
                motion_performance=False)
    assert "mesh_check" not in jitstar.plan(**args)
    result = jitstar.plan(mesh_check=True, mesh_step=0.01, **args)
    check = result["mesh_check"]
    assert check["step"] == 0.01
    assert check["states"] > len(result["path"])
    assert check["valid"] == (check["colliding_states"] == 0
                              and check["self_colliding_states"] == 0)
    with pytest.raises(ValueError, match="'mesh_step' goes with 'mesh_check'"):
        jitstar.plan(mesh_step=0.01, **args)
    with pytest.raises(ValueError, match="'mesh_check' needs 'robot'"):
        jitstar.plan(type="rr", dim=2, mesh_check=True)


def test_robot_plan_to_the_goal_pose_equals_cli(cli, tmp_path, panda):
    # A MotionBenchMaker request (a joint goal) from the shared data, planned to the pose
    # its goal reaches.
    box = SHARED_DATA / "mbm" / "panda" / "box"
    if not (box / "request0001.yaml").is_file():
        pytest.skip(f"the shared MotionBenchMaker data is absent ({box})")
    scene, request = box / "scene0001.yaml", box / "request0001.yaml"
    expected = cli_plan(cli, tmp_path, "--robot", panda, "--scene", scene, "--request",
                        request, "--goal-as-pose", "--max-iterations", 1500)
    result = jitstar.plan(robot=panda, scene=scene, request=request, goal_as_pose=True,
                          max_iterations=1500)
    assert result["problem"]["goal_as_pose"] is True
    assert result["goal_pose_error"] is not None
    assert_same_result(result, expected)
