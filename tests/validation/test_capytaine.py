"""The Capytaine helper (floatdock.hydrodynamics) against published values, and the box estimate.

References and tolerances:

- Floating hemisphere of radius a in deep water, added mass in units of its displaced mass
  M = (2/3)πρa³ (Hulme 1982, "The wave forces acting on a floating hemisphere undergoing forced
  periodic oscillations", J. Fluid Mech. 121, 443–463, Tables 1 and 2, long- and short-wave
  limits):
  heave μ33(ω→0) = 0.8310, μ33(ω→∞) = 0.5; surge μ11(ω→0) = 0.5, μ11(ω→∞) = 0.2732.
  Two of them are closed form: at ω→∞ (φ = 0 on the free surface) the heave potential of the
  hemisphere is the odd half of a sphere translating vertically in unbounded fluid, and at ω→0
  (rigid lid, ∂φ/∂z = 0) the surge potential is the even half of a sphere translating
  sideways; either way half the sphere's added mass ½ρ(4/3)πa³, i.e. 0.5 M (Lamb 1932,
  Hydrodynamics, §92). The damping is zero in both limits.
  Tolerance from a mesh-convergence study (UV spheres with n_lat × 2n_lat facets, the
  equator a ring of vertices; direct BIE; the figures below were observed while choosing the
  meshes and are not asserted): the discretisation error falls as n⁻² (μ33(0) = 0.8006,
  0.8174, 0.8235, 0.8279 for n = 8, 12, 16, 24, errors 3.7, 1.6, 0.9, 0.4 %; likewise the
  three others, μ11(∞) from above: 0.2826, 0.2784, 0.2765, 0.2749). So each value must
  approach its reference monotonically from n = 12 to 16, the n = 16 value alone must be
  within 2 % (observed ≤ 1.3 %), and the order-2 Richardson extrapolation of n = 12 and 16
  within 1 % (observed 0.8314, 0.5000, 0.5002, 0.2740: ≤ 0.3 %).
- The reference point: a box is symmetric fore and aft about its midship, so about the
  midship point A35 = A26 = 0 and about the origin (the aft end) A35 = −(L/2) A33 and
  A26 = +(L/2) A22 (heave velocity w − q x, sway v + r x at x = L/2); the same for the
  damping. A box shifted by d in the body frame has, about the same origin, the matrices of
  the first box moved by the rigid transformation M_O = Hᵀ M H with H = [[I, −S(d)], [0, I]]
  (Fossen 2011, §3.3): the same panels, translated, so to solver rounding (1e-6 of the
  largest entry).
- The comparison of the box ESTIMATE with Capytaine for FD150 (the 150 × 40 m box, and the
  U-section hull) is printed for information only (run pytest with -s to see it); only the
  mesh convergence of the default panel size is asserted (test_default_panel_size_is_converged).
"""

from __future__ import annotations

import math
import time
from pathlib import Path

import numpy as np
import pytest

import floatdock as fd
from floatdock import _core, hydrodynamics
from floatdock.hydrodynamics import (
    capytaine_hydrodynamic_table,
    capytaine_matrices,
    default_panel_size,
    matrix_about_origin,
)

REPO = Path(__file__).resolve().parents[2]
RHO = 1025.0

# Hulme (1982), in units of the displaced mass (2/3)πρa³
HULME_HEAVE_ZERO, HULME_HEAVE_INFINITE = 0.8310, 0.5
HULME_SURGE_ZERO, HULME_SURGE_INFINITE = 0.5, 0.2732


