"""Bad input raises ValueError with the CLI's message (the same checks); a plan's
messages name its options as keywords ('seed') where the CLI says its flags (--seed)."""

import re

import pytest

import jitstar
from conftest import SOURCE_DIR, run_cli

GPIT = SOURCE_DIR / "data" / "tasks" / "gpit"


def cli_error(cli, *args):
    proc = run_cli(cli, *args, check=False)
    assert proc.returncode == 2, proc.stderr
    # OMPL's own warnings may come first; the CLI's message is its last line.
    last = proc.stderr.strip().split("\n")[-1]
    assert last.startswith("error: "), proc.stderr
    return last[len("error: "):]


@pytest.mark.parametrize("kwargs, cli_args", [
    (dict(seed=-1), ["--seed", "-1"]),
    (dict(seed=2**32), ["--seed", str(2**32)]),
    (dict(time=0), ["--time", "0"]),
    (dict(time=1e7), ["--time", "1e7"]),
    (dict(max_iterations=0), ["--max-iterations", "0"]),
    (dict(dim=1), ["--dim", "1"]),
    (dict(type="xx"), ["--type", "xx"]),
    (dict(planner="NoSuchPlanner"), ["--planner", "NoSuchPlanner"]),
    (dict(params={"no_such_param": 1}), ["--param", "no_such_param=1"]),
    (dict(params={"batch_size": "many"}), ["--param", "batch_size=many"]),
    # Values are read strictly, as the CLI reads them (both ran: 4294967291, JIT Edge on).
    (dict(params={"batch_size": -5}), ["--param", "batch_size=-5"]),
    (dict(params={"use_jit_edge": "off"}), ["--param", "use_jit_edge=off"]),
    (dict(problem="/no/such/problem.json"), ["--problem", "/no/such/problem.json"]),
    (dict(robot="panda"), ["--robot", "panda"]),
    (dict(robot="panda", scene="s.yaml"), ["--robot", "panda", "--scene", "s.yaml"]),
    (dict(robot="panda", srdf="x.srdf", scene="s", request="r"),
     ["--robot", "panda", "--srdf", "x.srdf", "--scene", "s", "--request", "r"]),
    (dict(robot="panda", scene="s", request="r", resolution=0.9),
     ["--robot", "panda", "--scene", "s", "--request", "r", "--resolution", "0.9"]),
    (dict(robot="panda", scene="/no/scene.yaml", request="/no/request.yaml"),
     ["--robot", "panda", "--scene", "/no/scene.yaml", "--request", "/no/request.yaml"]),
    (dict(robot="panda", scene=GPIT / "scene.yaml", request=GPIT / "request.yaml",
          goal_as_pose=True),
     ["--robot", "panda", "--scene", GPIT / "scene.yaml", "--request", GPIT / "request.yaml",
      "--goal-as-pose"]),
])
def test_plan_errors_are_the_clis(cli, kwargs, cli_args):
    message = cli_error(cli, "plan", *cli_args)
    with pytest.raises(ValueError) as error:
        jitstar.plan(**kwargs)
    assert str(error.value) == as_keywords(message)
    assert "--" not in str(error.value) or "--goal-as-pose" in str(error.value), error.value


# The options a plan's errors name, as the CLI and as the module spell them.
KEYWORDS = {"--seed": "'seed'", "--time": "'time'", "--max-iterations": "'max_iterations'",
            "--dim": "'dim'", "--robot": "'robot'", "--scene": "'scene'",
            "--request": "'request'", "--srdf": "'srdf'", "--resolution": "'resolution'"}


def as_keywords(message):
    """A plan's error as the module says it: the options by keyword, not by flag."""
    return re.sub(r"--[a-z-]+(?=[ :]|$)", lambda m: KEYWORDS.get(m.group(0), m.group(0)),
                  message)


def test_plan_errors_name_keywords_not_flags():
    for kwargs, expected in [
            (dict(robot="panda"), "'robot' needs 'scene'"),
            (dict(dim=1), "'dim' must be at least 2 (got 1)"),
            (dict(converge_window=0.5, type="np", dim=2),
             "'converge_fraction' and 'converge_window' go with 'stop' converged")]:
        with pytest.raises(ValueError) as error:
            jitstar.plan(**kwargs)
        assert str(error.value) == expected


def test_problem_errors_are_the_clis(cli):
    for kwargs, args in [(dict(type="np", dim=1), ["--dim", "1", "--type", "np"]),
                         (dict(type="zz", dim=3), ["--dim", "3", "--type", "zz"]),
                         (dict(type="rr", dim=3, seed=-2), ["--dim", "3", "--type", "rr",
                                                             "--seed", "-2"])]:
        message = cli_error(cli, "problem", *args)
        with pytest.raises(ValueError) as error:
            jitstar.problem(**kwargs)
        assert str(error.value) == as_keywords(message)


