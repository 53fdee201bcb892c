"""Box barge and U-section closed forms through the Python API.

docs/validation.md, "Box barge hydrostatics" and "Dock U-section".

Reference: closed forms of the rectangular box and of the dock's U-section, derived here.
Frames and signs as in docs/conventions.md: body origin at the keel at the aft end on the
centreline, x forward, y to port, z up; heel φ about +x (+ = starboard down), trim θ about +y
(+ = bow down), R_EB = R_y(θ) R_x(φ); the draught T is the mark reading at x = L/2, y = 0, so
the body point (L/2, 0, T) lies on the water plane.

Wall-sided box (L × B × D) at (T, φ, θ)
---------------------------------------
The water plane has the body-frame normal n = R_EBᵀ e_z = (−sin θ, sin φ cos θ, cos φ cos θ)
and passes through (L/2, 0, T), so the water surface over the bottom is the linear function

    z_w(x, y) = T + a (x − L/2) + b y,     a = tan θ / cos φ,   b = −tan φ.

While it cuts the four vertical sides only ("wall-sided": 0 < z_w < D at the four corners) the
submerged body is {0 ≤ z ≤ z_w(x, y)} over the rectangle, and integrating over the rectangle
(∫x dA and ∫y dA about its centre vanish, ∫(x − L/2)² dA = B L³/12, ∫y² dA = L B³/12):

    ∇ = L B T                                           (independent of φ, θ)
    x_B = L/2 + a L²/(12 T),   y_B = b B²/(12 T),
    z_B = KB = ∫ z_w²/2 dA / ∇ = T/2 + (a² L² + b² B²)/(24 T).

The waterplane is the image of the rectangle under (x, y) ↦ (X, Y) = horizontal part of
R_EB (x, y, z_w(x, y)). Its Jacobian, from R_EB (1, 0, a) = (1/cos θ, −tan θ tan φ, 0) and
R_EB (0, 1, b) = (0, 1/cos φ, 0), is J = [[1/cos θ, 0], [−tan θ tan φ, 1/cos φ]], so with
u = x − L/2, v = y (the centre of flotation is the image of the rectangle's centre, body
(L/2, 0)):

    A_wp = L B det J = L B / (cos φ cos θ),
    I_T = ∫ (Y − Ȳ)² dA = det J · (J21² B L³/12 + J22² L B³/12),
    I_L = ∫ (X − X̄)² dA = det J · J11² B L³/12,
    I_TL = ∫ (X − X̄)(Y − Ȳ) dA = det J · J11 J21 B L³/12,
    BM_T = I_T/∇, BM_L = I_L/∇, KM = KB + BM, draft marks T ∓ a L/2 at x = 0, L.

Upright these are the textbook ∇ = LBT, KB = T/2, BM_T = B²/(12T), BM_L = L²/(12T),
A_wp = LB.

Buoyancy stiffness about the body origin O (E axes; Faltinsen 1990, §2.3, extended to a
reference point off the waterplane). For a small motion δt, ω of the body, the submerged
region is carried with the body and loses the slice −∫ δw dA through the waterplane, with
δw = δt_z + ω_x (Y − Y_O) − ω_y (X − X_O) the vertical motion of the waterplane points. The
buoyancy ρg∇ e_z at B has moments M_x = ρg ∫ (y − y_O) dV, M_y = −ρg ∫ (x − x_O) dV about O;
differentiating (Reynolds transport) gives, with (X_B, Y_B, Z_B) = R_EB x_B and
(X_F, Y_F) = horizontal part of R_EB (L/2, 0, T), both relative to O:

    C33 = ρg A_wp,              C34 = ρg A_wp Y_F,           C35 = −ρg A_wp X_F,
    C44 = ρg (∇ Z_B + I_T + A_wp Y_F²),     C55 = ρg (∇ Z_B + I_L + A_wp X_F²),
    C45 = −ρg (I_TL + A_wp X_F Y_F),        C46 = −ρg ∇ X_B,   C56 = −ρg ∇ Y_B.

Upright: C44 = ρg (∇ T/2 + L B³/12) = ρg ∇ KM_T, C55 = ρg (∇ T/2 + B L³/3).

U-section (FD150 form): below the pontoon deck (T ≤ D_p) the box above; above it the
waterplane is the two wall strips y ∈ ±[B/2 − w, B/2]: A_wp = 2 w L, I_T = 2 L (b³ − a³)/3
(a = B/2 − w, b = B/2), I_L = 2 w L³/12, ∇ = L (B D_p + 2 w (T − D_p)),
KB = (B D_p²/2 + w (T² − D_p²)) / (B D_p + 2 w (T − D_p)).

Tolerance: the geometry is exact (flat faces, straight waterlines) and the formulas are exact,
so only floating-point round-off separates them: 1e-9 relative (absolute 1e-9 × L for
quantities that vanish), as docs/validation.md asks. Equilibria are solved by floatdock to a volume
tolerance of 1e-11 and a lever tolerance of 1e-10 L, well inside that.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import floatdock as fd

RHO = 1025.0
G = 9.80665
REL = 1e-9


def _rotation(heel: float, trim: float) -> np.ndarray:
    """R_EB = R_y(trim) R_x(heel), angles in degrees (docs/conventions.md)."""
    p, t = math.radians(heel), math.radians(trim)
    rx = np.array([[1, 0, 0], [0, math.cos(p), -math.sin(p)], [0, math.sin(p), math.cos(p)]])
    ry = np.array([[math.cos(t), 0, math.sin(t)], [0, 1, 0], [-math.sin(t), 0, math.cos(t)]])
    return ry @ rx


def _wall_sided_box(
    length: float, breadth: float, depth: float, draft: float, heel: float, trim: float
) -> dict[str, object]:
    """The module docstring's closed forms of a wall-sided box at (draft, heel, trim)."""
    p, t = math.radians(heel), math.radians(trim)
    a, b = math.tan(t) / math.cos(p), -math.tan(p)
    corners = [
        draft + a * (x - length / 2) + b * y
        for x in (0.0, length)
        for y in (-breadth / 2, breadth / 2)
    ]
    assert 0.0 < min(corners) and max(corners) < depth, "pose outside the wall-sided range"
    volume = length * breadth * draft
    cob = np.array(
        [
            length / 2 + a * length**2 / (12 * draft),
            b * breadth**2 / (12 * draft),
            draft / 2 + (a**2 * length**2 + b**2 * breadth**2) / (24 * draft),
        ]
    )
    j11, j21, j22 = 1 / math.cos(t), -math.tan(t) * math.tan(p), 1 / math.cos(p)
    det = j11 * j22
    area = length * breadth * det
    i_t = det * (j21**2 * breadth * length**3 / 12 + j22**2 * length * breadth**3 / 12)
    i_l = det * j11**2 * breadth * length**3 / 12
    i_tl = det * j11 * j21 * breadth * length**3 / 12
    rotation = _rotation(heel, trim)
    x_f, y_f, _ = rotation @ np.array([length / 2, 0.0, draft])
    x_b, y_b, z_b = rotation @ cob
    rg = RHO * G
    stiffness = {
        (2, 2): rg * area,
        (2, 3): rg * area * y_f,
        (2, 4): -rg * area * x_f,
        (3, 3): rg * (volume * z_b + i_t + area * y_f**2),
        (4, 4): rg * (volume * z_b + i_l + area * x_f**2),
        (3, 4): -rg * (i_tl + area * x_f * y_f),
        (3, 5): -rg * volume * x_b,
        (4, 5): -rg * volume * y_b,
    }
    return {
        "volume": volume,
        "cob": cob,
        "kb": cob[2],
        "waterplane_area": area,
        "cof": np.array([length / 2, 0.0]),
        "i_t": i_t,
        "i_l": i_l,
        "i_tl": i_tl,
        "bmt": i_t / volume,
        "bml": i_l / volume,
        "kmt": cob[2] + i_t / volume,
        "kml": cob[2] + i_l / volume,
        "draft_aft": draft - a * length / 2,
        "draft_fwd": draft + a * length / 2,
        "stiffness": stiffness,
    }


