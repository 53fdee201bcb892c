"""The dock model file (``kind = "dock"``), its schema, dataclasses and loader.

Tables: hull, lightship, operating figures, ballast tanks, pump groups and piping, docking
blocks, mooring, girder plates and hydrodynamics (added mass and damping vs draught). See
docs/models.md.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from floatdock._core import Hull, HydrodynamicTable
from floatdock.dynamics import DOF_LABELS, matrix_about_origin
from floatdock.io.hull import HULL_TABLE, BoxHull, HullSpec, UDockHull, hull_from_record
from floatdock.io.hydrodynamics import read_hydrodynamic_table
from floatdock.io.mooring import DOCK_MOORING_TABLE, DockMooring, dock_mooring_from_record
from floatdock.io.network import (
    NETWORK_TABLE,
    PUMP_GROUP_TABLE,
    Network,
    PumpGroup,
    network_from_record,
    pump_groups_from_records,
)
from floatdock.io.schema import (
    ArrayOf,
    Choice,
    Field,
    Integer,
    Numbers,
    Quantity,
    Record,
    Table,
    Text,
    read_model_file,
    validate,
)
from floatdock.io.tanks import TANK_FIELDS, Tank, tanks_from_records
from floatdock.io.units import (
    ACCELERATION,
    DIMENSIONLESS,
    LENGTH,
    MASS,
    PRESSURE,
    STIFFNESS,
    VELOCITY,
    UnitError,
)

Vector3 = tuple[float, float, float]

_LENGTH = Quantity(LENGTH)
_POSITIVE_LENGTH = Quantity(LENGTH, "positive")
_NONNEGATIVE_LENGTH = Quantity(LENGTH, "nonnegative")
_POSITIVE_MASS = Quantity(MASS, "positive")
_POSITION = Numbers(_LENGTH, size=3, what="a position [x, y, z]")

#: Guard against a spacing that would expand a row into millions of blocks.
MAX_BLOCKS_PER_ROW = 10_000

#: Rolling resistance coefficient of a rail crane rolling free (force / wheel load): 0.003 is
#: steel wheels on steel rail with their bearings (textbook range 0.001–0.005; an assumption,
#: not a measured value for a particular crane).
CRANE_ROLLING_RESISTANCE = 0.003

#: Driven long-travel speed of a rail crane, m/s: 0.5 m/s = 30 m/min, mid-range of the
#: 20–40 m/min of shipyard and dock wall cranes (an assumed typical value).
CRANE_TRAVEL_SPEED = 0.5

#: Acceleration (and braking deceleration) of a crane's travel drive, m/s²: 0.1 m/s² brings
#: it to 30 m/min in 5 s, a typical soft-start ramp for a heavy gantry (assumed).
CRANE_ACCELERATION = 0.1

POINT_MASS_TABLE = Table(
    fields=(
        Field("name", Text(name=True, what="a point mass name")),
        Field("mass", _POSITIVE_MASS, doc="kg"),
        Field("position", _POSITION, doc="centre of mass, body frame, m"),
        Field(
            "rail",
            Numbers(_LENGTH, size=2, ascending=True, what="an interval [x_min, x_max]"),
            required=False,
            doc="the mass runs on a rail along body x between these ends (its centre of mass "
            "at the end buffers), m: a travelling crane",
        ),
        Field(
            "rolling_resistance",
            Quantity(DIMENSIONLESS, (0.0, 0.5)),
            required=False,
            doc=f"rail only: rolling resistance coefficient (default {CRANE_ROLLING_RESISTANCE})",
        ),
        Field(
            "travel_speed",
            Quantity(VELOCITY, "positive"),
            required=False,
            doc=f"rail only: driven travel speed, m/s (default {CRANE_TRAVEL_SPEED} = 30 m/min)",
        ),
        Field(
            "acceleration",
            Quantity(ACCELERATION, "positive"),
            required=False,
            doc=f"rail only: drive and brake acceleration, m/s² (default {CRANE_ACCELERATION})",
        ),
    ),
    what="a point mass table",
)

LIGHTSHIP_TABLE = Table(
    fields=(
        Field("mass", _POSITIVE_MASS, doc="distributed structure and outfit, kg"),
        Field("lcg", _LENGTH, doc="x of its centre of mass, m"),
        Field("tcg", _LENGTH, doc="y of its centre of mass, m"),
        Field("vcg", _LENGTH, doc="z of its centre of mass (KG), m"),
        Field(
            "distribution",
            Choice(("uniform",)),
            required=False,
            default="uniform",
            doc="how the mass is spread along x",
        ),
        Field("x_start", _LENGTH, required=False, doc="aft end of the distribution, m (default 0)"),
        Field(
            "x_end",
            _LENGTH,
            required=False,
            doc="forward end of the distribution, m (default: the hull's length)",
        ),
        Field(
            "total_mass",
            _POSITIVE_MASS,
            required=False,
            doc="check: mass plus the point masses must equal it (0.1 %)",
        ),
        Field("point_mass", ArrayOf(POINT_MASS_TABLE), required=False, default=()),
    ),
    what="a [lightship] table",
)

OPERATING_TABLE = Table(
    fields=(
        Field("working_draft", _POSITIVE_LENGTH, doc="informative, m"),
        Field("lifting_capacity", _POSITIVE_MASS, doc="nominal, kg"),
        Field("max_submerged_draft", _POSITIVE_LENGTH, doc="m"),
    ),
    what="an [operating] table",
)

BLOCK_ROW_TABLE = Table(
    fields=(
        Field(
            "name",
            Text(name=True, what="a block name prefix"),
            doc="prefix of the block names: prefix + 01, 02, … aft to forward",
        ),
        Field("y", _LENGTH, doc="m"),
        Field("x_start", _LENGTH, doc="x of the first block, m"),
        Field("x_end", _LENGTH, doc="x of the last block, m"),
        Field("spacing", _POSITIVE_LENGTH, doc="m; (x_end − x_start) / spacing must be whole"),
    ),
    what="a block row table",
)

BLOCK_TABLE = Table(
    fields=(
        Field("name", Text(name=True, what="a block name")),
        Field("x", _LENGTH, doc="m"),
        Field("y", _LENGTH, doc="m"),
    ),
    what="a block table",
)

BLOCKS_TABLE = Table(
    fields=(
        Field("top", _POSITIVE_LENGTH, doc="z of the block tops (body frame), m"),
        Field("cap_length", _POSITIVE_LENGTH, doc="cap size along x, m"),
        Field("cap_width", _POSITIVE_LENGTH, doc="cap size along y, m"),
        Field("wood_layers", Integer(0, 100), required=False, default=0),
        Field("wood_layer_thickness", _NONNEGATIVE_LENGTH, required=False, default=0.0, doc="m"),
        Field("stiffness", Quantity(STIFFNESS, "positive"), doc="N/m"),
        Field(
            "crushing_pressure",
            Quantity(PRESSURE, "positive"),
            required=False,
            doc="cap pressure beyond which crushed_stiffness applies, Pa",
        ),
        Field("crushed_stiffness", Quantity(STIFFNESS, "positive"), required=False, doc="N/m"),
        Field("friction", Quantity(DIMENSIONLESS, "nonnegative"), doc="Coulomb coefficient"),
        Field("row", ArrayOf(BLOCK_ROW_TABLE), required=False, default=()),
        Field("block", ArrayOf(BLOCK_TABLE), required=False, default=()),
    ),
    what="a [blocks] table",
)

PLATE_TABLE = Table(
    fields=(
        Field("name", Text(name=True, what="a plate name")),
        Field("thickness", _POSITIVE_LENGTH, doc="m"),
        Field("width", _POSITIVE_LENGTH, doc="m, in the section plane"),
        Field("orientation", Choice(("horizontal", "vertical"))),
        Field("y", _LENGTH, doc="y of the plate's centre, m"),
        Field("z", _LENGTH, doc="z of the plate's centre, m"),
    ),
    what="a plate table",
)

GIRDER_TABLE = Table(
    fields=(
        Field("youngs_modulus", Quantity(PRESSURE, "positive"), doc="E, Pa"),
        Field("poisson_ratio", Quantity(DIMENSIONLESS, (-1.0, 0.5), open_low=True), doc="ν"),
        Field(
            "plate",
            ArrayOf(PLATE_TABLE, min_size=1),
            doc="longitudinal plates of the section, continuous over the length",
        ),
        Field(
            "allowable_deflection",
            Quantity(LENGTH, "positive"),
            required=False,
            doc="largest |deflection| relative to the chord, m (the safety check)",
        ),
        Field(
            "allowable_stress",
            Quantity(PRESSURE, "positive"),
            required=False,
            doc="allowable longitudinal bending stress, Pa; with the section moduli it gives "
            "the allowable bending moment",
        ),
    ),
    what="a [girder] table",
)


@dataclass(frozen=True)
class Matrix6:
    """A 6×6 matrix of plain numbers in SI units (surge … yaw).

    Written as an array of 6 rows of 6 numbers, or as an array of 6 numbers: the diagonal of
    an otherwise zero matrix.
    """

    what: str = "a 6×6 matrix"

    def describe(self) -> str:
        """The expectation."""
        return (
            f"{self.what}: 6 rows of 6 plain numbers in SI units, or the 6 numbers of its diagonal"
        )

    def convert(self, value: object) -> np.ndarray:
        """The matrix as a read-only (6, 6) float array."""
        if not isinstance(value, list) or len(value) != 6:
            size = f"has {len(value)} elements" if isinstance(value, list) else "is not an array"
            raise UnitError(f"{size}; expected {self.describe()}")
        if all(isinstance(row, list) for row in value):
            rows = value
            for index, row in enumerate(rows):
                if len(row) != 6:
                    raise UnitError(
                        f"row {index + 1} has {len(row)} elements; expected {self.describe()}"
                    )
        elif not any(isinstance(item, list) for item in value):
            rows = [[item if i == j else 0.0 for j in range(6)] for i, item in enumerate(value)]
        else:
            raise UnitError(f"mixes numbers and rows; expected {self.describe()}")
        matrix = np.zeros((6, 6))
        for i, row in enumerate(rows):
            for j, item in enumerate(row):
                if isinstance(item, bool) or not isinstance(item, (int, float)):
                    raise UnitError(
                        f"entry ({DOF_LABELS[i]}, {DOF_LABELS[j]}) = {item!r} is not a number; "
                        f"expected {self.describe()}"
                    )
                if not math.isfinite(item):
                    raise UnitError(
                        f"entry ({DOF_LABELS[i]}, {DOF_LABELS[j]}) is {item}; expected finite "
                        "numbers"
                    )
                matrix[i, j] = float(item)
        matrix.flags.writeable = False
        return matrix


@dataclass(frozen=True)
class ReferencePoint:
    """``"origin"`` or a body-frame point [x, y, z] (m, plain or with units)."""

    def describe(self) -> str:
        """The expectation."""
        return '"origin" or a point [x, y, z] (m) in the body frame'

    def convert(self, value: object) -> tuple[float, float, float]:
        """The point (the origin is (0, 0, 0))."""
        if value == "origin":
            return (0.0, 0.0, 0.0)
        if isinstance(value, str):
            raise UnitError(f"is not a valid choice; expected {self.describe()}")
        try:
            x, y, z = _POSITION.convert(value)
        except UnitError as error:
            reason = str(error).split("; expected")[0]
            raise UnitError(f"{reason}; expected {self.describe()}") from None
        return x, y, z


HYDRODYNAMICS_POINT_TABLE = Table(
    fields=(
        Field("draft", _POSITIVE_LENGTH, doc="mean draught T, m"),
        Field(
            "added_mass",
            Matrix6("the added mass A(T)"),
            doc="kg, kg·m, kg·m²; symmetric, diagonal ≥ 0",
        ),
        Field(
            "damping",
            Matrix6("the linear damping B(T)"),
            required=False,
            doc="N·s/m, N·s, N·m·s; diagonal ≥ 0 (default zero)",
        ),
    ),
    what="a [[hydrodynamics.point]] table",
)

HYDRODYNAMICS_TABLE = Table(
    fields=(),
    variant_key="source",
    variants={
        "estimate": (),
        "table": (
            Field(
                "reference",
                ReferencePoint(),
                required=False,
                default=(0.0, 0.0, 0.0),
                doc="the point the matrices are about (body axes); default the body origin",
            ),
            Field("point", ArrayOf(HYDRODYNAMICS_POINT_TABLE, min_size=1)),
        ),
        "file": (
            Field(
                "file",
                Text(what="a netCDF file"),
                doc="relative to the TOML file; written by write_hydrodynamic_table",
            ),
        ),
    },
    what="a [hydrodynamics] table",
)

DOCK_SCHEMA = Table(
    fields=(
        Field("kind", Choice(("dock",)), doc='"dock"'),
        Field("name", Text(what="the dock's name")),
        Field("description", Text(), required=False, default=""),
        Field("hull", HULL_TABLE),
        Field("lightship", LIGHTSHIP_TABLE),
        Field("operating", OPERATING_TABLE, required=False),
        *TANK_FIELDS,
        Field("pump_group", ArrayOf(PUMP_GROUP_TABLE), required=False, default=()),
        Field("network", NETWORK_TABLE, required=False),
        Field("blocks", BLOCKS_TABLE, required=False),
        Field("mooring", DOCK_MOORING_TABLE, required=False),
        Field("girder", GIRDER_TABLE, required=False),
        Field("hydrodynamics", HYDRODYNAMICS_TABLE, required=False),
    ),
    what="a dock model",
)


@dataclass(frozen=True)
class Rail:
    """The rail a point mass travels on along body x (a crane track on a wall top).

    ``x_min``, ``x_max``: its centre of mass at the end buffers (m); ``rolling_resistance``
    (force / wheel load), ``travel_speed`` (m/s) and ``acceleration`` (m/s²) of its drive.
    """

    x_min: float
    x_max: float
    rolling_resistance: float = CRANE_ROLLING_RESISTANCE
    travel_speed: float = CRANE_TRAVEL_SPEED
    acceleration: float = CRANE_ACCELERATION


@dataclass(frozen=True)
class PointMass:
    """A concentrated mass (kg) at a body-frame position (m), e.g. a crane.

    With a ``rail`` it travels along body x (its ``position`` is where a run starts).
    """

    name: str
    mass: float
    position: Vector3
    rail: Rail | None = None


@dataclass(frozen=True)
class Lightship:
    """The lightship: a distributed mass and point masses.

    ``mass`` (kg) with its centre (lcg, tcg, vcg) (m) is spread ``distribution`` over
    x ∈ [x_start, x_end] (m); ``point_masses`` come on top.
    """

    mass: float
    lcg: float
    tcg: float
    vcg: float
    distribution: str
    x_start: float
    x_end: float
    point_masses: tuple[PointMass, ...]

    @property
    def total_mass(self) -> float:
        """Distributed plus point masses, kg."""
        return self.mass + sum(p.mass for p in self.point_masses)

    @property
    def centre_of_mass(self) -> Vector3:
        """Centre of the total lightship mass (body frame), m."""
        moments = [self.mass * c for c in (self.lcg, self.tcg, self.vcg)]
        for p in self.point_masses:
            moments = [m + p.mass * c for m, c in zip(moments, p.position, strict=True)]
        x, y, z = (m / self.total_mass for m in moments)
        return x, y, z


@dataclass(frozen=True)
class OperatingFigures:
    """Operating figures: working draught (informative) and max draught (m), capacity (kg)."""

    working_draft: float
    lifting_capacity: float
    max_submerged_draft: float


@dataclass(frozen=True)
class Block:
    """A docking block's position on the pontoon deck (body frame x, y of its cap centre, m)."""

    name: str
    x: float
    y: float


