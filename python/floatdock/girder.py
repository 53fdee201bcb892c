"""The dock girder as a beam: section properties and beam model from a loaded dock model.

Turns the ``[girder]`` table of a dock file (:class:`floatdock.io.Girder`: plates, Young's
modulus, Poisson's ratio) into :class:`SectionProperties` and a :class:`BeamModel` with nodes
at given stations (docs/physics.md §9). No physics is computed here: the section sums and the beam
FE are the C++ engine's (``cpp/include/floatdock/structure/``), whose classes (:class:`Plate`,
:class:`SectionProperties`, :class:`BeamModel`, :class:`BeamSolver`, :class:`BeamResult`) and
:func:`section_properties_from_plates` are re-exported here.

Conventions (body frame, SI): x forward from the aft end (m), z up from the keel (m); loads
and deflections positive up; bending moment sagging positive; stresses tension positive.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from floatdock._core import (
    BeamModel,
    BeamResult,
    BeamSolver,
    Plate,
    SectionProperties,
    section_properties_from_plates,
)
from floatdock.io.dock import Girder

__all__ = [
    "BeamModel",
    "BeamResult",
    "BeamSolver",
    "Plate",
    "SectionProperties",
    "girder_beam_model",
    "girder_plates",
    "girder_section_properties",
    "section_properties_from_plates",
]


def girder_plates(girder: Girder) -> list[Plate]:
    """The girder's plates as engine :class:`Plate` objects.

    Parameters
    ----------
    girder
        The ``girder`` of a loaded dock model (``floatdock.load_dock(path).girder``).

    Returns
    -------
    list of Plate
        Thickness and width (m), orientation, centre (y, z) (m, body frame).
    """
    return [
        Plate(thickness=p.thickness, width=p.width, orientation=p.orientation, y=p.y, z=p.z)
        for p in girder.plates
    ]


def girder_section_properties(girder: Girder) -> SectionProperties:
    """Section properties of the girder's plate section.

    Parameters
    ----------
    girder
        The ``girder`` of a loaded dock model.

    Returns
    -------
    SectionProperties
        E, G (Pa); area (m²); neutral axis height (m above the keel); I about the neutral axis
        (m⁴); shear area (m², the vertical plates); section moduli at deck and bottom (m³).
    """
    return section_properties_from_plates(
        girder_plates(girder), girder.youngs_modulus, girder.poisson_ratio
    )


def girder_beam_model(
    girder: Girder,
    stations: Sequence[float] | np.ndarray,
    *,
    foundation_stiffness: float | Sequence[float] | np.ndarray | None = None,
    support: str = "chord",
    theory: str = "timoshenko",
) -> BeamModel:
    """A beam model of the girder with nodes at ``stations`` and a uniform section.

    Parameters
    ----------
    girder
        The ``girder`` of a loaded dock model.
    stations
        Node positions x_0 < … < x_n (m, body x), e.g. the slab stations.
    foundation_stiffness
        Optional Winkler modulus k (N/m²): one value or one per element (e.g. the buoyancy
        spring ρ g B of the waterplane breadth B).
    support
        ``"chord"`` (deflection relative to the chord through the ends; the free–free girder),
        ``"clamped"`` or ``"foundation"``.
    theory
        ``"timoshenko"`` or ``"euler_bernoulli"``.

    Returns
    -------
    BeamModel
    """
    foundation = None
    if foundation_stiffness is not None:
        foundation = np.atleast_1d(np.asarray(foundation_stiffness, dtype=float))
    return BeamModel(
        np.asarray(stations, dtype=float),
        girder_section_properties(girder),
        foundation_stiffness=foundation,
        support=support,
        theory=theory,
    )
