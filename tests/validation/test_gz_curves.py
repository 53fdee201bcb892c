"""GZ and KN curves of a box barge (docs/validation.md, "GZ curves").

References:
- the wall-sided formula GZ = sin φ (GM + ½ BM tan² φ) (e.g. Rawson & Tupper, Basic Ship
  Theory, §4; Biran, Ship Hydrostatics and Stability, §6), valid while the water plane cuts
  both vertical sides of the section (neither the deck edge immersed nor the bilge emerged);
- beyond it, exact 2-D polygon clipping of the prismatic section, written here: the rectangle
  |y| ≤ B/2, 0 ≤ z ≤ D is rotated by the heel, clipped by the water line Z ≤ 0
  (Sutherland–Hodgman), and the water line's height found by bisection so that the clipped
  area is B·T (the displacement of the upright draught T). A box with G at mid-length floats
  at zero trim at every heel (fore–aft symmetry), so the 3-D problem is this 2-D one;
- navaltoolbox (PyPI, `StabilityCalculator.gz_curve`) on the same box, mass and KG.

Frames (docs/conventions.md): heel φ about +x, + = starboard down; E is the earth frame with its
origin on the water plane above the body origin (the keel K on the centreline). GZ = Y_G − Y_B
in E (> 0 restores), KN = −Y_B = GZ + KG sin φ (TCG = 0), draught = the body z where the water
meets the centreline.

navaltoolbox mapping (read from its source, rust/src/stability/calculator.rs and
mesh/transform.rs, v0.9): the hull is rotated about the pivot (x_mid, y_mid, T) of its bounding
box by R_y(trim) R_x(heel) (heel + = starboard down, trim + = bow down — floatdock's), the water
is the plane z = T, and GZ = G_y − B_y in that frame: the same definitions as floatdock, and its
"draft" is the pivot height, i.e. the same mid-ship centreline mark reading.
"""

from __future__ import annotations

import math

import navaltoolbox as nt
import numpy as np
import pytest

import floatdock as fd

RHO = 1025.0


def _clip_below(polygon: np.ndarray) -> np.ndarray:
    """Sutherland–Hodgman: the part of a polygon (rows (Y, Z)) with Z ≤ 0."""
    out = []
    for i in range(len(polygon)):
        p, q = polygon[i], polygon[(i + 1) % len(polygon)]
        if p[1] <= 0.0:
            out.append(p)
        if (p[1] <= 0.0) != (q[1] <= 0.0):
            out.append(p + p[1] / (p[1] - q[1]) * (q - p))
    return np.array(out).reshape(-1, 2)


def _area_centroid(polygon: np.ndarray) -> tuple[float, float, float]:
    """Shoelace area and centroid of a simple counter-clockwise polygon."""
    if len(polygon) < 3:
        return 0.0, 0.0, 0.0
    y, z = polygon[:, 0], polygon[:, 1]
    y1, z1 = np.roll(y, -1), np.roll(z, -1)
    cross = y * z1 - y1 * z
    area = cross.sum() / 2
    if area == 0.0:
        return 0.0, 0.0, 0.0
    return area, ((y + y1) * cross).sum() / (6 * area), ((z + z1) * cross).sum() / (6 * area)


def section_reference(
    breadth: float, depth: float, draft: float, kg: float, heel: float
) -> tuple[float, float, float]:
    """(GZ, KN, draught) of the prismatic box section at `heel` (deg), exact."""
    c, s = math.cos(math.radians(heel)), math.sin(math.radians(heel))
    rectangle = np.array(
        [(-breadth / 2, 0.0), (breadth / 2, 0.0), (breadth / 2, depth), (-breadth / 2, depth)]
    )
    earth = np.column_stack(
        [rectangle[:, 0] * c - rectangle[:, 1] * s, rectangle[:, 0] * s + rectangle[:, 1] * c]
    )
    target = breadth * draft
    # z0 = earth height of K; the submerged area falls from B·D to 0 as z0 goes lo → hi.
    lo, hi = -earth[:, 1].max(), -earth[:, 1].min()
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if _area_centroid(_clip_below(earth + np.array([0.0, mid])))[0] > target:
            lo = mid
        else:
            hi = mid
        if hi - lo <= 1e-15 * depth:
            break
    z0 = 0.5 * (lo + hi)
    area, y_b, _ = _area_centroid(_clip_below(earth + np.array([0.0, z0])))
    assert area == pytest.approx(target, rel=1e-13)
    return -kg * s - y_b, -y_b, -z0 / c


