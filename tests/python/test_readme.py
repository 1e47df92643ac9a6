# The README's Python example runs as printed (from tests/golden/grasp).
import contextlib
import io
import pathlib
import re


def test_readme_example_runs():
    readme = (pathlib.Path(__file__).parents[2] / "README.md").read_text()
    section = readme[readme.index("## Python"):]
    code = re.search(r"```python\n(.*?)```", section, re.S).group(1)
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        exec(compile(code, "README.md", "exec"), {})
    lines = out.getvalue().splitlines()
    assert lines[0] == "USER 100000 (674, 33)"
    assert lines[-1].startswith("6310 ")