def _check_against(h: fd.HydrostaticProperties, ref: dict[str, object], length: float) -> None:
    scalars = ["volume", "kb", "waterplane_area", "i_t", "i_l", "bmt", "bml", "kmt", "kml"]
    scalars += ["draft_aft", "draft_fwd"]
    for name in scalars:
        assert getattr(h, name) == pytest.approx(ref[name], rel=REL), name
    assert h.i_tl == pytest.approx(ref["i_tl"], rel=REL, abs=REL * float(ref["i_l"]))
    assert h.displacement == pytest.approx(RHO * float(ref["volume"]), rel=REL)
    np.testing.assert_allclose(h.cob, ref["cob"], rtol=REL, atol=REL * length)
    np.testing.assert_allclose(h.cof, ref["cof"], rtol=REL, atol=REL * length)
    stiffness = np.asarray(h.stiffness)
    scale = np.abs(stiffness).max()
    for (i, j), value in ref["stiffness"].items():
        assert stiffness[i, j] == pytest.approx(value, rel=REL, abs=REL * scale), (i, j)
        # Heave, roll and pitch couple symmetrically; a vertical force has no yaw moment, so
        # the yaw row is zero while roll and pitch depend on yaw (C46, C56).
        transposed = 0.0 if j == 5 else value
        assert stiffness[j, i] == pytest.approx(transposed, rel=REL, abs=REL * scale), (j, i)


