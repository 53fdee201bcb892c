"""
floatdock's C++ engine. Use the public package `floatdock`, not this module.
"""
from __future__ import annotations
import numpy
import numpy.typing
import os
import typing
__all__: list[str] = ['Environment', 'Hull', 'InputError', 'MeshError', 'heel_trim_yaw_from_rotation', 'rotation_from_heel_trim_yaw']
class InputError(ValueError):
    """
    Bad input: the message names the field, the value and what was expected.
    """
class MeshError(InputError):
    """
    A mesh that is not closed, manifold, outward-oriented and free of self-intersections, or a mesh file that cannot be parsed.
    """
class Environment:
    """
    Water density, gravity and water depth (SI units). The calm water surface is z = 0, the seabed z = -water_depth.
    """
    def __init__(self, *, rho: typing.SupportsFloat | typing.SupportsIndex = 1025.0, g: typing.SupportsFloat | typing.SupportsIndex = 9.80665, water_depth: typing.SupportsFloat | typing.SupportsIndex = 10000.0) -> None:
        """
        rho: water density (kg/m³); g: gravity (m/s²); water_depth (m).
        """
    def __repr__(self) -> str:
        ...
    @property
    def g(self) -> float:
        """
        Gravitational acceleration (m/s²).
        """
    @property
    def rho(self) -> float:
        """
        Water density (kg/m³).
        """
    @property
    def water_depth(self) -> float:
        """
        Water depth (m).
        """
class Hull:
    """
    A closed, outward-oriented triangle mesh in its body frame (x forward from the aft end, y to port, z up from the keel; metres). Every constructor validates the mesh and raises MeshError (a ValueError) naming the defect.
    """
    @staticmethod
    def box(length: typing.SupportsFloat | typing.SupportsIndex, breadth: typing.SupportsFloat | typing.SupportsIndex, depth: typing.SupportsFloat | typing.SupportsIndex) -> Hull:
        """
        Rectangular box x in [0, length], y in [-breadth/2, breadth/2], z in [0, depth] (m).
        """
    @staticmethod
    def from_file(path: os.PathLike | str | bytes) -> Hull:
        """
        Reads and validates an STL, OBJ, OFF, PLY or WAMIT .gdf mesh (coordinates as in the file, metres). Raises FileNotFoundError, or MeshError naming the defect.
        """
    def __init__(self, vertices: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], triangles: typing.Annotated[numpy.typing.ArrayLike, numpy.int64]) -> None:
        """
        From arrays: vertices (n, 3) in metres, triangles (m, 3) vertex indices, counter-clockwise seen from outside.
        """
    def __repr__(self) -> str:
        ...
    def to_file(self, path: os.PathLike | str | bytes) -> None:
        """
        Writes the mesh; the format follows the extension (.stl, .obj, .off, .ply, .gdf).
        """
    @property
    def bounds(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 3]"]:
        """
        Axis-aligned bounds (m), shape (2, 3): [[xmin, ymin, zmin], [xmax, ymax, zmax]].
        """
    @property
    def centroid(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        Centroid of the enclosed volume, body frame (m), shape (3,).
        """
    @property
    def source(self) -> str:
        """
        Where the mesh came from: a file path, 'array' or a builder.
        """
    @property
    def surface_area(self) -> float:
        """
        Surface area (m²).
        """
    @property
    def triangles(self) -> numpy.ndarray[typing.Any, numpy.dtype[typing.Any]]:
        """
        Vertex indices of each triangle, shape (m, 3), int32, read-only view.
        """
    @property
    def vertices(self) -> numpy.ndarray[typing.Any, numpy.dtype[typing.Any]]:
        """
        Vertex coordinates (m), shape (n, 3), read-only view.
        """
    @property
    def volume(self) -> float:
        """
        Enclosed volume (m³).
        """
def heel_trim_yaw_from_rotation(rotation: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 3]"]) -> tuple[float, float, float]:
    """
    Inverse of rotation_from_heel_trim_yaw: (heel, trim, yaw) in degrees, trim in [-90, 90].
    """
def rotation_from_heel_trim_yaw(heel: typing.SupportsFloat | typing.SupportsIndex = 0.0, trim: typing.SupportsFloat | typing.SupportsIndex = 0.0, yaw: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
    """
    Body-to-earth rotation R_WB = Rz(yaw) Ry(trim) Rx(heel), angles in degrees: heel positive = starboard down, trim positive = bow down. Returns a 3×3 array.
    """
__version__: str = '0.1.0'
