"""The accident scenarios of data/scenarios/accidents/: statuses, safety timelines and physics.

References (each test names its own): Coulomb friction on an inclined plane (a vessel resting on
the blocks slides when the heel reaches atan μ; a crane rolls when the trim exceeds atan μ_r);
the trimming moment of a shifted mass, Δθ = m Δx / (Δ GM_L); Torricelli's orifice law
Q = C_d A √(2 g Δh);
Archimedes for a box pontoon (displacement = total mass, T = m / (ρ L B)); conservation of the
water in the tanks when no valve to the sea is open. Statuses and the criteria that must be
violated follow from what each scenario does (docs/accidents.md); no number is copied from a
run.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

import floatdock as fd
from floatdock.io.scenario import load_scenario
from floatdock.safety import SLIDING_SPEED, first_violation_of, vessel_lateral_offset

pytestmark = pytest.mark.slow  # eight coupled runs, about 45 s of CPU

ACCIDENTS = Path(__file__).resolve().parents[2] / "data" / "scenarios" / "accidents"
NAMES = sorted(p.stem for p in ACCIDENTS.glob("*.toml"))
_RUNS: dict[str, tuple[object, xr.Dataset]] = {}


def run(name: str) -> tuple[object, xr.Dataset]:
    """The scenario and its results, run once per test session."""
    if name not in _RUNS:
        scenario = load_scenario(ACCIDENTS / f"{name}.toml")
        _RUNS[name] = (scenario, fd.simulate(scenario, progress=False))
    return _RUNS[name]


def _phase_start(ds: xr.Dataset, index: int) -> float:
    return float(json.loads(ds.attrs["phases"])[index]["start"])


def _violated(ds: xr.Dataset) -> set[str]:
    first = ds["criterion_first_violation"].values
    return {str(c) for c, t in zip(ds["criterion"].values, first, strict=True) if np.isfinite(t)}


EXPECTED_STATUS = {
    "corrosion_hole": "completed",
    "crane_rolls_along_wall": "completed",
    "improper_valve_sequence": "capsized",
    "overloaded_dock": "completed",
    "power_loss_mid_lift": "completed",
    "power_loss_undocking": "dock_sank",
    "valve_stuck_open_ballasting": "dock_sank",
    "vessel_slides_off_blocks": "vessel_slid_off_blocks",
}


def test_every_accident_scenario_is_listed() -> None:
    assert set(NAMES) == set(EXPECTED_STATUS)


@pytest.mark.parametrize("name", NAMES)
def test_each_accident_ends_with_its_status_and_a_first_violation(name: str) -> None:
    """Each run ends as its story says, keeps its data, and violates a criterion first."""
    _, ds = run(name)
    assert ds.attrs["status"] == EXPECTED_STATUS[name], ds.attrs["message"]
    assert ds.sizes["time"] > 10
    first = first_violation_of(ds)
    assert first, "an accident must violate a criterion"
    assert 0.0 <= first["time"] <= float(ds["time"][-1])
    assert first["time"] == pytest.approx(np.nanmin(ds["criterion_first_violation"].values))
    # the data reaches the end of the last phase and no further
    end = float(json.loads(ds.attrs["phases"])[-1]["end"])
    assert float(ds["time"][-1]) == pytest.approx(end, abs=1e-6)
    assert ds.attrs["water_balance_error"] < 1e-9


def test_sinking_runs_end_with_the_top_deck_awash() -> None:
    """dock_sank: the engine's event is located where the least top-deck freeboard is 0."""
    for name in ("power_loss_undocking", "valve_stuck_open_ballasting"):
        _, ds = run(name)
        assert float(ds["freeboard_top_deck"][-1]) == pytest.approx(0.0, abs=1e-6)
        assert "freeboard_top_deck" in _violated(ds)
        # the 1 m rule is broken before the deck goes under
        j = list(ds["criterion"].values).index("freeboard_top_deck")
        assert float(ds["criterion_first_violation"][j]) < float(ds["time"][-1])