def _critical_heels(breadth: float, depth: float, draft: float) -> tuple[float, float]:
    """Deck-edge immersion and bilge emergence angles of the upright box (deg)."""
    deck = math.degrees(math.atan((depth - draft) / (breadth / 2)))
    bilge = math.degrees(math.atan(draft / (breadth / 2)))
    return deck, bilge


CASES = [
    # (length, breadth, depth, draft, KG): bilge emerges first, deck edge first, half depth.
    (150.0, 40.0, 16.0, 6.0, 8.0),
    (150.0, 40.0, 16.0, 10.0, 9.0),
    (150.0, 40.0, 16.0, 8.0, 8.0),
    (100.0, 20.0, 10.0, 3.0, 4.0),
]


@pytest.mark.parametrize(("length", "breadth", "depth", "draft", "kg"), CASES)
def test_wall_sided_formula(
    length: float, breadth: float, depth: float, draft: float, kg: float
) -> None:
    """The wall-sided formula below deck-edge immersion and bilge emergence (rel 1e-9).

    GZ = sin φ (GM + ½ BM tan² φ), BM = B²/(12T), GM = T/2 + BM − KG, with the draught
    unchanged (∇ = LBT while wall-sided). The formula is exact for the wall-sided box and
    floatdock's geometry is exact, so only round-off remains.
    """
    limit = min(_critical_heels(breadth, depth, draft))
    heels = [h for h in (0.5, 1.0, 2.0, 5.0, 8.0, 10.0, 12.0, 15.0) if h < limit - 0.1]
    heels += [-h for h in heels]
    hull = fd.Hull.box(length, breadth, depth)
    curve = fd.gz_curve(hull, RHO * length * breadth * draft, [length / 2, 0.0, kg], heels)
    assert curve.converged.all()
    bm = breadth**2 / (12 * draft)
    gm = draft / 2 + bm - kg
    phi = np.radians(curve.heel)
    np.testing.assert_allclose(curve.heel, heels, rtol=0, atol=0)
    np.testing.assert_allclose(curve.gz, np.sin(phi) * (gm + 0.5 * bm * np.tan(phi) ** 2),
                               rtol=1e-9)
    np.testing.assert_allclose(curve.kn, curve.gz + kg * np.sin(phi), rtol=1e-9)
    np.testing.assert_allclose(curve.draft, draft, rtol=1e-9)
    np.testing.assert_allclose(curve.trim, 0.0, atol=1e-9)


HEELS_TO_80 = [0.0, 2.0, 5.0, 10.0, 15.0, 16.7, 20.0, 25.0, 26.6, 30.0, 35.0, 40.0, 45.0,
               50.0, 55.0, 60.0, 65.0, 70.0, 75.0, 80.0]


@pytest.mark.parametrize("free_trim", [True, False])
@pytest.mark.parametrize(("length", "breadth", "depth", "draft", "kg"), CASES)
def test_section_clipping_to_80_degrees(
    length: float, breadth: float, depth: float, draft: float, kg: float, free_trim: bool
) -> None:
    """GZ, KN and draught at 0–80° (both signs) against the exact section clipping.

    Both are exact polygon geometry: the reference's bisection stops at 1e-15 D, floatdock's
    equilibrium at a volume tolerance of 1e-11; so 1e-8 relative, with an absolute floor of
    1e-8 × B for the levers near zero (0°, and where GZ changes sign).
    """
    heels = [-h for h in reversed(HEELS_TO_80[1:])] + HEELS_TO_80  # −80 … 80, ascending
    hull = fd.Hull.box(length, breadth, depth)
    curve = fd.gz_curve(hull, RHO * length * breadth * draft, [length / 2, 0.0, kg], heels,
                        free_trim=free_trim)
    assert curve.converged.all()
    ref = np.array([section_reference(breadth, depth, draft, kg, h) for h in heels])
    np.testing.assert_allclose(curve.gz, ref[:, 0], rtol=1e-8, atol=1e-8 * breadth)
    np.testing.assert_allclose(curve.kn, ref[:, 1], rtol=1e-8, atol=1e-8 * breadth)
    np.testing.assert_allclose(curve.draft, ref[:, 2], rtol=1e-8, atol=1e-8 * depth)
    np.testing.assert_allclose(curve.trim, 0.0, atol=1e-8)


