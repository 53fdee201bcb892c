"""The user guide's Python examples run as written (docs/user_guide.md), in a scratch directory."""

from __future__ import annotations

import os
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


@pytest.mark.slow  # whole runs and a report
def test_user_guide_python_examples_run(tmp_path: Path) -> None:
    text = (ROOT / "docs" / "user_guide.md").read_text()
    blocks = re.findall(r"```python\n(.*?)```", text, re.S)
    assert len(blocks) >= 4, "docs/user_guide.md lost its Python examples"
    cwd = os.getcwd()
    namespace: dict[str, object] = {}  # the blocks build on each other, as a reader's session
    try:
        os.chdir(tmp_path)  # they write barge60.toml, out/, run.nc
        for block in blocks:
            exec(compile(block, "docs/user_guide.md", "exec"), namespace)  # our own docs
    finally:
        os.chdir(cwd)
    assert (tmp_path / "out" / "first_run" / "report.html").is_file()
    assert (tmp_path / "run.nc").is_file()
