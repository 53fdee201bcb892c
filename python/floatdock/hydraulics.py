"""The ballast network: glue from a loaded [network] to the C++ model, and helpers.

The physics is C++ (``floatdock._core``: ``PipeNetwork``, ``NetworkInputs``, ``SteadySolver``,
``network_residual``, ``network_jacobian``; docs/physics.md §6); the engine's network classes and
functions (the spec, the model, its inputs, the steady solver, the friction law) are
re-exported here. This module converts a loaded
:class:`floatdock.io.network.Network` into a ``PipeNetwork`` (with optional holes from tanks to
the sea), fills ``NetworkInputs`` for a dock fixed upright at a draught, and solves.

Units: SI (m, m³/s); heads are piezometric heads in the earth frame (z up, calm water at 0);
valve openings in degrees (0 closed, 90 fully open).
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass

import numpy as np

from floatdock import _core
from floatdock._core import (
    FrictionLaw,
    LinkKind,
    LinkSpec,
    NetworkInputs,
    NetworkOptions,
    NetworkSpec,
    NodeKind,
    NodeSpec,
    PipeNetwork,
    SteadyOptions,
    SteadySolution,
    SteadySolver,
    SteadyStatus,
    build_pipe_network,
    darcy_friction_factor,
    solve_steady,
)
from floatdock.errors import InputError
from floatdock.io.network import CheckValve, Network, Pipe, Pump, Valve
from floatdock.io.tanks import Tank

_NODE_KINDS = {
    "junction": _core.NodeKind.junction,
    "tank": _core.NodeKind.tank,
    "sea_chest": _core.NodeKind.sea_chest,
    "outlet": _core.NodeKind.outlet,
}
_FRICTION = {
    "colebrook_white": _core.FrictionLaw.colebrook_white,
    "swamee_jain": _core.FrictionLaw.swamee_jain,
}

#: Kinematic viscosity of sea water at 15 °C, m²/s (ITTC 7.5-02-01-03, 2011).
SEA_WATER_VISCOSITY = 1.19e-6


@dataclass(frozen=True)
class Hole:
    """A hole (corrosion, damage) from a tank to the sea: an orifice Q = C_d A √(2 g Δh).

    ``position`` is the hole's point in the body frame (m), used for its sea head; default the
    tank node's position. ``area`` (m²) is the nominal area; the current area is an input
    (``NetworkInputs.orifice_area``), so a hole can open during a simulation.
    """

    name: str
    tank: str
    area: float
    discharge_coefficient: float = 0.61
    position: tuple[float, float, float] | None = None


def pipe_network(
    network: Network,
    *,
    holes: Iterable[Hole] = (),
    friction_law: str = "colebrook_white",
    kinematic_viscosity: float = SEA_WATER_VISCOSITY,
    g: float = 9.80665,
    density: float = 1025.0,
    closed_link_conductance: float | None = None,
    gate_band: float | None = None,
    regularisation_velocity: float | None = None,
    pump_regularisation_fraction: float | None = None,
) -> _core.PipeNetwork:
    """Build the C++ network model of a loaded [network] table.

    Parameters
    ----------
    network
        The loaded network (``floatdock.load_dock(path).network``).
    holes
        Holes from tanks to the sea; each adds a sea node ``"<name>.sea"`` and an orifice link
        ``name`` from the tank node to it.
    friction_law
        ``"colebrook_white"`` (default) or ``"swamee_jain"``.
    kinematic_viscosity
        ν, m²/s (default: sea water at 15 °C).
    g
        Gravity, m/s².
    density
        ρ of the water, kg/m³ (the pumps' NPSH available; default sea water).
    closed_link_conductance
        Leak conductance g_leak of a closed link, m²/s (default: the engine's 1e-9).
    gate_band
        Head band δ of the boundary in/outflow factors and check valves, m (default 0.01).
    regularisation_velocity
        v_ε of the regularised Q|Q| law, m/s (default 1e-3).
    pump_regularisation_fraction
        Q_ε of the pumps' curves as a fraction of the rated flow (default 1e-6).

    Returns
    -------
    floatdock._core.PipeNetwork
        Nodes and links in file order (holes last). Raises ``ValueError`` on bad input.
    """
    if friction_law not in _FRICTION:
        raise InputError(
            f"friction_law: {friction_law!r}; expected one of {', '.join(sorted(_FRICTION))}"
        )
    spec = _core.NetworkSpec()
    options = _core.NetworkOptions()
    options.friction_law = _FRICTION[friction_law]
    options.kinematic_viscosity = kinematic_viscosity
    options.g = g
    options.density = density
    options.atmospheric_pressure = network.atmospheric_pressure
    options.vapour_pressure = network.vapour_pressure
    if closed_link_conductance is not None:
        options.closed_link_conductance = closed_link_conductance
    if gate_band is not None:
        options.gate_band = gate_band
    if regularisation_velocity is not None:
        options.regularisation_velocity = regularisation_velocity
    if pump_regularisation_fraction is not None:
        options.pump_regularisation_fraction = pump_regularisation_fraction
    spec.options = options
    nodes = [
        _core.NodeSpec(
            node.name,
            _NODE_KINDS[node.type],
            node.entrance_loss_coefficient,
            node.exit_loss_coefficient,
        )
        for node in network.nodes
    ]
    links = [_link_spec(link, network) for link in network.links]
    tank_nodes = {node.name for node in network.nodes if node.type == "tank"}
    for hole in holes:
        if hole.tank not in tank_nodes:
            raise InputError(f"hole '{hole.name}': tank '{hole.tank}' has no tank node")
        # The orifice law holds the hole's whole loss: no entrance or exit loss on top.
        nodes.append(_core.NodeSpec(f"{hole.name}.sea", _core.NodeKind.sea_chest, 0.0, 0.0))
        link = _core.LinkSpec()
        link.name, link.kind = hole.name, _core.LinkKind.orifice
        link.from_node, link.to_node = hole.tank, f"{hole.name}.sea"
        link.area, link.discharge_coefficient = hole.area, hole.discharge_coefficient
        links.append(link)
    spec.nodes = nodes
    spec.links = links
    return _core.build_pipe_network(spec)


def _link_spec(link: Pipe | Valve | CheckValve | Pump, network: Network) -> _core.LinkSpec:
    spec = _core.LinkSpec()
    spec.name, spec.from_node, spec.to_node = link.name, link.from_node, link.to_node
    if isinstance(link, Pipe):
        spec.kind = _core.LinkKind.pipe
        spec.diameter, spec.length = link.diameter, link.length
        spec.roughness, spec.loss_coefficient = link.roughness, link.loss_coefficient
    elif isinstance(link, Valve):
        model = network.valve_models[link.model]
        spec.kind = _core.LinkKind.valve
        spec.diameter = link.diameter
        spec.valve_opening = np.asarray(model.opening, dtype=float)
        spec.valve_loss_coefficient = list(model.loss_coefficient)
    elif isinstance(link, CheckValve):
        spec.kind = _core.LinkKind.check_valve
        spec.diameter, spec.loss_coefficient = link.diameter, link.loss_coefficient
    else:
        pump = network.pump_models[link.model]
        h0, a1, a2 = pump.coefficients
        spec.kind = _core.LinkKind.pump
        spec.shutoff_head, spec.head_linear, spec.head_quadratic = h0, a1, a2
        spec.rated_flow = pump.rated_flow
        spec.max_flow = pump.max_flow
        spec.npsh_required = pump.npsh_required
        spec.position = list(link.position)
    return spec


def upright_inputs(
    model: _core.PipeNetwork,
    network: Network,
    tanks: Iterable[Tank],
    draft: float,
    *,
    tank_levels: Mapping[str, float] | None = None,
    valve_openings: Mapping[str, float] | None = None,
    pump_speeds: Mapping[str, float] | None = None,
    failed_pumps: Iterable[str] = (),
    stuck_valves: Mapping[str, float] | None = None,
    power_loss: bool = False,
    holes: Iterable[Hole] = (),
    air_heads: Mapping[str, float] | None = None,
) -> _core.NetworkInputs:
    """Network inputs for a dock fixed upright (no heel or trim) at ``draft``.

    Earth-frame elevation of a body point: z_W = z − draft (also the pumps' elevations, for
    their NPSH available). Boundary heads: a tank node, its
    water level (body z, default: full, the tank top) − draft + its air head (default 0,
    vented); a sea chest or hole, 0 when submerged, else its elevation with outflow factor 0
    (it cannot give water); an outlet, max(z_W, 0). Tank factors: outflow 0 for an empty tank
    (level at or below its suction point), inflow 0 for a full one.

    Parameters
    ----------
    model, network, tanks
        The C++ model, the loaded network it was built from, the dock's tanks.
    draft
        Draught at the marks, m.
    tank_levels
        Water level per tank, body-frame z, m (default: full).
    valve_openings
        Commanded opening per valve name, deg (default: 0 = closed for every valve).
    pump_speeds
        Relative speed per pump name (default 1 = running at rated speed).
    failed_pumps, stuck_valves, power_loss
        Malfunctions: failed pump names; valve name → stuck opening (deg); all pumps off.
    holes
        The holes given to :func:`pipe_network` (for their sea heads).
    air_heads
        Air pressure head per tank, m (default 0: vented).
    """
    tank_by_name = {tank.name: tank for tank in tanks}
    inputs = _core.NetworkInputs(model)
    levels = dict(tank_levels or {})
    air = dict(air_heads or {})
    hole_position = {f"{h.name}.sea": h.position for h in holes}
    hole_tank = {f"{h.name}.sea": h.tank for h in holes}
    heads, outflow, inflow = [], [], []
    for name in model.boundary_names:
        out_factor = in_factor = 1.0
        if name in hole_tank:
            position = hole_position[name] or network.node(hole_tank[name]).position
            z = position[2] - draft
            head = 0.0 if z < 0.0 else z
            out_factor = 1.0 if z < 0.0 else 0.0
        else:
            node = network.node(name)
            z = node.position[2] - draft
            if node.type == "tank":
                tank = tank_by_name[name]
                level = levels.get(name, tank.z[1])
                head = level - draft + air.get(name, 0.0)
                out_factor = 0.0 if level <= node.position[2] else 1.0
                in_factor = 0.0 if level >= tank.z[1] else 1.0
            elif node.type == "sea_chest":
                head = 0.0 if z < 0.0 else z
                out_factor = 1.0 if z < 0.0 else 0.0
            else:
                head = max(z, 0.0)
        heads.append(head)
        outflow.append(out_factor)
        inflow.append(in_factor)
    inputs.boundary_head = np.array(heads)
    inputs.outflow_factor = np.array(outflow)
    inputs.inflow_factor = np.array(inflow)
    inputs.valve_opening = _by_name(model.valve_names, valve_openings or {}, 0.0, "valve")
    inputs.pump_speed = _by_name(model.pump_names, pump_speeds or {}, 1.0, "pump")
    failed = set(failed_pumps)
    _check_names(failed, model.pump_names, "pump")
    inputs.pump_failed = [name in failed for name in model.pump_names]
    stuck = dict(stuck_valves or {})
    _check_names(stuck, model.valve_names, "valve")
    inputs.valve_stuck = [name in stuck for name in model.valve_names]
    inputs.valve_stuck_opening = np.array([stuck.get(name, 90.0) for name in model.valve_names])
    inputs.power_loss = power_loss
    pumps = {link.name: link for link in network.pumps}
    inputs.pump_elevation = np.array([pumps[name].position[2] - draft for name in model.pump_names])
    inputs.check(model)
    return inputs


def _check_names(names: Iterable[str], known: list[str], what: str) -> None:
    for name in names:
        if name not in known:
            raise InputError(f"{what} '{name}': not a {what} of the network")


def _by_name(
    names: list[str], values: Mapping[str, float], default: float, what: str
) -> np.ndarray:
    _check_names(values, names, what)
    return np.array([float(values.get(name, default)) for name in names])


@dataclass(frozen=True)
class NetworkSolution:
    """A steady network solution (SI units, heads in the earth frame).

    ``link_flow`` (m³/s, + from → to) and ``node_head`` (m) by name; ``pump_flow``,
    ``pump_head`` (m), ``pump_npsh_available`` and ``pump_npsh_required`` (m) and the flags
    ``pump_runout`` and ``pump_cavitating`` (docs/physics.md §6) by pump name;
    ``boundary_inflow`` (m³/s, + into the tank or sea) by boundary node name; the raw
    ``state`` [Q; h] for warm starts.
    """

    report: _core.SteadyReport
    state: np.ndarray
    link_flow: dict[str, float]
    node_head: dict[str, float]
    pump_flow: dict[str, float]
    pump_head: dict[str, float]
    boundary_inflow: dict[str, float]
    pump_npsh_available: dict[str, float]
    pump_npsh_required: dict[str, float]
    pump_runout: dict[str, bool]
    pump_cavitating: dict[str, bool]


def solve(
    model: _core.PipeNetwork,
    inputs: _core.NetworkInputs,
    initial_state: np.ndarray | None = None,
    solver: _core.SteadySolver | None = None,
) -> NetworkSolution:
    """Steady solve of ``model`` for ``inputs`` (warm start from ``initial_state``).

    Returns a :class:`NetworkSolution`; check ``report.converged``.
    """
    solver = solver or _core.SteadySolver(model)
    start = _core.initial_state(model, inputs) if initial_state is None else initial_state
    result = solver.solve(inputs, np.asarray(start, dtype=float))
    state = np.array(result.state)
    heads = _core.node_heads(model, inputs, state)
    pump_heads = _core.pump_heads(model, inputs, state)
    inflows = _core.boundary_inflows(model, state)
    conditions = _core.pump_conditions(model, inputs, state)
    flows = state[: model.link_count]
    pumps = model.pump_names

    def by_pump(key: str) -> list:
        return np.asarray(conditions[key]).tolist()

    return NetworkSolution(
        report=result.report,
        state=state,
        link_flow=dict(zip(model.link_names, flows.tolist(), strict=True)),
        node_head=dict(zip(model.node_names, heads.tolist(), strict=True)),
        pump_flow={name: float(flows[model.link_index(name)]) for name in model.pump_names},
        pump_head=dict(zip(model.pump_names, pump_heads.tolist(), strict=True)),
        boundary_inflow=dict(zip(model.boundary_names, inflows.tolist(), strict=True)),
        pump_npsh_available=dict(zip(pumps, by_pump("npsh_available"), strict=True)),
        pump_npsh_required=dict(zip(pumps, by_pump("npsh_required"), strict=True)),
        pump_runout={p: bool(v) for p, v in zip(pumps, by_pump("runout"), strict=True)},
        pump_cavitating={p: bool(v) for p, v in zip(pumps, by_pump("cavitating"), strict=True)},
    )


def jacobian_matrix(
    model: _core.PipeNetwork, inputs: _core.NetworkInputs, state: np.ndarray
) -> np.ndarray:
    """The analytic Jacobian ∂r/∂[Q; h] as a dense array (state_size × state_size)."""
    values = _core.network_jacobian(model, inputs, state)
    n = model.state_size
    dense = np.zeros((n, n))
    starts = model.column_starts
    rows = model.row_indices
    for column in range(n):
        for k in range(starts[column], starts[column + 1]):
            dense[rows[k], column] = values[k]
    return dense


__all__ = [
    "SEA_WATER_VISCOSITY",
    "FrictionLaw",
    "Hole",
    "LinkKind",
    "LinkSpec",
    "NetworkInputs",
    "NetworkOptions",
    "NetworkSolution",
    "NetworkSpec",
    "NodeKind",
    "NodeSpec",
    "PipeNetwork",
    "SteadyOptions",
    "SteadySolution",
    "SteadySolver",
    "SteadyStatus",
    "build_pipe_network",
    "darcy_friction_factor",
    "jacobian_matrix",
    "pipe_network",
    "solve",
    "solve_steady",
    "upright_inputs",
]
