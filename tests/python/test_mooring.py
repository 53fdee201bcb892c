"""The mooring binding surface: fd.catenary (docs/api_contract.md), MooringLineSet, DockVesselLinks.

The numerics are tested in tests/cpp/mooring and against MoorPy in
tests/validation/test_catenary_moorpy.py; here: names, types, shapes, units at the boundary,
statuses instead of exceptions for numerical outcomes, ValueError (floatdock.InputError) for bad
input, and the model files' mooring turned into line sets. Reference values are closed forms
(Hooke's law, the definition of the pretension) or symmetry.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

import floatdock
from floatdock import _core, mooring

catenary = floatdock.catenary
ROOT = Path(__file__).resolve().parents[2]
W_CHAIN = 115.0 * 9.80665 * (1.0 - 1025.0 / 7850.0)


def test_catenary_contract_names_and_types() -> None:
    s = catenary(240.0, 33.3, 260.0, 4.93e8, W_CHAIN, seabed_friction=0.0)
    for name in ("fairlead_h", "fairlead_v", "anchor_h", "anchor_v", "seabed_length"):
        assert isinstance(getattr(s, name), float)
    assert np.asarray(s.stiffness).shape == (2, 2)
    assert s.status == "converged" and s.converged
    assert isinstance(s.message, str) and s.message
    assert s.profile in {"touchdown", "hanging_slack", "suspended"}
    assert 0.0 <= s.seabed_length <= 260.0
    assert s.fairlead_tension == pytest.approx(math.hypot(s.fairlead_h, s.fairlead_v))
    assert "CatenarySolution(" in repr(s)


def test_weightless_line_is_hooke() -> None:
    """W = 0: a straight spring, T = EA (d/L − 1) exactly."""
    s = catenary(80.0, 60.0, 99.0, 2.0e7, 0.0)
    tension = 2.0e7 * (100.0 / 99.0 - 1.0)
    assert s.fairlead_h == pytest.approx(tension * 0.8, rel=1e-9)
    assert s.fairlead_v == pytest.approx(tension * 0.6, rel=1e-9)


def test_anchor_uplift_angle_is_degrees() -> None:
    """A fully suspended line: uplift angle = atan2(V − wL, H), reported in degrees."""
    s = catenary(150.0, 150.0, 212.0, 1e9, 500.0)
    assert s.profile == "suspended"
    expected = math.degrees(math.atan2(s.fairlead_v - 500.0 * 212.0, s.fairlead_h))
    assert s.anchor_uplift_angle == pytest.approx(expected, rel=1e-12)


def test_warm_start_with_previous() -> None:
    cold = catenary(245.0, 33.3, 260.0, 4.93e8, W_CHAIN)
    warm = catenary(245.1, 33.3, 260.0, 4.93e8, W_CHAIN, previous=cold)
    again = catenary(245.1, 33.3, 260.0, 4.93e8, W_CHAIN)
    assert warm.converged and warm.iterations < again.iterations
    assert warm.fairlead_h == pytest.approx(again.fairlead_h, rel=1e-7)


@pytest.mark.parametrize(
    ("args", "kwargs", "field"),
    [
        ((100.0, 10.0, -1.0, 1e8, 100.0), {}, "length"),
        ((100.0, 10.0, 120.0, -1e8, 100.0), {}, "ea"),
        ((100.0, 10.0, 120.0, 0.0, 100.0), {}, "ea"),
        ((100.0, 10.0, 120.0, 1e8, float("nan")), {}, "weight"),
        ((100.0, 10.0, 120.0, 1e8, 100.0), {"seabed_friction": -0.5}, "seabed_friction"),
        ((-1.0, 10.0, 120.0, 1e8, 100.0), {}, "span_x"),
        ((100.0, -10.0, 120.0, 1e8, 100.0), {}, "span_z"),
        ((float("inf"), 10.0, 120.0, 1e8, 100.0), {}, "span_x"),
    ],
)
def test_bad_input_raises_value_error(args: tuple, kwargs: dict, field: str) -> None:
    with pytest.raises(ValueError, match=field):
        catenary(*args, **kwargs)


def test_no_solution_is_a_status_not_an_exception() -> None:
    too_far = catenary(600.0, 33.0, 260.0, 4.93e8, W_CHAIN)  # chord > 2 L
    assert too_far.status == "too_short" and not too_far.converged
    assert "too short" in too_far.message
    rigid = catenary(100.0, 10.0, 100.0, math.inf, 500.0)  # inextensible, chord > L
    assert rigid.status == "too_short"
    strict = catenary(262.0, 0.0, 260.0, 4.93e8, W_CHAIN, max_strain=0.005)
    assert strict.status == "too_short"
    looping = catenary(0.0, 50.0, 100.0, 1e8, -100.0)  # buoyant, longer than its span
    assert looping.status == "no_solution"


def _fd150_lines():
    dock = floatdock.load_dock(ROOT / "data" / "docks" / "fd150.toml")
    return mooring.dock_line_set(dock.mooring)


def test_fd150_line_set() -> None:
    lines = _fd150_lines()
    assert lines.names == ["aft_port", "fwd_port", "fwd_starboard", "aft_starboard"]
    rest = lines.evaluate(np.array([0.0, 0.0, -2.7]))
    assert rest.lines_not_converged == 0
    assert np.asarray(rest.stiffness).shape == (6, 6)
    assert np.asarray(rest.line_force).shape == (4, 3)
    # Mirror symmetry about x = 75 m and y = 0: no horizontal force at rest.
    assert abs(rest.force[0]) < 1e-6 * rest.tension.max()
    assert abs(rest.force[1]) < 1e-6 * rest.tension.max()
    # Anchors 240 m from the fairleads at rest; fairleads 14 − 2.7 m above the water.
    assert np.allclose(rest.span_x, 240.0, rtol=1e-12)
    assert np.allclose(rest.span_z, 22.0 + 14.0 - 2.7, rtol=1e-12)
    surged = lines.evaluate(np.array([10.0, 0.0, -2.7]), 0.0, 0.0, 0.0)
    assert surged.force[0] < 0.0  # restoring
    assert surged.status == ["converged"] * 4


def test_line_set_bad_input() -> None:
    with pytest.raises(ValueError):
        _core.MooringLineSet(
            ["a"], np.zeros((1, 3)), np.zeros((2, 3)), length=100.0, ea=1e8, weight=1.0
        )
    with pytest.raises(ValueError, match="length"):
        _core.MooringLineSet(
            ["a"], np.zeros((1, 3)), np.zeros((1, 3)), length=-1.0, ea=1e8, weight=1.0
        )


def test_rv115_ropes_and_fenders() -> None:
    vessel = floatdock.load_vessel(ROOT / "data" / "vessels" / "rv115.toml")
    links = mooring.dock_vessel_links(vessel.mooring, lambda x, z: 11.0)
    docked = vessel.mooring.docked_origin
    dock_origin = np.array([0.0, 0.0, -2.7])
    out = links.evaluate(dock_position=dock_origin, vessel_position=dock_origin + np.array(docked))
    # At the docked pose every rope carries its pretension (its definition, Hooke's law).
    assert np.allclose(out["rope_tension"], [r.pretension for r in vessel.mooring.ropes], rtol=1e-9)
    assert np.allclose(out["fender_force"], 0.0)  # 4 m clear of the fenders
    # Newton's third law on the forces.
    assert np.allclose(out["dock_force"], -np.asarray(out["vessel_force"]), atol=1e-6)
    # The vessel 4.3 m to port: 0.3 m into each port fender (face at 16 − 1 = 15 m, side 11 m).
    pushed = links.evaluate(
        dock_position=dock_origin, vessel_position=dock_origin + np.array(docked) + [0.0, 4.3, 0.0]
    )
    compression = np.asarray(pushed["fender_compression"])
    assert np.allclose(compression[:4], 0.3, atol=1e-12)
    assert np.allclose(compression[4:], 0.0)