def test_reference_reduces_to_the_wall_sided_formula() -> None:
    """Self-check of the polygon reference against the wall-sided formula (rel 1e-12)."""
    breadth, depth, draft, kg = 40.0, 16.0, 6.0, 8.0
    bm = breadth**2 / (12 * draft)
    for heel in (1.0, 5.0, 10.0, 16.0):
        phi = math.radians(heel)
        gz, kn, d = section_reference(breadth, depth, draft, kg, heel)
        assert gz == pytest.approx(
            math.sin(phi) * (draft / 2 + bm - kg + 0.5 * bm * math.tan(phi) ** 2), rel=1e-12
        )
        assert kn == pytest.approx(gz + kg * math.sin(phi), rel=1e-12)
        assert d == pytest.approx(draft, rel=1e-12)


def _navaltoolbox_curve(length, breadth, depth, draft, kg, heels):
    vessel = nt.Vessel(nt.Hull.from_box(length, breadth, depth))
    calculator = nt.StabilityCalculator(vessel, RHO)
    curve = calculator.gz_curve(RHO * length * breadth * draft, (length / 2, 0.0, kg),
                                [float(h) for h in heels])
    return np.array(curve.points())  # rows (heel, draft, trim, gz)


NT_CASES = [
    # The 150 × 40 × 16 box at T = 6 m to 45° (see below for beyond), and at T = 8 m to 60°.
    (150.0, 40.0, 16.0, 6.0, 8.0, [0, 5, 10, 15, 20, 25, 30, 35, 40, 45]),
    (150.0, 40.0, 16.0, 8.0, 8.0, [0, 5, 10, 15, 20, 25, 30, 35, 40, 45, 50, 55, 60]),
    (150.0, 40.0, 16.0, 10.0, 9.0, [0, 5, 10, 15, 20, 25, 30, 35, 40, 45]),
]


@pytest.mark.parametrize(("length", "breadth", "depth", "draft", "kg", "heels"), NT_CASES)
def test_against_navaltoolbox(length, breadth, depth, draft, kg, heels) -> None:
    """Against navaltoolbox `gz_curve` on the same box, mass and KG.

    navaltoolbox clips the mesh exactly too, but stops its draught search when the displaced
    volume is within 1e-4 ∇ of the target (`volume_tolerance = target_volume * 1e-4`). So:
    (1) at navaltoolbox's own draught, its GZ must equal the exact section reference at that
    draught to round-off (1e-9 relative), and its volume error must be inside 1e-4; (2) its GZ
    differs from the exact curve by at most what a 1e-4 ∇ volume error moves it,
    |∂GZ/∂∇| · 1e-4 ∇ (computed from the reference by central differences), plus 1e-9 m.
    Below deck-edge immersion and bilge emergence navaltoolbox's Newton step in draught is
    exact (∇ linear in T) and agreement is at round-off.

    Measured (navaltoolbox 0.9.3): wall-sided heels agree to ≤ 5e-15 m; beyond, GZ is low by
    1.0e-4–1.7e-4 m at 20–45° for T = 6 m and high by 1.1e-4–8.1e-4 m for T = 10 m (draughts
    off by ≤ 5.5e-4 m and ≤ 1.9e-3 m); T = 8 m (half depth) agrees to ≤ 7e-15 m to 60°.

    Known limitation (not floatdock's): navaltoolbox brackets the draught within ±20 % of the
    hull depth about the upright draught, so when the equilibrium mark reading moves further
    (T = 6 m beyond ~47°: 2.04 m at 50°, −0.66 m at 60°) it stops at the bracket (2.8 m) with
    a pose that displaces too much (+4.2 % at 50°, +13 % at 60°) and a GZ 0.15–0.40 m low at
    50–60°; those heels are not compared.
    """
    points = _navaltoolbox_curve(length, breadth, depth, draft, kg, heels)
    np.testing.assert_allclose(points[:, 0], heels)
    np.testing.assert_allclose(points[:, 2], 0.0, atol=1e-12)
    volume = length * breadth * draft
    for heel, nt_draft, _, nt_gz in points:
        gz, _, ref_draft = section_reference(breadth, depth, draft, kg, heel)
        # (1) navaltoolbox's geometry at its own draught: volume and GZ at that pose.
        c, s = math.cos(math.radians(heel)), math.sin(math.radians(heel))
        own = _area_centroid(_clip_below(np.array(
            [(yy * c - zz * s, yy * s + zz * c - nt_draft * c)
             for yy, zz in [(-breadth / 2, 0.0), (breadth / 2, 0.0), (breadth / 2, depth),
                            (-breadth / 2, depth)]])))
        assert abs(own[0] * length / volume - 1) <= 1e-4, heel
        assert nt_gz == pytest.approx(-kg * s - own[1], rel=1e-9, abs=1e-12), heel
        # (2) against the exact curve, within navaltoolbox's volume tolerance.
        step = 1e-3 * draft
        plus = section_reference(breadth, depth, draft + step, kg, heel)
        minus = section_reference(breadth, depth, draft - step, kg, heel)
        # d/d∇ = d/dT / (L B): ∇ = L B T.
        dgz_dv = (plus[0] - minus[0]) / (2 * step * length * breadth)
        ddraft_dv = (plus[2] - minus[2]) / (2 * step * length * breadth)
        assert abs(nt_gz - gz) <= abs(dgz_dv) * 1e-4 * volume + 1e-9, heel
        assert abs(nt_draft - ref_draft) <= abs(ddraft_dv) * 1e-4 * volume + 1e-9, heel


