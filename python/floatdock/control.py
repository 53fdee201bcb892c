"""Ballast controllers: sensors → controller → actuator commands (docs/physics.md §7).

Every controller, built-in or scripted, has one interface: a sample time, ``compute(sensors)
-> commands`` and ``sample(sensors)``, which is ``compute`` followed by the controller's
actuator limits (a rate limit on the valve commands and a command dead band). In Python the
sensors are a :class:`Sensors` snapshot and the commands :class:`Commands`, in the units of the
rest of the Python API: SI, **angles in degrees** (heel, trim, valve openings and commands;
drafts at the marks, tank volumes/levels/flows, pump states, block loads and the girder's
deflection in SI). Writing a controller needs nothing from ``floatdock._core``.

- The built-in controllers below (:class:`ModifiedPController`, :class:`PIController`,
  :class:`TrajectoryController`, :class:`ScheduleController`) are configured in the units of
  the scenario files (degrees, names) and build their C++ controller in ``bind(simulation,
  assembly)``; ``run_scenario`` installs it in the engine (``Simulation.set_controller``), so
  the integrator stops at the sample times inside C++, with no Python call per sample.
- A controller scripted in Python subclasses :class:`Controller` and overrides ``compute``
  (and, to learn the model's names and indices, ``bind``); it is called from Python at its
  sample times. The older form, a callable ``(time, outputs) -> {"valve_opening": {name:
  deg}, "pump_speed": {name: n}}`` (:data:`floatdock.simulation.ControllerFunction`), is still
  accepted.

The conversion is at this boundary: the engine's own interface (``floatdock._core.Controller``,
``ControllerSensors``, ``ControllerCommands``; what ``Simulation.controller_sensors()`` returns)
works in radians, and :meth:`Sensors.from_engine` / :meth:`Commands.to_engine` convert. A
subclass of ``floatdock._core.Controller`` itself is still run, in the engine's units.

See docs/control.md.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, TypedDict

import numpy as np

from floatdock import _core
from floatdock.errors import InputError

if TYPE_CHECKING:
    from floatdock.assembly import DockAssembly
    from floatdock.io.scenario import ControlSettings, ControlStep

#: Sensor quantities a schedule step can wait for whose values are angles (deg in the files).
ANGLE_QUANTITIES = ("heel", "trim", "abs_heel", "abs_trim")


def _degrees(values: Iterable[float]) -> np.ndarray:
    return np.degrees(np.asarray(values, dtype=float))


def _radians(values: Iterable[float]) -> list[float]:
    return [math.radians(float(v)) for v in values]


class _Limits(TypedDict):
    """The actuator limits of an engine controller (s, rad/s, rad)."""

    sample_time: float
    valve_rate: float
    valve_dead_band: float


class _Levelling(TypedDict):
    """The levelling law's parameters of an engine controller (rad/m, rad, m, indices)."""

    gain: float
    min_opening: float
    max_opening: float
    dead_band: float
    tank_valve: list[int]
    valve_count: int
    pump_count: int


class _LimitSettings(TypedDict):
    sample_time: float
    valve_rate: float
    command_dead_band: float


class _LevellingSettings(_LimitSettings):
    gain: float
    min_opening: float
    max_opening: float
    dead_band: float
    mode: str
    idle_flow: float


#: The per-element (tank, valve, pump, block, station) fields of :class:`Sensors`.
_ARRAYS = (
    "tank_x", "tank_y", "tank_volume", "tank_capacity", "tank_level", "tank_flow",
    "valve_opening", "valve_command", "pump_speed", "pump_flow", "block_force", "deflection",
)  # fmt: skip


def _empty() -> np.ndarray:
    return np.zeros(0)


