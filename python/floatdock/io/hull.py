"""The ``[hull]`` table of dock and vessel files: a U-dock, a box, a mesh file or offsets.

Paths (``file``) are relative to the TOML file that names them. Every hull is in its body frame
(docs/conventions.md): x forward from the aft end, y to port, z up from the keel, metres; a mesh or
offsets table must start at x = 0 and z = 0.
"""

from __future__ import annotations

import csv
from dataclasses import dataclass
from pathlib import Path
from typing import ClassVar

import numpy as np

from floatdock._core import Hull, InputError
from floatdock.io.schema import Field, Quantity, Record, Table, Text
from floatdock.io.units import LENGTH

Vector3 = tuple[float, float, float]
Bounds = tuple[Vector3, Vector3]

_POSITIVE_LENGTH = Quantity(LENGTH, "positive")
_CHECK = "checked against the mesh bounds when given"

HULL_TABLE = Table(
    fields=(),
    variant_key="type",
    variants={
        "u_dock": (
            Field("length", _POSITIVE_LENGTH, doc="length overall, x ∈ [0, length]"),
            Field("breadth", _POSITIVE_LENGTH, doc="moulded breadth, y ∈ [−B/2, B/2]"),
            Field("pontoon_depth", _POSITIVE_LENGTH, doc="pontoon deck height above the keel"),
            Field("wall_width", _POSITIVE_LENGTH, doc="width of each wing wall"),
            Field("wall_top", _POSITIVE_LENGTH, doc="top-deck height above the keel"),
        ),
        "box": (
            Field("length", _POSITIVE_LENGTH, doc="x ∈ [0, length]"),
            Field("breadth", _POSITIVE_LENGTH, doc="y ∈ [−B/2, B/2]"),
            Field("depth", _POSITIVE_LENGTH, doc="z ∈ [0, depth]"),
        ),
        "mesh": (
            Field(
                "file",
                Text(what="a mesh file path relative to the TOML file"),
                doc="STL, OBJ, OFF, PLY or WAMIT .gdf",
            ),
            Field("length", _POSITIVE_LENGTH, required=False, doc=_CHECK),
            Field("breadth", _POSITIVE_LENGTH, required=False, doc=_CHECK),
            Field("depth", _POSITIVE_LENGTH, required=False, doc=_CHECK),
        ),
        "offsets": (
            Field(
                "file",
                Text(what="an offsets CSV path relative to the TOML file"),
                doc="half-breadths: header row of waterline z, one row per station x",
            ),
            Field("length", _POSITIVE_LENGTH, required=False, doc=_CHECK),
            Field("breadth", _POSITIVE_LENGTH, required=False, doc=_CHECK),
            Field("depth", _POSITIVE_LENGTH, required=False, doc=_CHECK),
        ),
    },
    what="a [hull] table",
)

#: Relative tolerance of the stated principal dimensions against the mesh bounds (float32 STL
#: coordinates are exact to ~1e-7; 1e-3 leaves room for rounded figures in the TOML file).
DIMENSION_TOLERANCE = 1e-3


@dataclass(frozen=True)
class UDockHull:
    """A floating-dock U-section prism (``Hull.u_dock``), all lengths in metres.

    The pontoon is x ∈ [0, length], y ∈ [−breadth/2, breadth/2], z ∈ [0, pontoon_depth]; the wing
    walls y ∈ ±[breadth/2 − wall_width, breadth/2] rise from the pontoon deck to z = wall_top.
    """

    length: float
    breadth: float
    pontoon_depth: float
    wall_width: float
    wall_top: float

    type: ClassVar[str] = "u_dock"

    @property
    def bounds(self) -> Bounds:
        """Axis-aligned bounds ((xmin, ymin, zmin), (xmax, ymax, zmax)) in m."""
        half = self.breadth / 2
        return (0.0, -half, 0.0), (self.length, half, self.wall_top)

    @property
    def depth(self) -> float:
        """Height of the hull above the keel (the top deck), m."""
        return self.wall_top

    @property
    def clear_breadth(self) -> float:
        """Breadth between the wing walls, m."""
        return self.breadth - 2 * self.wall_width

    def build(self) -> Hull:
        """The floatdock.Hull (``Hull.u_dock``)."""
        return Hull.u_dock(
            length=self.length,
            breadth=self.breadth,
            pontoon_depth=self.pontoon_depth,
            wall_width=self.wall_width,
            wall_top=self.wall_top,
        )

    def box_outside(self, low: Vector3, high: Vector3) -> tuple[int, str] | None:
        """Why the box [low, high] is not inside the hull solid: (axis, reason), or None."""
        reason = _outside_bounds(self.bounds, low, high)
        if reason is not None or high[2] <= self.pontoon_depth:
            return reason
        inner = self.breadth / 2 - self.wall_width
        half = self.breadth / 2
        if low[1] >= inner or high[1] <= -inner:  # within one wall column
            return None
        return (
            2,
            f"above the pontoon deck (z = {self.pontoon_depth:g} m) the hull has only the wing "
            f"walls, |y| ∈ [{inner:g}, {half:g}] m",
        )