@dataclass(frozen=True)
class Blocks:
    """The docking blocks: common cap, stack and contact law, and their positions.

    Linear stiffness (N/m) up to the cap pressure ``crushing_pressure`` (Pa), ``crushed_stiffness``
    beyond (both None: linear throughout); Coulomb friction coefficient ``friction``.
    """

    top: float
    cap_length: float
    cap_width: float
    wood_layers: int
    wood_layer_thickness: float
    stiffness: float
    crushing_pressure: float | None
    crushed_stiffness: float | None
    friction: float
    blocks: tuple[Block, ...]

    @property
    def cap_area(self) -> float:
        """Cap area, m²."""
        return self.cap_length * self.cap_width


@dataclass(frozen=True)
class Plate:
    """A longitudinal plate of the girder section.

    Thickness and width (m), horizontal or vertical, centred at (y, z) (m).
    """

    name: str
    thickness: float
    width: float
    orientation: str
    y: float
    z: float

    @property
    def area(self) -> float:
        """Sectional area, m²."""
        return self.thickness * self.width


@dataclass(frozen=True)
class Girder:
    """The dock girder's section and allowables.

    Plates, Young's modulus (Pa), Poisson's ratio; optionally the allowable deflection
    relative to the chord (m) and the allowable bending stress (Pa).
    """

    youngs_modulus: float
    poisson_ratio: float
    plates: tuple[Plate, ...]
    allowable_deflection: float | None = None
    allowable_stress: float | None = None


