"""The vessel model file (``kind = "vessel"``), its schema, dataclasses and loader.

Tables: hull, docking condition, ropes and fenders, hydrodynamics (the dock file's
[hydrodynamics] table). See docs/models.md.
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
    Quantity,
    Record,
    Table,
    Text,
    read_model_file,
    validate,
)
from floatdock.io.units import LENGTH, MASS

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

VESSEL_SCHEMA = Table(
    fields=(
        Field("kind", Choice(("vessel",)), doc='"vessel"'),
        Field("name", Text(what="the vessel's name")),
        Field("description", Text(), required=False, default=""),
        Field("hull", HULL_TABLE),
        Field("docking_condition", CONDITION_TABLE),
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
    hydrodynamics = (
        hydrodynamics_from_record(root["hydrodynamics"], hull, Path(path).parent)
        if root["hydrodynamics"]
        else None
    )
    return VesselModel(
        root["name"], root["description"], Path(path), hull, condition, mooring, hydrodynamics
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