@dataclass(frozen=True)
class BoxHull:
    """A rectangular box (``Hull.box``): x ∈ [0, length], y ∈ ±breadth/2, z ∈ [0, depth], m."""

    length: float
    breadth: float
    depth: float

    type: ClassVar[str] = "box"

    @property
    def bounds(self) -> Bounds:
        """Axis-aligned bounds ((xmin, ymin, zmin), (xmax, ymax, zmax)) in m."""
        half = self.breadth / 2
        return (0.0, -half, 0.0), (self.length, half, self.depth)

    def build(self) -> Hull:
        """The floatdock.Hull (``Hull.box``)."""
        return Hull.box(self.length, self.breadth, self.depth)

    def box_outside(self, low: Vector3, high: Vector3) -> tuple[int, str] | None:
        """Why the box [low, high] is not inside the hull: (axis, reason), or None."""
        return _outside_bounds(self.bounds, low, high)


@dataclass(frozen=True)
class MeshHull:
    """A hull read from a mesh file (resolved absolute path); bounds read from it, in m."""

    file: Path
    bounds: Bounds

    type: ClassVar[str] = "mesh"

    @property
    def depth(self) -> float:
        """Height of the hull above the keel, m."""
        return self.bounds[1][2]

    def build(self) -> Hull:
        """The floatdock.Hull (``Hull.from_file``)."""
        return Hull.from_file(self.file)

    def box_outside(self, low: Vector3, high: Vector3) -> tuple[int, str] | None:
        """Why the box is not inside the hull's bounding box: (axis, reason), or None."""
        return _outside_bounds(self.bounds, low, high)


@dataclass(frozen=True)
class OffsetsHull:
    """A symmetric hull from an offsets table (CSV, resolved absolute path), in m.

    The CSV's first row is a label and the waterline heights z (m); each further row a station
    x (m) and the half-breadths at those waterlines (m).
    """

    file: Path
    stations_x: tuple[float, ...]
    waterlines_z: tuple[float, ...]
    half_breadths: tuple[tuple[float, ...], ...]

    type: ClassVar[str] = "offsets"

    @property
    def bounds(self) -> Bounds:
        """Axis-aligned bounds ((xmin, ymin, zmin), (xmax, ymax, zmax)) in m."""
        half = max(max(row) for row in self.half_breadths)
        return (
            (self.stations_x[0], -half, self.waterlines_z[0]),
            (self.stations_x[-1], half, self.waterlines_z[-1]),
        )

    @property
    def depth(self) -> float:
        """Height of the hull above the keel, m."""
        return self.waterlines_z[-1]

    def build(self) -> Hull:
        """The floatdock.Hull (``Hull.from_offsets``)."""
        if not hasattr(Hull, "from_offsets"):
            raise InputError(f"{self.file}: this floatdock build has no Hull.from_offsets")
        return Hull.from_offsets(
            list(self.stations_x),
            list(self.waterlines_z),
            np.array(self.half_breadths),
            source=str(self.file),
        )

    def box_outside(self, low: Vector3, high: Vector3) -> tuple[int, str] | None:
        """Why the box is not inside the hull's bounding box: (axis, reason), or None."""
        return _outside_bounds(self.bounds, low, high)


HullSpec = UDockHull | BoxHull | MeshHull | OffsetsHull


