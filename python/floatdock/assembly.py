"""Assembly: the engine's model of a dock (and its vessel) and the initial state of a run.

Builds the C++ ``floatdock._core.CoupledModel`` from a loaded dock file (hull slabs, tanks,
ballast network, mooring, girder, rail cranes, the vessel and its docking blocks), finds the
initial state a scenario asks for (ballast levelled to a draught, static equilibrium, offsets
for free-decay tests) and starts the engine's ``Simulation`` there (:func:`build_simulation`).
Running the scenario's phases and actions on it is :mod:`floatdock.simulation`. The engine's
classes of the coupled model (:class:`CoupledModel`, :class:`Environment`, :class:`BodyMotion`,
:class:`BoundaryBinding`, :class:`BoundaryKind`) and of the vessel's bottom for the docking
blocks (:class:`HeightMap`, :func:`hull_bottom_height_map`) are re-exported here.

Assumptions of the assembly (documented here because the model files do not carry them):
- lightship inertia: the distributed lightship mass has radii of gyration 0.35 B about x and
  L/√12 about y and z about its centre (a uniform girder; typical barge values), the point
  masses (cranes) are points;
- tank water enters the mass matrix as point masses at the water centroids (docs/physics.md §5);
- added mass and radiation damping: the model file's [hydrodynamics] table (FD150 and RV115
  ship Capytaine tables at each mode's natural frequency, scripts/make_hydrodynamic_tables.py),
  else the documented box ESTIMATE ``box_hydrodynamic_table`` (strip theory: DNV-RP-C205
  coefficients for the added mass, the 2-D Haskind relation for the damping) at draughts from
  0.25 m to the top deck; the scenario's fraction of critical per DOF is added on top as the
  viscous part (docs/physics.md §2).
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from floatdock import _core
from floatdock._core import (
    BodyMotion,
    BoundaryBinding,
    BoundaryKind,
    CoupledModel,
    Environment,
    HeightMap,
    hull_bottom_height_map,
)
from floatdock.errors import InputError
from floatdock.girder import girder_section_properties
from floatdock.hydraulics import Hole, pipe_network
from floatdock.io.dock import Blocks, DockModel
from floatdock.io.hull import UDockHull
from floatdock.io.scenario import Scenario
from floatdock.io.vessel import VesselModel
from floatdock.model_check import dock_stations, tank_set
from floatdock.mooring import dock_line_set, dock_vessel_links
from floatdock.vessel_girder import vessel_girder_model

#: Leak conductance of a closed valve in the coupled simulation, m²/s (see assemble_dock).
CLOSED_LINK_CONDUCTANCE = 1e-6

#: Head band of the tanks' empty/full gates, m (see assemble_dock).
GATE_BAND = 0.05

#: v_ε of the regularised Q|Q| law in the coupled simulation, m/s (see assemble_dock).
REGULARISATION_VELOCITY = 1e-2

#: Q_ε of the pump curves as a fraction of the rated flow (see assemble_dock).
PUMP_REGULARISATION_FRACTION = 1e-3

#: Radius of gyration of the distributed lightship about x, as a fraction of the breadth.
ROLL_GYRATION_FRACTION = 0.35


@dataclass
class DockAssembly:
    """The engine model of a dock and the pieces it was built from."""

    model: _core.CoupledModel
    sections: _core.HullSections
    tanks: _core.TankSet
    network: _core.PipeNetwork
    lightship: _core.RigidBodyProperties
    length: float
    breadth: float
    vessel: VesselAssembly | None = None
    vessel_pose: tuple[tuple[float, float, float], float, float] | None = None


def lightship_properties(
    dock: DockModel, *, rail_cranes: bool = True
) -> _core.RigidBodyProperties:
    """Mass, CoG and inertia of the lightship (distributed mass + point masses).

    ``rail_cranes=False`` leaves out the point masses on a rail (the engine's cranes, which
    are states of the run, not part of the rigid lightship).
    """
    (x0, y0, _), (x1, y1, _) = dock.hull_spec.bounds
    ls = dock.lightship
    span = ls.x_end - ls.x_start if ls.x_end > ls.x_start else x1 - x0
    k = np.array(
        [ROLL_GYRATION_FRACTION * (y1 - y0), span / math.sqrt(12.0), span / math.sqrt(12.0)]
    )
    parts = [(ls.mass, np.array([ls.lcg, ls.tcg, ls.vcg]), ls.mass * np.diag(k**2))]
    parts += [
        (p.mass, np.array(p.position, dtype=float), np.zeros((3, 3)))
        for p in ls.point_masses
        if rail_cranes or p.rail is None
    ]
    mass = sum(m for m, _, _ in parts)
    cog = sum(m * c for m, c, _ in parts) / mass
    inertia = np.zeros((3, 3))
    for m, c, i in parts:
        r = c - cog
        inertia += i + m * (r @ r * np.eye(3) - np.outer(r, r))
    return _core.RigidBodyProperties(mass=mass, p_BoBcm_B=cog, I_Bcm_B=inertia)


def rail_cranes(dock: DockModel) -> list[_core.RailCrane]:
    """The engine's rail cranes: the dock's point masses with a ``rail``, in file order."""
    return [
        _core.RailCrane(
            p.name,
            mass=p.mass,
            position=np.array(p.position, dtype=float),
            x_min=p.rail.x_min,
            x_max=p.rail.x_max,
            rolling_resistance=p.rail.rolling_resistance,
            travel_speed=p.rail.travel_speed,
            acceleration=p.rail.acceleration,
        )
        for p in dock.lightship.point_masses
        if p.rail is not None
    ]


def dock_decks(dock: DockModel) -> _core.DockDecks:
    """The decks of a U-section dock (for freeboards and the sinking event)."""
    spec = dock.hull_spec
    if not isinstance(spec, UDockHull):
        raise InputError(
            f"{dock.source}: [hull] type '{spec.type}': the coupled simulation needs a "
            "'u_dock' hull (pontoon deck and wing walls) for its freeboards and events"
        )
    return _core.DockDecks(
        spec.length, spec.breadth, spec.pontoon_depth, spec.wall_width, spec.wall_top
    )


def assemble_dock(
    dock: DockModel,
    *,
    rho: float = 1025.0,
    g: float = 9.80665,
    water_depth: float = 1.0e4,
    motion: str = "free",
    mooring: bool = True,
    damping_ratio: Sequence[float] = (0.05,) * 6,
    holes: Sequence[Hole] = (),
    hydrodynamics: _core.HydrodynamicTable | None = None,
    girder: str = "one_way",
) -> DockAssembly:
    """The engine's ``CoupledModel`` of a loaded dock.

    Parameters
    ----------
    dock
        ``floatdock.load_dock(path)``; it needs a u_dock hull, tanks and a [network].
    rho, g, water_depth
        Environment (kg/m³, m/s², m).
    motion
        ``"free"`` (6-DOF) or ``"fixed"`` (held at its initial pose).
    mooring
        Use the dock's [mooring] lines (if it has any).
    damping_ratio
        Fraction of critical damping per DOF (surge … yaw).
    holes
        Holes from tanks to the sea (closed at the start; opened by ``set_orifice_area``).
    hydrodynamics
        Added mass / damping table; default the dock file's ``[hydrodynamics]`` table, else
        the box estimate (see the module docstring).
    girder
        The girder's coupling: ``"none"``, ``"one_way"`` or ``"two_way"`` (docs/physics.md §9);
        without a ``[girder]`` in the dock file there is no bending analysis.
    """
    if dock.network is None:
        raise InputError(f"{dock.source}: the dock has no [network]; expected ballast piping")
    if motion not in ("free", "fixed"):
        raise InputError(f"motion: {motion!r}; expected 'free' or 'fixed'")
    hull = dock.hull()
    sections = _core.HullSections(hull, dock_stations(dock))
    tanks = tank_set(dock)
    network = pipe_network(
        dock.network,
        holes=holes,
        g=g,
        density=rho,
        closed_link_conductance=CLOSED_LINK_CONDUCTANCE,
        gate_band=GATE_BAND,
        regularisation_velocity=REGULARISATION_VELOCITY,
        pump_regularisation_fraction=PUMP_REGULARISATION_FRACTION,
    )
    (x0, y0, _), (x1, y1, z1) = dock.hull_spec.bounds
    length, breadth = x1 - x0, y1 - y0
    model = _core.CoupledModel()
    model.environment = _core.Environment(rho=rho, g=g, water_depth=water_depth)
    model.motion = _core.BodyMotion.free if motion == "free" else _core.BodyMotion.fixed
    lightship = lightship_properties(dock)
    body = _core.FloatingBodyModel()
    # The cranes on rails are states of the run: the rigid lightship leaves them out.
    body.mass = lightship_properties(dock, rail_cranes=False)
    model.cranes = rail_cranes(dock)
    body.sections = sections
    model.decks = dock_decks(dock)
    model.tanks = tanks
    model.network = network
    tank_index = {t.name: i for i, t in enumerate(dock.tanks)}
    hole_by_node = {f"{h.name}.sea": h for h in holes}
    bindings = []
    for name in network.boundary_names:
        if name in tank_index:
            bindings.append(_core.BoundaryBinding(_core.BoundaryKind.tank, tank_index[name]))
        elif name in hole_by_node:
            hole = hole_by_node[name]
            position = hole.position or dock.network.node(hole.tank).position
            bindings.append(_core.BoundaryBinding(_core.BoundaryKind.sea, -1, position))
        else:
            node = dock.network.node(name)
            kind = _core.BoundaryKind.outlet if node.type == "outlet" else _core.BoundaryKind.sea
            bindings.append(_core.BoundaryBinding(kind, -1, node.position))
    model.boundaries = bindings
    valves = {v.name: v for v in dock.network.valves}
    model.valve_rate = [
        dock.network.valve_models[valves[name].model].rate for name in _valve_names(network)
    ]
    if mooring and dock.mooring is not None and dock.mooring.lines:
        model.mooring = dock_line_set(dock.mooring, rho=rho, g=g)
    if hydrodynamics is None:
        hydrodynamics = dock.hydrodynamics  # the dock file's [hydrodynamics] table, if any
    if hydrodynamics is None:
        drafts = np.linspace(0.25, z1, 40)
        hydrodynamics = _core.box_hydrodynamic_table(
            length=length, breadth=breadth, drafts=drafts.tolist(), rho=rho, g=g
        )
    body.hydrodynamics = hydrodynamics
    body.damping_ratio = np.asarray(damping_ratio, dtype=float)
    model.dock = body
    if dock.girder is not None and girder != "none":
        model.girder = girder_model(dock, sections, girder)
    model.validate()
    return DockAssembly(model, sections, tanks, network, lightship, length, breadth)


def girder_model(dock: DockModel, sections: _core.HullSections, coupling: str) -> _core.GirderModel:
    """The engine's girder of a dock: its plate section and the lightship along its slabs.

    The distributed lightship (``[lightship] mass`` over ``x_start … x_end``, uniform) is
    spread over the slabs it covers (kg/m per slab); the point masses (cranes) stay points
    (those on a rail are loaded by the engine at their current x, not here).
    """
    if coupling not in ("one_way", "two_way"):
        raise InputError(f"girder: {coupling!r}; expected 'none', 'one_way' or 'two_way'")
    if dock.girder is None:
        raise InputError(f"{dock.source}: the dock has no [girder]; expected one for its beam")
    x = np.asarray(sections.stations, dtype=float)
    ls = dock.lightship
    density = ls.mass / (ls.x_end - ls.x_start)
    overlap = np.clip(np.minimum(x[1:], ls.x_end) - np.maximum(x[:-1], ls.x_start), 0.0, None)
    per_length = density * overlap / np.diff(x)
    fixed = [p for p in ls.point_masses if p.rail is None]
    return _core.GirderModel(
        coupling=getattr(_core.GirderCoupling, coupling),
        sections=[girder_section_properties(dock.girder)],
        lightship_mass_per_length=per_length,
        point_mass_x=np.array([p.position[0] for p in fixed], dtype=float),
        point_mass=np.array([p.mass for p in fixed], dtype=float),
    )


def _valve_names(network: _core.PipeNetwork) -> list[str]:
    return list(network.valve_names)


# --- the vessel ---------------------------------------------------------------------------------

#: Radii of gyration of a ship about its CoG, as fractions of breadth (x) and length (y, z):
#: 0.35 B and 0.25 L, the usual design values (e.g. DNV-RP-C205 §7; Fossen 2011, §7.1).
SHIP_GYRATION_FRACTIONS = (0.35, 0.25, 0.25)


@dataclass
class VesselAssembly:
    """The engine model of the docked vessel and the pieces it was built from."""

    model: _core.VesselModel
    sections: _core.HullSections
    mass: _core.RigidBodyProperties
    length: float
    breadth: float


def vessel_properties(vessel: VesselModel) -> _core.RigidBodyProperties:
    """Mass, CoG and inertia of the vessel in its docking condition.

    Radii of gyration :data:`SHIP_GYRATION_FRACTIONS` of its breadth and length.
    """
    (x0, y0, _), (x1, y1, _) = vessel.hull_spec.bounds
    c = vessel.docking_condition
    kx, ky, kz = SHIP_GYRATION_FRACTIONS
    radii = np.array([kx * (y1 - y0), ky * (x1 - x0), kz * (x1 - x0)])
    return _core.RigidBodyProperties.from_radii_of_gyration(
        c.mass, np.array([c.lcg, c.tcg, c.vcg]), radii
    )


def assemble_vessel(
    vessel: VesselModel, *, rho: float = 1025.0, damping_ratio: Sequence[float] = (0.05,) * 6
) -> VesselAssembly:
    """The engine's ``VesselModel`` of a loaded vessel.

    Mass properties, hull slabs (knuckles and every 5 m), the vessel file's [hydrodynamics]
    table or else the box estimate for its length and breadth (documented, like the dock's;
    docs/physics.md §2), and the hull-bottom height map
    (0.5 m grid) for the docking blocks.
    """
    hull = vessel.hull()
    (x0, y0, _), (x1, y1, z1) = hull.bounds
    length, breadth = x1 - x0, y1 - y0
    stations = sorted(set(_core.HullSections.knuckles(hull)) | set(np.arange(x0, x1, 5.0).tolist()))
    sections = _core.HullSections(hull, stations)
    body = _core.FloatingBodyModel()
    body.mass = vessel_properties(vessel)
    body.sections = sections
    body.hydrodynamics = vessel.hydrodynamics or _core.box_hydrodynamic_table(
        length=length, breadth=breadth, drafts=np.linspace(0.25, z1, 40).tolist(), rho=rho
    )
    body.damping_ratio = np.asarray(damping_ratio, dtype=float)
    model = _core.VesselModel()
    model.body = body
    xs = np.arange(x0, x1 + 1e-9, 0.5)
    ys = np.arange(y0, y1 + 1e-9, 0.5)
    model.bottom = _core.hull_bottom_height_map(hull, xs.tolist(), ys.tolist())
    return VesselAssembly(model, sections, body.mass, length, breadth)


#: Hunt–Crossley damping of the docking blocks, s/m: about 20 % of critical for the vessel's
#: vertical mode on the FD150 blocks (ζ ≈ 0.04 α, floatdock/contact/block_law.hpp), so that a
#: landing does not ring; a coefficient of restitution of about 0.5 at 0.1 m/s.
BLOCK_DAMPING = 5.0


def docking_blocks(blocks: Blocks) -> _core.DockingBlocks:
    """The engine's docking blocks of a dock model's [blocks].

    The wood-crushing law (docs/physics.md §4, docs/reference_dock.md), cap tops at
    ``blocks.top`` on the pontoon deck.
    """
    cap_area = blocks.cap_area
    if blocks.crushing_pressure is not None and blocks.crushed_stiffness is not None:
        law = _core.BlockLaw.wood_crushing(
            blocks.stiffness,
            blocks.crushed_stiffness,
            blocks.crushing_pressure,
            cap_area,
            damping=BLOCK_DAMPING,
        )
    else:
        law = _core.BlockLaw.linear(blocks.stiffness, damping=BLOCK_DAMPING)
    names = [b.name for b in blocks.blocks]
    positions = np.array([[b.x, b.y, blocks.top] for b in blocks.blocks], dtype=float)
    return _core.DockingBlocks(
        names, positions, law=law, cap_area=cap_area, friction_coefficient=blocks.friction
    )


def static_block_penetration(vessel: VesselAssembly, blocks: Blocks, x: float) -> float:
    """The blocks' compression under the vessel at rest on them (m).

    W / (n k) with n the blocks under the lowest (flat) part of its bottom, the vessel origin
    at x in the dock frame.
    """
    bottom = vessel.model.bottom
    if bottom is None:  # pragma: no cover - assemble_vessel sets it
        raise InputError("static_block_penetration: the vessel model has no bottom height map")
    heights = np.array([bottom.height_at(b.x - x, b.y) for b in blocks.blocks])
    valid = heights[np.isfinite(heights)]
    if len(valid) == 0:
        return 0.0
    n = int(np.sum(np.isfinite(heights) & (heights <= valid.min() + 1e-3)))
    return vessel.mass.mass * 9.80665 / (max(n, 1) * blocks.stiffness)


def _half_breadth(hull: _core.Hull) -> Callable[[float, float], float]:
    """f(x, z): the hull's half-breadth near vessel-frame (x, z), from its mesh vertices."""
    vertices = np.asarray(hull.vertices)

    def f(x: float, z: float) -> float:
        near = vertices[(np.abs(vertices[:, 0] - x) < 2.0) & (np.abs(vertices[:, 2] - z) < 2.0)]
        if len(near) == 0:
            near = vertices[np.abs(vertices[:, 0] - x) < 5.0]
        return float(np.abs(near[:, 1]).max()) if len(near) else 0.0

    return f