@dataclass(frozen=True, eq=False)
class Sensors:
    """What a controller sees at a sample time, in the API's units (angles in degrees).

    Per tank, valve, pump and block in the model's order (``Simulation.tank_names``,
    ``valve_names``, ``pump_names``; the blocks in the dock file's order); the sequences are
    numpy arrays. Every field has a default (0, empty), so a law can be tried on a hand-made
    ``Sensors(heel=..., trim=..., tank_x=[...], ...)``.

    Attributes
    ----------
    time : float
        s.
    draft_mid, draft_aft, draft_fwd : float
        m, the draught marks (at x = L/2, aft, forward).
    heel, trim : float
        deg; heel + starboard down, trim + bow down.
    x_f, y_f : float
        m, the immersion error's reference point (the centre of the tanks' plan).
    tank_x, tank_y : ndarray
        m, the tanks' plan positions.
    tank_volume, tank_capacity : ndarray
        m³.
    tank_level : ndarray
        m, in the body frame.
    tank_flow : ndarray
        m³/s, + into the tank.
    valve_opening : ndarray
        deg, the effective openings (0 closed, 90 open).
    valve_command : ndarray
        deg, the current commands.
    pump_speed : ndarray
        Effective relative speeds.
    pump_flow : ndarray
        m³/s.
    pump_running : ndarray
        bool, effective speed > 0.
    block_force : ndarray
        N, the normal force per block.
    block_load_fraction : float
        The blocks' support / the vessel's weight.
    deflection : ndarray
        m, + up: the girder's deflection at its stations (empty without the girder).
    """

    time: float = 0.0
    draft_mid: float = 0.0
    draft_aft: float = 0.0
    draft_fwd: float = 0.0
    heel: float = 0.0
    trim: float = 0.0
    x_f: float = 0.0
    y_f: float = 0.0
    tank_x: np.ndarray = field(default_factory=_empty, repr=False)
    tank_y: np.ndarray = field(default_factory=_empty, repr=False)
    tank_volume: np.ndarray = field(default_factory=_empty, repr=False)
    tank_capacity: np.ndarray = field(default_factory=_empty, repr=False)
    tank_level: np.ndarray = field(default_factory=_empty, repr=False)
    tank_flow: np.ndarray = field(default_factory=_empty, repr=False)
    valve_opening: np.ndarray = field(default_factory=_empty, repr=False)
    valve_command: np.ndarray = field(default_factory=_empty, repr=False)
    pump_speed: np.ndarray = field(default_factory=_empty, repr=False)
    pump_flow: np.ndarray = field(default_factory=_empty, repr=False)
    pump_running: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=bool), repr=False)
    block_force: np.ndarray = field(default_factory=_empty, repr=False)
    block_load_fraction: float = 0.0
    deflection: np.ndarray = field(default_factory=_empty, repr=False)

    def __post_init__(self) -> None:
        for name in _ARRAYS:
            object.__setattr__(self, name, np.asarray(getattr(self, name), dtype=float))
        object.__setattr__(self, "pump_running", np.asarray(self.pump_running, dtype=bool))

    @classmethod
    def from_engine(cls, sensors: _core.ControllerSensors) -> Sensors:
        """The engine's sensors (radians) in the API's units."""
        return cls(
            time=sensors.time,
            draft_mid=sensors.draft_mid,
            draft_aft=sensors.draft_aft,
            draft_fwd=sensors.draft_fwd,
            heel=math.degrees(sensors.heel),
            trim=math.degrees(sensors.trim),
            x_f=sensors.x_f,
            y_f=sensors.y_f,
            tank_x=np.asarray(sensors.tank_x),
            tank_y=np.asarray(sensors.tank_y),
            tank_volume=np.asarray(sensors.tank_volume),
            tank_capacity=np.asarray(sensors.tank_capacity),
            tank_level=np.asarray(sensors.tank_level),
            tank_flow=np.asarray(sensors.tank_flow),
            valve_opening=_degrees(sensors.valve_opening),
            valve_command=_degrees(sensors.valve_command),
            pump_speed=np.asarray(sensors.pump_speed),
            pump_flow=np.asarray(sensors.pump_flow),
            pump_running=np.asarray(sensors.pump_running),
            block_force=np.asarray(sensors.block_force),
            block_load_fraction=sensors.block_load_fraction,
            deflection=np.asarray(sensors.deflection),
        )

    @classmethod
    def of(cls, simulation: _core.Simulation) -> Sensors:
        """The sensors of a simulation now (``Simulation.controller_sensors()``, converted)."""
        return cls.from_engine(simulation.controller_sensors())

    def to_engine(self) -> _core.ControllerSensors:
        """These sensors in the engine's units (radians)."""
        s = _core.ControllerSensors()
        s.time = self.time
        s.draft_mid, s.draft_aft, s.draft_fwd = self.draft_mid, self.draft_aft, self.draft_fwd
        s.heel, s.trim = math.radians(self.heel), math.radians(self.trim)
        s.x_f, s.y_f = self.x_f, self.y_f
        for name in _ARRAYS:
            setattr(s, name, getattr(self, name).tolist())
        s.valve_opening = _radians(self.valve_opening)
        s.valve_command = _radians(self.valve_command)
        s.pump_running = self.pump_running.tolist()
        s.block_load_fraction = self.block_load_fraction
        return s


