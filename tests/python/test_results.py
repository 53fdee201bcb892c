"""The results dataset, its netCDF file, summary and HTML report.

The dataset is the one of docs/api_contract.md, "Results dataset".
"""

from __future__ import annotations

import dataclasses
import datetime
import json
import math
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import xarray as xr

import floatdock as fd
from floatdock.critical_period import vessel_reference, virtual_gm_loss
from floatdock.report import figures_of, write_report
from floatdock.results import (
    DERIVED_VARIABLES,
    critical_period_of,
    read_results,
    results_dataset,
    summary_text,
    water_balance_error,
    write_results,
)
from floatdock.safety import SAFETY_VARIABLES

ROOT = Path(__file__).resolve().parents[2]
SCENARIOS = ROOT / "data" / "scenarios"

#: The names of docs/api_contract.md, "Results dataset", with their dimensions (besides time)
#: and units (m³ written m3).
API_VARIABLES: dict[str, tuple[tuple[str, ...], str]] = {
    "dock_draft_mid": ((), "m"),
    "dock_draft_aft": ((), "m"),
    "dock_draft_fwd": ((), "m"),
    "dock_heel": ((), "deg"),
    "dock_trim": ((), "deg"),
    "dock_yaw": ((), "deg"),
    "dock_position": (("xyz",), "m"),
    "tank_volume": (("tank",), "m3"),
    "tank_level": (("tank",), "m"),
    "tank_flow": (("tank",), "m3/s"),
    "valve_opening": (("valve",), "deg"),
    "valve_command": (("valve",), "deg"),
    "pump_flow": (("pump",), "m3/s"),
    "pump_head": (("pump",), "m"),
    "link_flow": (("link",), "m3/s"),
    "line_tension": (("line",), "N"),
    "gm_t": ((), "m"),
    "gm_l": ((), "m"),
    "free_surface_t": ((), "m"),
    "free_surface_l": ((), "m"),
    "kg": ((), "m"),
    "displacement": ((), "kg"),
    "total_mass": ((), "kg"),
    "freeboard_pontoon_cl": ((), "m"),
    "freeboard_pontoon_wing": ((), "m"),
    "freeboard_top_deck": ((), "m"),
    "water_from_sea": ((), "m3"),
    "tank_water_total": ((), "m3"),
}


def _run(scenario: fd.Scenario) -> xr.Dataset:
    sim, _, phases, status, message = fd.run_scenario(scenario)
    return results_dataset(sim, scenario, phases, status, message, wall_time=1.25)


@pytest.fixture(scope="module")
def decay() -> tuple[fd.Scenario, xr.Dataset]:
    """FD150 free heave decay, 300 s (unmoored: no mooring lines)."""
    scenario = fd.load_scenario(SCENARIOS / "free_decay_heave.toml")
    return scenario, _run(scenario)


@pytest.fixture(scope="module")
def deballast() -> tuple[fd.Scenario, xr.Dataset]:
    """The deballasting scenario, its phase cut to 600 s (pumps running, moored)."""
    scenario = fd.load_scenario(SCENARIOS / "deballasting.toml")
    phases = tuple(dataclasses.replace(p, max_duration=600.0) for p in scenario.phases)
    short = dataclasses.replace(scenario, phases=phases)
    return short, _run(short)


def test_names_dimensions_and_units(deballast: tuple[fd.Scenario, xr.Dataset]) -> None:
    scenario, ds = deballast
    # Every engine output is a variable (declared once in the engine), then the assessment.
    sim = fd.build_simulation(scenario)[0]
    engine = [str(spec["name"]) for spec in sim.output_catalog]
    assert list(ds.data_vars) == [*engine, *SAFETY_VARIABLES]
    assert set(API_VARIABLES) <= set(engine)
    for name, (dims, units) in API_VARIABLES.items():
        assert ds[name].dims == ("time", *dims), name
        assert ds[name].attrs["units"] == units, name
    assert ds["dock_velocity"].dims == ("time", "dof")
    assert ds["pump_running"].dims == ("time", "pump")
    assert ds["pump_running"].dtype == bool
    for name in ds.variables:
        if name in ds.data_vars or name == "time":
            assert ds[name].attrs.get("units"), name
        assert ds[name].attrs.get("long_name"), name
    assert ds["time"].attrs["units"] == "s"
    tanks = [t.name for t in scenario.dock.tanks]
    assert list(ds["tank"].values) == tanks
    assert ds.sizes["pump"] == 4 and ds.sizes["line"] == 4  # FD150: four pumps, four lines
    assert ds.sizes["valve"] == 40  # 32 tank, 4 flooding, 4 crossover valves (scenarios.md)
    assert list(ds["xyz"].values) == ["x", "y", "z"]
    assert ds.sizes["dof"] == 6