def test_against_floatdock_and_navaltoolbox_wall_sided() -> None:
    """In the wall-sided range all three (formula, floatdock, navaltoolbox) agree to 1e-12 m."""
    length, breadth, depth, draft, kg = 150.0, 40.0, 16.0, 6.0, 8.0
    heels = [0.0, 2.0, 5.0, 10.0, 15.0]
    points = _navaltoolbox_curve(length, breadth, depth, draft, kg, heels)
    curve = fd.gz_curve(fd.Hull.box(length, breadth, depth), RHO * length * breadth * draft,
                        [length / 2, 0.0, kg], heels)
    np.testing.assert_allclose(curve.gz, points[:, 3], rtol=0, atol=1e-12)
    np.testing.assert_allclose(curve.draft, points[:, 1], rtol=0, atol=1e-12)


def test_continuation_from_a_steep_heel_back_to_small_heels() -> None:
    """Heels in any order: jumping back from 80° to small heels still converges.

    Each must reach the exact section reference (same tolerance as above: 1e-8 relative,
    floor 1e-8 × B).
    """
    length, breadth, depth, draft, kg = 150.0, 40.0, 16.0, 6.0, 8.0
    heels = [80.0, -2.0, 2.0, 10.0]
    curve = fd.gz_curve(fd.Hull.box(length, breadth, depth), RHO * length * breadth * draft,
                        [length / 2, 0.0, kg], heels)
    ref = np.array([section_reference(breadth, depth, draft, kg, h) for h in heels])
    assert curve.converged.all(), curve
    np.testing.assert_allclose(curve.gz, ref[:, 0], rtol=1e-8, atol=1e-8 * breadth)
    np.testing.assert_allclose(curve.draft, ref[:, 2], rtol=1e-8, atol=1e-8 * depth)


def test_cross_curves_of_the_box() -> None:
    """`fd.cross_curves` against the exact section clipping (rel 1e-8, floor 1e-8 × B).

    KN with G on the keel and free trim, four displacements × heels 0–80°; tolerance as for
    the GZ curves above.
    """
    length, breadth, depth = 150.0, 40.0, 16.0
    drafts = [3.0, 6.0, 8.0, 10.0]
    heels = [0.0, 5.0, 10.0, 20.0, 30.0, 45.0, 60.0, 80.0]
    kn = fd.cross_curves(fd.Hull.box(length, breadth, depth),
                         [RHO * length * breadth * t for t in drafts], heels, lcg=length / 2,
                         rho=RHO)
    ref = [[section_reference(breadth, depth, t, 0.0, h)[1] for h in heels] for t in drafts]
    np.testing.assert_allclose(kn, ref, rtol=1e-8, atol=1e-8 * breadth)