BOXES = [(150.0, 40.0, 16.0), (100.0, 20.0, 10.0), (3.75, 1.0, 0.4)]


@pytest.mark.parametrize(("length", "breadth", "depth"), BOXES)
@pytest.mark.parametrize("draft_fraction", [0.1, 0.375, 0.5, 0.9])
def test_upright_box(length: float, breadth: float, depth: float, draft_fraction: float) -> None:
    """Textbook upright box: ∇, KB, BM_T, BM_L, A_wp, C33, C35, C44, C55 (rel 1e-9)."""
    draft = draft_fraction * depth
    h = fd.hydrostatics(fd.Hull.box(length, breadth, depth), draft, rho=RHO, g=G)
    ref = _wall_sided_box(length, breadth, depth, draft, 0.0, 0.0)
    # The textbook forms, spelled out (the helper must reduce to them).
    assert ref["bmt"] == pytest.approx(breadth**2 / (12 * draft), rel=1e-14)
    assert ref["bml"] == pytest.approx(length**2 / (12 * draft), rel=1e-14)
    _check_against(h, ref, length)
    volume = length * breadth * draft
    stiffness = np.asarray(h.stiffness)
    assert stiffness[2, 2] == pytest.approx(RHO * G * length * breadth, rel=REL)
    assert stiffness[3, 3] == pytest.approx(
        RHO * G * (volume * draft / 2 + length * breadth**3 / 12), rel=REL
    )
    assert stiffness[4, 4] == pytest.approx(
        RHO * G * (volume * draft / 2 + breadth * length**3 / 3), rel=REL
    )
    assert stiffness[2, 4] == pytest.approx(-RHO * G * breadth * length**2 / 2, rel=REL)
    # Buoyancy only: no surge/sway rows, no restoring in yaw.
    scale = np.abs(stiffness).max()
    assert np.abs(stiffness[:2]).max() <= REL * scale
    assert np.abs(stiffness[:, :2]).max() <= REL * scale
    assert abs(stiffness[5, 5]) <= REL * scale


INCLINED = [
    # (draft, heel, trim): all wall-sided for the 150 × 40 × 16 box (checked by the helper).
    (6.0, 2.0, 0.5),
    (6.0, 5.0, 0.0),
    (6.0, 0.0, 1.0),
    (6.0, -10.0, 0.0),
    (6.0, 3.0, -1.0),
    (8.0, 12.0, 1.5),
    (10.0, -8.0, -1.0),
    (2.0, 1.0, 0.2),
]


@pytest.mark.parametrize(("draft", "heel", "trim"), INCLINED)
def test_inclined_wall_sided_box(draft: float, heel: float, trim: float) -> None:
    """Wall-sided closed forms at heel and trim (module docstring), rel 1e-9."""
    length, breadth, depth = 150.0, 40.0, 16.0
    hull = fd.Hull.box(length, breadth, depth)
    ref = _wall_sided_box(length, breadth, depth, draft, heel, trim)
    _check_against(fd.hydrostatics(hull, draft, heel, trim, rho=RHO, g=G), ref, length)
    # A sectioned hull sums its slabs to the same closed forms.
    sections = fd.HullSections(hull, [37.5, 75.0, 112.5])
    _check_against(fd.hydrostatics(sections, draft, heel, trim, rho=RHO, g=G), ref, length)


