"""
floatdock's C++ engine. Use the public package `floatdock`, not this module.
"""
from __future__ import annotations
import collections.abc
import numpy
import numpy.typing
import os
import typing
__all__: list[str] = ['CriterionResult', 'DockDecks', 'DockRuleLimits', 'Environment', 'EquilibriumResult', 'HeightMap', 'Hull', 'HullSections', 'HydrostaticProperties', 'InputError', 'MeshError', 'Tank', 'TankSet', 'TankState', 'check_dock_criteria', 'cross_curves', 'dock_freeboards', 'equilibrium', 'heel_trim_yaw_from_rotation', 'hull_bottom_height_map', 'hydrostatics', 'rotation_from_heel_trim_yaw', 'sounding_table', 'tank_states']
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
class DockDecks:
    """
    The decks of a U-section dock (body frame, m): pontoon deck at pontoon_depth over the full breadth, wing walls of wall_width with the top deck at top_deck.
    """
    def __init__(self, length: typing.SupportsFloat | typing.SupportsIndex, breadth: typing.SupportsFloat | typing.SupportsIndex, pontoon_depth: typing.SupportsFloat | typing.SupportsIndex, wall_width: typing.SupportsFloat | typing.SupportsIndex, top_deck: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def breadth(self) -> float:
        ...
    @property
    def length(self) -> float:
        ...
    @property
    def pontoon_depth(self) -> float:
        ...
    @property
    def top_deck(self) -> float:
        ...
    @property
    def wall_width(self) -> float:
        ...
class DockRuleLimits:
    """
    Class-rule limits (m), PHYSICS.md §8.
    """
    def __init__(self, *, min_gm: typing.SupportsFloat | typing.SupportsIndex = 1.0, min_top_deck_freeboard: typing.SupportsFloat | typing.SupportsIndex = 1.0, min_pontoon_freeboard_centreline: typing.SupportsFloat | typing.SupportsIndex = 0.3, min_pontoon_freeboard_wing: typing.SupportsFloat | typing.SupportsIndex = 0.075) -> None:
        ...
    @property
    def min_gm(self) -> float:
        ...
    @property
    def min_pontoon_freeboard_centreline(self) -> float:
        ...
    @property
    def min_pontoon_freeboard_wing(self) -> float:
        ...
    @property
    def min_top_deck_freeboard(self) -> float:
        ...
class CriterionResult:
    """
    One rule check: value ≥ limit passes.
    """
    def __repr__(self) -> str:
        ...
    @property
    def condition(self) -> str:
        ...
    @property
    def limit(self) -> float:
        """
        (m)
        """
    @property
    def margin(self) -> float:
        """
        value − limit (m)
        """
    @property
    def name(self) -> str:
        ...
    @property
    def passed(self) -> bool:
        ...
    @property
    def value(self) -> float:
        """
        (m)
        """
class Tank:
    """
    A closed ballast compartment in the body frame with a permeability (the fraction of its volume water can fill) and a water density.
    """
    @staticmethod
    def box(name: str, x_min: typing.SupportsFloat | typing.SupportsIndex, x_max: typing.SupportsFloat | typing.SupportsIndex, y_min: typing.SupportsFloat | typing.SupportsIndex, y_max: typing.SupportsFloat | typing.SupportsIndex, z_min: typing.SupportsFloat | typing.SupportsIndex, z_max: typing.SupportsFloat | typing.SupportsIndex, *, permeability: typing.SupportsFloat | typing.SupportsIndex, density: typing.SupportsFloat | typing.SupportsIndex = 1025.0) -> Tank:
        """
        A box tank (body frame bounds, m).
        """
    def __init__(self, name: str, shape: Hull, *, permeability: typing.SupportsFloat | typing.SupportsIndex, density: typing.SupportsFloat | typing.SupportsIndex = 1025.0) -> None:
        """
        A tank of the shape of a closed Hull mesh (body frame, m).
        """
    def __repr__(self) -> str:
        ...
    @property
    def bounds(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 3]"]:
        """
        [[min], [max]] body (m).
        """
    @property
    def capacity(self) -> float:
        """
        μ × mesh volume (m³).
        """
    @property
    def centroid(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        Moulded centroid, body (m).
        """
    @property
    def density(self) -> float:
        """
        Water density (kg/m³).
        """
    @property
    def mesh_volume(self) -> float:
        """
        Moulded volume (m³).
        """
    @property
    def name(self) -> str:
        ...
    @property
    def permeability(self) -> float:
        ...
class TankSet:
    """
    The ballast tanks of a body, in a fixed order.
    """
    def __init__(self, tanks: collections.abc.Sequence[Tank]) -> None:
        ...
    def __len__(self) -> int:
        ...
    def check_inside(self, hull: Hull) -> None:
        """
        InputError naming the first tank that is not inside `hull`.
        """
    def index_of(self, name: str) -> int:
        ...
    @property
    def names(self) -> list[str]:
        ...
    @property
    def tanks(self) -> list[Tank]:
        ...
    @property
    def total_capacity(self) -> float:
        """
        (m³)
        """
class TankState:
    """
    The water in one tank at one pose.
    """
    @property
    def centroid_body(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        Water centroid, body (m).
        """
    @property
    def fill(self) -> str:
        """
        'empty', 'partial' or 'full'.
        """
    @property
    def free_surface_area(self) -> float:
        """
        (m²)
        """
    @property
    def i_l(self) -> float:
        """
        Free-surface longitudinal second moment (m⁴).
        """
    @property
    def i_t(self) -> float:
        """
        Free-surface transverse second moment (m⁴).
        """
    @property
    def level(self) -> float:
        """
        Free surface height above the sea plane (m).
        """
    @property
    def level_body(self) -> float:
        """
        Sounding: body z of the free surface on the tank's sounding line (m).
        """
    @property
    def mass(self) -> float:
        """
        (kg)
        """
    @property
    def volume(self) -> float:
        """
        (m³)
        """
class HullSections:
    """
    A hull split into closed slabs between stations (body x, m), for sectional buoyancy and deflected hydrostatics.
    """
    @staticmethod
    def knuckles(hull: Hull, min_angle: typing.SupportsFloat | typing.SupportsIndex = 10.0) -> list[float]:
        """
        Body x (m) of the hull's transverse knuckles: edges across the hull where the faces meet at more than `min_angle` degrees (ends excluded).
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
    def free_surface_correction(self) -> tuple[float, float]:
        """
        (GG_fs transverse, GG_fs longitudinal) = Σ ρ_t μ_t i / (ρ ∇) (m).
        """
    @property
    def gm_l(self) -> float:
        """
        Longitudinal metacentric height, free-surface corrected (m).
        """
    @property
    def gm_l_solid(self) -> float:
        """
        Longitudinal GM with the tank water frozen (m).
        """
    @property
    def gm_t(self) -> float:
        """
        Transverse metacentric height, free-surface corrected: GM_solid − GG_fs (m).
        """
    @property
    def gm_t_solid(self) -> float:
        """
        Transverse GM with the tank water frozen at its centroid (m).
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
    def tanks(self) -> list[TankState]:
        """
        TankState of every tank.
        """
    @property
    def total_cog(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        Centre of gravity of load and water at the equilibrium, body (m).
        """
    @property
    def total_mass(self) -> float:
        """
        Load plus tank water (kg).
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
def _gz_curve(hull: typing.Any, mass: typing.SupportsFloat | typing.SupportsIndex, cog: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], heels: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], *, free_trim: bool = True, rho: typing.SupportsFloat | typing.SupportsIndex = 1025.0, g: typing.SupportsFloat | typing.SupportsIndex = 9.80665, tanks: TankSet = None, volumes: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"] | None = None) -> dict:
    """
    Righting levers at the given heels (deg): a dict of arrays 'heel' (deg), 'gz' (m), 'kn' (m), 'draft' (m), 'trim' (deg), 'converged'.
    """
def check_dock_criteria(decks: DockDecks, conditions: collections.abc.Sequence[dict], limits: DockRuleLimits = ...) -> list[CriterionResult]:
    """
    Class-rule checks (PHYSICS.md §8). `conditions`: dicts with 'condition' ('maximum_submergence', 'blocks_just_immersed' or 'working'), 'gm_t', 'gm_l' (free-surface corrected, m), 'draft' (m) and optionally 'heel', 'trim' (deg). Returns a list of CriterionResult.
    """
def cross_curves(hull: typing.Any, displacements: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], heels: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], *, lcg: typing.SupportsFloat | typing.SupportsIndex, rho: typing.SupportsFloat | typing.SupportsIndex = 1025.0, g: typing.SupportsFloat | typing.SupportsIndex = 9.80665) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
    """
    Cross curves: KN (m) with free trim, shape (len(displacements), len(heels)); displacements in kg, heels in degrees, the centre of gravity on the keel at body x = lcg (m). NaN where there is no balance.
    """