@dataclass(frozen=True)
class DockModel:
    """A floating dock as read from its TOML file, in SI units (names as in the file).

    ``hull_spec`` is the [hull] table (``hull()`` builds the mesh). Optional tables that the
    file does not have are None (or empty tuples for tanks and pump groups).
    ``hydrodynamics`` is the [hydrodynamics] table as a
    ``floatdock.hydrodynamics.HydrodynamicTable`` (about the body origin), or None for the
    built-in box estimate (no table, or ``source = "estimate"``); it is not compared by ``==``.
    """

    name: str
    description: str
    source: Path
    hull_spec: HullSpec
    lightship: Lightship
    operating: OperatingFigures | None
    tanks: tuple[Tank, ...]
    pump_groups: tuple[PumpGroup, ...]
    network: Network | None
    blocks: Blocks | None
    mooring: DockMooring | None
    girder: Girder | None
    hydrodynamics: HydrodynamicTable | None = field(default=None, compare=False)

    def hull(self) -> Hull:
        """The floatdock.Hull of the dock (built on each call)."""
        return self.hull_spec.build()

    def tank(self, name: str) -> Tank:
        """The tank of that name (KeyError if none)."""
        for tank in self.tanks:
            if tank.name == name:
                return tank
        raise KeyError(name)

    def summary(self) -> dict[str, Any]:
        """Principal figures for ``floatdock check``; SI units, named in the keys."""
        (x0, y0, z0), (x1, y1, z1) = self.hull_spec.bounds
        result: dict[str, Any] = {
            "kind": "dock",
            "name": self.name,
            "source": str(self.source),
            "hull_type": self.hull_spec.type,
            "length_m": x1 - x0,
            "breadth_m": y1 - y0,
            "depth_m": z1 - z0,
        }
        if isinstance(self.hull_spec, UDockHull):
            result["pontoon_depth_m"] = self.hull_spec.pontoon_depth
            result["wall_width_m"] = self.hull_spec.wall_width
            result["clear_breadth_m"] = self.hull_spec.clear_breadth
        result["lightship_mass_kg"] = self.lightship.total_mass
        result["lightship_centre_m"] = self.lightship.centre_of_mass
        if self.operating is not None:
            result["working_draft_m"] = self.operating.working_draft
            result["lifting_capacity_kg"] = self.operating.lifting_capacity
            result["max_submerged_draft_m"] = self.operating.max_submerged_draft
            result["top_deck_freeboard_at_max_submergence_m"] = (
                z1 - self.operating.max_submerged_draft
            )
        result["tank_count"] = len(self.tanks)
        result["tank_volume_m3"] = sum(t.volume for t in self.tanks)
        result["tank_capacity_m3"] = sum(t.capacity for t in self.tanks)
        result["pump_group_count"] = len(self.pump_groups)
        if self.network is not None:
            result["network_node_count"] = len(self.network.nodes)
            result["network_link_count"] = len(self.network.links)
            result["pump_count"] = len(self.network.pumps)
            result["valve_count"] = len(self.network.valves)
            result["check_valve_count"] = len(self.network.check_valves)
        if self.blocks is not None:
            result["block_count"] = len(self.blocks.blocks)
            result["block_top_m"] = self.blocks.top
        if self.mooring is not None:
            result["mooring_line_count"] = len(self.mooring.lines)
            result["water_depth_m"] = self.mooring.water_depth
        if self.girder is not None:
            result["girder_plate_count"] = len(self.girder.plates)
        if self.hydrodynamics is None:
            result["hydrodynamics"] = "box estimate (built-in default)"
        else:
            drafts = self.hydrodynamics.drafts
            result["hydrodynamics"] = self.hydrodynamics.source
            result["hydrodynamic_drafts_m"] = (drafts[0], drafts[-1], len(drafts))
        return result