@pytest.mark.parametrize(("draft", "kg"), [(6.0, 8.0), (2.7, 6.0), (12.0, 14.0)])
def test_equilibrium_gm_of_upright_box(draft: float, kg: float) -> None:
    """Free-floating box with G on the centreline over mid-length (rel 1e-9).

    Draught T = m/(ρLB), no heel or trim, GM_T = T/2 + B²/(12T) − KG,
    GM_L = T/2 + L²/(12T) − KG.
    """
    length, breadth, depth = 150.0, 40.0, 16.0
    mass = RHO * length * breadth * draft
    e = fd.equilibrium(fd.Hull.box(length, breadth, depth), mass, [length / 2, 0.0, kg])
    assert e.converged, e.message
    assert e.draft == pytest.approx(draft, rel=REL)
    assert abs(e.heel) < 1e-9 and abs(e.trim) < 1e-9
    assert e.gm_t == pytest.approx(draft / 2 + breadth**2 / (12 * draft) - kg, rel=REL)
    assert e.gm_l == pytest.approx(draft / 2 + length**2 / (12 * draft) - kg, rel=REL)
    assert e.hydrostatics.volume == pytest.approx(length * breadth * draft, rel=REL)


def _real_root(coefficients: list[float]) -> float:
    roots = np.roots(coefficients)
    real = roots[np.abs(roots.imag) < 1e-12].real
    assert len(real) == 1
    return float(real[0])


@pytest.mark.parametrize("tcg", [0.5, -1.0, 3.0])
def test_equilibrium_heel_from_off_centre_weight(tcg: float) -> None:
    """Heel from an off-centre G: the wall-sided balance y_E(B) = y_E(G) (rel 1e-9).

    With y_B, z_B of the module docstring, TCG = −tan φ (GM_T + ½ BM_T tan² φ), a cubic in
    tan φ with one real root; the draught stays T because ∇ = LBT at any wall-sided heel.
    """
    length, breadth, depth, draft, kg = 150.0, 40.0, 16.0, 6.0, 8.0
    bmt = breadth**2 / (12 * draft)
    gmt = draft / 2 + bmt - kg
    heel = math.degrees(math.atan(_real_root([0.5 * bmt, 0.0, gmt, tcg])))
    e = fd.equilibrium(
        fd.Hull.box(length, breadth, depth),
        RHO * length * breadth * draft,
        [length / 2, tcg, kg],
    )
    assert e.converged, e.message
    assert e.heel == pytest.approx(heel, rel=REL)
    assert abs(e.trim) < 1e-9
    assert e.draft == pytest.approx(draft, rel=REL)


@pytest.mark.parametrize("lcg_offset", [1.0, -5.0, 10.0])
def test_equilibrium_trim_from_longitudinal_weight(lcg_offset: float) -> None:
    """Trim from G off mid-length: wall-sided balance x_E(B) = x_E(G) (rel 1e-9).

    LCG − L/2 = tan θ (GM_L + ½ BM_L tan² θ), a cubic in tan θ with one real root.
    """
    length, breadth, depth, draft, kg = 150.0, 40.0, 16.0, 6.0, 8.0
    bml = length**2 / (12 * draft)
    gml = draft / 2 + bml - kg
    trim = math.degrees(math.atan(_real_root([0.5 * bml, 0.0, gml, -lcg_offset])))
    e = fd.equilibrium(
        fd.Hull.box(length, breadth, depth),
        RHO * length * breadth * draft,
        [length / 2 + lcg_offset, 0.0, kg],
    )
    assert e.converged, e.message
    assert e.trim == pytest.approx(trim, rel=REL)
    assert abs(e.heel) < 1e-9
    assert e.draft == pytest.approx(draft, rel=REL)


