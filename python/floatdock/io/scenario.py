"""The scenario file (``kind = "scenario"``): its schema, dataclasses and loader.

A scenario names a dock model and says what happens to it: the environment, the initial
ballast and pose, holes, solver settings, the capsize limits and a sequence of phases, each with
timed actions (valve openings, pump speeds, malfunctions, holes opening) and stop conditions.
Valve, pump, hole and tank names may be given as selectors (``"tank_valves:AP"``, ``"pumps"``)
that the loader expands on the dock's network. See docs/scenarios.md.
"""

from __future__ import annotations

import dataclasses
import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from types import MappingProxyType
from typing import Any, NamedTuple

from floatdock.hydraulics import Hole
from floatdock.io.dock import DockModel, load_dock
from floatdock.io.schema import (
    ArrayOf,
    Choice,
    Field,
    Location,
    ModelError,
    Numbers,
    Quantity,
    Record,
    Table,
    Text,
    closest,
    read_model_file,
    validate,
)
from floatdock.io.units import (
    ACCELERATION,
    ANGLE,
    AREA,
    DENSITY,
    DIMENSIONLESS,
    FLOW_RATE,
    LENGTH,
    MASS,
    TIME,
    VELOCITY,
    VOLUME,
    Dimension,
    UnitError,
    describe,
    to_si,
)
from floatdock.io.vessel import VesselModel, load_vessel
from floatdock.reference import reference_dock_path

#: Water depth when neither the scenario nor the dock's [mooring] gives one, m ("deep water").
DEEP_WATER = 1e4

#: The quantities a phase can stop on: their dimension (draughts in m, angles in deg).
STOP_QUANTITIES = (
    "draft_mid",
    "draft_aft",
    "draft_fwd",
    "heel",
    "trim",
    "block_load_fraction",
    "freeboard_pontoon_cl",
)

#: What an action can set.
ACTION_KINDS = (
    "valve_opening",
    "pump_speed",
    "pump_failed",
    "valve_stuck",
    "power_loss",
    "hole_area",
    "crane_target",
    "crane_brake",
)

# ---------------------------------------------------------------------------------------------
# Kinds of values the generic schema does not have.


@dataclass(frozen=True)
class Flag:
    """A TOML boolean, ``true`` or ``false``."""

    what: str = "a boolean (true or false)"

    def describe(self) -> str:
        """The expectation."""
        return self.what

    def convert(self, value: object) -> bool:
        """The boolean."""
        if not isinstance(value, bool):
            raise UnitError(f"is not a boolean; expected {self.describe()}")
        return value


@dataclass(frozen=True)
class OpenInterval:
    """A plain number strictly between ``low`` and ``high``."""

    low: float
    high: float

    def describe(self) -> str:
        """The expectation, e.g. 'a plain number (no unit) in (0, 0.1)'."""
        return f"{describe(DIMENSIONLESS)} in ({self.low:g}, {self.high:g})"

    def convert(self, value: object) -> float:
        """The number."""
        number = to_si(value, DIMENSIONLESS, self.describe())
        if not self.low < number < self.high:
            raise UnitError(f"expected {self.describe()}")
        return number


@dataclass(frozen=True)
class Targets:
    """What an action acts on: a name or selector, or a non-empty array of them."""

    what: str = "names or selectors"

    def describe(self) -> str:
        """The expectation."""
        return f"a string or a non-empty array of strings ({self.what})"

    def convert(self, value: object) -> tuple[str, ...]:
        """The names and selectors as written, as a tuple."""
        items = [value] if isinstance(value, str) else value
        if not isinstance(items, list) or not items:
            raise UnitError(f"is not a string or a non-empty array; expected {self.describe()}")
        for index, item in enumerate(items):
            if not isinstance(item, str) or not item.strip():
                raise UnitError(f"element {index + 1} is not a name; expected {self.describe()}")
        return tuple(items)


@dataclass(frozen=True)
class Settings:
    """A table of names or selectors, each with a value of ``element``'s kind.

    The conversion only checks that it is a table and flattens dotted keys (``P1P.valve = 90``
    is the TOML table ``P1P = { valve = 90 }``); the loader converts and resolves the entries,
    so that their errors name the entry.
    """

    element: Any
    what: str

    def describe(self) -> str:
        """The expectation."""
        return f"a table of {self.what}"

    def convert(self, value: object) -> tuple[tuple[str, object], ...]:
        """The entries (name as written, raw value), in file order."""
        if not isinstance(value, dict):
            raise UnitError(f"is not a table; expected {self.describe()}")
        return tuple(_flatten(value))


def _flatten(table: Mapping[str, Any], prefix: str = "") -> list[tuple[str, object]]:
    entries: list[tuple[str, object]] = []
    for key, value in table.items():
        name = f"{prefix}{key}"
        if isinstance(value, dict):
            entries += _flatten(value, name + ".")
        else:
            entries.append((name, value))
    return entries


# ---------------------------------------------------------------------------------------------
# The schema

_ANGLE_OFFSET = Quantity(ANGLE, (-45.0, 45.0))
_OPENING = Quantity(ANGLE, (0.0, 90.0))
_SPEED = Quantity(DIMENSIONLESS, "nonnegative")

def _damping_ratio_field(doc: str) -> Field:
    return Field(
        "damping_ratio",
        Numbers(
            Quantity(DIMENSIONLESS, "nonnegative"),
            size=6,
            what="an array [surge, sway, heave, roll, pitch, yaw]",
        ),
        required=False,
        default=(0.05,) * 6,
        doc=doc,
    )


ENVIRONMENT_TABLE = Table(
    fields=(
        Field(
            "rho",
            Quantity(DENSITY, "positive"),
            required=False,
            default=1025.0,
            doc="water density, kg/m³",
        ),
        Field(
            "g",
            Quantity(ACCELERATION, "positive"),
            required=False,
            default=9.80665,
            doc="gravity, m/s²",
        ),
        Field(
            "water_depth",
            Quantity(LENGTH, "positive"),
            required=False,
            doc="m; default: the dock's [mooring] water_depth, else 1e4 m",
        ),
    ),
    what="an [environment] table",
)

HYDRODYNAMICS_TABLE = Table(
    fields=(
        _damping_ratio_field("fraction of critical damping per degree of freedom"),
    ),
    what="a [hydrodynamics] table",
)

