"""floatdock: time-domain simulation of floating dry docks.

The engine is C++ (``floatdock._core``); this package is its public Python face. Units are SI
(m, kg, s, N); angles are degrees at this boundary. Body frame: x forward from the aft end,
y to port, z up from the keel. See ``docs/notation.md`` for the naming of frames and vectors.
"""

from floatdock._core import (
    CriterionResult,
    DockDecks,
    DockRuleLimits,
    Environment,
    EquilibriumResult,
    HeightMap,
    Hull,
    HullSections,
    HydrostaticProperties,
    InputError,
    MeshError,
    Tank,
    TankSet,
    TankState,
    check_dock_criteria,
    cross_curves,
    dock_freeboards,
    equilibrium,
    heel_trim_yaw_from_rotation,
    hull_bottom_height_map,
    hydrostatics,
    rotation_from_heel_trim_yaw,
    sounding_table,
    tank_states,
)
from floatdock._core import __version__ as _core_version
from floatdock.io import load_dock, load_model, load_vessel
from floatdock.stability import GzCurve, curves_of_form, gz_curve

__version__: str = _core_version

__all__ = [
    "CriterionResult",
    "DockDecks",
    "DockRuleLimits",
    "Environment",
    "EquilibriumResult",
    "GzCurve",
    "HeightMap",
    "Hull",
    "HullSections",
    "HydrostaticProperties",
    "InputError",
    "MeshError",
    "Tank",
    "TankSet",
    "TankState",
    "__version__",
    "check_dock_criteria",
    "cross_curves",
    "curves_of_form",
    "dock_freeboards",
    "equilibrium",
    "gz_curve",
    "heel_trim_yaw_from_rotation",
    "hull_bottom_height_map",
    "hydrostatics",
    "load_dock",
    "load_model",
    "load_vessel",
    "rotation_from_heel_trim_yaw",
    "sounding_table",
    "tank_states",
]