@dataclass(frozen=True)
class Commands:
    """A controller's commands, in the API's units: valve openings in degrees, pump speeds.

    One entry per valve (``valve_opening``, deg, 0 closed … 90 open) and per pump
    (``pump_speed``, relative, 0 = off), in the model's order; NaN leaves that actuator
    unchanged, and an empty sequence (the default) commands none of them.
    """

    valve_opening: Sequence[float] = ()
    pump_speed: Sequence[float] = ()

    @classmethod
    def from_engine(cls, commands: _core.ControllerCommands) -> Commands:
        """The engine's commands (radians) in the API's units."""
        return cls(
            valve_opening=tuple(math.degrees(v) for v in commands.valve_opening),
            pump_speed=tuple(commands.pump_speed),
        )

    def to_engine(self) -> _core.ControllerCommands:
        """These commands in the engine's units (radians)."""
        return _core.ControllerCommands(
            valve_opening=_radians(self.valve_opening),
            pump_speed=[float(n) for n in self.pump_speed],
        )


def _engine_sensors(sensors: Sensors, who: str) -> _core.ControllerSensors:
    if not isinstance(sensors, Sensors):
        raise TypeError(
            f"{who}: expected floatdock.control.Sensors (degrees), got "
            f"{type(sensors).__name__}; convert the engine's with Sensors.from_engine"
        )
    return sensors.to_engine()


class _Engine(_core.Controller):
    """The engine-side face of a :class:`Controller`: converts at the boundary, then its law."""

    def __init__(self, owner: Controller, sample_time: float, rate: float, band: float) -> None:
        super().__init__(sample_time=sample_time, valve_rate=rate, valve_dead_band=band)
        self.owner = owner

    def compute(self, sensors: _core.ControllerSensors) -> _core.ControllerCommands:
        commands = self.owner.compute(Sensors.from_engine(sensors))
        if isinstance(commands, Commands):
            return commands.to_engine()
        raise TypeError(
            f"{type(self.owner).__name__}.compute returned {type(commands).__name__}; expected "
            "floatdock.control.Commands (valve openings in degrees). A controller in the "
            "engine's units (radians) subclasses floatdock._core.Controller instead"
        )