INITIAL_TABLE = Table(
    fields=(
        Field("ballast", Choice(("level", "volumes")), doc="how the initial ballast is given"),
        Field(
            "draft",
            Quantity(LENGTH, "positive"),
            required=False,
            doc='mean draught, m: "level" fills the tanks to reach it; "fixed" holds it',
        ),
        Field(
            "tank_volume",
            Settings(Quantity(VOLUME, "nonnegative"), "tank names or selectors = volumes (m³)"),
            required=False,
            default=(),
            doc='"volumes": m³ per tank',
        ),
        Field(
            "tank_fill",
            Settings(
                Quantity(DIMENSIONLESS, (0.0, 1.0)),
                "tank names or selectors = fractions of the capacity in [0, 1]",
            ),
            required=False,
            default=(),
            doc='"volumes": fraction of each tank\'s capacity',
        ),
        Field("heel", _ANGLE_OFFSET, required=False, default=0.0, doc="deg, + starboard down"),
        Field("trim", _ANGLE_OFFSET, required=False, default=0.0, doc="deg, + bow down"),
        Field("heave", Quantity(LENGTH), required=False, default=0.0, doc="m, + up"),
        Field(
            "vessel_on_blocks",
            Flag(),
            required=False,
            default=False,
            doc="the [vessel] starts resting on the docking blocks (the dock's ballast and "
            "equilibrium include its weight); default: afloat at its own equilibrium",
        ),
        Field(
            "valve_opening",
            Settings(_OPENING, "valve names or selectors = openings (deg) in [0, 90]"),
            required=False,
            default=(),
            doc="deg; other valves closed",
        ),
        Field(
            "pump_speed",
            Settings(_SPEED, "pump names or selectors = relative speeds ≥ 0"),
            required=False,
            default=(),
            doc="relative speed; other pumps stopped",
        ),
    ),
    what="an [initial] table",
)

HOLE_TABLE = Table(
    fields=(
        Field("name", Text(name=True, what="a hole name")),
        Field("tank", Text(name=True, what="a tank name"), doc="the tank it lets the sea into"),
        Field("area", Quantity(AREA, "positive"), doc="nominal area, m²"),
        Field(
            "discharge_coefficient",
            Quantity(DIMENSIONLESS, (0.0, 1.0), open_low=True),
            required=False,
            default=0.61,
            doc="C_d of the orifice",
        ),
        Field(
            "position",
            Numbers(Quantity(LENGTH), size=3, what="a position [x, y, z]"),
            required=False,
            doc="body frame, m; default: the tank node's position",
        ),
    ),
    what="a hole table",
)

SOLVER_TABLE = Table(
    fields=(
        Field(
            "output_interval",
            Quantity(TIME, "positive"),
            required=False,
            default=10.0,
            doc="s",
        ),
        Field(
            "relative_tolerance",
            OpenInterval(0.0, 0.1),
            required=False,
            default=1e-6,
            doc="of the integrator",
        ),
        Field(
            "absolute_tolerance_scale",
            Quantity(DIMENSIONLESS, "positive"),
            required=False,
            default=1.0,
            doc="multiplies the engine's absolute tolerances",
        ),
        Field(
            "max_step",
            Quantity(TIME, "nonnegative"),
            required=False,
            default=0.0,
            doc="s; 0 = no limit",
        ),
        Field("linear_solver", Choice(("klu", "dense")), required=False, default="klu"),
    ),
    what="a [solver] table",
)

LIMITS_TABLE = Table(
    fields=(
        Field(
            "capsize_heel",
            Quantity(ANGLE, (0.0, 90.0), open_low=True),
            required=False,
            default=15.0,
            doc="deg",
        ),
        Field(
            "capsize_trim",
            Quantity(ANGLE, (0.0, 90.0), open_low=True),
            required=False,
            default=5.0,
            doc="deg",
        ),
        Field(
            "max_heel",
            Quantity(ANGLE, (0.0, 90.0), open_low=True),
            required=False,
            default=1.0,
            doc="deg: the operating limit of |heel| of the safety assessment (the run goes on)",
        ),
        Field(
            "max_trim",
            Quantity(ANGLE, (0.0, 90.0), open_low=True),
            required=False,
            default=0.5,
            doc="deg: the operating limit of |trim| of the safety assessment (the run goes on)",
        ),
    ),
    what="a [limits] table",
)

VESSEL_TABLE = Table(
    fields=(
        Field(
            "file",
            Text(what="a vessel model file path relative to the scenario file"),
            doc="the vessel model (its [docking_condition] mass and centre, hull, [mooring])",
        ),
        Field(
            "x",
            Quantity(LENGTH),
            required=False,
            doc="m: the vessel origin's x in the dock frame at the start; default the "
            "[mooring] docked_origin x of the vessel file",
        ),
        Field(
            "ropes",
            Choice(("winch", "elastic")),
            required=False,
            default="winch",
            doc='"winch": every rope held at its pretension by a constant-tension winch (the '
            'ropes are tended while the dock moves); "elastic": made fast at the start pose',
        ),
        _damping_ratio_field("the vessel's fraction of critical damping per degree of freedom"),
        Field(
            "mass",
            Quantity(MASS, "positive"),
            required=False,
            doc="kg: overrides the vessel file's [docking_condition] mass (e.g. an overload)",
        ),
        Field("lcg", Quantity(LENGTH), required=False, doc="m: overrides its lcg"),
        Field("tcg", Quantity(LENGTH), required=False, doc="m: overrides its tcg"),
        Field("vcg", Quantity(LENGTH), required=False, doc="m: overrides its vcg (KG)"),
        Field(
            "block_friction",
            Quantity(DIMENSIONLESS, "nonnegative"),
            required=False,
            doc="the Coulomb coefficient of the hull on the block caps; default the dock's "
            "[blocks] friction (a wet or greasy hull slides more easily)",
        ),
    ),
    what="a [vessel] table",
)

GIRDER_COUPLING_TABLE = Table(
    fields=(
        Field(
            "coupling",
            Choice(("none", "one_way", "two_way")),
            required=False,
            default="one_way",
            doc='"none"; "one_way": deflection and section forces from the rigid loads at '
            'each output; "two_way": the deflection moves the slabs and the block tops '
            "inside the simulation (docs/physics.md §9)",
        ),
        Field(
            "vessel",
            Choice(("flexible", "rigid")),
            required=False,
            default="flexible",
            doc='the docked vessel\'s hull girder: "flexible" (a beam from the vessel file\'s '
            "[hull_girder], or its estimate; solved with the dock's, docs/physics.md §9) or "
            '"rigid" (no vessel beam: a rigid vessel on the blocks)',
        ),
    ),
    what="a [girder] table",
)

# --- [control] ---------------------------------------------------------------------------------

#: Degrees per second (a valve command's rate limit).
ANGULAR_SPEED = Dimension(time=-1, angle=1)

#: What a schedule step's ``when`` can watch, with the dimension of its value; the tank
#: quantities need a ``tank``.
SCHEDULE_QUANTITIES: Mapping[str, Dimension] = MappingProxyType(
    {
        "draft_mid": LENGTH,
        "draft_aft": LENGTH,
        "draft_fwd": LENGTH,
        "heel": ANGLE,
        "trim": ANGLE,
        "abs_heel": ANGLE,
        "abs_trim": ANGLE,
        "block_load_fraction": DIMENSIONLESS,
        "tank_volume": VOLUME,
        "tank_level": LENGTH,
        "tank_fill": DIMENSIONLESS,
    }
)
_TANK_QUANTITIES = ("tank_volume", "tank_level", "tank_fill")


@dataclass(frozen=True)
class Raw:
    """Any value, converted later by the loader (its kind depends on another key)."""

    what: str

    def describe(self) -> str:
        """The expectation."""
        return self.what

    def convert(self, value: object) -> object:
        """The value as written."""
        return value


