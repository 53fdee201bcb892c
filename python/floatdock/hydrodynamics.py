"""Added mass and damping tables vs draught (docs/physics.md §2), optionally from Capytaine.

The engine's default is the documented box ESTIMATE :func:`box_hydrodynamic_table` (strip
theory with DNV-RP-C205 Table A-1 rectangle coefficients: :func:`box_added_mass_estimate`,
:func:`rectangle_translation_coefficient`, :func:`rectangle_rotation_coefficient`; radiation
damping by the 2-D Haskind relation, :func:`box_radiation_damping_estimate` at
:func:`box_natural_frequencies`; the engine's, re-exported here with
:class:`HydrodynamicTable`). A model file may give its own table instead
(``[hydrodynamics]``, docs/models.md). This module adds:

- :func:`capytaine_hydrodynamic_table`: the 6×6 added mass and radiation damping of a hull
  computed with the boundary-element code Capytaine (Ancellin & Dias, JOSS 4(36), 1341, 2019)
  at one representative frequency for a list of draughts, as a :class:`HydrodynamicTable`
  (:func:`capytaine_matrices`: one draught, unchecked);
- :func:`capytaine_natural_frequency_table`: the same with heave, roll and pitch each at its
  own natural frequency (how FD150's and RV115's shipped tables are made,
  ``scripts/make_hydrodynamic_tables.py``);
- :func:`immersed_panels`: the panel mesh it solves on (the hull's immersed part, cut into
  panels no larger than a given size);
- :func:`write_capytaine_table`: computes a model file's table once and writes it with
  :func:`write_hydrodynamic_table` (netCDF, for ``[hydrodynamics] source = "file"``; read by
  :func:`read_hydrodynamic_table`) or :func:`hydrodynamics_toml` (the inline TOML table) — the
  file formats are :mod:`floatdock.io.hydrodynamics`'s, re-exported here, like
  :func:`matrix_about_origin` (a 6×6 generalised mass or damping about another point, moved to
  the body origin) from :mod:`floatdock.dynamics`.

Matrices are about the body origin (aft end, centreline, keel; docs/conventions.md) in body axes,
DOFs ordered surge, sway, heave, roll, pitch, yaw. Units: added mass kg (translation block),
kg·m (coupling blocks), kg·m² (rotation block); damping N·s/m, N·s, N·m·s.

Capytaine is an optional dependency (``pip install floatdock[capytaine]``): it is imported only
when :func:`capytaine_hydrodynamic_table` is called, and :func:`capytaine_available` tells
whether it can be. The code works with Capytaine 3.x (faces given as lists of 3 or 4 vertex
indices) and 2.x (faces as an (n, 4) array, triangles repeating their last vertex); the rest of
the API it uses (``Mesh``, ``FloatingBody``, ``rigid_body_dofs``, ``RadiationProblem``,
``BEMSolver.solve``, ``added_masses``, ``radiation_dampings``) is common to both.
"""

from __future__ import annotations

import importlib.util
import math
from collections.abc import Sequence
from itertools import pairwise
from pathlib import Path
from typing import Any

import numpy as np

from floatdock._core import (
    HydrodynamicTable,
    box_added_mass_estimate,
    box_hydrodynamic_table,
    box_natural_frequencies,
    box_radiation_damping_estimate,
    rectangle_rotation_coefficient,
    rectangle_translation_coefficient,
)
from floatdock.dynamics import DOF_LABELS, matrix_about_origin
from floatdock.errors import InputError
from floatdock.io import load_model
from floatdock.io.hydrodynamics import (
    hydrodynamics_toml,
    read_hydrodynamic_table,
    write_hydrodynamic_table,
)

#: Capytaine's names of the rigid-body DOFs, in floatdock's order.
DOF_NAMES: tuple[str, ...] = ("Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw")


def capytaine_available() -> bool:
    """Whether Capytaine can be imported (without importing it)."""
    return importlib.util.find_spec("capytaine") is not None


# ---------------------------------------------------------------------------------------------
# Panels of the immersed hull


