"""The ``floatdock`` console script, run as a user would run it."""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import pytest

import floatdock as fd
from floatdock.cli import main
from floatdock.results import read_results

ROOT = Path(__file__).resolve().parents[2]
SCENARIOS = ROOT / "data" / "scenarios"


def _floatdock(*args: str, cwd: Path | None = None) -> subprocess.CompletedProcess[str]:
    executable = shutil.which("floatdock") or str(Path(sys.executable).with_name("floatdock"))
    return subprocess.run([executable, *args], capture_output=True, text=True, timeout=120, cwd=cwd)


def _with_absolute_dock(path: Path) -> str:
    """A shipped scenario's text with its dock path made absolute (to copy it elsewhere)."""
    dock = (ROOT / "data" / "docks" / "fd150.toml").as_posix()
    text = path.read_text()
    assert 'dock = "../docks/fd150.toml"' in text
    return text.replace('dock = "../docks/fd150.toml"', f'dock = "{dock}"')


@pytest.mark.slow  # the whole default de-ballasting and its report, in a new process
def test_run_the_default_scenario(tmp_path: Path) -> None:
    result = _floatdock("run", "--no-progress", cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    assert "scenario 'deballasting'" in result.stdout
    assert "status        completed" in result.stdout
    out = tmp_path / "floatdock-out" / "deballasting"  # the default output directory
    ds = read_results(out / "results.nc")
    assert ds.attrs["status"] == "completed" and ds.attrs["scenario_name"] == "deballasting"
    assert ds.attrs["wall_time"] > 0.0
    assert "data:image/png;base64," in (out / "report.html").read_text()
    assert (out / "figures" / "drafts.png").is_file()


def test_run_a_shipped_scenario_by_name(tmp_path: Path) -> None:
    out = tmp_path / "decay"
    result = _floatdock("run", "free_decay_heave", "--out", str(out), "--no-report")
    assert result.returncode == 0, result.stderr
    assert "free_decay_heave" in result.stdout and "completed" in result.stdout
    assert (out / "results.nc").is_file()
    assert not (out / "report.html").exists()


def test_run_a_scenario_file(tmp_path: Path) -> None:
    path = SCENARIOS / "free_decay_heave.toml"
    result = _floatdock("run", str(path), "--out", str(tmp_path), "--no-progress")
    assert result.returncode == 0, result.stderr
    assert (tmp_path / "results.nc").is_file() and (tmp_path / "report.html").is_file()


def test_run_a_bad_scenario_file_is_one_clear_line(tmp_path: Path) -> None:
    bad = tmp_path / "bad.toml"
    text = _with_absolute_dock(SCENARIOS / "free_decay_heave.toml")
    bad.write_text(text.replace('output_interval = "0.5 s"', 'output_interval = "-0.5 s"'))
    result = _floatdock("run", str(bad), "--out", str(tmp_path / "out"))
    assert result.returncode == 1
    assert result.stderr.startswith("floatdock run: ")
    assert "bad.toml" in result.stderr and "output_interval" in result.stderr
    assert "Traceback" not in result.stderr
    assert not (tmp_path / "out" / "results.nc").exists()


def test_run_an_unknown_scenario(tmp_path: Path) -> None:
    result = _floatdock("run", "no_such_scenario", "--out", str(tmp_path))
    assert result.returncode == 1
    assert "floatdock run: scenario 'no_such_scenario'" in result.stderr
    assert "deballasting" in result.stderr  # the shipped scenarios are listed
    assert "Traceback" not in result.stderr


def test_run_exit_status_when_the_run_fails(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    """A run that ends badly exits with 2 and still writes its results.

    The status is forced here: the CLI's mapping is under test, not a sinking dock.
    """
    real = fd.run_scenario

    def failing(scenario: fd.Scenario, **kwargs: object) -> tuple[object, ...]:
        sim, assembly, phases, _, _ = real(scenario, **kwargs)
        return sim, assembly, phases, "solver_failure", "forced by the test"

    monkeypatch.setattr(fd, "run_scenario", failing)
    status = main(
        ["run", "free_decay_heave", "--out", str(tmp_path), "--no-progress", "--no-report"]
    )
    captured = capsys.readouterr()
    assert status == 2
    assert "solver_failure: forced by the test" in captured.out
    assert "floatdock run: the run ended with status solver_failure" in captured.err
    assert read_results(tmp_path / "results.nc").attrs["status"] == "solver_failure"


def test_check_without_a_model_checks_the_reference_dock() -> None:
    result = _floatdock("check")
    assert result.returncode == 0, result.stderr
    assert "reference dock FD150 with RV115" in result.stdout
    assert "class-rule criteria" in result.stdout


def test_check_a_scenario() -> None:
    result = _floatdock("check", str(SCENARIOS / "deballasting.toml"))
    assert result.returncode == 0, result.stderr
    assert "scenario 'deballasting'" in result.stdout
    assert "deballast" in result.stdout and "draft_mid = 2.7 m" in result.stdout


def test_check_a_bad_scenario(tmp_path: Path) -> None:
    bad = tmp_path / "bad.toml"
    text = _with_absolute_dock(SCENARIOS / "deballasting.toml")
    bad.write_text(text.replace('"tank_valves"', '"tank_valve"'))
    result = _floatdock("check", str(bad))
    assert result.returncode == 1
    assert "bad.toml" in result.stderr and "tank_valve" in result.stderr
    assert "Traceback" not in result.stderr


def test_check_a_sweep() -> None:
    result = _floatdock("check", str(ROOT / "data" / "sweeps" / "pump_failure.toml"))
    assert result.returncode == 0, result.stderr
    assert "sweep 'pump_failure'" in result.stdout
    assert "13 cases" in result.stdout and "every case is a valid scenario" in result.stdout
    assert "AP failed, FP helps" in result.stdout


def test_check_a_sweep_with_a_bad_case(tmp_path: Path) -> None:
    """Each case is written and loaded: a value only one case sets is caught, and named."""
    bad = tmp_path / "bad_sweep.toml"
    scenario = (SCENARIOS / "deballasting_auto_ideal.toml").as_posix()
    bad.write_text(
        f'kind = "sweep"\nname = "bad"\nscenario = "{scenario}"\n\n'
        '[[parameter]]\npath = "control.sample_time"\nvalues = ["10 s", "-5 s"]\n'
    )
    result = _floatdock("check", str(bad))
    assert result.returncode == 1
    assert "bad_sweep.toml" in result.stderr and "case-0002" in result.stderr
    assert "sample_time" in result.stderr and "-5 s" in result.stderr
    assert "Traceback" not in result.stderr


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
