"""floatdock.control and the [control] table: the controller interface through Python.

The C++ laws through the bindings (hand-computed, in the engine's radians), the sensors the
engine builds from its outputs and their conversion to the API's degrees, a controller scripted
in Python (a subclass of ``floatdock.control.Controller``, sensors and commands in degrees)
called at its sample times, the built-in controllers run inside the engine (samples exactly at
the schedule's times), the two paths giving the same run, and the [control] table's keys and
errors.
"""

from __future__ import annotations

import dataclasses
import math
import pickle
from pathlib import Path

import numpy as np
import pytest

import floatdock as fd
from floatdock import _core
from floatdock.control import (
    Commands,
    Controller,
    ModifiedPController,
    PIController,
    ScheduleController,
    Sensors,
    TrajectoryController,
    controller_from_settings,
    tank_valves,
)
from floatdock.io.scenario import ControlSettings, ControlStep

SCENARIOS = Path(__file__).resolve().parents[2] / "data" / "scenarios"
DOCK = SCENARIOS.parent / "docks" / "fd150.toml"


def _sensors(heel: float, trim: float) -> _core.ControllerSensors:
    s = _core.ControllerSensors()
    s.heel, s.trim = heel, trim
    s.x_f, s.y_f = 50.0, 0.0
    s.tank_x = [0.0, 0.0, 100.0, 100.0]
    s.tank_y = [10.0, -10.0, 10.0, -10.0]
    return s


def _short(name: str, duration: float) -> fd.Scenario:
    """A shipped scenario cut to its first ``duration`` seconds."""
    scenario = fd.load_scenario(SCENARIOS / name)
    phase = dataclasses.replace(scenario.phases[0], max_duration=duration)
    return dataclasses.replace(scenario, phases=(phase,))


def test_core_law_by_hand() -> None:
    c = _core.ModifiedPController(
        gain=1.0,
        min_opening=0.1,
        max_opening=1.5,
        dead_band=0.0,
        mode="deballasting",
        tank_valve=[0, 1, 2, 3],
        valve_count=5,
        pump_count=1,
    )
    cmd = c.compute(_sensors(0.0, 0.002))
    d = 100.0 * math.sin(0.002)  # e_fwd − e_aft
    assert cmd.valve_opening[:4] == pytest.approx([1.5 - d, 1.5 - d, 1.5, 1.5], abs=1e-12)
    assert math.isnan(cmd.valve_opening[4]) and math.isnan(cmd.pump_speed[0])
    e = _core.immersion_errors(_sensors(0.01, 0.0))
    assert e == pytest.approx(
        [-10 * math.sin(0.01), 10 * math.sin(0.01), -10 * math.sin(0.01), 10 * math.sin(0.01)]
    )
    # The actuator limits: a 0.15 rad/s limit over 1 s cuts the aft tanks' step of −d ≈ −0.2.
    s = _sensors(0.0, 0.002)
    s.valve_command = [1.5] * 5
    limited = _core.limit_commands(cmd, s, valve_rate=0.15, valve_dead_band=0.0, dt=1.0)
    assert limited.valve_opening[0] == pytest.approx(1.35, abs=1e-12)
    assert limited.valve_opening[2] == 1.5


def test_core_rejects_bad_parameters() -> None:
    common = {"min_opening": 0.0, "max_opening": 1.0, "dead_band": 0.0, "tank_valve": [0]}
    with pytest.raises(fd.InputError, match="mode"):
        _core.ModifiedPController(gain=1.0, mode="sideways", valve_count=1, **common)
    with pytest.raises(fd.InputError, match="gain"):
        _core.ModifiedPController(gain=-1.0, mode="ballasting", valve_count=1, **common)
    with pytest.raises(fd.InputError, match="integral_time"):
        _core.PIController(gain=1.0, integral_time=0.0, mode="auto", valve_count=1, **common)
    with pytest.raises(fd.InputError, match="sample_time"):
        _core.ModifiedPController(
            gain=1.0, mode="auto", valve_count=1, sample_time=-1.0, **common
        )
    with pytest.raises(fd.InputError, match="trigger"):
        _core.ScheduleStep(trigger="sometime")


