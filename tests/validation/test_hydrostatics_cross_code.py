"""Hydrostatics at inclined poses against two peer codes on the same meshes.

docs/validation.md, "hydrostatics at inclined poses".

References (both on PyPI, installed by the `test` extra):
- navaltoolbox (`Hull` from an STL file written by floatdock, or `Hull.from_box`;
  `HydrostaticsCalculator.from_draft(draft, trim, heel)`);
- trimesh: the mesh transformed into the earth frame, `slice_plane(cap=True)` below the water
  plane (volume and `center_mass` of the capped submerged part) and `section` in the water
  plane (area of the planar cross-section).

Compared: displaced volume, centre of buoyancy (body frame), waterplane area; with
navaltoolbox also BM_T, BM_L (second moments about the centre of flotation, earth-aligned axes,
as floatdock's) and the LCF.

Meshes: the box 150 × 40 × 16 m; the FD150 U-section prism (built in the test from its 10
section corners, and `fd.Hull.u_dock` where that is bound); a spheroid 100 × 16 × 10 m of 528
curved facets (vertices rounded to float32, so that the STL navaltoolbox reads is the same
mesh); floatdock's Wigley hull 100 × 10 m, T = 6 m, D = 9 m (3274 facets), read back from the
STL it writes, so that all three codes see the same float32 vertices.
Poses include bilge emergence, pontoon-deck immersion and wall-top deck-edge immersion.

Frame mapping (floatdock: docs/conventions.md; navaltoolbox: its rust/src/hydrostatics/calculator.rs
and mesh/transform.rs, v0.9, and docs/userguide/coordinates.rst):
- both body frames are the mesh's own coordinates: x forward, y to port, z up. Heel + =
  starboard down about x, trim + = bow down about y, in both; both rotate by R_y(trim) R_x(heel).
- navaltoolbox rotates the hull about the pivot P = (x_mid, y_mid, T) (the bounding box's mid
  length and mid breadth, at the draught) and puts the water at z = T; so its "draft" is, as
  floatdock's, the mark reading at mid-length on the (symmetric hulls') centreline: the body
  point P stays on the water plane. Its `cob` is in that rotated frame, so the body-frame
  centre of buoyancy is P + Rᵀ (cob − P). Its `lcf` is the x of the centre of flotation in the
  rotated frame. (Its `draft_ap`/`draft_fp` are T ∓ (L/2) tan θ, ignoring the heel; floatdock's
  marks are read along the body z axis, T ∓ (L/2) tan θ / cos φ; not compared.)
- trimesh: p_E = R p_B + (0, 0, z_0) with z_0 chosen so that (x_mid, 0, T) lies on z = 0.

Tolerance: all three integrate the same polyhedra exactly in double precision; sums over
≤ 10³ triangles whose terms are at most ~10× the result leave round-off ≲ 1e-13, so 1e-11
relative (absolute 1e-11 × L for centre coordinates). Measured over all poses below, against
both peers: ≤ 1.6e-15 (volume, waterplane area), ≤ 1.2e-15 L (centre of buoyancy), ≤ 3.2e-14
(BM_T, BM_L).

Known navaltoolbox limitation (0.9.3), so those poses are compared with trimesh only: at a
draught through mesh vertices its clipper drops part of the hull. The spheroid upright at
T = 5 m (vertices on its waterline): 3246.68 m³ and a zero waterplane area, where floatdock and
trimesh agree on 4070.5524 m³ and 1242.3314 m² to 4e-16; the U-section upright at the pontoon
deck T = 4.5 m: 26400 m³ and 0 m², where both give 27000 m³ and 1200 m² (the deck counted as
submerged, so the waterplane is the walls').
"""

from __future__ import annotations

import math
import tempfile
from pathlib import Path

import navaltoolbox as nt
import numpy as np
import pytest
import trimesh

import floatdock as fd

RHO = 1025.0
TOL = 1e-11


def _rotation(heel: float, trim: float) -> np.ndarray:
    """R_EB = R_y(trim) R_x(heel), degrees (docs/conventions.md; navaltoolbox's transform_mesh)."""
    p, t = math.radians(heel), math.radians(trim)
    rx = np.array([[1, 0, 0], [0, math.cos(p), -math.sin(p)], [0, math.sin(p), math.cos(p)]])
    ry = np.array([[math.cos(t), 0, math.sin(t)], [0, 1, 0], [-math.sin(t), 0, math.cos(t)]])
    return ry @ rx


def _u_section_prism() -> fd.Hull:
    """FD150's U-section (150 × 40 m, pontoon 4.5 m, walls 4 m wide to z = 16 m)."""
    b, a, dp, top, length = 20.0, 16.0, 4.5, 16.0, 150.0
    section = [(-b, 0.0), (b, 0.0), (b, dp), (b, top), (a, top), (a, dp), (-a, dp), (-a, top),
               (-b, top), (-b, dp)]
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


