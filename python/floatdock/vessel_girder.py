"""The docked vessel's hull girder as a beam (docs/physics.md §9, "The vessel's hull girder").

The engine bends the vessel like the dock: a Timoshenko beam on the vessel's slab stations,
loaded by its slabs' buoyancy, its weight along its length and the blocks at their contact
points. Its section and mass distributions come from the vessel file's ``[hull_girder]``
(``x`` with ``bending_stiffness``, ``shear_stiffness``, ``mass_per_length``,
``section_modulus``); what the file leaves out is estimated here from the main dimensions:

- E I from the class rules' minimum midship moment of inertia,
  I_min = 3 C_W L³ B (C_B + 0.7) cm⁴ (DNV Rules for Ships, Pt. 3 Ch. 1 Sec. 5; the same
  requirement as IACS UR S7's minimum section modulus W_min = C_W L² B (C_B + 0.7) cm³ times
  3 L/100), with the wave coefficient C_W of IACS UR S11 (:func:`wave_coefficient`), taken as
  constant along the length (the rules require it over the midship 0.4 L; toward the ends a
  real hull is less stiff and the blocks there are loaded less than this estimate says);
- the shear stiffness G k A and the section modulus from the thin-walled rectangular tube
  (breadth B, depth D, one thickness t) that has this I: I = t D² (B/2 + D/6), so
  t = I / (D² (B/2 + D/6)), shear area k A = 2 D t (the two sides), Z = 2 I / D;
- the mass along the length: a trapezoid (linear density) over the hull's length with the
  docking condition's mass and LCG, a triangle where the LCG is within L/6 of an end.

C_B is the docking condition's displacement over ρ L B T at its floating draught.
"""

from __future__ import annotations

import math

import numpy as np

from floatdock import _core
from floatdock.errors import InputError
from floatdock.io.vessel import VesselModel

#: Young's modulus and Poisson's ratio of hull steel (Pa, 1).
STEEL_E = 2.06e11
STEEL_POISSON = 0.3


def wave_coefficient(length: float) -> float:
    """IACS UR S11's wave coefficient C_W of a ship of rule length ``length`` (m)."""
    if length < 90.0:
        return 0.0792 * length
    if length <= 300.0:
        return 10.75 - ((300.0 - length) / 100.0) ** 1.5
    if length <= 350.0:
        return 10.75
    return 10.75 - ((length - 350.0) / 150.0) ** 1.5


def rule_moment_of_inertia(length: float, breadth: float, block_coefficient: float) -> float:
    """The rules' minimum midship moment of inertia 3 C_W L³ B (C_B + 0.7) cm⁴, in m⁴."""
    cm4 = 3.0 * wave_coefficient(length) * length**3 * breadth * (block_coefficient + 0.7)
    return cm4 * 1e-8


def _steel_section(
    second_moment: float, shear_area: float, modulus: float, depth: float, area: float
) -> _core.SectionProperties:
    """A steel section (E, ν of hull steel) with its neutral axis at mid-depth."""
    return _core.SectionProperties(
        youngs_modulus=STEEL_E,
        shear_modulus=STEEL_E / (2.0 * (1.0 + STEEL_POISSON)),
        area=area,
        neutral_axis_z=depth / 2.0,
        second_moment=second_moment,
        shear_area=shear_area,
        section_modulus_deck=modulus,
        section_modulus_bottom=modulus,
    )


def equivalent_box_section(
    second_moment: float, breadth: float, depth: float
) -> _core.SectionProperties:
    """The thin-walled rectangular tube of breadth × depth with moment of inertia I (m⁴)."""
    t = second_moment / (depth**2 * (breadth / 2.0 + depth / 6.0))
    area = 2.0 * (breadth + depth) * t
    return _steel_section(second_moment, 2.0 * depth * t, 2.0 * second_moment / depth, depth, area)


