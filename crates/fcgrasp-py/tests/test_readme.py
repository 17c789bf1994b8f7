"""The README's Python example runs as written."""

import re
import subprocess
import sys

from conftest import REPO


def test_the_readme_trimesh_example_runs():
    text = (REPO / "README.md").read_text()
    python = text[text.index("## Python") :]
    code = re.search(r"```python\n(.*?)```", python, re.S).group(1)
    assert 8 <= len(code.strip().splitlines()) <= 12, "a ten-line example"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    lines = out.stdout.splitlines()
    assert lines[0].startswith("squeeze: faces ") and "(2, 2, 3)" in lines