def test_vessel_slides_when_the_heel_reaches_the_friction_angle() -> None:
    """Coulomb: a body resting on a plane inclined at φ slides when tan φ = μ.

    The vessel rests on the blocks out of the water (no buoyancy), the ropes are on winches at
    equal tension on both sides (their net sideways pull is below 1 % of μ W) and the fenders
    are 4 m away, so the slide starts when the dock's heel reaches atan(0.1) = 5.711°. Slide
    onset: the slip speed passes SLIDING_SPEED (10 v_reg, beyond the regularised law's creep);
    found between output times 10 s apart, while the heel grows by about 0.06° per output.
    """
    scenario, ds = run("vessel_slides_off_blocks")
    mu = scenario.vessel.block_friction
    assert mu == 0.1
    slip = np.abs(ds["block_slip"].values).max(axis=1)
    heel = np.abs(ds["dock_heel"].values)
    k = int(np.flatnonzero(slip > SLIDING_SPEED)[0])
    onset = heel[k - 1] + (heel[k] - heel[k - 1]) * (SLIDING_SPEED - slip[k - 1]) / (
        slip[k] - slip[k - 1]
    )
    assert onset == pytest.approx(math.degrees(math.atan(mu)), abs=0.1)
    weight = scenario.vessel.model.docking_condition.mass
    assert float(ds["vessel_displacement"][k]) < 1e-3 * weight
    # the run ends at that output, with the keel past half the cap width
    assert k == ds.sizes["time"] - 1
    offset = vessel_lateral_offset(ds, scenario.vessel.model.docking_condition.lcg)
    assert abs(offset[-1]) > 0.5 * scenario.dock.blocks.cap_width
    assert "vessel_offset" in _violated(ds) and "heel" in _violated(ds)


def test_corrosion_hole_floods_by_torricelli() -> None:
    """Q = C_d A √(2 g Δh) into P4S: Δh = the hole's depth under the sea minus the tank's water.

    The hole is in the bottom plating (body z = 0) under the tank's centroid, where its level is
    given, so Δh = T − level with T the draught there (the marks' reading at the hole's x plus
    −y tan φ for the heel φ, + starboard down). The flow through 0.02 m² is about 4 m/s, far
    above the network's regularisation velocity (0.01 m/s), so the orifice law holds exactly;
    0.5 % covers the small-angle form of T at heels under 1.2°.
    """
    scenario, ds = run("corrosion_hole")
    hole = scenario.holes[0]
    g = scenario.g
    for t in (10.0, 600.0, 3600.0, 18000.0):
        s = ds.sel(time=t)
        x = hole.position[0] / scenario.dock.hull_spec.length
        draft = float(s.dock_draft_aft + x * (s.dock_draft_fwd - s.dock_draft_aft))
        draft -= hole.position[1] * math.tan(math.radians(float(s.dock_heel)))
        level = float(s.tank_level.sel(tank="P4S"))
        expected = hole.discharge_coefficient * hole.area * math.sqrt(2.0 * g * (draft - level))
        assert float(s.tank_flow.sel(tank="P4S")) == pytest.approx(expected, rel=0.005)
    assert "heel" in _violated(ds)


def test_overloaded_dock_floats_by_archimedes_and_breaks_its_limits() -> None:
    """The lift stalls below the pontoon deck: ρ L B T = dock + water + vessel (a box pontoon).

    The vessel rests on the blocks clear of the water, the dock is upright and at rest at the
    end (its pumps have run the tanks down to their suction), so its displacement equals the
    total mass plus the mooring chains' downward pull, and its draught is the displacement over
    ρ L B (the hull is a 150 m × 40 m box below the pontoon deck). The four chains hang about
    32 m from fairlead to seabed at 0.98 kN/m submerged: their pull is 1e-3 of the mass at most.
    """
    scenario, ds = run("overloaded_dock")
    end = ds.isel(time=-1)
    vessel = scenario.vessel.model.docking_condition.mass
    mass = float(end.total_mass) + vessel
    displacement = float(end.displacement)
    assert mass <= displacement <= mass * (1.0 + 1e-3)
    length, breadth = scenario.dock.hull_spec.length, scenario.dock.hull_spec.breadth
    assert float(end.dock_draft_mid) == pytest.approx(
        displacement / (scenario.rho * length * breadth), rel=1e-6
    )
    assert vessel > scenario.dock.operating.lifting_capacity
    assert {"lifted_mass", "freeboard_pontoon_cl"} <= _violated(ds)
    assert float(end.dock_draft_mid) > scenario.dock.operating.working_draft