def load_dock(path: str | Path) -> DockModel:
    """Read and validate a dock model file (TOML, ``kind = "dock"``).

    Parameters
    ----------
    path
        The TOML file; mesh files it names are relative to its directory.

    Returns
    -------
    DockModel
        Frozen, in SI units (angles in degrees).

    Raises
    ------
    ModelError
        (an InputError, a ValueError) naming the file, the table, the key, the value and what
        was expected: unreadable file, unknown or missing keys, wrong units, bad values, bad
        references, tanks outside the hull or overlapping, and so on.
    """
    data, location = read_model_file(path, "dock")
    root = validate(data, DOCK_SCHEMA, location)
    hull = hull_from_record(root["hull"], Path(path).parent)
    lightship = _lightship(root["lightship"], hull)
    operating = _operating(root["operating"], hull)
    tanks, _ = tanks_from_records(root["tank_grid"], root["tank"], hull)
    by_name = {t.name: t for t in tanks}
    network = network_from_record(root["network"], by_name, hull) if root["network"] else None
    pump_groups = pump_groups_from_records(root["pump_group"], by_name, network)
    blocks = _blocks(root["blocks"], hull) if root["blocks"] else None
    mooring = dock_mooring_from_record(root["mooring"], hull) if root["mooring"] else None
    girder = _girder(root["girder"], hull) if root["girder"] else None
    hydrodynamics = (
        hydrodynamics_from_record(root["hydrodynamics"], hull, Path(path).parent)
        if root["hydrodynamics"]
        else None
    )
    return DockModel(
        root["name"],
        root["description"],
        Path(path),
        hull,
        lightship,
        operating,
        tanks,
        pump_groups,
        network,
        blocks,
        mooring,
        girder,
        hydrodynamics,
    )


