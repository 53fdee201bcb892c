"""Mooring: line types, dock mooring lines, vessel ropes and fenders.

The dock's catenary lines run to anchors; the vessel's ropes to the dock; the fenders sit on the
dock's walls. Loaded and checked here; the mechanics are C++.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from types import MappingProxyType

from floatdock.io.hull import HullSpec
from floatdock.io.schema import (
    ArrayOf,
    Field,
    MapOf,
    Numbers,
    Quantity,
    Record,
    Table,
    Text,
    closest,
)
from floatdock.io.units import (
    ANGLE,
    DENSITY,
    DIMENSIONLESS,
    FORCE,
    LENGTH,
    MASS_PER_LENGTH,
    STIFFNESS,
)

Vector3 = tuple[float, float, float]

_POSITIVE_LENGTH = Quantity(LENGTH, "positive")
_POSITION = Numbers(Quantity(LENGTH), size=3, what="a position [x, y, z]")

LINE_TYPE_TABLE = Table(
    fields=(
        Field("material", Text(what="a material description"), doc='e.g. "studless chain"'),
        Field("diameter", _POSITIVE_LENGTH, doc="nominal diameter, m"),
        Field(
            "mass_per_length",
            Quantity(MASS_PER_LENGTH, "nonnegative"),
            required=False,
            default=0.0,
            doc="mass per unit length in air, kg/m",
        ),
        Field("axial_stiffness", Quantity(FORCE, "positive"), doc="EA, N"),
        Field(
            "density",
            Quantity(DENSITY, "positive"),
            required=False,
            default=7850.0,
            doc="density of the material, kg/m³, for the submerged weight",
        ),
    ),
    what="a line type table",
)

MOORING_LINE_TABLE = Table(
    fields=(
        Field("name", Text(name=True, what="a line name")),
        Field("line_type", Text(name=True, what="a [mooring.line_type] name")),
        Field("fairlead", _POSITION, doc="dock body frame, m"),
        Field("length", _POSITIVE_LENGTH, doc="unstretched length, m"),
        Field(
            "anchor_distance",
            _POSITIVE_LENGTH,
            doc="horizontal distance from the fairlead to the anchor, m",
        ),
        Field(
            "anchor_bearing",
            Quantity(ANGLE, (-360.0, 360.0)),
            doc="direction to the anchor from +x towards +y (port), deg",
        ),
        Field(
            "seabed_friction",
            Quantity(DIMENSIONLESS, "nonnegative"),
            required=False,
            default=0.0,
            doc="friction coefficient on the seabed",
        ),
    ),
    what="a mooring line table",
)

DOCK_MOORING_TABLE = Table(
    fields=(
        Field("water_depth", _POSITIVE_LENGTH, doc="design water depth, m"),
        Field("line_type", MapOf(LINE_TYPE_TABLE)),
        Field("line", ArrayOf(MOORING_LINE_TABLE, min_size=1)),
    ),
    what="a [mooring] table",
)

ROPE_TABLE = Table(
    fields=(
        Field("name", Text(name=True, what="a rope name")),
        Field("line_type", Text(name=True, what="a [mooring.line_type] name")),
        Field("vessel_point", _POSITION, doc="on the vessel, vessel body frame, m"),
        Field("dock_point", _POSITION, doc="on the dock, dock body frame, m"),
        Field("pretension", Quantity(FORCE, "nonnegative"), doc="N"),
    ),
    what="a rope table",
)

FENDER_TABLE = Table(
    fields=(
        Field("name", Text(name=True, what="a fender name")),
        Field("position", _POSITION, doc="centre of the fender's wall face, dock body frame, m"),
        Field("thickness", _POSITIVE_LENGTH, doc="uncompressed thickness, m"),
        Field("stiffness", Quantity(STIFFNESS, "positive"), doc="N/m, compression only"),
    ),
    what="a fender table",
)

VESSEL_MOORING_TABLE = Table(
    fields=(
        Field(
            "docked_origin",
            _POSITION,
            required=False,
            doc="informative: the vessel origin in the dock frame the points were chosen for",
        ),
        Field("line_type", MapOf(LINE_TYPE_TABLE)),
        Field("rope", ArrayOf(ROPE_TABLE), required=False, default=()),
        Field("fender", ArrayOf(FENDER_TABLE), required=False, default=()),
    ),
    what="a [mooring] table",
)


@dataclass(frozen=True)
class LineType:
    """A line's section: diameter (m), mass per length in air (kg/m), EA (N), density (kg/m³)."""

    name: str
    material: str
    diameter: float
    mass_per_length: float
    axial_stiffness: float
    density: float