def test_control_table_is_read() -> None:
    scenario = fd.load_scenario(SCENARIOS / "deballasting_auto_ideal.toml")
    c = scenario.control
    assert c is not None
    assert (c.type, c.sample_time, c.gain, c.min_opening, c.max_opening, c.dead_band, c.mode) == (
        "modified_p",
        10.0,
        1000.0,
        10.0,
        90.0,
        0.005,
        "deballasting",
    )
    assert fd.load_scenario(SCENARIOS / "deballasting.toml").control is None
    controller = controller_from_settings(c)
    assert isinstance(controller, ModifiedPController)
    assert controller.sample_time == 10.0


def _scenario_with(tmp_path: Path, control: str, base: str = "deballasting.toml") -> Path:
    text = (SCENARIOS / base).read_text()
    text = text.replace('dock = "../docks/fd150.toml"', f'dock = "{DOCK}"')
    path = tmp_path / "scenario.toml"
    path.write_text(text.replace("[[phase]]", control + "\n[[phase]]", 1))
    return path


def test_control_table_keys_of_each_type(tmp_path: Path) -> None:
    pi = fd.load_scenario(
        _scenario_with(
            tmp_path,
            '[control]\ntype = "pi"\nmode = "auto"\nintegral_time = "2 min"\n'
            'valve_rate = "0.5 deg/s"\ncommand_dead_band = "1 deg"',
        )
    ).control
    assert (pi.type, pi.mode, pi.integral_time, pi.valve_rate, pi.command_dead_band) == (
        "pi",
        "auto",
        120.0,
        0.5,
        1.0,
    )
    assert isinstance(controller_from_settings(pi), PIController)
    rate = fd.load_scenario(
        _scenario_with(tmp_path, '[control]\ntype = "trajectory"\ndraft_rate = "-6 cm/min"')
    ).control
    assert rate.draft_rate == pytest.approx(-0.001) and rate.draft_table == ()
    table = fd.load_scenario(
        _scenario_with(
            tmp_path,
            '[control]\ntype = "trajectory"\ndraft_table = [{ time = "0 s", draft = "13 m" }, '
            '{ time = "2 h", draft = "2.7 m" }]',
        )
    ).control
    assert table.draft_table == ((0.0, 13.0), (7200.0, 2.7)) and table.draft_rate is None
    assert isinstance(controller_from_settings(table), TrajectoryController)


def test_schedule_steps_are_read(tmp_path: Path) -> None:
    steps = (
        '[control]\ntype = "schedule"\nsample_time = "15 s"\n'
        '[[control.step]]\nname = "start"\nat = "0 s"\n'
        'valve_opening = { tank_valves = "90 deg", "P1C.valve" = "45 deg" }\n'
        "pump_speed = { pumps = 1.0 }\n"
        "[[control.step]]\n"
        'when = { quantity = "abs_heel", above = "0.5 deg" }\n'
        'pump_speed = { "AP.pump" = 0.0 }\n'
        "[[control.step]]\n"
        'when = { quantity = "tank_fill", tank = "P1C", below = 0.05 }\n'
        'valve_opening = { "P1C.valve" = "0 deg" }\n'
        '[[control.step]]\nafter = "10 min"\npump_speed = { "AP.pump" = 1.0 }\n'
    )
    control = fd.load_scenario(_scenario_with(tmp_path, steps)).control
    assert control.type == "schedule" and control.sample_time == 15.0
    start, heel, empty, restart = control.steps
    assert (start.name, start.trigger, start.value) == ("start", "at", 0.0)
    assert len(start.valve_opening) == 32 and start.valve_opening["P1C.valve"] == 45.0
    assert start.valve_opening["P1P.valve"] == 90.0 and len(start.pump_speed) == 4
    assert (heel.trigger, heel.quantity, heel.value, heel.tank) == ("above", "abs_heel", 0.5, None)
    assert (empty.trigger, empty.quantity, empty.tank, empty.value) == (
        "below",
        "tank_fill",
        "P1C",
        0.05,
    )
    assert (restart.trigger, restart.value, dict(restart.pump_speed)) == (
        "after",
        600.0,
        {"AP.pump": 1.0},
    )
    assert isinstance(controller_from_settings(control), ScheduleController)


