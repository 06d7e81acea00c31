"""README "Python"'s example runs as written, from the repository's root."""
import os
import re

from conftest import ROOT


def test_the_readmes_example_runs_as_written(capsys):
    text = open(os.path.join(ROOT, "README.md")).read()
    section = text[text.index("\n## Python\n"):]
    code = re.search(r"```python\n(.*?)```", section, re.S).group(1)
    cwd = os.getcwd()
    os.chdir(ROOT)
    try:
        exec(compile(code, "README.md (Python)", "exec"), {})
    finally:
        os.chdir(cwd)
    out = capsys.readouterr().out
    assert "contact length" in out and "done" in out
