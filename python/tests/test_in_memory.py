"""Plans, validity and kinematics on objects in memory (jitstar.Robot, jitstar.Scene):
the same plan as the scene and request read from files, batch validity equal to
one-by-one validity, the planner's motion check, pose goals within tolerance, the
checker reused until the scene changes, checks running while another thread plans, and
bad input refused naming the argument."""

import threading
import time

import numpy as np
import pytest

import jitstar

from conftest import SHARED_DATA

SCENE = SHARED_DATA / "mbm/panda/box/scene0001.yaml"
REQUEST = SHARED_DATA / "mbm/panda/box/request0001.yaml"
START = [0, -0.785, 0, -2.356, 0, 1.571, 0.785]
GOAL = [0.4534448383669427, 1.7628, 0.1941262264518609, -0.8667848896139277,
        -0.3798524112731043, 2.606927984171601, -0.1898611792470702]
R = 0.9972531602635496
Q = 0.07406844364750123


def box_scene():
    """scene0001.yaml built in code from the file's numbers."""
    s = jitstar.Scene()
    s.add_cylinder("Can1", height=0.14, radius=0.03,
                   position=[0.5408380884576693, 0.3580155146897772, -0.3762264457751537],
                   orientation=[0, 0, 0.07406844364750122, R])
    s.add_box("base", size=[0.7, 0.7, 0.04],
              position=[0.5699634262116842, 0.1630262043531711, -0.4862264457751538],
              orientation=[0, 0, Q, R])
    s.add_box("side_back", size=[0.04, 0.7, 0.7],
              position=[0.9161231321706298, 0.2147316970054624, -0.1262264457751537],
              orientation=[0, 0, Q, R])
    s.add_box("side_cap", size=[0.7, 0.7, 0.04],
              position=[0.6688661993428116, 0.1777992022538258, 0.4237735542248464],
              orientation=[-0.0283616206065852, 0.3818591884381666, 0.06842333535374601,
                           0.9212477548743235])
    s.add_box("side_front", size=[0.04, 0.7, 0.6],
              position=[0.2238037202527383, 0.1113207117008799, -0.2262264457751538],
              orientation=[0, 0, Q, R])
    s.add_box("side_left", size=[0.7, 0.04, 0.7],
              position=[0.6216689188639755, -0.1831335016057747, -0.1262264457751537],
              orientation=[0, 0, Q, R])
    s.add_box("side_right", size=[0.7, 0.04, 0.7],
              position=[0.5182579335593929, 0.509185910312117, -0.1262264457751537],
              orientation=[0, 0, Q, R])
    return s


needs_data = pytest.mark.skipif(not SCENE.is_file(), reason="shared MotionBenchMaker data absent")


@pytest.fixture(scope="module")
def panda():
    return jitstar.Robot("panda")


@needs_data
def test_in_memory_scene_gives_the_file_plan():
    files = jitstar.plan(robot="panda", scene=str(SCENE), request=str(REQUEST),
                         max_iterations=300, seed=1)
    # The request's group; its finger values change nothing (fixed joints in this URDF).
    robot = jitstar.Robot("panda", group="panda_arm")
    memory = jitstar.plan(robot=robot, scene=box_scene(), start=START, goal=GOAL,
                          max_iterations=300, seed=1, attempts=2)
    assert files["solved"] and memory["solved"]
    assert np.array_equal(files["path"], memory["path"])
    assert files["final_cost"] == memory["final_cost"]
    assert list(files) == list(memory)
    assert memory["problem"]["scene"] is None and memory["problem"]["robot"] == "panda"


@needs_data
def test_loaded_scene_equals_scene_built_in_code(panda):
    loaded = jitstar.Scene.load(str(SCENE))
    built = box_scene()
    assert loaded.names() == built.names()
    rng = np.random.default_rng(3)
    Q = rng.uniform(panda.lower_limits, panda.upper_limits, (500, 7))
    assert np.array_equal(loaded.valid(panda, Q), built.valid(panda, Q))


@needs_data
def test_batch_validity_equals_one_by_one(panda):
    scene = box_scene()
    rng = np.random.default_rng(1)
    pad = 0.05 * (panda.upper_limits - panda.lower_limits)
    Q = rng.uniform(panda.lower_limits - pad, panda.upper_limits + pad, (2000, 7))
    batch = scene.valid(panda, Q)
    assert batch.shape == (2000,) and batch.dtype == bool
    single = np.array([scene.valid(panda, q) for q in Q])
    assert np.array_equal(batch, single)
    assert 200 < batch.sum() < 1800  # colliding and free ones, and some outside the limits
    assert isinstance(scene.valid(panda, Q[0]), bool)