def sphere_hull(radius: float, n_lat: int) -> fd.Hull:
    """A UV sphere of n_lat latitude bands × 2 n_lat meridians, keel at z = 0, aft at x = 0.

    Vertices lie on the sphere (an inscribed polyhedron); n_lat is even so that the equator
    (z = radius, the waterline at draught = radius) is a ring of vertices.
    """
    n_lon = 2 * n_lat
    centre = np.array([radius, 0.0, radius])
    up = np.array([0.0, 0.0, radius])
    points = [centre + up]
    for k in range(1, n_lat):
        theta = math.pi * k / n_lat
        for j in range(n_lon):
            phi = 2 * math.pi * j / n_lon
            points.append(
                centre
                + radius
                * np.array(
                    [
                        math.sin(theta) * math.cos(phi),
                        math.sin(theta) * math.sin(phi),
                        math.cos(theta),
                    ]
                )
            )
    points.append(centre - up)
    bottom = len(points) - 1

    def ring(k: int, j: int) -> int:
        return 1 + (k - 1) * n_lon + j % n_lon

    triangles = [(0, ring(1, j), ring(1, j + 1)) for j in range(n_lon)]
    for k in range(1, n_lat - 1):
        for j in range(n_lon):
            triangles.append((ring(k, j), ring(k + 1, j), ring(k + 1, j + 1)))
            triangles.append((ring(k, j), ring(k + 1, j + 1), ring(k, j + 1)))
    triangles += [(ring(n_lat - 1, j), bottom, ring(n_lat - 1, j + 1)) for j in range(n_lon)]
    return fd.Hull(np.array(points), np.array(triangles, dtype=np.int64))


@pytest.mark.slow
def test_hemisphere_against_hulme() -> None:
    radius = 1.0
    mass = 2.0 / 3.0 * math.pi * RHO * radius**3
    values = {}
    for n_lat in (12, 16):
        hull = sphere_hull(radius, n_lat)
        for omega in (0.0, math.inf):
            table = capytaine_hydrodynamic_table(
                hull, [radius], omega=omega, rho=RHO, panel_size=math.inf
            )
            a, b = table.evaluate(radius)
            np.testing.assert_array_equal(b, np.zeros((6, 6)))  # no radiation at the limits
            values[n_lat, omega, "heave"] = a[2, 2] / mass
            values[n_lat, omega, "surge"] = a[0, 0] / mass
            assert a[1, 1] == pytest.approx(a[0, 0], rel=1e-4)  # symmetric under 90° rotation
    references = {
        (0.0, "heave"): HULME_HEAVE_ZERO,
        (math.inf, "heave"): HULME_HEAVE_INFINITE,
        (0.0, "surge"): HULME_SURGE_ZERO,
        (math.inf, "surge"): HULME_SURGE_INFINITE,
    }
    factor = 12.0**2 / (16.0**2 - 12.0**2)  # Richardson, order 2, n = 12 → 16
    for (omega, dof), reference in references.items():
        coarse, fine = values[12, omega, dof], values[16, omega, dof]
        extrapolated = fine + (fine - coarse) * factor
        print(
            f"hemisphere {dof} ω={omega:g}: n=12 {coarse:.4f}, n=16 {fine:.4f}, "
            f"extrapolated {extrapolated:.4f}, Hulme {reference:.4f}"
        )
        assert abs(fine - reference) < abs(coarse - reference)
        assert fine == pytest.approx(reference, rel=0.02)
        assert extrapolated == pytest.approx(reference, rel=0.01)


def test_matrices_are_about_the_body_origin() -> None:
    length, breadth, depth, draft = 30.0, 10.0, 6.0, 3.0
    hull = fd.Hull.box(length, breadth, depth)
    table = capytaine_hydrodynamic_table(hull, [draft], omega=0.8, panel_size=2.0)
    a, b = table.evaluate(draft)
    assert b[2, 2] > 0.0  # a finite frequency radiates
    for m in (a, b):
        scale = np.abs(m).max()
        assert m[2, 4] == pytest.approx(-length / 2 * m[2, 2], abs=1e-6 * scale)
        assert m[1, 5] == pytest.approx(length / 2 * m[1, 1], abs=1e-6 * scale)
        # port–starboard symmetry: no coupling of (surge, heave, pitch) with (sway, roll, yaw)
        for i in (0, 2, 4):
            for j in (1, 3, 5):
                assert m[i, j] == pytest.approx(0.0, abs=1e-6 * scale)
    shift = np.array([7.0, 3.0, 0.0])
    shifted_hull = fd.Hull(hull.vertices + shift, hull.triangles)
    shifted = capytaine_hydrodynamic_table(shifted_hull, [draft], omega=0.8, panel_size=2.0)
    for moved, original in (
        (shifted.added_mass(draft), a),
        (shifted.linear_damping(draft), b),
    ):
        np.testing.assert_allclose(
            moved, matrix_about_origin(original, shift), atol=1e-6 * np.abs(moved).max()
        )