def test_attributes(deballast: tuple[fd.Scenario, xr.Dataset]) -> None:
    scenario, ds = deballast
    a = ds.attrs
    assert a["status"] == "completed" and a["message"] == ""
    assert a["floatdock_version"] == fd.__version__
    assert a["scenario"] == scenario.text and a["scenario_name"] == "deballasting"
    assert datetime.datetime.fromisoformat(a["created"]).tzinfo is not None
    assert "Body frame" in a["conventions"] and "Earth frame" in a["conventions"]
    assert "starboard down" in a["conventions"] and "bow down" in a["conventions"]
    phases = json.loads(a["phases"])
    assert phases == [
        {"name": "deballast", "start": 0.0, "end": pytest.approx(600.0), "reason": "max_duration"}
    ]
    assert isinstance(json.loads(a["events"]), list)
    assert json.loads(a["ida_statistics"])["steps"] > 0
    assert isinstance(a["water_balance_error"], float)
    assert a["wall_time"] == 1.25


def test_values_follow_the_run(deballast: tuple[fd.Scenario, xr.Dataset]) -> None:
    _, ds = deballast
    time = ds["time"].values
    assert time[0] == 0.0 and time[-1] == pytest.approx(600.0)
    # The scenario starts every pump at t = 0; the dataset's pump_running is speed > 0.
    np.testing.assert_array_equal(ds["pump_running"].values, ds["pump_speed"].values > 0.0)
    assert ds["pump_running"].values[-1].all()
    # Pumping water out: the tanks lose water and the dock rises from 13.0 m.
    assert ds["dock_draft_mid"].values[0] == pytest.approx(13.0, abs=1e-6)
    assert ds["dock_draft_mid"].values[-1] < 12.9
    assert ds["water_from_sea"].values[-1] < 0.0
    np.testing.assert_allclose(
        ds["tank_water_total"].values, ds["tank_volume"].values.sum(axis=1), rtol=1e-12
    )


@pytest.mark.parametrize("case", ["decay", "deballast"])
def test_water_balance(case: str, request: pytest.FixtureRequest) -> None:
    """Water is conserved: the tanks change only by what comes from the sea.

    W_sea is integrated by IDA from the same network flows as the tank volumes, so the two can
    differ only by round-off; 1e-9 of the water in the tanks is far above double round-off over
    a few thousand steps (about 1e-13) and far below any physical leak.
    """
    _, ds = request.getfixturevalue(case)
    assert ds.attrs["water_balance_error"] < 1e-9


def test_water_balance_error_by_hand() -> None:
    volume = np.array([[10.0, 10.0], [9.0, 10.0], [8.0, 10.0]])  # Σ: 20, 19, 18 m³
    sea = np.array([0.0, -1.0, -1.5])  # 0.5 m³ unaccounted for at the end
    assert water_balance_error(volume, sea) == pytest.approx(0.5 / 20.0)
    assert water_balance_error(np.zeros((0, 2)), np.zeros(0)) == 0.0
    assert water_balance_error(np.zeros((2, 1)), np.array([0.0, 0.25])) == pytest.approx(0.25)


def test_empty_dimensions(decay: tuple[fd.Scenario, xr.Dataset], tmp_path: Path) -> None:
    _, ds = decay
    assert ds.sizes["line"] == 0  # mooring = false
    assert ds["line_tension"].shape == (ds.sizes["time"], 0)
    xr.testing.assert_identical(read_results(write_results(ds, tmp_path / "r.nc")), ds)


def test_netcdf_round_trip(deballast: tuple[fd.Scenario, xr.Dataset], tmp_path: Path) -> None:
    _, ds = deballast
    path = write_results(ds, tmp_path / "results.nc")
    assert path.read_bytes()[:4] == b"\x89HDF"  # netCDF-4 is HDF5
    back = read_results(path)
    xr.testing.assert_identical(back, ds)
    assert back["pump_running"].dtype == bool


def test_attributes_are_made_netcdf_safe(
    decay: tuple[fd.Scenario, xr.Dataset], tmp_path: Path
) -> None:
    _, ds = decay
    ds = ds.assign_attrs(flag=True, settings={"a": 1}, nothing=None)
    back = read_results(write_results(ds, tmp_path / "r.nc"))
    assert back.attrs["flag"] == 1
    assert json.loads(back.attrs["settings"]) == {"a": 1}
    assert back.attrs["nothing"] == ""
    assert ds.attrs["flag"] is True  # the dataset itself is left alone