def test_power_loss_mid_lift_keeps_the_water_in_the_dock() -> None:
    """Non-return valves on the pump discharges: after the blackout no sea enters or leaves.

    The tanks' total water is conserved to the closed valves' leak (1e-6 m²/s conductance,
    well under 1 m³ over the run); the water only moves between the tanks of each group through
    the frozen-open tank valves, which heels and trims the dock.
    """
    _, ds = run("power_loss_mid_lift")
    blackout = _phase_start(ds, 1) + 20 * 60.0
    after = ds.where(ds.time >= blackout + 60.0, drop=True)
    # stopped pumps: only the regularised laws' leak, under 1e-4 of the rated 0.667 m³/s
    np.testing.assert_allclose(after.pump_flow.values, 0.0, atol=1e-4 * 0.667)
    total = after.tank_water_total.values
    assert np.ptp(total) < 1.0
    assert np.ptp(after.water_from_sea.values) < 1.0
    assert {"heel", "trim"} <= _violated(ds)


def test_stuck_valves_flood_only_their_tanks() -> None:
    """After the tank valves close, only the tanks of the jammed valves (WS1–WS3) take water."""
    _, ds = run("valve_stuck_open_ballasting")
    hold = _phase_start(ds, 1)
    after = ds.where(ds.time >= hold + 60.0, drop=True)
    change = after.tank_volume.isel(time=-1) - after.tank_volume.isel(time=0)
    stuck = ["WS1", "WS2", "WS3"]
    assert (change.sel(tank=stuck) > 100.0).all()
    others = change.drop_sel(tank=stuck)
    assert float(np.abs(others).max()) < 1.0


def test_improper_sequence_trims_by_the_stern_to_the_capsize_limit() -> None:
    """The aft groups flood alone: the stern goes down until |trim| reaches the 5° limit."""
    scenario, ds = run("improper_valve_sequence")
    end = ds.isel(time=-1)
    assert abs(float(end.dock_trim)) == pytest.approx(scenario.limits.capsize_trim, abs=1e-6)
    assert float(end.dock_draft_aft) > float(end.dock_draft_fwd)
    # The trim limit (0.5°) is crossed long before the capsize limit; with the girder's
    # bending analysis the hogging of the flooded stern can be violated first.
    first = first_violation_of(ds)["criterion"]
    assert first in ("trim", "bending_moment", "deflection"), first
    trim_violation = float(ds["criterion_first_violation"].sel(criterion="trim"))
    assert np.isfinite(trim_violation) and trim_violation < float(end.time)


def test_cranes_roll_down_the_trim_and_trim_the_dock_further() -> None:
    """Both cranes, brakes failed, roll aft into the buffers; the trim grows by m Δx / (Δ GM_L).

    The dock is trimmed by the stern (negative trim) beyond atan μ_r (0.17°) when the power
    fails, so both cranes roll aft and end on the aft buffers (x_min, less the buffer spring's
    static compression, < 3 cm). At the end, at rest (5 % damping, 8 min after the impacts),
    the trim has changed from the initial equilibrium's by Σ m Δx / (Δ GM_L) of that
    equilibrium (its displacement and fluid GM_L): 2 % (the linear theory at 1°, with the wall
    tanks' free surfaces shifting as the trim doubles). The operating limit of 0.5° is first
    broken while the cranes roll, after the power loss and before they reach the buffers.
    """
    scenario, ds = run("crane_rolls_along_wall")
    cranes = [p for p in scenario.dock.lightship.point_masses if p.rail is not None]
    blackout = _phase_start(ds, 1)
    at_blackout = ds.sel(time=blackout)
    mu = cranes[0].rail.rolling_resistance
    assert abs(float(at_blackout.dock_trim)) > math.degrees(math.atan(mu))
    assert float(at_blackout.dock_trim) < 0.0  # by the stern: the cranes roll aft
    end = ds.isel(time=-1)
    for k, crane in enumerate(cranes):
        x = float(end.crane_position[k])
        assert crane.rail.x_min - 0.03 < x <= crane.rail.x_min
        assert abs(float(end.crane_velocity[k])) < 1e-3
    moment = sum(c.mass * (float(end.crane_position[k]) - c.position[0])
                 for k, c in enumerate(cranes))
    sim_ds0 = ds.isel(time=0)
    closed = float(sim_ds0.dock_trim) + math.degrees(
        moment / (float(sim_ds0.displacement) * float(sim_ds0.gm_l))
    )
    assert float(end.dock_trim) == pytest.approx(closed, rel=0.02)
    first = first_violation_of(ds)
    assert first["criterion"] == "trim"
    arrival = float(ds.time.where(ds.crane_position.min("crane") <= cranes[0].rail.x_min)
                    .min())
    assert blackout < first["time"] < arrival