def _outside_bounds(bounds: Bounds, low: Vector3, high: Vector3) -> tuple[int, str] | None:
    tolerance = 1e-9 * max(abs(v) for corner in bounds for v in corner)
    for axis, name in enumerate("xyz"):
        lo, hi = bounds[0][axis], bounds[1][axis]
        if low[axis] < lo - tolerance or high[axis] > hi + tolerance:
            return axis, f"the hull spans {name} ∈ [{lo:g}, {hi:g}] m"
    return None


def hull_from_record(record: Record, directory: Path) -> HullSpec:
    """The hull specification of a validated [hull] table; files resolved from ``directory``."""
    if record["type"] == "u_dock":
        hull = UDockHull(
            record["length"],
            record["breadth"],
            record["pontoon_depth"],
            record["wall_width"],
            record["wall_top"],
        )
        if hull.wall_width >= hull.breadth / 2:
            raise record.error(
                "wall_width", f"expected less than half the breadth ({hull.breadth / 2:g} m)"
            )
        if hull.wall_top <= hull.pontoon_depth:
            raise record.error(
                "wall_top", f"expected more than the pontoon depth ({hull.pontoon_depth:g} m)"
            )
        return hull
    if record["type"] == "box":
        return BoxHull(record["length"], record["breadth"], record["depth"])
    path = (directory / record["file"]).resolve()
    if not path.is_file():
        raise record.error(
            "file", f"no such file ({path}); expected a path relative to the TOML file"
        )
    if record["type"] == "mesh":
        try:
            mesh = Hull.from_file(path)
        except (InputError, OSError) as error:
            raise record.error("file", f"{error}; expected a valid closed mesh") from None
        low, high = (tuple(float(v) for v in corner) for corner in mesh.bounds)
        spec: MeshHull | OffsetsHull = MeshHull(path, (low, high))  # type: ignore[arg-type]
    else:
        spec = _read_offsets(path, record)
    _check_frame_and_dimensions(spec, record)
    return spec


def _read_offsets(path: Path, record: Record) -> OffsetsHull:
    try:
        with path.open(newline="", encoding="utf-8") as stream:
            rows = [row for row in csv.reader(stream) if row]
        waterlines = tuple(float(v) for v in rows[0][1:])
        stations, table = [], []
        for number, row in enumerate(rows[1:], start=2):
            if len(row) != len(waterlines) + 1:
                raise InputError(
                    f"line {number} has {len(row)} columns, expected {len(waterlines) + 1}"
                )
            stations.append(float(row[0]))
            table.append(tuple(float(v) for v in row[1:]))
    except (ValueError, IndexError) as error:
        raise record.error(
            "file",
            f"{path}: {error}; expected a CSV of half-breadths (first row: a label and the "
            "waterline heights z in m; then one row per station: x and the half-breadths in m)",
        ) from None
    values = [*waterlines, *stations, *(v for row in table for v in row)]
    if len(stations) < 2 or len(waterlines) < 2 or not np.all(np.isfinite(values)):
        raise record.error(
            "file", f"{path}: expected at least 2 stations and 2 waterlines of finite numbers"
        )
    return OffsetsHull(path, tuple(stations), waterlines, tuple(table))


def _check_frame_and_dimensions(hull: MeshHull | OffsetsHull, record: Record) -> None:
    (x0, y0, z0), (x1, y1, z1) = hull.bounds
    size = max(x1 - x0, y1 - y0, z1 - z0)
    if abs(x0) > 1e-4 * size or abs(z0) > 1e-4 * size:
        raise record.error(
            "file",
            f"the hull's bounds start at x = {x0:g} m, z = {z0:g} m; expected the body frame of "
            "docs/conventions.md (origin at the aft end, on the keel: x and z start at 0)",
        )
    for key, measured in (("length", x1 - x0), ("breadth", y1 - y0), ("depth", z1 - z0)):
        stated = record[key]
        if stated is not None and abs(measured - stated) > DIMENSION_TOLERANCE * stated:
            raise record.error(
                key,
                f"the hull file measures {measured:.6g} m; expected the stated value to agree "
                f"within {DIMENSION_TOLERANCE:.0e} relative",
            )