class _Truncated:
    """A simulation whose record holds only its first ``rows`` output times."""

    def __init__(self, sim: fd.Simulation, rows: int) -> None:
        self._sim, self._rows = sim, rows

    def record(self) -> dict[str, np.ndarray]:
        return {key: value[: self._rows] for key, value in self._sim.record().items()}

    def __getattr__(self, name: str) -> Any:
        return getattr(self._sim, name)


@pytest.mark.parametrize("rows", [0, 1])
def test_a_run_that_failed_at_once(rows: int, tmp_path: Path) -> None:
    scenario = fd.load_scenario(SCENARIOS / "free_decay_heave.toml")
    sim, _, _ = fd.build_simulation(scenario)  # started, not run: one output time
    ds = results_dataset(_Truncated(sim, rows), scenario, [], "solver_failure", "at once")
    assert ds.sizes["time"] == rows and ds.sizes["tank"] == 32
    assert ds.attrs["water_balance_error"] == 0.0
    xr.testing.assert_identical(read_results(write_results(ds, tmp_path / "r.nc")), ds)
    text = summary_text(ds)
    assert "solver_failure: at once" in text
    report = write_report(ds, tmp_path / "report")
    assert report.read_text().count("data:image/png;base64,") == len(figures_of(ds))


def test_summary_text(deballast: tuple[fd.Scenario, xr.Dataset]) -> None:
    _, ds = deballast
    text = summary_text(ds)
    lines = text.splitlines()
    assert len(lines) <= 40
    assert lines[1].split() == ["status", "completed"]
    assert "deballast" in text and "max_duration" in text  # the phase and its end reason
    assert "wall time 1.25 s" in text
    assert "min GM_T" in text and "freeboard top deck" in text
    assert "AP.pump" in text and "water balance error" in text
    final = f"{ds['dock_draft_mid'].values[-1]:.3f}"
    assert any(line.startswith("draught mid") and final in line for line in lines)


def test_summary_of_a_file(deballast: tuple[fd.Scenario, xr.Dataset], tmp_path: Path) -> None:
    _, ds = deballast
    back = read_results(write_results(ds, tmp_path / "r.nc"))
    assert summary_text(back) == summary_text(ds)


def test_report(deballast: tuple[fd.Scenario, xr.Dataset], tmp_path: Path) -> None:
    _, ds = deballast
    path = write_report(ds, tmp_path / "out")
    assert path == tmp_path / "out" / "report.html"
    text = path.read_text()
    assert text.startswith("<!DOCTYPE html>")
    assert "deballasting" in text and "completed" in text and "water balance error" in text
    assert text.count('src="data:image/png;base64,') == len(figures_of(ds)) == 16
    assert 'src="figures/' not in text  # self-contained
    for stem, _, _ in figures_of(ds):
        png = tmp_path / "out" / "figures" / f"{stem}.png"
        assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n", stem


def test_simulate_returns_the_dataset() -> None:
    scenario = fd.load_scenario(SCENARIOS / "free_decay_heave.toml")
    ds = fd.simulate(scenario, progress=False)
    assert isinstance(ds, xr.Dataset)
    assert ds.attrs["status"] == "completed"
    assert ds["time"].values[-1] == pytest.approx(300.0)


# ---- a run with a vessel ----------------------------------------------------------------------

#: The vessel names of docs/api_contract.md (and the engine's other vessel outputs) with
#: dimensions and units.
VESSEL_API: dict[str, tuple[tuple[str, ...], str]] = {
    "vessel_draft_mid": ((), "m"),
    "vessel_draft_aft": ((), "m"),
    "vessel_draft_fwd": ((), "m"),
    "vessel_heel": ((), "deg"),
    "vessel_trim": ((), "deg"),
    "vessel_yaw": ((), "deg"),
    "vessel_position": (("xyz",), "m"),
    "vessel_displacement": ((), "kg"),
    "rope_tension": (("rope",), "N"),
    "fender_force": (("fender",), "N"),
    "block_force": (("block",), "N"),
    "block_penetration": (("block",), "m"),
    "block_slip": (("block",), "m/s"),
    "block_load_fraction": ((), "1"),
    "gm_t_system": ((), "m"),
    "aft_block_force": ((), "N"),
    "virtual_gm_loss": ((), "m"),
}

