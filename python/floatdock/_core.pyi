"""
floatdock's C++ engine. Use the public package `floatdock`, not this module.
"""
from __future__ import annotations
import collections.abc
import numpy
import numpy.typing
import os
import typing
__all__: list[str] = ['BeamModel', 'BeamResult', 'BeamSolver', 'BlockLaw', 'BodyMotion', 'BoundaryBinding', 'BoundaryKind', 'CatenarySolution', 'Controller', 'ControllerCommands', 'ControllerSensors', 'CoupledModel', 'CriterionResult', 'DockDecks', 'DockRuleLimits', 'DockVesselLinks', 'DockingBlocks', 'Environment', 'EquilibriumResult', 'FloatingBodyModel', 'FrictionLaw', 'GirderCoupling', 'GirderModel', 'HeightMap', 'Hull', 'HullSections', 'HydrodynamicTable', 'HydrostaticProperties', 'InputError', 'LinkKind', 'LinkSpec', 'MeshError', 'ModifiedPController', 'MooringLineSet', 'MooringLoad', 'NetworkInputs', 'NetworkOptions', 'NetworkSpec', 'NodeKind', 'NodeSpec', 'NormalForce', 'OutputValues', 'PIController', 'PipeNetwork', 'Plate', 'RailCrane', 'RigidBodyProperties', 'SavedState', 'ScheduleController', 'ScheduleStep', 'SectionProperties', 'Simulation', 'SlideOffCheck', 'SpringForce', 'SteadyOptions', 'SteadyReport', 'SteadySolution', 'SteadySolver', 'SteadyStatus', 'Tank', 'TankSet', 'TankState', 'TrajectoryController', 'VesselModel', 'boundary_inflows', 'box_added_mass_estimate', 'box_hydrodynamic_table', 'box_natural_frequencies', 'box_radiation_damping_estimate', 'build_pipe_network', 'catenary', 'check_dock_criteria', 'coriolis_centripetal_force', 'coriolis_centripetal_matrix', 'cross_curves', 'damping_from_critical_fraction', 'darcy_friction_factor', 'default_npsh_required', 'dock_freeboards', 'equilibrium', 'gravity_wrench_vector', 'heel_trim_yaw_from_rotation', 'hull_bottom_height_map', 'hunt_crossley_damping_from_restitution', 'hydrostatics', 'immersion_errors', 'initial_state', 'limit_commands', 'network_boundary_jacobian', 'network_jacobian', 'network_residual', 'newton_euler_residual', 'node_heads', 'normal_force', 'pump_conditions', 'pump_heads', 'rectangle_rotation_coefficient', 'rectangle_translation_coefficient', 'regularised_coulomb_friction', 'restitution_from_hunt_crossley_damping', 'rigid_body_mass_matrix', 'rotation_from_heel_trim_yaw', 'section_properties_from_plates', 'solve_steady', 'sounding_table', 'spring_force', 'tank_states']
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
    Class-rule limits (m), docs/physics.md §8.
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
        Splits `hull` at `stations` (body x, m) into closed slabs (sections capped with CGAL); the hull's ends are always stations.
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
class NodeKind:
    """
    What a network node is.
    
    Members:
    
      junction
    
      tank
    
      sea_chest
    
      outlet
    """
    __members__: typing.ClassVar[dict[str, NodeKind]]
    junction: typing.ClassVar[NodeKind]
    outlet: typing.ClassVar[NodeKind]
    sea_chest: typing.ClassVar[NodeKind]
    tank: typing.ClassVar[NodeKind]
    @typing.overload
    def __eq__(self, other: NodeKind) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: NodeKind) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class LinkKind:
    """
    What a network link is.
    
    Members:
    
      pipe
    
      valve
    
      check_valve
    
      pump
    
      orifice
    """
    __members__: typing.ClassVar[dict[str, LinkKind]]
    check_valve: typing.ClassVar[LinkKind]
    orifice: typing.ClassVar[LinkKind]
    pipe: typing.ClassVar[LinkKind]
    pump: typing.ClassVar[LinkKind]
    valve: typing.ClassVar[LinkKind]
    @typing.overload
    def __eq__(self, other: LinkKind) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: LinkKind) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class FrictionLaw:
    """
    Turbulent friction-factor formula of the pipes.
    
    Members:
    
      colebrook_white
    
      swamee_jain
    """
    __members__: typing.ClassVar[dict[str, FrictionLaw]]
    colebrook_white: typing.ClassVar[FrictionLaw]
    swamee_jain: typing.ClassVar[FrictionLaw]
    @typing.overload
    def __eq__(self, other: FrictionLaw) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: FrictionLaw) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class SteadyStatus:
    """
    Outcome of a steady network solve.
    
    Members:
    
      converged
    
      max_iterations
    
      singular
    
      line_search_failed
    """
    __members__: typing.ClassVar[dict[str, SteadyStatus]]
    converged: typing.ClassVar[SteadyStatus]
    line_search_failed: typing.ClassVar[SteadyStatus]
    max_iterations: typing.ClassVar[SteadyStatus]
    singular: typing.ClassVar[SteadyStatus]
    @typing.overload
    def __eq__(self, other: SteadyStatus) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: SteadyStatus) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class NodeSpec:
    """
    A node of a network description.
    """
    kind: NodeKind
    name: str
    def __init__(self, name: str, kind: NodeKind = ..., entrance_loss_coefficient: typing.SupportsFloat | typing.SupportsIndex = 0.5, exit_loss_coefficient: typing.SupportsFloat | typing.SupportsIndex = 1.0) -> None:
        ...
    @property
    def entrance_loss_coefficient(self) -> float:
        """
        boundary node: K of the flow out of it into a link (default 0.5)
        """
    @entrance_loss_coefficient.setter
    def entrance_loss_coefficient(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def exit_loss_coefficient(self) -> float:
        """
        boundary node: K of the flow from a link into it (default 1.0)
        """
    @exit_loss_coefficient.setter
    def exit_loss_coefficient(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class LinkSpec:
    """
    A link of a network description (SI units; valve openings in degrees).
    """
    kind: LinkKind
    name: str
    def __init__(self) -> None:
        ...
    @property
    def area(self) -> float:
        """
        orifice nominal area, m²
        """
    @area.setter
    def area(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def diameter(self) -> float:
        """
        m
        """
    @diameter.setter
    def diameter(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def discharge_coefficient(self) -> float:
        """
        orifice C_d
        """
    @discharge_coefficient.setter
    def discharge_coefficient(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def from_node(self) -> str:
        """
        upstream node (positive flow from → to)
        """
    @from_node.setter
    def from_node(self, arg0: str) -> None:
        ...
    @property
    def head_linear(self) -> float:
        """
        pump a1, s/m²
        """
    @head_linear.setter
    def head_linear(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def head_quadratic(self) -> float:
        """
        pump a2, s²/m⁵ (< 0)
        """
    @head_quadratic.setter
    def head_quadratic(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def length(self) -> float:
        """
        m
        """
    @length.setter
    def length(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def loss_coefficient(self) -> float:
        """
        K
        """
    @loss_coefficient.setter
    def loss_coefficient(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_flow(self) -> float | None:
        """
        pump run-out flow at rated speed, m³/s (None: 1.2 × rated flow)
        """
    @max_flow.setter
    def max_flow(self, arg0: typing.SupportsFloat | typing.SupportsIndex | None) -> None:
        ...
    @property
    def npsh_required(self) -> float | None:
        """
        pump NPSH required at the rated point, m (None: the default rule; 0: not checked)
        """
    @npsh_required.setter
    def npsh_required(self, arg0: typing.SupportsFloat | typing.SupportsIndex | None) -> None:
        ...
    @property
    def position(self) -> typing.Annotated[list[float], "FixedSize(3)"]:
        """
        pump impeller position, body frame, m
        """
    @position.setter
    def position(self, arg0: typing.Annotated[collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], "FixedSize(3)"]) -> None:
        ...
    @property
    def rated_flow(self) -> float:
        """
        pump rated flow, m³/s
        """
    @rated_flow.setter
    def rated_flow(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def roughness(self) -> float:
        """
        m
        """
    @roughness.setter
    def roughness(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def shutoff_head(self) -> float:
        """
        pump H0, m
        """
    @shutoff_head.setter
    def shutoff_head(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def to_node(self) -> str:
        """
        downstream node
        """
    @to_node.setter
    def to_node(self, arg0: str) -> None:
        ...
    @property
    def valve_loss_coefficient(self) -> list[float]:
        """
        K at each table opening
        """
    @valve_loss_coefficient.setter
    def valve_loss_coefficient(self, arg0: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex]) -> None:
        ...
    @property
    def valve_opening(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        valve table openings, deg (90 = fully open)
        """
    @valve_opening.setter
    def valve_opening(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
class NetworkOptions:
    """
    Constants and regularisation of the laws.
    """
    friction_law: FrictionLaw
    def __init__(self) -> None:
        ...
    @property
    def atmospheric_pressure(self) -> float:
        """
        Pa
        """
    @atmospheric_pressure.setter
    def atmospheric_pressure(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def check_valve_band(self) -> float:
        """
        m
        """
    @check_valve_band.setter
    def check_valve_band(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def closed_link_conductance(self) -> float:
        """
        m²/s
        """
    @closed_link_conductance.setter
    def closed_link_conductance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def density(self) -> float:
        """
        kg/m³ (NPSH)
        """
    @density.setter
    def density(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def g(self) -> float:
        """
        m/s²
        """
    @g.setter
    def g(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def gate_band(self) -> float:
        """
        m
        """
    @gate_band.setter
    def gate_band(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def kinematic_viscosity(self) -> float:
        """
        m²/s
        """
    @kinematic_viscosity.setter
    def kinematic_viscosity(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def limit_band(self) -> float:
        """
        ε of the pump limits' smooth minima, fraction of n² H₀
        """
    @limit_band.setter
    def limit_band(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def pump_regularisation_fraction(self) -> float:
        """
        pumps' Q_ε / rated flow
        """
    @pump_regularisation_fraction.setter
    def pump_regularisation_fraction(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def regularisation_velocity(self) -> float:
        """
        m/s
        """
    @regularisation_velocity.setter
    def regularisation_velocity(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def vapour_pressure(self) -> float:
        """
        Pa
        """
    @vapour_pressure.setter
    def vapour_pressure(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class NetworkSpec:
    """
    Nodes, links and options of a network.
    """
    options: NetworkOptions
    def __init__(self) -> None:
        ...
    @property
    def links(self) -> list[LinkSpec]:
        ...
    @links.setter
    def links(self, arg0: collections.abc.Sequence[LinkSpec]) -> None:
        ...
    @property
    def nodes(self) -> list[NodeSpec]:
        ...
    @nodes.setter
    def nodes(self, arg0: collections.abc.Sequence[NodeSpec]) -> None:
        ...
class PipeNetwork:
    """
    The immutable network model (build with build_pipe_network).
    """
    def link_index(self, name: str) -> int:
        ...
    def node_index(self, name: str) -> int:
        ...
    @property
    def boundary_column_starts(self) -> list[int]:
        ...
    @property
    def boundary_count(self) -> int:
        ...
    @property
    def boundary_entrance_loss(self) -> list[float]:
        ...
    @property
    def boundary_exit_loss(self) -> list[float]:
        ...
    @property
    def boundary_names(self) -> list[str]:
        ...
    @property
    def boundary_row_indices(self) -> list[int]:
        ...
    @property
    def column_starts(self) -> list[int]:
        ...
    @property
    def junction_count(self) -> int:
        ...
    @property
    def junction_names(self) -> list[str]:
        ...
    @property
    def link_count(self) -> int:
        ...
    @property
    def link_kinds(self) -> list[LinkKind]:
        ...
    @property
    def link_names(self) -> list[str]:
        ...
    @property
    def node_count(self) -> int:
        ...
    @property
    def node_kinds(self) -> list[NodeKind]:
        ...
    @property
    def node_names(self) -> list[str]:
        ...
    @property
    def options(self) -> NetworkOptions:
        ...
    @property
    def orifice_names(self) -> list[str]:
        ...
    @property
    def pump_max_flow(self) -> list[float]:
        """
        run-out flow, m³/s
        """
    @property
    def pump_names(self) -> list[str]:
        ...
    @property
    def pump_npsh_required(self) -> list[float]:
        """
        NPSH required at the rated point, m
        """
    @property
    def pump_position(self) -> list[typing.Annotated[list[float], "FixedSize(3)"]]:
        """
        body frame, m
        """
    @property
    def pump_rated_flow(self) -> list[float]:
        """
        m³/s
        """
    @property
    def row_indices(self) -> list[int]:
        ...
    @property
    def state_size(self) -> int:
        ...
    @property
    def valve_names(self) -> list[str]:
        ...
class NetworkInputs:
    """
    Inputs of one evaluation: boundary heads (m, earth frame), in/out flow factors [0, 1], valve openings (deg), pump speeds, orifice areas (m²), malfunctions.
    """
    power_loss: bool
    def __init__(self, network: PipeNetwork) -> None:
        ...
    def check(self, network: PipeNetwork) -> None:
        """
        Raise ValueError unless the inputs fit the network.
        """
    @property
    def boundary_head(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @boundary_head.setter
    def boundary_head(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
    @property
    def inflow_factor(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @inflow_factor.setter
    def inflow_factor(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
    @property
    def orifice_area(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @orifice_area.setter
    def orifice_area(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
    @property
    def outflow_factor(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @outflow_factor.setter
    def outflow_factor(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
    @property
    def pump_elevation(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        per pump: impeller elevation in the earth frame, m
        """
    @pump_elevation.setter
    def pump_elevation(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
    @property
    def pump_failed(self) -> list[bool]:
        ...
    @pump_failed.setter
    def pump_failed(self, arg0: collections.abc.Sequence[bool]) -> None:
        ...
    @property
    def pump_speed(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @pump_speed.setter
    def pump_speed(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
    @property
    def valve_opening(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        commanded openings, deg (0 closed, 90 open)
        """
    @valve_opening.setter
    def valve_opening(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
    @property
    def valve_stuck(self) -> list[bool]:
        ...
    @valve_stuck.setter
    def valve_stuck(self, arg0: collections.abc.Sequence[bool]) -> None:
        ...
    @property
    def valve_stuck_opening(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        openings of stuck valves, deg
        """
    @valve_stuck_opening.setter
    def valve_stuck_opening(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
class SteadyOptions:
    """
    Controls of the steady Newton solve.
    """
    def __init__(self) -> None:
        ...
    @property
    def continuity_scale(self) -> float:
        """
        s/m²
        """
    @continuity_scale.setter
    def continuity_scale(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def flow_tolerance(self) -> float:
        """
        on the estimated flow error, relative to |Q| + Q_ε
        """
    @flow_tolerance.setter
    def flow_tolerance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def head_tolerance(self) -> float:
        """
        on the estimated head error, m
        """
    @head_tolerance.setter
    def head_tolerance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_iterations(self) -> int:
        ...
    @max_iterations.setter
    def max_iterations(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def tolerance(self) -> float:
        """
        on the scaled residual, m
        """
    @tolerance.setter
    def tolerance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class SteadyReport:
    """
    Report of a steady solve.
    """
    @property
    def converged(self) -> bool:
        ...
    @property
    def iterations(self) -> int:
        ...
    @property
    def message(self) -> str:
        ...
    @property
    def residual_norm(self) -> float:
        ...
    @property
    def status(self) -> SteadyStatus:
        ...
class SteadySolution:
    """
    A steady report and the state [Q; h].
    """
    @property
    def report(self) -> SteadyReport:
        ...
    @property
    def state(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
class SteadySolver:
    """
    Newton solver bound to a network (keeps its factorisation).
    """
    def __init__(self, network: PipeNetwork) -> None:
        ...
    def solve(self, inputs: NetworkInputs, state: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], options: SteadyOptions = ...) -> SteadySolution:
        """
        Solve from `state` (warm start); returns a SteadySolution.
        """
    def solve_in_place(self, inputs: NetworkInputs, state: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]", "flags.writeable"], options: SteadyOptions = ...) -> SteadyReport:
        """
        Solve from `state` (a writable contiguous float64 array of state_size, the warm start), overwritten by the solution [Q; h] as C++ SteadySolver::solve does; returns the SteadyReport. No copies: the fast path for repeated solves.
        """
class CatenarySolution:
    """
    The solution of one elastic catenary line (fd.catenary).
    """
    def __repr__(self) -> str:
        ...
    @property
    def anchor_h(self) -> float:
        """
        Horizontal tension at the anchor, toward the fairlead (N).
        """
    @property
    def anchor_tension(self) -> float:
        """
        Tension magnitude at the anchor (N).
        """
    @property
    def anchor_uplift_angle(self) -> float:
        """
        Angle of the line above the seabed at the anchor (deg).
        """
    @property
    def anchor_v(self) -> float:
        """
        Vertical tension at the anchor, upward (N).
        """
    @property
    def converged(self) -> bool:
        ...
    @property
    def fairlead_h(self) -> float:
        """
        Horizontal tension at the fairlead, toward the anchor (N).
        """
    @property
    def fairlead_tension(self) -> float:
        """
        Tension magnitude at the fairlead (N).
        """
    @property
    def fairlead_v(self) -> float:
        """
        Vertical tension at the fairlead, downward (N).
        """
    @property
    def iterations(self) -> int:
        """
        Newton iterations (0 for a closed form).
        """
    @property
    def message(self) -> str:
        """
        A sentence on the status.
        """
    @property
    def profile(self) -> str:
        """
        'suspended', 'touchdown', 'touchdown_anchor_slack', 'hanging_slack', 'vertical', 'on_seabed', 'straight' or 'none'.
        """
    @property
    def residual(self) -> float:
        """
        Largest geometric residual at the solution (m).
        """
    @property
    def seabed_length(self) -> float:
        """
        Unstretched length lying on the seabed (m).
        """
    @property
    def status(self) -> str:
        """
        'converged', 'too_short', 'max_iterations' or 'no_solution'.
        """
    @property
    def stiffness(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 2]"]:
        """
        2×2 d(fairlead_h, fairlead_v)/d(span_x, span_z) (N/m).
        """
class MooringLoad:
    """
    The load of a body's mooring lines at one pose (earth frame W).
    """
    @property
    def anchor_tension(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        Anchor tension (N).
        """
    @property
    def anchor_uplift_angle(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        Uplift angle at the anchor (deg).
        """
    @property
    def fairlead_h(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        Horizontal fairlead tension (N).
        """
    @property
    def fairlead_position(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        (n, 3) fairlead positions in W (m).
        """
    @property
    def fairlead_v(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        Vertical fairlead tension (N).
        """
    @property
    def force(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        Force on the body (N), in W.
        """
    @property
    def line_force(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        (n, 3) force of each line on the body (N), in W.
        """
    @property
    def lines_not_converged(self) -> int:
        ...
    @property
    def profile(self) -> list[str]:
        """
        Per-line profile.
        """
    @property
    def seabed_length(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        Length on the seabed (m).
        """
    @property
    def span_x(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        Horizontal fairlead–anchor distance (m).
        """
    @property
    def span_z(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        Fairlead height above the anchor (m).
        """
    @property
    def status(self) -> list[str]:
        """
        Per-line status.
        """
    @property
    def stiffness(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 6]"]:
        """
        6×6 −d(force, torque)/d(translation, rotation vector), in W (N/m, N, N·m/rad).
        """
    @property
    def tension(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        Fairlead tension per line (N).
        """
    @property
    def torque(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        Torque about the body origin (N·m), in W.
        """
class MooringLineSet:
    """
    A body's catenary lines: anchors in the earth frame, fairleads in the body frame. Keeps each line's last solution as the warm start of the next evaluate().
    """
    def __init__(self, names: collections.abc.Sequence[str], anchors: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"], fairleads: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"], *, length: typing.Any, ea: typing.Any, weight: typing.Any, seabed_friction: typing.Any = None, tolerance: typing.SupportsFloat | typing.SupportsIndex = 1e-11, max_iterations: typing.SupportsInt | typing.SupportsIndex = 60, max_strain: typing.SupportsFloat | typing.SupportsIndex = 1.0) -> None:
        """
        names: line names; anchors: (n, 3) p_WA_W (m); fairleads: (n, 3) p_BF_B (m); length (m), ea (N), weight (N/m, submerged), seabed_friction: one value or one per line.
        """
    def evaluate(self, position: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], heel: typing.SupportsFloat | typing.SupportsIndex = 0.0, trim: typing.SupportsFloat | typing.SupportsIndex = 0.0, yaw: typing.SupportsFloat | typing.SupportsIndex = 0.0, *, warm_start: bool = True) -> MooringLoad:
        """
        Load of the lines with the body origin at `position` (earth frame, m) and heel, trim, yaw (deg; R_WB = R_z(yaw) R_y(trim) R_x(heel)).
        """
    @property
    def names(self) -> list[str]:
        ...
class DockVesselLinks:
    """
    Ropes (tension-only, pretension, optional constant-tension winch) and fenders (compression-only) between dock and vessel.
    """
    def __init__(self, ropes: collections.abc.Sequence[dict], fenders: collections.abc.Sequence[dict], *, reference_vessel_origin: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        """
        ropes: dicts name, vessel_point (vessel frame, m), dock_point (dock frame, m), ea (N), pretension (N, at the reference pose), optional winch_tension (N); fenders: dicts name, position, normal (toward the vessel), thickness (m), stiffness (N/m) in the dock frame, vessel_point, vessel_normal (outward) of the vessel's side plane in the vessel frame; reference_vessel_origin: the vessel origin in the dock frame (m) at which the ropes carry their pretension (vessel axes parallel to the dock's).
        """
    def evaluate(self, *, dock_position: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], dock_heel: typing.SupportsFloat | typing.SupportsIndex = 0.0, dock_trim: typing.SupportsFloat | typing.SupportsIndex = 0.0, dock_yaw: typing.SupportsFloat | typing.SupportsIndex = 0.0, vessel_position: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], vessel_heel: typing.SupportsFloat | typing.SupportsIndex = 0.0, vessel_trim: typing.SupportsFloat | typing.SupportsIndex = 0.0, vessel_yaw: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> dict:
        """
        Loads at the poses (earth-frame origins, m; angles in deg): a dict of dock_force, dock_torque (about the dock origin), vessel_force, vessel_torque (about the vessel origin), all in W (N, N·m), and per-rope tension/length, per-fender compression/force.
        """
class BlockLaw:
    """
    Normal law of a docking block: spring F_s(δ) ('linear', 'cubic', 'table', 'wood_crushing') with Hunt–Crossley damping, F_n = max(0, F_s(δ)(1 + damping·δ̇)) (floatdock/contact/block_law.hpp).
    """
    @staticmethod
    def cubic(stiffness: typing.SupportsFloat | typing.SupportsIndex, cubic_stiffness: typing.SupportsFloat | typing.SupportsIndex, *, damping: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> BlockLaw:
        """
        F_s = k₁ δ + k₃ δ³; stiffness k₁ (N/m), cubic_stiffness k₃ (N/m³, ≥ 0).
        """
    @staticmethod
    def linear(stiffness: typing.SupportsFloat | typing.SupportsIndex, *, damping: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> BlockLaw:
        """
        F_s = k δ; stiffness k (N/m), damping α (s/m).
        """
    @staticmethod
    def table(penetration: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], force: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], *, damping: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> BlockLaw:
        """
        F_s piecewise linear through (penetration (m), force (N)), starting at (0, 0), monotone; the last segment continues beyond the table.
        """
    @staticmethod
    def wood_crushing(stiffness: typing.SupportsFloat | typing.SupportsIndex, crushed_stiffness: typing.SupportsFloat | typing.SupportsIndex, crushing_pressure: typing.SupportsFloat | typing.SupportsIndex, cap_area: typing.SupportsFloat | typing.SupportsIndex, *, knee_fraction: typing.SupportsFloat | typing.SupportsIndex = 0.05, damping: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> BlockLaw:
        """
        Steel + wood in series: stiffness (N/m) up to F_c = crushing_pressure (Pa) × cap_area (m²), crushed_stiffness (N/m) beyond; the stiffness blends linearly over ±knee_fraction × F_c/k around the knee (0: bilinear).
        """
    def __repr__(self) -> str:
        ...
    def knee_penetration(self) -> float:
        """
        δ_k = F_c / k (m), wood_crushing.
        """
    @property
    def crushed_stiffness(self) -> float:
        """
        k_c (N/m).
        """
    @property
    def crushing_force(self) -> float:
        """
        F_c (N).
        """
    @property
    def cubic_stiffness(self) -> float:
        """
        k₃ (N/m³).
        """
    @property
    def damping(self) -> float:
        """
        Hunt–Crossley α (s/m).
        """
    @property
    def kind(self) -> str:
        """
        'linear', 'cubic', 'table' or 'wood_crushing'.
        """
    @property
    def knee_half_width(self) -> float:
        """
        h (m).
        """
    @property
    def stiffness(self) -> float:
        """
        k or k₁ (N/m).
        """
    @property
    def table_force(self) -> list[float]:
        """
        F_i (N).
        """
    @property
    def table_penetration(self) -> list[float]:
        """
        δ_i (m).
        """
class SpringForce:
    """
    F_s (N) and dF_s/dδ (N/m).
    """
    @property
    def force(self) -> float:
        ...
    @property
    def stiffness(self) -> float:
        ...
class NormalForce:
    """
    F_n (N) and its partial derivatives.
    """
    @property
    def d_penetration(self) -> float:
        """
        ∂F_n/∂δ (N/m).
        """
    @property
    def d_rate(self) -> float:
        """
        ∂F_n/∂δ̇ (N·s/m).
        """
    @property
    def force(self) -> float:
        ...
class DockingBlocks:
    """
    Docking blocks on the dock and their contact with the vessel's hull bottom (height map), with the workspace of the last evaluation (floatdock/contact/docking_blocks.hpp).
    """
    def __init__(self, names: collections.abc.Sequence[str], positions: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"], *, law: typing.Any, cap_area: typing.Any, friction_coefficient: typing.Any, normals: typing.Any = None, slip_velocity_scale: typing.SupportsFloat | typing.SupportsIndex = 0.001) -> None:
        """
        names: block names; positions: (n, 3) top (cap) centres p_DB_D in the dock frame (m); law: one BlockLaw or one per block; cap_area (m²) and friction_coefficient: one value or one per block; normals: (n, 3) cap normals in the dock frame (default +z); slip_velocity_scale: v_reg of the friction (m/s).
        """
    def __len__(self) -> int:
        ...
    def block_beam_point_loads(self) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]]:
        """
        The last evaluation's block reactions as girder point loads: (positions: block x in the dock frame (m), forces: dock-z force on the dock (N, + up)).
        """
    def evaluate(self, vessel_bottom: HeightMap, *, dock_position: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], dock_heel: typing.SupportsFloat | typing.SupportsIndex = 0.0, dock_trim: typing.SupportsFloat | typing.SupportsIndex = 0.0, dock_yaw: typing.SupportsFloat | typing.SupportsIndex = 0.0, dock_velocity: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"] = ..., dock_angular_velocity: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"] = ..., vessel_position: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], vessel_heel: typing.SupportsFloat | typing.SupportsIndex = 0.0, vessel_trim: typing.SupportsFloat | typing.SupportsIndex = 0.0, vessel_yaw: typing.SupportsFloat | typing.SupportsIndex = 0.0, vessel_velocity: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"] = ..., vessel_angular_velocity: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"] = ..., top_offset: typing.Any = None, top_offset_rate: typing.Any = None) -> dict:
        """
        Block loads with the dock and the vessel at their poses and velocities.
        
        vessel_bottom: the vessel's HeightMap (its body frame); *_position: body origins in the earth
        frame (m); *_heel, *_trim, *_yaw: degrees (R_WB = R_z(yaw) R_y(trim) R_x(heel));
        *_velocity, *_angular_velocity: v_WBo_B (m/s) and w_WB_B (rad/s) in the body's own axes;
        top_offset (m, along the cap normal) and top_offset_rate (m/s): one value or one per block.
        
        Returns a dict: dock_force, dock_torque, vessel_force, vessel_torque (N, N·m; about each body's
        origin, earth axes), blocks_in_contact, and per block over_hull, in_contact (bool),
        penetration (m, NaN off the hull), penetration_rate (m/s), normal_force (N, compression
        positive), normal_stiffness (N/m), normal_damping (N·s/m), cap_pressure (Pa), slip_speed (m/s),
        friction_force (N), and (n, 3) arrays p_WC_W (contact points, m), v_slip_W (m/s), f_SC_W (force
        on the vessel, N, earth axes), f_DC_D (force on the dock, N, dock axes).
        """
    @property
    def laws(self) -> list[BlockLaw]:
        ...
    @property
    def names(self) -> list[str]:
        ...
    @property
    def normals(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        (n, 3) unit cap normals n_D (dock frame).
        """
    @property
    def positions(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        (n, 3) p_DB_D (dock frame, m).
        """
    @property
    def slip_velocity_scale(self) -> float:
        """
        v_reg (m/s).
        """
class Plate:
    """
    A longitudinal plate of the girder section (body-frame section plane, m).
    """
    def __init__(self, *, thickness: typing.SupportsFloat | typing.SupportsIndex, width: typing.SupportsFloat | typing.SupportsIndex, orientation: str, y: typing.SupportsFloat | typing.SupportsIndex = 0.0, z: typing.SupportsFloat | typing.SupportsIndex) -> None:
        """
        thickness t, width w (m); orientation 'horizontal' (width along y) or 'vertical' (width along z); centre (y, z) (m).
        """
    @property
    def orientation(self) -> str:
        ...
    @property
    def thickness(self) -> float:
        """
        t (m).
        """
    @property
    def width(self) -> float:
        """
        w (m).
        """
    @property
    def y(self) -> float:
        """
        Centre y (m, + port).
        """
    @property
    def z(self) -> float:
        """
        Centre z (m, up from the keel).
        """
class SectionProperties:
    """
    Girder section properties (SI): E, G (Pa), area (m²), neutral_axis_z (m), second_moment I (m⁴), shear_area kA (m²), section moduli at deck and bottom (m³).
    """
    def __init__(self, *, youngs_modulus: typing.SupportsFloat | typing.SupportsIndex, shear_modulus: typing.SupportsFloat | typing.SupportsIndex, area: typing.SupportsFloat | typing.SupportsIndex, neutral_axis_z: typing.SupportsFloat | typing.SupportsIndex, second_moment: typing.SupportsFloat | typing.SupportsIndex, shear_area: typing.SupportsFloat | typing.SupportsIndex, section_modulus_deck: typing.SupportsFloat | typing.SupportsIndex, section_modulus_bottom: typing.SupportsFloat | typing.SupportsIndex) -> None:
        """
        Properties given directly (validated: finite, > 0 except neutral_axis_z).
        """
    def __repr__(self) -> str:
        ...
    @property
    def area(self) -> float:
        """
        A (m²).
        """
    @property
    def bending_stiffness(self) -> float:
        """
        E I (N·m²).
        """
    @property
    def neutral_axis_z(self) -> float:
        """
        z_NA (m).
        """
    @property
    def second_moment(self) -> float:
        """
        I about NA (m⁴).
        """
    @property
    def section_modulus_bottom(self) -> float:
        """
        (m³).
        """
    @property
    def section_modulus_deck(self) -> float:
        """
        (m³).
        """
    @property
    def shear_area(self) -> float:
        """
        k A (m²).
        """
    @property
    def shear_modulus(self) -> float:
        """
        G (Pa).
        """
    @property
    def shear_stiffness(self) -> float:
        """
        G k A (N).
        """
    @property
    def youngs_modulus(self) -> float:
        """
        E (Pa).
        """
class BeamModel:
    """
    Timoshenko beam FE model of the girder: nodes at the stations (body x, m), sections per element, optional Winkler foundation (N/m²).
    """
    def __init__(self, stations: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], sections: typing.Any, *, foundation_stiffness: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"] | None = None, support: str = 'chord', theory: str = 'timoshenko') -> None:
        """
        stations x_0 < … < x_n (m); sections: one SectionProperties or one per element; foundation_stiffness k (N/m², scalar array of 1 or one per element); support 'chord' (w = 0 at both ends), 'clamped' (w = θ = 0 at x_0) or 'foundation'; theory 'timoshenko' or 'euler_bernoulli'.
        """
    @property
    def element_count(self) -> int:
        ...
    @property
    def foundation_stiffness(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        k per element (N/m²).
        """
    @property
    def node_count(self) -> int:
        ...
    @property
    def sections(self) -> list[SectionProperties]:
        ...
    @property
    def stations(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        Node positions (m).
        """
    @property
    def support(self) -> str:
        ...
    @property
    def theory(self) -> str:
        ...
class BeamResult:
    """
    Results at the stations: deflection, chord_deflection (m, + up), rotation (rad), shear_force (N), bending_moment (N·m, sagging +), their element-force checks, stress_deck and stress_bottom (Pa, tension +), reactions, relief accelerations, maxima.
    """
    @property
    def bending_moment(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @property
    def bending_moment_from_elements(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @property
    def chord_deflection(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @property
    def deflection(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @property
    def max_chord_deflection(self) -> float:
        ...
    @property
    def max_chord_deflection_x(self) -> float:
        ...
    @property
    def max_hogging_moment(self) -> float:
        ...
    @property
    def max_hogging_x(self) -> float:
        ...
    @property
    def max_sagging_moment(self) -> float:
        ...
    @property
    def max_sagging_x(self) -> float:
        ...
    @property
    def net_force(self) -> float:
        ...
    @property
    def net_moment(self) -> float:
        ...
    @property
    def reactions(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @property
    def relief_acceleration(self) -> float:
        ...
    @property
    def relief_angular_acceleration(self) -> float:
        ...
    @property
    def rotation(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @property
    def shear_force(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @property
    def shear_force_from_elements(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @property
    def stress_bottom(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @property
    def stress_deck(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
class BeamSolver:
    """
    The factorised beam (CHOLMOD, factorised once; re-solved per load set; refactorize() when properties change).
    """
    def __init__(self, model: BeamModel) -> None:
        ...
    def refactorize(self, model: BeamModel) -> str:
        """
        Replace the model and refactorise; returns the status name.
        """
    def solve(self, *, distributed: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"] | None = None, point_positions: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"] | None = None, point_forces: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"] | None = None, mass_per_length: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"] | None = None, inertia_relief: str = 'none') -> BeamResult:
        """
        Solve for a load set: distributed q per element (N/m, + up), point loads at point_positions (m) of point_forces (N, + up), mass_per_length per element (kg/m, for inertia_relief='rigid_body'). Returns a BeamResult.
        """
    @property
    def analysis_count(self) -> int:
        ...
    @property
    def factorization_count(self) -> int:
        ...
    @property
    def message(self) -> str:
        ...
    @property
    def model(self) -> BeamModel:
        ...
    @property
    def status(self) -> str:
        ...
class RigidBodyProperties:
    """
    Mass properties of a rigid body: mass (kg), centre of gravity p_BoBcm_B from the body origin in body axes (m), inertia I_Bcm_B about the CoG in body axes (kg·m², 3×3 symmetric positive definite). Validated on construction (InputError).
    """
    @staticmethod
    def from_radii_of_gyration(mass: typing.SupportsFloat | typing.SupportsIndex, cog: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], radii_of_gyration: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> RigidBodyProperties:
        """
        Properties from the mass (kg), the CoG (body axes, m) and the radii of gyration (k_xx, k_yy, k_zz) about CoG-parallel body axes (m).
        """
    def __init__(self, *, mass: typing.SupportsFloat | typing.SupportsIndex, p_BoBcm_B: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], I_Bcm_B: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 3]"]) -> None:
        """
        mass (kg); p_BoBcm_B: CoG (body x, y, z, m); I_Bcm_B: 3×3 inertia about the CoG, body axes (kg·m²).
        """
    def __repr__(self) -> str:
        ...
    @property
    def I_Bcm_B(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
        """
        Inertia about the CoG, body axes (kg·m², 3×3).
        """
    @property
    def mass(self) -> float:
        """
        Mass (kg).
        """
    @property
    def p_BoBcm_B(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        Centre of gravity from the body origin, body axes (m).
        """
class HydrodynamicTable:
    """
    Added mass A(T) and linear damping B(T) (6×6, about the body origin in body axes; DOFs surge, sway, heave, roll, pitch, yaw; SI units) vs mean draught T (m): linear between tabulated draughts, clamped outside. Validated on construction: increasing draughts, symmetric A with positive diagonal, B with diagonal >= 0.
    """
    def __init__(self, drafts: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], added_mass: numpy.ndarray[typing.Any, numpy.dtype[typing.Any]], linear_damping: numpy.ndarray[typing.Any, numpy.dtype[typing.Any]], source: str = 'hydrodynamic table') -> None:
        """
        drafts (m, increasing); added_mass and linear_damping arrays of shape (n, 6, 6); source names the table in error messages.
        """
    def __repr__(self) -> str:
        ...
    def added_mass(self, draft: typing.SupportsFloat | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 6]"]:
        """
        A(T) (6×6) at mean draught `draft` (m).
        """
    def evaluate(self, draft: typing.SupportsFloat | typing.SupportsIndex) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 6]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 6]"]]:
        """
        (A, B) at mean draught `draft` (m).
        """
    def linear_damping(self, draft: typing.SupportsFloat | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 6]"]:
        """
        B(T) (6×6) at mean draught `draft` (m).
        """
    @property
    def added_mass_table(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Tabulated added mass, shape (n, 6, 6).
        """
    @property
    def drafts(self) -> list[float]:
        """
        Tabulated draughts (m).
        """
    @property
    def linear_damping_table(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Tabulated linear damping, shape (n, 6, 6).
        """
    @property
    def source(self) -> str:
        """
        Where the table came from.
        """
class SlideOffCheck:
    """
    When the vessel counts as slid off the docking blocks, checked by the engine at every output (simulation/coupled_model.hpp): the keel at the vessel's LCG more than `limit` sideways off the dock's centreline while the blocks carry at least `resting_fraction` of its weight and it slips faster than `sliding_speed`.
    """
    def __init__(self, lcg: typing.SupportsFloat | typing.SupportsIndex, limit: typing.SupportsFloat | typing.SupportsIndex, resting_fraction: typing.SupportsFloat | typing.SupportsIndex = 0.5, sliding_speed: typing.SupportsFloat | typing.SupportsIndex = 0.01) -> None:
        """
        Vessel LCG (m, vessel frame), sideways limit (m), least share of the weight on the blocks, slip speed (m/s).
        """
    @property
    def lcg(self) -> float:
        """
        m
        """
    @property
    def limit(self) -> float:
        """
        m
        """
    @property
    def resting_fraction(self) -> float:
        ...
    @property
    def sliding_speed(self) -> float:
        """
        m/s
        """
class BodyMotion:
    """
    Whether the dock moves or is held at its pose.
    
    Members:
    
      free
    
      fixed
    """
    __members__: typing.ClassVar[dict[str, BodyMotion]]
    fixed: typing.ClassVar[BodyMotion]
    free: typing.ClassVar[BodyMotion]
    @typing.overload
    def __eq__(self, other: BodyMotion) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: BodyMotion) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class GirderCoupling:
    """
    How the dock girder takes part in the simulation (docs/physics.md §9).
    
    Members:
    
      none
    
      one_way
    
      two_way
    """
    __members__: typing.ClassVar[dict[str, GirderCoupling]]
    none: typing.ClassVar[GirderCoupling]
    one_way: typing.ClassVar[GirderCoupling]
    two_way: typing.ClassVar[GirderCoupling]
    @typing.overload
    def __eq__(self, other: GirderCoupling) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: GirderCoupling) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class GirderModel:
    """
    The dock girder of a CoupledModel: coupling mode, section(s), beam theory, the distributed lightship per slab (kg/m) and the lightship point masses (x m, kg); its beam's nodes are the dock's slab stations (girder_coupling.hpp).
    """
    def __init__(self, coupling: GirderCoupling, sections: collections.abc.Sequence[SectionProperties], theory: str = 'timoshenko', *, lightship_mass_per_length: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], point_mass_x: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"] = ..., point_mass: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"] = ..., tolerance: typing.SupportsFloat | typing.SupportsIndex = 1e-07, max_iterations: typing.SupportsInt | typing.SupportsIndex = 60) -> None:
        ...
    @property
    def coupling(self) -> GirderCoupling:
        ...
    @property
    def lightship_mass_per_length(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @property
    def max_iterations(self) -> int:
        ...
    @property
    def point_mass(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @property
    def point_mass_x(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @property
    def sections(self) -> list[SectionProperties]:
        ...
    @property
    def tolerance(self) -> float:
        ...
class BoundaryKind:
    """
    What a boundary node of the network is bound to.
    
    Members:
    
      tank
    
      sea
    
      outlet
    """
    __members__: typing.ClassVar[dict[str, BoundaryKind]]
    outlet: typing.ClassVar[BoundaryKind]
    sea: typing.ClassVar[BoundaryKind]
    tank: typing.ClassVar[BoundaryKind]
    @typing.overload
    def __eq__(self, other: BoundaryKind) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: BoundaryKind) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class BoundaryBinding:
    """
    Binding of a network boundary node: a tank (index), or a sea chest / hole / outlet at a body-frame position (m).
    """
    kind: BoundaryKind
    def __init__(self, kind: BoundaryKind, tank: typing.SupportsInt | typing.SupportsIndex = -1, position: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"] = ...) -> None:
        ...
    @property
    def position(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        ...
    @position.setter
    def position(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def tank(self) -> int:
        ...
    @tank.setter
    def tank(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
class FloatingBodyModel:
    """
    One floating body of the coupled simulation: mass properties (without ballast water), hull slabs, added-mass/damping table, damping ratios (fraction of critical per DOF).
    """
    hydrodynamics: HydrodynamicTable
    mass: RigidBodyProperties
    sections: HullSections
    def __init__(self) -> None:
        ...
    @property
    def damping_ratio(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 1]"]:
        ...
    @damping_ratio.setter
    def damping_ratio(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[6, 1]"]) -> None:
        ...
class VesselModel:
    """
    The docked vessel: a floating body and its hull-bottom height map.
    """
    body: FloatingBodyModel
    bottom: HeightMap | None
    def __init__(self) -> None:
        ...
    @property
    def girder(self) -> GirderModel | None:
        """
        The vessel's hull girder (a GirderModel on its slab stations; its coupling is the dock girder's), or None for a rigid vessel.
        """
    @girder.setter
    def girder(self, arg0: GirderModel | None) -> None:
        ...
class RailCrane:
    """
    A crane on a rail along the dock's body x axis (simulation/coupled_model.hpp): its mass is not in the dock's lightship; its position and speed along the rail are DAE states.
    """
    def __init__(self, name: str, *, mass: typing.SupportsFloat | typing.SupportsIndex, position: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], x_min: typing.SupportsFloat | typing.SupportsIndex, x_max: typing.SupportsFloat | typing.SupportsIndex, rolling_resistance: typing.SupportsFloat | typing.SupportsIndex = 0.003, travel_speed: typing.SupportsFloat | typing.SupportsIndex = 0.5, acceleration: typing.SupportsFloat | typing.SupportsIndex = 0.1, buffer_period: typing.SupportsFloat | typing.SupportsIndex = 2.0, buffer_damping_ratio: typing.SupportsFloat | typing.SupportsIndex = 0.5) -> None:
        """
        Name; mass (kg); body position of its centre of gravity at the start (m); rail ends x_min, x_max (m, its centre of gravity at the buffers); rolling resistance coefficient; travel speed (m/s) and acceleration (m/s²) of the drive and brakes; end buffers' natural period (s) and damping ratio.
        """
    @property
    def acceleration(self) -> float:
        """
        m/s²
        """
    @property
    def buffer_damping_ratio(self) -> float:
        ...
    @property
    def buffer_period(self) -> float:
        """
        s
        """
    @property
    def mass(self) -> float:
        """
        kg
        """
    @property
    def name(self) -> str:
        ...
    @property
    def position(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        start position, body (m)
        """
    @property
    def rolling_resistance(self) -> float:
        ...
    @property
    def travel_speed(self) -> float:
        """
        m/s
        """
    @property
    def x_max(self) -> float:
        """
        m
        """
    @property
    def x_min(self) -> float:
        """
        m
        """
class CoupledModel:
    """
    The dock of a coupled simulation (simulation/coupled_model.hpp): lightship, hull sections, decks, tanks, network with its boundary bindings and valve rates, mooring lines, hydrodynamic table and damping ratios. Fill the fields, then give it to Simulation.
    """
    decks: DockDecks
    dock: FloatingBodyModel
    environment: Environment
    motion: BodyMotion
    network: PipeNetwork
    tanks: TankSet
    vessel: VesselModel | None
    def __init__(self) -> None:
        ...
    def validate(self) -> None:
        """
        InputError unless consistent.
        """
    @property
    def blocks(self) -> None:
        """
        Set the docking blocks (write-only DockingBlocks).
        """
    @blocks.setter
    def blocks(self, arg1: DockingBlocks) -> None:
        ...
    @property
    def boundaries(self) -> list[BoundaryBinding]:
        ...
    @boundaries.setter
    def boundaries(self, arg0: collections.abc.Sequence[BoundaryBinding]) -> None:
        ...
    @property
    def cranes(self) -> list[RailCrane]:
        """
        Rail cranes (RailCrane); their masses are not in dock.mass.
        """
    @cranes.setter
    def cranes(self, arg0: collections.abc.Sequence[RailCrane]) -> None:
        ...
    @property
    def girder(self) -> GirderModel | None:
        """
        The dock girder (GirderModel) or None (no bending analysis).
        """
    @girder.setter
    def girder(self, arg0: GirderModel | None) -> None:
        ...
    @property
    def mooring(self) -> None:
        """
        Set the dock's MooringLineSet (write-only).
        """
    @mooring.setter
    def mooring(self, arg1: MooringLineSet) -> None:
        ...
    @property
    def sea_chest_band(self) -> float:
        ...
    @sea_chest_band.setter
    def sea_chest_band(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def slide_off(self) -> SlideOffCheck | None:
        """
        The slide-off check (SlideOffCheck) or None (not checked).
        """
    @slide_off.setter
    def slide_off(self, arg0: SlideOffCheck | None) -> None:
        ...
    @property
    def tank_cutoff_fraction(self) -> float:
        ...
    @tank_cutoff_fraction.setter
    def tank_cutoff_fraction(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def valve_rate(self) -> list[float]:
        """
        Actuator speed per valve (deg/s).
        """
    @valve_rate.setter
    def valve_rate(self, arg1: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex]) -> None:
        ...
    @property
    def valve_seal_angle(self) -> float:
        """
        Seal angle of the valves (deg): no flow below it.
        """
    @valve_seal_angle.setter
    def valve_seal_angle(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def vessel_links(self) -> None:
        """
        Set the ropes and fenders between dock and vessel (write-only DockVesselLinks).
        """
    @vessel_links.setter
    def vessel_links(self, arg1: DockVesselLinks) -> None:
        ...
class SavedState:
    """
    A complete state of a Simulation: everything that influences the future of the run — time, DAE state and derivative, one part per component of the engine (the tanks' gates, the network's commands and warm starts, the girder's deflection, the catenaries' starts, the cranes' commands, the stop conditions) and the simulation's clocks, flags and controller state: restore() continues from it. Picklable (format version 5; an older pickle is refused with an InputError), so a digital twin can keep it on disk.
    """
    def __getstate__(self) -> tuple[int, float, typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], list, int, bool, float, float, bool, int, str, list[float], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], float, bool]:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    @property
    def commands_changed(self) -> bool:
        """
        a command change not yet applied (IDA restarts at the next run_until)
        """
    @property
    def controller_kind(self) -> str:
        """
        the built-in controller's kind ('' without one)
        """
    @property
    def controller_state(self) -> list[float]:
        """
        the built-in controller's state (Controller.state)
        """
    @property
    def next_sample(self) -> float:
        """
        the controller's next sample (s)
        """
    @property
    def parts(self) -> dict:
        """
        component name -> its saved values (the layout each component documents)
        """
    @property
    def samples(self) -> int:
        """
        the built-in controller's samples so far
        """
    @property
    def time(self) -> float:
        """
        s
        """
    @property
    def version(self) -> int:
        """
        the format's version (5)
        """
    @property
    def y(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        DAE state
        """
    @property
    def yp(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        its derivative
        """
class OutputValues:
    """
    The engine's outputs at one time, by name, in the API's units (angles in degrees): a read-only mapping name -> float (one value per time) or array (along the output's dimension), with `units` (name -> unit) and `time` (s).
    """
    def __contains__(self, arg0: str) -> bool:
        ...
    def __getitem__(self, arg0: str) -> typing.Any:
        ...
    def __iter__(self) -> collections.abc.Iterator:
        ...
    def __len__(self) -> int:
        ...
    def __repr__(self) -> str:
        ...
    def get(self, name: str, default: typing.Any = None) -> typing.Any:
        ...
    def items(self) -> typing.Any:
        ...
    def keys(self) -> typing.Any:
        ...
    def values(self) -> typing.Any:
        ...
    @property
    def time(self) -> float:
        """
        s
        """
    @property
    def units(self) -> dict:
        """
        name -> unit
        """
class Simulation:
    """
    A running coupled simulation (the step API): start, set commands, run_until/advance, read current_outputs(), save()/restore(), record() for the recorded outputs. Angles in degrees.
    """
    def __init__(self, model: CoupledModel, *, relative_tolerance: typing.SupportsFloat | typing.SupportsIndex = 1e-06, absolute_tolerance_scale: typing.SupportsFloat | typing.SupportsIndex = 1.0, max_step: typing.SupportsFloat | typing.SupportsIndex = 0.0, linear_solver: str = 'klu', output_interval: typing.SupportsFloat | typing.SupportsIndex = 10.0, max_num_steps: typing.SupportsInt | typing.SupportsIndex = 200000, capsize_heel: typing.SupportsFloat | typing.SupportsIndex = 15.0, capsize_trim: typing.SupportsFloat | typing.SupportsIndex = 5.0, analytic_jacobian: bool = True, max_order: typing.SupportsInt | typing.SupportsIndex = 5) -> None:
        ...
    def advance(self, dt: typing.SupportsFloat | typing.SupportsIndex) -> dict:
        """
        run_until(time + dt).
        """
    def apply_controller_commands(self, commands: ControllerCommands) -> None:
        """
        Apply ControllerCommands now (rad; NaN: unchanged).
        """
    def controller_sensors(self) -> ControllerSensors:
        """
        The controller sensors now (SI, rad).
        """
    def current_outputs(self) -> OutputValues:
        """
        The outputs (sensors) now, by name, in the API's units (angles in deg): an OutputValues mapping (values[name], units[name], time).
        """
    def evaluate_jacobian(self, t: typing.SupportsFloat | typing.SupportsIndex, y: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], yp: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], cj: typing.SupportsFloat | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        The iteration matrix ∂F/∂y + cj ∂F/∂y' the engine gives IDA (dense, for checks).
        """
    def evaluate_residual(self, t: typing.SupportsFloat | typing.SupportsIndex, y: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], yp: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        F(t, y, y') of the DAE (checks and tests; the DAE's own units).
        """
    def events(self) -> list:
        """
        Events in order: time, kind, index, direction (+1 rising, −1 falling), name.
        """
    def record(self) -> dict:
        """
        The recorded outputs as arrays, time first.
        """
    def record_now(self) -> None:
        """
        Record the current state unless it was the last recorded (the end of a run).
        """
    def restore(self, saved: SavedState) -> None:
        """
        Continue from a saved state (of a simulation of the same scenario).
        
        A built-in controller of the same kind and parameters must be set first when the state was saved with one (its state is restored). The record keeps the outputs and events up to the saved time and drops later ones (restoring an own earlier state rewinds it); the continuation appends. A state of an older version is refused.
        """
    def run_until(self, t_end: typing.SupportsFloat | typing.SupportsIndex, record_end: bool = True) -> dict:
        """
        Integrate to t_end (s), recording every output time on the way (and t_end when record_end); dict(status, time, message, stop_index).
        """
    def save(self, restart: bool = False) -> SavedState:
        """
        Everything that influences the future of the run (SavedState).
        
        Restoring it (here or in a new simulation of the same scenario) restarts IDA at the saved time. The continuing run restarts there too when commands change then (set before or after save, or by the built-in controller's sample due then): the two continuations are then bit-identical. Saved anywhere else they agree within the integrator's tolerance, unless restart=True: this run then restarts IDA now, as the restored one will, and the two are bit-identical (at the cost of one restart).
        """
    def set_controller(self, controller: typing.Any) -> None:
        """
        Run a built-in controller inside run_until at its sample times (None: remove).
        """
    def set_crane_brake(self, crane: typing.Any, released: bool) -> None:
        """
        Release (True: the crane rolls free under gravity) or apply (False: it stops and holds) the brakes of a rail crane (name or index).
        """
    def set_crane_target(self, crane: typing.Any, target: typing.SupportsFloat | typing.SupportsIndex) -> None:
        """
        Drive a rail crane (name or index) to body x `target` (m, clamped to its rail); it holds there on its brakes. InputError while the power is lost.
        """
    def set_orifice_area(self, orifice: typing.Any, area: typing.SupportsFloat | typing.SupportsIndex) -> None:
        """
        Current area of a hole (m²).
        """
    def set_power_loss(self, lost: bool = True) -> None:
        """
        Every pump stops; driven rail cranes stop on their (fail-safe) brakes.
        """
    def set_pump_failed(self, pump: typing.Any, failed: bool = True) -> None:
        ...
    def set_pump_speed(self, pump: typing.Any, speed: typing.SupportsFloat | typing.SupportsIndex) -> None:
        """
        Relative speed (0 stopped, 1 rated).
        """
    def set_stop_conditions(self, conditions: collections.abc.Sequence[tuple[str, typing.SupportsFloat | typing.SupportsIndex]]) -> None:
        """
        [(quantity, value)]: draft_mid/draft_aft/draft_fwd (m), heel/trim (deg).
        """
    def set_valve_command(self, valve: typing.Any, opening: typing.SupportsFloat | typing.SupportsIndex) -> None:
        """
        Valve (name or index) command, deg (0…90).
        """
    def set_valve_stuck(self, valve: typing.Any, stuck: bool, opening: typing.SupportsFloat | typing.SupportsIndex) -> None:
        """
        Stuck at opening (deg).
        """
    def start(self, position: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], *, heel: typing.SupportsFloat | typing.SupportsIndex = 0.0, trim: typing.SupportsFloat | typing.SupportsIndex = 0.0, yaw: typing.SupportsFloat | typing.SupportsIndex = 0.0, volumes: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], valve_openings: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], t0: typing.SupportsFloat | typing.SupportsIndex = 0.0, vessel_position: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"] | None = None, vessel_heel: typing.SupportsFloat | typing.SupportsIndex = 0.0, vessel_trim: typing.SupportsFloat | typing.SupportsIndex = 0.0, vessel_yaw: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        """
        Start at rest: body-origin position in the earth frame (m), heel/trim/yaw (deg), tank volumes (m³), valve openings (deg; also their commands); with a vessel, its origin's earth position (m) and heel/trim/yaw (deg).
        """
    def state(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        The DAE state vector now.
        """
    def state_derivative(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        The DAE state derivative y' now.
        """
    def statistics(self) -> dict:
        """
        IDA counters of the run.
        """
    @property
    def block_names(self) -> list[str]:
        ...
    @property
    def controller(self) -> Controller:
        """
        The built-in controller run inside run_until, or None.
        """
    @property
    def controller_samples(self) -> int:
        """
        Samples the built-in controller has taken since start().
        """
    @property
    def crane_modes(self) -> list[str]:
        """
        Per rail crane: 'braked', 'driven' or 'free'.
        """
    @property
    def crane_names(self) -> list[str]:
        ...
    @property
    def fender_names(self) -> list[str]:
        ...
    @property
    def girder_factorizations(self) -> int:
        """
        Numeric factorisations of the girder stiffness so far (CHOLMOD).
        """
    @property
    def girder_stations(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        The girder's stations x (m), empty without a girder.
        """
    @property
    def has_vessel(self) -> bool:
        ...
    @property
    def layout(self) -> dict:
        """
        Offsets of the blocks of the DAE state (CoupledLayout).
        """
    @property
    def line_names(self) -> list[str]:
        ...
    @property
    def link_names(self) -> list[str]:
        ...
    @property
    def message(self) -> str:
        ...
    @property
    def orifice_names(self) -> list[str]:
        ...
    @property
    def output_catalog(self) -> list:
        """
        Every output the engine declares: name, dimension ('' for one value per time), size, units, long_name, convention.
        """
    @property
    def pump_names(self) -> list[str]:
        ...
    @property
    def rope_names(self) -> list[str]:
        ...
    @property
    def status(self) -> str:
        """
        Terminal status, or 'running'.
        """
    @property
    def tank_names(self) -> list[str]:
        ...
    @property
    def time(self) -> float:
        """
        Current time (s).
        """
    @property
    def valve_names(self) -> list[str]:
        ...
    @property
    def vessel_girder_stations(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        The vessel's hull-girder stations x (m, vessel body x), empty for a rigid vessel.
        """
class ControllerSensors:
    """
    What a controller sees at a sample time (SI, angles in rad; per tank, valve, pump and block in the model's order).
    """
    def __init__(self) -> None:
        ...
    @property
    def block_force(self) -> list[float]:
        """
        normal force per block, N
        """
    @block_force.setter
    def block_force(self, arg0: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex]) -> None:
        ...
    @property
    def block_load_fraction(self) -> float:
        """
        the blocks' support / the vessel's weight
        """
    @block_load_fraction.setter
    def block_load_fraction(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def deflection(self) -> list[float]:
        """
        girder deflection at the stations, m, + up (empty without the girder)
        """
    @deflection.setter
    def deflection(self, arg0: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex]) -> None:
        ...
    @property
    def draft_aft(self) -> float:
        """
        m
        """
    @draft_aft.setter
    def draft_aft(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def draft_fwd(self) -> float:
        """
        m
        """
    @draft_fwd.setter
    def draft_fwd(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def draft_mid(self) -> float:
        """
        m
        """
    @draft_mid.setter
    def draft_mid(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def heel(self) -> float:
        """
        rad, + starboard down
        """
    @heel.setter
    def heel(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def pump_flow(self) -> list[float]:
        """
        m³/s
        """
    @pump_flow.setter
    def pump_flow(self, arg0: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex]) -> None:
        ...
    @property
    def pump_running(self) -> list[bool]:
        """
        effective speed > 0
        """
    @pump_running.setter
    def pump_running(self, arg0: collections.abc.Sequence[bool]) -> None:
        ...
    @property
    def pump_speed(self) -> list[float]:
        """
        effective relative speed
        """
    @pump_speed.setter
    def pump_speed(self, arg0: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex]) -> None:
        ...
    @property
    def tank_capacity(self) -> list[float]:
        """
        m³
        """
    @tank_capacity.setter
    def tank_capacity(self, arg0: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex]) -> None:
        ...
    @property
    def tank_flow(self) -> list[float]:
        """
        m³/s, + into the tank
        """
    @tank_flow.setter
    def tank_flow(self, arg0: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex]) -> None:
        ...
    @property
    def tank_level(self) -> list[float]:
        """
        m, body frame
        """
    @tank_level.setter
    def tank_level(self, arg0: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex]) -> None:
        ...
    @property
    def tank_volume(self) -> list[float]:
        """
        m³
        """
    @tank_volume.setter
    def tank_volume(self, arg0: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex]) -> None:
        ...
    @property
    def tank_x(self) -> list[float]:
        """
        Tank plan positions x (m).
        """
    @tank_x.setter
    def tank_x(self, arg0: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex]) -> None:
        ...
    @property
    def tank_y(self) -> list[float]:
        """
        Tank plan positions y (m).
        """
    @tank_y.setter
    def tank_y(self, arg0: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex]) -> None:
        ...
    @property
    def time(self) -> float:
        """
        s
        """
    @time.setter
    def time(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def trim(self) -> float:
        """
        rad, + bow down
        """
    @trim.setter
    def trim(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def valve_command(self) -> list[float]:
        """
        current command, rad
        """
    @valve_command.setter
    def valve_command(self, arg0: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex]) -> None:
        ...
    @property
    def valve_opening(self) -> list[float]:
        """
        effective, rad
        """
    @valve_opening.setter
    def valve_opening(self, arg0: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex]) -> None:
        ...
    @property
    def x_f(self) -> float:
        """
        Immersion-error reference point, x (m).
        """
    @x_f.setter
    def x_f(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def y_f(self) -> float:
        """
        Immersion-error reference point, y (m).
        """
    @y_f.setter
    def y_f(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class ControllerCommands:
    """
    Commands of a controller; NaN means leave unchanged, an empty list commands none.
    """
    def __init__(self, *, valve_opening: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex] = [], pump_speed: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex] = []) -> None:
        ...
    @property
    def pump_speed(self) -> list[float]:
        """
        relative speed, one per pump (0 = off)
        """
    @pump_speed.setter
    def pump_speed(self, arg0: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex]) -> None:
        ...
    @property
    def valve_opening(self) -> list[float]:
        """
        rad, one per valve
        """
    @valve_opening.setter
    def valve_opening(self, arg0: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex]) -> None:
        ...
class Controller:
    """
    The controller interface. Subclass it in Python and override compute(sensors) -> ControllerCommands (angles in rad); sample() applies the actuator limits.
    """
    def __init__(self, *, sample_time: typing.SupportsFloat | typing.SupportsIndex, valve_rate: typing.SupportsFloat | typing.SupportsIndex = 0.0, valve_dead_band: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        ...
    def check_sizes(self, tanks: typing.SupportsInt | typing.SupportsIndex, valves: typing.SupportsInt | typing.SupportsIndex, pumps: typing.SupportsInt | typing.SupportsIndex) -> None:
        """
        Raise unless the controller fits a model with these counts.
        """
    def compute(self, sensors: ControllerSensors) -> ControllerCommands:
        """
        The law: commands for sensors.
        """
    def reset(self) -> None:
        """
        Forget the internal state.
        """
    def sample(self, sensors: ControllerSensors) -> ControllerCommands:
        """
        compute(sensors), then the actuator limits: what the sample loop calls.
        """
    def set_state(self, state: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex]) -> None:
        """
        Restore a state from state() (of a controller of the same kind and parameters).
        """
    def state(self) -> list[float]:
        """
        The internal state as numbers (the last sample, then the law's own: integrals, the schedule's position, the trajectory's start, ...); Simulation.save keeps it. A Python subclass's own attributes are not part of it.
        """
    @property
    def kind(self) -> str:
        """
        The law: 'modified_p', 'pi', 'trajectory', 'schedule'; 'controller' for one scripted in Python.
        """
    @property
    def sample_time(self) -> float:
        """
        s
        """
    @sample_time.setter
    def sample_time(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def valve_dead_band(self) -> float:
        """
        Smallest valve command change made, rad.
        """
    @property
    def valve_rate(self) -> float:
        """
        Rate limit of the valve commands, rad/s (0: none).
        """
class ModifiedPController(Controller):
    """
    The modified P-controller of docs/physics.md §7 (angles in rad).
    """
    def __init__(self, *, gain: typing.SupportsFloat | typing.SupportsIndex, min_opening: typing.SupportsFloat | typing.SupportsIndex, max_opening: typing.SupportsFloat | typing.SupportsIndex, dead_band: typing.SupportsFloat | typing.SupportsIndex, mode: str, tank_valve: collections.abc.Sequence[typing.SupportsInt | typing.SupportsIndex], valve_count: typing.SupportsInt | typing.SupportsIndex, pump_count: typing.SupportsInt | typing.SupportsIndex = 0, idle_flow: typing.SupportsFloat | typing.SupportsIndex = 0.01, sample_time: typing.SupportsFloat | typing.SupportsIndex = 10.0, valve_rate: typing.SupportsFloat | typing.SupportsIndex = 0.0, valve_dead_band: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        ...
    @property
    def mode(self) -> str:
        ...
class PIController(Controller):
    """
    The PI variant of the modified P-controller (angles in rad).
    """
    def __init__(self, *, gain: typing.SupportsFloat | typing.SupportsIndex, integral_time: typing.SupportsFloat | typing.SupportsIndex, min_opening: typing.SupportsFloat | typing.SupportsIndex, max_opening: typing.SupportsFloat | typing.SupportsIndex, dead_band: typing.SupportsFloat | typing.SupportsIndex, mode: str, tank_valve: collections.abc.Sequence[typing.SupportsInt | typing.SupportsIndex], valve_count: typing.SupportsInt | typing.SupportsIndex, pump_count: typing.SupportsInt | typing.SupportsIndex = 0, idle_flow: typing.SupportsFloat | typing.SupportsIndex = 0.01, sample_time: typing.SupportsFloat | typing.SupportsIndex = 10.0, valve_rate: typing.SupportsFloat | typing.SupportsIndex = 0.0, valve_dead_band: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        ...
    @property
    def integral_time(self) -> float:
        """
        s
        """
    @property
    def integrals(self) -> list[float]:
        """
        The integrals I_i (m·s), one per tank.
        """
    @property
    def mode(self) -> str:
        ...
class TrajectoryController(Controller):
    """
    The target-draught trajectory controller (angles in rad, draughts in m).
    """
    def __init__(self, *, gain: typing.SupportsFloat | typing.SupportsIndex, min_opening: typing.SupportsFloat | typing.SupportsIndex, max_opening: typing.SupportsFloat | typing.SupportsIndex, dead_band: typing.SupportsFloat | typing.SupportsIndex, tank_valve: collections.abc.Sequence[typing.SupportsInt | typing.SupportsIndex], valve_count: typing.SupportsInt | typing.SupportsIndex, pump_count: typing.SupportsInt | typing.SupportsIndex = 0, times: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex] = [], drafts: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex] = [], rate: typing.SupportsFloat | typing.SupportsIndex = 0.0, draft_gain: typing.SupportsFloat | typing.SupportsIndex, integral_time: typing.SupportsFloat | typing.SupportsIndex, sample_time: typing.SupportsFloat | typing.SupportsIndex = 10.0, valve_rate: typing.SupportsFloat | typing.SupportsIndex = 0.0, valve_dead_band: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        ...
    def reference_draft(self, time: typing.SupportsFloat | typing.SupportsIndex) -> float:
        """
        T_ref at a time (m; NaN before the first sample).
        """
    def reference_slope(self, time: typing.SupportsFloat | typing.SupportsIndex) -> float:
        """
        dT_ref/dt (m/s).
        """
    @property
    def ceiling(self) -> float:
        """
        The last collective ceiling c (rad).
        """
    @property
    def integral(self) -> float:
        """
        I (m·s)
        """
    @property
    def start_time(self) -> float:
        """
        t0, s
        """
class ScheduleStep:
    """
    One step of a schedule (SI, angles in rad).
    """
    def __init__(self, *, name: str = '', trigger: str = 'after', value: typing.SupportsFloat | typing.SupportsIndex = 0.0, quantity: str = 'draft_mid', tank: typing.SupportsInt | typing.SupportsIndex = -1, valves: collections.abc.Sequence[typing.SupportsInt | typing.SupportsIndex] = [], valve_openings: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex] = [], pumps: collections.abc.Sequence[typing.SupportsInt | typing.SupportsIndex] = [], pump_speeds: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex] = []) -> None:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def pump_speeds(self) -> list[float]:
        ...
    @property
    def pumps(self) -> list[int]:
        ...
    @property
    def valve_openings(self) -> list[float]:
        """
        rad
        """
    @property
    def valves(self) -> list[int]:
        ...
class ScheduleController(Controller):
    """
    A written procedure: steps fired in order by their triggers.
    """
    def __init__(self, steps: collections.abc.Sequence[ScheduleStep], *, valve_count: typing.SupportsInt | typing.SupportsIndex, pump_count: typing.SupportsInt | typing.SupportsIndex, sample_time: typing.SupportsFloat | typing.SupportsIndex = 10.0, valve_rate: typing.SupportsFloat | typing.SupportsIndex = 0.0, valve_dead_band: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        ...
    @property
    def fired_times(self) -> list[float]:
        """
        When each step fired (s; NaN: not yet).
        """
    @property
    def steps(self) -> list[ScheduleStep]:
        ...
    @property
    def steps_done(self) -> int:
        """
        How many steps have fired.
        """
def _curves_of_form(hull: typing.Any, drafts: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], *, rho: typing.SupportsFloat | typing.SupportsIndex = 1025.0, g: typing.SupportsFloat | typing.SupportsIndex = 9.80665) -> dict:
    """
    Upright hydrostatics at each draught (m) as a dict of arrays (SI units; tpc in kg/cm, mctc in kg·m/cm).
    """
def _gz_curve(hull: typing.Any, mass: typing.SupportsFloat | typing.SupportsIndex, cog: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], heels: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], *, free_trim: bool = True, rho: typing.SupportsFloat | typing.SupportsIndex = 1025.0, g: typing.SupportsFloat | typing.SupportsIndex = 9.80665, tanks: TankSet = None, volumes: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"] | None = None) -> dict:
    """
    Righting levers at the given heels (deg): a dict of arrays 'heel' (deg), 'gz' (m), 'kn' (m), 'draft' (m), 'trim' (deg), 'converged'.
    """
def boundary_inflows(network: PipeNetwork, state: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
    """
    Net inflow into each boundary node, m³/s (+ into the tank / sea).
    """
def box_added_mass_estimate(*, length: typing.SupportsFloat | typing.SupportsIndex, breadth: typing.SupportsFloat | typing.SupportsIndex, draft: typing.SupportsFloat | typing.SupportsIndex, rho: typing.SupportsFloat | typing.SupportsIndex = 1025.0) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 6]"]:
    """
    ESTIMATE of the 6×6 added mass of a box of length (m) and breadth (m) at `draft` (m), about the body origin (aft, centreline, keel), body axes: strip theory with DNV-RP-C205 Table A-1 rectangle coefficients (heave/roll high-frequency, surge/sway rigid-lid limits). See box_estimate.hpp for every assumption.
    """
def box_hydrodynamic_table(*, length: typing.SupportsFloat | typing.SupportsIndex, breadth: typing.SupportsFloat | typing.SupportsIndex, drafts: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], rho: typing.SupportsFloat | typing.SupportsIndex = 1025.0, g: typing.SupportsFloat | typing.SupportsIndex = 9.80665) -> HydrodynamicTable:
    """
    HydrodynamicTable of box_added_mass_estimate and box_radiation_damping_estimate at box_natural_frequencies, at each draught (m).
    """
def box_natural_frequencies(*, length: typing.SupportsFloat | typing.SupportsIndex, breadth: typing.SupportsFloat | typing.SupportsIndex, draft: typing.SupportsFloat | typing.SupportsIndex, rho: typing.SupportsFloat | typing.SupportsIndex = 1025.0, g: typing.SupportsFloat | typing.SupportsIndex = 9.80665) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
    """
    Heave, roll and pitch natural frequencies (rad/s) of the box floating freely at `draft` (m): mass ρLBT, CoG at the waterline centre, radii of gyration 0.35 B and 0.25 L, the estimate's added mass; 0 for a mode without restoring. See box_estimate.hpp.
    """
def box_radiation_damping_estimate(*, length: typing.SupportsFloat | typing.SupportsIndex, breadth: typing.SupportsFloat | typing.SupportsIndex, draft: typing.SupportsFloat | typing.SupportsIndex, omegas: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], rho: typing.SupportsFloat | typing.SupportsIndex = 1025.0, g: typing.SupportsFloat | typing.SupportsIndex = 9.80665) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 6]"]:
    """
    ESTIMATE of the 6×6 radiation damping of a box at `draft` (m) about the body origin, body axes, heave, roll and pitch at `omegas` (rad/s): 2-D Haskind relation with the Froude-Krylov exciting force of the rectangle, strip theory. See box_estimate.hpp.
    """
def build_pipe_network(spec: NetworkSpec) -> PipeNetwork:
    """
    Validate a NetworkSpec and build the model (InputError → ValueError on bad input).
    """
def catenary(span_x: typing.SupportsFloat | typing.SupportsIndex, span_z: typing.SupportsFloat | typing.SupportsIndex, length: typing.SupportsFloat | typing.SupportsIndex, ea: typing.SupportsFloat | typing.SupportsIndex, weight: typing.SupportsFloat | typing.SupportsIndex, *, seabed_friction: typing.SupportsFloat | typing.SupportsIndex = 0.0, previous: CatenarySolution = None, tolerance: typing.SupportsFloat | typing.SupportsIndex = 1e-11, max_iterations: typing.SupportsInt | typing.SupportsIndex = 60, max_strain: typing.SupportsFloat | typing.SupportsIndex = 1.0) -> CatenarySolution:
    """
    Elastic catenary of one mooring line anchored on a flat seabed (docs/physics.md §3).
    
    Parameters: span_x, span_z — horizontal distance and height of the fairlead above the anchor
    (m, >= 0); length — unstretched length (m); ea — axial stiffness EA (N; inf = inextensible);
    weight — submerged weight per length (N/m; < 0 buoyant, 0 weightless); seabed_friction — C_B;
    previous — a CatenarySolution to warm-start from; tolerance — residual tolerance relative to the
    length; max_iterations — Newton iterations per initial guess; max_strain — largest chord strain
    d/length − 1 before the status 'too_short'.
    
    Returns a CatenarySolution: fairlead_h, fairlead_v (N, horizontal toward the anchor, vertical
    downward), anchor_h, anchor_v, seabed_length (m), stiffness (2×2, N/m), status, message.
    Numerical outcomes are statuses; bad input raises floatdock.InputError (a ValueError).
    """
def check_dock_criteria(decks: DockDecks, conditions: collections.abc.Sequence[dict], limits: DockRuleLimits = ...) -> list[CriterionResult]:
    """
    Class-rule checks (docs/physics.md §8). `conditions`: dicts with 'condition' ('maximum_submergence', 'blocks_just_immersed' or 'working'), 'gm_t', 'gm_l' (free-surface corrected, m), 'draft' (m) and optionally 'heel', 'trim' (deg). Returns a list of CriterionResult.
    """
def coriolis_centripetal_force(mass_matrix: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[6, 6]"], nu: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[6, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 1]"]:
    """
    C(ν) ν (N, N·m), body axes about the origin.
    """
def coriolis_centripetal_matrix(mass_matrix: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[6, 6]"], nu: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[6, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 6]"]:
    """
    Skew-symmetric Coriolis–centripetal matrix C(ν) of a symmetric 6×6 mass matrix (Fossen 2011 Theorem 3.2); nu = (v_WBo_B, w_WB_B) in m/s and rad/s.
    """
def cross_curves(hull: typing.Any, displacements: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], heels: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], *, lcg: typing.SupportsFloat | typing.SupportsIndex, rho: typing.SupportsFloat | typing.SupportsIndex = 1025.0, g: typing.SupportsFloat | typing.SupportsIndex = 9.80665) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
    """
    Cross curves: KN (m) with free trim, shape (len(displacements), len(heels)); displacements in kg, heels in degrees, the centre of gravity on the keel at body x = lcg (m). NaN where there is no balance.
    """
def damping_from_critical_fraction(*, rigid_body_mass: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[6, 6]"], added_mass: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[6, 6]"], stiffness: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[6, 6]"], damping_ratios: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[6, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 6]"]:
    """
    Diagonal damping B_ii = 2 ζ_i √((M_ii + A_ii) C_ii) (0 where C_ii <= 0); all 6×6 matrices about one point in one set of axes, damping_ratios ζ (6, fractions of critical).
    """
def darcy_friction_factor(reynolds: typing.SupportsFloat | typing.SupportsIndex, relative_roughness: typing.SupportsFloat | typing.SupportsIndex, law: FrictionLaw = ...) -> float:
    """
    Darcy friction factor f(Re, ε/D): laminar 64/Re, C¹ transition, turbulent law.
    """
def default_npsh_required(rated_flow: typing.SupportsFloat | typing.SupportsIndex) -> float:
    """
    NPSH_R (m) of the default rule (n √Q_r / S)^(4/3), n = 1450 rpm, S = 165.
    """
def dock_freeboards(decks: DockDecks, draft: typing.SupportsFloat | typing.SupportsIndex, heel: typing.SupportsFloat | typing.SupportsIndex = 0.0, trim: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> dict:
    """
    Least freeboards (m) of the pontoon deck on the centreline and at the wing walls and of the top deck, at mid-ship draught `draft` (m), heel and trim (deg).
    """
def equilibrium(hull: typing.Any, mass: typing.SupportsFloat | typing.SupportsIndex, cog: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], *, rho: typing.SupportsFloat | typing.SupportsIndex = 1025.0, g: typing.SupportsFloat | typing.SupportsIndex = 9.80665, tanks: TankSet = None, volumes: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"] | None = None) -> EquilibriumResult:
    """
    Free-floating equilibrium of `hull` (a Hull or HullSections) carrying `mass` (kg) with its centre of gravity `cog` (body x, y, z, m), and optionally ballast water: `tanks` (a TankSet) with `volumes` (m³ per tank), re-levelled at every pose. A hull that cannot carry the load returns status 'sinks'.
    """
def gravity_wrench_vector(properties: RigidBodyProperties, *, g: typing.SupportsFloat | typing.SupportsIndex = 9.80665, heel: typing.SupportsFloat | typing.SupportsIndex = 0.0, trim: typing.SupportsFloat | typing.SupportsIndex = 0.0, yaw: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 1]"]:
    """
    The body's weight as a wrench (f_B, t_Bo_B) about the body origin in body axes (N, N·m), at heel/trim/yaw in degrees.
    """
def heel_trim_yaw_from_rotation(rotation: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 3]"]) -> tuple[float, float, float]:
    """
    Inverse of rotation_from_heel_trim_yaw: (heel, trim, yaw) in degrees, trim in [-90, 90].
    """
def hull_bottom_height_map(hull: Hull, x: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], y: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex]) -> HeightMap:
    """
    Samples the lowest hull point above each (x[i], y[j]) by ray shooting (CGAL).
    """
def hunt_crossley_damping_from_restitution(restitution: typing.SupportsFloat | typing.SupportsIndex, impact_velocity: typing.SupportsFloat | typing.SupportsIndex) -> float:
    """
    α (s/m) giving the coefficient of restitution e (0 < e ≤ 1) at an impact speed (m/s): ln[(1 + α v)/(1 − α e v)] = α v (1 + e).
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
def immersion_errors(sensors: ControllerSensors) -> list[float]:
    """
    Local immersion errors e_i of the tanks (m), docs/physics.md §7.
    """
def initial_state(network: PipeNetwork, inputs: NetworkInputs) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
    """
    A cold starting state [Q; h].
    """
def limit_commands(commands: ControllerCommands, sensors: ControllerSensors, *, valve_rate: typing.SupportsFloat | typing.SupportsIndex, valve_dead_band: typing.SupportsFloat | typing.SupportsIndex, dt: typing.SupportsFloat | typing.SupportsIndex) -> ControllerCommands:
    """
    The commands after the actuator limits (rad/s, rad) for a step of dt s.
    """
def network_boundary_jacobian(network: PipeNetwork, inputs: NetworkInputs, state: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
    """
    ∂r/∂(boundary heads) in the order of boundary_column_starts / boundary_row_indices.
    """
def network_jacobian(network: PipeNetwork, inputs: NetworkInputs, state: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
    """
    Jacobian values in the order of network.column_starts / row_indices (CSC).
    """
def network_residual(network: PipeNetwork, inputs: NetworkInputs, state: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
    """
    Residual rows [links; junctions] at state [Q; h].
    """
def newton_euler_residual(properties: RigidBodyProperties, nu: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[6, 1]"], nu_dot: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[6, 1]"], tau_external: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[6, 1]"], *, added_mass: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[6, 6]"] | None = None, linear_damping: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[6, 6]"] | None = None, quadratic_damping: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[6, 1]"] | None = None, added_mass_coriolis: bool = False, g: typing.SupportsFloat | typing.SupportsIndex = 9.80665, heel: typing.SupportsFloat | typing.SupportsIndex = 0.0, trim: typing.SupportsFloat | typing.SupportsIndex = 0.0, yaw: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 1]"]:
    """
    The six Newton–Euler residuals (M_RB + A) ν̇ + C_RB(ν) ν [+ C_A(ν) ν] + B ν + D_q(ν) ν − τ_gravity − τ_external (N, N·m) about the body origin in body axes; the body's weight is included, tau_external holds all other loads; angles in degrees.
    """
def node_heads(network: PipeNetwork, inputs: NetworkInputs, state: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
    """
    Head at every node, m.
    """
def normal_force(law: BlockLaw, penetration: typing.SupportsFloat | typing.SupportsIndex, penetration_rate: typing.SupportsFloat | typing.SupportsIndex) -> NormalForce:
    """
    F_n = max(0, F_s(δ)(1 + α δ̇)) for δ > 0 (m, m/s), never tension.
    """
def pump_conditions(network: PipeNetwork, inputs: NetworkInputs, state: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> dict:
    """
    Per pump: npsh_available, npsh_required (m), runout and cavitating (1/0), as a dict.
    """
def pump_heads(network: PipeNetwork, inputs: NetworkInputs, state: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
    """
    Pump heads H_eff, m: the head each pump gives (its curve less what its limits take).
    """
def rectangle_rotation_coefficient(b_over_a: typing.SupportsFloat | typing.SupportsIndex) -> float:
    """
    DNV-RP-C205 Table A-1 β of a rectangle rotating about its centre (a >= b): A = β ρ π a⁴ per length.
    """
def rectangle_translation_coefficient(b_over_a: typing.SupportsFloat | typing.SupportsIndex) -> float:
    """
    DNV-RP-C205 Table A-1 C_A of a rectangle translating normal to its side 2a (b the half-side along the motion): A = C_A ρ π a² per length.
    """
def regularised_coulomb_friction(friction_coefficient: typing.SupportsFloat | typing.SupportsIndex, normal_force: typing.SupportsFloat | typing.SupportsIndex, slip_velocity: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], slip_velocity_scale: typing.SupportsFloat | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
    """
    −μ F_n tanh(|v_t|/v_reg) v_t/|v_t| (N), v_t the tangential slip velocity (m/s).
    """
def restitution_from_hunt_crossley_damping(damping: typing.SupportsFloat | typing.SupportsIndex, impact_velocity: typing.SupportsFloat | typing.SupportsIndex) -> float:
    """
    e of an impact at impact_velocity (m/s) for α (s/m).
    """
def rigid_body_mass_matrix(properties: RigidBodyProperties) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 6]"]:
    """
    6×6 rigid-body mass matrix M_RB about the body origin with the CoG offset (Fossen 2011 eq. 3.44); DOFs (surge, sway, heave, roll, pitch, yaw); kg, kg·m, kg·m².
    """
def rotation_from_heel_trim_yaw(heel: typing.SupportsFloat | typing.SupportsIndex = 0.0, trim: typing.SupportsFloat | typing.SupportsIndex = 0.0, yaw: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
    """
    Body-to-earth rotation R_WB = Rz(yaw) Ry(trim) Rx(heel), angles in degrees: heel positive = starboard down, trim positive = bow down. Returns a 3×3 array.
    """
def section_properties_from_plates(plates: typing.Any, youngs_modulus: typing.SupportsFloat | typing.SupportsIndex, poisson_ratio: typing.SupportsFloat | typing.SupportsIndex) -> SectionProperties:
    """
    Section properties of a plate section (parallel-axis sums, webs as shear area). plates: a list of floatdock.Plate or dicts {thickness, width, orientation, y, z}, or a dict of equal-length columns; youngs_modulus (Pa), poisson_ratio.
    """
def solve_steady(network: PipeNetwork, inputs: NetworkInputs, initial_state: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"] | None = None, options: SteadyOptions = ...) -> SteadySolution:
    """
    One-shot steady solve (cold start from initial_state() when none is given).
    """
def sounding_table(tank: Tank, num_levels: typing.SupportsInt | typing.SupportsIndex = 21) -> dict:
    """
    Upright calibration table of a tank: level (body z, m) ↔ volume (m³), with the water's centroid and free surface at each of `num_levels` levels from bottom to top.
    """
def spring_force(law: BlockLaw, penetration: typing.SupportsFloat | typing.SupportsIndex) -> SpringForce:
    """
    F_s(δ) at penetration δ (m; 0 for δ ≤ 0).
    """
def tank_states(tanks: TankSet, volumes: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], *, hull: typing.Any, draft: typing.SupportsFloat | typing.SupportsIndex, heel: typing.SupportsFloat | typing.SupportsIndex = 0.0, trim: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> list[TankState]:
    """
    The water of each tank (volumes in m³) with the hull at a pose (draft at x = L/2, m; heel, trim in degrees): a list of TankState.
    """
__version__: str = '0.1.0'
