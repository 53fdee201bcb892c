"""Shared fixtures: meshes built in the tests (no files shipped)."""

from __future__ import annotations

import numpy as np
import pytest

import floatdock as fd


@pytest.fixture
def box_arrays() -> tuple[np.ndarray, np.ndarray]:
    """Vertices and triangles of a 10 m × 4 m × 2 m box, as writable copies."""
    hull = fd.Hull.box(10.0, 4.0, 2.0)
    return hull.vertices.copy(), hull.triangles.copy()