WHEN_TABLE = Table(
    fields=(
        Field("quantity", Choice(tuple(SCHEDULE_QUANTITIES)), doc="the sensor quantity watched"),
        Field("below", Raw("a value of the quantity"), required=False, doc="fires when below"),
        Field("above", Raw("a value of the quantity"), required=False, doc="fires when above"),
        Field(
            "tank",
            Text(name=True, what="a tank name"),
            required=False,
            doc="the tank of tank_volume, tank_level, tank_fill",
        ),
    ),
    what="a when table { quantity = ..., below = ... | above = ..., tank = ... }",
)

STEP_TABLE = Table(
    fields=(
        Field("name", Text(what="a step name"), required=False, default=""),
        Field("at", Quantity(TIME, "nonnegative"), required=False, doc="s after the start"),
        Field(
            "after",
            Quantity(TIME, "nonnegative"),
            required=False,
            doc="s after the previous step fired (default 0 when no trigger is given)",
        ),
        Field("when", WHEN_TABLE, required=False, doc="a sensor condition"),
        Field(
            "valve_opening",
            Settings(_OPENING, "valve names or selectors = openings (deg) in [0, 90]"),
            required=False,
            default=(),
            doc="deg",
        ),
        Field(
            "pump_speed",
            Settings(_SPEED, "pump names or selectors = relative speeds ≥ 0"),
            required=False,
            default=(),
            doc="relative speed (0 stops the pump)",
        ),
    ),
    what="a [[control.step]] table",
)

_LEVELLING = (
    Field(
        "gain",
        Quantity(DIMENSIONLESS, "nonnegative"),
        required=False,
        default=1000.0,
        doc="K_p, deg of valve opening per m of local immersion error",
    ),
    Field("min_opening", _OPENING, required=False, default=10.0, doc="θ_min, deg"),
    Field("max_opening", _OPENING, required=False, default=90.0, doc="θ_max, deg"),
    Field(
        "dead_band",
        Quantity(LENGTH, "nonnegative"),
        required=False,
        default=0.005,
        doc="m: immersion differences below it leave the valves fully open",
    ),
)
_MODE = (
    Field(
        "mode",
        Choice(("deballasting", "ballasting", "auto")),
        required=False,
        default="deballasting",
        doc="de-ballasting drains the deepest tanks fastest; ballasting fills the highest; "
        "auto: from the sign of the net tank flow",
    ),
    Field(
        "idle_flow",
        Quantity(FLOW_RATE, "positive"),
        required=False,
        default=0.01,
        doc="m³/s: mode auto leaves the valves alone while |net tank flow| is below it",
    ),
)

_INTEGRAL = (
    Field(
        "integral_time",
        Quantity(TIME, "positive"),
        required=False,
        default=300.0,
        doc="T_i, s: the integral term is K_p J_i / T_i",
    ),
)
_PLAN = (
    Field(
        "draft_rate",
        Quantity(VELOCITY),
        required=False,
        doc='the planned rate of change of draft_mid ("-5 cm/min": rising)',
    ),
    Field(
        "draft_table",
        ArrayOf(
            Table(
                fields=(
                    Field("time", Quantity(TIME, "nonnegative"), doc="s after the start"),
                    Field("draft", Quantity(LENGTH, "positive"), doc="m"),
                ),
                what="a { time = ..., draft = ... } point",
            ),
            min_size=2,
        ),
        required=False,
        default=(),
        doc="the planned draft_mid at times after the start (held beyond the ends)",
    ),
    Field(
        "draft_gain",
        Quantity(DIMENSIONLESS, "nonnegative"),
        required=False,
        default=1000.0,
        doc="K_T, deg of collective throttling per m ahead of the plan",
    ),
    Field(
        "draft_integral_time",
        Quantity(TIME, "positive"),
        required=False,
        default=300.0,
        doc="T_T, s, of the collective throttling",
    ),
)

CONTROL_TABLE = Table(
    fields=(
        Field(
            "sample_time",
            Quantity(TIME, "positive"),
            required=False,
            default=10.0,
            doc="s: the controller runs (and the integrator stops) every sample_time",
        ),
        Field(
            "valve_rate",
            Quantity(ANGULAR_SPEED, "nonnegative"),
            required=False,
            default=0.0,
            doc="deg/s: the largest change of a valve command per second; 0 = no limit",
        ),
        Field(
            "command_dead_band",
            Quantity(ANGLE, "nonnegative"),
            required=False,
            default=0.0,
            doc="deg: valve command changes smaller than this are not made",
        ),
    ),
    variant_key="type",
    variants={
        "modified_p": (*_LEVELLING, *_MODE),
        "pi": (*_LEVELLING, *_MODE, *_INTEGRAL),
        "trajectory": (*_LEVELLING, *_PLAN),
        "schedule": (
            Field("step", ArrayOf(STEP_TABLE, min_size=1), doc="the procedure, in order"),
        ),
    },
    what="a [control] table",
)

STOP_TABLE = Table(
    fields=(
        Field("draft_mid", Quantity(LENGTH), required=False, doc="m"),
        Field("draft_aft", Quantity(LENGTH), required=False, doc="m"),
        Field("draft_fwd", Quantity(LENGTH), required=False, doc="m"),
        Field("heel", Quantity(ANGLE, (-90.0, 90.0)), required=False, doc="deg"),
        Field("trim", Quantity(ANGLE, (-90.0, 90.0)), required=False, doc="deg"),
        Field(
            "block_load_fraction",
            Quantity(DIMENSIONLESS, (0.0, 1.0)),
            required=False,
            doc="the share of the vessel's weight the docking blocks carry (needs a [vessel])",
        ),
        Field(
            "freeboard_pontoon_cl",
            Quantity(LENGTH),
            required=False,
            doc="m: the pontoon deck's least height above the water at the centreline",
        ),
    ),
    what="a stop_when table of quantity = value",
)

_AT = Field(
    "at",
    Quantity(TIME, "nonnegative"),
    required=False,
    default=0.0,
    doc="s after the phase starts; less than max_duration",
)


def _targets(what: str) -> Field:
    return Field("targets", Targets(what), doc=what)


ACTION_TABLE = Table(
    fields=(_AT,),
    variant_key="set",
    variants={
        "valve_opening": (
            _targets("valve names or selectors"),
            Field("value", _OPENING, doc="commanded opening, deg"),
        ),
        "pump_speed": (
            _targets("pump names or selectors"),
            Field("value", _SPEED, doc="relative speed: 0 stopped, 1 rated"),
        ),
        "pump_failed": (
            _targets("pump names or selectors"),
            Field("value", Flag(), required=False, default=True, doc="failed (true) or not"),
        ),
        "valve_stuck": (
            _targets("valve names or selectors"),
            Field("value", _OPENING, doc="the opening it sticks at, deg"),
        ),
        "power_loss": (
            Field("value", Flag(), required=False, default=True, doc="all pumps lose power"),
        ),
        "hole_area": (
            _targets("hole names or selectors"),
            Field("value", Quantity(AREA, "nonnegative"), doc="current area, m²"),
        ),
        "crane_target": (
            _targets("rail crane names or the selector \"cranes\""),
            Field(
                "value",
                Quantity(LENGTH),
                doc="body x to drive the crane to, m (clamped to its rail)",
            ),
        ),
        "crane_brake": (
            _targets("rail crane names or the selector \"cranes\""),
            Field(
                "value",
                Choice(("released", "applied")),
                doc="released: the crane rolls free; applied: it stops and holds",
            ),
        ),
    },
    what="an action table",
)

