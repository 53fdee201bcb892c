"""``floatdock check`` on the reference models, against closed forms of the upright U-section.

FD150 is symmetric and its lightship centre is at mid-length on the centreline, so every
condition floats upright and even-keel, and the ballast that reaches a draught T follows from
the displaced volume of the U-section alone: ρ·V(T) − masses = ρ_t · f · Σ capacities.
"""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import pytest

import floatdock as fd
from floatdock.model_check import check_dock, format_dock_check

DATA = Path(__file__).resolve().parents[2] / "data"
RHO = 1025.0


def _section_volume(draft: float) -> float:
    """Displaced volume of the FD150 U-section at an upright draught (m³)."""
    if draft <= 4.5:
        return 150.0 * 40.0 * draft
    return 150.0 * (40.0 * 4.5 + 2 * 4.0 * (draft - 4.5))


@pytest.fixture(scope="module")
def check() -> object:
    return check_dock(fd.load_dock(DATA / "docks" / "fd150.toml"),
                      fd.load_vessel(DATA / "vessels" / "rv115.toml"))


def test_lightship_draught_is_mass_over_waterplane(check) -> None:
    assert check.lightship.draft == pytest.approx(8.0e6 / (RHO * 6000.0), rel=1e-9)


@pytest.mark.parametrize(
    ("condition", "draft", "other_mass"),
    [("maximum_submergence", 13.0, 0.0), ("blocks_just_immersed", 6.0, 0.0),
     ("working", 2.7, 8.0e6)],
)
def test_condition_ballast_matches_the_displacement(check, condition, draft, other_mass) -> None:
    c = next(c for c in check.conditions if c.condition == condition)
    assert c.reached
    assert c.equilibrium.draft == pytest.approx(draft, abs=1e-3)
    water = RHO * _section_volume(c.equilibrium.draft) - 8.0e6 - other_mass
    capacity = check.tanks.total_capacity
    # Bisection on the fill stops at 1e-3 m of draught: 1e-3 m × A_wp of water at most.
    assert c.fill_fraction * capacity * RHO == pytest.approx(water, abs=RHO * 6000 * 1e-3)
    assert abs(c.equilibrium.heel) < 1e-6 and abs(c.equilibrium.trim) < 1e-6


def test_criteria_cover_the_three_conditions(check) -> None:
    names = {(r.name, r.condition) for r in check.criteria}
    assert ("freeboard_top_deck", "maximum_submergence") in names
    assert ("freeboard_pontoon_cl", "working") in names
    assert ("gm_t", "blocks_just_immersed") in names
    top = next(r for r in check.criteria if r.name == "freeboard_top_deck")
    assert top.value == pytest.approx(16.0 - 13.0, abs=1e-3)  # top deck 16 m, draught 13 m
    assert "class-rule criteria" in format_dock_check(check)


def _floatdock(*args: str) -> subprocess.CompletedProcess[str]:
    executable = shutil.which("floatdock") or str(Path(sys.executable).with_name("floatdock"))
    return subprocess.run([executable, *args], capture_output=True, text=True, timeout=300)


def test_cli_check_dock_and_vessel() -> None:
    result = _floatdock("check", str(DATA / "docks" / "fd150.toml"),
                        "--vessel", str(DATA / "vessels" / "rv115.toml"), "--strict")
    assert result.returncode == 0, result.stderr
    assert "vessel 'RV115'" in result.stdout
    vessel = _floatdock("check", str(DATA / "vessels" / "rv115.toml"))
    assert vessel.returncode == 0, vessel.stderr
    assert "equilibrium converged" in vessel.stdout


def test_cli_check_bad_model_is_one_line(tmp_path: Path) -> None:
    bad = tmp_path / "bad.toml"
    bad.write_text('kind = "dock"\nname = "X"\n[hull]\ntype = "u_dock"\nlength = "150 t"\n')
    result = _floatdock("check", str(bad))
    assert result.returncode == 1
    assert "bad.toml" in result.stderr and "Traceback" not in result.stderr
