"""Ballast tanks: boxes in the body frame.

Given one by one (``[[tank]]``) or as grids (``[[tank_grid]]``) that the loader expands; names
unique, inside the hull, not overlapping.
"""

from __future__ import annotations

import math
import string
from collections.abc import Sequence
from dataclasses import dataclass

from floatdock.io.hull import HullSpec
from floatdock.io.schema import (
    NAME_PATTERN,
    ArrayOf,
    Field,
    Integer,
    MapOf,
    Numbers,
    Quantity,
    Record,
    Table,
    Text,
)
from floatdock.io.units import DIMENSIONLESS, LENGTH

Interval = tuple[float, float]

INTERVAL = Numbers(Quantity(LENGTH), size=2, ascending=True, what="an interval [min, max]")
PERMEABILITY = Quantity(DIMENSIONLESS, (0.0, 1.0), open_low=True)

TANK_TABLE = Table(
    fields=(
        Field("name", Text(name=True, what="a tank name")),
        Field("x", INTERVAL, doc="extent along x, m"),
        Field("y", INTERVAL, doc="extent along y, m"),
        Field("z", INTERVAL, doc="extent along z, m"),
        Field(
            "permeability",
            PERMEABILITY,
            required=False,
            default=1.0,
            doc="fraction of the box volume that water can fill",
        ),
    ),
    what="a tank table",
)

TANK_GRID_TABLE = Table(
    fields=(
        Field(
            "name",
            Text(what="a name template with {i} and {band}"),
            doc="template of the tank names: {i} = 1 … divisions (aft to fwd), {band}",
        ),
        Field("x", INTERVAL, doc="extent along x, split into `divisions` equal tanks, m"),
        Field("divisions", Integer(1, 1000), doc="number of tanks along x"),
        Field("y", INTERVAL, required=False, doc="extent along y (one band), m"),
        Field(
            "bands",
            MapOf(INTERVAL),
            required=False,
            doc="bands across: band name → y interval, in order",
        ),
        Field("z", INTERVAL, doc="extent along z, m"),
        Field(
            "permeability",
            PERMEABILITY,
            required=False,
            default=1.0,
            doc="fraction of the box volume that water can fill",
        ),
    ),
    what="a tank grid table",
)

TANK_FIELDS = (
    Field(
        "tank_grid",
        ArrayOf(TANK_GRID_TABLE),
        required=False,
        default=(),
        doc="grids of box tanks, expanded first, in file order",
    ),
    Field(
        "tank",
        ArrayOf(TANK_TABLE),
        required=False,
        default=(),
        doc="single box tanks, after the grids",
    ),
)


@dataclass(frozen=True)
class Tank:
    """A box ballast tank in the body frame: x, y, z intervals (m) and a permeability."""

    name: str
    x: Interval
    y: Interval
    z: Interval
    permeability: float

    @property
    def volume(self) -> float:
        """Volume of the box, m³."""
        return (self.x[1] - self.x[0]) * (self.y[1] - self.y[0]) * (self.z[1] - self.z[0])

    @property
    def capacity(self) -> float:
        """Volume of water when full, permeability × box volume, m³."""
        return self.permeability * self.volume

    @property
    def centroid(self) -> tuple[float, float, float]:
        """Centre of the box (body frame), m."""
        x, y, z = (0.5 * (a + b) for a, b in (self.x, self.y, self.z))
        return x, y, z

    @property
    def bottom_centre(self) -> tuple[float, float, float]:
        """Centre of the box's bottom face (body frame), m."""
        return 0.5 * (self.x[0] + self.x[1]), 0.5 * (self.y[0] + self.y[1]), self.z[0]


@dataclass(frozen=True)
class _Origin:
    """Where a tank came from, for messages: its table and the keys of its x, y, z."""

    record: Record
    keys: tuple[str, str, str]


