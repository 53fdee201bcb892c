"""Repeatability: the same input gives bit-identical results; a saved run restores bit for bit.

- Two runs of a scenario, in this process and in a fresh one, give bit-identical datasets (every
  variable and attribute but the creation time).
- A run saved mid-way (``Simulation.save``, pickled as a digital twin would keep it) and
  restored into a fresh simulation continues bit for bit as the uninterrupted run does
  (``np.testing.assert_array_equal`` on every recorded variable) when it is saved where that
  run restarts IDA too: at a command change, at a phase start, at a controller sample that
  changes commands, or anywhere with ``save(restart=True)``. The saved state carries everything
  that influences the future: besides the DAE state, the inner solves' warm starts (network
  iterate, mooring catenaries, the two-way girder's deflection and factorised tangent), the
  built-in controller's state, the stop conditions, the pending command change, the monitors.
- Saved anywhere else the restored run restarts IDA (order 1, a new first step) where the
  uninterrupted one goes on with its step history: the two agree within the integrator's
  tolerance only.
"""

from __future__ import annotations

import dataclasses
import math
import pickle
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

import floatdock as fd
from floatdock.assembly import build_simulation
from floatdock.io.scenario import load_scenario
from floatdock.results import read_results, write_results

SCENARIOS = Path(__file__).resolve().parents[2] / "data" / "scenarios"


def _undocking(duration: float = 1500.0, girder: str | None = None) -> object:
    """vessel_undocking (dock, vessel, blocks, ropes, fenders, mooring, gravity flooding), cut."""
    scenario = load_scenario(SCENARIOS / "vessel_undocking.toml")
    phase = dataclasses.replace(scenario.phases[0], max_duration=duration)
    scenario = dataclasses.replace(scenario, phases=(phase,))
    if girder is not None:
        scenario = dataclasses.replace(scenario, girder_coupling=girder)
    return scenario


def _comparable(ds: xr.Dataset) -> xr.Dataset:
    out = ds.copy()
    out.attrs = {k: v for k, v in ds.attrs.items() if k not in ("created", "wall_time")}
    return out


def test_two_runs_are_bit_identical(tmp_path: Path) -> None:
    scenario = _undocking()
    first = fd.simulate(scenario, progress=False)
    second = fd.simulate(scenario, progress=False)
    xr.testing.assert_identical(_comparable(first), _comparable(second))
    # and in a fresh process, through the netCDF file
    code = (
        "import dataclasses, sys, floatdock as fd\n"
        "from floatdock.io.scenario import load_scenario\n"
        "from floatdock.results import write_results\n"
        "s = load_scenario(sys.argv[1])\n"
        "p = dataclasses.replace(s.phases[0], max_duration=1500.0)\n"
        "write_results(fd.simulate(dataclasses.replace(s, phases=(p,)), progress=False), "
        "sys.argv[2])\n"
    )
    other = tmp_path / "other.nc"
    subprocess.run(
        [sys.executable, "-c", code, str(SCENARIOS / "vessel_undocking.toml"), str(other)],
        check=True, timeout=300,
    )
    here = read_results(write_results(first, tmp_path / "here.nc"))
    xr.testing.assert_identical(_comparable(here), _comparable(read_results(other)))


def _opened(scenario: object, closed: tuple[str, ...] = ()) -> object:
    sim, _, _ = build_simulation(scenario)
    for name in sim.valve_names:  # the undocking's actions: flooding and tank valves open
        if name.endswith((".valve", ".flood")) and name not in closed:
            sim.set_valve_command(name, 90.0)
    return sim


def _after(sim: object, t: float) -> dict[str, np.ndarray]:
    record = sim.record()
    keep = np.asarray(record["time"]) > t + 1e-9
    return {k: np.asarray(v)[keep] for k, v in record.items()}


def _assert_bit_identical(a: dict[str, np.ndarray], b: dict[str, np.ndarray]) -> None:
    assert a["time"].size > 0 and a.keys() == b.keys()
    for name in a:
        np.testing.assert_array_equal(a[name], b[name], err_msg=name)