@dataclass(frozen=True)
class MooringLine:
    """A dock mooring line from a fairlead to an anchor on the seabed.

    Fairlead in the dock frame (m), unstretched length (m); the anchor is ``anchor_distance`` (m)
    from the fairlead horizontally, towards ``anchor_bearing`` (deg from +x towards +y, with the
    dock in its reference position).
    """

    name: str
    line_type: str
    fairlead: Vector3
    length: float
    anchor_distance: float
    anchor_bearing: float
    seabed_friction: float


@dataclass(frozen=True)
class DockMooring:
    """The dock's mooring: design water depth (m), line types and lines."""

    water_depth: float
    line_types: Mapping[str, LineType]
    lines: tuple[MooringLine, ...]


@dataclass(frozen=True)
class Rope:
    """A tension-only rope: vessel point (vessel frame, m), dock point (dock frame, m), N."""

    name: str
    line_type: str
    vessel_point: Vector3
    dock_point: Vector3
    pretension: float


@dataclass(frozen=True)
class Fender:
    """A compression-only fender on a dock wall, facing the centreline.

    Position of its wall face (dock frame, m), thickness (m), stiffness (N/m).
    """

    name: str
    position: Vector3
    thickness: float
    stiffness: float


@dataclass(frozen=True)
class VesselMooring:
    """The vessel's ropes and fenders, and the docked position they were laid out for."""

    docked_origin: Vector3 | None
    line_types: Mapping[str, LineType]
    ropes: tuple[Rope, ...]
    fenders: tuple[Fender, ...]


def _line_types(record: Record) -> Mapping[str, LineType]:
    return MappingProxyType(
        {
            name: LineType(
                name,
                t["material"],
                t["diameter"],
                t["mass_per_length"],
                t["axial_stiffness"],
                t["density"],
            )
            for name, t in record["line_type"].items()
        }
    )


def _unique(items: tuple[Record, ...], what: str) -> None:
    seen: set[str] = set()
    for item in items:
        if item["name"] in seen:
            raise item.error("name", f"is used twice; expected unique {what} names")
        seen.add(item["name"])


def _known_type(item: Record, line_types: Mapping[str, LineType]) -> LineType:
    name = item["line_type"]
    if name not in line_types:
        raise item.error(
            "line_type",
            f"is not a line type{closest(name, list(line_types))}; expected a "
            "[mooring.line_type.NAME] table's name",
        )
    return line_types[name]


def dock_mooring_from_record(record: Record, hull: HullSpec) -> DockMooring:
    """Build and check the dock's mooring: known line types with weight, fairleads on the hull."""
    line_types = _line_types(record)
    _unique(record["line"], "line")
    lines = []
    for item in record["line"]:
        line_type = _known_type(item, line_types)
        if line_type.mass_per_length <= 0.0:
            raise item.error(
                "line_type",
                f'line type "{line_type.name}" has no mass_per_length; expected a line type '
                "with weight for a catenary line",
            )
        outside = hull.box_outside(item["fairlead"], item["fairlead"])
        if outside is not None:
            raise item.error("fairlead", f"{outside[1]}; expected a point on the hull")
        lines.append(
            MooringLine(
                item["name"],
                item["line_type"],
                item["fairlead"],
                item["length"],
                item["anchor_distance"],
                item["anchor_bearing"],
                item["seabed_friction"],
            )
        )
    return DockMooring(record["water_depth"], line_types, tuple(lines))


def vessel_mooring_from_record(record: Record, hull: HullSpec) -> VesselMooring:
    """Build and check the vessel's ropes (known line types, points on the vessel) and fenders."""
    line_types = _line_types(record)
    _unique(record["rope"], "rope")
    _unique(record["fender"], "fender")
    ropes = []
    for item in record["rope"]:
        _known_type(item, line_types)
        outside = hull.box_outside(item["vessel_point"], item["vessel_point"])
        if outside is not None:
            raise item.error("vessel_point", f"{outside[1]}; expected a point on the vessel")
        ropes.append(
            Rope(
                item["name"],
                item["line_type"],
                item["vessel_point"],
                item["dock_point"],
                item["pretension"],
            )
        )
    fenders = []
    for item in record["fender"]:
        if item["position"][1] == 0.0:
            raise item.error("position", "has y = 0; expected a point on a wing wall (y ≠ 0)")
        fenders.append(Fender(item["name"], item["position"], item["thickness"], item["stiffness"]))
    return VesselMooring(record["docked_origin"], line_types, tuple(ropes), tuple(fenders))