PHASE_TABLE = Table(
    fields=(
        Field("name", Text(name=True, what="a phase name")),
        Field("max_duration", Quantity(TIME, "positive"), doc="s"),
        Field("stop_when", STOP_TABLE, required=False, doc="any one ends the phase"),
        Field("action", ArrayOf(ACTION_TABLE), required=False, default=()),
    ),
    what="a phase table",
)

SCENARIO_SCHEMA = Table(
    fields=(
        Field("kind", Choice(("scenario",)), doc='"scenario"'),
        Field("name", Text(what="the scenario's name")),
        Field("description", Text(), required=False, default=""),
        Field(
            "dock",
            Text(what="a dock model file path relative to the scenario file"),
            required=False,
            doc="default: the reference dock FD150",
        ),
        Field("dock_motion", Choice(("free", "fixed")), required=False, default="free"),
        Field("mooring", Flag(), required=False, doc="default: whether the dock has [mooring]"),
        Field("environment", ENVIRONMENT_TABLE, required=False),
        Field("hydrodynamics", HYDRODYNAMICS_TABLE, required=False),
        Field("vessel", VESSEL_TABLE, required=False, doc="the docked vessel (default: none)"),
        Field("initial", INITIAL_TABLE),
        Field("hole", ArrayOf(HOLE_TABLE), required=False, default=()),
        Field("solver", SOLVER_TABLE, required=False),
        Field("limits", LIMITS_TABLE, required=False),
        Field(
            "control",
            CONTROL_TABLE,
            required=False,
            doc="a built-in ballast controller (default: none)",
        ),
        Field(
            "girder",
            GIRDER_COUPLING_TABLE,
            required=False,
            doc="the dock girder's bending analysis (default: one_way when the dock has a "
            "[girder])",
        ),
        Field("phase", ArrayOf(PHASE_TABLE, min_size=1)),
    ),
    what="a scenario",
)

# ---------------------------------------------------------------------------------------------
# The dataclasses


@dataclass(frozen=True)
class StopCondition:
    """End the phase when ``quantity`` first crosses ``value`` (either direction).

    ``quantity``: ``"draft_mid"``, ``"draft_aft"``, ``"draft_fwd"`` (m, the mark readings;
    negative: the mark is above the water) or ``"heel"``, ``"trim"`` (deg).
    """

    quantity: str
    value: float


@dataclass(frozen=True)
class Action:
    """At ``at`` seconds after its phase starts, set ``set`` of ``targets`` to ``value``.

    ``set``: ``"valve_opening"`` (deg in [0, 90]), ``"pump_speed"`` (relative, ≥ 0),
    ``"pump_failed"`` (1.0 failed, 0.0 repaired), ``"valve_stuck"`` (the opening it sticks at,
    deg), ``"power_loss"`` (1.0 or 0.0; ``targets`` is empty), ``"hole_area"`` (m², ≥ 0),
    ``"crane_target"`` (body x, m) or ``"crane_brake"`` (1.0 released, 0.0 applied).
    ``targets`` are resolved names (valve, pump link, hole or rail crane names) in file order.
    """

    at: float
    set: str
    targets: tuple[str, ...]
    value: float


@dataclass(frozen=True)
class Phase:
    """A phase: it ends at the first stop condition met, or after ``max_duration`` (s).

    ``actions`` are sorted by ``at`` (stable: equal times keep their file order).
    """

    name: str
    max_duration: float
    stop_when: tuple[StopCondition, ...]
    actions: tuple[Action, ...]


@dataclass(frozen=True)
class InitialState:
    """The state at t = 0.

    ``ballast``: ``"level"`` (every tank filled to one common body-z level giving the mean
    draught ``draft``, m) or ``"volumes"`` (``tank_volume``, m³ for every tank of the dock).
    ``draft`` is also the held draught when the dock motion is ``"fixed"``; None otherwise.
    ``heel``, ``trim`` (deg) and ``heave`` (m, + up) offset the equilibrium pose.
    ``valve_opening`` (deg) and ``pump_speed`` (relative) list the valves and pumps that are
    set; all others are closed (0) and stopped (0).
    """

    ballast: str
    draft: float | None
    tank_volume: Mapping[str, float]
    heel: float
    trim: float
    heave: float
    valve_opening: Mapping[str, float]
    pump_speed: Mapping[str, float]
    vessel_on_blocks: bool = False


@dataclass(frozen=True)
class SolverSettings:
    """Integrator settings: output interval and max step (s; max_step 0 = no limit)."""

    output_interval: float
    relative_tolerance: float
    absolute_tolerance_scale: float
    max_step: float
    linear_solver: str


@dataclass(frozen=True)
class Limits:
    """|heel| or |trim| beyond the capsize limits (deg) ends the run with status "capsized".

    ``max_heel`` and ``max_trim`` (deg) are the operating limits of the safety assessment
    (:mod:`floatdock.safety`): beyond them a criterion is violated, the run goes on.
    """

    capsize_heel: float
    capsize_trim: float
    max_heel: float = 1.0
    max_trim: float = 0.5


@dataclass(frozen=True)
class ControlStep:
    """One step of a schedule controller's procedure ([[control.step]]).

    ``trigger``: ``"at"`` (``value`` s after the controller's start), ``"after"`` (``value`` s
    after the previous step fired), ``"below"`` / ``"above"`` (``quantity`` below / above
    ``value``: m, deg, m³ or a fraction; ``tank`` for the tank quantities). ``valve_opening``
    (deg) and ``pump_speed`` map resolved names (network file order) to what the step sets.
    """

    name: str
    trigger: str
    value: float
    quantity: str | None
    tank: str | None
    valve_opening: Mapping[str, float]
    pump_speed: Mapping[str, float]


@dataclass(frozen=True)
class ControlSettings:
    """A built-in ballast controller ([control]); angles in degrees, lengths in m, SI otherwise.

    ``type``: "modified_p" (the modified P-controller of docs/physics.md §7 on every tank's
    ``<TANK>.valve``), "pi" (its PI variant, ``integral_time``), "trajectory" (the mean draught
    follows ``draft_rate`` m/s or ``draft_table`` ((s, m), ...), ``draft_gain`` deg/m,
    ``draft_integral_time`` s) or "schedule" (``steps``); see ``floatdock.control`` and
    docs/control.md. Every type runs every ``sample_time`` s and limits its valve commands to
    ``valve_rate`` deg/s (0: no limit) and changes of at least ``command_dead_band`` deg.
    Fields that do not apply to the type keep their defaults.
    """

    type: str
    sample_time: float
    gain: float = 1000.0          # deg of valve opening per m of immersion error
    min_opening: float = 10.0     # deg
    max_opening: float = 90.0     # deg
    dead_band: float = 0.005      # m
    mode: str = "deballasting"    # "deballasting", "ballasting" or "auto"
    idle_flow: float = 0.01       # m³/s
    valve_rate: float = 0.0       # deg/s
    command_dead_band: float = 0.0  # deg
    integral_time: float = 300.0  # s (pi)
    draft_rate: float | None = None  # m/s (trajectory)
    draft_table: tuple[tuple[float, float], ...] = ()  # (s, m) (trajectory)
    draft_gain: float = 1000.0    # deg per m (trajectory)
    draft_integral_time: float = 300.0  # s (trajectory)
    steps: tuple[ControlStep, ...] = ()  # (schedule)


