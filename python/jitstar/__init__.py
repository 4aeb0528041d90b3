"""JIT* motion planning from Python: the ``jitstar`` CLI's plans, problems and benchmark
campaigns as functions with the CLI's options as keyword arguments.

- ``plan(**options)``: one plan, as ``jitstar plan``; returns the dict that
  ``jitstar plan --out FILE`` writes, with ``path`` as a NumPy array (waypoints x dof), or
  None when there is no path.
- ``problem(type=..., dim=..., seed=1)``: a generated problem, as ``jitstar problem``.
- ``bench(**options)``: a campaign, as ``jitstar bench`` (``out`` is required); returns
  the rows of its ``kpi.csv`` as dicts.
- ``planners()``: the planners' names.
- ``Robot``, ``Scene``, ``PoseGoal``: a robot loaded once and a world built in code;
  ``plan(robot=Robot, scene=Scene, start=q0, goal=q1 or PoseGoal)`` plans on them,
  ``scene.valid(robot, Q)`` and ``scene.motion_valid(robot, qa, qb)`` check
  configurations and motions as the planner does, ``robot.fk(q)``, ``robot.spheres(q)``
  and ``robot.sigma_min(q)`` give kinematics.
- ``trajectory(robot, path, ...)``: a path timed for execution, as ``jitstar plan
  --trajectory`` times it: ``time``, ``positions``, ``velocities``, ``accelerations``
  as NumPy arrays.

Bad input (an unknown keyword, a wrong type, a value the CLI refuses) raises ValueError
with the CLI's message (plan() and problem() name the option by keyword, 'seed', where the
CLI says --seed). The GIL is released while planning and benchmarking; Ctrl-C stops
a campaign (raising KeyboardInterrupt; the finished runs are stored and reported).
"""

import csv as _csv
import os as _os

from . import _jitstar

__version__ = _jitstar.__version__
version = _jitstar.version

Robot = _jitstar.Robot
Scene = _jitstar.Scene

__all__ = ["plan", "problem", "bench", "planners", "Robot", "Scene", "PoseGoal", "trajectory", "__version__",
           "version"]


class PoseGoal:
    """A pose goal for one arm: its tip ``link`` at ``position`` (m, world frame) with
    ``orientation`` (quaternion x, y, z, w), within ``position_tolerance`` (m, the radius
    of a sphere) and ``orientation_tolerance`` (rad, a number or one per axis), the axis
    errors read as ``parameterization`` ("xyz_euler_angles", MoveIt's default, or
    "rotation_vector"). Give a list of them for several arms; a dict with these keys does
    as well."""

    def __init__(self, link, position, orientation=(0.0, 0.0, 0.0, 1.0),
                 position_tolerance=1e-3, orientation_tolerance=1e-3,
                 parameterization="xyz_euler_angles"):
        self.link = link
        self.position = position
        self.orientation = orientation
        self.position_tolerance = position_tolerance
        self.orientation_tolerance = orientation_tolerance
        self.parameterization = parameterization

    def as_dict(self):
        return {"link": self.link, "position": self.position, "orientation": self.orientation,
                "position_tolerance": self.position_tolerance,
                "orientation_tolerance": self.orientation_tolerance,
                "parameterization": self.parameterization}

    def __repr__(self):
        return "jitstar.PoseGoal(%r)" % (self.as_dict(),)


def _goal_value(goal):
    if isinstance(goal, PoseGoal):
        return goal.as_dict()
    if isinstance(goal, (list, tuple)) and goal and isinstance(goal[0], (PoseGoal, dict)):
        return [g.as_dict() if isinstance(g, PoseGoal) else g for g in goal]
    return goal


_FILE_ONLY = ("request", "srdf", "allow_unspherized", "problem", "type", "dim")


_KPI_INTEGERS = {"runs"}
_KPI_TEXT = {"problem", "planner"}


