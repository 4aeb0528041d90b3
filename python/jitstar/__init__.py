"""JIT* motion planning from Python: the ``jitstar`` CLI's plans, problems and benchmark
campaigns as functions with the CLI's options as keyword arguments.

- ``plan(**options)``: one plan, as ``jitstar plan``; returns the dict that
  ``jitstar plan --out FILE`` writes, with ``path`` as a NumPy array (waypoints x dof), or
  None when there is no path.
- ``problem(type=..., dim=..., seed=1)``: a generated problem, as ``jitstar problem``.
- ``bench(**options)``: a campaign, as ``jitstar bench`` (``out`` is required); returns
  the rows of its ``kpi.csv`` as dicts.
- ``planners()``: the planners' names.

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

__all__ = ["plan", "problem", "bench", "planners", "__version__", "version"]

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
    """
    return _jitstar.plan(**options)


def problem(**options):
    """A generated problem as a dict (``jitstar problem``): ``type``, ``dim``, ``seed``."""
    return _jitstar.problem(**options)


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