class Controller:
    """A controller scripted in Python: subclass it and override :meth:`compute`.

    ``compute(sensors: Sensors) -> Commands`` is the law, in the API's units (angles in
    degrees). ``bind(simulation, assembly)`` is called once before the first sample (the
    default does nothing): learn the names and indices of the tanks, valves and pumps there
    (``simulation.tank_names``, ``valve_names``, ``pump_names``). Keep any state as attributes.

    Parameters
    ----------
    sample_time
        s between samples.
    valve_rate
        deg/s: the largest change of a valve command per second since the previous sample;
        0 = no limit (the valves' own actuator speed still applies).
    valve_dead_band
        deg: valve command changes smaller than this are not made.
    """

    def __init__(
        self, *, sample_time: float, valve_rate: float = 0.0, valve_dead_band: float = 0.0
    ) -> None:
        if not (valve_rate >= 0.0 and valve_dead_band >= 0.0):
            raise InputError(
                f"valve_rate {valve_rate!r} deg/s, valve_dead_band {valve_dead_band!r} deg: "
                "expected both >= 0"
            )
        self._engine = _Engine(
            self, sample_time, math.radians(valve_rate), math.radians(valve_dead_band)
        )

    @property
    def sample_time(self) -> float:
        """The time between samples, s."""
        return self._engine.sample_time

    @sample_time.setter
    def sample_time(self, value: float) -> None:
        self._engine.sample_time = value

    @property
    def valve_rate(self) -> float:
        """The rate limit of the valve commands, deg/s (0: none)."""
        return math.degrees(self._engine.valve_rate)

    @property
    def valve_dead_band(self) -> float:
        """The smallest valve command change made, deg."""
        return math.degrees(self._engine.valve_dead_band)

    def bind(self, simulation: _core.Simulation, assembly: DockAssembly | None = None) -> None:
        """Learn the model (names, indices) before the first sample; the default does nothing."""

    def compute(self, sensors: Sensors) -> Commands:
        """The law: the commands for these sensors (override this)."""
        raise NotImplementedError(f"{type(self).__name__}: override compute(sensors)")

    def sample(self, sensors: Sensors) -> Commands:
        """:meth:`compute`, then the actuator limits: what a sample does."""
        return Commands.from_engine(
            self._engine.sample(_engine_sensors(sensors, type(self).__name__))
        )

    def sample_engine(self, sensors: _core.ControllerSensors) -> _core.ControllerCommands:
        """:meth:`sample` on the engine's sensors, giving the engine's commands (radians).

        What ``run_scenario`` calls at each sample time (the conversion is inside).
        """
        return self._engine.sample(sensors)

    def reset(self) -> None:
        """Forget the actuator limits' memory (the previous sample)."""
        self._engine.reset()


def tank_valves(simulation: _core.Simulation) -> list[int]:
    """Per tank of the simulation, the index of its valve ``<TANK>.valve`` (−1: none)."""
    index = {name: i for i, name in enumerate(simulation.valve_names)}
    return [index.get(f"{name}.valve", -1) for name in simulation.tank_names]


class BuiltInController:
    """What the built-in controllers share: the sample time and the actuator limits.

    Parameters
    ----------
    sample_time
        s between samples (the integrator stops there).
    valve_rate
        deg/s: the largest change of a valve command per second since the previous sample;
        0 = no limit (the valves' own actuator speed still applies).
    command_dead_band
        deg: valve command changes smaller than this are not made.
    """

    def __init__(
        self, *, sample_time: float = 10.0, valve_rate: float = 0.0, command_dead_band: float = 0.0
    ) -> None:
        if not sample_time > 0.0:
            raise InputError(f"sample_time {sample_time!r}: expected > 0 s")
        if not (valve_rate >= 0.0 and command_dead_band >= 0.0):
            raise InputError(
                f"valve_rate {valve_rate!r} deg/s, command_dead_band {command_dead_band!r} deg: "
                "expected both >= 0"
            )
        self.sample_time = float(sample_time)
        self.valve_rate = float(valve_rate)
        self.command_dead_band = float(command_dead_band)
        #: The C++ controller, built by :meth:`bind` (None before).
        self.engine: _core.Controller | None = None

    def _limits(self) -> _Limits:
        return {
            "sample_time": self.sample_time,
            "valve_rate": math.radians(self.valve_rate),
            "valve_dead_band": math.radians(self.command_dead_band),
        }

    def bind(self, simulation: _core.Simulation, assembly: DockAssembly | None = None) -> None:
        """Build the C++ controller for this simulation's tanks, valves and pumps."""
        raise NotImplementedError

    def compute(self, sensors: Sensors) -> Commands:
        """The law on these sensors (after :meth:`bind`), in the API's units (degrees)."""
        if self.engine is None:
            raise RuntimeError(f"{type(self).__name__}: call bind(simulation, assembly) first")
        return Commands.from_engine(
            self.engine.compute(_engine_sensors(sensors, type(self).__name__))
        )