#: docs/reference_dock.md: RV115 8000 t; FD150's blocks: 45 keel blocks on y = 0 every 2.5 m from
#: x = 20 to 130, 15 side blocks per side at y = ±4.5 every 5 m from x = 40 to 110.
VESSEL_MASS = 8.0e6
KEEL_X = [20.0 + 2.5 * i for i in range(45)]
SIDE_X = [40.0 + 5.0 * i for i in range(15)]


@pytest.fixture(scope="module")
def docking(shipped_runs) -> tuple[fd.Scenario, xr.Dataset]:
    """vessel_docking_manual.toml, run to its end (about 3 s of wall time for 2.2 h simulated).

    The docking without ballast control (vessel_docking.toml's controller is validated in
    tests/validation/test_ballast_control.py); the session's shared run (tests/conftest.py).
    """
    run = shipped_runs("vessel_docking_manual")
    return run.scenario, run.dataset(wall_time=1.25)


def test_vessel_variables(docking: tuple[fd.Scenario, xr.Dataset]) -> None:
    scenario, ds = docking
    sim = fd.build_simulation(scenario)[0]
    engine = [str(spec["name"]) for spec in sim.output_catalog]
    assert list(ds.data_vars) == [*engine, *DERIVED_VARIABLES, *SAFETY_VARIABLES]
    assert set(VESSEL_API) <= set(engine) | set(DERIVED_VARIABLES)
    for name, (dims, units) in VESSEL_API.items():
        assert ds[name].dims == ("time", *dims), name
        assert ds[name].attrs["units"] == units, name
        assert ds[name].attrs["long_name"], name
    assert ds["vessel_velocity"].dims == ("time", "dof")
    names = [f"K{i:02d}" for i in range(1, 46)]
    names += [f"SP{i:02d}" for i in range(1, 16)] + [f"SS{i:02d}" for i in range(1, 16)]
    assert list(ds["block"].values) == names
    np.testing.assert_allclose(ds["block_x"].values, KEEL_X + SIDE_X + SIDE_X, rtol=1e-12)
    np.testing.assert_allclose(
        ds["block_y"].values, [0.0] * 45 + [4.5] * 15 + [-4.5] * 15, rtol=0, atol=1e-12
    )
    ropes = [r.name for r in scenario.vessel.model.mooring.ropes]
    fenders = [f.name for f in scenario.vessel.model.mooring.fenders]
    assert list(ds["rope"].values) == ropes and len(ropes) == 8
    assert list(ds["fender"].values) == fenders and len(fenders) == 8
    assert ds.attrs["vessel_name"] == "RV115" and ds.attrs["vessel_mass"] == VESSEL_MASS
    assert ds.attrs["vessel_on_blocks"] is False


def test_no_vessel_variables_without_a_vessel(deballast: tuple[fd.Scenario, xr.Dataset]) -> None:
    _, ds = deballast
    assert not (set(VESSEL_API) | set(DERIVED_VARIABLES)) & set(ds.variables)
    assert not {"block", "rope", "fender"} & set(ds.coords)
    assert "critical_period" not in ds.attrs and critical_period_of(ds) == {}


def test_the_keel_offset_output_is_the_keel_seen_from_the_dock(
    docking: tuple[fd.Scenario, xr.Dataset],
) -> None:
    """vessel_keel_offset, declared in the engine, against an independent computation.

    The same offset computed here from the bodies' recorded poses
    (floatdock.safety.vessel_lateral_offset: the rotations rebuilt from heel, trim and yaw in
    degrees): equal to 1e-9 m, the round trip through degrees.
    """
    from floatdock.safety import vessel_lateral_offset

    scenario, ds = docking
    lcg = scenario.vessel.model.docking_condition.lcg
    expected = vessel_lateral_offset(ds, lcg)
    assert ds["vessel_keel_offset"].attrs["units"] == "m"
    np.testing.assert_allclose(ds["vessel_keel_offset"].values, expected, rtol=0, atol=1e-9)
    assert np.abs(expected).max() > 1e-4  # the vessel does move sideways a little


