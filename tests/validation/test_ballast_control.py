"""Automatic ballast control on FD150 (issue 8, docs/physics.md §7, docs/control.md).

The references are the uncontrolled runs (every tank valve fully open from t = 0), the laws
themselves recomputed by hand from the recorded attitude, and the planned draught:
- ``deballasting_auto.toml`` (four slightly unequal pumps, as worn pumps in service):
  uncontrolled the dock heels ~2.4° and trims ~1°; under the modified P-controller max
  |heel| and |trim| are at least 10× lower and the de-ballasting time (to draft_mid = 2.7 m) at
  most 10 % longer;
- ``deballasting_auto_ideal.toml``, the same with four identical pumps, the symmetric dock:
  level to ~1e-6° even without control,
  so the controller must not make it worse or slower (its symmetry is the reference of the
  pump-failure study, tests/validation/test_pump_failure_study.py);
- ``deballasting_slow_pump_auto.toml`` (AP.pump at 0.7): as deballasting_auto_ideal, a harder case;
- ``vessel_docking.toml`` under automatic control against ``vessel_docking_manual.toml``: the
  thesis' result for its dock, max roll < 0.13° and max pitch < 0.04° through the whole
  operation, against 2.2° and 0.8° uncontrolled;
- mode "auto" on one scenario that ballasts, holds and de-ballasts: every recorded valve
  command is the modified P law of the attitude and net tank flow at the sample before;
- the PI variant's lasting error within the dead band, and the trajectory controller's tracking
  of a planned rate of rise; the schedule controller's steps at their triggers.
Measured figures are printed as "[ measured ]" lines. The controlled runs of the shipped scenarios
are the session's shared ones (``shipped_runs``, tests/conftest.py).
"""

from __future__ import annotations

import dataclasses
import json
import math
from pathlib import Path

import numpy as np
import pytest

import floatdock as fd
from floatdock.assembly import assemble_dock
from floatdock.io.scenario import Action, ControlSettings, Phase

SCENARIOS = Path(__file__).resolve().parents[2] / "data" / "scenarios"


def _figures(ds) -> tuple[float, float, float]:
    assert ds.attrs["status"] == "completed", ds.attrs["message"]
    heel = float(np.max(np.abs(ds["dock_heel"].values)))
    trim = float(np.max(np.abs(ds["dock_trim"].values)))
    return heel, trim, float(ds["time"].values[-1])


def _print(name: str, label: str, figures: tuple[float, float, float]) -> None:
    heel, trim, duration = figures
    print(
        f"[ measured ] {name} {label}: max |heel| {heel:.3g} deg, max |trim| {trim:.3g} deg, "
        f"time {duration:.0f} s"
    )


def _compare(run, name: str) -> tuple[tuple, tuple]:
    """(uncontrolled, controlled) figures of a shared run; both end by their stop conditions."""
    scenario = run.scenario
    assert scenario.control is not None
    controlled = _figures(run.dataset())
    free = _figures(fd.simulate(dataclasses.replace(scenario, control=None), progress=False))
    _print(name, "uncontrolled", free)
    _print(name, "controlled", controlled)
    assert free[2] < scenario.max_duration and controlled[2] < scenario.max_duration
    return free, controlled


@pytest.mark.slow
def test_deballasting_auto_is_levelled_and_nearly_as_fast(shipped_runs) -> None:
    """The issue's must-show: deballasting_auto.toml with and without its controller."""
    free, controlled = _compare(shipped_runs("deballasting_auto"), "deballasting_auto (worn pumps)")
    assert free[0] > 1.0 and free[1] > 0.5  # the unequal pumps heel and trim the dock
    assert controlled[0] < 0.1 * free[0]
    assert controlled[1] < 0.1 * free[1]
    assert controlled[2] <= 1.10 * free[2]  # the limit: at most 10 % longer