class ModifiedPController(BuiltInController):
    """The modified P-controller of docs/physics.md §7 on the tank valves ``<TANK>.valve``.

    For tank i at plan position (x_i, y_i), the local immersion error is
    e_i = (x_i − x_f) sin θ − (y_i − y_f) sin φ. De-ballasting drains the deepest tanks
    fastest, θ_i = clip(θ_max − K_p max(e_max − e_i − δ, 0), θ_min, θ_max); ballasting mirrors
    it (the highest tanks fill fastest). The law is C++ (``_core.ModifiedPController``).

    Parameters
    ----------
    gain
        K_p, degrees of valve opening per metre of immersion error.
    min_opening, max_opening
        θ_min and θ_max, degrees.
    dead_band
        δ, m: immersion differences below it leave a valve fully open (no chatter).
    mode
        ``"deballasting"``, ``"ballasting"`` or ``"auto"`` (from the sign of the net tank flow;
        the valves are left alone while |Σ Q| ≤ ``idle_flow``).
    idle_flow
        m³/s, the automatic mode's idle threshold.
    sample_time, valve_rate, command_dead_band
        See :class:`BuiltInController`.
    """

    def __init__(
        self,
        *,
        gain: float = 1000.0,
        min_opening: float = 10.0,
        max_opening: float = 90.0,
        dead_band: float = 0.005,
        mode: str = "deballasting",
        idle_flow: float = 0.01,
        sample_time: float = 10.0,
        valve_rate: float = 0.0,
        command_dead_band: float = 0.0,
    ) -> None:
        super().__init__(
            sample_time=sample_time, valve_rate=valve_rate, command_dead_band=command_dead_band
        )
        if mode not in ("deballasting", "ballasting", "auto"):
            raise InputError(f"mode {mode!r}: expected 'deballasting', 'ballasting' or 'auto'")
        self.gain = float(gain)
        self.min_opening = float(min_opening)
        self.max_opening = float(max_opening)
        self.dead_band = float(dead_band)
        self.mode = mode
        self.idle_flow = float(idle_flow)

    @classmethod
    def from_settings(cls, settings: ControlSettings) -> ModifiedPController:
        """The controller of a scenario's ``[control]`` table."""
        return cls(**_levelling_settings(settings))

    def _levelling(self, simulation: _core.Simulation) -> _Levelling:
        tank_valve = tank_valves(simulation)
        if all(v < 0 for v in tank_valve):
            raise InputError(f"{type(self).__name__}: the dock has no '<TANK>.valve' tank valves")
        return {
            "gain": math.radians(self.gain),
            "min_opening": math.radians(self.min_opening),
            "max_opening": math.radians(self.max_opening),
            "dead_band": self.dead_band,
            "tank_valve": tank_valve,
            "valve_count": len(simulation.valve_names),
            "pump_count": len(simulation.pump_names),
        }

    def bind(self, simulation: _core.Simulation, assembly: DockAssembly | None = None) -> None:
        """Build the C++ controller on this simulation's tank valves."""
        self.engine = _core.ModifiedPController(
            **self._levelling(simulation),
            mode=self.mode,
            idle_flow=self.idle_flow,
            **self._limits(),
        )