def test_equilibrium_heel_and_trim_together() -> None:
    """Heel and trim together from both offsets (rel 1e-9 on the angles).

    The closed-form centre of buoyancy must lie straight below G in E: two equations in
    (φ, θ), solved here by Newton to 1e-14 L.
    """
    length, breadth, depth, draft = 150.0, 40.0, 16.0, 6.0
    cog = np.array([length / 2 + 6.0, -1.5, 9.0])

    def residual(angles: np.ndarray) -> np.ndarray:
        ref = _wall_sided_box(length, breadth, depth, draft, angles[0], angles[1])
        offset = _rotation(angles[0], angles[1]) @ (ref["cob"] - cog)
        return offset[:2]

    angles = np.zeros(2)
    for _ in range(30):
        r = residual(angles)
        step = 1e-6
        jac = np.column_stack(
            [(residual(angles + step * e) - residual(angles - step * e)) / (2 * step)
             for e in np.eye(2)]
        )
        angles = angles - np.linalg.solve(jac, r)
        if np.abs(r).max() < 1e-14 * length:
            break
    assert np.abs(residual(angles)).max() < 1e-12 * length
    e = fd.equilibrium(fd.Hull.box(length, breadth, depth), RHO * length * breadth * draft, cog)
    assert e.converged, e.message
    assert e.heel == pytest.approx(angles[0], rel=REL)
    assert e.trim == pytest.approx(angles[1], rel=REL)
    assert e.draft == pytest.approx(draft, rel=REL)
    ref = _wall_sided_box(length, breadth, depth, draft, angles[0], angles[1])
    np.testing.assert_allclose(e.hydrostatics.cob, ref["cob"], rtol=REL, atol=REL * length)


# --- U-section (FD150): the pontoon-deck step --------------------------------------------

FD150 = {"length": 150.0, "breadth": 40.0, "pontoon_depth": 4.5, "wall_width": 4.0,
         "wall_top": 16.0}


def u_section_prism(
    length: float, breadth: float, pontoon_depth: float, wall_width: float, wall_top: float
) -> fd.Hull:
    """The U-section prism built here from its 10 section corners (outward triangles)."""
    b, a = breadth / 2, breadth / 2 - wall_width
    section = [(-b, 0.0), (b, 0.0), (b, pontoon_depth), (b, wall_top), (a, wall_top),
               (a, pontoon_depth), (-a, pontoon_depth), (-a, wall_top), (-b, wall_top),
               (-b, pontoon_depth)]
    n = len(section)
    vertices = [(0.0, y, z) for y, z in section] + [(length, y, z) for y, z in section]
    triangles = []
    for i in range(n):
        j = (i + 1) % n
        triangles += [(i, j, n + j), (i, n + j, n + i)]
    cap = [(0, 1, 5), (0, 5, 6), (0, 6, 9), (1, 2, 5), (2, 3, 4), (2, 4, 5), (9, 6, 7), (9, 7, 8)]
    for p, q, r in cap:
        triangles += [(p, r, q), (n + p, n + q, n + r)]
    return fd.Hull(np.array(vertices), np.array(triangles))


def _u_dock_hulls() -> list[object]:
    return [
        pytest.param(lambda: u_section_prism(**FD150), id="prism_built_here"),
        pytest.param(lambda: fd.Hull.u_dock(150.0, 40.0, 4.5, 4.0, 16.0), id="Hull.u_dock"),
    ]


def _u_section_closed_form(draft: float) -> dict[str, float]:
    length, breadth, depth_p, w = 150.0, 40.0, 4.5, 4.0
    if draft <= depth_p:
        area_section = breadth * draft
        moment_z = breadth * draft**2 / 2
        area, i_t = length * breadth, length * breadth**3 / 12
        i_l = breadth * length**3 / 12
    else:
        a, b = breadth / 2 - w, breadth / 2
        area_section = breadth * depth_p + 2 * w * (draft - depth_p)
        moment_z = breadth * depth_p**2 / 2 + w * (draft**2 - depth_p**2)
        area, i_t = 2 * w * length, 2 * length * (b**3 - a**3) / 3
        i_l = 2 * w * length**3 / 12
    volume = length * area_section
    return {"volume": volume, "kb": moment_z / area_section, "waterplane_area": area,
            "i_t": i_t, "bmt": i_t / volume, "bml": i_l / volume}


DRAFTS = [d for d in np.arange(0.5, 13.01, 0.5) if d != 4.5] + [4.5 - 1e-6, 4.5 + 1e-6]


