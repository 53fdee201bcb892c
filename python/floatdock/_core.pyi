"""
floatdock's C++ engine. Use the public package `floatdock`, not this module.
"""
from __future__ import annotations
import collections.abc
import numpy
import numpy.typing
import os
import typing
__all__: list[str] = ['Environment', 'EquilibriumResult', 'HeightMap', 'Hull', 'HullSections', 'HydrostaticProperties', 'InputError', 'MeshError', 'cross_curves', 'equilibrium', 'heel_trim_yaw_from_rotation', 'hull_bottom_height_map', 'hydrostatics', 'rotation_from_heel_trim_yaw']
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
    @staticmethod
    def from_offsets(stations: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], waterlines: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], half_breadths: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"], source: str = 'Hull.from_offsets') -> Hull:
        """
        Symmetric hull from an offsets table: half-breadths (m) at each station x (rows, ascending) and waterline z (columns, ascending).
        """
    @staticmethod
    def u_dock(length: typing.SupportsFloat | typing.SupportsIndex, breadth: typing.SupportsFloat | typing.SupportsIndex, pontoon_depth: typing.SupportsFloat | typing.SupportsIndex, wall_width: typing.SupportsFloat | typing.SupportsIndex, wall_top: typing.SupportsFloat | typing.SupportsIndex, stations: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex] = []) -> Hull:
        """
        Floating-dock U-section prism (m): pontoon y in [-B/2, B/2], z in [0, pontoon_depth], wing walls of wall_width on the outer edges up to wall_top; `stations` add vertices at those x.
        """
    @staticmethod
    def wigley(length: typing.SupportsFloat | typing.SupportsIndex, breadth: typing.SupportsFloat | typing.SupportsIndex, draft: typing.SupportsFloat | typing.SupportsIndex, depth: typing.SupportsFloat | typing.SupportsIndex, n_length: typing.SupportsInt | typing.SupportsIndex = 40, n_depth: typing.SupportsInt | typing.SupportsIndex = 20) -> Hull:
        """
        Wigley form y = ±(B/2)(1 − ξ²)(1 − ζ²) below the design draught, wall-sided above it, flat deck at `depth` (m); volume below the draught 4/9·L·B·T.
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
class HeightMap:
    """
    Hull-bottom height z_bottom(x, y) (body frame, m) on a grid, NaN where the vertical line misses the hull.
    """
    def height_at(self, x: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], y: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> typing.Any:
        """
        Bilinear interpolation at plan positions (m); NaN outside.
        """
    @property
    def x(self) -> list[float]:
        """
        Grid x (m), ascending.
        """
    @property
    def y(self) -> list[float]:
        """
        Grid y (m), ascending.
        """
    @property
    def z_bottom(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Bottom heights (m), shape (len(x), len(y)).
        """
class HullSections:
    """
    A hull split into closed slabs between stations (body x, m), for sectional buoyancy and deflected hydrostatics.
    """
    def __init__(self, hull: Hull, stations: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex] = []) -> None:
        """
        Splits `hull` at `stations` (body x, m) with CGAL; the hull's ends are always stations.
        """
    def __repr__(self) -> str:
        ...
    @property
    def length(self) -> float:
        """
        x extent of the hull (m).
        """
    @property
    def num_slabs(self) -> int:
        ...
    @property
    def stations(self) -> list[float]:
        """
        Station x positions (m), ascending.
        """