# --- the initial state -------------------------------------------------------------------------


@dataclass(frozen=True)
class InitialPose:
    """Where a run starts: body-origin position (m), heel and trim (deg), tank volumes (m³)."""

    position: tuple[float, float, float]
    heel: float
    trim: float
    volumes: np.ndarray
    draft: float


def origin_height(length: float, draft: float, heel: float, trim: float) -> float:
    """Earth z of the body origin when the mark at x = L/2 reads ``draft`` (angles in deg).

    The body point (L/2, 0, draft) lies on the water plane: z_o = −(R (L/2, 0, T))_z with
    R = R_y(trim) R_x(heel) (docs/conventions.md).
    """
    phi, theta = math.radians(heel), math.radians(trim)
    # (R_y(θ) R_x(φ) p)_z = −sin θ p_x + cos θ (sin φ p_y + cos φ p_z)
    return -(-math.sin(theta) * 0.5 * length + math.cos(theta) * math.cos(phi) * draft)


def level_volumes(assembly: DockAssembly, level: float) -> np.ndarray:
    """Volumes (m³) of every tank filled to one common body-z level (upright)."""
    out = []
    for tank in assembly.tanks.tanks:
        (_x0, _y0, z0), (_x1, _y1, z1) = np.asarray(tank.bounds)
        fraction = min(max((level - z0) / (z1 - z0), 0.0), 1.0)
        out.append(fraction * tank.capacity)
    return np.array(out)


