"""The example scripts run to the end (each prints its table; the figures are written to cwd)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

EXAMPLES = sorted((Path(__file__).resolve().parents[2] / "examples").glob("*.py"))
#: The examples that simulate long runs or write reports (10-30 s each on a busy 2-core machine).
SLOW = {"fd150_scripted_controller", "fd150_deballasting_report", "fd150_reading_results"}
SCRIPTS = [
    pytest.param(p, id=p.stem, marks=[pytest.mark.slow] if p.stem in SLOW else []) for p in EXAMPLES
]


@pytest.mark.parametrize("script", SCRIPTS)
def test_example_runs(script: Path, tmp_path: Path) -> None:
    result = subprocess.run(
        [sys.executable, str(script)], cwd=tmp_path, capture_output=True, text=True, timeout=300
    )
    assert result.returncode == 0, result.stderr[-2000:]
    assert result.stdout.strip()
