"""Validation of the exact mesh integrals (volume, centroid, area).

References:
- closed forms: a box (V = LBD) and an inscribed polyhedral sphere converging to 4/3 π r³;
- a peer code: trimesh (``Trimesh.volume``, ``center_mass``, ``area``) on the same meshes.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import trimesh

import floatdock as fd


def _uv_sphere(radius: float, n: int) -> tuple[np.ndarray, np.ndarray]:
    """A closed UV sphere with n latitude bands and 2n longitudes, outward triangles."""
    rings = [
        (radius * math.sin(math.pi * i / n), radius * math.cos(math.pi * i / n))
        for i in range(1, n)
    ]
    m = 2 * n
    vertices = [(0.0, 0.0, radius)]
    for r, z in rings:
        for j in range(m):
            phi = 2 * math.pi * j / m
            vertices.append((r * math.cos(phi), r * math.sin(phi), z))
    vertices.append((0.0, 0.0, -radius))
    south = len(vertices) - 1
    triangles = []
    for j in range(m):
        triangles.append((0, 1 + j, 1 + (j + 1) % m))
    for i in range(n - 2):
        for j in range(m):
            a = 1 + i * m + j
            b = 1 + i * m + (j + 1) % m
            c = a + m
            d = b + m
            triangles += [(a, c, d), (a, d, b)]
    last = 1 + (n - 2) * m
    for j in range(m):
        triangles.append((last + j, south, last + (j + 1) % m))
    return np.array(vertices), np.array(triangles)


def test_box_volume_and_centroid_exact() -> None:
    """Closed form; flat faces are integrated exactly, so only round-off remains (1e-13)."""
    for length, breadth, depth in [(150.0, 40.0, 4.5), (3.75, 1.0, 0.1125), (1e-2, 2e-2, 3e-2)]:
        hull = fd.Hull.box(length, breadth, depth)
        assert hull.volume == pytest.approx(length * breadth * depth, rel=1e-13)
        np.testing.assert_allclose(
            hull.centroid, [length / 2, 0.0, depth / 2], atol=1e-13 * length
        )


def test_sphere_volume_converges_at_second_order() -> None:
    """An inscribed polyhedron's volume error is O(h²): halving h divides it by ~4 (3.5–4.5)."""
    radius = 7.0
    exact = 4.0 / 3.0 * math.pi * radius**3
    errors = []
    for n in (8, 16, 32, 64):
        hull = fd.Hull(*_uv_sphere(radius, n))
        errors.append(abs(hull.volume - exact) / exact)
        assert np.linalg.norm(hull.centroid) < 1e-12 * radius  # symmetric mesh
    ratios = [errors[i] / errors[i + 1] for i in range(len(errors) - 1)]
    assert all(3.5 < r < 4.5 for r in ratios), ratios
    assert errors[-1] < 2e-3


def test_agrees_with_trimesh() -> None:
    """Peer code on identical meshes: same exact formulas, so agreement to round-off (1e-12)."""
    vertices, triangles = _uv_sphere(3.0, 24)
    # An ellipsoid, off the origin.
    vertices = vertices * np.array([10.0, 2.0, 1.0]) + np.array([40.0, -3.0, 5.0])
    ours = fd.Hull(vertices, triangles)
    peer = trimesh.Trimesh(vertices=vertices, faces=triangles, process=False)
    assert peer.is_watertight and peer.is_winding_consistent
    assert ours.volume == pytest.approx(peer.volume, rel=1e-12)
    np.testing.assert_allclose(ours.centroid, peer.center_mass, rtol=1e-12)
    assert ours.surface_area == pytest.approx(peer.area, rel=1e-12)
