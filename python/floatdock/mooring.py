"""Mooring helpers: build the C++ line sets and rope/fender links from the model files.

The mechanics are C++ (``floatdock._core``: ``catenary``, ``MooringLineSet``,
``DockVesselLinks``); this module only turns the loaded model records
(:mod:`floatdock.io.mooring`) into them.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np

from floatdock import _core
from floatdock.errors import InputError
from floatdock.io.mooring import DockMooring, LineType, VesselMooring

catenary = _core.catenary
CatenarySolution = _core.CatenarySolution
MooringLineSet = _core.MooringLineSet
MooringLoad = _core.MooringLoad
DockVesselLinks = _core.DockVesselLinks

__all__ = [
    "CatenarySolution",
    "DockVesselLinks",
    "MooringLineSet",
    "MooringLoad",
    "catenary",
    "dock_line_set",
    "dock_vessel_links",
    "submerged_weight",
]


def submerged_weight(line_type: LineType, *, rho: float = 1025.0, g: float = 9.80665) -> float:
    """Submerged weight per length (N/m) of a line type: m g (1 − ρ_water/ρ_material).

    Parameters
    ----------
    line_type
        The section: ``mass_per_length`` in air (kg/m) and material ``density`` (kg/m³).
    rho
        Water density (kg/m³).
    g
        Gravitational acceleration (m/s²).
    """
    return line_type.mass_per_length * g * (1.0 - rho / line_type.density)


def dock_line_set(
    mooring: DockMooring,
    *,
    rho: float = 1025.0,
    g: float = 9.80665,
    tolerance: float = 1e-11,
    max_strain: float = 1.0,
) -> MooringLineSet:
    """The dock's catenary lines as a :class:`MooringLineSet`.

    Each anchor lies on the seabed (earth z = −water_depth), ``anchor_distance`` from its
    fairlead horizontally towards ``anchor_bearing`` (deg from +x towards +y), with the dock in
    its reference position (body axes along the earth axes, origin above the earth origin).

    Parameters
    ----------
    mooring
        ``DockModel.mooring`` from :func:`floatdock.load_dock`.
    rho, g
        Water density (kg/m³) and gravity (m/s²) for the submerged weight.
    tolerance, max_strain
        Catenary solver options (see :func:`floatdock.catenary`).
    """
    names, anchors, fairleads, length, ea, weight, friction = [], [], [], [], [], [], []
    for line in mooring.lines:
        line_type = mooring.line_types[line.line_type]
        bearing = math.radians(line.anchor_bearing)
        fx, fy, fz = line.fairlead
        names.append(line.name)
        fairleads.append((fx, fy, fz))
        anchors.append(
            (
                fx + line.anchor_distance * math.cos(bearing),
                fy + line.anchor_distance * math.sin(bearing),
                -mooring.water_depth,
            )
        )
        length.append(line.length)
        ea.append(line_type.axial_stiffness)
        weight.append(submerged_weight(line_type, rho=rho, g=g))
        friction.append(line.seabed_friction)
    return MooringLineSet(
        names,
        np.array(anchors, dtype=float),
        np.array(fairleads, dtype=float),
        length=np.array(length),
        ea=np.array(ea),
        weight=np.array(weight),
        seabed_friction=np.array(friction),
        tolerance=tolerance,
        max_strain=max_strain,
    )


def dock_vessel_links(
    mooring: VesselMooring,
    vessel_half_breadth: Callable[[float, float], float],
    *,
    vessel_origin_in_dock: tuple[float, float, float] | None = None,
    winch: bool = False,
) -> DockVesselLinks:
    """The vessel's ropes and fenders as :class:`DockVesselLinks`.

    Parameters
    ----------
    mooring
        ``VesselModel.mooring`` from :func:`floatdock.load_vessel`.
    vessel_half_breadth
        ``f(x, z)``: the vessel's half-breadth (m) at vessel-frame x and z; the vessel's side
        facing each fender is the vertical plane |y| = f(x, z) at the fender's height.
    vessel_origin_in_dock
        The vessel origin in the dock frame (m) where the ropes carry their pretension;
        default the file's ``docked_origin``.
    winch
        Hold every rope at its pretension with a constant-tension winch (ropes tended while the
        bodies move), instead of an elastic rope made fast at the reference pose.
    """
    origin = vessel_origin_in_dock or mooring.docked_origin
    if origin is None:
        raise InputError(
            "vessel_origin_in_dock: not given and the vessel's [mooring] has no docked_origin; "
            "expected the vessel origin in the dock frame (m)"
        )
    ox, _, oz = origin
    ropes = [
        {
            "name": rope.name,
            "vessel_point": np.array(rope.vessel_point, dtype=float),
            "dock_point": np.array(rope.dock_point, dtype=float),
            "ea": mooring.line_types[rope.line_type].axial_stiffness,
            "pretension": rope.pretension,
            **({"winch_tension": rope.pretension} if winch else {}),
        }
        for rope in mooring.ropes
    ]
    fenders = []
    for fender in mooring.fenders:
        x, y, z = fender.position
        side = 1.0 if y > 0.0 else -1.0
        x_s, z_s = x - ox, z - oz
        fenders.append(
            {
                "name": fender.name,
                "position": np.array(fender.position, dtype=float),
                "normal": np.array([0.0, -side, 0.0]),
                "thickness": fender.thickness,
                "stiffness": fender.stiffness,
                "vessel_point": np.array([x_s, side * vessel_half_breadth(x_s, z_s), z_s]),
                "vessel_normal": np.array([0.0, side, 0.0]),
            }
        )
    return DockVesselLinks(ropes, fenders, reference_vessel_origin=np.array(origin, dtype=float))