def _spheroid(n: int = 12) -> fd.Hull:
    """A UV spheroid, semi-axes 50 × 8 × 5 m about (50, 0, 5), float32-exact vertices."""
    rings = [(math.sin(math.pi * i / n), math.cos(math.pi * i / n)) for i in range(1, n)]
    m = 2 * n
    unit = [(1.0, 0.0, 0.0)]
    for r, c in rings:
        unit += [(c, r * math.cos(2 * math.pi * j / m), r * math.sin(2 * math.pi * j / m))
                 for j in range(m)]
    unit.append((-1.0, 0.0, 0.0))
    south = len(unit) - 1
    triangles = [(0, 1 + j, 1 + (j + 1) % m) for j in range(m)]
    for i in range(n - 2):
        for j in range(m):
            a, b = 1 + i * m + j, 1 + i * m + (j + 1) % m
            triangles += [(a, a + m, b + m), (a, b + m, b)]
    last = 1 + (n - 2) * m
    triangles += [(last + j, south, last + (j + 1) % m) for j in range(m)]
    vertices = np.array(unit) * [50.0, 8.0, 5.0] + [50.0, 0.0, 5.0]
    return fd.Hull(vertices.astype(np.float32).astype(np.float64), np.array(triangles))


def _wigley_float32() -> fd.Hull:
    """`fd.Hull.wigley(100, 10, 6, 9)` through an STL file, so that all codes read float32."""
    with tempfile.TemporaryDirectory() as folder:
        path = str(Path(folder) / "wigley.stl")
        fd.Hull.wigley(100.0, 10.0, 6.0, 9.0).to_file(path)
        return fd.Hull.from_file(path)


def _u_dock_bound() -> fd.Hull:
    return fd.Hull.u_dock(150.0, 40.0, 4.5, 4.0, 16.0)


POSES = {
    # (draft, heel, trim): wall-sided; bilge emerged; deck edge immersed; both, steeply.
    "box": [(6.0, 2.0, 0.5), (6.0, 20.0, 1.0), (10.0, 25.0, -2.0), (3.0, 40.0, 3.0),
            (8.0, -35.0, -1.0)],
    # in the pontoon; pontoon deck partly immersed; walls only; wall-top edge immersed.
    "u": [(2.7, 1.0, 0.3), (4.4, 3.0, 0.5), (8.0, 5.0, -1.0), (13.0, -8.0, 0.5),
          (14.0, 15.0, 1.0)],
    "spheroid": [(4.0, 10.0, 2.0), (7.0, 30.0, -3.0), (2.0, 5.0, 1.0), (9.5, -20.0, 4.0)],
    # below, at and above the design draught; deck edge immersed.
    "wigley": [(2.0, 1.0, 0.2), (4.0, 3.0, 0.5), (6.0, 10.0, -1.0), (8.0, 25.0, 1.0)],
}

HULLS = [
    pytest.param(lambda: fd.Hull.box(150.0, 40.0, 16.0), "box", id="box"),
    pytest.param(_u_section_prism, "u", id="u_section_prism"),
    pytest.param(_u_dock_bound, "u", id="Hull.u_dock"),
    pytest.param(_spheroid, "spheroid", id="spheroid"),
    pytest.param(_wigley_float32, "wigley", id="Hull.wigley"),
]


def _body_from_pivot_frame(point: np.ndarray, pivot: np.ndarray, rotation: np.ndarray):
    return pivot + rotation.T @ (np.asarray(point) - pivot)


def _navaltoolbox_calculator(hull: fd.Hull, tmp_path: Path):
    path = tmp_path / "hull.stl"
    hull.to_file(str(path))
    peer_hull = nt.Hull(str(path))
    # Same mesh: STL stores float32, and the test meshes are float32-exact.
    assert peer_hull.num_triangles() == len(hull.triangles)
    np.testing.assert_array_equal(np.array(peer_hull.get_bounds()).reshape(3, 2).T,
                                  hull.bounds)
    return nt.HydrostaticsCalculator(nt.Vessel(peer_hull), RHO)