def _split(polygon: np.ndarray, axis: int, value: float, eps: float) -> list[np.ndarray]:
    """The parts of a planar convex polygon (k, 3) below and above the plane x_axis = value.

    Sutherland–Hodgman on both sides; vertices within ``eps`` of the plane are on it.
    Returns [below, above] with empty arrays for a side with no area.
    """
    d = polygon[:, axis] - value
    d[np.abs(d) < eps] = 0.0
    if np.all(d <= 0.0):
        return [polygon, np.empty((0, 3))]
    if np.all(d >= 0.0):
        return [np.empty((0, 3)), polygon]
    below: list[np.ndarray] = []
    above: list[np.ndarray] = []
    count = len(polygon)
    for i in range(count):
        p, q = polygon[i], polygon[(i + 1) % count]
        dp, dq = d[i], d[(i + 1) % count]
        if dp <= 0.0:
            below.append(p)
        if dp >= 0.0:
            above.append(p)
        if dp * dq < 0.0:
            x = p + (q - p) * (dp / (dp - dq))
            x[axis] = value
            below.append(x)
            above.append(x)
    return [np.array(below), np.array(above)]


def _area_vector(polygon: np.ndarray) -> np.ndarray:
    """Vector area of a planar polygon (normal × area, by the vertex order)."""
    centre = polygon.mean(axis=0)
    rel = polygon - centre
    return 0.5 * np.cross(rel, np.roll(rel, -1, axis=0)).sum(axis=0)


def _convex_union(pieces: list[np.ndarray], normal: np.ndarray, eps: float) -> np.ndarray | None:
    """The union of coplanar convex pieces if it is convex (ordered like their normal)."""
    points = np.vstack(pieces)
    u = np.cross(normal, [1.0, 0.0, 0.0])
    if np.linalg.norm(u) < 0.5:
        u = np.cross(normal, [0.0, 1.0, 0.0])
    u /= np.linalg.norm(u)
    v = np.cross(normal, u)
    uv = np.column_stack([points @ u, points @ v])
    hull = _convex_hull_2d(uv, eps)
    if len(hull) < 3:
        return None
    polygon = points[hull]
    area = float(np.linalg.norm(_area_vector(polygon)))
    total = sum(float(np.linalg.norm(_area_vector(p))) for p in pieces)
    if abs(area - total) > 1e-9 * max(total, eps * eps) + eps * eps:
        return None
    return polygon


def _convex_hull_2d(points: np.ndarray, eps: float) -> list[int]:
    """Indices of the convex hull of 2-D points, counter-clockwise, without collinear points.

    Andrew's monotone chain; points within ``eps`` of each other count once.
    """
    order = sorted(range(len(points)), key=lambda i: (points[i, 0], points[i, 1]))
    unique: list[int] = []
    for i in order:
        if not unique or np.abs(points[i] - points[unique[-1]]).max() > eps:
            unique.append(i)
    if len(unique) < 3:
        return unique

    def cross(o: int, a: int, b: int) -> float:
        return float(
            (points[a, 0] - points[o, 0]) * (points[b, 1] - points[o, 1])
            - (points[a, 1] - points[o, 1]) * (points[b, 0] - points[o, 0])
        )

    lower: list[int] = []
    for i in unique:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], i) <= eps * eps:
            lower.pop()
        lower.append(i)
    upper: list[int] = []
    for i in reversed(unique):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], i) <= eps * eps:
            upper.pop()
        upper.append(i)
    return lower[:-1] + upper[:-1]


#: Fewest panel layers between the keel and the waterline when a hull is cut into panels: the
#: sides of a shallow-draught hull carry the surge and sway added mass.
MIN_LAYERS = 4


def _planes(low: float, high: float, start: float, step: float) -> np.ndarray:
    """Grid planes start + k·step strictly inside (low, high)."""
    first = math.floor((low - start) / step) + 1
    last = math.ceil((high - start) / step) - 1
    values = start + step * np.arange(first, last + 1)
    return values[(values > low) & (values < high)]


