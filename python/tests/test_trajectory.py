"""jitstar.trajectory: a planned path timed within the limits, at rest at both ends, and
the same trajectory as `jitstar plan --trajectory` writes."""

import re

import numpy as np
import pytest

import jitstar
from conftest import SHARED_DATA, run_cli


def check_limits(t, path):
    assert t["positions"].shape == (len(t["time"]), path.shape[1])
    assert t["velocities"].shape == t["positions"].shape
    assert t["accelerations"].shape == t["positions"].shape
    assert t["time"][0] == 0.0
    assert np.all(np.diff(t["time"]) > 0)
    assert np.all(np.abs(t["velocities"]) <= t["max_velocity"] * (1 + 1e-6))
    assert np.all(np.abs(t["accelerations"]) <= t["max_acceleration"] * (1 + 1e-6))
    assert np.array_equal(t["positions"][0], path[0])
    assert np.array_equal(t["positions"][-1], path[-1])
    assert not t["velocities"][0].any() and not t["velocities"][-1].any()
    assert t["time"][-1] >= t["lower_bound"]


def test_trajectory_of_a_panda_path(panda, tmp_path):
    box = SHARED_DATA / "mbm" / "panda" / "box"
    out = jitstar.plan(robot=panda, scene=box / "scene0001.yaml",
                       request=box / "request0001.yaml", max_iterations=3000)
    assert out["path"] is not None
    path = out["path"]
    t = jitstar.trajectory(panda, path)
    check_limits(t, path)
    assert len(t["joint_names"]) == 7
    assert t["time"][-1] <= 1.5 * t["lower_bound"]
    # Slower limits take longer; exactly along the path takes longer too.
    slow = jitstar.trajectory(panda, path, velocity_scaling=0.5, acceleration_scaling=0.25)
    check_limits(slow, path)
    assert slow["time"][-1] > 1.5 * t["time"][-1]
    stop = jitstar.trajectory(panda, path, blending="stop")
    check_limits(stop, path)
    assert stop["time"][-1] > t["time"][-1]
    # A limits file.
    limits = tmp_path / "joint_limits.yaml"
    limits.write_text("joint_limits:\n"
                      "  panda_joint1: {has_velocity_limits: true, max_velocity: 0.5,\n"
                      "                 has_acceleration_limits: true, max_acceleration: 2}\n"
                      "  panda_finger_joint1: {has_velocity_limits: true, max_velocity: 0.1}\n")
    f = jitstar.trajectory(panda, path, joint_limits=limits)
    check_limits(f, path)
    assert f["max_velocity"][0] == 0.5 and f["max_acceleration"][0] == 2.0
    assert f["max_acceleration"][1] == 1.0  # the default


def test_trajectory_matches_the_cli(panda, cli, tmp_path):
    yaml = pytest.importorskip("yaml")
    box = SHARED_DATA / "mbm" / "panda" / "box"
    args = ["plan", "--robot", panda, "--scene", box / "scene0001.yaml", "--request",
            box / "request0001.yaml", "--max-iterations", "3000"]
    out = jitstar.plan(robot=panda, scene=box / "scene0001.yaml",
                       request=box / "request0001.yaml", max_iterations=3000)
    file = tmp_path / "trajectory.yaml"
    proc = run_cli(cli, *args, "--trajectory", file)
    line = next(l for l in proc.stdout.splitlines() if l.startswith("trajectory:"))
    # The CLI checks the samples against the scene and blends less where they collide.
    match = re.search(r"corners blended within ([0-9.e+-]+) rad", line)
    options = {"max_deviation": float(match.group(1))} if match else {"blending": "stop"}
    points = yaml.safe_load(file.read_text())["joint_trajectory"]["points"]
    t = jitstar.trajectory(panda, out["path"], **options)
    assert len(points) == len(t["time"])
    assert np.allclose([p["positions"] for p in points], t["positions"], atol=1e-12)


def test_one_waypoint_is_a_single_sample(panda):
    t = jitstar.trajectory(panda, np.zeros((1, 7)))
    assert t["time"].tolist() == [0.0]
    assert t["positions"].shape == (1, 7)


@pytest.mark.parametrize("kwargs, message", [
    ({"path": np.zeros(7)}, "(N, dof) array"),
    ({"path": np.zeros((2, 6))}, "6 columns"),
    ({"path": np.array([[0.0] * 7, [np.nan] * 7])}, "not finite"),
    ({"velocity_scaling": 0.0}, "velocity scaling"),
    ({"acceleration_scaling": 2.0}, "acceleration scaling"),
    ({"blending": "smooth"}, "blending"),
    ({"sample_period": -1.0}, "sample period"),
    ({"joint_limits": "/nonexistent/joint_limits.yaml"}, "/nonexistent/joint_limits.yaml"),
    ({"robot": 3}, "robot must be"),
])
def test_bad_input_raises_value_error(panda, kwargs, message):
    args = {"robot": panda, "path": np.zeros((2, 7))}
    args.update(kwargs)
    with pytest.raises(ValueError, match=message.replace("(", r"\(").replace(")", r"\)")):
        jitstar.trajectory(**args)


def test_unknown_joint_in_the_limits_file(panda, tmp_path):
    limits = tmp_path / "joint_limits.yaml"
    limits.write_text("joint_limits:\n  elbow: {has_velocity_limits: true, max_velocity: 1}\n")
    with pytest.raises(ValueError, match="no joint 'elbow'"):
        jitstar.trajectory(panda, np.zeros((2, 7)), joint_limits=limits)


def test_a_robot_object_gives_its_joints():
    class Arm:
        joint_names = ["a", "b"]
        velocity_limits = [1.0, 2.0]

    t = jitstar.trajectory(Arm(), np.array([[0.0, 0.0], [1.0, 1.0]]))
    assert t["joint_names"] == ["a", "b"]
    assert t["max_velocity"].tolist() == [1.0, 2.0]
