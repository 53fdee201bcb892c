"""The ballast piping network and the pump groups.

Nodes, links (pipes, valves, check valves, pumps), the valve and pump models they use, and the
pump groups. Here it is only loaded and checked (unique names, links between known nodes, known
models, positive sizes, valve tables reaching 90°, run-out flows above the rated flow) and the
defaults are filled in (entrance and exit losses of the boundary nodes, the pumps' run-out flow
and NPSH required); the hydraulics are C++ (docs/physics.md §6).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from itertools import pairwise
from types import MappingProxyType
from typing import ClassVar

from floatdock.io.hull import HullSpec
from floatdock.io.schema import (
    ArrayOf,
    Choice,
    Field,
    MapOf,
    Names,
    Numbers,
    Quantity,
    Record,
    Table,
    Text,
    closest,
)
from floatdock.io.tanks import Tank
from floatdock.io.units import ANGLE, DIMENSIONLESS, FLOW_RATE, LENGTH, PRESSURE, TIME

Vector3 = tuple[float, float, float]

_POSITIVE_LENGTH = Quantity(LENGTH, "positive")
_POSITION = Numbers(Quantity(LENGTH), size=3, what="a position [x, y, z]")
_NODE_NAME = Text(name=True, what="a node name")
_K = Quantity(DIMENSIONLESS, "nonnegative")

#: Entrance loss K of a boundary node (flow out of it into a pipe or valve): a sharp-edged
#: inlet flush with the wall (Idelchik diagram 3-1), as the engine's kSharpEntranceLoss.
ENTRANCE_LOSS = 0.5
#: Exit loss K of a boundary node (flow from a pipe or valve into it): the velocity head of a
#: submerged discharge is lost (Borda–Carnot; Idelchik diagram 4-1), kSubmergedExitLoss.
EXIT_LOSS = 1.0
#: Default run-out flow of a pump as a multiple of its rated flow: the top of the preferred
#: operating region, 70–120 % of the best-efficiency flow (ANSI/HI 9.6.3), kDefaultRunoutRatio.
RUNOUT_RATIO = 1.2
#: Suction specific speed S = n √Q / NPSH^(3/4) (rpm, m³/s, m) and rotational speed (rpm) of the
#: default NPSH required (:func:`default_npsh_required`): S = 165, 8,500 in US units, the
#: Hydraulic Institute's recommended limit (ANSI/HI 9.6.1), at 1450 rpm (four poles, 50 Hz).
SUCTION_SPECIFIC_SPEED = 165.0
DEFAULT_PUMP_RPM = 1450.0
#: Atmospheric pressure on the free surfaces (Pa) and vapour pressure of the water (Pa: fresh
#: water at 15 °C is 1.705 kPa, IAPWS-IF97; sea water about 2 % lower), for NPSH available.
ATMOSPHERIC_PRESSURE = 101325.0
VAPOUR_PRESSURE = 1700.0


def default_npsh_required(rated_flow: float) -> float:
    """NPSH required (m) at the rated point by the default rule: (n √Q_r / S)^(4/3).

    n = :data:`DEFAULT_PUMP_RPM`, S = :data:`SUCTION_SPECIFIC_SPEED`, Q_r in m³/s: the NPSH of
    an impeller at the Hydraulic Institute's suction-specific-speed limit. A pump's data sheet
    value (``npsh_required``) should replace it.
    """
    return float((DEFAULT_PUMP_RPM * rated_flow**0.5 / SUCTION_SPECIFIC_SPEED) ** (4.0 / 3.0))


VALVE_MODEL_TABLE = Table(
    fields=(
        Field(
            "opening",
            Numbers(Quantity(ANGLE, (0.0, 90.0)), min_size=2, ascending=True),
            doc="openings of the K table, deg (90 = fully open)",
        ),
        Field(
            "loss_coefficient",
            Numbers(Quantity(DIMENSIONLESS, "positive"), min_size=2),
            doc="K at each opening, non-increasing",
        ),
        Field(
            "travel",
            Quantity(ANGLE, (0.0, 360.0), open_low=True),
            required=False,
            default=90.0,
            doc="actuator stroke, deg",
        ),
        Field("travel_time", Quantity(TIME, "positive"), doc="time for the full stroke, s"),
    ),
    what="a valve model table",
)

PUMP_MODEL_TABLE = Table(
    fields=(
        Field("rated_flow", Quantity(FLOW_RATE, "positive"), doc="Q_r, m³/s"),
        Field("rated_head", Quantity(LENGTH, "positive"), doc="H_r at Q_r, m"),
        Field("shutoff_head", Quantity(LENGTH, "positive"), doc="H_0 at Q = 0, m"),
        Field(
            "max_flow",
            Quantity(FLOW_RATE, "positive"),
            required=False,
            doc="run-out flow Q_max at rated speed, m³/s (> rated_flow; default 1.2 rated_flow)",
        ),
        Field(
            "npsh_required",
            Quantity(LENGTH, "nonnegative"),
            required=False,
            doc="NPSH required at the rated point, m (0: not checked; default "
            "(1450 √Q_r / 165)^(4/3))",
        ),
    ),
    what="a pump model table",
)

_BOUNDARY_LOSSES = (
    Field(
        "entrance_loss_coefficient",
        _K,
        required=False,
        doc="K of the flow out of the node into a pipe or valve; default: [network]'s",
    ),
    Field(
        "exit_loss_coefficient",
        _K,
        required=False,
        doc="K of the flow from a pipe or valve into the node; default: [network]'s",
    ),
)

NODE_TABLE = Table(
    fields=(Field("name", _NODE_NAME),),
    variant_key="type",
    variants={
        "junction": (Field("position", _POSITION, doc="body frame, m"),),
        "tank": (
            Field(
                "position",
                _POSITION,
                required=False,
                doc="suction point, body frame, m; default: the tank's bottom centre",
            ),
            *_BOUNDARY_LOSSES,
        ),
        "sea_chest": (Field("position", _POSITION, doc="body frame, m"), *_BOUNDARY_LOSSES),
        "outlet": (Field("position", _POSITION, doc="body frame, m"), *_BOUNDARY_LOSSES),
    },
    what="a node table",
)

_ENDS = (
    Field("from", _NODE_NAME, doc="upstream node (positive flow from → to)"),
    Field("to", _NODE_NAME, doc="downstream node"),
)
_DIAMETER = Field("diameter", _POSITIVE_LENGTH, doc="inner diameter, m")

LINK_TABLE = Table(
    fields=(Field("name", Text(name=True, what="a link name")), *_ENDS),
    variant_key="type",
    variants={
        "pipe": (
            _DIAMETER,
            Field("length", _POSITIVE_LENGTH, doc="m"),
            Field(
                "roughness",
                Quantity(LENGTH, "nonnegative"),
                required=False,
                doc="absolute roughness, m; default: [network] roughness",
            ),
            Field(
                "loss_coefficient", _K, required=False, default=0.0, doc="sum of the fittings' K"
            ),
        ),
        "valve": (
            _DIAMETER,
            Field("model", Text(name=True, what="a [network.valve_model] name")),
            Field(
                "role",
                Choice(("tank", "flooding", "crossover", "other")),
                required=False,
                default="other",
                doc="what the valve is for",
            ),
        ),
        "check_valve": (
            _DIAMETER,
            Field("loss_coefficient", _K, required=False, default=0.0, doc="K when open"),
        ),
        "pump": (
            Field("model", Text(name=True, what="a [network.pump_model] name")),
            Field(
                "position",
                _POSITION,
                required=False,
                doc="the impeller's centre, body frame, m (its elevation sets the NPSH "
                "available); default: the from node's position",
            ),
        ),
    },
    what="a link table",
)

NETWORK_TABLE = Table(
    fields=(
        Field(
            "roughness",
            Quantity(LENGTH, "nonnegative"),
            required=False,
            doc="default absolute roughness of the pipes, m",
        ),
        Field(
            "entrance_loss_coefficient",
            _K,
            required=False,
            default=ENTRANCE_LOSS,
            doc="default K of the flow out of a boundary node into a pipe or valve",
        ),
        Field(
            "exit_loss_coefficient",
            _K,
            required=False,
            default=EXIT_LOSS,
            doc="default K of the flow from a pipe or valve into a boundary node",
        ),
        Field(
            "atmospheric_pressure",
            Quantity(PRESSURE, "positive"),
            required=False,
            default=ATMOSPHERIC_PRESSURE,
            doc="on the free surfaces, Pa (NPSH available)",
        ),
        Field(
            "vapour_pressure",
            Quantity(PRESSURE, "nonnegative"),
            required=False,
            default=VAPOUR_PRESSURE,
            doc="of the water, Pa (NPSH available)",
        ),
        Field("valve_model", MapOf(VALVE_MODEL_TABLE), required=False, default={}),
        Field("pump_model", MapOf(PUMP_MODEL_TABLE), required=False, default={}),
        Field("node", ArrayOf(NODE_TABLE, min_size=2)),
        Field("link", ArrayOf(LINK_TABLE, min_size=1)),
    ),
    what="a [network] table",
)

PUMP_GROUP_TABLE = Table(
    fields=(
        Field("name", Text(name=True, what="a pump group name")),
        Field("tanks", Names("tank names"), doc="the tanks the group's pump serves"),
        Field("pump", Text(name=True, what="the name of a pump link"), doc="the group's pump"),
    ),
    what="a pump group table",
)


@dataclass(frozen=True)
class ValveModel:
    """A butterfly-type valve model: K vs opening, and its actuator.

    Loss coefficient K at each opening (deg; 0 = closed, no flow); the actuator moves ``travel``
    degrees in ``travel_time`` seconds.
    """

    name: str
    opening: tuple[float, ...]
    loss_coefficient: tuple[float, ...]
    travel: float
    travel_time: float

    @property
    def rate(self) -> float:
        """Actuator speed, deg/s."""
        return self.travel / self.travel_time


@dataclass(frozen=True)
class PumpModel:
    """A centrifugal pump: H(Q) = H₀ − (H₀ − H_r)(Q/Q_r)² (m, Q in m³/s) up to its run-out.

    ``max_flow`` is the curve's valid range at rated speed (m³/s; beyond it the engine's head
    falls steeply, docs/physics.md §6) and ``npsh_required`` the NPSH required at the rated
    point (m; 0: not checked), both with their defaults filled in.
    """

    name: str
    rated_flow: float
    rated_head: float
    shutoff_head: float
    max_flow: float
    npsh_required: float

    @property
    def coefficients(self) -> tuple[float, float, float]:
        """(H₀, a₁, a₂) of H(Q) = H₀ + a₁Q + a₂Q² (docs/physics.md §6): m, s/m², s²/m⁵."""
        a2 = -(self.shutoff_head - self.rated_head) / self.rated_flow**2
        return self.shutoff_head, 0.0, a2


@dataclass(frozen=True)
class Node:
    """A network node: 'junction', 'tank' (named as its tank), 'sea_chest' or 'outlet'.

    ``position`` is in the body frame, m. A boundary node (not a junction) has the loss
    coefficients K of the flow out of it into a pipe or valve (entrance) and into it (exit);
    a junction has 0 for both (unused).
    """

    name: str
    type: str
    position: Vector3
    entrance_loss_coefficient: float = 0.0
    exit_loss_coefficient: float = 0.0


@dataclass(frozen=True)
class Pipe:
    """A straight pipe: diameter, length and roughness in m; fittings' loss coefficient K."""

    name: str
    from_node: str
    to_node: str
    diameter: float
    length: float
    roughness: float
    loss_coefficient: float

    type: ClassVar[str] = "pipe"