def immersed_panels(
    hull: Any, draft: float, panel_size: float | None = None
) -> tuple[np.ndarray, list[list[int]]]:
    """The immersed part of a hull at an upright draught, cut into panels.

    The hull (body frame, keel at z = 0) is lowered by ``draft`` so that the calm water surface
    is z = 0, and every triangle is clipped to z ≤ 0 (faces lying in the water surface are
    dropped). Each triangle with an edge longer than ``panel_size`` is cut by a grid of planes
    x, y, z = const with spacing at most ``panel_size`` (aligned with the hull's ends, its
    centreline and the waterline), and the coplanar pieces of one grid cell are merged when
    their union is convex — so a box becomes a structured grid of rectangles. The cut is
    conforming between cut triangles; a triangle left whole may meet cut neighbours at
    hanging vertices, which a constant-panel collocation method (Capytaine) accepts.

    Parameters
    ----------
    hull
        A ``floatdock.Hull`` (or anything with ``vertices`` (n, 3) and ``triangles`` (m, 3) in
        the body frame, m, outward normals).
    draft
        Upright draught T (m), > 0.
    panel_size
        Largest panel edge along each axis (m), > 0; None or ``inf``: no cutting (only the
        waterline), for meshes that are already fine.

    Returns
    -------
    vertices, faces
        Vertices (k, 3) in the lowered frame (z = 0 the water surface, the body origin at
        (0, 0, −T)), m; faces as lists of 3 or 4 vertex indices, outward normals.
    """
    if not (draft > 0.0 and math.isfinite(draft)):
        raise InputError(f"draft: {draft} m; expected a finite positive draught")
    if panel_size is not None and not panel_size > 0.0:
        raise InputError(f"panel_size: {panel_size} m; expected a positive size (or inf)")
    if panel_size is not None and math.isinf(panel_size):
        panel_size = None
    vertices = np.asarray(hull.vertices, dtype=float) - np.array([0.0, 0.0, draft])
    triangles = np.asarray(hull.triangles, dtype=np.int64)
    low, high = vertices.min(axis=0), vertices.max(axis=0)
    scale = float(np.max(high - low))
    eps = 1e-9 * scale
    if low[2] >= -eps:
        raise InputError(
            f"draft: {draft} m is not below the keel (hull z from {low[2] + draft:g} m); "
            "expected a draught that immerses the hull"
        )
    steps = None
    if panel_size is not None:
        spans = np.array([high[0] - low[0], high[1] - low[1], -low[2]])
        counts = np.maximum(1, np.ceil(spans / panel_size - 1e-9))
        counts[2] = max(counts[2], MIN_LAYERS)
        steps = spans / counts
    starts = np.array([low[0], low[1], 0.0])

    polygons: list[np.ndarray] = []
    merge: dict[tuple, list[tuple[np.ndarray, np.ndarray]]] = {}
    for triangle in vertices[triangles]:
        if triangle[:, 2].min() >= -eps:
            continue  # above the water or in its surface
        pieces = [_split(triangle, 2, 0.0, eps)[0]]
        edges = np.linalg.norm(triangle - np.roll(triangle, -1, axis=0), axis=1)
        refine = steps is not None and edges.max() > panel_size * (1 + 1e-9)  # type: ignore[operator]
        if refine:
            for axis in range(3):
                for value in _planes(
                    float(triangle[:, axis].min()),
                    float(triangle[:, axis].max()),
                    float(starts[axis]),
                    float(steps[axis]),  # type: ignore[index]
                ):
                    pieces = [part for piece in pieces for part in _split(piece, axis, value, eps)]
                    pieces = [p for p in pieces if len(p) >= 3]
        area = _area_vector(triangle)
        normal = area / np.linalg.norm(area)
        for piece in pieces:
            if len(piece) < 3 or piece[:, 2].min() >= -eps:  # in the water surface
                continue
            if np.linalg.norm(_area_vector(piece)) <= eps * eps:
                continue
            if not refine:
                polygons.append(piece)
                continue
            middle = 0.5 * (piece.min(axis=0) + piece.max(axis=0))  # exact on a grid plane
            cell = tuple(np.floor((middle - starts) / steps).astype(int).tolist())
            plane = (*np.round(normal, 9), round(float(normal @ triangle[0]) / scale, 9))
            merge.setdefault((cell, plane), []).append((piece, normal))
    for group in merge.values():
        pieces = [p for p, _ in group]
        union = _convex_union(pieces, group[0][1], eps) if len(pieces) > 1 else pieces[0]
        polygons.extend([union] if union is not None else pieces)

    index: dict[tuple[int, int, int], int] = {}
    points: list[np.ndarray] = []
    faces: list[list[int]] = []

    def vertex(p: np.ndarray) -> int:
        x, y, z = (round(float(c) / eps) for c in p)
        key = (x, y, z)
        if key not in index:
            index[key] = len(points)
            points.append(p)
        return index[key]

    for polygon in polygons:
        ids = [vertex(p) for p in polygon]
        ids = [i for k, i in enumerate(ids) if i != ids[k - 1]]  # drop repeated vertices
        if len(ids) < 3:
            continue
        if len(ids) <= 4:
            faces.append(ids)
        else:  # a convex polygon: fan from its centroid
            centre = vertex(polygon.mean(axis=0))
            faces.extend([ids[k], ids[(k + 1) % len(ids)], centre] for k in range(len(ids)))
    if not faces:
        raise InputError(f"draft: {draft} m leaves no immersed panel; expected a wetted hull")
    return np.array(points), faces