@pytest.mark.parametrize("make_hull", _u_dock_hulls())
def test_u_section_curves_of_form(make_hull) -> None:
    """FD150 curves of form over draughts 0.5–13 m, across the pontoon-deck step (rel 1e-9).

    A_wp = L·B = 6000 m² below the pontoon deck and 2·L·w = 1200 m² above; BM_T = B²/(12T)
    below and 2L(b³ − a³)/(3∇) above; BM_L, KB and ∇ as in the module docstring, ∇ continuous
    across the step.
    """
    hull = make_hull()
    for draft in DRAFTS:
        h = fd.hydrostatics(hull, float(draft))
        ref = _u_section_closed_form(float(draft))
        for name, value in ref.items():
            assert getattr(h, name) == pytest.approx(value, rel=REL), (draft, name)
    below, above = fd.hydrostatics(hull, 4.5 - 1e-6), fd.hydrostatics(hull, 4.5 + 1e-6)
    assert below.waterplane_area == pytest.approx(150.0 * 40.0, rel=REL)
    assert above.waterplane_area == pytest.approx(2 * 150.0 * 4.0, rel=REL)
    # ∇ continuous: the jump over 2 µm of draught is at most A_max × 2 µm.
    assert abs(above.volume - below.volume) <= 6000.0 * 2e-6 * (1 + 1e-6)
    at_step = fd.hydrostatics(hull, 4.5)
    assert at_step.volume == pytest.approx(150.0 * 40.0 * 4.5, rel=REL)
    # Exactly at the deck the waterplane is one side's (the deck counts as submerged).
    assert at_step.waterplane_area in (pytest.approx(6000.0), pytest.approx(1200.0))


@pytest.mark.parametrize("make_hull", _u_dock_hulls())
@pytest.mark.parametrize("draft", [1.0, 2.7, 4.4, 4.6, 8.0, 13.0])
def test_u_section_gm_at_equilibrium(make_hull, draft: float) -> None:
    """GM of FD150's U-section at equilibrium, across the step (rel 1e-9).

    GM_T = KB + BM_T − KG and GM_L = KB + BM_L − KG for KG = 6 m (FD150's lightship VCG) with
    the mass that floats the dock at `draft`.
    """
    kg = 6.0
    ref = _u_section_closed_form(draft)
    e = fd.equilibrium(make_hull(), RHO * ref["volume"], [75.0, 0.0, kg])
    assert e.converged, e.message
    assert e.draft == pytest.approx(draft, rel=REL)
    assert e.gm_t == pytest.approx(ref["kb"] + ref["bmt"] - kg, rel=REL)
    assert e.gm_l == pytest.approx(ref["kb"] + ref["bml"] - kg, rel=REL)


@pytest.mark.parametrize("make_hull", _u_dock_hulls())
def test_u_section_curves_of_form_table(make_hull) -> None:
    """`fd.curves_of_form` over 0.5–13 m against the same closed forms (rel 1e-9).

    Also LCB = LCF = L/2, displacement ρ∇, TPC = ρ A_wp/100 (kg per cm) and
    MCTC = ρ I_L/(100 L) (kg·m per cm: Δ BM_L/(100 L), the usual curves-of-form moment).
    """
    drafts = [float(d) for d in DRAFTS]
    table = fd.curves_of_form(make_hull(), drafts, rho=RHO)
    np.testing.assert_allclose(table["draft"], drafts, rtol=REL)
    refs = [_u_section_closed_form(d) for d in drafts]
    for name in ("volume", "kb", "waterplane_area", "i_t", "bmt", "bml"):
        np.testing.assert_allclose(table[name], [r[name] for r in refs], rtol=REL, err_msg=name)
    volume = np.array([r["volume"] for r in refs])
    area = np.array([r["waterplane_area"] for r in refs])
    i_l = np.array([r["bml"] for r in refs]) * volume
    np.testing.assert_allclose(table["displacement"], RHO * volume, rtol=REL)
    np.testing.assert_allclose(table["lcb"], 75.0, rtol=REL)
    np.testing.assert_allclose(table["lcf"], 75.0, rtol=REL)
    np.testing.assert_allclose(table["tpc"], RHO * area / 100, rtol=REL)
    np.testing.assert_allclose(table["mctc"], RHO * i_l / (100 * 150.0), rtol=REL)