class HydrostaticProperties:
    """
    Hydrostatics at one pose (SI units; positions in the body frame; second moments about axes through the centre of flotation parallel to the earth x axis).
    """
    def __repr__(self) -> str:
        ...
    @property
    def bml(self) -> float:
        """
        I_L/∇ (m).
        """
    @property
    def bmt(self) -> float:
        """
        I_T/∇ (m).
        """
    @property
    def cob(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        Centre of buoyancy, body (x, y, z) (m).
        """
    @property
    def cof(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        Centre of flotation, body (x, y) (m).
        """
    @property
    def displacement(self) -> float:
        """
        ρ∇ (kg).
        """
    @property
    def draft_aft(self) -> float:
        """
        Mark at the aft end (m).
        """
    @property
    def draft_fwd(self) -> float:
        """
        Mark at the fore end (m).
        """
    @property
    def draft_mid(self) -> float:
        """
        Mark at x = L/2 (m).
        """
    @property
    def i_l(self) -> float:
        """
        Longitudinal second moment (m⁴).
        """
    @property
    def i_t(self) -> float:
        """
        Transverse second moment (m⁴).
        """
    @property
    def i_tl(self) -> float:
        """
        Product moment (m⁴).
        """
    @property
    def kb(self) -> float:
        """
        Body z of the centre of buoyancy (m).
        """
    @property
    def kml(self) -> float:
        """
        KB + BM_L (m).
        """
    @property
    def kmt(self) -> float:
        """
        KB + BM_T (m).
        """
    @property
    def slab_lcb(self) -> list[float]:
        """
        Body x of each slab's centre of buoyancy (m).
        """
    @property
    def slab_volume(self) -> list[float]:
        """
        Displaced volume of each slab (m³).
        """
    @property
    def stiffness(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 6]"]:
        """
        6×6 buoyancy stiffness about the body origin, earth axes (surge, sway, heave, roll, pitch, yaw), SI units per metre and per radian; no gravity terms.
        """
    @property
    def volume(self) -> float:
        """
        Displaced volume ∇ (m³).
        """
    @property
    def waterplane_area(self) -> float:
        """
        (m²)
        """
class EquilibriumResult:
    """
    Free-floating equilibrium: status, pose and hydrostatics.
    """
    def __repr__(self) -> str:
        ...
    @property
    def converged(self) -> bool:
        ...
    @property
    def draft(self) -> float:
        """
        Mark reading at x = L/2 (m).
        """
    @property
    def gm_l(self) -> float:
        """
        Longitudinal metacentric height (m).
        """
    @property
    def gm_t(self) -> float:
        """
        Transverse metacentric height, solid masses only (m).
        """
    @property
    def heel(self) -> float:
        """
        Heel (deg, + = starboard down).
        """
    @property
    def hydrostatics(self) -> HydrostaticProperties:
        ...
    @property
    def iterations(self) -> int:
        ...
    @property
    def message(self) -> str:
        ...
    @property
    def status(self) -> str:
        """
        'converged', 'sinks', 'max_iterations' or 'no_descent'.
        """
    @property
    def trim(self) -> float:
        """
        Trim (deg, + = bow down).
        """
def _curves_of_form(hull: typing.Any, drafts: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], *, rho: typing.SupportsFloat | typing.SupportsIndex = 1025.0, g: typing.SupportsFloat | typing.SupportsIndex = 9.80665) -> dict:
    """
    Upright hydrostatics at each draught (m) as a dict of arrays (SI units; tpc in kg/cm, mctc in kg·m/cm).
    """
@typing.overload
def _gz_curve(hull: HullSections, mass: typing.SupportsFloat | typing.SupportsIndex, cog: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], heels: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], *, free_trim: bool = True, rho: typing.SupportsFloat | typing.SupportsIndex = 1025.0, g: typing.SupportsFloat | typing.SupportsIndex = 9.80665) -> dict:
    """
    Righting levers at the given heels (deg): a dict of arrays 'heel' (deg), 'gz' (m), 'kn' (m), 'draft' (m), 'trim' (deg), 'converged'. free_trim balances the pitch moment at each heel; otherwise the trim is held at its upright equilibrium value.
    """
@typing.overload
def _gz_curve(hull: Hull, mass: typing.SupportsFloat | typing.SupportsIndex, cog: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], heels: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], *, free_trim: bool = True, rho: typing.SupportsFloat | typing.SupportsIndex = 1025.0, g: typing.SupportsFloat | typing.SupportsIndex = 9.80665) -> dict:
    """
    Righting levers at the given heels (deg): a dict of arrays 'heel' (deg), 'gz' (m), 'kn' (m), 'draft' (m), 'trim' (deg), 'converged'. free_trim balances the pitch moment at each heel; otherwise the trim is held at its upright equilibrium value.
    """
