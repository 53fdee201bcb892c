"""The hydrostatics binding surface: arguments, units at the boundary, errors and statuses."""

from __future__ import annotations

import math

import numpy as np
import pytest

import floatdock as fd


@pytest.fixture
def box() -> fd.Hull:
    return fd.Hull.box(100.0, 20.0, 10.0)


def test_degrees_at_the_boundary(box: fd.Hull) -> None:
    """A 1° trim moves the fore mark by L tan(1°) relative to the aft one (closed form)."""
    h = fd.hydrostatics(box, 4.0, trim=1.0)
    assert h.draft_fwd - h.draft_aft == pytest.approx(100.0 * math.tan(math.radians(1.0)))
    assert h.draft_mid == pytest.approx(4.0)


def test_sections_and_hull_give_the_same_result(box: fd.Hull) -> None:
    sections = fd.HullSections(box, [25.0, 50.0, 75.0])
    assert sections.num_slabs == 4
    a = fd.hydrostatics(box, 3.0, heel=2.0, trim=0.3)
    b = fd.hydrostatics(sections, 3.0, heel=2.0, trim=0.3)
    assert b.volume == pytest.approx(a.volume, rel=1e-12)
    np.testing.assert_allclose(b.cob, a.cob, rtol=1e-11)
    assert sum(b.slab_volume) == pytest.approx(b.volume, rel=1e-12)


def test_station_offsets_size_is_checked(box: fd.Hull) -> None:
    sections = fd.HullSections(box, [50.0])
    with pytest.raises(ValueError, match="station offsets: 2 values for 3 stations"):
        fd.hydrostatics(sections, 3.0, station_offsets=np.zeros(2))


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"draft": float("nan")}, "draft"),
        ({"draft": 3.0, "heel": 90.0}, "heel"),
        ({"draft": 3.0, "trim": float("inf")}, "trim"),
        ({"draft": 3.0, "rho": -1.0}, "rho"),
    ],
)
def test_bad_hydrostatics_arguments(box: fd.Hull, kwargs: dict, match: str) -> None:
    with pytest.raises(fd.InputError, match=match):
        fd.hydrostatics(box, **kwargs)


def test_equilibrium_reports_sinking_as_a_status(box: fd.Hull) -> None:
    result = fd.equilibrium(box, 1025.0 * 100 * 20 * 10 * 1.5, [50.0, 0.0, 5.0])
    assert result.status == "sinks"
    assert not result.converged
    assert "displaces less than the mass" in result.message


def test_equilibrium_bad_input(box: fd.Hull) -> None:
    with pytest.raises(fd.InputError, match="mass"):
        fd.equilibrium(box, -5.0, [50.0, 0.0, 5.0])
    with pytest.raises(fd.InputError, match="cog"):
        fd.equilibrium(box, 1e6, [50.0, float("nan"), 5.0])


def test_equilibrium_result_in_degrees(box: fd.Hull) -> None:
    result = fd.equilibrium(box, 1025.0 * 100 * 20 * 4, [50.0, 0.2, 5.0])
    assert result.converged
    assert result.heel < 0.0  # weight to port: port side (+y) down is negative heel
    assert abs(result.heel) < 5.0  # degrees, not radians
    assert "converged" in repr(result)


def test_gz_curve_arrays(box: fd.Hull) -> None:
    curve = fd.gz_curve(box, 1025.0 * 100 * 20 * 4, [50.0, 0.0, 5.0], [0, 10, 20])
    assert curve.gz.shape == (3,)
    assert curve.converged.all()
    np.testing.assert_array_equal(curve.heel, [0.0, 10.0, 20.0])
    with pytest.raises(fd.InputError, match="heel"):
        fd.gz_curve(box, 1e6, [50, 0, 5], [95.0])


def test_curves_of_form_and_cross_curves(box: fd.Hull) -> None:
    table = fd.curves_of_form(box, [2.0, 4.0])
    np.testing.assert_allclose(table["volume"], [4000.0, 8000.0], rtol=1e-12)
    np.testing.assert_allclose(table["tpc"], 1025.0 * 2000.0 / 100.0, rtol=1e-12)
    kn = fd.cross_curves(box, [4.1e6, 8.2e6], [0.0, 10.0], lcg=50.0)
    assert kn.shape == (2, 2)
    np.testing.assert_allclose(kn[:, 0], 0.0, atol=1e-9)
    assert np.isnan(fd.cross_curves(box, [1e9], [10.0], lcg=50.0)).all()  # sinks