def test_the_vessel_lands_and_the_blocks_take_its_weight(
    docking: tuple[fd.Scenario, xr.Dataset],
) -> None:
    """The vessel lands and the blocks take its weight.

    The vessel starts afloat (blocks unloaded, displacement = its mass) and ends on the
    blocks out of the water (the dock at 2.7 m, its keel 3.4 m above the water: displacement 0):
    the block forces then carry its weight. The dock heels 0.64° at the end, so the normals
    tilt: Σ normal forces = W / cos(heel) (6e-5 above W) plus the winches' vertical pull (8 ×
    50 kN at a few degrees), well inside 1e-3.
    """
    _, ds = docking
    weight = VESSEL_MASS * 9.80665
    assert ds["block_load_fraction"].values[0] == 0.0
    assert np.all(ds["block_force"].values[0] == 0.0)
    assert ds["vessel_displacement"].values[0] == pytest.approx(VESSEL_MASS, rel=1e-3)
    assert ds["vessel_displacement"].values[-1] == 0.0
    assert ds["block_load_fraction"].values[-1] == pytest.approx(1.0, abs=1e-3)
    assert ds["block_force"].values[-1].sum() == pytest.approx(weight, rel=1e-3)
    assert np.all(ds["block_force"].values >= 0.0)  # compression only
    assert np.all(ds["rope_tension"].values >= 0.0) and np.all(ds["fender_force"].values >= 0.0)


def test_critical_period_timeline(docking: tuple[fd.Scenario, xr.Dataset]) -> None:
    _, ds = docking
    cp = critical_period_of(ds)
    assert cp["kind"] == "docking"
    time = ds["time"].values
    blf = ds["block_load_fraction"].values
    k = int(np.argmax(blf > 0.0))  # the first output with a block load
    assert time[k - 1] <= cp["first_contact_time"] <= time[k]
    # The first block to touch is a keel block under the stern, the aft-most loaded one.
    force = ds["block_force"].values
    loaded = np.flatnonzero(force[k] > 0.0)
    assert cp["first_contact_block"] == str(ds["block"].values[loaded[0]])
    assert cp["first_contact_block"].startswith("K")
    assert cp["first_contact_block_x"] == ds["block_x"].values[loaded[0]]
    # The phases end at the stop conditions on the block load fraction (0.001 and 0.999).
    phases = {p["name"]: p for p in json.loads(ds.attrs["phases"])}
    assert phases["deballast_to_touch"]["end"] == pytest.approx(cp["first_contact_time"], abs=10)
    assert cp["fully_landed_time"] == pytest.approx(phases["critical_period"]["end"], abs=1e-6)
    assert cp["first_contact_time"] < cp["keel_landed_time"] < cp["fully_landed_time"]
    # The keel landed: the vessel's trim follows the dock's.
    j = int(np.searchsorted(time, cp["keel_landed_time"]))
    relative = ds["vessel_trim"].values[j] - ds["dock_trim"].values[j]
    assert abs(relative) <= 0.01
    # The peak upthrust is the first block's largest force between contact and keel landing.
    window = (time >= time[k]) & (time <= cp["keel_landed_time"])
    first = list(ds["block"].values).index(cp["first_contact_block"])
    assert cp["peak_upthrust"] == pytest.approx(force[window, first].max(), rel=1e-12)
    assert cp["peak_upthrust"] > 0.0
    gm_sys = ds["gm_t_system"].values[time >= time[k]]
    assert cp["min_gm_t_system"] == pytest.approx(gm_sys.min(), rel=1e-12)
    end = cp["freeboards_at_end"]
    assert end["pontoon_cl"] == pytest.approx(ds["freeboard_pontoon_cl"].values[-1], rel=1e-12)
    assert set(cp["freeboards_at_landing"]) == {"top_deck", "pontoon_cl", "pontoon_wing"}


def test_vessel_reference_against_the_specification(
    docking: tuple[fd.Scenario, xr.Dataset],
) -> None:
    """The vessel's free-floating figures against the specification.

    docs/reference_dock.md: 8000 t, KG 7.5 m, mean draught about 4.8 m with 1.0 m trim by the
    stern (0.5° over 115 m); MCTC = Δ GM_L / (100 L) by definition.
    """
    scenario, ds = docking
    ref = critical_period_of(ds)["vessel"]
    assert (ref["mass"], ref["kg"], ref["length"]) == (VESSEL_MASS, 7.5, 115.0)
    assert ref["draft"] == pytest.approx(4.8, abs=0.05)
    assert math.radians(-ref["trim"]) * 115.0 == pytest.approx(1.0, abs=0.1)
    assert ref["mctc"] == pytest.approx(8000.0 * ref["gml"] / (100.0 * 115.0), rel=1e-12)
    assert ref == dataclasses.asdict(vessel_reference(scenario.vessel.model))