@needs_data
def test_motion_valid_is_the_planners_check(panda):
    scene = box_scene()
    r = jitstar.plan(robot=panda, scene=scene, start=START, goal=GOAL, max_iterations=300)
    path = r["path"]
    # Every segment of the planner's path passes the planner's check.
    assert all(scene.motion_valid(panda, a, b) for a, b in zip(path[:-1], path[1:]))
    # A motion into a colliding configuration (within the limits) is refused.
    rng = np.random.default_rng(5)
    Q = rng.uniform(panda.lower_limits, panda.upper_limits, (200, 7))
    colliding = Q[~scene.valid(panda, Q)][0]
    assert scene.motion_valid(panda, path[0], colliding) is False
    assert scene.motion_valid(panda, path[0], colliding, motion_check="resolution") is False
    assert scene.motion_valid(panda, path[0], path[1], motion_check="resolution",
                              resolution=0.01)


@needs_data
def test_pose_goal_ends_within_tolerance(panda):
    hand = panda.fk(GOAL)["panda_hand"]
    x, y, z, w = _quaternion(hand[:3, :3])
    goal = jitstar.PoseGoal(link="panda_hand", position=hand[:3, 3], orientation=[x, y, z, w],
                            position_tolerance=1e-3, orientation_tolerance=1e-2)
    r = jitstar.plan(robot=panda, scene=box_scene(), start=START, goal=goal, max_iterations=300)
    assert r["solved"]
    end = panda.fk(r["path"][-1])["panda_hand"]
    assert np.linalg.norm(end[:3, 3] - hand[:3, 3]) <= 1e-3
    assert r["goal_pose_error"][0]["position"] <= 1e-3
    # A dict does as well.
    r = jitstar.plan(robot=panda, scene=box_scene(), start=START, goal=goal.as_dict(),
                     max_iterations=100)
    assert r["problem"]["goal_pose"][0]["link"] == "panda_hand"


def _quaternion(m):
    w = np.sqrt(max(0.0, 1 + m[0, 0] + m[1, 1] + m[2, 2])) / 2
    x = np.copysign(np.sqrt(max(0.0, 1 + m[0, 0] - m[1, 1] - m[2, 2])) / 2, m[2, 1] - m[1, 2])
    y = np.copysign(np.sqrt(max(0.0, 1 - m[0, 0] + m[1, 1] - m[2, 2])) / 2, m[0, 2] - m[2, 0])
    z = np.copysign(np.sqrt(max(0.0, 1 - m[0, 0] - m[1, 1] + m[2, 2])) / 2, m[1, 0] - m[0, 1])
    return x, y, z, w


@needs_data
def test_checker_is_reused_until_the_scene_changes():
    robot = jitstar.Robot("panda")
    scene = box_scene()
    for _ in range(3):
        jitstar.plan(robot=robot, scene=scene, start=START, goal=GOAL, max_iterations=20)
        scene.valid(robot, START)
    assert robot.checkers_built == 1
    version = scene.version
    scene.move("Can1", position=[2, 2, 2])
    assert scene.version != version
    scene.valid(robot, START)
    assert robot.checkers_built == 2


def test_fk_spheres_and_sigma_min(panda):
    poses = panda.fk(START)
    assert set(poses) == set(panda.links)
    assert poses["panda_link0"].shape == (4, 4)
    assert np.allclose(poses["panda_link0"], np.eye(4))
    s = panda.spheres(START)
    assert s.shape == (len(panda.sphere_links), 4) and (s[:, 3] > 0).all()
    sigma = panda.sigma_min(START)
    assert sigma.shape == (1,) and sigma[0] > 0


@needs_data
def test_checks_run_while_another_thread_plans(panda):
    scene = box_scene()
    done = threading.Event()
    checks = [0]
    elapsed = []

    def plan():
        t0 = time.monotonic()
        r = jitstar.plan(robot=panda, scene=scene, start=START, goal=GOAL, time=1.0, seed=2)
        elapsed.append(time.monotonic() - t0)
        assert r["time_limit"] == 1.0
        done.set()

    scene.valid(panda, START)  # the checker, built
    t = threading.Thread(target=plan)
    t.start()
    while not done.is_set():
        scene.valid(panda, START)
        checks[0] += 1
    t.join()
    assert elapsed and elapsed[0] >= 0.9
    # Checks that waited for the plan would run a handful of times at most, after it.
    assert checks[0] > 100, checks[0]


