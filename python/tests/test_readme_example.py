"""The README's in-memory example runs as written: the ```python block after the marker
comment `readme-example` in README.md."""

import re

import jitstar

from conftest import SOURCE_DIR


def readme_example():
    text = (SOURCE_DIR / "README.md").read_text()
    marker = text.index("<!-- readme-example:")
    match = re.compile(r"```python\n(.*?)```", re.S).search(text, marker)
    assert match, "no ```python block after the readme-example marker"
    return match.group(1)


def test_readme_example_runs():
    code = readme_example()
    assert "jitstar.trajectory(" in code, "the example times its path"
    namespace = {}
    exec(compile(code, "README.md", "exec"), namespace)
    assert namespace["r"]["solved"]
    assert namespace["ok"].shape == (1000,)
    traj = namespace["traj"]
    path = namespace["r"]["path"]
    # At rest at both ends, from the path's start to its end.
    assert traj["positions"].shape[1] == path.shape[1]
    assert abs(traj["positions"][0] - path[0]).max() < 1e-9
    assert abs(traj["positions"][-1] - path[-1]).max() < 1e-9
    assert abs(traj["velocities"][0]).max() == 0 and abs(traj["velocities"][-1]).max() == 0
    assert traj["time"][-1] > 0