def _equilibrium(
    assembly: DockAssembly,
    volumes: np.ndarray,
    rho: float,
    extra: tuple[float, np.ndarray] | None = None,
) -> _core.EquilibriumResult:
    """The dock's equilibrium with its tank water.

    Plus an ``extra`` (mass, dock-frame centre): a vessel resting on the blocks.
    """
    ls = assembly.lightship
    mass, cog = ls.mass, np.asarray(ls.p_BoBcm_B)
    if extra is not None:
        m, c = extra
        cog = (mass * cog + m * np.asarray(c)) / (mass + m)
        mass += m
    return _core.equilibrium(
        assembly.sections, mass, cog, tanks=assembly.tanks, volumes=volumes, rho=rho
    )


def ballast_to_draft(
    assembly: DockAssembly,
    draft: float,
    rho: float,
    extra: tuple[float, np.ndarray] | None = None,
) -> np.ndarray:
    """Tank volumes at one common level such that the dock floats at ``draft``.

    Bisection on the level; with an optional ``extra`` (mass, dock-frame centre) on board.
    """
    lo, hi = 0.0, max(t.bounds[1][2] for t in assembly.tanks.tanks)
    empty = _equilibrium(assembly, level_volumes(assembly, lo), rho, extra)
    if empty.converged and empty.draft >= draft:
        raise InputError(
            f"[initial] draft {draft:g} m: the empty dock already floats at {empty.draft:.3f} m; "
            "expected a draught above it"
        )
    full = _equilibrium(assembly, level_volumes(assembly, hi), rho, extra)
    if full.converged and full.draft < draft:
        raise InputError(
            f"[initial] draft {draft:g} m: even with every tank full the dock floats at "
            f"{full.draft:.3f} m; expected a draught it can reach"
        )
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        e = _equilibrium(assembly, level_volumes(assembly, mid), rho, extra)
        if e.status == "sinks" or (e.converged and e.draft > draft):
            hi = mid
        else:
            lo = mid
        if hi - lo < 1e-9:
            break
    return level_volumes(assembly, 0.5 * (lo + hi))


