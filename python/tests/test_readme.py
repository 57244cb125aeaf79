"""The Python README's example (python/README.md, linked from the README) prints what it says it prints."""

import pathlib
import re
import subprocess
import sys

import pytest


def test_readme_python_example_output(root: pathlib.Path, tmp_path: pathlib.Path) -> None:
    section = (root / "python" / "README.md").read_text()
    code_block = re.search(r"```python\n(.*?)```", section, re.S)
    shown_block = re.search(r"```text\n(.*?)```", section, re.S)
    assert code_block is not None and shown_block is not None, "python/README.md lost its example"
    code, shown = code_block.group(1), shown_block.group(1)
    assert len(code.strip().splitlines()) == 10, "the README promises ten lines"
    done = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert done.stdout == shown


def test_readme_freud_recipe_output(root: pathlib.Path, tmp_path: pathlib.Path) -> None:
    """The second example: a run's GSD trajectory read by gsd and analysed by freud."""
    pytest.importorskip("freud")
    pytest.importorskip("gsd")
    section = (root / "python" / "README.md").read_text()
    codes = re.findall(r"```python\n(.*?)```", section, re.S)
    shown = re.findall(r"```text\n(.*?)```", section, re.S)
    assert len(codes) >= 2 and len(shown) >= 2, "python/README.md lost its freud recipe"
    done = subprocess.run([sys.executable, "-c", codes[1]], cwd=tmp_path, capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert done.stdout == shown[1]