def _lightship(record: Record, hull: HullSpec) -> Lightship:
    (x0, _, _), (x1, _, _) = hull.bounds
    start = x0 if record["x_start"] is None else record["x_start"]
    end = x1 if record["x_end"] is None else record["x_end"]
    if not x0 - 1e-9 <= start < end <= x1 + 1e-9:
        raise record.error(
            "x_end" if record.given("x_end") else "x_start",
            f"expected x_start < x_end within the hull's length [{x0:g}, {x1:g}] m",
        )
    middle = 0.5 * (start + end)
    if abs(record["lcg"] - middle) > 1e-6 * (x1 - x0):
        raise record.error(
            "lcg",
            f"a uniform distribution over x ∈ [{start:g}, {end:g}] m has its centre at "
            f"x = {middle:g} m; expected lcg = {middle:g} m",
        )
    names: set[str] = set()
    point_masses = []
    for item in record["point_mass"]:
        if item["name"] in names:
            raise item.error("name", "is used twice; expected unique point mass names")
        names.add(item["name"])
        point_masses.append(PointMass(item["name"], item["mass"], item["position"], _rail(item)))
    lightship = Lightship(
        record["mass"],
        record["lcg"],
        record["tcg"],
        record["vcg"],
        record["distribution"],
        start,
        end,
        tuple(point_masses),
    )
    stated = record["total_mass"]
    if stated is not None and abs(lightship.total_mass - stated) > 1e-3 * stated:
        raise record.error(
            "total_mass",
            f"mass plus point masses is {lightship.total_mass / 1e3:g} t; expected them to agree "
            "within 0.1 %",
        )
    return lightship


