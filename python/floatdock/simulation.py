"""Running scenarios: the phases, actions and controllers on the engine, and ``simulate``.

The physics is C++ (``floatdock._core.CoupledModel`` and ``Simulation``: the coupled IDA DAE of
docs/architecture.md). The engine's model of the dock and its initial state are built by
:mod:`floatdock.assembly` (:func:`floatdock.assembly.build_simulation`); this module runs the
scenario's phases and actions on the engine's step API, with its controller (built-in, in the
engine, or scripted in Python, called from here), and returns the results as the
``xarray.Dataset`` of docs/api_contract.md (:mod:`floatdock.results`). The run's outcome is a
:class:`floatdock.status.RunStatus`.

Python loops over the scenario's actions and over progress chunks of many output intervals,
never over time steps: the integration and the output recording are C++.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any, TypeAlias

from floatdock import _core
from floatdock import assembly as _assembly
from floatdock.assembly import DockAssembly, build_simulation
from floatdock.control import BuiltInController, controller_from_settings
from floatdock.control import Controller as ScriptedController
from floatdock.errors import InputError
from floatdock.io.scenario import Scenario
from floatdock.status import RunStatus

# --- running a scenario ------------------------------------------------------------------------

#: A scripted controller in its dictionary form: called every ``sample_time`` seconds with the
#: time (s) and the current outputs (a dict in the API's units, angles in degrees, see
#: ``Simulation.current_outputs``); returns commands ``{"valve_opening": {name: deg},
#: "pump_speed": {name: n}}`` (either key optional) or None.
ControllerFunction: TypeAlias = Callable[
    [float, Mapping[str, Any]], Mapping[str, Mapping[str, float]] | None
]

#: What ``run_scenario`` and ``simulate`` take as a controller: a built-in one of
#: :mod:`floatdock.control` (run inside the engine), a :class:`floatdock.control.Controller`
#: subclass (scripted in Python, in the API's units), a :data:`ControllerFunction`, or one of
#: the engine's own ``floatdock._core`` controllers (its units: radians).
AnyController: TypeAlias = (
    BuiltInController | ScriptedController | ControllerFunction | _core.Controller
)


def _apply_action(sim: _core.Simulation, action: Any) -> None:
    kind = action.set
    if kind == "valve_opening":
        for name in action.targets:
            sim.set_valve_command(name, action.value)
    elif kind == "pump_speed":
        for name in action.targets:
            sim.set_pump_speed(name, action.value)
    elif kind == "pump_failed":
        for name in action.targets:
            sim.set_pump_failed(name, bool(action.value))
    elif kind == "valve_stuck":
        for name in action.targets:
            sim.set_valve_stuck(name, True, action.value)
    elif kind == "power_loss":
        sim.set_power_loss(bool(action.value))
    elif kind == "hole_area":
        for name in action.targets:
            sim.set_orifice_area(name, action.value)
    elif kind == "crane_target":
        for name in action.targets:
            sim.set_crane_target(name, action.value)
    elif kind == "crane_brake":
        for name in action.targets:
            sim.set_crane_brake(name, bool(action.value))
    else:  # pragma: no cover - the loader validates `set`
        raise InputError(f"action: unknown set {kind!r}")


def _call_scripted(sim: _core.Simulation, controller: Any) -> None:
    """One sample of a controller scripted in Python, on the sensors or the outputs.

    A :class:`floatdock.control.Controller` sees the sensors in the API's units (its
    ``sample_engine`` converts); a subclass of the engine's ``_core.Controller``, the engine's.
    """
    if isinstance(controller, ScriptedController):
        sim.apply_controller_commands(controller.sample_engine(sim.controller_sensors()))
        return
    if isinstance(controller, _core.Controller):
        sim.apply_controller_commands(controller.sample(sim.controller_sensors()))
        return
    commands = controller(sim.time, sim.current_outputs())
    if not commands:
        return
    for name, opening in commands.get("valve_opening", {}).items():
        sim.set_valve_command(name, float(opening))
    for name, speed in commands.get("pump_speed", {}).items():
        sim.set_pump_speed(name, float(speed))


#: The engine's terminal statuses.
TERMINAL = (
    RunStatus.dock_sank,
    RunStatus.capsized,
    RunStatus.solver_failure,
    RunStatus.vessel_slid_off_blocks,
)

#: The C++ controllers that run inside the engine (Simulation.set_controller).
BUILT_IN_ENGINES = (
    _core.ModifiedPController,
    _core.PIController,
    _core.TrajectoryController,
    _core.ScheduleController,
)

#: Simulated seconds between progress-bar updates (rounded to whole output intervals).
PROGRESS_CHUNK = 600.0


def _time_tolerance(t: float) -> float:
    return 1e-9 * max(1.0, abs(t))


@dataclass
class PhaseRecord:
    """How a phase went: its name, start and end times (s) and why it ended."""

    name: str
    start: float
    end: float
    reason: str  # "stop_condition", "max_duration" or a terminal status


def restore_simulation(
    scenario: Scenario, saved: _core.SavedState, controller: Any = None
) -> tuple[_core.Simulation, DockAssembly]:
    """A new simulation of ``scenario`` continued from ``saved`` (``Simulation.save``).

    The digital twin's restart: the engine simulation of the scenario (build_simulation) with
    its built-in controller — ``controller`` or else the scenario's ``[control]`` one, bound to
    it — set before ``restore``, which then restores the controller's state too. Continued
    with the same commands and phases, it repeats the saved run bit for bit from a save taken
    where that run restarted IDA (docs/simulation.md, "Saving and restoring"). A controller
    scripted in Python keeps its state in Python: call it as before (it is not set here). The
    step API holds no other Python-side state: phases and actions are the caller's.
    """
    sim, assembly, _ = build_simulation(scenario)
    if controller is None and scenario.control is not None:
        controller = controller_from_settings(scenario.control)
    engine = controller if isinstance(controller, BUILT_IN_ENGINES) else None
    if engine is None and controller is not None and hasattr(controller, "engine"):
        controller.bind(sim, assembly)
        engine = controller.engine
    if engine is not None:
        sim.set_controller(engine)
    sim.restore(saved)
    return sim, assembly


def run_scenario(
    scenario: Scenario,
    *,
    controller: AnyController | None = None,
    sample_time: float | None = None,
    progress: bool = False,
) -> tuple[_core.Simulation, DockAssembly, list[PhaseRecord], RunStatus, str]:
    """Run every phase of a scenario; returns (simulation, assembly, phases, status, message).

    Status is ``completed`` when every phase ended by its stop condition or its time limit,
    else the terminal status of the engine (``dock_sank``, ``capsized``, ``solver_failure``) or
    ``vessel_slid_off_blocks`` (:class:`floatdock.safety.SlideCheck`, checked by the engine at
    every output time: the run ends at the first output time at which the vessel is off the
    blocks). An exception of the engine during the
    integration ends the run as ``solver_failure`` with its message; the data up to then is kept.

    The controller is ``controller`` or else the scenario's ``[control]`` one. A built-in
    controller (:mod:`floatdock.control`) runs inside the engine (``Simulation.set_controller``):
    the integrator stops at its sample times in C++. Any other is scripted: called from here at
    its sample times (multiples of ``sample_time`` — default its ``sample_time`` attribute, else
    the output interval), at each phase start and after the actions due, which come first.

    The status returned is a :class:`floatdock.RunStatus` (a ``str`` enum: it equals its string).
    """
    sim, assembly, _ = build_simulation(scenario)
    interval = scenario.solver.output_interval
    if controller is None and scenario.control is not None:
        controller = controller_from_settings(scenario.control)
    if controller is not None and hasattr(controller, "bind"):
        controller.bind(sim, assembly)
    engine = getattr(controller, "engine", None)
    if isinstance(controller, BUILT_IN_ENGINES):
        engine = controller  # a built-in C++ controller built by hand
    scripted, sample = None, None
    if engine is not None:
        if sample_time is not None:
            engine.sample_time = sample_time
        sim.set_controller(engine)
    elif controller is not None:
        scripted = controller
        sample = sample_time or getattr(controller, "sample_time", None) or interval
    bar = _progress_bar(scenario, progress)
    phases: list[PhaseRecord] = []
    status, message = "completed", ""
    if sim.status != "running":
        status, message = sim.status, sim.message
    # Progress chunks end on the output grid (multiples of the output interval from t = 0);
    # a scripted controller's chunks are its sample times.
    if sample is not None:
        chunk = sample
    else:
        chunk = interval * max(1, round(PROGRESS_CHUNK / interval))
    for phase in scenario.phases if status == "completed" else ():
        start = sim.time
        sim.set_stop_conditions([(c.quantity, c.value) for c in phase.stop_when])
        end = start + phase.max_duration
        pending = list(phase.actions)
        reason = "max_duration"
        while True:
            while pending and start + pending[0].at <= sim.time + _time_tolerance(sim.time):
                _apply_action(sim, pending.pop(0))
            if scripted is not None:
                _call_scripted(sim, scripted)
            target = min(end, (math.floor(sim.time / chunk + 1e-9) + 1) * chunk)
            if pending:
                target = min(target, start + pending[0].at)
            try:
                result = sim.run_until(target, record_end=False)
            except (RuntimeError, ValueError) as error:  # the engine's error is a result
                status, reason = "solver_failure", "solver_failure"
                message = f"engine error at t = {sim.time:.6g} s: {error}"
                break
            if bar is not None:
                bar.update(sim.time - bar.n)
            if result["status"] in TERMINAL:
                status, message, reason = result["status"], result["message"], result["status"]
                break
            if result["status"] == "stop_condition":
                reason = "stop_condition"
                break
            if sim.time >= end - _time_tolerance(end):
                break
        phases.append(PhaseRecord(phase.name, start, sim.time, reason))
        if status != "completed":
            break
    if status == "completed":
        sim.record_now()  # the final state, when it is not an output time already
    if bar is not None:
        bar.close()
    return sim, assembly, phases, RunStatus(status), message


def _progress_bar(scenario: Scenario, progress: bool) -> Any:
    if not progress:
        return None
    from tqdm import tqdm

    total = sum(p.max_duration for p in scenario.phases)
    return tqdm(
        total=total,
        unit="s",
        desc=scenario.name,
        leave=False,
        bar_format="{l_bar}{bar}| {n:.0f}/{total:.0f} s simulated [{elapsed}<{remaining}]",
    )


def simulate(
    scenario: Scenario,
    controller: AnyController | None = None,
    progress: bool = True,
    *,
    sample_time: float | None = None,
) -> Any:
    """Run a scenario and return its results as an ``xarray.Dataset`` (docs/api_contract.md).

    Parameters
    ----------
    scenario
        ``floatdock.load_scenario(path)``.
    controller
        Optional controller replacing the scenario's ``[control]``: a built-in one of
        :mod:`floatdock.control` (run inside the engine), a :class:`floatdock.control.Controller`
        subclass or a callable (see :data:`ControllerFunction`), called every ``sample_time``
        seconds (default: its ``sample_time`` attribute, else the output interval); sensors and
        commands in the API's units (angles in degrees).
    progress
        Show a progress bar over simulated time (tqdm).
    sample_time
        The controller's sample time (s); default its ``sample_time`` attribute, else the
        output interval.

    Returns
    -------
    xarray.Dataset
        Coordinates time (s), tank, valve, pump, line, link; variables as docs/api_contract.md;
        attributes status, message, floatdock_version, the scenario text, conventions, the phases
        and the water-balance check. A run that ends badly still returns everything up to its end.
    """
    from floatdock.results import results_dataset

    sim, _assembly, phases, status, message = run_scenario(
        scenario, controller=controller, sample_time=sample_time, progress=progress
    )
    return results_dataset(sim, scenario, phases, status, message)


def __getattr__(name: str) -> object:
    """The assembly's names, which moved to :mod:`floatdock.assembly`, with a warning."""
    if name in _assembly.__all__:
        import warnings

        warnings.warn(
            f"floatdock.simulation.{name} moved to floatdock.assembly.{name}",
            DeprecationWarning,
            stacklevel=2,
        )
        return getattr(_assembly, name)
    raise AttributeError(f"module 'floatdock.simulation' has no attribute {name!r}")


__all__ = [
    "AnyController",
    "ControllerFunction",
    "PhaseRecord",
    "restore_simulation",
    "run_scenario",
    "simulate",
]
