"""Shared fixtures: the CLI to compare with and the repository's data.

The module is imported from PYTHONPATH (build/python from the build tree); JITSTAR_CLI
names the CLI (default build/bin/jitstar beside it), JITSTAR_SOURCE_DIR the repository.
"""

import json
import os
import pathlib
import subprocess

import pytest

import jitstar

SOURCE_DIR = pathlib.Path(os.environ.get("JITSTAR_SOURCE_DIR",
                                         pathlib.Path(__file__).resolve().parents[2]))


# The shared robots and MotionBenchMaker problems, as the module finds them:
# JITSTAR_DATA_DIR, else the build's (JITSTAR_SHARED_DATA_DIR: ../shared/data by default).
SHARED_DATA = pathlib.Path(os.environ.get("JITSTAR_DATA_DIR") or
                           os.environ.get("JITSTAR_SHARED_DATA_DIR") or
                           SOURCE_DIR.parent / "shared" / "data")


def _default_cli():
    # build/python/jitstar/__init__.py -> build/bin/jitstar
    return pathlib.Path(jitstar.__file__).resolve().parents[2] / "bin" / "jitstar"


CLI = pathlib.Path(os.environ.get("JITSTAR_CLI", _default_cli()))


@pytest.fixture(scope="session")
def cli():
    if not CLI.is_file():
        pytest.fail(f"the CLI {CLI} is missing (build jitstar_cli or set JITSTAR_CLI)")
    return CLI


@pytest.fixture(scope="session")
def tasks():
    return SOURCE_DIR / "data" / "tasks"


@pytest.fixture(scope="session")
def panda(tasks):
    """The panda preset, whose robot files are the shared data (../shared/data)."""
    try:
        jitstar.plan(robot="panda", scene=tasks / "gpit" / "scene.yaml",
                     request=tasks / "gpit" / "request.yaml", max_iterations=1)
    except ValueError as error:
        if "set JITSTAR_DATA_DIR" in str(error):
            pytest.skip(f"the preset robot's shared data is absent: {error}")
        raise
    return "panda"


def run_cli(cli, *args, check=True):
    """Runs the CLI; returns the completed process."""
    proc = subprocess.run([str(cli), *map(str, args)], capture_output=True, text=True)
    if check and proc.returncode != 0:
        raise AssertionError(f"jitstar {' '.join(map(str, args))} failed "
                             f"({proc.returncode}): {proc.stderr}")
    return proc


def cli_plan(cli, tmp_path, *args):
    """`jitstar plan ARGS --out FILE`, the file read back."""
    out = tmp_path / "plan.json"
    run_cli(cli, "plan", *args, "--out", out)
    return json.loads(out.read_text())
