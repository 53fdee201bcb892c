"""A phase that stops on the blocks' load fraction stops at its value, one-way and two-way.

The stop condition is an event function of the blocks' share of the vessel's weight; with the
two-way girder the blocks' tops move with the deflection, so the event function must see the
girder solved at the state it is evaluated at, as the residual does (issue 18, item 2: it read
the deflection of whatever evaluation came last, and the critical period of the docking stopped
at 3,980 s with the recorded fraction 0.863 instead of 0.999). Two-way with the flexible vessel
(the default) the girders' iteration may not converge from the warm start of an event
evaluation where the vessel's flat bottom leaves the water; the event then reads the last
accepted deflection instead of a half-converged iterate (which stopped the phase at 4,820 s
with 0.981): it ends at 5,044 s with 0.999000. Tolerance: the root is located to
IDA's time tolerance; the fraction changes by ~2e-4 per second at landing, so 1e-3 of the
threshold is far outside what a correctly located root misses by and far inside 0.863.
"""

from __future__ import annotations

import dataclasses
import json
from pathlib import Path

import numpy as np
import pytest

import floatdock as fd

ROOT = Path(__file__).resolve().parents[2]
SCENARIOS = ROOT / "data" / "scenarios"


@pytest.mark.slow
@pytest.mark.parametrize("coupling", ["one_way", "two_way"])
def test_the_critical_period_stops_at_its_load_fraction(coupling: str) -> None:
    scenario = fd.load_scenario(SCENARIOS / "vessel_docking_manual.toml")
    # Up to the landing: the last phase (to the working draught) is not needed.
    phases = tuple(p for p in scenario.phases if p.name != "to_working_draught")
    scenario = dataclasses.replace(scenario, phases=phases, girder_coupling=coupling)
    ds = fd.simulate(scenario, progress=False)
    assert ds.attrs["status"] == "completed", ds.attrs["message"]
    phase = next(p for p in json.loads(ds.attrs["phases"]) if p["name"] == "critical_period")
    assert phase["reason"] == "stop_condition"
    at = int(np.argmin(np.abs(ds["time"].values - phase["end"])))
    fraction = float(ds["block_load_fraction"].values[at])
    print(f"{coupling}: critical period ends at {phase['end']:.1f} s, fraction {fraction:.6f}")
    assert fraction == pytest.approx(0.999, abs=1e-3)