@pytest.mark.slow
def test_default_panel_size_is_converged() -> None:
    """The heave added mass of the 150 × 40 m box at 2.7 m with the default panels (3.75 m).

    Observed while choosing the default (panels of 10, 5, 3.75, 2.5 m): A33 = 1.7776e8,
    1.7665e8, 1.7627e8, 1.7598e8 kg at ω = 0.3 rad/s and 1.0459e8, 0.9996e8, 0.9892e8,
    0.9795e8 kg at ω → ∞ — first order (the flat bottom's edges), so the default's error is
    about (A(3.75) − A(2.5)) · 3.75 / 1.25; it must stay below 1 % at ω = 0.3 rad/s
    (observed 0.5 %) and 4 % at ω → ∞ (observed 3 %).
    """
    hull = fd.Hull.box(150.0, 40.0, 16.0)
    assert default_panel_size(hull) == 3.75
    for omega, tolerance in ((0.3, 0.01), (math.inf, 0.04)):
        a = {
            size: capytaine_matrices(hull, 2.7, omega=omega, panel_size=size)[0][2, 2]
            for size in (3.75, 2.5)
        }
        error = abs(a[3.75] - a[2.5]) * 3.75 / 1.25
        assert error < tolerance * a[2.5]


def test_negative_added_mass_is_refused(monkeypatch: pytest.MonkeyPatch) -> None:
    """A resonant result (negative diagonal) is an error naming the draught and the DOF."""

    def resonant(hull: object, draft: float, **kwargs: object) -> tuple:
        a = np.eye(6) * 1e6
        a[2, 2] = -3.9e8 if draft > 5.0 else 1e8
        return a, np.eye(6), "stand-in"

    monkeypatch.setattr(hydrodynamics, "capytaine_matrices", resonant)
    table = capytaine_hydrodynamic_table(fd.Hull.box(150.0, 40.0, 16.0), [2.7, 4.0])
    assert table.drafts == [2.7, 4.0]
    with pytest.raises(ValueError, match=r"draught 6 m .* \(heave, heave\) is -3.9e\+08 < 0"):
        capytaine_hydrodynamic_table(fd.Hull.box(150.0, 40.0, 16.0), [2.7, 6.0])