@dataclass(frozen=True)
class Valve:
    """A motorised valve of a [network.valve_model]; diameter in m.

    ``role``: 'tank', 'flooding', 'crossover' or 'other'.
    """

    name: str
    from_node: str
    to_node: str
    diameter: float
    model: str
    role: str

    type: ClassVar[str] = "valve"


@dataclass(frozen=True)
class CheckValve:
    """A non-return valve, open for flow from → to; diameter in m, K when open."""

    name: str
    from_node: str
    to_node: str
    diameter: float
    loss_coefficient: float

    type: ClassVar[str] = "check_valve"


@dataclass(frozen=True)
class Pump:
    """A pump of a [network.pump_model], delivering from → to.

    ``position``: the impeller's centre in the body frame (m), by default the from node's.
    """

    name: str
    from_node: str
    to_node: str
    model: str
    position: Vector3 = (0.0, 0.0, 0.0)

    type: ClassVar[str] = "pump"


Link = Pipe | Valve | CheckValve | Pump


@dataclass(frozen=True)
class Network:
    """The piping network: nodes, links and the models the links use (SI units)."""

    nodes: tuple[Node, ...]
    links: tuple[Link, ...]
    valve_models: Mapping[str, ValveModel]
    pump_models: Mapping[str, PumpModel]
    atmospheric_pressure: float = ATMOSPHERIC_PRESSURE
    vapour_pressure: float = VAPOUR_PRESSURE

    def node(self, name: str) -> Node:
        """The node of that name (KeyError if none)."""
        for node in self.nodes:
            if node.name == name:
                return node
        raise KeyError(name)

    def link(self, name: str) -> Link:
        """The link of that name (KeyError if none)."""
        for link in self.links:
            if link.name == name:
                return link
        raise KeyError(name)

    @property
    def pipes(self) -> tuple[Pipe, ...]:
        """The pipes, in file order."""
        return tuple(link for link in self.links if isinstance(link, Pipe))

    @property
    def valves(self) -> tuple[Valve, ...]:
        """The motorised valves, in file order."""
        return tuple(link for link in self.links if isinstance(link, Valve))

    @property
    def check_valves(self) -> tuple[CheckValve, ...]:
        """The check (non-return) valves, in file order."""
        return tuple(link for link in self.links if isinstance(link, CheckValve))

    @property
    def pumps(self) -> tuple[Pump, ...]:
        """The pumps, in file order."""
        return tuple(link for link in self.links if isinstance(link, Pump))


