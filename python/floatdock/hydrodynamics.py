"""Added mass and damping tables vs draught (PHYSICS.md §2), optionally from Capytaine.

The engine's default is the documented box estimate ``floatdock._core.box_hydrodynamic_table``
(strip theory with DNV-RP-C205 Table A-1 rectangle coefficients). This module adds
:func:`capytaine_hydrodynamic_table`, which computes the 6×6 added mass and radiation damping
of a hull with the boundary-element code Capytaine (Ancellin & Dias, JOSS 4(36), 2019) at one
representative low frequency for a list of draughts, and returns a
``floatdock.HydrodynamicTable``.

Capytaine is an optional dependency: it is imported only when the function is called, and
:func:`capytaine_available` tells whether it can be. The function is written against the
Capytaine 2.x API (``Mesh``, ``FloatingBody``, ``rigid_body_dofs``, ``RadiationProblem``,
``BEMSolver.solve_all``, ``assemble_dataset``).
"""

from __future__ import annotations

import importlib.util
from collections.abc import Sequence
from typing import Any

import numpy as np

from floatdock._core import HydrodynamicTable

#: Capytaine's names of the rigid-body DOFs, in floatdock's order.
DOF_NAMES: tuple[str, ...] = ("Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw")


def capytaine_available() -> bool:
    """Whether Capytaine can be imported (without importing it)."""
    return importlib.util.find_spec("capytaine") is not None


def capytaine_hydrodynamic_table(
    hull: Any,
    drafts: Sequence[float],
    *,
    omega: float = 0.2,
    rho: float = 1025.0,
    g: float = 9.80665,
    water_depth: float = np.inf,
) -> HydrodynamicTable:
    """Added mass and radiation damping of a hull vs draught, computed with Capytaine.

    For each draught T the hull mesh (body frame: x forward from the aft end, y to port, z up
    from the keel) is lowered by T so that the calm water surface is z = 0, clipped to its
    immersed part, and the six rigid-body radiation problems are solved at the angular
    frequency ``omega``. The rotation centre is the body origin, so the matrices are about the
    body origin in body axes (upright), as ``HydrodynamicTable`` expects.

    Parameters
    ----------
    hull
        A ``floatdock.Hull`` (anything with ``vertices`` (n, 3) and ``triangles`` (m, 3)
        arrays in the body frame, m).
    drafts
        Mean draughts T (m), increasing.
    omega
        Angular frequency of the radiation problems (rad/s), > 0; a low frequency
        representative of the slow motions of operations (radiation memory is neglected,
        PHYSICS.md §2).
    rho, g
        Water density (kg/m³) and gravity (m/s²).
    water_depth
        Water depth (m); ``inf`` for deep water.

    Returns
    -------
    HydrodynamicTable
        A(T) (kg, kg·m, kg·m²) and B(T) (N·s/m, N·s, N·m·s), symmetrised, with source
        ``"capytaine <version>, omega=<omega> rad/s"``.

    Raises
    ------
    ImportError
        If Capytaine is not installed (``pip install capytaine``).
    ValueError
        For a non-positive frequency or draught (and from ``HydrodynamicTable`` when a result
        fails its validation).
    """
    if not capytaine_available():
        raise ImportError(
            "capytaine_hydrodynamic_table needs Capytaine (an optional dependency): "
            "pip install capytaine"
        )
    import capytaine as cpt

    if not (omega > 0.0 and np.isfinite(omega)):
        raise ValueError(f"omega: {omega} rad/s; expected a finite positive frequency")
    drafts = [float(t) for t in drafts]
    if not drafts or any(not (t > 0.0 and np.isfinite(t)) for t in drafts):
        raise ValueError(f"drafts: {drafts} m; expected finite positive draughts")

    vertices = np.asarray(hull.vertices, dtype=float)
    triangles = np.asarray(hull.triangles, dtype=np.int64)
    # Capytaine's Mesh stores quadrilaterals; a triangle repeats its last vertex.
    faces = np.hstack([triangles, triangles[:, -1:]])
    added_mass = []
    damping = []
    solver = cpt.BEMSolver()
    for draft in drafts:
        lowered = vertices - np.array([0.0, 0.0, draft])
        mesh = cpt.Mesh(vertices=lowered, faces=faces, name=f"hull_T{draft:g}")
        body = cpt.FloatingBody(
            mesh=mesh, dofs=cpt.rigid_body_dofs(rotation_center=(0.0, 0.0, -draft))
        ).immersed_part()
        problems = [
            cpt.RadiationProblem(
                body=body, radiating_dof=dof, omega=omega, rho=rho, g=g, water_depth=water_depth
            )
            for dof in DOF_NAMES
        ]
        dataset = cpt.assemble_dataset(solver.solve_all(problems))
        select = {"radiating_dof": list(DOF_NAMES), "influenced_dof": list(DOF_NAMES)}
        a = dataset["added_mass"].sel(**select).squeeze().values
        b = dataset["radiation_damping"].sel(**select).squeeze().values
        added_mass.append(0.5 * (a + a.T))
        damping.append(0.5 * (b + b.T))
    return HydrodynamicTable(
        drafts,
        np.array(added_mass),
        np.array(damping),
        source=f"capytaine {cpt.__version__}, omega={omega:g} rad/s",
    )


__all__ = ["DOF_NAMES", "capytaine_available", "capytaine_hydrodynamic_table"]