@pytest.mark.parametrize("girder", [None, "two_way"])
@pytest.mark.parametrize("save_point", ["command", "restart"])
def test_a_restored_run_repeats_one_run_bit_for_bit(save_point: str, girder: str | None) -> None:
    """Saved at a command change, or anywhere with save(restart=True): bit for bit.

    The undocking (vessel on the blocks, ropes, fenders, mooring) with the scenario's one-way
    girder and with the two-way one (whose deflection and factorised tangent are warm starts).
    """
    scenario = _undocking(girder=girder)
    at_a_command = save_point == "command"
    saved_at = 600.0 if at_a_command else 605.0  # 605 s: no output, sample or command there
    end = 1500.0
    closed = ("FP.flood",) if at_a_command else ()
    one = _opened(scenario, closed)
    one.run_until(saved_at, record_end=False)
    saved = pickle.loads(pickle.dumps(one.save(restart=not at_a_command)))
    assert saved.version == 5
    if at_a_command:  # the forward-port flooding valve opens at the save time
        one.set_valve_command("FP.flood", 90.0)
    one.run_until(end, record_end=False)
    restored = _opened(scenario, closed)
    restored.restore(saved)
    assert restored.time == saved_at
    if at_a_command:
        restored.set_valve_command("FP.flood", 90.0)
    restored.run_until(end, record_end=False)
    a, b = _after(one, saved_at), _after(restored, saved_at)
    interval = scenario.solver.output_interval
    assert a["time"].size == round(end / interval) - math.floor(saved_at / interval)
    _assert_bit_identical(a, b)
    assert one.events() == [e for e in restored.events() if e["time"] > saved_at]


def test_a_command_set_before_save_is_part_of_the_state() -> None:
    """A command set and saved before the next run_until restarts both runs there alike."""
    scenario = _undocking(900.0)
    one = _opened(scenario, ("FP.flood",))
    one.run_until(600.0, record_end=False)
    one.set_valve_command("FP.flood", 90.0)
    saved = pickle.loads(pickle.dumps(one.save()))
    assert saved.commands_changed
    one.run_until(900.0, record_end=False)
    restored = _opened(scenario)
    restored.restore(saved)
    restored.run_until(900.0, record_end=False)
    _assert_bit_identical(_after(one, 600.0), _after(restored, 600.0))


def test_restoring_an_own_earlier_state_rewinds_the_record() -> None:
    scenario = _undocking(1200.0)
    sim = _opened(scenario, ("FP.flood",))
    sim.run_until(600.0, record_end=False)
    saved = sim.save()
    sim.set_valve_command("FP.flood", 90.0)
    sim.run_until(1200.0, record_end=False)
    first, first_events = sim.record(), sim.events()
    sim.restore(saved)
    assert np.asarray(sim.record()["time"])[-1] == 600.0
    sim.set_valve_command("FP.flood", 90.0)
    sim.run_until(1200.0, record_end=False)
    _assert_bit_identical(first, sim.record())
    assert sim.events() == first_events


#: Agreement of a restored run with the uninterrupted one after a restart of IDA that the
#: uninterrupted run does not make, as a fraction of each quantity's largest magnitude over the
#: compared interval: IDA's error control (rtol = 1e-6 per step) bounds each run's local error,
#: not their difference, which kinks stepped over (a valve reaching its commanded opening, the
#: blocks' contact) let grow (measured with this scenario, saved at 605 s: 5e-7 for the
#: draught, 1e-5 for the tank volumes, 3e-5 for the vessel's position, 5e-3 for the stiff
#: block forces).
RESTART_TOLERANCE = {
    "dock_draft_mid": 1e-5,
    "dock_heel": 1e-2,
    "tank_volume": 1e-4,
    "water_from_sea": 1e-4,
    "block_force": 1e-2,
    "vessel_position": 1e-3,
}
#: Absolute floors: the symmetric flooding's heel is numerical noise (~4e-7°), so it is compared
#: to the quaternion's absolute tolerance, 1e-7 (≈ 5.7e-6°; measured difference 1e-7°).
RESTART_FLOOR = {"dock_heel": math.degrees(1e-7)}