def plan(**options):
    """Plans once with the options of ``jitstar plan`` as keyword arguments.

    Abstract problems: ``type`` ("np", "rr", "rr-pdt"), ``dim``, ``seed``, or ``problem``
    (a problem JSON file, or a dict in that format). Robots: ``robot`` (a URDF file or a
    preset: "panda", "baxter", "two-pandas"), ``srdf``, ``scene``, ``request``,
    ``resolution``, ``motion_check`` ("certified", the default: every motion proven
    free; or "resolution": states checked ``resolution`` apart), ``motion_performance``
    (bool), ``allow_unspherized`` (bool), ``goal_as_pose`` (bool), ``mesh_check`` (bool:
    the path checked against the robot's meshes, the result's ``mesh_check``),
    ``mesh_step``, ``mesh_urdf``. Both:
    ``planner``, ``time``, ``max_iterations``, ``params`` (a dict of planner parameters).

    In memory: ``robot`` a ``Robot`` (or a preset name), ``scene`` a ``Scene`` (or None:
    an empty world), ``start`` a joint vector and ``goal`` a joint vector, a ``PoseGoal``
    (or a list of them, one per arm; dicts do too); the other options as above, and
    ``attempts`` (seeded attempts sharing the budget). Returns the same dict, with
    ``problem.scene`` and ``problem.request`` None.
    """
    in_memory = ("start" in options or "goal" in options
                 or isinstance(options.get("robot"), Robot)
                 or isinstance(options.get("scene"), Scene))
    if not in_memory:
        return _jitstar.plan(**options)
    for name in _FILE_ONLY:
        if name in options:
            raise ValueError("plan(): '%s' goes with a robot file and a request file, not with "
                             "start and goal" % name)
    options = dict(options)
    robot = options.pop("robot", None)
    if robot is None:
        raise ValueError("plan(): 'robot' is required with 'start' and 'goal'")
    if isinstance(robot, str):
        robot = Robot(robot)
    elif not isinstance(robot, Robot):
        raise ValueError("plan(): 'robot' must be a jitstar.Robot or a preset name (got %s)"
                         % type(robot).__name__)
    scene = options.pop("scene", None)
    if isinstance(scene, (str, _os.PathLike)):
        scene = Scene.load(_os.fspath(scene))
    start = options.pop("start", None)
    goal = _goal_value(options.pop("goal", None))
    return _jitstar.plan_in_memory(robot, scene, start, goal, **options)


def problem(**options):
    """A generated problem as a dict (``jitstar problem``): ``type``, ``dim``, ``seed``."""
    return _jitstar.problem(**options)


def trajectory(robot, path, velocity_scaling=None, acceleration_scaling=None,
               joint_limits=None, blending="blend", max_deviation=0.01, sample_period=0.01,
               srdf=""):
    """Times ``path`` (an (N, dof) array of waypoints in the robot's joint order) for
    execution, as ``jitstar plan --trajectory`` does.

    ``robot``: a preset name ("panda", "baxter", "two-pandas") or a URDF file (``srdf``
    optional), or a robot object with ``joint_names``, ``velocity_limits`` (and
    optionally ``has_joint(name)``). Limits: the URDF's velocities, accelerations
    from ``joint_limits`` (a MoveIt joint_limits.yaml) or 1 rad/s^2, times
    ``velocity_scaling`` and ``acceleration_scaling`` (in (0, 1]; None: the file's
    default_*_scaling_factor, else 1). ``blending``: "blend" (corners blended within
    ``max_deviation`` rad of the path, the default) or "stop" (exactly along the path,
    at rest at each waypoint). Samples every ``sample_period`` seconds, and one at the
    end, at rest at the path's last waypoint.

    Returns a dict: ``time`` (samples), ``positions``, ``velocities``,
    ``accelerations`` (samples x dof), ``joint_names``, ``max_velocity`` and
    ``max_acceleration`` (the limits used) and ``lower_bound`` (seconds no trajectory
    within the deviation can beat). Bad input raises ValueError.
    """
    return _jitstar.trajectory(robot, path, velocity_scaling=velocity_scaling,
                               acceleration_scaling=acceleration_scaling,
                               joint_limits=None if joint_limits is None else _os.fspath(joint_limits),
                               blending=blending, max_deviation=max_deviation,
                               sample_period=sample_period, srdf=_os.fspath(srdf))


def planners():
    """The names of the planners that ``plan`` and ``bench`` accept."""
    return _jitstar.planners()


def _kpi_value(column, text):
    if column in _KPI_TEXT:
        return text
    if column in _KPI_INTEGERS:
        return int(text)
    return float(text)


def bench(**options):
    """Runs a campaign with the options of ``jitstar bench`` as keyword arguments and
    returns its KPI rows (``kpi.csv`` of ``out``) as a list of dicts.

    ``config`` (a config file or a dict in that format), ``preset``, ``problems`` and
    ``planners`` (a comma list or a list of str), ``runs``, ``time``, ``max_iterations``,
    ``log_frequency``, ``seed``, ``warmup``, ``goal_as_pose`` (bool), ``motion_check``
    ("certified" or "resolution", robot problems), ``out`` (the output
    folder, required), ``jobs``, ``shard`` ("K/N"), ``resume`` (bool), ``figures`` (bool,
    default True).
    """
    out = _jitstar.bench(**options)
    with open(_os.path.join(out, "kpi.csv"), newline="") as f:
        return [{column: _kpi_value(column, value) for column, value in row.items()}
                for row in _csv.DictReader(f)]
