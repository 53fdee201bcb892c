"""Rigid-body dynamics: the engine's formulae of the 6-DOF equations of motion (docs/physics.md §3).

Low-level building blocks, for checking the engine by hand or building on it; the coupled
simulation (:mod:`floatdock.simulation`) uses them inside C++. From ``floatdock._core``: the
mass properties (:class:`RigidBodyProperties`), Fossen's rigid-body mass matrix M_RB and
Coriolis–centripetal matrix C(ν), the weight as a wrench, the Newton–Euler residual, damping
from fractions of critical, and the heel/trim/yaw ↔ rotation-matrix conversions (angles in
degrees, docs/conventions.md). Defined here: :func:`matrix_about_origin`, a 6×6 generalised mass or
damping about another point moved to the body origin, and :data:`DOF_LABELS`.

DOFs are ordered surge, sway, heave, roll, pitch, yaw; matrices about the body origin (aft
end, centreline, keel) in body axes; ν = (v_WBo_B, w_WB_B) in m/s and rad/s.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from floatdock._core import (
    RigidBodyProperties,
    coriolis_centripetal_force,
    coriolis_centripetal_matrix,
    damping_from_critical_fraction,
    gravity_wrench_vector,
    heel_trim_yaw_from_rotation,
    newton_euler_residual,
    rigid_body_mass_matrix,
    rotation_from_heel_trim_yaw,
)
from floatdock.errors import InputError

#: floatdock's names of the DOFs (netCDF coordinates, messages).
DOF_LABELS: tuple[str, ...] = ("surge", "sway", "heave", "roll", "pitch", "yaw")



def _skew(r: np.ndarray) -> np.ndarray:
    """S(r) with S(r) w = r × w."""
    return np.array([[0.0, -r[2], r[1]], [r[2], 0.0, -r[0]], [-r[1], r[0], 0.0]])


def matrix_about_origin(matrix: Any, reference: Sequence[float]) -> np.ndarray:
    """A 6×6 generalised mass or damping about a point P, moved to the body origin O.

    The velocity of P is v_P = v_O + w × r_OP, i.e. ν_P = H(r) ν_O with
    H(r) = [[I, −S(r)], [0, I]] and r = r_OP (Fossen 2011, "Handbook of Marine Craft
    Hydrodynamics and Motion Control", §3.3, eq. 3.28–3.29); kinetic energy (or dissipated
    power) is invariant, so M_O = Hᵀ M_P H. Axes are unchanged (body axes).

    Parameters
    ----------
    matrix
        6×6 about P (surge … yaw), SI units.
    reference
        P in the body frame (m).

    Returns
    -------
    numpy.ndarray
        The 6×6 matrix about the body origin.
    """
    m = np.asarray(matrix, dtype=float)
    r = np.asarray(reference, dtype=float)
    if m.shape != (6, 6) or r.shape != (3,):
        raise InputError(
            f"matrix_about_origin: shapes {m.shape}, {r.shape}; expected (6, 6) and (3,)"
        )
    h = np.eye(6)
    h[:3, 3:] = -_skew(r)
    return h.T @ m @ h


__all__ = [
    "DOF_LABELS",
    "RigidBodyProperties",
    "coriolis_centripetal_force",
    "coriolis_centripetal_matrix",
    "damping_from_critical_fraction",
    "gravity_wrench_vector",
    "heel_trim_yaw_from_rotation",
    "matrix_about_origin",
    "newton_euler_residual",
    "rigid_body_mass_matrix",
    "rotation_from_heel_trim_yaw",
]