def _assert_within_the_restart_tolerance(a: dict, b: dict) -> None:
    for name, tolerance in RESTART_TOLERANCE.items():
        scale = float(np.nanmax(np.abs(a[name])))
        floor = RESTART_FLOOR.get(name, 1e-12)
        np.testing.assert_allclose(
            a[name], b[name], rtol=0.0, atol=tolerance * scale + floor, err_msg=name
        )


def test_a_run_restored_elsewhere_agrees_within_the_tolerance() -> None:
    """Saved where the uninterrupted run does not restart IDA: within the tolerance only."""
    scenario = _undocking()
    saved_at, end = 605.0, 1500.0
    one = _opened(scenario)
    one.run_until(saved_at, record_end=False)
    saved = pickle.loads(pickle.dumps(one.save()))
    one.run_until(end, record_end=False)
    restored = _opened(scenario)
    restored.restore(saved)
    restored.run_until(end, record_end=False)
    a, b = _after(one, saved_at), _after(restored, saved_at)
    np.testing.assert_array_equal(a["time"], b["time"])
    assert not np.array_equal(a["dock_heel"], b["dock_heel"])  # not bit for bit: a restart
    _assert_within_the_restart_tolerance(a, b)


def _controlled(name: str, duration: float, **control: object) -> fd.Scenario:
    """A shipped scenario with a built-in controller, cut to ``duration`` seconds."""
    scenario = load_scenario(SCENARIOS / name)
    phase = dataclasses.replace(scenario.phases[0], max_duration=duration)
    settings = dataclasses.replace(scenario.control, **control)
    return dataclasses.replace(scenario, phases=(phase,), control=settings)


CONTROLLED = {
    # the modified P-controller: its sample at 200 s changes the valve commands (asserted)
    "modified_p": ("deballasting_auto.toml", {}, False),
    "pi": ("deballasting_auto.toml", {"type": "pi", "integral_time": 120.0}, True),
    "trajectory": ("deballasting_auto.toml", {"type": "trajectory", "draft_rate": -1e-3}, True),
    "schedule": ("ballasting_schedule_auto.toml", {}, True),
}


@pytest.mark.parametrize("kind", list(CONTROLLED))
def test_a_controlled_run_restores_bit_for_bit(kind: str) -> None:
    """The built-in controllers' state (integrals, trajectory start, schedule step) is saved.

    Saved at a sample time: the modified P-controller changes commands there (IDA restarts in
    both runs); the others with save(restart=True), as a sample may leave the commands alone.
    """
    name, control, restart = CONTROLLED[kind]
    saved_at, end = 200.0, 400.0
    scenario = _controlled(name, saved_at, **control)
    one, _, _, status, message = fd.run_scenario(scenario)
    assert status == "completed", message
    saved = pickle.loads(pickle.dumps(one.save(restart=restart)))
    assert (saved.controller_kind, saved.samples) == (kind, 20)  # at 0, 10, ..., 190 s
    one.run_until(end, record_end=False)
    restored, _ = fd.restore_simulation(scenario, saved)
    np.testing.assert_array_equal(restored.controller.state(), saved.controller_state)
    restored.run_until(end, record_end=False)
    a, b = _after(one, saved_at), _after(restored, saved_at)
    _assert_bit_identical(a, b)
    assert restored.controller_samples == one.controller_samples
    if not restart:  # the sample at the save time changed a command (recorded at the next output)
        commands = np.asarray(one.record()["valve_command"])
        times = np.asarray(one.record()["time"])
        k = int(np.searchsorted(times, saved_at))
        assert not np.array_equal(commands[k], commands[k + 1])


