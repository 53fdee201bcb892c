"""floatdock: time-domain simulation of floating dry docks.

The engine is C++ (``floatdock._core``); this package is its public Python face. Units are SI
(m, kg, s, N); angles are degrees at this boundary. Body frame: x forward from the aft end,
y to port, z up from the keel. See ``docs/notation.md`` for the naming of frames and vectors.

What is at the top level: what a user of the documented workflow (README.md, "Using it";
docs/user_guide.md) needs, and nothing else —

- geometry and hydrostatics: :class:`Hull`, :class:`HullSections`, :class:`Tank`,
  :class:`TankSet`, :func:`hydrostatics`, :func:`equilibrium`, :func:`gz_curve`,
  :func:`curves_of_form`, :func:`cross_curves`, :func:`sounding_table`, :func:`tank_states`
  and the types they return;
- the class-rule checks: :class:`DockDecks`, :func:`dock_freeboards`,
  :func:`check_dock_criteria`, :class:`DockRuleLimits`, :class:`CriterionResult`;
- a mooring line: :func:`catenary` (:class:`CatenarySolution`);
- the files: :func:`load_dock`, :func:`load_vessel`, :func:`load_model`,
  :func:`load_scenario` (:class:`Scenario`), :func:`read_epanet_inp`;
- running: :func:`simulate`, :func:`run_scenario`, :func:`build_simulation`,
  :func:`restore_simulation`, :class:`Simulation`, :class:`SavedState`, :class:`RunStatus`;
- the errors: :class:`InputError` and its subclasses (:mod:`floatdock.errors`);
- ``__version__`` and the subpackages.

The engine's building blocks live in the subpackage of their domain, as in the C++ engine:
rigid-body dynamics in :mod:`floatdock.dynamics` (``coriolis_centripetal_matrix``,
``rigid_body_mass_matrix``, ``rotation_from_heel_trim_yaw``, ...), added mass and damping in
:mod:`floatdock.hydrodynamics`, the pipe network and its solver in :mod:`floatdock.hydraulics`,
mooring line sets in :mod:`floatdock.mooring`, the beam in :mod:`floatdock.girder`, the coupled
model in :mod:`floatdock.assembly`, controllers in :mod:`floatdock.control`; the rest is
``floatdock._core``. A name that moved from here still resolves, with a DeprecationWarning
naming its new place.
"""

from floatdock import control, dynamics, girder, hydraulics, hydrodynamics, mooring
from floatdock._core import (
    CatenarySolution,
    CriterionResult,
    DockDecks,
    DockRuleLimits,
    EquilibriumResult,
    Hull,
    HullSections,
    HydrostaticProperties,
    SavedState,
    Simulation,
    Tank,
    TankSet,
    TankState,
    catenary,
    check_dock_criteria,
    cross_curves,
    dock_freeboards,
    equilibrium,
    hydrostatics,
    sounding_table,
    tank_states,
)
from floatdock._core import __version__ as _core_version
from floatdock.assembly import build_simulation
from floatdock.epanet_inp import read_epanet_inp
from floatdock.errors import EpanetInpError, InputError, MeshError, ModelError, UnitError
from floatdock.io import load_dock, load_model, load_vessel
from floatdock.io.scenario import Scenario, load_scenario
from floatdock.simulation import restore_simulation, run_scenario, simulate
from floatdock.stability import GzCurve, curves_of_form, gz_curve
from floatdock.status import RunStatus

__version__: str = _core_version

#: Names that left the top level: where each is now.
_MOVED = {
    **dict.fromkeys(
        (
            "RigidBodyProperties",
            "coriolis_centripetal_force",
            "coriolis_centripetal_matrix",
            "damping_from_critical_fraction",
            "gravity_wrench_vector",
            "heel_trim_yaw_from_rotation",
            "newton_euler_residual",
            "rigid_body_mass_matrix",
            "rotation_from_heel_trim_yaw",
        ),
        "dynamics",
    ),
    **dict.fromkeys(
        (
            "HydrodynamicTable",
            "box_added_mass_estimate",
            "box_hydrodynamic_table",
            "rectangle_rotation_coefficient",
            "rectangle_translation_coefficient",
        ),
        "hydrodynamics",
    ),
    **dict.fromkeys(
        (
            "FrictionLaw",
            "LinkKind",
            "LinkSpec",
            "NetworkInputs",
            "NetworkOptions",
            "NetworkSpec",
            "NodeKind",
            "NodeSpec",
            "PipeNetwork",
            "SteadyOptions",
            "SteadySolution",
            "SteadySolver",
            "SteadyStatus",
            "build_pipe_network",
            "darcy_friction_factor",
            "solve_steady",
        ),
        "hydraulics",
    ),
    **dict.fromkeys(("DockVesselLinks", "MooringLineSet", "MooringLoad"), "mooring"),
    **dict.fromkeys(
        (
            "BeamModel",
            "BeamResult",
            "BeamSolver",
            "Plate",
            "SectionProperties",
            "section_properties_from_plates",
        ),
        "girder",
    ),
    **dict.fromkeys(
        (
            "BodyMotion",
            "BoundaryBinding",
            "BoundaryKind",
            "CoupledModel",
            "Environment",
            "HeightMap",
            "hull_bottom_height_map",
        ),
        "assembly",
    ),
}


def __getattr__(name: str) -> object:
    """Load ``floatdock.results``, ``report``, ``safety``, ``studies`` and ``sweep`` on first use.

    They import xarray, matplotlib and pandas, which ``import floatdock`` does not need. A name
    that moved to a subpackage (:data:`_MOVED`) resolves there, with a DeprecationWarning.
    """
    import importlib

    if name in ("results", "report", "safety", "studies", "sweep"):
        return importlib.import_module(f"floatdock.{name}")
    if name in _MOVED:
        import warnings

        where = f"floatdock.{_MOVED[name]}"
        warnings.warn(
            f"floatdock.{name} moved to {where}.{name}", DeprecationWarning, stacklevel=2
        )
        return getattr(importlib.import_module(where), name)
    raise AttributeError(f"module 'floatdock' has no attribute {name!r}")


__all__ = [
    "CatenarySolution",
    "CriterionResult",
    "DockDecks",
    "DockRuleLimits",
    "EpanetInpError",
    "EquilibriumResult",
    "GzCurve",
    "Hull",
    "HullSections",
    "HydrostaticProperties",
    "InputError",
    "MeshError",
    "ModelError",
    "RunStatus",
    "SavedState",
    "Scenario",
    "Simulation",
    "Tank",
    "TankSet",
    "TankState",
    "UnitError",
    "__version__",
    "build_simulation",
    "catenary",
    "check_dock_criteria",
    "control",
    "cross_curves",
    "curves_of_form",
    "dock_freeboards",
    "dynamics",
    "equilibrium",
    "girder",
    "gz_curve",
    "hydraulics",
    "hydrodynamics",
    "hydrostatics",
    "load_dock",
    "load_model",
    "load_scenario",
    "load_vessel",
    "mooring",
    "read_epanet_inp",
    "restore_simulation",
    "run_scenario",
    "simulate",
    "sounding_table",
    "tank_states",
]
