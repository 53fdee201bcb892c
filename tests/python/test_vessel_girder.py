"""The vessel's hull girder: the rules' estimate, the file's [hull_girder] and its errors.

References: IACS UR S11's wave coefficient at the lengths its formula changes at (its own
closed forms), the thin-walled box's moment of inertia by the parallel-axis theorem, the
trapezoid's mass and first moment by exact integration, and the safety criterion on a dataset.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import xarray as xr

from floatdock import _core
from floatdock.errors import InputError
from floatdock.io.vessel import load_vessel
from floatdock.safety import SafetyLimits, with_safety_assessment
from floatdock.vessel_girder import (
    equivalent_box_section,
    rule_moment_of_inertia,
    trapezoid_mass_per_length,
    vessel_girder_model,
    wave_coefficient,
)

VESSELS = Path(__file__).resolve().parents[2] / "data" / "vessels"


def test_wave_coefficient_follows_the_rule() -> None:
    # UR S11: 0.0792 L below 90 m; 10.75 − ((300 − L)/100)^1.5 to 300 m; 10.75 to 350 m.
    assert wave_coefficient(80.0) == pytest.approx(6.336, abs=1e-12)
    assert wave_coefficient(100.0) == pytest.approx(10.75 - 2.0**1.5, abs=1e-12)
    assert wave_coefficient(300.0) == 10.75
    assert wave_coefficient(340.0) == 10.75
    assert wave_coefficient(500.0) == pytest.approx(10.75 - 1.0, abs=1e-12)
    # 3 C_W L³ B (C_B + 0.7) cm⁴ for RV115 (L 115 m, B 22 m, C_B 0.7): 11.57 m⁴.
    cw = 10.75 - 1.85**1.5
    assert rule_moment_of_inertia(115.0, 22.0, 0.7) == pytest.approx(
        3 * cw * 115.0**3 * 22.0 * 1.4 * 1e-8, rel=1e-12
    )


def test_the_equivalent_box_has_the_moment_of_inertia() -> None:
    i, b, d = 11.6, 22.0, 10.0
    s = equivalent_box_section(i, b, d)
    t = s.shear_area / (2 * d)
    # Parallel axes: two flanges b t at ±d/2, two webs t d³/12 (thin walls).
    assert 2 * b * t * (d / 2) ** 2 + 2 * t * d**3 / 12 == pytest.approx(i, rel=1e-12)
    assert s.section_modulus_deck == pytest.approx(i / (d / 2), rel=1e-12)
    assert s.bending_stiffness == pytest.approx(2.06e11 * i, rel=1e-12)


@pytest.mark.parametrize("lcg", [55.0, 57.5, 20.0, 105.0])
def test_the_trapezoid_has_the_mass_and_lcg(lcg: float) -> None:
    """The elements hold the mass exactly, never negative; their first moment is the LCG.

    On fine stations the first moment at the elements' middles (an O(h²) quadrature) is the
    LCG; a triangle beyond the middle third keeps the density ≥ 0.
    """
    x = np.array([0.0, 3.0, 10.0, 15.0, 40.0, 57.5, 80.0, 100.0, 112.0, 115.0])
    per_length = trapezoid_mass_per_length(x, 8.0e6, lcg, 0.0, 115.0)
    assert (per_length >= 0).all()
    assert per_length @ np.diff(x) == pytest.approx(8.0e6, rel=1e-12)
    fine = np.linspace(0.0, 115.0, 11501)
    mass = trapezoid_mass_per_length(fine, 8.0e6, lcg, 0.0, 115.0) * np.diff(fine)
    assert (mass >= 0).all()
    assert mass @ (0.5 * (fine[1:] + fine[:-1])) / mass.sum() == pytest.approx(lcg, abs=1e-4)


def _vessel_file(tmp_path: Path, girder: str) -> Path:
    text = (VESSELS / "rv115.toml").read_text()
    for name in ("rv115.stl", "rv115_hydrodynamics.nc"):  # the files it names, by absolute path
        text = text.replace(f'file = "{name}"', f'file = "{(VESSELS / name).as_posix()}"')
    path = tmp_path / "v.toml"
    path.write_text(text + "\n[hull_girder]\n" + girder)
    return path


def test_a_given_distribution_is_used(tmp_path: Path) -> None:
    path = _vessel_file(
        tmp_path,
        "x = [0.0, 57.5, 115.0]\n"
        "bending_stiffness = [1e12, 3e12, 1e12]\n"
        "shear_stiffness = [1e10, 1e10, 1e10]\n"
        "mass_per_length = [69565.2, 69565.2, 69565.2]\n"
        'allowable_bending_moment = "250 MN m"\n',
    )
    vessel = load_vessel(path)
    assert vessel.hull_girder.allowable_bending_moment == pytest.approx(2.5e8)
    hull = vessel.hull()
    sections = _core.HullSections(hull, [0.0, 10.0, 57.5, 100.0, 115.0])
    model = vessel_girder_model(vessel, sections, 8.0e6, 55.0, 4.8)
    ei = [s.bending_stiffness for s in model.sections]
    # the element averages of the linear interpolation: (0–10 m) 1e12 + 2e12·5/57.5, …
    assert ei[0] == pytest.approx(1e12 + 2e12 * 5.0 / 57.5, rel=1e-12)
    assert ei[1] == pytest.approx(1e12 + 2e12 * (10.0 + 57.5) / 2 / 57.5, rel=1e-12)
    per_length = np.asarray(model.lightship_mass_per_length)
    assert per_length @ np.diff(sections.stations) == pytest.approx(8.0e6, rel=1e-12)


@pytest.mark.parametrize(
    ("girder", "message"),
    [
        ("bending_stiffness = [1e12, 1e12]\n", "stations 'x'"),
        ("x = [0.0, 115.0]\nbending_stiffness = [1e12]\nshear_stiffness = [1e10, 1e10]\n",
         "one per station"),
        ("x = [10.0, 115.0]\nbending_stiffness = [1e12, 1e12]\nshear_stiffness = [1e10, 1e10]\n",
         "the hull's length"),
        ("x = [0.0, 115.0]\nbending_stiffness = [1e12, 1e12]\n", "shear_stiffness"),
        ("x = [0.0, 115.0]\nbending_stiffness = [1e12, -1e12]\nshear_stiffness = [1, 1]\n",
         "bending_stiffness"),
        ('allowable_bending_moment = "5 m"\n', "allowable_bending_moment"),
    ],
)
def test_bad_hull_girder_tables_are_refused(tmp_path: Path, girder: str, message: str) -> None:
    with pytest.raises(InputError, match=message) as error:
        load_vessel(_vessel_file(tmp_path, girder))
    assert "v.toml" in str(error.value)


def test_a_mass_that_does_not_add_up_is_refused(tmp_path: Path) -> None:
    path = _vessel_file(
        tmp_path, "x = [0.0, 115.0]\nmass_per_length = [60000.0, 60000.0]\n"
    )
    vessel = load_vessel(path)
    sections = _core.HullSections(vessel.hull(), [0.0, 50.0, 115.0])
    with pytest.raises(InputError, match=r"mass_per_length: adds up to 6900\.0 t"):
        vessel_girder_model(vessel, sections, 8.0e6, 55.0, 4.8)


def test_the_allowable_vessel_moment_is_a_criterion() -> None:
    time = np.array([0.0, 10.0, 20.0])
    moment = np.array([[0.0, 1e8, 0.0], [0.0, -3e8, 0.0], [0.0, 2e8, 0.0]])
    ds = xr.Dataset(
        {"vessel_bending_moment": (("time", "vessel_station"), moment)},
        coords={"time": time, "vessel_station": [0.0, 50.0, 115.0]},
        attrs={"allowable_vessel_bending_moment": 2.5e8},
    )
    out = with_safety_assessment(ds, limits=SafetyLimits())
    row = out.sel(criterion="vessel_bending_moment")
    assert float(row["criterion_limit"]) == 2.5e8
    np.testing.assert_array_equal(row["criterion_value"].values, [1e8, 3e8, 2e8])
    # margin 1.5e8 at 0 s, −0.5e8 at 10 s: the crossing at 0 + 10 · 1.5/2 = 7.5 s
    assert float(row["criterion_first_violation"]) == pytest.approx(7.5)
