"""The Python README's example (python/README.md, linked from the README) prints what it says it prints."""

import re
import subprocess
import sys


def test_readme_python_example_output(root, tmp_path):
    section = (root / "python" / "README.md").read_text()
    code = re.search(r"```python\n(.*?)```", section, re.S).group(1)
    shown = re.search(r"```text\n(.*?)```", section, re.S).group(1)
    assert len(code.strip().splitlines()) == 10, "the README promises ten lines"
    done = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert done.stdout == shown