def trapezoid_mass_per_length(
    stations: np.ndarray, mass: float, lcg: float, x0: float, x1: float
) -> np.ndarray:
    """Mass per length on each element between ``stations`` (kg/m).

    The linear density on [x0, x1] with the mass and centroid ``lcg``, a triangle from the near
    end when a linear one would turn negative; the exact mass of each element over its length.
    """
    length = x1 - x0
    lo, hi = x0, x1
    if lcg < x0 + length / 3.0:
        hi = x0 + 3.0 * (lcg - x0)
    elif lcg > x1 - length / 3.0:
        lo = x1 - 3.0 * (x1 - lcg)
    span, middle = hi - lo, 0.5 * (lo + hi)
    c0 = mass / span
    c1 = 12.0 * mass * (lcg - middle) / span**3
    a = np.clip(stations[:-1], lo, hi)
    b = np.clip(stations[1:], lo, hi)
    # ∫ (c0 + c1 (x − middle)) dx over [a, b]
    element = c0 * (b - a) + 0.5 * c1 * ((b - middle) ** 2 - (a - middle) ** 2)
    return np.asarray(element / np.diff(stations), dtype=float)


def _element_average(x: np.ndarray, values: np.ndarray, stations: np.ndarray) -> np.ndarray:
    """The piecewise-linear ``values`` at ``x`` averaged over each element between stations."""
    out = np.empty(len(stations) - 1)
    for e in range(len(stations) - 1):
        grid = np.linspace(stations[e], stations[e + 1], 9)
        out[e] = np.trapezoid(np.interp(grid, x, values), grid) / (stations[e + 1] - stations[e])
    return out


def vessel_girder_model(
    vessel: VesselModel,
    sections: _core.HullSections,
    mass: float,
    lcg: float,
    draft: float,
    rho: float = 1025.0,
) -> _core.GirderModel:
    """The engine's hull girder of the vessel on its slab stations (see the module comment).

    ``mass``, ``lcg``: the docking condition's (after a scenario's overrides); ``draft``: its
    floating mean draught (m), for the block coefficient of the estimate.
    """
    girder = vessel.hull_girder
    stations = np.asarray(sections.stations, dtype=float)
    (x0, y0, z0), (x1, y1, z1) = vessel.hull_spec.bounds
    length, breadth, depth = x1 - x0, y1 - y0, z1 - z0
    if girder.bending_stiffness:
        x = np.asarray(girder.x)
        ei = _element_average(x, np.asarray(girder.bending_stiffness), stations)
        ga = _element_average(x, np.asarray(girder.shear_stiffness), stations)
        if girder.section_modulus:
            z = _element_average(x, np.asarray(girder.section_modulus), stations)
        else:
            z = 2.0 * ei / STEEL_E / depth
        g = STEEL_E / (2.0 * (1.0 + STEEL_POISSON))
        props = [
            _steel_section(ei_e / STEEL_E, ga_e / g, z_e, depth, ga_e / g)
            for ei_e, ga_e, z_e in zip(ei, ga, z, strict=True)
        ]
    else:
        block = mass / (rho * length * breadth * max(draft, 1e-3))
        section = equivalent_box_section(
            rule_moment_of_inertia(length, breadth, min(block, 1.0)), breadth, depth
        )
        if girder.section_modulus:
            least = float(np.min(girder.section_modulus))
            section = _steel_section(
                section.second_moment, section.shear_area, least, depth, section.area
            )
        props = [section]
    if girder.mass_per_length:
        per_length = _element_average(
            np.asarray(girder.x), np.asarray(girder.mass_per_length), stations
        )
        total = float(per_length @ np.diff(stations))
        if not math.isclose(total, mass, rel_tol=0.01):
            raise InputError(
                f"{vessel.source}: [hull_girder] mass_per_length: adds up to {total / 1e3:.1f} t; "
                f"expected the docking condition's mass {mass / 1e3:.1f} t within 1 %"
            )
        per_length *= mass / total
    else:
        per_length = trapezoid_mass_per_length(stations, mass, lcg, x0, x1)
    return _core.GirderModel(
        coupling=_core.GirderCoupling.one_way,
        sections=props,
        lightship_mass_per_length=per_length,
        point_mass_x=np.zeros(0),
        point_mass=np.zeros(0),
    )