@pytest.mark.parametrize(
    ("control", "match"),
    [
        ('[control]\ntype = "modified_p"\nmin_opening = "95 deg"', "min_opening"),
        ('[control]\ntype = "bang_bang"', "type"),
        ('[control]\ntype = "modified_p"\nintegral_time = "1 min"', 'belongs to type = "pi"'),
        ('[control]\ntype = "trajectory"', "exactly one of draft_rate"),
        (
            '[control]\ntype = "trajectory"\ndraft_rate = "-1 cm/min"\n'
            'draft_table = [{ time = "0 s", draft = "3 m" }, { time = "1 h", draft = "4 m" }]',
            "exactly one of draft_rate",
        ),
        (
            '[control]\ntype = "trajectory"\ndraft_table = [{ time = "1 h", draft = "3 m" }, '
            '{ time = "1 h", draft = "4 m" }]',
            "strictly increasing",
        ),
        ('[control]\ntype = "schedule"', "step"),
        ('[control]\ntype = "schedule"\n[[control.step]]\nat = "0 s"', "sets nothing"),
        (
            '[control]\ntype = "schedule"\n[[control.step]]\nat = "0 s"\nafter = "1 s"\n'
            "pump_speed = { pumps = 1.0 }",
            "one trigger",
        ),
        (
            '[control]\ntype = "schedule"\n[[control.step]]\n'
            'when = { quantity = "tank_fill", below = 0.1 }\npump_speed = { pumps = 1.0 }',
            "needs the tank",
        ),
        (
            '[control]\ntype = "schedule"\n[[control.step]]\n'
            'when = { quantity = "draft_mid", below = "2 deg" }\npump_speed = { pumps = 1.0 }',
            "below",
        ),
        (
            '[control]\ntype = "schedule"\n[[control.step]]\n'
            'when = { quantity = "draft_mid", below = "2 m", above = "1 m" }\n'
            "pump_speed = { pumps = 1.0 }",
            "exactly one of below and above",
        ),
        (
            '[control]\ntype = "schedule"\n[[control.step]]\nat = "0 s"\n'
            'valve_opening = { "P1C.pipe" = "90 deg" }',
            "P1C.pipe",
        ),
    ],
)
def test_control_table_errors(tmp_path: Path, control: str, match: str) -> None:
    with pytest.raises(fd.InputError, match=match) as error:
        fd.load_scenario(_scenario_with(tmp_path, control))
    assert "scenario.toml" in str(error.value)  # names the file


def test_sensors_are_the_outputs_in_si() -> None:
    scenario = fd.load_scenario(SCENARIOS / "deballasting_slow_pump_auto.toml")
    sim, assembly, _ = fd.build_simulation(scenario)
    sim.set_pump_speed("AP.pump", 0.7)
    s = sim.controller_sensors()
    o = sim.current_outputs()
    assert s.time == sim.time == 0.0
    assert s.heel == pytest.approx(math.radians(o["dock_heel"]), abs=1e-15)
    assert s.trim == pytest.approx(math.radians(o["dock_trim"]), abs=1e-15)
    assert (s.draft_mid, s.draft_aft, s.draft_fwd) == (
        o["dock_draft_mid"],
        o["dock_draft_aft"],
        o["dock_draft_fwd"],
    )
    tanks = assembly.tanks.tanks
    np.testing.assert_array_equal(s.tank_x, [float(t.centroid[0]) for t in tanks])
    np.testing.assert_array_equal(s.tank_y, [float(t.centroid[1]) for t in tanks])
    np.testing.assert_array_equal(s.tank_capacity, [t.capacity for t in tanks])
    assert s.x_f == pytest.approx(np.mean(s.tank_x)) and s.y_f == pytest.approx(np.mean(s.tank_y))
    for name in ("tank_volume", "tank_level", "tank_flow", "pump_speed", "pump_flow"):
        np.testing.assert_array_equal(getattr(s, name), o[name], err_msg=name)
    np.testing.assert_allclose(np.degrees(s.valve_command), o["valve_command"], rtol=1e-15)
    assert s.pump_running == [n > 0.0 for n in o["pump_speed"]]
    assert s.block_force == [] and s.block_load_fraction == 0.0  # no vessel
    # The girder's deflection at its stations (FD150 has a [girder]: one-way coupling), as
    # recorded at t = 0 (the pump speed does not load the girder).
    record = sim.record()
    assert len(s.deflection) == record["deflection"].shape[1] > 10
    np.testing.assert_allclose(s.deflection, record["deflection"][0], rtol=0, atol=1e-12)