# ---------------------------------------------------------------------------------------------
# Capytaine


def _capytaine_mesh(cpt: Any, vertices: np.ndarray, faces: list[list[int]], name: str) -> Any:
    """A Capytaine mesh: faces as lists (3.x) or an (n, 4) array with padded triangles (2.x)."""
    major = int(str(cpt.__version__).split(".")[0])
    if major >= 3:
        return cpt.Mesh(vertices=vertices, faces=faces, name=name)
    padded = np.array([f if len(f) == 4 else [*f, f[-1]] for f in faces], dtype=np.int64)
    return cpt.Mesh(vertices=vertices, faces=padded, name=name)


def _direct_solver(cpt: Any) -> tuple[Any, str]:
    """Capytaine's solver with the direct boundary integral equation, and its name.

    The direct method (Green's identity for the potential, Capytaine ≥ 2.1) converges faster
    in added mass than the default source (indirect) formulation; where ``method`` is unknown,
    the default solver.
    """
    try:
        return cpt.BEMSolver(method="direct"), "direct"
    except TypeError:
        return cpt.BEMSolver(), "indirect"


def default_panel_size(hull: Any) -> float:
    """The default panel size of :func:`capytaine_hydrodynamic_table` (m).

    1/40 of the hull's largest horizontal extent: 3.75 m and about 850 panels for a
    150 × 40 m box, where the heave added mass is within about 0.5 % of its mesh-converged
    value at ω = 0.3 rad/s and about 3 % at ω → ∞ (tests/validation/test_capytaine.py).
    """
    vertices = np.asarray(hull.vertices, dtype=float)
    extent = vertices.max(axis=0) - vertices.min(axis=0)
    return float(max(extent[0], extent[1]) / 40.0)


def _import_capytaine() -> Any:
    if not capytaine_available():
        raise ImportError(
            "the Capytaine helpers need Capytaine (an optional dependency): "
            "pip install capytaine (or floatdock[capytaine])"
        )
    import capytaine

    return capytaine