_RAIL_KEYS = ("rolling_resistance", "travel_speed", "acceleration")


def _rail(item: Record) -> Rail | None:
    """The rail of a point mass, or None; its keys need a ``rail`` and x on it."""
    if item["rail"] is None:
        for key in _RAIL_KEYS:
            if item.given(key):
                raise item.error(key, "is a rail crane's key; expected it with a 'rail'")
        return None
    x_min, x_max = item["rail"]
    x = item["position"][0]
    if not x_min <= x <= x_max:
        raise item.error(
            "position",
            f"x = {x:g} m is off its rail [{x_min:g}, {x_max:g}] m; expected x on the rail",
        )
    defaults = Rail(x_min, x_max)
    return Rail(
        x_min,
        x_max,
        *(getattr(defaults, key) if item[key] is None else item[key] for key in _RAIL_KEYS),
    )


def _operating(record: Record | None, hull: HullSpec) -> OperatingFigures | None:
    if record is None:
        return None
    if record["max_submerged_draft"] >= hull.depth:
        raise record.error(
            "max_submerged_draft", f"expected less than the hull's depth ({hull.depth:g} m)"
        )
    if record["working_draft"] > record["max_submerged_draft"]:
        raise record.error("working_draft", "expected at most max_submerged_draft")
    return OperatingFigures(
        record["working_draft"], record["lifting_capacity"], record["max_submerged_draft"]
    )