@dataclass(frozen=True)
class VesselSettings:
    """The docked vessel of a scenario ([vessel])."""

    model: VesselModel              # floatdock.io.load_vessel of [vessel] file, with the
    #                                 [vessel] mass and centre overrides applied
    x: float                        # m: the vessel origin's x in the dock frame at the start
    ropes: str                      # "winch" or "elastic"
    damping_ratio: tuple[float, float, float, float, float, float]
    block_friction: float | None = None  # the hull on the block caps; None: the dock's


@dataclass(frozen=True)
class Scenario:
    """A scenario as read from its TOML file, in SI units (angles in degrees).

    ``dock`` is the loaded dock model; ``text`` the scenario file's full text. ``holes`` start
    closed (current area 0) and open by ``hole_area`` actions. ``vessel`` is reserved.
    """

    name: str
    description: str
    source: Path | None
    text: str
    dock: DockModel
    rho: float
    g: float
    water_depth: float
    dock_motion: str
    mooring: bool
    damping_ratio: tuple[float, float, float, float, float, float]
    holes: tuple[Hole, ...]
    initial: InitialState
    solver: SolverSettings
    limits: Limits
    phases: tuple[Phase, ...]
    vessel: VesselSettings | None = None
    control: ControlSettings | None = None
    girder_coupling: str = "one_way"
    vessel_hull_girder: str = "flexible"  # [girder] vessel: "flexible" or "rigid"

    @property
    def max_duration(self) -> float:
        """The longest the run can take: the sum of the phases' max_duration, s."""
        return sum(phase.max_duration for phase in self.phases)

    def phase(self, name: str) -> Phase:
        """The phase of that name (KeyError if none)."""
        for phase in self.phases:
            if phase.name == name:
                return phase
        raise KeyError(name)

    def summary(self) -> dict[str, Any]:
        """Principal figures for ``floatdock check``; SI units, named in the keys."""
        return {
            "kind": "scenario",
            "name": self.name,
            "source": str(self.source),
            "dock": self.dock.name,
            "dock_source": str(self.dock.source),
            "dock_motion": self.dock_motion,
            "mooring": self.mooring,
            "water_depth_m": self.water_depth,
            "ballast": self.initial.ballast,
            "initial_draft_m": self.initial.draft,
            "initial_tank_volume_m3": sum(self.initial.tank_volume.values()),
            "hole_count": len(self.holes),
            "phase_count": len(self.phases),
            "phases": [phase.name for phase in self.phases],
            "action_count": sum(len(phase.actions) for phase in self.phases),
            "max_duration_s": self.max_duration,
            "output_interval_s": self.solver.output_interval,
        }


# ---------------------------------------------------------------------------------------------
# Target selectors

#: Selectors by kind of target; those in _GROUPED also take ":GROUP" (a [[pump_group]] name).
_SELECTORS: dict[str, tuple[str, ...]] = {
    "valve": ("valves", "tank_valves", "flooding_valves", "crossover_valves"),
    "pump": ("pumps",),
    "hole": ("holes",),
    "tank": ("tanks",),
    "crane": ("cranes",),
}
_GROUPED = ("tank_valves", "flooding_valves", "pumps", "tanks")
_ROLE = {"tank_valves": "tank", "flooding_valves": "flooding", "crossover_valves": "crossover"}
_KIND_OF_SET = {
    "valve_opening": "valve",
    "valve_stuck": "valve",
    "pump_speed": "pump",
    "pump_failed": "pump",
    "hole_area": "hole",
    "crane_target": "crane",
    "crane_brake": "crane",
}

# Specificity of a target: an exact name beats a group selector, which beats a role selector
# ("tank_valves"), which beats a whole-kind selector ("valves").
_EXACT, _GROUP, _ROLE_WIDE, _ALL = 3, 2, 1, 0


class _Resolver:
    """Expands names and selectors into valve, pump, hole or tank names (file order)."""

    def __init__(self, dock: DockModel, holes: Sequence[Hole]) -> None:
        self.dock = dock
        network = dock.network
        self.valves = network.valves if network else ()
        self.names: dict[str, list[str]] = {
            "valve": [v.name for v in self.valves],
            "pump": [p.name for p in network.pumps] if network else [],
            "hole": [h.name for h in holes],
            "tank": [t.name for t in dock.tanks],
            "crane": [p.name for p in dock.lightship.point_masses if p.rail is not None],
        }
        self.groups = {g.name: g for g in dock.pump_groups}
        # other things a name might be, for "is a pipe, not a valve" messages
        self.other: dict[str, str] = {}
        if network is not None:
            for node in network.nodes:
                self.other.setdefault(node.name, f"a {node.type} node")
            for link in network.links:
                self.other[link.name] = f"a {link.type} link"

    def expectation(self, kind: str) -> str:
        selectors = [
            s
            for base in _SELECTORS[kind]
            for s in ((base, f"{base}:GROUP") if base in _GROUPED else (base,))
        ]
        listing = ", ".join(f'"{s}"' for s in selectors)
        return f"expected {kind} names or the selectors {listing}"

    def candidates(self, kind: str) -> list[str]:
        result = list(self.names[kind])
        for base in _SELECTORS[kind]:
            result.append(base)
            if base in _GROUPED:
                result += [f"{base}:{group}" for group in self.groups]
        return result

    def resolve(self, kind: str, text: str) -> tuple[tuple[str, ...], int]:
        """The names ``text`` stands for and its specificity; UnitError with the reason."""
        base, colon, group = text.partition(":")
        if base in _SELECTORS[kind]:
            if colon and base not in _GROUPED:
                raise UnitError(f'"{text}": "{base}" takes no group; {self.expectation(kind)}')
            if colon and group not in self.groups:
                groups = ", ".join(f'"{g}"' for g in self.groups) or "none"
                raise UnitError(
                    f'"{text}": dock {self.dock.name} has no pump group "{group}"'
                    f"{closest(group, list(self.groups))}; expected a [[pump_group]] name after "
                    f'"{base}:" (its groups: {groups})'
                )
            names = self._expand(kind, base, group if colon else None)
            if not names:
                expected = self.expectation(kind)
                raise UnitError(f'"{text}" selects no {kind} of dock {self.dock.name}; {expected}')
            specificity = _GROUP if colon else _ROLE_WIDE if base in _ROLE else _ALL
            return names, specificity
        if text in self.names[kind]:
            return (text,), _EXACT
        what = self._what(text, kind)
        if what is not None:
            reason = f'"{text}" is {what}, not a {kind}'
        elif kind in ("valve", "pump") and self.dock.network is None:
            reason = f'"{text}": dock {self.dock.name} has no [network]'
        elif kind == "hole" and not self.names["hole"]:
            reason = f'"{text}": the scenario has no [[hole]]'
        elif kind == "crane" and not self.names["crane"]:
            reason = f'"{text}": dock {self.dock.name} has no point mass with a rail'
        else:
            reason = f'"{text}" is not a {kind}'
        raise UnitError(f"{reason}{closest(text, self.candidates(kind))}; {self.expectation(kind)}")

    def _what(self, text: str, kind: str) -> str | None:
        base = text.partition(":")[0]
        for other, selectors in _SELECTORS.items():
            if other != kind and (text in self.names[other] or base in selectors):
                return f"a {other}" if text in self.names[other] else f"a {other} selector"
        return self.other.get(text)

    def _expand(self, kind: str, base: str, group_name: str | None) -> tuple[str, ...]:
        group = self.groups.get(group_name) if group_name is not None else None
        if kind == "valve":
            chosen = [v for v in self.valves if base == "valves" or v.role == _ROLE[base]]
            if group is not None and base == "tank_valves":
                tanks = set(group.tanks)
                chosen = [v for v in chosen if v.from_node in tanks or v.to_node in tanks]
            elif group is not None:
                chosen = [v for v in chosen if v.name.startswith(group.name + ".")]
            return tuple(v.name for v in chosen)
        if kind == "pump":
            return (group.pump,) if group is not None else tuple(self.names["pump"])
        if kind == "tank" and group is not None:
            members = set(group.tanks)
            return tuple(name for name in self.names["tank"] if name in members)
        return tuple(self.names[kind])

    def resolve_all(self, kind: str, items: Sequence[str]) -> tuple[str, ...]:
        """The union of several names and selectors, in file order."""
        chosen: set[str] = set()
        for item in items:
            chosen.update(self.resolve(kind, item)[0])
        return tuple(name for name in self.names[kind] if name in chosen)