def capytaine_matrices(
    hull: Any,
    draft: float,
    *,
    omega: float = 0.3,
    rho: float = 1025.0,
    g: float = 9.80665,
    water_depth: float = math.inf,
    panel_size: float | None = None,
) -> tuple[np.ndarray, np.ndarray, str]:
    """Added mass and radiation damping of a hull at one upright draught, with Capytaine.

    The hull (body frame: x forward from the aft end, y to port, z up from the keel) is
    lowered by ``draft`` so that the calm water surface is z = 0, its immersed part is cut into
    panels (:func:`immersed_panels`), and the six rigid-body radiation problems are solved at
    the angular frequency ``omega`` with the direct boundary integral equation. The rotation
    centre is the body origin, so the matrices are about the body origin in body axes. Both are
    symmetrised, ½(M + Mᵀ) (potential theory makes them symmetric; the panel method does so to
    its discretisation error). Not checked: at some frequencies potential flow gives a
    negative added mass (see :func:`capytaine_hydrodynamic_table`).

    Parameters are those of :func:`capytaine_hydrodynamic_table`, for one draught (m).

    Returns
    -------
    added_mass, damping, description
        6×6 (kg, kg·m, kg·m²) and 6×6 (N·s/m, N·s, N·m·s), and a text naming the Capytaine
        version, the method, the frequency, the panel size and the panel count.
    """
    cpt = _import_capytaine()
    omega = float(omega)
    if not omega >= 0.0:
        raise InputError(f"omega: {omega} rad/s; expected a frequency ≥ 0 (or inf)")
    if omega == 0.0 and math.isfinite(water_depth):
        raise InputError("omega: 0 rad/s needs deep water (water_depth = inf)")
    if not water_depth > 0.0:
        raise InputError(f"water_depth: {water_depth} m; expected a positive depth (or inf)")
    size = default_panel_size(hull) if panel_size is None else float(panel_size)
    vertices, faces = immersed_panels(hull, draft, size)
    depth = {} if math.isinf(water_depth) else {"water_depth": float(water_depth)}
    if depth and vertices[:, 2].min() <= -water_depth:
        raise InputError(
            f"water_depth: {water_depth} m; the hull at draught {draft:g} m reaches "
            f"z = {vertices[:, 2].min():g} m; expected water below the keel"
        )
    mesh = _capytaine_mesh(cpt, vertices, faces, f"hull_T{draft:g}")
    body = cpt.FloatingBody(
        mesh=mesh,
        dofs=cpt.rigid_body_dofs(rotation_center=(0.0, 0.0, -draft)),
        name=f"hull_T{draft:g}",
    )
    solver, method = _direct_solver(cpt)
    a = np.zeros((6, 6))
    b = np.zeros((6, 6))
    for j, dof in enumerate(DOF_NAMES):
        problem = cpt.RadiationProblem(
            body=body, radiating_dof=dof, omega=omega, rho=rho, g=g, **depth
        )
        result = solver.solve(problem, keep_details=False)
        for i, influenced in enumerate(DOF_NAMES):
            a[i, j] = float(result.added_masses[influenced])
            b[i, j] = float(result.radiation_dampings[influenced])
    description = (
        f"capytaine {cpt.__version__} ({method} BIE), omega={omega:g} rad/s, panel_size={size:g} m"
    )
    return 0.5 * (a + a.T), 0.5 * (b + b.T), f"{description}, {len(faces)} panels"


def capytaine_hydrodynamic_table(
    hull: Any,
    drafts: Sequence[float],
    *,
    omega: float = 0.3,
    rho: float = 1025.0,
    g: float = 9.80665,
    water_depth: float = math.inf,
    panel_size: float | None = None,
) -> HydrodynamicTable:
    """Added mass and radiation damping of a hull vs draught, computed with Capytaine.

    :func:`capytaine_matrices` at each draught: about the body origin in body axes, upright,
    as ``HydrodynamicTable`` expects. Cost: about a second per draught for 1,000 panels.

    A constant (frequency-independent) added mass must be positive semi-definite; potential
    flow at a finite frequency need not give that. In particular a floating dock with its
    pontoon deck submerged carries a shallow layer of water between its wing walls whose
    sloshing resonances (wave speed √(g h) over the deck) fall in the range of the dock's own
    heave and pitch frequencies: there the heave and pitch added masses swing through large
    positive and negative values. Such a result is an error here (ValueError naming the
    draught and the DOF); ``omega=math.inf`` (the high-frequency limit A∞, positive definite,
    the constant of Cummins' equation) always gives a valid table.

    Parameters
    ----------
    hull
        A ``floatdock.Hull`` (anything with ``vertices`` (n, 3) and ``triangles`` (m, 3)
        arrays in the body frame, m, outward normals).
    drafts
        Mean draughts T (m), positive, strictly increasing.
    omega
        Angular frequency of the radiation problems (rad/s): a low frequency representative
        of the slow motions of operations (radiation memory is neglected, docs/physics.md §2).
        ``0`` (the rigid-lid limit) and ``math.inf`` (the high-frequency limit; φ = 0 on the
        free surface) are accepted in deep water; both give zero damping. Capytaine warns if
        ``omega`` is above the first irregular frequency of the body.
    rho, g
        Water density (kg/m³) and gravity (m/s²).
    water_depth
        Water depth (m); ``inf`` for deep water (Capytaine has no zero-frequency solution in
        finite depth).
    panel_size
        Largest panel size (m); default :func:`default_panel_size`; ``inf``: the hull's own
        triangles (clipped at the waterline), for meshes that are already fine. The cost
        grows as the square (assembly) to the cube (solve) of the panel count.

    Returns
    -------
    HydrodynamicTable
        A(T) (kg, kg·m, kg·m²) and B(T) (N·s/m, N·s, N·m·s), with source
        ``"capytaine <version> (direct BIE), omega=<omega> rad/s, panel_size=<size> m"``.

    Raises
    ------
    ImportError
        If Capytaine is not installed (``pip install capytaine``).
    ValueError
        For a bad frequency, draught or panel size, and for a negative diagonal entry of the
        added mass or the damping at some draught.
    """
    _import_capytaine()
    drafts = [float(t) for t in drafts]
    if not drafts or any(not (t > 0.0 and math.isfinite(t)) for t in drafts):
        raise InputError(f"drafts: {drafts} m; expected finite positive draughts")
    if any(b <= a for a, b in pairwise(drafts)):
        raise InputError(f"drafts: {drafts} m; expected strictly increasing draughts")
    added_mass = []
    damping = []
    description = ""
    for draft in drafts:
        a, b, description = capytaine_matrices(
            hull,
            draft,
            omega=omega,
            rho=rho,
            g=g,
            water_depth=water_depth,
            panel_size=panel_size,
        )
        for name, matrix in (("added mass", a), ("damping", b)):
            diagonal = np.diag(matrix)
            if np.any(diagonal < 0.0):
                k = int(np.argmin(diagonal))
                raise InputError(
                    f"capytaine_hydrodynamic_table: at draught {draft:g} m and omega = "
                    f"{omega:g} rad/s the {name} ({DOF_LABELS[k]}, {DOF_LABELS[k]}) is "
                    f"{diagonal[k]:.4g} < 0 ({description}); a constant table needs a "
                    "nonnegative diagonal: potential flow is resonant there (e.g. water over "
                    "a submerged deck); use another frequency or omega=math.inf (the "
                    "high-frequency limit)"
                )
        added_mass.append(a)
        damping.append(b)
    source = description.rsplit(", ", 1)[0]  # without the last draught's panel count
    return HydrodynamicTable(drafts, np.array(added_mass), np.array(damping), source=source)