def _blocks(record: Record, hull: HullSpec) -> Blocks:
    if (record["crushing_pressure"] is None) != (record["crushed_stiffness"] is None):
        raise record.error(
            "crushed_stiffness" if record["crushing_pressure"] is not None else "crushing_pressure",
            "expected both crushing_pressure and crushed_stiffness, or neither",
        )
    entries: list[tuple[Block, Record, str]] = []
    for row in record["row"]:
        span = row["x_end"] - row["x_start"]
        steps = span / row["spacing"]
        if not math.isfinite(steps) or steps > MAX_BLOCKS_PER_ROW:  # a spacing of ~1e-308
            raise row.error(
                "spacing",
                f"gives {steps:g} spacings over {span:g} m; expected at most "
                f"{MAX_BLOCKS_PER_ROW} blocks per row",
            )
        if span < 0 or abs(steps - round(steps)) > 1e-9 * max(1.0, steps):
            raise row.error(
                "spacing",
                f"does not divide x_end − x_start = {span:g} m into whole steps; expected "
                "x_start ≤ x_end and a whole number of spacings",
            )
        count = round(steps) + 1
        if count > MAX_BLOCKS_PER_ROW:
            raise row.error(
                "spacing", f"gives {count} blocks; expected at most {MAX_BLOCKS_PER_ROW} per row"
            )
        width = len(str(count))
        for k in range(count):
            name = f"{row['name']}{k + 1:0{width}d}"
            entries.append((Block(name, row["x_start"] + k * row["spacing"], row["y"]), row, "y"))
    for item in record["block"]:
        entries.append((Block(item["name"], item["x"], item["y"]), item, "x"))
    if isinstance(hull, UDockHull):
        deck, half = hull.pontoon_depth, hull.clear_breadth / 2
    elif isinstance(hull, BoxHull):
        deck, half = hull.depth, hull.breadth / 2
    else:  # a mesh: the deck height is not known; check against the bounds only
        deck, half = hull.bounds[0][2], hull.bounds[1][1]
    if record["top"] <= deck:
        raise record.error("top", f"expected above the pontoon deck (z = {deck:g} m)")
    stack = record["wood_layers"] * record["wood_layer_thickness"]
    if stack > record["top"] - deck:
        raise record.error(
            "wood_layer_thickness",
            f"the wood layers ({stack:g} m) are taller than the block ({record['top'] - deck:g} m);"
            " expected a stack that fits",
        )
    half_length, half_width = record["cap_length"] / 2, record["cap_width"] / 2
    length = hull.bounds[1][0]
    seen: dict[str, Record] = {}
    for index, (block, item, key) in enumerate(entries):
        if block.name in seen:
            raise item.error(
                "name", f'block "{block.name}" is defined twice; expected unique names'
            )
        seen[block.name] = item
        if block.x - half_length < -1e-9 or block.x + half_length > length + 1e-9:
            raise item.error(
                "x_end" if "x_end" in item else "x",
                f'block "{block.name}" at x = {block.x:g} m: its cap leaves the deck, x ∈ '
                f"[0, {length:g}] m; expected a block on the deck",
            )
        if abs(block.y) + half_width > half + 1e-9:
            raise item.error(
                key,
                f'block "{block.name}": its cap reaches |y| = {abs(block.y) + half_width:g} m; '
                f"expected |y| + cap_width/2 ≤ {half:g} m (on the deck between the walls)",
            )
        for other, other_item, _ in entries[:index]:
            if (
                abs(block.x - other.x) < 2 * half_length - 1e-9
                and abs(block.y - other.y) < 2 * half_width - 1e-9
            ):
                raise item.error(
                    key,
                    f'block "{block.name}" overlaps block "{other.name}" '
                    f"({other_item.where.label}); expected caps that do not overlap",
                )
    return Blocks(
        record["top"],
        record["cap_length"],
        record["cap_width"],
        record["wood_layers"],
        record["wood_layer_thickness"],
        record["stiffness"],
        record["crushing_pressure"],
        record["crushed_stiffness"],
        record["friction"],
        tuple(b for b, _, _ in entries),
    )


def _girder(record: Record, hull: HullSpec) -> Girder:
    (_, y0, z0), (_, y1, z1) = hull.bounds
    plates = []
    names: set[str] = set()
    for item in record["plate"]:
        if item["name"] in names:
            raise item.error("name", "is used twice; expected unique plate names")
        names.add(item["name"])
        plate = Plate(
            item["name"],
            item["thickness"],
            item["width"],
            item["orientation"],
            item["y"],
            item["z"],
        )
        half = plate.width / 2
        y_range = (
            (plate.y - half, plate.y + half)
            if plate.orientation == "horizontal"
            else (plate.y, plate.y)
        )
        z_range = (
            (plate.z - half, plate.z + half)
            if plate.orientation == "vertical"
            else (plate.z, plate.z)
        )
        tolerance = 1e-9 * max(abs(y0), abs(y1), abs(z1), 1.0)
        for key, (low, high), (lo, hi) in (("y", y_range, (y0, y1)), ("z", z_range, (z0, z1))):
            if low < lo - tolerance or high > hi + tolerance:
                raise item.error(
                    key,
                    f"the plate spans {key} ∈ [{low:g}, {high:g}] m; expected it within the "
                    f"hull's section, {key} ∈ [{lo:g}, {hi:g}] m",
                )
        plates.append(plate)
    return Girder(
        record["youngs_modulus"],
        record["poisson_ratio"],
        tuple(plates),
        record["allowable_deflection"],
        record["allowable_stress"],
    )