_BARE_KEY = re.compile(r"[A-Za-z0-9_\-]+(\.[A-Za-z0-9_\-]+)*$")


def _entry_key(name: str) -> str:
    """An entry's key as it would be written in TOML (quoted unless a bare or dotted key)."""
    return name if _BARE_KEY.match(name) else f'"{name}"'


class _Entry(NamedTuple):
    """The entry of a settings table that set one target: its value and where it is."""

    value: float
    specificity: int
    where: Location
    key: str
    raw: object


def _settings(
    record: Record, keys: Sequence[str], kind: str, resolver: _Resolver
) -> dict[str, _Entry]:
    """Resolve the entries of one or more settings tables of ``record``: name → entry.

    ``keys``: the keys of the :class:`Settings` tables. A more specific entry (exact name >
    group selector > role selector > all) overrides a less specific one; two entries of the
    same specificity for one name are an error. The names come in file order.
    """
    chosen: dict[str, _Entry] = {}
    fields = {f.key: f for f in INITIAL_TABLE.fields}
    for key in keys:
        element = fields[key].kind.element
        where = record.where.child(key)
        for name, raw in record[key]:
            entry = _entry_key(name)
            value = validate(raw, element, where, entry)
            try:
                names, specificity = resolver.resolve(kind, name)
            except UnitError as error:
                raise where.error(entry, raw, str(error)) from None
            for target in names:
                previous = chosen.get(target)
                if previous is not None and previous.specificity == specificity:
                    raise where.error(
                        entry,
                        raw,
                        f'sets {kind} "{target}", which {previous.where.label} {previous.key} '
                        f"sets too; expected each {kind} set once at each level (exact names "
                        "override group selectors, which override role selectors, which "
                        "override the whole-kind selector)",
                    )
                if previous is None or previous.specificity < specificity:
                    chosen[target] = _Entry(value, specificity, where, entry, raw)
    order = resolver.names[kind]
    return {name: chosen[name] for name in order if name in chosen}


# ---------------------------------------------------------------------------------------------
# The loader


def load_scenario(path: str | Path) -> Scenario:
    """Read and validate a scenario file (TOML, ``kind = "scenario"``), and load its dock.

    Parameters
    ----------
    path
        The TOML file; the dock file it names is relative to its directory.

    Returns
    -------
    Scenario
        Frozen, in SI units (angles in degrees), with selectors expanded to names.

    Raises
    ------
    ModelError
        (an InputError, a ValueError) naming the file, the table, the key, the value and what
        was expected: unreadable file, unknown or missing keys, wrong units, values out of
        range, unknown or wrong-kind targets, inconsistent initial state, a missing dock file;
        an invalid dock file raises its own ModelError naming the dock file.
    FileNotFoundError
        If the scenario names no dock and the reference dock is not installed.
    """
    data, location = read_model_file(path, "scenario")
    root = validate(data, SCENARIO_SCHEMA, location)
    text = Path(path).read_text(encoding="utf-8")
    dock = _dock(root, Path(path).parent)
    environment = _table(root, "environment", ENVIRONMENT_TABLE, location)
    hydrodynamics = _table(root, "hydrodynamics", HYDRODYNAMICS_TABLE, location)
    solver = _solver(_table(root, "solver", SOLVER_TABLE, location))
    limits_record = _table(root, "limits", LIMITS_TABLE, location)
    limits = Limits(
        limits_record["capsize_heel"],
        limits_record["capsize_trim"],
        limits_record["max_heel"],
        limits_record["max_trim"],
    )
    holes = _holes(root["hole"], dock)
    resolver = _Resolver(dock, holes)
    initial = _initial(root, dock, resolver, limits)
    mooring = root["mooring"]
    if mooring is None:
        mooring = dock.mooring is not None
    elif mooring and dock.mooring is None:
        raise root.error(
            "mooring", f"dock {dock.name} has no [mooring] lines; expected false or no key"
        )
    water_depth = environment["water_depth"]
    if water_depth is None:
        water_depth = dock.mooring.water_depth if dock.mooring is not None else DEEP_WATER
    if initial.draft is not None and water_depth <= initial.draft:
        if environment.given("water_depth"):
            raise environment.error(
                "water_depth", f"expected more than [initial] draft ({initial.draft:g} m)"
            )
        raise root["initial"].error(
            "draft",
            f"expected less than the water depth ({water_depth:g} m, from dock {dock.name}'s "
            "[mooring]; set [environment] water_depth to change it)",
        )
    phases = _phases(root["phase"], resolver, limits)
    vessel = _vessel(root, Path(path).parent)
    if initial.vessel_on_blocks and (vessel is None or dock.blocks is None):
        raise root["initial"].error(
            "vessel_on_blocks", "needs a [vessel] and a dock with [blocks]; expected false"
        )
    if vessel is None:
        for index, phase in enumerate(phases):
            if any(c.quantity == "block_load_fraction" for c in phase.stop_when):
                raise root["phase"][index].error(
                    "stop_when", "block_load_fraction needs a [vessel]; expected another quantity"
                )
    return Scenario(
        name=root["name"],
        description=root["description"],
        source=Path(path),
        text=text,
        dock=dock,
        rho=environment["rho"],
        g=environment["g"],
        water_depth=water_depth,
        dock_motion=root["dock_motion"],
        mooring=mooring,
        damping_ratio=hydrodynamics["damping_ratio"],
        holes=holes,
        initial=initial,
        solver=solver,
        limits=limits,
        phases=phases,
        vessel=vessel,
        control=_control(root, resolver),
        girder_coupling=_girder_coupling(root, dock),
        vessel_hull_girder=root["girder"]["vessel"] if root["girder"] is not None else "flexible",
    )