def vessel_on_blocks_mass(scenario: Scenario) -> tuple[float, np.ndarray] | None:
    """The vessel's mass and dock-frame centre when it starts on the blocks, else None."""
    settings = scenario.vessel
    if settings is None or not scenario.initial.vessel_on_blocks:
        return None
    c = settings.model.docking_condition
    top = _blocks(scenario).top
    return c.mass, np.array([settings.x + c.lcg, c.tcg, top + c.vcg])


def _blocks(scenario: Scenario) -> Blocks:
    """The dock's [blocks], which a vessel starting on them needs (the loader checks it)."""
    if scenario.dock.blocks is None:
        raise InputError(
            f"{scenario.source}: [initial] vessel_on_blocks needs a dock with [blocks]"
        )
    return scenario.dock.blocks


def initial_pose(scenario: Scenario, assembly: DockAssembly) -> InitialPose:
    """The scenario's initial state (see docs/scenarios.md, [initial])."""
    init = scenario.initial
    extra = vessel_on_blocks_mass(scenario)
    names = [t.name for t in assembly.tanks.tanks]
    if init.ballast == "level":
        if init.draft is None:
            raise InputError(f"{scenario.source}: [initial] ballast = 'level' needs a draft")
        volumes = ballast_to_draft(assembly, init.draft, scenario.rho, extra)
    else:
        volumes = np.array([init.tank_volume.get(n, 0.0) for n in names], dtype=float)
    if scenario.dock_motion == "fixed":
        # Held at the given draught, heel and trim, whatever its weight.
        if init.draft is None:
            raise InputError(f"{scenario.source}: [initial] dock_motion = 'fixed' needs a draft")
        draft, heel, trim = float(init.draft), init.heel, init.trim
        z = origin_height(assembly.length, draft, heel, trim)
        return InitialPose((0.0, 0.0, z), heel, trim, volumes, draft)
    e = _equilibrium(assembly, volumes, scenario.rho, extra)
    if not e.converged:
        raise InputError(
            f"{scenario.source}: [initial]: no floating equilibrium for the initial ballast "
            f"({e.status}: {e.message})"
        )
    z_eq = origin_height(assembly.length, e.draft, e.heel, e.trim)
    heel, trim = e.heel + init.heel, e.trim + init.trim
    # Offsets rotate the dock about the point of the waterplane above its centre of flotation,
    # which stays on the water (the displacement changes only to second order), then heave.
    x_f, y_f = e.hydrostatics.cof
    phi, theta = math.radians(e.heel), math.radians(e.trim)
    z_f = (-z_eq + math.sin(theta) * x_f - math.cos(theta) * math.sin(phi) * y_f) / (
        math.cos(theta) * math.cos(phi)
    )
    z = -_earth_z((x_f, y_f, z_f), 0.0, heel, trim) + init.heave
    return InitialPose((0.0, 0.0, z), heel, trim, volumes, e.draft)