def test_the_two_textbook_gm_losses_give_one_righting_moment(
    docking: tuple[fd.Scenario, xr.Dataset],
) -> None:
    """The two textbook forms of the virtual loss of GM give one righting moment.

    P KM / W and P KG / (W − P) are the same righting moment W GM − P KM per radian
    (Derrett & Barrass): W (GM − P KM/W) = (W − P)(GM − P KG/(W − P)) when KM is unchanged.
    """
    scenario, ds = docking
    cp = critical_period_of(ds)
    ref = vessel_reference(scenario.vessel.model)
    p = cp["peak_upthrust"]
    by_km, by_kg = virtual_gm_loss(ref, p)
    assert cp["virtual_gm_loss"] == pytest.approx(float(by_km), rel=1e-12)
    assert cp["virtual_gm_loss_kg_form"] == pytest.approx(float(by_kg), rel=1e-12)
    w = ref.weight
    assert w * (ref.gmt - by_km) == pytest.approx((w - p) * (ref.gmt - by_kg), rel=1e-12)
    loss = ds["virtual_gm_loss"].values
    inside = np.isfinite(loss)
    assert inside.any()
    np.testing.assert_allclose(
        loss[inside], ds["aft_block_force"].values[inside] * ref.kmt / w, rtol=1e-12
    )
    time = ds["time"].values[inside]
    assert time.min() >= cp["first_contact_time"] - 1e-9
    assert time.max() <= cp["keel_landed_time"] + 1e-9


def test_aft_block_force(docking: tuple[fd.Scenario, xr.Dataset]) -> None:
    _, ds = docking
    force = ds["block_force"].values
    x = ds["block_x"].values
    aft = ds["aft_block_force"].values
    for i in range(0, ds.sizes["time"], 37):
        loaded = force[i] > 0.0
        if not loaded.any():
            assert np.isnan(aft[i])
            continue
        candidates = np.flatnonzero(loaded & (x == x[loaded].min()))
        assert aft[i] == force[i, candidates[0]]


def test_vessel_summary(docking: tuple[fd.Scenario, xr.Dataset], tmp_path: Path) -> None:
    _, ds = docking
    text = summary_text(ds)
    lines = text.splitlines()
    assert len(lines) <= 40
    cp = critical_period_of(ds)
    assert f"first contact {cp['first_contact_time']:.1f} s at {cp['first_contact_block']}" in text
    assert f"fully landed {cp['fully_landed_time']:.1f} s" in text
    assert f"peak P {cp['peak_upthrust'] / 1e6:.3f} MN" in text
    assert "virtual GM" in text and "system GM_T" in text and "freeboards    at landing" in text
    assert "water balance error" in lines[-1]  # nothing cut off
    back = read_results(write_results(ds, tmp_path / "r.nc"))
    xr.testing.assert_identical(back, ds.assign_attrs(vessel_on_blocks=0))
    assert summary_text(back) == text
    assert critical_period_of(back) == cp


@pytest.mark.slow  # every figure of a docking
def test_vessel_report(docking: tuple[fd.Scenario, xr.Dataset], tmp_path: Path) -> None:
    _, ds = docking
    path = write_report(ds, tmp_path / "out")
    text = path.read_text()
    assert text.count('src="data:image/png;base64,') == len(figures_of(ds)) == 21
    for stem, _, _ in figures_of(ds):
        png = tmp_path / "out" / "figures" / f"{stem}.png"
        assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n", stem
        assert f'id="{stem}"' in text
    assert (
        text.index('id="heel_trim"')
        < text.index('id="vessel_pose"')
        < text.index('id="tank_volumes"')
    )


@pytest.mark.parametrize("rows", [0, 1])
def test_a_vessel_run_that_failed_at_once(rows: int, tmp_path: Path) -> None:
    scenario = fd.load_scenario(SCENARIOS / "vessel_docking.toml")
    sim, _, _ = fd.build_simulation(scenario)
    ds = results_dataset(_Truncated(sim, rows), scenario, [], "solver_failure", "at once")
    assert ds.sizes["time"] == rows and ds.sizes["block"] == 75
    assert ds["block_force"].shape == (rows, 75)
    assert critical_period_of(ds).get("first_contact_time") is None
    xr.testing.assert_identical(
        read_results(write_results(ds, tmp_path / "r.nc")), ds.assign_attrs(vessel_on_blocks=0)
    )
    assert "never touched" in summary_text(ds)
    report = write_report(ds, tmp_path / "report")
    assert report.read_text().count("data:image/png;base64,") == len(figures_of(ds))