def _girder_coupling(root: Record, dock: DockModel) -> str:
    record = root["girder"]
    if record is None:
        return "one_way" if dock.girder is not None else "none"
    coupling = record["coupling"]
    if coupling != "none" and dock.girder is None:
        raise record.error(
            "coupling", f"dock {dock.name} has no [girder] section; expected 'none'"
        )
    return coupling


def _control(root: Record, resolver: _Resolver) -> ControlSettings | None:
    record = root["control"]
    if record is None:
        return None
    kind = record["type"]
    values: dict[str, Any] = {
        key: record[key]
        for key in ("sample_time", "valve_rate", "command_dead_band")
    }
    if kind in ("modified_p", "pi", "trajectory"):
        if record["min_opening"] > record["max_opening"]:
            raise record.error("min_opening", "expected at most max_opening")
        for key in ("gain", "min_opening", "max_opening", "dead_band"):
            values[key] = record[key]
    if kind in ("modified_p", "pi"):
        values["mode"] = record["mode"]
        values["idle_flow"] = record["idle_flow"]
    if kind == "pi":
        values["integral_time"] = record["integral_time"]
    if kind == "trajectory":
        rate, table = record["draft_rate"], record["draft_table"]
        if (rate is None) == (not table):
            raise record.error(
                "draft_rate" if rate is not None else None,
                "expected exactly one of draft_rate (a planned rate of change of draft_mid) and "
                "draft_table (planned draughts at times)",
            )
        points = tuple((p["time"], p["draft"]) for p in table)
        for index in range(1, len(points)):
            if points[index][0] <= points[index - 1][0]:
                raise table[index].error("time", "expected times strictly increasing")
        values.update(
            draft_rate=rate,
            draft_table=points,
            draft_gain=record["draft_gain"],
            draft_integral_time=record["draft_integral_time"],
            mode="auto",
        )
    if kind == "schedule":
        values["steps"] = tuple(_step(step, resolver) for step in record["step"])
    return ControlSettings(kind, **values)


def _step(record: Record, resolver: _Resolver) -> ControlStep:
    triggers = [key for key in ("at", "after", "when") if record.given(key)]
    if len(triggers) > 1:
        raise record.error(
            triggers[1], f"and {triggers[0]} both given; expected one trigger (at, after or when)"
        )
    trigger, value, quantity, tank = "after", 0.0, None, None
    if triggers and triggers[0] in ("at", "after"):
        trigger, value = triggers[0], record[triggers[0]]
    elif triggers:
        when: Record = record["when"]
        quantity = when["quantity"]
        sides = [key for key in ("below", "above") if when.given(key)]
        if len(sides) != 1:
            raise when.error(None, "expected exactly one of below and above")
        trigger = sides[0]
        bound = (0.0, 1.0) if quantity == "tank_fill" else "any"
        value = validate(when[trigger], Quantity(SCHEDULE_QUANTITIES[quantity], bound), when.where,
                         trigger)
        tank = when["tank"]
        if quantity in _TANK_QUANTITIES:
            if tank is None:
                raise when.error("tank", f"missing; {quantity} needs the tank (a tank name)")
            try:
                names, _ = resolver.resolve("tank", tank)
            except UnitError as error:
                raise when.error("tank", str(error)) from None
            if len(names) != 1:
                raise when.error("tank", "selects several tanks; expected one tank name")
            tank = names[0]
        elif tank is not None:
            raise when.error("tank", f"is used only with {', '.join(_TANK_QUANTITIES)}")
    valves = _settings(record, ("valve_opening",), "valve", resolver)
    pumps = _settings(record, ("pump_speed",), "pump", resolver)
    if not valves and not pumps:
        raise record.error(None, "sets nothing; expected valve_opening and/or pump_speed")
    return ControlStep(
        record["name"],
        trigger,
        value,
        quantity,
        tank,
        MappingProxyType({name: entry.value for name, entry in valves.items()}),
        MappingProxyType({name: entry.value for name, entry in pumps.items()}),
    )


def _vessel(root: Record, directory: Path) -> VesselSettings | None:
    record = root["vessel"]
    if record is None:
        return None
    path = (directory / record["file"]).resolve()
    if not path.is_file():
        raise record.error(
            "file",
            f"no such file ({path}); expected the path of a vessel model file, relative to "
            "the scenario file",
        )
    model = load_vessel(path)
    x = record["x"]
    if x is None:
        if model.mooring is None or model.mooring.docked_origin is None:
            raise record.error(
                "x", "not given and the vessel file has no [mooring] docked_origin; expected "
                "the vessel origin's x in the dock frame (m)"
            )
        x = model.mooring.docked_origin[0]
    model = _vessel_condition(record, model)
    return VesselSettings(
        model, x, record["ropes"], tuple(record["damping_ratio"]), record["block_friction"]
    )


def _vessel_condition(record: Record, model: VesselModel) -> VesselModel:
    """The vessel model with the [vessel] mass and centre-of-gravity overrides applied."""
    keys = ("mass", "lcg", "tcg", "vcg")
    changes = {key: record[key] for key in keys if record[key] is not None}
    if not changes:
        return model
    (x0, y0, z0), (x1, y1, z1) = model.hull_spec.bounds
    for key, low, high in zip(("lcg", "tcg", "vcg"), (x0, y0, z0), (x1, y1, z1), strict=True):
        if key in changes and not low <= changes[key] <= high:
            raise record.error(
                key,
                f"expected a centre of gravity within vessel {model.name}'s hull extent "
                f"[{low:g}, {high:g}] m",
            )
    # The file's expected draught and trim describe its own condition, not this one.
    changes.update(expected_mean_draft=None, expected_trim_by_stern=None)
    condition = dataclasses.replace(model.docking_condition, **changes)
    return dataclasses.replace(model, docking_condition=condition)


def _table(root: Record, key: str, spec: Table, location: Location) -> Record:
    """The validated optional table, or its defaults when the file leaves it out."""
    record = root[key]
    return record if record is not None else validate({}, spec, location, key)


def _dock(root: Record, directory: Path) -> DockModel:
    if root["dock"] is None:
        return load_dock(reference_dock_path())
    path = (directory / root["dock"]).resolve()
    if not path.is_file():
        raise root.error(
            "dock",
            f"no such file ({path}); expected the path of a dock model file, relative to "
            "the scenario file",
        )
    return load_dock(path)


def _solver(record: Record) -> SolverSettings:
    return SolverSettings(
        record["output_interval"],
        record["relative_tolerance"],
        record["absolute_tolerance_scale"],
        record["max_step"],
        record["linear_solver"],
    )