class PIController(ModifiedPController):
    """The PI variant of the modified P-controller (C++ ``_core.PIController``).

    Adds per tank the integral of its signed immersion error about the tanks' mean (outside the
    dead band), with anti-windup, so that a lasting disturbance (a slow pump, the vessel's
    weight moving onto the blocks) leaves no lasting attitude error beyond the dead band; the
    integrals reset when the automatic mode changes direction. ``integral_time`` T_i (s): the
    integral term is K_p J_i / T_i. Other parameters as :class:`ModifiedPController`.
    """

    def __init__(self, *, integral_time: float = 300.0, **kwargs: float | str) -> None:
        super().__init__(**kwargs)  # type: ignore[arg-type]
        if not integral_time > 0.0:
            raise InputError(f"integral_time {integral_time!r}: expected > 0 s")
        self.integral_time = float(integral_time)

    @classmethod
    def from_settings(cls, settings: ControlSettings) -> PIController:
        """The controller of a scenario's ``[control]`` table."""
        return cls(integral_time=settings.integral_time, **_levelling_settings(settings))

    def bind(self, simulation: _core.Simulation, assembly: DockAssembly | None = None) -> None:
        """Build the C++ controller on this simulation's tank valves."""
        self.engine = _core.PIController(
            **self._levelling(simulation),
            integral_time=self.integral_time,
            mode=self.mode,
            idle_flow=self.idle_flow,
            **self._limits(),
        )


class TrajectoryController(ModifiedPController):
    """Target-draught trajectory: the mean draught follows a plan while the dock is levelled.

    The plan is ``draft_rate`` (m/s, signed: negative rises, i.e. de-ballasts) from the draught
    at the first sample, or ``draft_table`` ((s after the first sample, m) pairs, interpolated
    and held beyond its ends). All tank valves are throttled collectively by a ceiling from a PI
    law on how far the dock is ahead of the plan (``draft_gain`` deg/m, ``draft_integral_time``
    s); below it the modified P law levels the dock (C++ ``_core.TrajectoryController``). The
    direction (de-ballasting or ballasting) follows the plan's slope; ``mode`` is not used.
    """

    def __init__(
        self,
        *,
        draft_rate: float | None = None,
        draft_table: Sequence[tuple[float, float]] = (),
        draft_gain: float = 1000.0,
        draft_integral_time: float = 300.0,
        **kwargs: float | str,
    ) -> None:
        super().__init__(**kwargs)  # type: ignore[arg-type]
        if (draft_rate is None) == (not draft_table):
            raise InputError("TrajectoryController: expected either draft_rate or draft_table")
        self.draft_rate = draft_rate
        self.draft_table = tuple((float(t), float(d)) for t, d in draft_table)
        self.draft_gain = float(draft_gain)
        self.draft_integral_time = float(draft_integral_time)

    @classmethod
    def from_settings(cls, settings: ControlSettings) -> TrajectoryController:
        """The controller of a scenario's ``[control]`` table."""
        return cls(
            draft_rate=settings.draft_rate,
            draft_table=settings.draft_table,
            draft_gain=settings.draft_gain,
            draft_integral_time=settings.draft_integral_time,
            **_levelling_settings(settings),
        )

    def bind(self, simulation: _core.Simulation, assembly: DockAssembly | None = None) -> None:
        """Build the C++ controller on this simulation's tank valves."""
        self.engine = _core.TrajectoryController(
            **self._levelling(simulation),
            times=[t for t, _ in self.draft_table],
            drafts=[d for _, d in self.draft_table],
            rate=self.draft_rate or 0.0,
            draft_gain=math.radians(self.draft_gain),
            integral_time=self.draft_integral_time,
            **self._limits(),
        )

    def reference_draft(self, time: float) -> float:
        """The planned draught at a time (m; NaN before the first sample)."""
        if not isinstance(self.engine, _core.TrajectoryController):
            raise RuntimeError("TrajectoryController: call bind(simulation, assembly) first")
        return self.engine.reference_draft(time)