def test_a_run_saved_at_a_phase_start_restores_bit_for_bit() -> None:
    """vessel_docking under its modified P-controller: saved as the critical period begins.

    The first phase ends at a root (the vessel touches the blocks); the new phase restarts IDA
    there (set_stop_conditions), so the restored run, which restarts there too, is bit-identical.
    """
    scenario = load_scenario(SCENARIOS / "vessel_docking.toml")
    first = scenario.phases[0]
    one, _, phases, _, message = fd.run_scenario(
        dataclasses.replace(scenario, phases=(first,))
    )
    assert phases[0].reason == "stop_condition", message
    one.set_stop_conditions([(c.quantity, c.value) for c in scenario.phases[1].stop_when])
    saved = pickle.loads(pickle.dumps(one.save()))
    saved_at, end = one.time, one.time + 100.0
    one.run_until(end, record_end=False)
    restored, _ = fd.restore_simulation(scenario, saved)
    restored.run_until(end, record_end=False)
    _assert_bit_identical(_after(one, saved_at), _after(restored, saved_at))


def test_restore_needs_the_same_controller() -> None:
    scenario = _controlled("deballasting_auto.toml", 20.0)
    sim, _, _, _, _ = fd.run_scenario(scenario)
    saved = sim.save()
    bare, _, _ = build_simulation(scenario)
    with pytest.raises(ValueError, match="set the same controller"):
        bare.restore(saved)
    other, assembly, _ = build_simulation(scenario)
    pi = fd.control.controller_from_settings(dataclasses.replace(scenario.control, type="pi"))
    pi.bind(other, assembly)
    other.set_controller(pi.engine)
    with pytest.raises(ValueError, match="modified_p controller; this simulation's is a pi"):
        other.restore(saved)
    with pytest.raises(ValueError, match="numbers; expected"):
        pi.engine.set_state([1.0])


def test_a_saved_state_is_the_union_of_the_components_parts() -> None:
    """One part per component, by name; an older format or another model's part is refused."""
    scenario = _undocking(900.0)
    one = _opened(scenario, ("FP.flood",))
    one.run_until(600.0, record_end=False)
    saved = one.save()
    assert set(saved.parts) == {
        "dock", "vessel", "tanks", "valves", "girder", "network", "mooring", "vessel_links",
        "blocks", "cranes", "stop_conditions", "stability",
    }
    tanks = len(one.tank_names)
    assert len(saved.parts["tanks"]) == 2 * tanks  # the gates
    assert len(saved.parts["mooring"]) == 3 * len(one.line_names)  # the catenaries' starts
    state = saved.__getstate__()
    old = fd.SavedState.__new__(fd.SavedState)
    with pytest.raises(ValueError, match="version 4 with 23 fields; expected version 5"):
        old.__setstate__((4, *state[1:], *range(7)))
    parts = [(name, values) for name, values in state[4] if name != "cranes"]
    wrong = fd.SavedState.__new__(fd.SavedState)
    wrong.__setstate__((*state[:4], parts, *state[5:]))
    before = one.state()
    with pytest.raises(ValueError, match="no part for the component 'cranes'"):
        one.restore(wrong)
    short = [(n, v[:-1] if n == "tanks" else v) for n, v in state[4]]
    wrong = fd.SavedState.__new__(fd.SavedState)
    wrong.__setstate__((*state[:4], short, *state[5:]))
    with pytest.raises(ValueError, match=r"saved tanks: .* values; expected"):
        one.restore(wrong)
    extra = [(n, [1.0] if n == "dock" else v) for n, v in state[4]]
    wrong = fd.SavedState.__new__(fd.SavedState)
    wrong.__setstate__((*state[:4], extra, *state[5:]))
    with pytest.raises(ValueError, match=r"saved dock: 1 values; expected none"):
        one.restore(wrong)
    np.testing.assert_array_equal(one.state(), before)  # a refused state changes nothing

