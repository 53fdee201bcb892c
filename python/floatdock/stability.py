"""Righting-lever curves: a typed view on the engine's GZ arrays."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from floatdock import _core


@dataclass(frozen=True)
class GzCurve:
    """GZ curve of a floating body, one entry per requested heel.

    Attributes
    ----------
    heel : heels (deg, + = starboard down)
    gz : righting lever y_G − y_B in the earth frame (m); positive restores
    kn : lever of the keel point, −y_B (m); GZ + KG sin(heel) when TCG = 0
    draft : mid-ship mark reading (m)
    trim : trim (deg, + = bow down)
    converged : whether the balance at that heel converged
    """

    heel: npt.NDArray[np.float64]
    gz: npt.NDArray[np.float64]
    kn: npt.NDArray[np.float64]
    draft: npt.NDArray[np.float64]
    trim: npt.NDArray[np.float64]
    converged: npt.NDArray[np.bool_]


def gz_curve(
    hull: _core.Hull | _core.HullSections,
    mass: float,
    cog: Sequence[float] | np.ndarray,
    heels: Sequence[float] | np.ndarray,
    *,
    free_trim: bool = True,
    rho: float = 1025.0,
    g: float = 9.80665,
    tanks: _core.TankSet | None = None,
    volumes: Sequence[float] | np.ndarray | None = None,
) -> GzCurve:
    """Righting levers at `heels` (deg) for `mass` (kg) at `cog` (body x, y, z, m).

    With ``free_trim`` the pitch moment is balanced at each heel; otherwise the trim stays at
    its upright equilibrium value. Heels are solved in the order given, each starting from the
    previous solution. Ballast water in ``tanks`` (volumes in m³ per tank) is re-levelled at
    every heel, so its free surfaces reduce GZ as they do in the dock.
    """
    arrays = _core._gz_curve(
        hull, float(mass), np.asarray(cog, dtype=float), [float(h) for h in heels],
        free_trim=free_trim, rho=rho, g=g, tanks=tanks,
        volumes=None if volumes is None else np.asarray(volumes, dtype=float),
    )
    return GzCurve(**arrays)


def curves_of_form(
    hull: _core.Hull | _core.HullSections,
    drafts: Sequence[float],
    *,
    rho: float = 1025.0,
    g: float = 9.80665,
) -> dict[str, npt.NDArray[np.float64]]:
    """Upright hydrostatics at each mid-ship draught (m), as arrays keyed by name.

    Keys: draft, volume (m³), displacement (kg), lcb, kb, waterplane_area (m²), lcf, i_t, i_l
    (m⁴), bmt, bml, kmt, kml (m), tpc (kg per cm immersion), mctc (kg·m per cm trim).
    """
    return dict(_core._curves_of_form(hull, [float(d) for d in drafts], rho=rho, g=g))