def write_capytaine_table(
    model: str | Path,
    output: str | Path,
    drafts: Sequence[float],
    *,
    omega: float = 0.3,
    rho: float = 1025.0,
    g: float = 9.80665,
    water_depth: float = math.inf,
    panel_size: float | None = None,
) -> HydrodynamicTable:
    """Compute a model's table with Capytaine once and write it for its ``[hydrodynamics]``.

    Loads the dock or vessel file ``model`` (``floatdock.io.load_model``), computes
    :func:`capytaine_hydrodynamic_table` of its hull at ``drafts`` and writes ``output``:
    a ``.nc`` file (:func:`write_hydrodynamic_table`; reference it with
    ``[hydrodynamics] source = "file"``, ``file = "<name>.nc"``, relative to the model file) or
    a ``.toml`` fragment (:func:`hydrodynamics_toml`; append it to the model file). Other
    parameters as for :func:`capytaine_hydrodynamic_table`.

    Returns
    -------
    HydrodynamicTable
        The table written.
    """
    output = Path(output)
    if output.suffix not in (".nc", ".toml"):
        raise InputError(f"output: {output}; expected a .nc or .toml file name")
    loaded = load_model(model)
    table = capytaine_hydrodynamic_table(
        loaded.hull(),
        drafts,
        omega=omega,
        rho=rho,
        g=g,
        water_depth=water_depth,
        panel_size=panel_size,
    )
    description = f"{loaded.name} ({Path(model).name}), rho={rho:g} kg/m3"
    if output.suffix == ".nc":
        write_hydrodynamic_table(table, output, description=description)
    else:
        output.write_text(f"# {description}\n" + hydrodynamics_toml(table))
    return table


# ---------------------------------------------------------------------------------------------
# Tables at each mode's natural frequency

#: Largest change of M + A over ω_n ± 5 %, relative, for a root to be used: a constant A(ω_n)
#: stands for A(ω) over the band of a decay only where A varies slowly (not at a resonance).
SMOOTHNESS = 0.1

#: The modes with hydrostatic restoring, (name, index in surge … yaw).
MODES: tuple[tuple[str, int], ...] = (("heave", 2), ("roll", 3), ("pitch", 4))