def test_symmetric_deballasting_is_neither_worse_nor_slower(shipped_runs) -> None:
    run = shipped_runs("deballasting_auto_ideal")
    free, controlled = _compare(run, "deballasting_auto_ideal (symmetric)")
    # FD150 is symmetric: level to ~1e-6° without control; the controller stays in its dead
    # band and leaves every valve fully open.
    assert controlled[0] <= max(free[0], 1e-4)
    assert controlled[1] <= max(free[1], 1e-4)
    assert controlled[2] <= 1.001 * free[2]


@pytest.mark.slow
def test_slow_pump_deballasting_is_levelled(shipped_runs) -> None:
    free, controlled = _compare(shipped_runs("deballasting_slow_pump_auto"), "slow pump")
    assert free[0] > 1.0 and free[1] > 1.0
    assert controlled[0] < 0.1 * free[0]
    assert controlled[1] < 0.1 * free[1]
    assert controlled[2] <= 1.10 * free[2]


@pytest.mark.slow
def test_vessel_docking_under_automatic_control(shipped_runs) -> None:
    """The thesis' headline result (docs/validation.md): roll < 0.13°, pitch < 0.04° throughout."""
    controlled = shipped_runs("vessel_docking").dataset()
    manual = shipped_runs("vessel_docking_manual").dataset()
    auto, free = _figures(controlled), _figures(manual)
    _print("vessel_docking", "manual", free)
    _print("vessel_docking", "automatic", auto)
    for ds in (controlled, manual):  # both reach the working draught by the stop conditions
        reasons = [p["reason"] for p in json.loads(ds.attrs["phases"])]
        assert reasons == ["stop_condition"] * 3
        assert ds["block_load_fraction"].values[-1] == pytest.approx(1.0, abs=1e-3)
    assert free[0] > 1.0 and free[1] > 0.5  # without control the dock heels and trims
    assert auto[0] < 0.13
    assert auto[1] < 0.04
    assert auto[2] <= 1.10 * free[2]


def _ballast_hold_deballast() -> fd.Scenario:
    """Ballast, hold, de-ballast under one [control] table, mode "auto".

    Ballasting by gravity with one sea chest valve stuck at 30° (20 min), a hold with the sea
    chests shut (5 min), then de-ballasting with AP.pump at 0.7 (20 min).
    """
    base = fd.load_scenario(SCENARIOS / "ballasting.toml")
    opened = base.phases[0].actions[0].targets  # the flooding and tank valves
    floods = ("AP.flood", "AS.flood", "FP.flood", "FS.flood")
    phases = (
        Phase(
            "ballast",
            1200.0,
            (),
            (
                Action(0.0, "valve_opening", opened, 90.0),
                Action(0.0, "valve_opening", ("AP.flood",), 30.0),
            ),
        ),
        Phase("hold", 300.0, (), (Action(0.0, "valve_opening", floods, 0.0),)),
        Phase(
            "deballast",
            1200.0,
            (),
            (
                Action(0.0, "pump_speed", ("AS.pump", "FP.pump", "FS.pump"), 1.0),
                Action(0.0, "pump_speed", ("AP.pump",), 0.7),
            ),
        ),
    )
    control = ControlSettings("modified_p", 10.0, mode="auto")
    return dataclasses.replace(base, phases=phases, control=control)


