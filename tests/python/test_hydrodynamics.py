"""Binding surface of the hydrodynamics area and the optional Capytaine helper.

References: a hand-made table whose entries are affine in the draught (so linear interpolation
is exact to rounding, 1e-12); DNV-RP-C205 Table A-1 rectangle coefficients (typed from the
handbook); B = 2 ζ √(M C) by hand. The numerics are tested in tests/cpp/hydrodynamics.
"""

from __future__ import annotations

import math
import sys

import numpy as np
import pytest

import floatdock as fd
from floatdock import _core
from floatdock.hydrodynamics import capytaine_available, capytaine_hydrodynamic_table


def matrices(drafts: list[float]) -> tuple[np.ndarray, np.ndarray]:
    a = np.array([np.diag(np.arange(1.0, 7.0)) * 1e6 * (1 + 0.1 * t) for t in drafts])
    a[:, 2, 4] = a[:, 4, 2] = [-3e5 * t for t in drafts]
    b = np.array([np.eye(6) * 1e4 * (1 + t) for t in drafts])
    return a, b


def test_table_interpolates_and_clamps() -> None:
    drafts = [2.0, 5.0, 9.0]
    a, b = matrices(drafts)
    table = _core.HydrodynamicTable(drafts, a, b, source="test")
    assert table.drafts == drafts
    assert table.added_mass_table.shape == (3, 6, 6)
    np.testing.assert_array_equal(table.linear_damping_table, b)
    (a_mid,), (b_mid,) = matrices([3.5])
    a35, b35 = table.evaluate(3.5)
    np.testing.assert_allclose(a35, a_mid, rtol=1e-12)
    np.testing.assert_allclose(b35, b_mid, rtol=1e-12)
    np.testing.assert_array_equal(table.added_mass(0.1), a[0])
    np.testing.assert_array_equal(table.linear_damping(20.0), b[-1])
    assert "test" in repr(table)


def test_table_validation_messages() -> None:
    a, b = matrices([1.0, 2.0])
    bad = a.copy()
    bad[1, 0, 5] = 1e4
    with pytest.raises(fd.InputError, match=r"dock\.toml: added_mass\[1\]"):
        _core.HydrodynamicTable([1.0, 2.0], bad, b, source="dock.toml")
    with pytest.raises(ValueError, match="increasing"):
        _core.HydrodynamicTable([2.0, 1.0], a, b)
    with pytest.raises(ValueError, match=r"shape \(n, 6, 6\)"):
        _core.HydrodynamicTable([1.0], np.zeros((1, 5, 5)), b[:1])


def test_box_estimate_against_handbook() -> None:
    assert _core.rectangle_translation_coefficient(1.0) == pytest.approx(1.51, abs=1e-15)
    assert _core.rectangle_rotation_coefficient(1.0) == pytest.approx(0.234, abs=1e-15)
    a = _core.box_added_mass_estimate(length=150.0, breadth=40.0, draft=2.7)
    c_a = 1.14 + 0.35 * (1.21 - 1.14)  # b/a = 2T/B = 0.135
    assert a[2, 2] == pytest.approx(0.5 * c_a * 1025.0 * np.pi * 400.0 * 150.0, rel=1e-12)
    np.testing.assert_array_equal(a, a.T)
    table = _core.box_hydrodynamic_table(length=150.0, breadth=40.0, drafts=[2.0, 4.0])
    np.testing.assert_allclose(
        table.added_mass(4.0), _core.box_added_mass_estimate(length=150, breadth=40, draft=4.0)
    )


def test_critical_damping() -> None:
    m = np.diag([4.0, 4.0, 4.0, 10.0, 20.0, 30.0])
    a = np.diag([1.0, 1.0, 5.0, 6.0, 5.0, 2.0])
    c = np.diag([0.0, 0.0, 9.0, 16.0, 20.0, 0.0])
    zeta = np.array([0.1, 0.1, 0.1, 0.05, 0.0, 0.3])
    b = _core.damping_from_critical_fraction(
        rigid_body_mass=m, added_mass=a, stiffness=c, damping_ratios=zeta
    )
    np.testing.assert_allclose(np.diag(b), [0.0, 0.0, 1.8, 1.6, 0.0, 0.0], atol=1e-15)


def test_capytaine_missing_raises_import_error(monkeypatch: pytest.MonkeyPatch) -> None:
    # Capytaine is in the test extra: hide it (a None entry in sys.modules makes find_spec and
    # import see no module) to check the error a user without it gets.
    monkeypatch.setitem(sys.modules, "capytaine", None)
    assert not capytaine_available()
    with pytest.raises(ImportError, match="capytaine"):
        capytaine_hydrodynamic_table(fd.Hull.box(10.0, 4.0, 2.0), [1.0])


@pytest.mark.slow
def test_capytaine_table_of_a_box_barge() -> None:
    """A Capytaine table for a box barge is accepted by HydrodynamicTable and is plausible.

    Plausibility only (the referenced checks are in tests/validation/test_capytaine.py): at the
    HIGH-frequency limit, which is the limit of the strip estimate's heave coefficient, the 3-D
    heave added mass lies below the 2-D strip value (3-D relief at the ends) and above a third
    of it. (At a low frequency such as 0.5 rad/s the heave added mass of a flat barge is larger
    than its infinite-frequency value, so that comparison would not hold.)
    """
    hull = fd.Hull.box(40.0, 10.0, 4.0)
    table = capytaine_hydrodynamic_table(hull, [1.0, 2.0], omega=math.inf)
    assert table.drafts == [1.0, 2.0]
    strip = _core.box_added_mass_estimate(length=40.0, breadth=10.0, draft=2.0)
    assert strip[2, 2] / 3 < table.added_mass(2.0)[2, 2] < strip[2, 2]