def _about(matrix: np.ndarray, point: np.ndarray) -> np.ndarray:
    """A 6×6 about the body origin moved to ``point`` (the inverse of matrix_about_origin)."""
    return matrix_about_origin(matrix, [-float(x) for x in point])


def capytaine_natural_frequency_table(
    hull: Any,
    drafts: Sequence[float],
    body_matrices: Any,
    *,
    rho: float = 1025.0,
    g: float = 9.80665,
    panel_size: float | None = None,
    tolerance: float = 2e-3,
    max_iterations: int = 10,
    progress: bool = False,
) -> tuple[HydrodynamicTable, list[dict[str, Any]]]:
    """A(ω_n) and B(ω_n) per draught, each mode at its own natural frequency (docs/physics.md §2).

    At each draught T the hull's radiation problems are solved by Capytaine (deep water,
    direct BIE) about the waterline centre P = (x_mid, 0, T) (x_mid the middle of the hull's
    length). For heave, roll and pitch the natural frequency solves
    ω² (M_jj + A_jj(ω)) = C_jj about P (secant iteration on ω from ω∞ = √(C/(M + A∞)),
    relative ``tolerance``); M and C come from ``body_matrices(T)`` (the 6×6 rigid-body mass and
    restoring matrices about the body origin of the body floating at T). Where potential flow
    has no such root with A_jj ≥ 0 (the resonant water over a submerged pontoon deck), or
    C_jj ≤ 0, or where M + A changes by more than :data:`SMOOTHNESS` over ω_n ± 5 % (a root
    at a resonance), the mode takes the high-frequency limit A∞ (Cummins' constant) and B(ω∞).
    Surge, sway and yaw (no restoring unmoored) take the zero-frequency limit: A(0), no damping.
    The added mass: each DOF's row and column from the solution at its frequency, the
    couplings the mean of the two DOFs' (so it stays symmetric). The damping: the diagonal of
    heave, roll and pitch about P, each at its frequency (couplings would mix two frequencies,
    one of them zero, and could make B indefinite). Both are moved to the origin.

    Returns
    -------
    table, info
        The HydrodynamicTable (about the origin) and per draught a dict: ``draft``, ``omega``
        (heave, roll, pitch natural frequencies, rad/s), ``method`` ("root" or "infinite"
        per mode), ``iterations`` and ``panels``.
    """
    cpt = _import_capytaine()
    solver, method = _direct_solver(cpt)
    size = default_panel_size(hull) if panel_size is None else float(panel_size)
    vertices_body = np.asarray(hull.vertices, dtype=float)
    x_mid = 0.5 * float(vertices_body[:, 0].min() + vertices_body[:, 0].max())
    added, damped, infos = [], [], []
    drafts = [float(t) for t in drafts]
    for draft in drafts:
        vertices, faces = immersed_panels(hull, draft, size)
        mesh = _capytaine_mesh(cpt, vertices, faces, f"hull_T{draft:g}")
        body = cpt.FloatingBody(
            mesh=mesh,
            dofs=cpt.rigid_body_dofs(rotation_center=(x_mid, 0.0, 0.0)),
            name=f"hull_T{draft:g}",
        )

        def solve(
            omega: float, dofs: Sequence[str] = DOF_NAMES, body: Any = body
        ) -> tuple[np.ndarray, np.ndarray]:
            a = np.zeros((6, 6))
            b = np.zeros((6, 6))
            for name in dofs:
                j = DOF_NAMES.index(name)
                problem = cpt.RadiationProblem(
                    body=body, radiating_dof=name, omega=omega, rho=rho, g=g
                )
                result = solver.solve(problem, keep_details=False)
                for i, influenced in enumerate(DOF_NAMES):
                    a[i, j] = float(result.added_masses[influenced])
                    b[i, j] = float(result.radiation_dampings[influenced])
            return 0.5 * (a + a.T), 0.5 * (b + b.T)

        point = np.array([x_mid, 0.0, draft])
        mass, stiffness = body_matrices(draft)
        m_p = np.diag(_about(np.asarray(mass, dtype=float), point))
        c_p = np.diag(_about(np.asarray(stiffness, dtype=float), point))
        a_inf, _ = solve(math.inf)
        a_zero, _ = solve(0.0)
        per_dof: list[tuple[np.ndarray, np.ndarray]] = [(a_zero, np.zeros((6, 6)))] * 6
        omegas, methods, iterations = [], [], []
        for _name, j in MODES:
            dof = DOF_NAMES[j]
            if not c_p[j] > 0.0:
                per_dof[j] = (a_inf, np.zeros((6, 6)))
                omegas.append(0.0)
                methods.append("no restoring")
                iterations.append(0)
                continue
            omega_inf = math.sqrt(c_p[j] / (m_p[j] + a_inf[j, j]))

            def residual(
                omega: float, dof: str = dof, j: int = j, m: float = m_p[j], c: float = c_p[j]
            ) -> tuple[float, float]:
                a, _ = solve(omega, (dof,))
                return omega**2 * (m + a[j, j]) - c, a[j, j]

            w0, w1 = omega_inf, 1.1 * omega_inf
            f0, _ = residual(w0)
            f1, a1 = residual(w1)
            root = None
            for count in range(max_iterations):
                if f1 == f0:
                    break
                w2 = w1 - f1 * (w1 - w0) / (f1 - f0)
                w2 = min(max(w2, 0.5 * w1), 2.0 * w1)
                w0, f0 = w1, f1
                w1 = w2
                f1, a1 = residual(w1)
                if abs(w1 - w0) <= tolerance * w1:
                    root = w1
                    iterations.append(count + 3)
                    break
            smooth = False
            if root is not None and a1 >= 0.0 and m_p[j] + a1 > 0.0:
                # Away from resonances: M + A changes by ≤ SMOOTHNESS over ω_n ± 5 %.
                _, low = residual(0.95 * root)
                _, high = residual(1.05 * root)
                smooth = abs(high - low) <= SMOOTHNESS * (m_p[j] + a1)
            if smooth and root is not None:
                per_dof[j] = solve(root)
                omegas.append(root)
                methods.append("root")
            else:
                _, b_inf = solve(omega_inf)
                per_dof[j] = (a_inf, b_inf)
                omegas.append(omega_inf)
                methods.append("infinite")
                if root is None:
                    iterations.append(max_iterations + 2)
                methods[-1] = "infinite" if root is None or a1 < 0.0 else "infinite (resonant)"
        a_p = np.zeros((6, 6))
        for i in range(6):
            for k in range(6):
                a_p[i, k] = 0.5 * (per_dof[i][0][i, k] + per_dof[k][0][i, k])
        # Damping: each restoring mode's own diagonal about P. Couplings would mix two
        # frequencies (one of them zero for surge, sway, yaw) and could make B indefinite.
        b_p = np.diag([per_dof[j][1][j, j] if j in (2, 3, 4) else 0.0 for j in range(6)])
        a_o = matrix_about_origin(a_p, [x_mid, 0.0, draft])
        b_o = matrix_about_origin(b_p, [x_mid, 0.0, draft])
        added.append(0.5 * (a_o + a_o.T))
        damped.append(0.5 * (b_o + b_o.T))
        if progress:
            print(f"  T {draft:g} m: ω {omegas} ({methods})", flush=True)
        infos.append(
            {
                "draft": draft,
                "omega": omegas,
                "method": methods,
                "iterations": iterations,
                "panels": len(faces),
            }
        )
    source = (
        f"capytaine {cpt.__version__} ({method} BIE), each mode at its natural frequency, "
        f"panel_size={size:g} m"
    )
    table = HydrodynamicTable(
        drafts, np.array(added), np.array(damped), source=source
    )
    return table, infos


__all__ = [
    "DOF_LABELS",
    "DOF_NAMES",
    "HydrodynamicTable",
    "box_added_mass_estimate",
    "box_hydrodynamic_table",
    "box_natural_frequencies",
    "box_radiation_damping_estimate",
    "capytaine_available",
    "capytaine_hydrodynamic_table",
    "capytaine_matrices",
    "capytaine_natural_frequency_table",
    "default_panel_size",
    "hydrodynamics_toml",
    "immersed_panels",
    "matrix_about_origin",
    "read_hydrodynamic_table",
    "rectangle_rotation_coefficient",
    "rectangle_translation_coefficient",
    "write_capytaine_table",
    "write_hydrodynamic_table",
]
