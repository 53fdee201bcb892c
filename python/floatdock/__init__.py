"""floatdock: time-domain simulation of floating dry docks.

The engine is C++ (``floatdock._core``); this package is its public Python face. Units are SI
(m, kg, s, N); angles are degrees at this boundary. Body frame: x forward from the aft end,
y to port, z up from the keel. See ``docs/notation.md`` for the naming of frames and vectors.
"""

from floatdock._core import (
    Environment,
    Hull,
    InputError,
    MeshError,
    heel_trim_yaw_from_rotation,
    rotation_from_heel_trim_yaw,
)
from floatdock._core import __version__ as _core_version

__version__: str = _core_version

__all__ = [
    "Environment",
    "Hull",
    "InputError",
    "MeshError",
    "__version__",
    "heel_trim_yaw_from_rotation",
    "rotation_from_heel_trim_yaw",
]
