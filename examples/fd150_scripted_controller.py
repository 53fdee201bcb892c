"""FD150 de-ballasting with a slow pump, levelled by a controller scripted in Python.

The scenario is data/scenarios/deballasting_slow_pump_auto.toml without its built-in
``[control]``: AP.pump runs at 0.7 of its rated speed, so the aft-port tanks lag. The scripted
controller below subclasses ``floatdock.control.Controller`` (the interface the built-in C++
controllers share; sensors and commands in the API's units, angles in degrees) and acts on the
PUMPS instead of the valves: every 30 s it reads heel and trim from the sensors, computes the
local immersion error e_g = (x_g − x_f) sin θ − (y_g − y_f) sin φ of each pump group (the mean
plan position of its tanks) and slows the pumps of the groups that stand higher than the
deepest one, n_g = clip(1 − k (e_max − e_g), 0.3, 1) — the deepest group pumps at full speed.
The slow pump keeps its 0.7 ceiling. Only the first hour is simulated (about a third of the
de-ballasting) to keep the example short.

Prints max |heel| and |trim| and the draught reached: uncontrolled, the scripted pump
controller, and the built-in modified P-controller on the valves for comparison.
Usage: python examples/fd150_scripted_controller.py
"""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import numpy as np

import floatdock as fd
from floatdock.control import Commands, Controller, ModifiedPController, Sensors
from floatdock.io.dock import DockModel

SCENARIO = (
    Path(__file__).resolve().parents[1] / "data" / "scenarios" / "deballasting_slow_pump_auto.toml"
)
DURATION = 3600.0  # s
GAIN = 20.0  # relative speed per m of immersion error
CEILING = {"AP.pump": 0.7}  # the slow pump cannot go faster


class PumpLeveller(Controller):
    """A scripted controller: pump speeds from the attitude (angles in degrees, else SI)."""

    def __init__(self, dock: DockModel) -> None:
        super().__init__(sample_time=30.0)
        self.dock = dock
        self.groups: list[tuple[int, float, float, float]] = []  # pump, x_g, y_g, ceiling
        self.pump_count = 0

    def bind(self, simulation: fd.Simulation, assembly: object) -> None:
        """Learn each pump group's plan position from the dock model (before the first sample)."""
        sensors = Sensors.of(simulation)
        tank = {name: i for i, name in enumerate(simulation.tank_names)}
        pumps = list(simulation.pump_names)
        for group in self.dock.pump_groups:
            members = [tank[name] for name in group.tanks]
            x = float(np.mean([sensors.tank_x[i] for i in members]))
            y = float(np.mean([sensors.tank_y[i] for i in members]))
            ceiling = CEILING.get(group.pump, 1.0)
            self.groups.append((pumps.index(group.pump), x, y, ceiling))
        self.pump_count = len(pumps)

    def compute(self, sensors: Sensors) -> Commands:
        """The pump speeds at this sample (no valve commands: the valves are left alone)."""
        st, sp = math.sin(math.radians(sensors.trim)), math.sin(math.radians(sensors.heel))
        e = [(x - sensors.x_f) * st - (y - sensors.y_f) * sp for _, x, y, _ in self.groups]
        e_max = max(e)
        speeds = [math.nan] * self.pump_count
        for (pump, _, _, ceiling), e_g in zip(self.groups, e, strict=True):
            speeds[pump] = min(ceiling, max(0.3, 1.0 - GAIN * (e_max - e_g)))
        return Commands(pump_speed=speeds)


def main() -> None:
    """Run uncontrolled, with the scripted controller and with the built-in one."""
    scenario = fd.load_scenario(SCENARIO)
    phase = dataclasses.replace(scenario.phases[0], max_duration=DURATION)
    built_in = scenario.control
    scenario = dataclasses.replace(scenario, control=None, phases=(phase,))
    runs = {
        "uncontrolled": fd.simulate(scenario, progress=False),
        "scripted pumps": fd.simulate(
            scenario, controller=PumpLeveller(scenario.dock), progress=False
        ),
        "built-in valves": fd.simulate(
            scenario, controller=ModifiedPController.from_settings(built_in), progress=False
        ),
    }
    print(f"FD150 de-ballasting from 13.0 m, AP.pump at 0.7 rated speed, first {DURATION:.0f} s")
    print(f"{'run':<16}{'max |heel| deg':>16}{'max |trim| deg':>16}{'draft_mid m':>14}")
    for label, ds in runs.items():
        heel = float(np.max(np.abs(ds["dock_heel"].values)))
        trim = float(np.max(np.abs(ds["dock_trim"].values)))
        draft = float(ds["dock_draft_mid"].values[-1])
        print(f"{label:<16}{heel:16.4f}{trim:16.4f}{draft:14.3f}")


if __name__ == "__main__":
    main()