@pytest.mark.parametrize("call, words", [
    (lambda r, s: jitstar.plan(robot=r, scene=s, start=[0] * 6, goal=GOAL), "start has 6 values"),
    (lambda r, s: jitstar.plan(robot=r, scene=s, start=START, goal=[0] * 8), "goal"),
    (lambda r, s: jitstar.plan(robot=r, scene=s, start=[np.nan] * 7, goal=GOAL), "start"),
    (lambda r, s: jitstar.plan(robot=r, scene=s, start=START, goal=[np.inf] * 7), "goal"),
    (lambda r, s: jitstar.plan(robot=r, scene=s, start=START,
                               goal=jitstar.PoseGoal("panda_link3", [0.3, 0, 0.5])),
     "panda_link3"),
    (lambda r, s: jitstar.plan(robot=r, scene=s, start=START,
                               goal=jitstar.PoseGoal("panda_hand", [0.3, 0, 0.5],
                                                     [0, 0, 0, 1.1])), "unit quaternion"),
    (lambda r, s: jitstar.plan(robot=r, scene=s, start=START, goal=GOAL, request="x.yaml"),
     "request"),
    (lambda r, s: jitstar.plan(robot=r, scene=s, start=START, goal=GOAL, colour=1), "colour"),
    (lambda r, s: s.valid(r, np.zeros((5, 6))), "Q must be an (N, 7)"),
    (lambda r, s: s.valid(r, np.zeros((2, 2, 7))), "Q must be an (N, 7)"),
    (lambda r, s: s.valid(r, np.full((3, 7), np.nan)), "Q[0, 0] is not finite"),
    (lambda r, s: s.valid(r, [0] * 6), "Q has 6 values"),
    (lambda r, s: s.motion_valid(r, START, [0] * 5), "qb has 5 values"),
    (lambda r, s: s.motion_valid(r, START, START, motion_check="sometimes"), "'motion_check'"),
    (lambda r, s: r.fk([0] * 3), "q has 3 values"),
    (lambda r, s: s.move("table", position=[0, 0, 0]), "no object 'table'"),
    (lambda r, s: s.remove("table"), "no object 'table'"),
    (lambda r, s: s.add_box("shelf", size=[1, 1, 1]), "object of that name already"),
    (lambda r, s: s.add_box("b", size=[1, -1, 1]), "size[1] must be a positive"),
    (lambda r, s: s.add_box("b", size=[1, 1]), "size must have 3 values"),
    (lambda r, s: s.add_cylinder("c", height=0.2, radius=-0.1), "radius"),
    (lambda r, s: s.add_sphere("c", radius=0.1, position=[0, np.nan, 0]), "position"),
    (lambda r, s: s.add_box("b", size=[1, 1, 1], orientation=[0, 0, 0, 2]), "unit quaternion"),
    (lambda r, s: s.add_points("p", np.zeros((4, 2)), radius=0.01), "(N, 3)"),
    (lambda r, s: s.add_points("p", np.zeros((4, 3)), radius=0), "radius"),
    (lambda r, s: s.move("shelf", orientation=[0, 0, 0.5, 0.5]), "unit quaternion"),
    (lambda r, s: jitstar.Robot("pandas"), "unknown preset 'pandas'"),
    (lambda r, s: jitstar.Robot("panda", fixed_joints={"panda_joint1": 0.1}), "planned joint"),
    (lambda r, s: jitstar.Robot("panda", fixed_joints={"panda_finger_joint1": 0.02}),
     "is a fixed joint"),
    (lambda r, s: jitstar.Robot("panda", fixed_joints={"no_joint": 0.02}), "no joint 'no_joint'"),
    (lambda r, s: jitstar.Robot("panda", group="no_such_group"), "no_such_group"),
])
def test_bad_input_is_a_value_error_naming_it(panda, call, words):
    scene = jitstar.Scene()
    scene.add_box("shelf", size=[0.4, 0.8, 0.02], position=[0.6, 0, 0.4])
    version = scene.version
    with pytest.raises(ValueError) as e:
        call(panda, scene)
    assert words in str(e.value)
    assert scene.version == version and scene.names() == ["shelf"]


def test_urdf_string_loads_the_same_robot(panda):
    urdf = (SHARED_DATA / "robots/panda/panda_spherized.urdf").read_text()
    srdf = (SHARED_DATA / "robots/panda/panda.srdf").read_text()
    robot = jitstar.Robot(urdf_string=urdf, srdf_string=srdf)
    assert robot.joint_names == panda.joint_names
    assert np.array_equal(robot.spheres(START), panda.spheres(START))


def test_file_based_plan_still_takes_a_preset_name_without_start():
    with pytest.raises(ValueError, match="'robot' needs 'scene'"):
        jitstar.plan(robot="panda")