def test_bench_errors_are_the_clis(cli, tmp_path):
    out = str(tmp_path / "b")
    for kwargs, args in [
        (dict(out=out), ["--out", out]),
        (dict(problems="np4", planners="JITstar", out=out), ["--problems", "np4",
                                                              "--planners", "JITstar",
                                                              "--out", out]),
        (dict(problems="np4", planners="JITstar", runs=0, out=out),
         ["--problems", "np4", "--planners", "JITstar", "--runs", "0", "--out", out]),
        (dict(problems="np4,,rr8", planners="JITstar", runs=1, out=out),
         ["--problems", "np4,,rr8", "--planners", "JITstar", "--runs", "1", "--out", out]),
        (dict(problems=["np4"], planners="JITstar", runs=1, time=-1.0, out=out),
         ["--problems", "np4", "--planners", "JITstar", "--runs", "1", "--time", "-1",
          "--out", out]),
        (dict(problems="np4", planners="JITstar", runs=1, seed=0, out=out),
         ["--problems", "np4", "--planners", "JITstar", "--runs", "1", "--seed", "0",
          "--out", out]),
        (dict(problems="np4", planners="JITstar", runs=1, jobs=0, out=out),
         ["--problems", "np4", "--planners", "JITstar", "--runs", "1", "--jobs", "0",
          "--out", out]),
        (dict(problems="np4", planners="JITstar", runs=1, shard="3/2", out=out),
         ["--problems", "np4", "--planners", "JITstar", "--runs", "1", "--shard", "3/2",
          "--out", out]),
        (dict(problems="np4", planners="NoSuchPlanner", runs=1, out=out),
         ["--problems", "np4", "--planners", "NoSuchPlanner", "--runs", "1", "--out", out]),
        # One problem under two spellings: the message names both.
        (dict(problems=["np4", "np4@1"], planners="JITstar", runs=1, out=out),
         ["--problems", "np4,np4@1", "--planners", "JITstar", "--runs", "1", "--out", out]),
        (dict(config={"problems": ["np4"], "planners": ["JITstar"], "runs": 1, "colour": 1},
              out=out), None),
    ]:
        if args is None:
            config = tmp_path / "config.json"
            config.write_text('{"problems": ["np4"], "planners": ["JITstar"], "runs": 1, '
                              '"colour": 1}')
            args = ["--config", str(config), "--out", out]
        message = cli_error(cli, "bench", *args)
        with pytest.raises(ValueError) as error:
            jitstar.bench(**kwargs)
        if "config" in kwargs:
            # A config file's messages name the file.
            assert message == f"config file '{config}': {error.value}"
        else:
            assert str(error.value) == message, kwargs


@pytest.mark.parametrize("function, kwargs", [
    (jitstar.plan, dict(seeed=1)),
    (jitstar.plan, dict(out="x.json")),
    (jitstar.plan, dict(view="x.html")),
    (jitstar.problem, dict(type="np", dim=2, out="p.json")),
    (jitstar.bench, dict(problems="np4", planners="JITstar", runs=1, out="b", verbose=True)),
])
def test_unknown_keywords_are_refused(function, kwargs):
    with pytest.raises(ValueError, match="unknown keyword argument"):
        function(**kwargs)


@pytest.mark.parametrize("kwargs, expected", [
    (dict(dim="4"), "'dim' must be an int (got str)"),
    (dict(dim=4.0), "'dim' must be an int (got float)"),
    (dict(seed=True), "'seed' must be an int (got bool)"),
    (dict(seed="1"), "'seed' must be an int (got str)"),
    (dict(time="1"), "'time' must be a number (got str)"),
    (dict(max_iterations=1.5), "'max_iterations' must be an int (got float)"),
    (dict(planner=1), "'planner' must be a str (got int)"),
    (dict(problem=3), "'problem' must be a str or an os.PathLike (got int)"),
    (dict(params=["batch_size=3"]), "'params' must be a dict (got list)"),
    (dict(params={"batch_size": [3]}), "params['batch_size'] must be a str, int, float or bool"),
    (dict(robot="panda", motion_performance="no"), "'motion_performance' must be a bool"),
    (dict(problem="p.json", type="np"), "'problem' excludes 'type'"),
    (dict(robot="panda", dim=3), "'robot' excludes 'dim'"),
    (dict(scene="s.yaml"), "'scene' needs 'robot'"),
])
def test_wrong_types_are_refused(kwargs, expected):
    with pytest.raises(ValueError) as error:
        jitstar.plan(**kwargs)
    assert expected in str(error.value)


@pytest.mark.parametrize("names, expected", [
    (["np4", " "], "'problems' has an empty name"),
    (["np4,rr8"], "'problems' has a name with a comma"),
    ([], "'problems' is an empty list"),
    (["np4", 4], "'problems' must be a str or a list of str (got an item of type int)"),
])
def test_bad_name_lists(tmp_path, names, expected):
    with pytest.raises(ValueError) as error:
        jitstar.bench(problems=names, planners="JITstar", runs=1, out=str(tmp_path / "b"))
    assert expected in str(error.value)


def test_bad_problem_dict():
    with pytest.raises(ValueError):
        jitstar.plan(problem={"type": "np"})
    problem = jitstar.problem(type="np", dim=2)
    problem["start"] = [0.0]
    with pytest.raises(ValueError):
        jitstar.plan(problem=problem)