@dataclass(frozen=True)
class PumpGroup:
    """A pump group: its name, the tanks its pump serves, and the pump link's name."""

    name: str
    tanks: tuple[str, ...]
    pump: str


def network_from_record(record: Record, tanks: Mapping[str, Tank], hull: HullSpec) -> Network:
    """Build and check the network of a validated [network] table."""
    valve_models = {}
    for name, model in record["valve_model"].items():
        if len(model["loss_coefficient"]) != len(model["opening"]):
            raise model.error(
                "loss_coefficient",
                f"has {len(model['loss_coefficient'])} entries; expected one per opening "
                f"({len(model['opening'])})",
            )
        k = model["loss_coefficient"]
        if any(b > a for a, b in pairwise(k)):
            raise model.error(
                "loss_coefficient", "expected values that do not increase as the valve opens"
            )
        if model["opening"][-1] < 90.0:
            raise model.error(
                "opening",
                f"ends at {model['opening'][-1]:g} deg; expected the table to reach 90 deg "
                "(fully open): K above the last opening is not extrapolated",
            )
        valve_models[name] = ValveModel(
            name, model["opening"], k, model["travel"], model["travel_time"]
        )
    pump_models = {}
    for name, model in record["pump_model"].items():
        if model["shutoff_head"] <= model["rated_head"]:
            raise model.error(
                "shutoff_head", f"expected more than rated_head ({model['rated_head']:g} m)"
            )
        max_flow = model["max_flow"]
        if max_flow is None:
            max_flow = RUNOUT_RATIO * model["rated_flow"]
        elif max_flow <= model["rated_flow"]:
            raise model.error(
                "max_flow",
                f"expected a run-out flow above rated_flow ({model['rated_flow']:g} m³/s)",
            )
        npsh = model["npsh_required"]
        if npsh is None:
            npsh = default_npsh_required(model["rated_flow"])
        pump_models[name] = PumpModel(
            name,
            model["rated_flow"],
            model["rated_head"],
            model["shutoff_head"],
            max_flow,
            npsh,
        )

    seen: dict[str, Record] = {}
    nodes = []
    for item in record["node"]:
        _check_unique(item, seen)
        nodes.append(_node(item, tanks, hull, record))
    node_names = [node.name for node in nodes]
    positions = {node.name: node.position for node in nodes}
    links = []
    for item in record["link"]:
        _check_unique(item, seen)
        links.append(_link(item, node_names, valve_models, pump_models, record, positions))
    used = {end for link in links for end in (link.from_node, link.to_node)}
    for item, node in zip(record["node"], nodes, strict=True):
        if node.name not in used:
            raise item.error("name", "no link connects this node; expected a connected node")
    if record["vapour_pressure"] >= record["atmospheric_pressure"]:
        raise record.error(
            "vapour_pressure",
            f"expected less than atmospheric_pressure ({record['atmospheric_pressure']:g} Pa)",
        )
    return Network(
        tuple(nodes),
        tuple(links),
        MappingProxyType(valve_models),
        MappingProxyType(pump_models),
        record["atmospheric_pressure"],
        record["vapour_pressure"],
    )


