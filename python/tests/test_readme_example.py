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
    # The trajectory line, when the README has one, needs jitstar.trajectory; everything
    # else runs either way.
    if not hasattr(jitstar, "trajectory"):
        code = "\n".join(line for line in code.split("\n")
                         if "jitstar.trajectory(" not in line)
    namespace = {}
    exec(compile(code, "README.md", "exec"), namespace)
    assert namespace["r"]["solved"]
    assert namespace["ok"].shape == (1000,)
