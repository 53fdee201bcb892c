"""The README's Python example runs as written (from the repository root)."""

from __future__ import annotations

import os
import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def test_readme_python_example_runs() -> None:
    text = (ROOT / "README.md").read_text()
    blocks = re.findall(r"```python\n(.*?)```", text, re.S)
    assert blocks, "README.md has no Python example"
    cwd = os.getcwd()
    namespace: dict[str, object] = {}  # the blocks build on each other, as a reader's session
    try:
        os.chdir(ROOT)
        for block in blocks:
            exec(compile(block, "README.md", "exec"), namespace)  # our own README, trusted
    finally:
        os.chdir(cwd)