def _check_unique(item: Record, seen: dict[str, Record]) -> None:
    name = item["name"]
    if name in seen:
        raise item.error(
            "name",
            f"also names {seen[name].where.label}; expected names unique among nodes and links",
        )
    seen[name] = item


def _node(item: Record, tanks: Mapping[str, Tank], hull: HullSpec, network: Record) -> Node:
    position = item["position"]
    if item["type"] == "tank":
        tank = tanks.get(item["name"])
        if tank is None:
            raise item.error(
                "name",
                f"is not a tank{closest(item['name'], list(tanks))}; expected a tank node named "
                "as its tank",
            )
        if position is None:
            position = tank.bottom_centre
        elif not all(
            low - 1e-9 <= p <= high + 1e-9
            for p, (low, high) in zip(position, _box(tank), strict=True)
        ):
            raise item.error("position", f'expected a point inside tank "{tank.name}"')
    outside = hull.box_outside(position, position)
    if outside is not None:
        raise item.error("position", f"{outside[1]}; expected a point within the hull")
    if item["type"] == "junction":
        return Node(item["name"], item["type"], position)
    entrance, exit_ = item["entrance_loss_coefficient"], item["exit_loss_coefficient"]
    return Node(
        item["name"],
        item["type"],
        position,
        network["entrance_loss_coefficient"] if entrance is None else entrance,
        network["exit_loss_coefficient"] if exit_ is None else exit_,
    )


