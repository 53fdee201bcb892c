"""floatdock: time-domain simulation of floating dry docks.

The engine is C++ (``floatdock._core``); this package is its public Python face. Units are SI
(m, kg, s, N); angles are degrees at this boundary. Body frame: x forward from the aft end,
y to port, z up from the keel. See ``docs/notation.md`` for the naming of frames and vectors.
"""

from floatdock._core import (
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
    cross_curves,
    equilibrium,
    heel_trim_yaw_from_rotation,
    hull_bottom_height_map,
    hydrostatics,
    rotation_from_heel_trim_yaw,
    sounding_table,
    tank_states,
)
from floatdock._core import __version__ as _core_version
from floatdock.stability import GzCurve, curves_of_form, gz_curve

__version__: str = _core_version

__all__ = [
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
    "cross_curves",
    "curves_of_form",
    "equilibrium",
    "gz_curve",
    "heel_trim_yaw_from_rotation",
    "hull_bottom_height_map",
    "hydrostatics",
    "rotation_from_heel_trim_yaw",
    "sounding_table",
    "tank_states",
]