def dock_freeboards(decks: DockDecks, draft: typing.SupportsFloat | typing.SupportsIndex, heel: typing.SupportsFloat | typing.SupportsIndex = 0.0, trim: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> dict:
    """
    Least freeboards (m) of the pontoon deck on the centreline and at the wing walls and of the top deck, at mid-ship draught `draft` (m), heel and trim (deg).
    """
def equilibrium(hull: typing.Any, mass: typing.SupportsFloat | typing.SupportsIndex, cog: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], *, rho: typing.SupportsFloat | typing.SupportsIndex = 1025.0, g: typing.SupportsFloat | typing.SupportsIndex = 9.80665, tanks: TankSet = None, volumes: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"] | None = None) -> EquilibriumResult:
    """
    Free-floating equilibrium of `hull` (a Hull or HullSections) carrying `mass` (kg) with its centre of gravity `cog` (body x, y, z, m), and optionally ballast water: `tanks` (a TankSet) with `volumes` (m³ per tank), re-levelled at every pose. A hull that cannot carry the load returns status 'sinks'.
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
def hydrostatics(hull: HullSections, draft: typing.SupportsFloat | typing.SupportsIndex, heel: typing.SupportsFloat | typing.SupportsIndex = 0.0, trim: typing.SupportsFloat | typing.SupportsIndex = 0.0, *, rho: typing.SupportsFloat | typing.SupportsIndex = 1025.0, g: typing.SupportsFloat | typing.SupportsIndex = 9.80665, station_offsets: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"] | None = None) -> HydrostaticProperties:
    """
    Exact hydrostatics at a pose: `draft` is the mark reading at x = L/2 on the centreline (m), heel and trim in degrees (heel + = starboard down, trim + = bow down). `station_offsets` (m, one per station) deflect a HullSections vertically.
    """
@typing.overload
def hydrostatics(hull: Hull, draft: typing.SupportsFloat | typing.SupportsIndex, heel: typing.SupportsFloat | typing.SupportsIndex = 0.0, trim: typing.SupportsFloat | typing.SupportsIndex = 0.0, *, rho: typing.SupportsFloat | typing.SupportsIndex = 1025.0, g: typing.SupportsFloat | typing.SupportsIndex = 9.80665) -> HydrostaticProperties:
    """
    Exact hydrostatics at a pose: `draft` is the mark reading at x = L/2 on the centreline (m), heel and trim in degrees (heel + = starboard down, trim + = bow down). `station_offsets` (m, one per station) deflect a HullSections vertically.
    """
def rotation_from_heel_trim_yaw(heel: typing.SupportsFloat | typing.SupportsIndex = 0.0, trim: typing.SupportsFloat | typing.SupportsIndex = 0.0, yaw: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
    """
    Body-to-earth rotation R_WB = Rz(yaw) Ry(trim) Rx(heel), angles in degrees: heel positive = starboard down, trim positive = bow down. Returns a 3×3 array.
    """
def sounding_table(tank: Tank, num_levels: typing.SupportsInt | typing.SupportsIndex = 21) -> dict:
    """
    Upright calibration table of a tank: level (body z, m) ↔ volume (m³), with the water's centroid and free surface at each of `num_levels` levels from bottom to top.
    """
def tank_states(tanks: TankSet, volumes: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], *, hull: typing.Any, draft: typing.SupportsFloat | typing.SupportsIndex, heel: typing.SupportsFloat | typing.SupportsIndex = 0.0, trim: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> list[TankState]:
    """
    The water of each tank (volumes in m³) with the hull at a pose (draft at x = L/2, m; heel, trim in degrees): a list of TankState.
    """
__version__: str = '0.1.0'
