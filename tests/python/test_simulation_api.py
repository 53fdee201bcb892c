"""The step API of the coupled simulation (issue 6): build, command, advance, read, save/restore.

A digital twin embeds floatdock this way: it builds a simulation from a scenario, sets actuator
commands by name, advances by Δt, reads the sensors, and keeps the full state to continue later.
"""

from __future__ import annotations

import dataclasses
import math
import pickle

import numpy as np
import pytest

import floatdock as fd
from floatdock.reference import reference_scenario_path


@pytest.fixture(scope="module")
def decay_scenario() -> fd.Scenario:
    return fd.load_scenario(reference_scenario_path("free_decay_heave"))


def test_names_and_layout_follow_the_model(decay_scenario: fd.Scenario) -> None:
    """FD150 has 32 tanks, 32 tank + 4 flooding + 4 cross-over valves, 4 pumps, 2 rail cranes.

    (docs/reference_dock.md.)
    """
    sim, _, _ = fd.build_simulation(decay_scenario)
    assert len(sim.tank_names) == 32 and sim.tank_names[0] == "P1P"
    assert len(sim.valve_names) == 40
    assert sim.pump_names == ["AP.pump", "AS.pump", "FP.pump", "FS.pump"]
    layout = sim.layout
    assert layout["size"] == 13 + 32 + 40 + 1 + 2 * 2  # + position and speed of 2 rail cranes
    assert sim.crane_names == ["crane_port", "crane_starboard"]
    assert sim.state().shape == (layout["size"],)


def test_commands_by_name_and_actuator_travel(decay_scenario: fd.Scenario) -> None:
    """A valve commanded open travels 90° in 30 s (docs/reference_dock.md).

    45° after 15 s (the disc
    angle lags the actuator by the 0.5° seal, so ± 0.6°); within its last 1° it slows
    exponentially with τ = 1°/(3°/s) = 1/3 s, so after 31 s it is 1° e^(−4) = 0.018° short of
    90°, to the integrator's global error on the angle (absolute tolerance 1e-5 rad = 6e-4°; the
    error depends on the steps the rest of the system takes: +0.001° and −0.002° observed with
    two damping models of the dock), so ± 0.005°.
    """
    sim, _, _ = fd.build_simulation(decay_scenario)
    sim.set_valve_command("P4C.valve", 90.0)
    sim.advance(15.0)
    index = sim.valve_names.index("P4C.valve")
    opening = sim.current_outputs()["valve_opening"][index]
    assert opening == pytest.approx(45.0, abs=0.6)
    sim.advance(16.0)
    tail = 90.0 - math.exp(-4.0)
    assert sim.current_outputs()["valve_opening"][index] == pytest.approx(tail, abs=0.005)
    assert sim.time == pytest.approx(31.0)


def test_bad_commands_are_value_errors(decay_scenario: fd.Scenario) -> None:
    sim, _, _ = fd.build_simulation(decay_scenario)
    with pytest.raises(ValueError, match=r"valve 'P9X\.valve': no such valve"):
        sim.set_valve_command("P9X.valve", 90.0)
    with pytest.raises(ValueError, match=r"pump 'P4C\.valve': no such pump"):
        sim.set_pump_speed("P4C.valve", 1.0)
    with pytest.raises(ValueError, match=r"valve opening .* expected in \[0, π/2\]"):
        sim.set_valve_command(0, 120.0)
    with pytest.raises(ValueError, match="expected a time after the current time"):
        sim.run_until(-1.0)


def test_sensors_read_the_state(decay_scenario: fd.Scenario) -> None:
    """The outputs are consistent with the state.

    The mid draught equals −z_origin upright (the
    mark at L/2 on the centreline), the masses add up, every tank volume is in range.
    """
    sim, assembly, pose = fd.build_simulation(decay_scenario)
    out = sim.current_outputs()
    assert out["dock_draft_mid"] == pytest.approx(-pose.position[2], abs=1e-9)
    water = sum(1025.0 * v for v in out["tank_volume"])
    assert out["total_mass"] == pytest.approx(assembly.lightship.mass + water, rel=1e-12)
    caps = np.array([t.capacity for t in assembly.tanks.tanks])
    assert np.all(out["tank_volume"] >= 0) and np.all(out["tank_volume"] <= caps * (1 + 1e-12))


def test_save_pickle_restore_continues_exactly(decay_scenario: fd.Scenario) -> None:
    """A pickled saved state continues bit for bit.

    A saved state, pickled and restored into a new simulation, continues like the
    original restored from the same state (the same IDA restart, network warm start, gates).
    """
    sim, _, _ = fd.build_simulation(decay_scenario)
    sim.set_valve_command("P4C.valve", 60.0)
    sim.advance(20.0)
    saved = pickle.loads(pickle.dumps(sim.save()))
    other, _, _ = fd.build_simulation(decay_scenario)
    other.restore(saved)
    sim.restore(sim.save())
    sim.advance(40.0)
    other.advance(40.0)
    np.testing.assert_array_equal(sim.state(), other.state())
    with pytest.raises(ValueError, match="a pickled state of version 2 with 1 fields"):
        fd.SavedState.__new__(fd.SavedState).__setstate__((2,))


def test_scripted_controller_is_called_at_its_sample_time(decay_scenario: fd.Scenario) -> None:
    """A Python controller is called every sample_time and its commands act.

    It gets the time and the outputs;
    it opens P4C's valve after 10 s; the tank is then connected to its group's main.
    """
    calls: list[float] = []

    def controller(time: float, outputs: dict) -> dict | None:
        calls.append(time)
        assert "dock_heel" in outputs
        return {"valve_opening": {"P4C.valve": 90.0}} if time >= 10.0 else None

    short = dataclasses.replace(
        decay_scenario,
        phases=(dataclasses.replace(decay_scenario.phases[0], max_duration=60.0),),
    )
    ds = fd.simulate(short, controller=controller, progress=False, sample_time=5.0)
    assert calls[:4] == pytest.approx([0.0, 5.0, 10.0, 15.0])
    assert len(calls) == math.ceil(60.0 / 5.0)
    opening = ds["valve_opening"].sel(valve="P4C.valve")
    assert float(opening.sel(time=5.0, method="nearest")) == 0.0
    assert float(opening.isel(time=-1)) == pytest.approx(90.0)


def test_heavy_modules_load_on_first_use() -> None:
    """``import floatdock`` stays light; results, report, safety, studies, sweep load lazily."""
    import subprocess
    import sys

    code = (
        "import sys, floatdock as fd\n"
        "heavy = [m for m in ('matplotlib', 'pandas', 'floatdock.sweep') if m in sys.modules]\n"
        "assert not heavy, heavy\n"
        "assert callable(fd.sweep.run_sweep) and callable(fd.safety.with_safety_assessment)\n"
        "assert callable(fd.results.write_results) and callable(fd.report.write_report)\n"
        "assert fd.studies.__name__ == 'floatdock.studies'\n"
    )
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert result.returncode == 0, result.stderr