@pytest.mark.slow
def test_auto_mode_serves_ballasting_and_deballasting() -> None:
    """One table, both directions: each recorded tank valve command is the modified P law.

    At every sample (every 10 s, on the output grid) the engine reads the attitude and the net
    tank flow recorded at that output, and the command it sets is recorded at the next output:
    recomputed here by hand, θ_i = clip(90° − K_p max(d_i − δ, 0), 10°, 90°) with d_i from the
    recorded heel and trim and the tanks' centroids, de-ballasting when Σ Q < −0.01 m³/s,
    ballasting when > 0.01, unchanged in between (the hold).
    """
    scenario = _ballast_hold_deballast()
    sim, assembly, phases, status, _ = fd.run_scenario(scenario)
    assert status == "completed"
    free = _figures(fd.simulate(dataclasses.replace(scenario, control=None), progress=False))
    record = sim.record()
    time = record["time"]
    auto = (np.max(np.abs(record["dock_heel"])), np.max(np.abs(record["dock_trim"])), time[-1])
    _print("ballast-hold-deballast", "uncontrolled", free)
    _print("ballast-hold-deballast", "auto", auto)
    assert auto[0] < 0.15 * free[0] and auto[1] < 0.15 * free[1]

    c = scenario.control
    centroids = np.array([np.asarray(t.centroid).reshape(3) for t in assembly.tanks.tanks])
    valves = [sim.valve_names.index(f"{name}.valve") for name in sim.tank_names]
    commands = record["valve_command"][:, valves]
    net = record["tank_flow"].sum(axis=1)
    modes = {"ballasting": 0, "deballasting": 0, "idle": 0}
    # The output at a phase start is recorded before the phase's actions, which the sample
    # there answers (pumps starting change the flows at once): those samples are not checked.
    starts = {p.start for p in phases}
    for k in range(1, len(time) - 1):
        if time[k] % 10.0 > 1e-6 or time[k] in starts:
            continue  # not a sample time, or a phase start
        phi, theta = math.radians(record["dock_heel"][k]), math.radians(record["dock_trim"][k])
        e = centroids[:, 0] * math.sin(theta) - centroids[:, 1] * math.sin(phi)
        if net[k] < -c.idle_flow:
            d, mode = e.max() - e, "deballasting"
        elif net[k] > c.idle_flow:
            d, mode = e - e.min(), "ballasting"
        else:
            np.testing.assert_array_equal(commands[k + 1], commands[k])  # left alone
            modes["idle"] += 1
            continue
        expected = np.clip(90.0 - c.gain * np.maximum(d - c.dead_band, 0.0), 10.0, 90.0)
        np.testing.assert_allclose(commands[k + 1], expected, rtol=0, atol=1e-9, err_msg=time[k])
        modes[mode] += 1
    print(f"[ measured ] samples by mode: {modes}")
    # Both directions and the idle hold occur (the ballast phase's first samples are idle
    # while the valves open).
    assert modes["ballasting"] > 50 and modes["deballasting"] > 50 and modes["idle"] >= 20


def _short(name: str, duration: float, control: ControlSettings) -> fd.Scenario:
    scenario = fd.load_scenario(SCENARIOS / name)
    phase = dataclasses.replace(scenario.phases[0], max_duration=duration)
    return dataclasses.replace(scenario, phases=(phase,), control=control)


@pytest.mark.slow
def test_pi_removes_the_lasting_attitude_error() -> None:
    """The slow pump's lasting disturbance: P holds an error, PI brings it into the dead band.

    The P law needs a lasting immersion difference (θ_max − θ_i)/K_p + δ to throttle the faster
    groups; the integral term supplies the throttling instead, so at the end of 30 min the
    attitude is within the band where the outermost tanks' immersion error about the mean is
    δ: heel ≤ asin(δ / max |y_i − ȳ|), trim ≤ asin(δ / max |x_i − x̄|) (tank centroids).
    """
    p = ControlSettings("modified_p", 10.0)
    pi = ControlSettings("pi", 10.0, integral_time=300.0)
    finals = {}
    for label, control in (("P", p), ("PI", pi)):
        scenario = _short("deballasting_slow_pump_auto.toml", 1800.0, control)
        ds = fd.simulate(scenario, progress=False)
        finals[label] = (abs(ds["dock_heel"].values[-1]), abs(ds["dock_trim"].values[-1]))
        print(f"[ measured ] slow pump, {label}: |heel| {finals[label][0]:.4f} deg, "
              f"|trim| {finals[label][1]:.4f} deg after 1800 s")
    dock = fd.load_dock(SCENARIOS.parent / "docks" / "fd150.toml")
    tanks = assemble_dock(dock).tanks.tanks
    xy = np.array([np.asarray(t.centroid).reshape(3)[:2] for t in tanks])
    heel_band = math.degrees(math.asin(pi.dead_band / np.max(np.abs(xy[:, 1] - xy[:, 1].mean()))))
    trim_band = math.degrees(math.asin(pi.dead_band / np.max(np.abs(xy[:, 0] - xy[:, 0].mean()))))
    assert finals["PI"][0] <= heel_band and finals["PI"][1] <= trim_band
    assert finals["PI"][0] < 0.3 * finals["P"][0]  # the P law's lasting heel