def tanks_from_records(
    grids: Sequence[Record], singles: Sequence[Record], hull: HullSpec
) -> tuple[tuple[Tank, ...], dict[str, Record]]:
    """Expand and check the tanks; returns them and the table each tank came from."""
    entries: list[tuple[Tank, _Origin]] = []
    for grid in grids:
        entries += _expand_grid(grid)
    for single in singles:
        tank = Tank(single["name"], single["x"], single["y"], single["z"], single["permeability"])
        entries.append((tank, _Origin(single, ("x", "y", "z"))))
    origins: dict[str, _Origin] = {}
    for tank, origin in entries:
        if tank.name in origins:
            first = origins[tank.name].record.where.label
            raise origin.record.error(
                "name",
                f'tank "{tank.name}" is defined twice (first in {first}); expected each tank '
                "name once",
            )
        origins[tank.name] = origin
        outside = hull.box_outside(*zip(tank.x, tank.y, tank.z, strict=True))
        if outside is not None:
            axis, reason = outside
            raise origin.record.error(
                origin.keys[axis],
                f'tank "{tank.name}" spans {"xyz"[axis]} ∈ [{_interval(tank, axis)}] m but '
                f"{reason}; expected a box inside the hull",
            )
    for index, (tank, origin) in enumerate(entries):
        for other, other_origin in entries[:index]:
            overlap = [min(a[1], b[1]) - max(a[0], b[0]) for a, b in _axes(tank, other)]
            if min(overlap) > 1e-9 * max(tank.x[1], tank.y[1], tank.z[1], 1.0):
                # blame the axis where the overlap is the smallest part of this tank's size
                share = [o / (b - a) for o, (a, b) in zip(overlap, _box(tank), strict=True)]
                axis = share.index(min(share))
                raise origin.record.error(
                    origin.keys[axis],
                    f'tank "{tank.name}" overlaps tank "{other.name}" (from '
                    f"{other_origin.record.where.label}) by {math.prod(overlap):g} m³, "
                    f"{overlap[axis]:g} m along {'xyz'[axis]}; expected tanks that do not "
                    "overlap",
                )
    return tuple(t for t, _ in entries), {name: o.record for name, o in origins.items()}


def _box(tank: Tank) -> tuple[Interval, Interval, Interval]:
    return tank.x, tank.y, tank.z


def _axes(a: Tank, b: Tank) -> tuple[tuple[Interval, Interval], ...]:
    return (a.x, b.x), (a.y, b.y), (a.z, b.z)


def _interval(tank: Tank, axis: int) -> str:
    low, high = (tank.x, tank.y, tank.z)[axis]
    return f"{low:g}, {high:g}"


def _expand_grid(grid: Record) -> list[tuple[Tank, _Origin]]:
    template = grid["name"]
    has_y, has_bands = grid["y"] is not None, grid["bands"] is not None
    if has_y == has_bands:
        raise grid.error(
            "bands" if has_bands else "y",
            "expected exactly one of y (one band) and bands (several bands across)",
        )
    try:
        fields = [(f, spec, conv) for _, f, spec, conv in string.Formatter().parse(template)]
        placeholders = {f for f, _, _ in fields if f is not None}
        plain = all(not spec and conv is None for f, spec, conv in fields if f is not None)
    except ValueError as error:
        raise grid.error("name", f"{error}; expected a name template") from None
    wanted = {"i"} if grid["divisions"] > 1 else set()
    if has_bands:
        wanted.add("band")
    if not placeholders <= {"i", "band"} or not wanted <= placeholders or not plain:
        raise grid.error(
            "name",
            "expected a template with {i} (when divisions > 1) and {band} (with bands), no "
            "other placeholder and no format specification",
        )
    bands = grid["bands"] if has_bands else {"": grid["y"]}
    x0, x1 = grid["x"]
    step = (x1 - x0) / grid["divisions"]
    result = []
    for i in range(1, grid["divisions"] + 1):
        x = (x0 + (i - 1) * step, x1 if i == grid["divisions"] else x0 + i * step)
        for band, y in bands.items():
            name = template.format(i=i, band=band)
            if not NAME_PATTERN.match(name):
                raise grid.error("name", f'gives the tank name "{name}"; expected a valid name')
            tank = Tank(name, x, y, grid["z"], grid["permeability"])
            y_key = f"bands.{band}" if has_bands else "y"
            result.append((tank, _Origin(grid, ("x", y_key, "z"))))
    return result