def test_sensors_in_the_api_units() -> None:
    """Sensors.of(simulation): the engine's sensors with the angles in degrees, and back."""
    scenario = fd.load_scenario(SCENARIOS / "deballasting_slow_pump_auto.toml")
    sim, _, _ = fd.build_simulation(scenario)
    sim.set_valve_command("P1C.valve", 45.0)
    sim.advance(20.0)
    engine, sensors = sim.controller_sensors(), Sensors.of(sim)
    o = sim.current_outputs()
    assert sensors.time == engine.time == sim.time
    assert sensors.heel == pytest.approx(o["dock_heel"], rel=1e-14, abs=1e-15)
    assert sensors.trim == pytest.approx(o["dock_trim"], rel=1e-14, abs=1e-15)
    assert sensors.heel == math.degrees(engine.heel) and sensors.trim == math.degrees(engine.trim)
    np.testing.assert_allclose(sensors.valve_command, o["valve_command"], rtol=1e-14)
    np.testing.assert_allclose(sensors.valve_opening, o["valve_opening"], rtol=1e-14)
    assert sensors.valve_command[sim.valve_names.index("P1C.valve")] == pytest.approx(45.0)
    for name in ("tank_volume", "tank_level", "tank_flow", "pump_speed", "pump_flow", "tank_x"):
        np.testing.assert_array_equal(getattr(sensors, name), getattr(engine, name), err_msg=name)
    assert sensors.pump_running.dtype == bool
    back = sensors.to_engine()
    assert back.heel == pytest.approx(engine.heel, rel=1e-15)
    np.testing.assert_allclose(back.valve_command, engine.valve_command, rtol=1e-15)
    # By hand: every field has a default, sequences become arrays.
    hand = Sensors(heel=0.5, tank_x=[0.0, 100.0])
    assert hand.trim == 0.0 and hand.tank_x.tolist() == [0.0, 100.0] and len(hand.tank_y) == 0
    assert Commands(valve_opening=[90.0]).to_engine().valve_opening == [math.pi / 2]


def test_built_in_engine_on_the_tank_valves() -> None:
    scenario = fd.load_scenario(SCENARIOS / "deballasting_slow_pump_auto.toml")
    sim, assembly, _ = fd.build_simulation(scenario)
    controller = ModifiedPController(gain=1000.0, dead_band=0.0)
    with pytest.raises(RuntimeError, match="bind"):
        controller.compute(Sensors.of(sim))
    controller.bind(sim, assembly)
    assert tank_valves(sim) == [sim.valve_names.index(f"{t}.valve") for t in sim.tank_names]
    with pytest.raises(TypeError, match="Sensors"):  # the engine's radians are not taken
        controller.compute(sim.controller_sensors())  # type: ignore[arg-type]
    s = dataclasses.replace(Sensors.of(sim), heel=0.0, trim=0.0)
    commands = controller.compute(s).valve_opening  # degrees, like the parameters
    tank_valve = set(tank_valves(sim))
    assert all(
        (v == pytest.approx(90.0)) if i in tank_valve else math.isnan(v)
        for i, v in enumerate(commands)
    )
    s = dataclasses.replace(s, trim=-0.05)  # by the stern: the aft tanks are deepest
    commands = controller.compute(s).valve_opening
    x = {t.name: float(t.centroid[0]) for t in assembly.tanks.tanks}
    aft, fwd = min(x, key=x.get), max(x, key=x.get)
    assert commands[sim.valve_names.index(f"{aft}.valve")] == pytest.approx(90.0)
    assert commands[sim.valve_names.index(f"{fwd}.valve")] == pytest.approx(10.0)
    # The engine's own law, in its radians, is the same.
    engine = controller.engine.compute(s.to_engine()).valve_opening
    np.testing.assert_allclose(np.degrees(engine), commands, rtol=1e-14)