def _earth_z(p_body: Sequence[float], z_origin: float, heel: float, trim: float) -> float:
    phi, theta = math.radians(heel), math.radians(trim)
    x, y, zb = p_body
    return (
        z_origin - math.sin(theta) * x + math.cos(theta) * (math.sin(phi) * y + math.cos(phi) * zb)
    )


# --- the engine simulation at the initial state ------------------------------------------------


def build_simulation(
    scenario: Scenario, assembly: DockAssembly | None = None
) -> tuple[_core.Simulation, DockAssembly, InitialPose]:
    """The engine simulation of a scenario, started at its initial state (step API)."""
    if assembly is None:
        assembly = assemble_dock(
            scenario.dock,
            rho=scenario.rho,
            g=scenario.g,
            water_depth=scenario.water_depth,
            motion=scenario.dock_motion,
            mooring=scenario.mooring,
            damping_ratio=scenario.damping_ratio,
            holes=scenario.holes,
            girder=scenario.girder_coupling,
        )
    pose = initial_pose(scenario, assembly)
    add_vessel(scenario, assembly, pose)
    s = scenario.solver
    sim = _core.Simulation(
        assembly.model,
        relative_tolerance=s.relative_tolerance,
        absolute_tolerance_scale=s.absolute_tolerance_scale,
        max_step=s.max_step,
        linear_solver=s.linear_solver,
        output_interval=s.output_interval,
        capsize_heel=scenario.limits.capsize_heel,
        capsize_trim=scenario.limits.capsize_trim,
    )
    valves = sim.valve_names
    openings = np.array([scenario.initial.valve_opening.get(v, 0.0) for v in valves], dtype=float)
    for name, speed in scenario.initial.pump_speed.items():
        sim.set_pump_speed(name, speed)
    vessel: dict[str, Any] = {}
    if assembly.vessel_pose is not None:
        position, heel, trim = assembly.vessel_pose
        vessel = {"vessel_position": np.array(position), "vessel_heel": heel, "vessel_trim": trim}
    sim.start(
        np.array(pose.position),
        heel=pose.heel,
        trim=pose.trim,
        volumes=pose.volumes,
        valve_openings=openings,
        **vessel,
    )
    return sim, assembly, pose