#: Relative tolerance of the symmetry check of an added-mass matrix (as the engine's).
SYMMETRY_TOLERANCE = 1e-6


def hydrodynamics_from_record(
    record: Record, hull: HullSpec, directory: Path
) -> HydrodynamicTable | None:
    """The table of a validated [hydrodynamics] table (None for ``source = "estimate"``).

    Checks, as ModelError naming the file, the table and the key: draughts strictly increasing,
    positive and within the hull's depth; added mass symmetric (1e-6 of its largest entry) with
    a nonnegative diagonal; damping with a nonnegative diagonal; a readable file. Matrices
    about ``reference`` are moved to the body origin
    (:func:`floatdock.dynamics.matrix_about_origin`). Shared by dock and vessel files.
    """
    source = record["source"]
    if source == "estimate":
        return None
    depth = hull.bounds[1][2] - hull.bounds[0][2]
    label = f"{record.where.file}: {record.where.label}"
    if source == "table":
        points = record["point"]
        drafts = np.array([p["draft"] for p in points])
        added_mass = np.array([p["added_mass"] for p in points])
        damping = np.array(
            [np.zeros((6, 6)) if p["damping"] is None else p["damping"] for p in points]
        )

        def fail(index: int, key: str, reason: str) -> Exception:
            return points[index].error(key, reason)

    else:
        file = directory / record["file"]
        if not file.is_file():
            raise record.error("file", f"no such file ({file}); expected a netCDF table")
        try:
            drafts, added_mass, damping, written = read_hydrodynamic_table(file)
        except (OSError, ValueError, KeyError) as error:
            raise record.error("file", f"cannot read it as a hydrodynamic table: {error}") from None
        label += f" file {record['file']}" + (f" ({written})" if written else "")

        def fail(index: int, key: str, reason: str) -> Exception:
            return record.error(
                "file", f"point #{index + 1} (draft {drafts[index]:g} m): {key} {reason}"
            )

        if drafts.ndim != 1 or len(drafts) == 0:
            raise record.error("file", "has no draughts; expected at least one")
    for index, draft in enumerate(drafts):
        if not (math.isfinite(draft) and 0.0 < draft <= depth):
            raise fail(
                index,
                "draft",
                f"is {draft:g} m; expected 0 < draft ≤ the hull's depth ({depth:g} m)",
            )
        if index and draft <= drafts[index - 1]:
            raise fail(
                index,
                "draft",
                f"is not above the previous point's ({drafts[index - 1]:g} m); expected "
                "strictly increasing draughts",
            )
    for index in range(len(drafts)):
        for key, matrix in (("added_mass", added_mass[index]), ("damping", damping[index])):
            if not np.all(np.isfinite(matrix)):
                raise fail(index, key, "has entries that are not finite; expected numbers")
            diagonal = np.diag(matrix)
            if np.any(diagonal < 0.0):
                k = int(np.argmin(diagonal))
                raise fail(
                    index,
                    key,
                    f"has ({DOF_LABELS[k]}, {DOF_LABELS[k]}) = {diagonal[k]:g} < 0; expected "
                    "a nonnegative diagonal",
                )
        matrix = added_mass[index]
        asymmetry = np.abs(matrix - matrix.T)
        if asymmetry.max() > SYMMETRY_TOLERANCE * np.abs(matrix).max():
            i, j = np.unravel_index(int(np.argmax(asymmetry)), asymmetry.shape)
            raise fail(
                index,
                "added_mass",
                f"is not symmetric: ({DOF_LABELS[i]}, {DOF_LABELS[j]}) = {matrix[i, j]:g} but "
                f"({DOF_LABELS[j]}, {DOF_LABELS[i]}) = {matrix[j, i]:g}; expected a symmetric "
                f"matrix (within {SYMMETRY_TOLERANCE:g} of its largest entry)",
            )
    if source == "table" and any(record["reference"]):
        added_mass = np.array([matrix_about_origin(a, record["reference"]) for a in added_mass])
        damping = np.array([matrix_about_origin(b, record["reference"]) for b in damping])
    try:
        return HydrodynamicTable([float(t) for t in drafts], added_mass, damping, source=label)
    except ValueError as error:  # the engine's own checks; the ones above should catch all
        raise record.error(None, str(error)) from None