class _Recorder(Controller):
    """A scripted controller: records its samples; sets P1C.valve to 45° from 60 s on."""

    def __init__(self) -> None:
        super().__init__(sample_time=30.0)
        self.samples: list[Sensors] = []
        self.valve = -1

    def bind(self, simulation: fd.Simulation, assembly: object) -> None:
        self.valve = simulation.valve_names.index("P1C.valve")
        self.count = len(simulation.valve_names)

    def compute(self, sensors: Sensors) -> Commands:
        self.samples.append(sensors)
        openings = [math.nan] * self.count
        if sensors.time >= 60.0:
            openings[self.valve] = 45.0
        return Commands(valve_opening=openings)


def test_scripted_controller_is_called_at_its_sample_times() -> None:
    scenario = dataclasses.replace(_short("deballasting_auto_ideal.toml", 125.0), control=None)
    recorder = _Recorder()
    ds = fd.simulate(scenario, controller=recorder, progress=False)
    assert [s.time for s in recorder.samples] == [0.0, 30.0, 60.0, 90.0, 120.0]
    command = ds["valve_command"].sel(valve="P1C.valve").values
    time = ds["time"].values
    # The output at a sample time is recorded before the sample's commands take effect (at
    # t = 0: the initial state, before the actions open the valves).
    np.testing.assert_array_equal(command[(time > 0.0) & (time <= 60.0)], 90.0)
    np.testing.assert_allclose(command[time > 60.0], 45.0, rtol=1e-14)  # degrees in, out
    # What it saw at 90 s is the dataset at 90 s: degrees, like the rest of the API.
    seen = recorder.samples[3]
    at = ds.sel(time=90.0)
    assert seen.heel == pytest.approx(float(at["dock_heel"]), rel=1e-12, abs=1e-14)
    assert seen.trim == pytest.approx(float(at["dock_trim"]), rel=1e-12, abs=1e-14)
    np.testing.assert_allclose(seen.valve_command, at["valve_command"].values, rtol=1e-12)


def test_scripted_controller_limits_and_errors() -> None:
    """The actuator limits in deg/s and deg; commands in the engine's units are refused."""

    class Shut(Controller):
        def compute(self, sensors: Sensors) -> Commands:
            return Commands(valve_opening=[0.0])

    shut = Shut(sample_time=10.0, valve_rate=0.5, valve_dead_band=1.0)
    assert (shut.sample_time, shut.valve_rate, shut.valve_dead_band) == (10.0, 0.5, 1.0)
    # The first sample counts one sample time: 10 s at 0.5 deg/s from 90 deg.
    first = shut.sample(Sensors(time=0.0, valve_command=[90.0]))
    assert first.valve_opening == pytest.approx([85.0])
    assert shut.compute(Sensors()).valve_opening == [0.0]  # the law alone: no limits

    class Radians(Controller):
        def compute(self, sensors: Sensors) -> Commands:
            return _core.ControllerCommands(valve_opening=[0.0])  # type: ignore[return-value]

    with pytest.raises(TypeError, match=r"floatdock\.control\.Commands"):
        Radians(sample_time=1.0).sample(Sensors(valve_command=[90.0]))
    with pytest.raises(fd.InputError, match="valve_rate"):
        Shut(sample_time=1.0, valve_rate=-1.0)


class _EngineLevel(_core.Controller):
    """A controller scripted on the engine's own interface (radians)."""

    def compute(self, sensors: _core.ControllerSensors) -> _core.ControllerCommands:
        return _core.ControllerCommands()