def _holes(records: Sequence[Record], dock: DockModel) -> tuple[Hole, ...]:
    holes: list[Hole] = []
    if records and dock.network is None:
        raise records[0].error(
            "tank", f"dock {dock.name} has no [network]; expected a dock with a piping network"
        )
    taken: dict[str, str] = {}
    if dock.network is not None:
        taken = {n.name: f"a network node of dock {dock.name}" for n in dock.network.nodes}
        taken.update({k.name: f"a network link of dock {dock.name}" for k in dock.network.links})
    tank_nodes = {n.name for n in dock.network.nodes if n.type == "tank"} if dock.network else set()
    tanks = [t.name for t in dock.tanks]
    for item in records:
        name = item["name"]
        for used in (name, f"{name}.sea"):
            if used in taken:
                raise item.error(
                    "name",
                    f'"{used}" is already {taken[used]}; expected a name unused by the network '
                    '(a hole adds the link NAME and the node "NAME.sea")',
                )
        taken[name] = f"the name of {item.where.label}"
        taken[f"{name}.sea"] = f"the sea node of {item.where.label}"
        if item["tank"] not in tanks:
            raise item.error(
                "tank",
                f"is not a tank of dock {dock.name}{closest(item['tank'], tanks)}; expected a "
                "tank name",
            )
        if item["tank"] not in tank_nodes:
            raise item.error("tank", "has no tank node in the dock's [network]; expected one")
        position = item["position"]
        if position is not None:
            tank = dock.tank(item["tank"])
            size = max(abs(v) for box in (tank.x, tank.y, tank.z) for v in box) or 1.0
            if not all(
                low - 1e-9 * size <= p <= high + 1e-9 * size
                for p, (low, high) in zip(position, (tank.x, tank.y, tank.z), strict=True)
            ):
                raise item.error(
                    "position",
                    f'expected a point on or inside tank "{tank.name}" (x ∈ [{tank.x[0]:g}, '
                    f"{tank.x[1]:g}], y ∈ [{tank.y[0]:g}, {tank.y[1]:g}], z ∈ [{tank.z[0]:g}, "
                    f"{tank.z[1]:g}] m)",
                )
        holes.append(
            Hole(name, item["tank"], item["area"], item["discharge_coefficient"], position)
        )
    return tuple(holes)


def _initial(root: Record, dock: DockModel, resolver: _Resolver, limits: Limits) -> InitialState:
    record: Record = root["initial"]
    ballast, draft = record["ballast"], record["draft"]
    fixed = root["dock_motion"] == "fixed"
    if draft is None and (ballast == "level" or fixed):
        why = 'ballast = "level"' if ballast == "level" else 'dock_motion = "fixed"'
        raise record.error(
            "draft", f"missing; with {why} expected the draught (a positive length, m)"
        )
    if draft is not None and ballast == "volumes" and not fixed:
        raise record.error(
            "draft",
            'is used only with ballast = "level" or dock_motion = "fixed"; expected no draft '
            "(the draught follows from the tank volumes)",
        )
    depth = dock.hull_spec.depth
    if draft is not None and draft >= depth:
        raise record.error("draft", f"expected less than the hull's depth ({depth:g} m)")
    if fixed and record["heave"] != 0.0:
        raise record.error(
            "heave", 'with dock_motion = "fixed" the held draught is draft; expected heave = 0'
        )
    for key, limit, name in (
        ("heel", limits.capsize_heel, "capsize_heel"),
        ("trim", limits.capsize_trim, "capsize_trim"),
    ):
        if abs(record[key]) >= limit:
            raise record.error(key, f"expected |{key}| < [limits] {name} ({limit:g} deg)")
    volumes: dict[str, float] = {}
    if ballast == "level":
        for key in ("tank_volume", "tank_fill"):
            if record.given(key):
                raise record.error(
                    key, 'is used only with ballast = "volumes"; expected no such table'
                )
    else:
        volumes = {tank.name: 0.0 for tank in dock.tanks}
        for name, entry in _settings(
            record, ("tank_volume", "tank_fill"), "tank", resolver
        ).items():
            capacity = dock.tank(name).capacity
            if entry.where.path[-1] == "tank_fill":
                volumes[name] = entry.value * capacity
            elif entry.value > capacity * (1.0 + 1e-9):
                raise entry.where.error(
                    entry.key,
                    entry.raw,
                    f'tank "{name}": volume {entry.value:g} m³ exceeds its capacity '
                    f"{capacity:g} m³; expected at most the capacity",
                )
            else:
                volumes[name] = entry.value
    valves = {
        k: e.value for k, e in _settings(record, ("valve_opening",), "valve", resolver).items()
    }
    pumps = {k: e.value for k, e in _settings(record, ("pump_speed",), "pump", resolver).items()}
    return InitialState(
        ballast,
        draft,
        MappingProxyType(volumes),
        record["heel"],
        record["trim"],
        record["heave"],
        MappingProxyType(valves),
        MappingProxyType(pumps),
        record["vessel_on_blocks"],
    )


def _phases(records: Sequence[Record], resolver: _Resolver, limits: Limits) -> tuple[Phase, ...]:
    phases = []
    names: dict[str, Record] = {}
    for item in records:
        if item["name"] in names:
            raise item.error(
                "name",
                f"also names {names[item['name']].where.label}; expected unique phase names",
            )
        names[item["name"]] = item
        stops = []
        stop_record = item["stop_when"]
        if stop_record is not None:
            for quantity in stop_record.raw:
                value = stop_record[quantity]
                limit = {"heel": limits.capsize_heel, "trim": limits.capsize_trim}.get(quantity)
                if limit is not None and abs(value) >= limit:
                    raise stop_record.error(
                        quantity,
                        f"expected |{quantity}| < [limits] capsize_{quantity} ({limit:g} deg): "
                        "the run would end as capsized before the phase could stop",
                    )
                stops.append(StopCondition(quantity, value))
        actions = [_action(action, item, resolver) for action in item["action"]]
        actions.sort(key=lambda action: action.at)
        phases.append(Phase(item["name"], item["max_duration"], tuple(stops), tuple(actions)))
    return tuple(phases)


def _action(record: Record, phase: Record, resolver: _Resolver) -> Action:
    duration = phase["max_duration"]
    if record["at"] >= duration:
        raise record.error(
            "at",
            f"is not before the phase's max_duration ({duration:g} s); expected "
            "0 ≤ at < max_duration",
        )
    kind = record["set"]
    targets: tuple[str, ...] = ()
    if kind in _KIND_OF_SET:
        try:
            targets = resolver.resolve_all(_KIND_OF_SET[kind], record["targets"])
        except UnitError as error:
            raise record.error("targets", str(error)) from None
    value = record["value"]
    if kind == "crane_brake":
        value = value == "released"
    number = (1.0 if value else 0.0) if isinstance(value, bool) else float(value)
    return Action(record["at"], kind, targets, number)


__all__ = [
    "ACTION_KINDS",
    "ACTION_TABLE",
    "CONTROL_TABLE",
    "SCENARIO_SCHEMA",
    "SCHEDULE_QUANTITIES",
    "STOP_QUANTITIES",
    "Action",
    "ControlSettings",
    "ControlStep",
    "InitialState",
    "Limits",
    "ModelError",
    "Phase",
    "Scenario",
    "SolverSettings",
    "StopCondition",
    "VesselSettings",
    "load_scenario",
]