def _box(tank: Tank) -> tuple[tuple[float, float], ...]:
    return tank.x, tank.y, tank.z


def _link(
    item: Record,
    node_names: list[str],
    valve_models: Mapping[str, ValveModel],
    pump_models: Mapping[str, PumpModel],
    network: Record,
    positions: Mapping[str, Vector3],
) -> Link:
    for end in ("from", "to"):
        if item[end] not in node_names:
            raise item.error(
                end,
                f"is not a node{closest(item[end], node_names)}; expected the name of a "
                "[[network.node]]",
            )
    if item["from"] == item["to"]:
        raise item.error("to", "is the same node as from; expected two different nodes")
    name, a, b = item["name"], item["from"], item["to"]
    kind = item["type"]
    if kind == "pipe":
        roughness = item["roughness"]
        if roughness is None:
            roughness = network["roughness"]
            if roughness is None:
                raise item.error(
                    "roughness",
                    "missing, and [network] has no roughness; expected a nonnegative length (m)",
                )
        return Pipe(
            name, a, b, item["diameter"], item["length"], roughness, item["loss_coefficient"]
        )
    if kind == "valve":
        _check_model(item, valve_models, "valve_model")
        return Valve(name, a, b, item["diameter"], item["model"], item["role"])
    if kind == "check_valve":
        return CheckValve(name, a, b, item["diameter"], item["loss_coefficient"])
    _check_model(item, pump_models, "pump_model")
    position = item["position"]
    return Pump(name, a, b, item["model"], positions[a] if position is None else position)


def _check_model(item: Record, models: Mapping[str, object], table: str) -> None:
    if item["model"] not in models:
        raise item.error(
            "model",
            f"is not a model{closest(item['model'], list(models))}; expected a "
            f"[network.{table}.NAME] table's name",
        )


def pump_groups_from_records(
    records: tuple[Record, ...], tanks: Mapping[str, Tank], network: Network | None
) -> tuple[PumpGroup, ...]:
    """Build and check the pump groups: known tanks, each in one group, a pump link each."""
    owner: dict[str, str] = {}
    names: set[str] = set()
    groups = []
    pumps = {p.name for p in network.pumps} if network else set()
    tank_nodes = {n.name for n in network.nodes if n.type == "tank"} if network else set()
    for item in records:
        if item["name"] in names:
            raise item.error("name", "is used twice; expected unique pump group names")
        names.add(item["name"])
        for tank in item["tanks"]:
            if tank not in tanks:
                raise item.error(
                    "tanks",
                    f'"{tank}" is not a tank{closest(tank, list(tanks))}; expected tank names',
                )
            if tank in owner:
                raise item.error(
                    "tanks",
                    f'"{tank}" is also in group "{owner[tank]}"; expected each tank in one group',
                )
            owner[tank] = item["name"]
            if tank not in tank_nodes:
                raise item.error(
                    "tanks",
                    f'"{tank}" has no tank node in [network]; expected a '
                    '[[network.node]] of type "tank" for each tank of a group',
                )
        if item["pump"] not in pumps:
            raise item.error(
                "pump",
                f"is not a pump link{closest(item['pump'], sorted(pumps))}; expected the "
                'name of a [[network.link]] of type "pump"',
            )
        groups.append(PumpGroup(item["name"], item["tanks"], item["pump"]))
    return tuple(groups)
