"""Model files: load and validate dock and vessel TOML files (schema in docs/models.md).

Every physical value may be a plain number in SI units (degrees for angles) or a string with a
unit (``"8000 t"``, ``"2400 m3/h"``). Errors are :class:`ModelError` (an ``InputError``, so a
``ValueError``) naming the file, the table, the key, the value and the expectation.
"""

from __future__ import annotations

from pathlib import Path

from floatdock.io.dock import (
    DOCK_SCHEMA,
    Block,
    Blocks,
    DockModel,
    Girder,
    Lightship,
    OperatingFigures,
    Plate,
    PointMass,
    load_dock,
)
from floatdock.io.hull import BoxHull, HullSpec, MeshHull, OffsetsHull, UDockHull
from floatdock.io.mooring import (
    DockMooring,
    Fender,
    LineType,
    MooringLine,
    Rope,
    VesselMooring,
)
from floatdock.io.network import (
    CheckValve,
    Network,
    Node,
    Pipe,
    Pump,
    PumpGroup,
    PumpModel,
    Valve,
    ValveModel,
)
from floatdock.io.schema import MODEL_KINDS, ModelError, read_model_file
from floatdock.io.tanks import Tank
from floatdock.io.units import UnitError, parse_quantity, to_si
from floatdock.io.vessel import VESSEL_SCHEMA, LoadingCondition, VesselModel, load_vessel


def load_model(path: str | Path) -> DockModel | VesselModel:
    """Load a dock or a vessel model file, as its top-level ``kind`` says.

    Raises
    ------
    ModelError
        If the file cannot be read, has no known ``kind`` (or is a scenario, which this
        function does not load), or is invalid.
    """
    data, location = read_model_file(path, None)
    kind = data.get("kind")
    if kind == "dock":
        return load_dock(path)
    if kind == "vessel":
        return load_vessel(path)
    reason = 'expected kind = "dock" or "vessel"'
    if "kind" not in data:
        raise location.error("kind", None, f"missing; {reason}", show=False)
    raise location.error("kind", kind, f"not a dock or vessel model; {reason}")


__all__ = [
    "DOCK_SCHEMA",
    "MODEL_KINDS",
    "VESSEL_SCHEMA",
    "Block",
    "Blocks",
    "BoxHull",
    "CheckValve",
    "DockModel",
    "DockMooring",
    "Fender",
    "Girder",
    "HullSpec",
    "Lightship",
    "LineType",
    "LoadingCondition",
    "MeshHull",
    "ModelError",
    "MooringLine",
    "Network",
    "Node",
    "OffsetsHull",
    "OperatingFigures",
    "Pipe",
    "Plate",
    "PointMass",
    "Pump",
    "PumpGroup",
    "PumpModel",
    "Rope",
    "Tank",
    "UDockHull",
    "UnitError",
    "Valve",
    "ValveModel",
    "VesselModel",
    "VesselMooring",
    "load_dock",
    "load_model",
    "load_vessel",
    "parse_quantity",
    "to_si",
]
