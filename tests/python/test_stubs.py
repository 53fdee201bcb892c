"""The committed type stubs (python/floatdock/_core.pyi) match the built module."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

STUB = Path(__file__).resolve().parents[2] / "python" / "floatdock" / "_core.pyi"


def test_stubs_are_current(tmp_path: Path) -> None:
    subprocess.run(
        [sys.executable, "scripts/generate_stubs.py", "--output", str(tmp_path / "_core.pyi")],
        cwd=STUB.parents[2],
        check=True,
        timeout=120,
    )
    generated = (tmp_path / "_core.pyi").read_text()
    assert generated == STUB.read_text(), "stubs are stale: run python scripts/generate_stubs.py"
