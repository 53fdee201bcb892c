"""Binding surface of the girder beam engine and the dock-model helper (floatdock.girder)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import floatdock as fd
from floatdock._core import (
    BeamModel,
    BeamSolver,
    Plate,
    SectionProperties,
    section_properties_from_plates,
)
from floatdock.girder import girder_beam_model, girder_section_properties

FD150 = Path(__file__).resolve().parents[2] / "data" / "docks" / "fd150.toml"


def test_fd150_girder_section_matches_hand_calculation() -> None:
    """A = 2.048 m², z_NA = 10.9/2.048 m, I = 53.38999… m⁴ (hand sums in beam_section_test)."""
    girder = fd.load_dock(FD150).girder
    assert girder is not None
    s = girder_section_properties(girder)
    assert s.area == pytest.approx(2.048, rel=1e-12)
    assert s.neutral_axis_z == pytest.approx(10.9 / 2.048, rel=1e-12)
    inertia = 104.123 + 87.356 / 12 + 0.000287424 / 12 - 10.9**2 / 2.048
    assert s.second_moment == pytest.approx(inertia, rel=1e-12)
    assert s.bending_stiffness == pytest.approx(206e9 * inertia, rel=1e-12)
    assert s.shear_area == pytest.approx(0.752, rel=1e-12)
    assert s.section_modulus_deck == pytest.approx(inertia / (16 - 10.9 / 2.048), rel=1e-12)


def test_plates_as_dicts_columns_and_objects_agree() -> None:
    rows = [
        {"thickness": 0.02, "width": 1.0, "orientation": "horizontal", "y": 0.0, "z": 0.0},
        {"thickness": 0.02, "width": 1.0, "orientation": "horizontal", "y": 0.0, "z": 1.0},
        {"thickness": 0.01, "width": 1.0, "orientation": "vertical", "y": 0.0, "z": 0.5},
    ]
    columns = {key: [row[key] for row in rows] for key in rows[0]}
    objects = [Plate(**row) for row in rows]  # type: ignore[arg-type]
    values = [
        section_properties_from_plates(p, 2e11, 0.3).second_moment for p in (rows, columns, objects)
    ]
    assert values[0] == values[1] == values[2]


def test_bad_input_raises_value_error() -> None:
    with pytest.raises(ValueError, match="orientation"):
        section_properties_from_plates(
            [{"thickness": 0.01, "width": 1, "orientation": "slanted", "z": 0}], 2e11, 0.3
        )
    with pytest.raises(fd.InputError, match="stations"):
        BeamModel(np.array([0.0, 1.0, 0.5]), _section())
    with pytest.raises(ValueError, match="support"):
        BeamModel(np.array([0.0, 1.0]), _section(), support="pinned")
    solver = BeamSolver(BeamModel(np.linspace(0, 10, 5), _section()))
    with pytest.raises(ValueError, match="point_positions"):
        solver.solve(point_positions=np.array([12.0]), point_forces=np.array([1.0]))
    with pytest.raises(ValueError, match="mass_per_length"):
        solver.solve(distributed=np.ones(4), inertia_relief="rigid_body")


def test_fd150_girder_model_solve_and_refactorize() -> None:
    girder = fd.load_dock(FD150).girder
    assert girder is not None
    stations = np.linspace(0.0, 150.0, 51)
    solver = BeamSolver(girder_beam_model(girder, stations))
    assert solver.status == "success"
    q = np.full(50, 1.0e5)
    q[20:30] -= 5.0e5  # a balanced set: 50 × 1e5 × 3 = 10 × 5e5 × 3
    r = solver.solve(distributed=q)
    assert r.deflection.shape == (51,)
    assert r.deflection[0] == 0.0 and r.deflection[-1] == 0.0
    assert r.max_sagging_moment > 0.0
    section = girder_section_properties(girder)
    np.testing.assert_allclose(
        r.stress_deck, -r.bending_moment / section.section_modulus_deck, rtol=1e-12
    )
    np.testing.assert_allclose(
        r.stress_bottom, r.bending_moment / section.section_modulus_bottom, rtol=1e-12
    )
    stiffer = girder_beam_model(girder, stations, theory="euler_bernoulli")
    assert solver.refactorize(stiffer) == "success"
    assert solver.factorization_count == 2 and solver.analysis_count == 1


def _section() -> SectionProperties:
    return SectionProperties(
        youngs_modulus=2e11,
        shear_modulus=8e10,
        area=1.0,
        neutral_axis_z=0.5,
        second_moment=0.1,
        shear_area=0.5,
        section_modulus_deck=0.2,
        section_modulus_bottom=0.2,
    )