@pytest.mark.slow
def test_trajectory_follows_the_planned_rate_of_rise() -> None:
    """De-ballasting at a planned 8 cm/min, slower than the pumps would go.

    The plan is T_ref = 13.0 m − 0.08 m/min · t (the initial draught of deballasting.toml);
    after the start-up (the pumps and valves start from rest), the mean draught stays within
    1 cm of it; the dock stays level.
    """
    rate = -0.08 / 60.0
    control = ControlSettings("trajectory", 10.0, draft_rate=rate, mode="auto")
    ds = fd.simulate(_short("deballasting.toml", 2400.0, control), progress=False)
    time = ds["time"].values
    error = ds["dock_draft_mid"].values - (13.0 + rate * time)
    late = time >= 900.0
    print(f"[ measured ] trajectory: max |T − T_ref| {np.max(np.abs(error)):.3f} m, after 900 s "
          f"{np.max(np.abs(error[late])):.4f} m")
    assert np.max(np.abs(error[late])) < 0.01
    assert np.max(np.abs(ds["dock_heel"].values)) < 0.01
    # Without the plan the pumps rise faster: the trajectory throttles.
    free = fd.simulate(_short("deballasting.toml", 2400.0, None), progress=False)
    assert free["dock_draft_mid"].values[-1] < ds["dock_draft_mid"].values[-1] - 0.2


def test_trajectory_table_for_ballasting() -> None:
    """Ballasting by gravity to a planned table: 2.7 m → 3.2 m in 20 min, then held there."""
    control = ControlSettings(
        "trajectory", 10.0, draft_table=((0.0, 2.7), (1200.0, 3.2)), mode="auto"
    )
    ds = fd.simulate(_short("ballasting.toml", 1800.0, control), progress=False)
    time = ds["time"].values
    planned = np.interp(time, [0.0, 1200.0], [2.7, 3.2])
    error = ds["dock_draft_mid"].values - planned
    window = (time >= 600.0) & (time <= 1200.0)
    print(f"[ measured ] ballasting table: max |T − T_ref| {np.max(np.abs(error[window])):.4f} m "
          f"(600–1200 s), at the end {error[-1]:+.4f} m")
    assert np.max(np.abs(error[window])) < 0.02
    # Held at the end: the ceiling throttles the inflow down to the valves' minimum opening.
    assert abs(error[-1]) < 0.05


def test_schedule_steps_fire_at_their_triggers() -> None:
    """ballasting_schedule_auto.toml: each step fires at the first sample its trigger holds."""
    scenario = fd.load_scenario(SCENARIOS / "ballasting_schedule_auto.toml")
    sim, _, phases, status, _ = fd.run_scenario(scenario)
    assert status == "completed" and phases[-1].reason == "stop_condition"
    schedule = sim.controller
    assert schedule.steps_done == 4
    record = sim.record()
    time, draft = record["time"], record["dock_draft_mid"]
    fired = schedule.fired_times
    print(f"[ measured ] schedule steps fired at {fired} s; ballasted in {time[-1]:.0f} s")
    assert fired[0] == 0.0
    for at, level in zip(fired[1:], (7.0, 11.0, 11.5), strict=True):
        k = int(np.searchsorted(time, at))
        assert time[k] == pytest.approx(at) and at % 10.0 == pytest.approx(0.0)
        assert draft[k] > level >= draft[k - 1]  # the first sample above the level
    wall = sim.valve_names.index("WP1.valve")
    command = record["valve_command"][:, wall]
    assert (command[(time > 0.0) & (time <= fired[1])] == 0.0).all()  # shut until step 2
    k = int(np.searchsorted(time, fired[3])) + 1
    np.testing.assert_allclose(command[k:], 15.0, rtol=1e-12)  # the final approach (deg→rad→deg)