def cross_curves(hull: typing.Any, displacements: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], heels: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], *, lcg: typing.SupportsFloat | typing.SupportsIndex, rho: typing.SupportsFloat | typing.SupportsIndex = 1025.0, g: typing.SupportsFloat | typing.SupportsIndex = 9.80665) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
    """
    Cross curves: KN (m) with free trim, shape (len(displacements), len(heels)); displacements in kg, heels in degrees, the centre of gravity on the keel at body x = lcg (m). NaN where there is no balance.
    """
@typing.overload
def equilibrium(hull: HullSections, mass: typing.SupportsFloat | typing.SupportsIndex, cog: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], *, rho: typing.SupportsFloat | typing.SupportsIndex = 1025.0, g: typing.SupportsFloat | typing.SupportsIndex = 9.80665) -> EquilibriumResult:
    """
    Free-floating equilibrium of the hull carrying `mass` (kg) with its centre of gravity `cog` (body x, y, z, m). A hull that cannot carry the mass returns status 'sinks'.
    """
@typing.overload
def equilibrium(hull: Hull, mass: typing.SupportsFloat | typing.SupportsIndex, cog: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], *, rho: typing.SupportsFloat | typing.SupportsIndex = 1025.0, g: typing.SupportsFloat | typing.SupportsIndex = 9.80665) -> EquilibriumResult:
    """
    Free-floating equilibrium of the hull carrying `mass` (kg) with its centre of gravity `cog` (body x, y, z, m). A hull that cannot carry the mass returns status 'sinks'.
    """
def heel_trim_yaw_from_rotation(rotation: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 3]"]) -> tuple[float, float, float]:
    """
    Inverse of rotation_from_heel_trim_yaw: (heel, trim, yaw) in degrees, trim in [-90, 90].
    """
def hull_bottom_height_map(hull: Hull, x: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], y: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex]) -> HeightMap:
    """
    Samples the lowest hull point above each (x[i], y[j]) by ray shooting (CGAL).
    """
@typing.overload
def hydrostatics(hull: Hull, draft: typing.SupportsFloat | typing.SupportsIndex, heel: typing.SupportsFloat | typing.SupportsIndex = 0.0, trim: typing.SupportsFloat | typing.SupportsIndex = 0.0, *, rho: typing.SupportsFloat | typing.SupportsIndex = 1025.0, g: typing.SupportsFloat | typing.SupportsIndex = 9.80665) -> HydrostaticProperties:
    """
    Exact hydrostatics at a pose: `draft` is the mark reading at x = L/2 on the centreline (m), heel and trim in degrees (heel + = starboard down, trim + = bow down). `station_offsets` (m, one per station) deflect a HullSections vertically.
    """
@typing.overload
def hydrostatics(hull: HullSections, draft: typing.SupportsFloat | typing.SupportsIndex, heel: typing.SupportsFloat | typing.SupportsIndex = 0.0, trim: typing.SupportsFloat | typing.SupportsIndex = 0.0, *, rho: typing.SupportsFloat | typing.SupportsIndex = 1025.0, g: typing.SupportsFloat | typing.SupportsIndex = 9.80665, station_offsets: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"] = ...) -> HydrostaticProperties:
    """
    Exact hydrostatics at a pose: `draft` is the mark reading at x = L/2 on the centreline (m), heel and trim in degrees (heel + = starboard down, trim + = bow down). `station_offsets` (m, one per station) deflect a HullSections vertically.
    """
def rotation_from_heel_trim_yaw(heel: typing.SupportsFloat | typing.SupportsIndex = 0.0, trim: typing.SupportsFloat | typing.SupportsIndex = 0.0, yaw: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
    """
    Body-to-earth rotation R_WB = Rz(yaw) Ry(trim) Rx(heel), angles in degrees: heel positive = starboard down, trim positive = bow down. Returns a 3×3 array.
    """
__version__: str = '0.1.0'