def add_vessel(scenario: Scenario, assembly: DockAssembly, pose: InitialPose) -> None:
    """Put the scenario's vessel into the dock's model.

    Afloat at its own equilibrium with its origin at [vessel] x in the dock frame, on the
    dock's centreline (or resting on the blocks with ``vessel_on_blocks``), its ropes and fenders
    laid out from that start (held by winches at their pretension, or made fast there).
    """
    settings = scenario.vessel
    if settings is None:
        return
    vessel = assemble_vessel(settings.model, rho=scenario.rho, damping_ratio=settings.damping_ratio)
    mass = vessel.mass
    e = _core.equilibrium(vessel.sections, mass.mass, np.asarray(mass.p_BoBcm_B), rho=scenario.rho)
    if not e.converged:
        raise InputError(
            f"{scenario.source}: [vessel]: the vessel has no floating equilibrium "
            f"({e.status}: {e.message})"
        )
    rot_wd = np.asarray(_core.rotation_from_heel_trim_yaw(pose.heel, pose.trim, 0.0))
    p_wd = np.asarray(pose.position)
    blocks = scenario.dock.blocks
    if scenario.initial.vessel_on_blocks:
        # Resting on the block tops, pressed in by its static share W/(n k) on the n blocks under
        # its flat bottom, so that the blocks carry it from the start.
        blocks = _blocks(scenario)
        p_ds = np.array(
            [settings.x, 0.0, blocks.top - static_block_penetration(vessel, blocks, settings.x)]
        )
        p_ws = p_wd + rot_wd @ p_ds
        heel, trim = pose.heel, pose.trim
    else:
        z_origin = origin_height(vessel.length, e.draft, e.heel, e.trim)
        p_ws = p_wd + rot_wd @ np.array([settings.x, 0.0, 0.0])
        p_ws[1], p_ws[2] = 0.0, z_origin
        p_ds = rot_wd.T @ (p_ws - p_wd)  # the vessel origin in the dock frame
        heel, trim = e.heel, e.trim
        if blocks is not None and p_ds[2] <= blocks.top:
            raise InputError(
                f"{scenario.source}: [vessel]: afloat at {e.draft:.2f} m the vessel's keel is "
                f"{p_ds[2]:.2f} m above the dock's keel, below the block tops ({blocks.top:g} m); "
                "expected the dock deeper ([initial] draft) so that the vessel floats clear"
            )
    model = assembly.model
    if model.girder is not None and scenario.vessel_hull_girder == "flexible":
        # The vessel's hull girder, bent with the dock's (docs/physics.md §9).
        vessel.model.girder = vessel_girder_model(
            settings.model,
            vessel.sections,
            mass.mass,
            float(np.asarray(mass.p_BoBcm_B)[0]),
            e.draft,
            scenario.rho,
        )
    model.vessel = vessel.model
    if blocks is not None:
        if settings.block_friction is not None:  # the [vessel] block_friction override
            blocks = dataclasses.replace(blocks, friction=settings.block_friction)
        model.blocks = docking_blocks(blocks)
    if settings.model.mooring is not None:
        model.vessel_links = dock_vessel_links(
            settings.model.mooring,
            _half_breadth(settings.model.hull()),
            vessel_origin_in_dock=tuple(p_ds),
            winch=settings.ropes == "winch",
        )
    # The engine checks at every output whether the vessel has slid off the blocks.
    from floatdock.safety import RESTING_FRACTION, SLIDING_SPEED, SlideCheck

    slide = SlideCheck.from_scenario(scenario)
    if slide is not None:
        model.slide_off = _core.SlideOffCheck(
            slide.lcg, slide.limit, resting_fraction=RESTING_FRACTION, sliding_speed=SLIDING_SPEED
        )
    model.validate()
    assembly.vessel = vessel
    assembly.vessel_pose = (tuple(p_ws), heel, trim)


__all__ = [
    "BLOCK_DAMPING",
    "CLOSED_LINK_CONDUCTANCE",
    "GATE_BAND",
    "PUMP_REGULARISATION_FRACTION",
    "REGULARISATION_VELOCITY",
    "ROLL_GYRATION_FRACTION",
    "SHIP_GYRATION_FRACTIONS",
    "BodyMotion",
    "BoundaryBinding",
    "BoundaryKind",
    "CoupledModel",
    "DockAssembly",
    "Environment",
    "HeightMap",
    "InitialPose",
    "VesselAssembly",
    "add_vessel",
    "assemble_dock",
    "assemble_vessel",
    "ballast_to_draft",
    "build_simulation",
    "dock_decks",
    "docking_blocks",
    "girder_model",
    "hull_bottom_height_map",
    "initial_pose",
    "level_volumes",
    "lightship_properties",
    "origin_height",
    "rail_cranes",
    "static_block_penetration",
    "vessel_on_blocks_mass",
    "vessel_properties",
]