def test_set_controller_takes_only_built_in_controllers() -> None:
    sim, _, _ = fd.build_simulation(fd.load_scenario(SCENARIOS / "deballasting.toml"))
    with pytest.raises(fd.InputError, match="scripted in Python"):
        sim.set_controller(_EngineLevel(sample_time=1.0))
    with pytest.raises(fd.InputError, match="scripted in Python"):
        sim.set_controller(_Recorder())  # type: ignore[arg-type]
    schedule = _core.ScheduleController([], valve_count=3, pump_count=4)
    with pytest.raises(fd.InputError, match="built for 3 valves"):
        sim.set_controller(schedule)
    with pytest.raises(fd.InputError, match=f"expected {len(sim.valve_names)} .one per valve"):
        sim.apply_controller_commands(_core.ControllerCommands(valve_opening=[0.0]))
    sim.set_controller(None)
    assert sim.controller is None


def test_engine_samples_a_schedule_at_its_times() -> None:
    """A schedule in the engine: the step at 45 s fires at the 45 s sample (every 15 s)."""
    scenario = dataclasses.replace(_short("deballasting_auto_ideal.toml", 100.0), control=None)
    step = ControlStep("close P1C", "at", 45.0, None, None, {"P1C.valve": 0.0}, {})
    controller = ScheduleController([step], sample_time=15.0)
    sim, _, _, status, _ = fd.run_scenario(scenario, controller=controller)
    assert status == "completed"
    assert sim.controller is controller.engine
    # Samples at 0 s (after the actions due then), 15, …, 90 s; the run ends at 100 s.
    assert sim.controller_samples == 7
    assert controller.engine.steps_done == 1 and controller.engine.fired_times == [45.0]
    record = sim.record()
    column = sim.valve_names.index("P1C.valve")
    command = record["valve_command"][:, column]
    time = record["time"]
    assert (command[(time > 0.0) & (time <= 40.0)] == 90.0).all()  # t = 0: before the actions
    assert (command[time >= 50.0] == 0.0).all()


class _Forward(Controller):
    """The built-in modified P law called from Python: a scripted controller."""

    def __init__(self, settings: ControlSettings) -> None:
        self.inner = ModifiedPController.from_settings(settings)
        super().__init__(sample_time=self.inner.sample_time)

    def bind(self, simulation: fd.Simulation, assembly: object) -> None:
        self.inner.bind(simulation, assembly)

    def compute(self, sensors: Sensors) -> Commands:
        return self.inner.compute(sensors)


@pytest.mark.slow
def test_engine_and_scripted_paths_give_one_run() -> None:
    """The same C++ law run inside the engine and called from Python: one result.

    The engine reads the sensors from IDA's interpolant at a sample time, the Python path stops
    the integrator there: both are the solution to within the integration error, so they must
    agree to within a few times that error, estimated by the same run at 100× tighter
    tolerances (a wrong sample time or sensor would differ by the control action, ~1e-2°).
    """
    scenario = _short("deballasting_slow_pump_auto.toml", 600.0)
    built_in = fd.simulate(scenario, progress=False)
    scripted = fd.simulate(
        dataclasses.replace(scenario, control=None),
        controller=_Forward(scenario.control),
        progress=False,
    )
    solver = dataclasses.replace(
        scenario.solver, relative_tolerance=1e-8, absolute_tolerance_scale=0.01
    )
    tight = fd.simulate(dataclasses.replace(scenario, solver=solver), progress=False)
    np.testing.assert_array_equal(built_in["time"].values, scripted["time"].values)
    heel = built_in["dock_heel"].values
    error = np.max(np.abs(heel - tight["dock_heel"].values))
    difference = np.max(np.abs(heel - scripted["dock_heel"].values))
    print(f"[ measured ] heel: engine vs scripted {difference:.2e} deg, integration error "
          f"{error:.2e} deg, max |heel| {np.max(np.abs(heel)):.3f} deg")
    assert error < 0.01 * np.max(np.abs(heel))
    assert difference <= 3.0 * error


def test_saved_state_keeps_the_sample_clock() -> None:
    scenario = _short("deballasting_auto_ideal.toml", 25.0)
    sim, _, _, _, _ = fd.run_scenario(scenario)
    saved = pickle.loads(pickle.dumps(sim.save()))
    assert (saved.time, saved.next_sample) == (25.0, 30.0)  # samples every 10 s
    fresh, _ = fd.restore_simulation(scenario, saved)  # with the scenario's controller set
    assert fresh.save().next_sample == 30.0
