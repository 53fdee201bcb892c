"""The ``floatdock`` console script, run as a user would run it."""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import floatdock as fd


def _floatdock(*args: str) -> subprocess.CompletedProcess[str]:
    executable = shutil.which("floatdock") or str(Path(sys.executable).with_name("floatdock"))
    return subprocess.run([executable, *args], capture_output=True, text=True, timeout=120)


def test_run_prints_the_summary() -> None:
    result = _floatdock("run")
    assert result.returncode == 0, result.stderr
    assert "reference dock FD150 with RV115" in result.stdout
    assert "class-rule criteria" in result.stdout


def test_check_a_good_mesh(tmp_path: Path) -> None:
    path = tmp_path / "box.ply"
    fd.Hull.box(4.0, 2.0, 1.0).to_file(path)
    result = _floatdock("check", str(path))
    assert result.returncode == 0, result.stderr
    assert "closed, manifold, outward-oriented" in result.stdout


def test_check_a_bad_mesh_is_one_clear_line(tmp_path: Path) -> None:
    path = tmp_path / "open.obj"
    path.write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\n")
    result = _floatdock("check", str(path))
    assert result.returncode == 1
    assert "open surface" in result.stderr
    assert "Traceback" not in result.stderr


def test_check_a_missing_file(tmp_path: Path) -> None:
    result = _floatdock("check", str(tmp_path / "missing.stl"))
    assert result.returncode == 1
    assert "cannot open" in result.stderr


def test_version_flag() -> None:
    result = _floatdock("--version")
    assert result.returncode == 0
    assert fd.__version__ in result.stdout