@pytest.mark.parametrize(("make_hull", "family"), HULLS)
def test_against_navaltoolbox(make_hull, family: str, tmp_path: Path) -> None:
    """Against navaltoolbox `from_draft` on the same STL (rel 1e-11; module docstring).

    Compared: volume, body-frame centre of buoyancy, waterplane area, BM_T, BM_L, LCF.
    """
    hull = make_hull()
    calculator = _navaltoolbox_calculator(hull, tmp_path)
    bounds = np.asarray(hull.bounds)
    length = bounds[1, 0] - bounds[0, 0]
    x_mid, y_mid = bounds.mean(axis=0)[:2]
    for draft, heel, trim in POSES[family]:
        ours = fd.hydrostatics(hull, draft, heel, trim, rho=RHO)
        peer = calculator.from_draft(draft, trim=trim, heel=heel)
        rotation = _rotation(heel, trim)
        pivot = np.array([x_mid, y_mid, draft])
        pose = (draft, heel, trim)
        assert ours.volume == pytest.approx(peer.volume, rel=TOL), pose
        np.testing.assert_allclose(ours.cob, _body_from_pivot_frame(peer.cob, pivot, rotation),
                                   rtol=TOL, atol=TOL * length, err_msg=str(pose))
        assert ours.waterplane_area == pytest.approx(peer.waterplane_area, rel=TOL), pose
        assert ours.bmt == pytest.approx(peer.bmt, rel=TOL), pose
        assert ours.bml == pytest.approx(peer.bml, rel=TOL), pose
        # LCF: navaltoolbox's is in the rotated frame; map floatdock's body (x, y) of the
        # centre of flotation, on the water plane, into that frame.
        normal = rotation.T @ np.array([0.0, 0.0, 1.0])
        x_f, y_f = ours.cof
        z_f = draft - (normal[0] * (x_f - x_mid) + normal[1] * (y_f - y_mid)) / normal[2]
        lcf = (pivot + rotation @ (np.array([x_f, y_f, z_f]) - pivot))[0]
        assert lcf == pytest.approx(peer.lcf, rel=TOL, abs=TOL * length), pose


def test_box_from_navaltoolbox_builder_is_the_same_box() -> None:
    """The box of navaltoolbox's own `Hull.from_box` is floatdock's box (rel 1e-11).

    It spans x ∈ [0, L], y ∈ ±B/2, z ∈ [0, D], as floatdock's; results agree upright and
    inclined.
    """
    peer_hull = nt.Hull.from_box(150.0, 40.0, 16.0)
    assert peer_hull.get_bounds() == (0.0, 150.0, -20.0, 20.0, 0.0, 16.0)
    calculator = nt.HydrostaticsCalculator(nt.Vessel(peer_hull), RHO)
    hull = fd.Hull.box(150.0, 40.0, 16.0)
    for draft, heel, trim in POSES["box"] + [(6.0, 0.0, 0.0)]:
        ours = fd.hydrostatics(hull, draft, heel, trim, rho=RHO)
        peer = calculator.from_draft(draft, trim=trim, heel=heel)
        pivot = np.array([75.0, 0.0, draft])
        assert ours.volume == pytest.approx(peer.volume, rel=TOL)
        assert ours.displacement == pytest.approx(peer.displacement, rel=TOL)
        np.testing.assert_allclose(
            ours.cob, _body_from_pivot_frame(peer.cob, pivot, _rotation(heel, trim)),
            rtol=TOL, atol=TOL * 150.0)
        assert ours.waterplane_area == pytest.approx(peer.waterplane_area, rel=TOL)


def _trimesh_submerged(hull: fd.Hull, draft: float, heel: float, trim: float):
    bounds = np.asarray(hull.bounds)
    x_mid = bounds.mean(axis=0)[0]
    rotation = _rotation(heel, trim)
    z_0 = -(rotation @ np.array([x_mid, 0.0, draft]))[2]
    earth = np.asarray(hull.vertices) @ rotation.T + [0.0, 0.0, z_0]
    mesh = trimesh.Trimesh(vertices=earth, faces=np.asarray(hull.triangles), process=False)
    submerged = mesh.slice_plane([0.0, 0.0, 0.0], [0.0, 0.0, -1.0], cap=True)
    assert submerged.is_watertight
    cob = rotation.T @ (submerged.center_mass - [0.0, 0.0, z_0])
    section = mesh.section(plane_origin=[0.0, 0.0, 0.0], plane_normal=[0.0, 0.0, 1.0])
    area = section.to_2D()[0].area if section is not None else 0.0
    return submerged.volume, cob, area


# Poses with mesh vertices exactly on the water plane (see the module docstring).
ON_VERTICES = {"spheroid": [(5.0, 0.0, 0.0)], "u": [(4.5, 0.0, 0.0)], "box": [(16.0, 0.0, 0.0)],
               "wigley": [(6.0, 0.0, 0.0)]}


@pytest.mark.parametrize(("make_hull", "family"), HULLS)
def test_against_trimesh(make_hull, family: str) -> None:
    """Against trimesh's capped slice and planar section of the same mesh (rel 1e-11).

    Compared: volume, body-frame centre of buoyancy and waterplane area, the mesh placed in
    the earth frame.
    """
    hull = make_hull()
    length = np.ptp(np.asarray(hull.bounds)[:, 0])
    poses = POSES[family] + ON_VERTICES[family]
    for draft, heel, trim in poses:
        ours = fd.hydrostatics(hull, draft, heel, trim, rho=RHO)
        volume, cob, area = _trimesh_submerged(hull, draft, heel, trim)
        pose = (draft, heel, trim)
        assert ours.volume == pytest.approx(volume, rel=TOL), pose
        np.testing.assert_allclose(ours.cob, cob, rtol=TOL, atol=TOL * length,
                                   err_msg=str(pose))
        assert ours.waterplane_area == pytest.approx(area, rel=TOL), pose