class ScheduleController(BuiltInController):
    """A dock master's written procedure: steps fired in order by their triggers.

    ``steps`` are :class:`floatdock.io.scenario.ControlStep` (a scenario's ``[[control.step]]``):
    each a trigger (``at`` s after the start, ``after`` s after the previous step, or a sensor
    quantity ``below`` / ``above`` a value, angles in degrees) and the valve openings (deg) and
    pump speeds it sets, by name (C++ ``_core.ScheduleController``).
    """

    def __init__(self, steps: Sequence[ControlStep], **kwargs: float) -> None:
        super().__init__(**kwargs)
        if not steps:
            raise InputError("ScheduleController: expected at least one step")
        self.steps = tuple(steps)

    @classmethod
    def from_settings(cls, settings: ControlSettings) -> ScheduleController:
        """The controller of a scenario's ``[control]`` table."""
        return cls(settings.steps, **_limit_settings(settings))

    def bind(self, simulation: _core.Simulation, assembly: DockAssembly | None = None) -> None:
        """Build the C++ schedule on this simulation's valve, pump and tank indices."""
        valves = {name: i for i, name in enumerate(simulation.valve_names)}
        pumps = {name: i for i, name in enumerate(simulation.pump_names)}
        tanks = {name: i for i, name in enumerate(simulation.tank_names)}
        steps = []
        for k, step in enumerate(self.steps):
            label = step.name or f"step {k + 1}"
            for names, known, what in (
                (step.valve_opening, valves, "valve"),
                (step.pump_speed, pumps, "pump"),
            ):
                unknown = [n for n in names if n not in known]
                if unknown:
                    raise InputError(f"ScheduleController {label}: no {what} {unknown[0]!r}")
            if step.tank is not None and step.tank not in tanks:
                raise InputError(f"ScheduleController {label}: no tank {step.tank!r}")
            value = step.value
            if step.trigger in ("below", "above") and step.quantity in ANGLE_QUANTITIES:
                value = math.radians(value)
            steps.append(
                _core.ScheduleStep(
                    name=step.name,
                    trigger=step.trigger,
                    value=value,
                    quantity=step.quantity or "draft_mid",
                    tank=tanks[step.tank] if step.tank is not None else -1,
                    valves=[valves[n] for n in step.valve_opening],
                    valve_openings=[math.radians(v) for v in step.valve_opening.values()],
                    pumps=[pumps[n] for n in step.pump_speed],
                    pump_speeds=list(step.pump_speed.values()),
                )
            )
        self.engine = _core.ScheduleController(
            steps,
            valve_count=len(valves),
            pump_count=len(pumps),
            **self._limits(),
        )


def _limit_settings(settings: ControlSettings) -> _LimitSettings:
    return {
        "sample_time": settings.sample_time,
        "valve_rate": settings.valve_rate,
        "command_dead_band": settings.command_dead_band,
    }


def _levelling_settings(settings: ControlSettings) -> _LevellingSettings:
    return {
        "gain": settings.gain,
        "min_opening": settings.min_opening,
        "max_opening": settings.max_opening,
        "dead_band": settings.dead_band,
        "mode": settings.mode,
        "idle_flow": settings.idle_flow,
        **_limit_settings(settings),
    }


#: The built-in controller of each ``[control]`` type.
CONTROLLER_TYPES: Mapping[str, type[BuiltInController]] = {
    "modified_p": ModifiedPController,
    "pi": PIController,
    "trajectory": TrajectoryController,
    "schedule": ScheduleController,
}


def controller_from_settings(settings: ControlSettings) -> BuiltInController:
    """The built-in controller a scenario's ``[control]`` table asks for."""
    cls = CONTROLLER_TYPES.get(settings.type)
    if cls is None:
        expected = ", ".join(f"'{t}'" for t in CONTROLLER_TYPES)
        raise InputError(f"[control] type {settings.type!r}: expected one of {expected}")
    return cls.from_settings(settings)  # type: ignore[attr-defined]


__all__ = [
    "CONTROLLER_TYPES",
    "BuiltInController",
    "Commands",
    "Controller",
    "ModifiedPController",
    "PIController",
    "ScheduleController",
    "Sensors",
    "TrajectoryController",
    "controller_from_settings",
    "tank_valves",
]
