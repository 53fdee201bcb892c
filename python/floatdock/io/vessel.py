"""The vessel model file (``kind = "vessel"``), its schema, dataclasses and loader.

Tables: hull, docking condition, hull girder, ropes and fenders, hydrodynamics (the dock
file's [hydrodynamics] table). See docs/models.md.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from floatdock._core import Hull, HydrodynamicTable
from floatdock.io.dock import HYDRODYNAMICS_TABLE, hydrodynamics_from_record
from floatdock.io.hull import HULL_TABLE, HullSpec, hull_from_record
from floatdock.io.mooring import VESSEL_MOORING_TABLE, VesselMooring, vessel_mooring_from_record
from floatdock.io.schema import (
    Choice,
    Field,
    Numbers,
    Quantity,
    Record,
    Table,
    Text,
    read_model_file,
    validate,
)
from floatdock.io.units import (
    BENDING_STIFFNESS,
    FORCE,
    LENGTH,
    MASS,
    MASS_PER_LENGTH,
    MOMENT,
    VOLUME,
    Dimension,
)

_LENGTH = Quantity(LENGTH)

CONDITION_TABLE = Table(
    fields=(
        Field("mass", Quantity(MASS, "positive"), doc="displacement mass, kg"),
        Field("lcg", _LENGTH, doc="x of the centre of gravity, m"),
        Field("tcg", _LENGTH, doc="y of the centre of gravity, m"),
        Field("vcg", _LENGTH, doc="z of the centre of gravity above the keel (KG), m"),
        Field(
            "expected_mean_draft",
            Quantity(LENGTH, "positive"),
            required=False,
            doc="informative: mean of the aft and forward draughts, m",
        ),
        Field(
            "expected_trim_by_stern",
            _LENGTH,
            required=False,
            doc="informative: aft minus forward draught, m",
        ),
    ),
    what="a [docking_condition] table",
)

def _girder_numbers(name: str, dimension: Dimension, bound: str, doc: str) -> Field:
    return Field(name, Numbers(Quantity(dimension, bound)), required=False, doc=doc)


HULL_GIRDER_TABLE = Table(
    fields=(
        Field(
            "x",
            Numbers(Quantity(LENGTH), min_size=2, ascending=True),
            required=False,
            doc="stations of the distributions below (m, body x), covering the hull's length",
        ),
        _girder_numbers("bending_stiffness", BENDING_STIFFNESS, "positive", "E I at each x, N·m²"),
        _girder_numbers("shear_stiffness", FORCE, "positive", "G k A at each x, N"),
        _girder_numbers(
            "mass_per_length",
            MASS_PER_LENGTH,
            "nonnegative",
            "the docking condition's mass along x, kg/m (scaled to its mass, "
            "which it must match within 1 %); default a trapezoid with its mass and LCG",
        ),
        _girder_numbers(
            "section_modulus", VOLUME, "positive", "Z at each x (deck and keel), m³, for stresses"
        ),
        Field(
            "allowable_bending_moment",
            Quantity(MOMENT, "positive"),
            required=False,
            doc="the hull girder's allowable still-water bending moment (sagging and hogging), "
            "N·m: a safety criterion when given",
        ),
    ),
    what="a [hull_girder] table",
)

VESSEL_SCHEMA = Table(
    fields=(
        Field("kind", Choice(("vessel",)), doc='"vessel"'),
        Field("name", Text(what="the vessel's name")),
        Field("description", Text(), required=False, default=""),
        Field("hull", HULL_TABLE),
        Field("docking_condition", CONDITION_TABLE),
        Field("hull_girder", HULL_GIRDER_TABLE, required=False),
        Field("mooring", VESSEL_MOORING_TABLE, required=False),
        Field("hydrodynamics", HYDRODYNAMICS_TABLE, required=False),
    ),
    what="a vessel model",
)


@dataclass(frozen=True)
class LoadingCondition:
    """A loading condition: mass (kg) and centre of gravity (body frame, m).

    ``expected_mean_draft`` and ``expected_trim_by_stern`` (m; None if not stated) are
    informative figures.
    """

    mass: float
    lcg: float
    tcg: float
    vcg: float
    expected_mean_draft: float | None
    expected_trim_by_stern: float | None

    @property
    def centre_of_gravity(self) -> tuple[float, float, float]:
        """(lcg, tcg, vcg), m."""
        return self.lcg, self.tcg, self.vcg


@dataclass(frozen=True)
class HullGirder:
    """The vessel file's [hull_girder] (SI).

    Distributions at stations ``x`` (empty tuples where not given: estimated,
    floatdock.vessel_girder) and the allowable moment (None: no criterion).
    """

    x: tuple[float, ...] = ()
    bending_stiffness: tuple[float, ...] = ()
    shear_stiffness: tuple[float, ...] = ()
    mass_per_length: tuple[float, ...] = ()
    section_modulus: tuple[float, ...] = ()
    allowable_bending_moment: float | None = None


@dataclass(frozen=True)
class VesselModel:
    """A vessel as read from its TOML file, in SI units (names as in the file).

    ``hull_spec`` is the [hull] table (``hull()`` builds the mesh); ``hydrodynamics`` the
    [hydrodynamics] table (about the body origin), or None for the built-in box estimate.
    """

    name: str
    description: str
    source: Path
    hull_spec: HullSpec
    docking_condition: LoadingCondition
    mooring: VesselMooring | None
    hydrodynamics: HydrodynamicTable | None = field(default=None, compare=False)
    hull_girder: HullGirder = HullGirder()

    def hull(self) -> Hull:
        """The floatdock.Hull of the vessel (built on each call)."""
        return self.hull_spec.build()

    def summary(self) -> dict[str, Any]:
        """Principal figures for ``floatdock check``; SI units, named in the keys."""
        (x0, y0, z0), (x1, y1, z1) = self.hull_spec.bounds
        condition = self.docking_condition
        result: dict[str, Any] = {
            "kind": "vessel",
            "name": self.name,
            "source": str(self.source),
            "hull_type": self.hull_spec.type,
            "hull_file": str(getattr(self.hull_spec, "file", "")),
            "length_m": x1 - x0,
            "breadth_m": y1 - y0,
            "depth_m": z1 - z0,
            "mass_kg": condition.mass,
            "centre_of_gravity_m": condition.centre_of_gravity,
            "expected_mean_draft_m": condition.expected_mean_draft,
            "expected_trim_by_stern_m": condition.expected_trim_by_stern,
        }
        if self.mooring is not None:
            result["rope_count"] = len(self.mooring.ropes)
            result["fender_count"] = len(self.mooring.fenders)
        return result


def load_vessel(path: str | Path) -> VesselModel:
    """Read and validate a vessel model file (TOML, ``kind = "vessel"``).

    Parameters
    ----------
    path
        The TOML file; mesh and offsets files it names are relative to its directory.

    Returns
    -------
    VesselModel
        Frozen, in SI units (angles in degrees).

    Raises
    ------
    ModelError
        (an InputError, a ValueError) naming the file, the table, the key, the value and what
        was expected.
    """
    data, location = read_model_file(path, "vessel")
    root = validate(data, VESSEL_SCHEMA, location)
    hull = hull_from_record(root["hull"], Path(path).parent)
    condition = _condition(root["docking_condition"], hull)
    mooring = vessel_mooring_from_record(root["mooring"], hull) if root["mooring"] else None
    girder = _hull_girder(root["hull_girder"], hull) if root["hull_girder"] else HullGirder()
    hydrodynamics = (
        hydrodynamics_from_record(root["hydrodynamics"], hull, Path(path).parent)
        if root["hydrodynamics"]
        else None
    )
    return VesselModel(
        root["name"],
        root["description"],
        Path(path),
        hull,
        condition,
        mooring,
        hydrodynamics,
        girder,
    )


def _hull_girder(record: Record, hull: HullSpec) -> HullGirder:
    (x0, _, _), (x1, _, _) = hull.bounds
    x = record["x"] or ()
    series = ("bending_stiffness", "shear_stiffness", "mass_per_length", "section_modulus")
    given = [key for key in series if record[key] is not None]
    if given and not x:
        raise record.error(given[0], "expected the stations 'x' of the distribution as well")
    for key in given:
        if len(record[key]) != len(x):
            raise record.error(
                key, f"has {len(record[key])} values; expected one per station x ({len(x)})"
            )
    if x and (x[0] > x0 + 1e-6 or x[-1] < x1 - 1e-6):
        raise record.error(
            "x",
            f"spans [{x[0]:g}, {x[-1]:g}] m; expected the hull's length [{x0:g}, {x1:g}] m",
        )
    if (record["bending_stiffness"] is None) != (record["shear_stiffness"] is None):
        missing = "shear_stiffness" if record["shear_stiffness"] is None else "bending_stiffness"
        raise record.error(
            missing, "expected both bending_stiffness and shear_stiffness or neither"
        )
    return HullGirder(
        x=tuple(x),
        **{key: tuple(record[key] or ()) for key in series},
        allowable_bending_moment=record["allowable_bending_moment"],
    )


def _condition(record: Record, hull: HullSpec) -> LoadingCondition:
    (x0, y0, z0), (x1, y1, z1) = hull.bounds
    centre = (record["lcg"], record["tcg"], record["vcg"])
    for key, value, low, high in zip(
        ("lcg", "tcg", "vcg"), centre, (x0, y0, z0), (x1, y1, z1), strict=True
    ):
        if not low <= value <= high:
            raise record.error(
                key, f"expected a centre of gravity within the hull's extent [{low:g}, {high:g}] m"
            )
    draft = record["expected_mean_draft"]
    if draft is not None and draft >= z1:
        raise record.error("expected_mean_draft", f"expected less than the depth ({z1:g} m)")
    return LoadingCondition(record["mass"], *centre, draft, record["expected_trim_by_stern"])