@pytest.mark.slow
def test_box_estimate_versus_capytaine() -> None:
    """Print the box ESTIMATE / Capytaine ratios for FD150 (information for the closing note).

    Rows: the 150 × 40 × 16 m box and FD150's U-section hull (pontoon deck at 4.5 m, walls
    4 m wide), at ω = 0.3 rad/s and ω → ∞, about the body origin. The U-section's deck is
    submerged from 4.5 m: the water between the walls then makes the finite-frequency heave
    and pitch added mass resonant (negative values are shown as they come). For scale, the
    rigid-lid (ω = 0) heave added mass of that water layer of depth h by lubrication theory
    (1-D flow along the channel, pressure zero at the open ends): ρ B L³ / (12 h) with
    B = 32 m, L = 150 m.
    """
    drafts = [2.7, 6.0, 8.4, 13.0]
    hulls = {
        "box": fd.Hull.box(150.0, 40.0, 16.0),
        "u_dock": fd.load_dock(REPO / "data" / "docks" / "fd150.toml").hull(),
    }
    start = time.perf_counter()
    lines = [
        f"{'hull':7} {'ω rad/s':>8} {'T m':>5} {'panels':>6} "
        f"{'A33 cpt kg':>11} {'est/cpt':>7} {'A33/Δ':>6} "
        f"{'A44 cpt kg·m²':>13} {'est/cpt':>7} {'A55 cpt kg·m²':>13} {'est/cpt':>7} "
        f"{'B33 cpt N·s/m':>13}",
    ]
    for name, hull in hulls.items():
        for omega in (0.3, math.inf):
            for draft in drafts:
                a, b, description = capytaine_matrices(hull, draft, omega=omega)
                assert np.all(np.isfinite(a)) and np.all(np.isfinite(b))
                estimate = _core.box_added_mass_estimate(length=150.0, breadth=40.0, draft=draft)
                panels = int(description.rsplit(", ", 1)[1].split()[0])
                displacement = RHO * 150.0 * 40.0 * draft  # of the full box
                lines.append(
                    f"{name:7} {omega:8g} {draft:5g} {panels:6d} {a[2, 2]:11.3e} "
                    f"{estimate[2, 2] / a[2, 2]:7.2f} {a[2, 2] / displacement:6.2f} "
                    f"{a[3, 3]:13.3e} {estimate[3, 3] / a[3, 3]:7.2f} "
                    f"{a[4, 4]:13.3e} {estimate[4, 4] / a[4, 4]:7.2f} {b[2, 2]:13.3e}"
                )
    squeeze = capytaine_matrices(hulls["u_dock"], 5.0, omega=0.0)[0][2, 2]
    lubrication = RHO * 32.0 * 150.0**3 / (12 * 0.5)
    lines.append(
        f"u_dock at 5 m, ω = 0: A33 = {squeeze:.3e} kg; lubrication ρBL³/(12h), h = 0.5 m: "
        f"{lubrication:.3e} kg (ratio {squeeze / lubrication:.3f})"
    )
    header = (
        "\nFD150: box ESTIMATE vs Capytaine, about the body origin (default panels "
        f"{default_panel_size(hulls['box']):g} m; {time.perf_counter() - start:.1f} s)"
    )
    print("\n".join([header, *lines]))


def test_write_capytaine_table_for_a_model_file(tmp_path: Path) -> None:
    """The written file, referenced from a dock file, loads back as the computed table."""
    dock_text = (REPO / "data" / "docks" / "fd150.toml").read_text().split("\n[hydrodynamics]")[0]
    (tmp_path / "fd150.toml").write_text(dock_text)
    options = {"drafts": [2.7, 4.0], "omega": math.inf, "panel_size": 10.0}
    table = hydrodynamics.write_capytaine_table(
        tmp_path / "fd150.toml", tmp_path / "fd150_hydrodynamics.nc", **options
    )
    hydrodynamics.write_capytaine_table(
        tmp_path / "fd150.toml", tmp_path / "fragment.toml", **options
    )
    by_file = tmp_path / "by_file.toml"
    by_file.write_text(
        dock_text + '\n[hydrodynamics]\nsource = "file"\nfile = "fd150_hydrodynamics.nc"\n'
    )
    inline = tmp_path / "inline.toml"
    inline.write_text(dock_text + "\n" + (tmp_path / "fragment.toml").read_text())
    for path, rtol in ((by_file, 0.0), (inline, 5e-8)):  # netCDF exact; TOML 8 figures
        loaded = fd.load_dock(path).hydrodynamics
        assert loaded is not None
        assert loaded.drafts == table.drafts
        np.testing.assert_allclose(loaded.added_mass_table, table.added_mass_table, rtol=rtol)
    with pytest.raises(ValueError, match=r"expected a \.nc or \.toml"):
        hydrodynamics.write_capytaine_table(tmp_path / "fd150.toml", tmp_path / "x.csv", [2.7])
