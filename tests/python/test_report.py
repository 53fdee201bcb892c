"""The HTML report (floatdock.report): its figures, what it leaves out, and the numbers it draws.

The figures of results other issues add (girder, safety criteria) are drawn here from synthetic
variables with closed-form envelopes, so that they are tested before the engine writes them.
The figures drawn from the dock model are checked against the run: the pump curves of the dock
file through the engine's operating points, the GZ curves through the run's heel, trim and GM.
"""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

import floatdock as fd
from floatdock.assembly import PUMP_REGULARISATION_FRACTION
from floatdock.report import (
    FIGURES,
    VESSEL_FIGURES,
    critical_instants,
    figure_girder_envelopes,
    figure_safety_timeline,
    figure_tank_volumes,
    figures_of,
    scenario_of,
    write_report,
)
from floatdock.report._axes import HEAT_MAP_COLUMNS
from floatdock.report.catalogue import NEEDS_SCENARIO
from floatdock.report.hydraulics import pump_head, pump_models
from floatdock.report.safety import worst_in_blocks
from floatdock.report.stability import GzModel
from floatdock.report.tanks import plan_instants
from floatdock.results import read_results, results_dataset, write_results
from floatdock.safety import SAFETY_VARIABLES, with_safety_assessment

ROOT = Path(__file__).resolve().parents[2]
SCENARIOS = ROOT / "data" / "scenarios"
PNG = b"\x89PNG\r\n\x1a\n"

#: Stations and amplitudes of the synthetic girder: w = a(t) sin(πx/L), M = b(t) sin(πx/L).
LENGTH = 150.0
DEFLECTION = (-0.02, 0.05)  # m, least and largest a(t)
MOMENT = (-1.0e8, 3.0e8)  # N·m, least and largest b(t)

#: The synthetic criteria: a single-sample heel violation at this output index.
VIOLATION_INDEX = 37


def _run(scenario: fd.Scenario) -> xr.Dataset:
    sim, _, phases, status, message = fd.run_scenario(scenario)
    return results_dataset(sim, scenario, phases, status, message)


@pytest.fixture(scope="module")
def deballast() -> tuple[fd.Scenario, xr.Dataset]:
    """The deballasting scenario cut to 600 s (61 output times, pumps running)."""
    scenario = fd.load_scenario(SCENARIOS / "deballasting.toml")
    phases = tuple(dataclasses.replace(p, max_duration=600.0) for p in scenario.phases)
    short = dataclasses.replace(scenario, phases=phases)
    return short, _run(short)


@pytest.fixture(scope="module")
def docking(shipped_runs) -> tuple[fd.Scenario, xr.Dataset]:
    """vessel_docking.toml run to its end: RV115 lands on the blocks, FD150 rises to 2.7 m.

    The session's shared run (tests/conftest.py); about 40 s on a busy 2-core machine, so the
    tests that use it are marked slow.
    """
    run = shipped_runs("vessel_docking")
    return run.scenario, run.dataset()


def without_girder_and_criteria(ds: xr.Dataset) -> xr.Dataset:
    """``ds`` without its girder results and safety assessment (a run of neither)."""
    girder = [n for n in ds.data_vars if "station" in ds[n].dims]
    girder += ["monitored_deflection", "girder_load_imbalance", "girder_iterations"]
    names = [*girder, *SAFETY_VARIABLES]
    coords = [c for c in ds.coords if c == "station" or str(c).startswith("criterion")]
    out = ds.drop_vars([n for n in names if n in ds] + coords)
    for key in ("girder_coupling", "allowable_deflection", "allowable_bending_moment"):
        out.attrs.pop(key, None)
    return out


def with_girder_and_criteria(ds: xr.Dataset) -> xr.Dataset:
    """``ds`` with synthetic girder results of known envelopes, assessed by floatdock.safety.

    w = a(t) sin(πx/L) and M = b(t) sin(πx/L) (a, b linear in time between DEFLECTION and
    MOMENT), allowables 40 mm and 400 MN·m (the deflection exceeds it late in the run), and
    the heel pushed to 1.5° at one output time (the heel limit is 1°): a one-sample violation.
    """
    out = without_girder_and_criteria(ds)
    n = out.sizes["time"]
    x = np.linspace(0.0, LENGTH, 31)
    shape = np.sin(np.pi * x / LENGTH)
    a = np.linspace(*DEFLECTION, n)
    b = np.linspace(*MOMENT, n)
    time_station = ("time", "station")
    out = out.assign_coords(station=("station", x, {"units": "m"}))
    out = out.assign(
        deflection=(time_station, np.outer(a, shape), {"units": "m"}),
        bending_moment=(time_station, np.outer(b, shape), {"units": "N m"}),
        shear_force=(
            time_station,
            np.outer(b, np.pi / LENGTH * np.cos(np.pi * x / LENGTH)),
            {"units": "N"},
        ),
        stress_deck=(time_station, np.outer(-b, shape) / 2.0, {"units": "Pa"}),
        stress_bottom=(time_station, np.outer(b, shape) / 2.5, {"units": "Pa"}),
    )
    out.attrs.update(
        girder_coupling="one_way", allowable_deflection=0.04, allowable_bending_moment=4.0e8
    )
    heel = np.asarray(out["dock_heel"].values, dtype=float).copy()
    heel[VIOLATION_INDEX] = 1.5
    out["dock_heel"] = out["dock_heel"].copy(data=heel)
    return with_safety_assessment(out)


def test_the_report_has_every_figure(deballast: tuple[fd.Scenario, xr.Dataset], tmp_path: Path):
    _, ds = deballast
    full = with_girder_and_criteria(ds)
    path = write_report(full, tmp_path)
    text = path.read_text()
    stems = [stem for stem, _, _ in figures_of(full)]
    assert stems == [stem for stem, _, _ in FIGURES]  # every figure, in order
    assert text.count('src="data:image/png;base64,') == len(stems) == 16
    for stem in stems:
        assert (tmp_path / "figures" / f"{stem}.png").read_bytes()[:8] == PNG, stem
        assert f'id="{stem}"' in text and f'href="#{stem}"' in text
    assert 'src="figures/' not in text  # self-contained
    assert "<table class='criteria'>" in text
    heel_row = text[text.index("<td>heel</td>") :].split("</tr>")[0]
    first = float(full["criterion_first_violation"].sel(criterion="heel"))
    assert 360.0 < first <= 370.0  # between the output times around the one bad sample
    assert "VIOLATED" in heel_row and f"{first:.0f} s" in heel_row and "≤ 1 deg" in heel_row
    assert "-0.5 deg" in heel_row  # worst margin: 1° − 1.5°
    assert "not available" not in text


def test_optional_figures_are_left_out(deballast: tuple[fd.Scenario, xr.Dataset]):
    _, ds = deballast
    ds = without_girder_and_criteria(ds)
    stems = [stem for stem, _, _ in figures_of(ds)]
    for stem in ("safety_timeline", "girder_envelopes", "girder_history"):
        assert stem not in stems
    assert {"tank_plan", "tank_groups", "pump_curves", "gz_curves", "mooring_lines"} <= set(stems)
    without = [stem for stem, _, _ in figures_of(ds, None)]
    assert [s for s in stems if s not in without] == list(NEEDS_SCENARIO)


def test_the_report_of_a_moved_file(deballast: tuple[fd.Scenario, xr.Dataset], tmp_path: Path):
    """results.nc read back with its scenario file gone: no dock-model figures, a note.

    The other figures are drawn, from the girder and criteria variables read back from the
    file (their attributes made netCDF-safe).
    """
    _, ds = deballast
    full = with_girder_and_criteria(ds)
    full.attrs.update(scenario_source="/nonexistent/mine.toml", scenario_name="mine")
    back = read_results(write_results(full, tmp_path / "results.nc"))
    stems = [s for s, _, _ in figures_of(back)]
    assert stems == [s for s, _, _ in FIGURES if s not in NEEDS_SCENARIO]
    text = write_report(back, tmp_path / "out").read_text()
    assert "/nonexistent/mine.toml is not available" in text
    assert text.count("data:image/png") == len(stems)


def test_scenario_of(deballast: tuple[fd.Scenario, xr.Dataset]):
    scenario, ds = deballast
    found = scenario_of(ds)
    assert found is not None and found.dock.name == "FD150" and found.text == scenario.text
    changed = ds.assign_attrs(scenario=ds.attrs["scenario"] + "\n# edited\n")
    assert scenario_of(changed) is None  # the file no longer holds the run's text
    moved = ds.assign_attrs(scenario_source="/nonexistent/deballasting.toml")
    assert scenario_of(moved) is not None  # the shipped scenario of the same name
    nowhere = moved.assign_attrs(scenario_name="not_shipped")
    assert scenario_of(nowhere) is None


def test_operating_points_lie_on_the_dock_files_pump_curves(
    deballast: tuple[fd.Scenario, xr.Dataset],
):
    """The report's pump curves pass through the engine's operating points at rated speed.

    The curve drawn is H = H₀ − (H₀ − H_r)(Q/Q_r)², from the dock file's shut-off and rated
    figures, up to the run-out flow Q_max (the dock file's, 1.2 Q_r by default). The engine
    solves H₀ + a₂ Q √(Q² + Q_ε²), the regularised Q|Q| (hydraulics/pipe_network.hpp) with
    Q_ε = PUMP_REGULARISATION_FRACTION × Q_r: with that term the heads agree to round-off
    (1e-9 m); the curve drawn is 3e-6 m off, a₂Q_ε²/2. Where the engine's run-out flag is set
    the flow is held at Q_max (docs/physics.md §6: the curve continues vertically there) and the
    head lies below the curve.
    """
    scenario, ds = deballast
    models = pump_models(scenario)
    assert set(models) == {"AP.pump", "AS.pump", "FP.pump", "FS.pump"}
    for pump, model in models.items():
        assert model.shutoff_head == 18.0 and model.rated_head == 12.0
        assert model.rated_flow == pytest.approx(2400.0 / 3600.0)
        speed = ds["pump_speed"].sel(pump=pump).values
        running = speed == 1.0
        assert running.sum() >= 60
        flow = ds["pump_flow"].sel(pump=pump).values[running]
        head = ds["pump_head"].sel(pump=pump).values[running]
        runout = ds["pump_runout"].sel(pump=pump).values[running].astype(bool)
        rated = 2400.0 / 3600.0
        assert model.max_flow == pytest.approx(1.2 * rated)
        assert flow.max() <= model.max_flow * (1.0 + 1e-9)
        closed_form = 18.0 - 6.0 * (flow / rated) ** 2
        np.testing.assert_allclose(pump_head(model.coefficients, flow), closed_form, atol=1e-12)
        q_eps = PUMP_REGULARISATION_FRACTION * rated
        regularised = 18.0 - 6.0 * flow * np.sqrt(flow**2 + q_eps**2) / rated**2
        # below the run-out's band (0.1 % of Q_max): on the curve
        within = flow < 0.999 * model.max_flow
        assert within.sum() >= 10
        np.testing.assert_allclose(head[within], regularised[within], atol=1e-9)
        np.testing.assert_allclose(
            head[within], closed_form[within], atol=6.0 * q_eps**2 / rated**2
        )
        np.testing.assert_allclose(flow[runout], model.max_flow, rtol=1e-3)
        assert np.all(head[runout] < closed_form[runout])


def test_gz_model_is_the_simulated_dock(deballast: tuple[fd.Scenario, xr.Dataset]):
    """The report's GZ model at t = 0 floats as the run does, with the run's GM_T as its slope.

    At t = 0 the dock floats in the static equilibrium the engine set up ("level" ballast at
    13.0 m): the GZ model (lightship, tank volumes of that time) must float at the same
    draught upright.

    Slope: GZ(φ)/sin φ = GM + BM tan²φ / 2 for a wall-sided hull; at φ = 0.25° with BM ≈ 10 m
    the second term is 1e-4 m, 1e-5 of GM; 1e-4 relative.
    """
    scenario, ds = deballast
    curve = GzModel(scenario).curve(ds, 0, [0.0, 0.25])
    assert curve.converged.all()
    assert curve.draft[0] == pytest.approx(float(ds["dock_draft_mid"].values[0]), abs=1e-6)
    slope = curve.gz[1] / math.sin(math.radians(0.25))
    assert slope == pytest.approx(float(ds["gm_t"].values[0]), rel=1e-4)


@pytest.mark.slow
def test_gz_with_the_vessel_landed_is_the_runs_system(
    docking: tuple[fd.Scenario, xr.Dataset],
):
    """With the vessel landed, the GZ model balances at the run's heel and trim.

    At the end of the docking the blocks carry the vessel (block_load_fraction 1): the GZ
    model (dock + vessel as cargo at its CoG, moved into the dock frame) must balance at the
    run's heel and trim, with the run's system GM_T as its slope.

    The run ends at its stop condition with the pumps running (the dock still rising, about
    1 mm per output interval at the end), not at rest: hence 0.01° on heel (GM_T ≈ 38 m: 0.01°
    is a 7 mm shift of G), 0.001° on trim, 1 % on GM and 1 cm on draught.
    """
    scenario, ds = docking
    end = ds.sizes["time"] - 1
    assert float(ds["block_load_fraction"].values[end]) == pytest.approx(1.0, abs=1e-3)
    heels = np.arange(-1.0, 2.01, 0.25)
    curve = GzModel(scenario).curve(ds, end, heels)
    assert curve.converged.all()
    heel = float(np.interp(0.0, curve.gz, curve.heel))  # GZ rises through 0 at equilibrium
    assert heel == pytest.approx(float(ds["dock_heel"].values[end]), abs=0.01)
    trim = float(np.interp(heel, curve.heel, curve.trim))
    assert trim == pytest.approx(float(ds["dock_trim"].values[end]), abs=1e-3)
    # The slope at the equilibrium from ±0.01°: the tanks the controller leaves nearly empty
    # (17 of them under 5 m³) hold water wedges whose free-surface moment changes within a
    # fraction of a degree, so a ±0.25° difference is 3 % steeper than GM (±0.03°: 0.2 %).
    near = GzModel(scenario).curve(ds, end, [heel - 0.01, heel + 0.01])
    slope = (near.gz[1] - near.gz[0]) / math.radians(0.02)
    assert slope == pytest.approx(float(ds["gm_t_system"].values[end]), rel=0.01)
    draft = float(np.interp(heel, curve.heel, curve.draft))
    assert draft == pytest.approx(float(ds["dock_draft_mid"].values[end]), abs=0.01)


@pytest.mark.slow
def test_vessel_report(docking: tuple[fd.Scenario, xr.Dataset], tmp_path: Path):
    _, ds = docking
    text = write_report(ds, tmp_path).read_text()
    stems = [stem for stem, _, _ in figures_of(ds)]
    at = stems.index("heel_trim") + 1
    assert stems[at : at + len(VESSEL_FIGURES)] == [s for s, _, _ in VESSEL_FIGURES]
    assert text.count("data:image/png;base64,") == len(stems) == 21
    for stem in stems:
        assert (tmp_path / "figures" / f"{stem}.png").read_bytes()[:8] == PNG, stem
    labels = [label for label, _ in critical_instants(ds)]
    assert labels[0] == "start" and labels[-1] == "end"
    assert "peak upthrust" in labels and any("keel landed" in label for label in labels)


def test_critical_instants_by_hand(deballast: tuple[fd.Scenario, xr.Dataset]):
    _, ds = deballast
    n = ds.sizes["time"]
    heel = np.zeros(n)
    heel[20] = -0.3  # largest |heel| (port down)
    gm = np.full(n, 5.0)
    gm[20] = 2.0  # least GM at the same instant
    gm[0] = 4.0
    synthetic = ds.assign(dock_heel=("time", heel), gm_t=("time", gm))
    assert critical_instants(synthetic) == [
        ("start", 0),
        ("least GM_T, largest |heel|", 20),
        ("end", n - 1),
    ]
    assert critical_instants(synthetic.isel(time=slice(0, 0))) == []


def test_plan_instants(deballast: tuple[fd.Scenario, xr.Dataset]):
    _, ds = deballast  # output every 10 s from 0 to 600 s
    assert plan_instants(ds) == [0, 20, 40, 60]
    assert plan_instants(ds, [0.0, 14.0, 16.0, 1e6]) == [0, 1, 2, 60]


def test_safety_timeline_shows_a_one_sample_violation():
    """Thinned to blocks of consecutive times, a timeline keeps each block's least margin."""
    margin = np.ones((1000, 2))
    margin[777, 0] = -1e-3
    margin[:500, 1] = np.nan
    least = worst_in_blocks(margin, 7)
    assert least.shape == (143, 2)
    assert least[777 // 7, 0] == -1e-3 and (np.delete(least[:, 0], 777 // 7) == 1.0).all()
    assert np.isnan(least[: 500 // 7, 1]).all() and (least[500 // 7 + 1 :, 1] == 1.0).all()


def test_safety_timeline_figure(deballast: tuple[fd.Scenario, xr.Dataset]):
    """The timeline's cells are the dataset's margins: satisfied ≥ 0, violated < 0, NaN n/a."""
    _, ds = deballast
    full = with_girder_and_criteria(ds)
    figure = figure_safety_timeline(full)
    (mesh,) = figure.axes[0].collections
    state = mesh.get_array()  # (criterion, time): 1 satisfied, 0 violated, masked: n/a
    margin = full["criterion_margin"].values.T
    assert state.shape == margin.shape == (full.sizes["criterion"], ds.sizes["time"])
    np.testing.assert_array_equal(state.mask, np.isnan(margin))
    np.testing.assert_array_equal(state.filled(-1.0), np.where(np.isnan(margin), -1.0, margin >= 0))
    criteria = list(full["criterion"].values)
    heel = state[criteria.index("heel")]
    assert heel[VIOLATION_INDEX] == 0.0 and heel.sum() == ds.sizes["time"] - 1
    deflection = state[criteria.index("deflection")]  # |a(t)| > 40 mm: the last seventh
    beyond = np.linspace(*DEFLECTION, ds.sizes["time"]) > 0.04
    np.testing.assert_array_equal(deflection == 0.0, beyond)
    labels = [t.get_text() for t in figure.axes[0].get_yticklabels()]
    units = full["criterion_units"].values
    assert labels == [f"{c} ({u})" for c, u in zip(criteria, units, strict=True)]
    assert "heel (deg)" in labels and "bending_moment (N m)" in labels


def test_girder_envelopes(deballast: tuple[fd.Scenario, xr.Dataset]):
    """The envelopes of w = a(t) sin(πx/L) and M = b(t) sin(πx/L) are max/min a, b × sin."""
    _, ds = deballast
    full = with_girder_and_criteria(ds)
    figure = figure_girder_envelopes(full)
    x = full["station"].values
    shape = np.sin(np.pi * x / LENGTH)
    for ax, (low, high), scale in zip(
        figure.axes, (DEFLECTION, MOMENT), (1e3, 1e-6), strict=False
    ):
        by_label = {line.get_label(): line for line in ax.get_lines()}
        np.testing.assert_allclose(by_label["largest"].get_ydata(), high * scale * shape, atol=1e-9)
        np.testing.assert_allclose(by_label["least"].get_ydata(), low * scale * shape, atol=1e-9)
    deflection_labels = [line.get_label() for line in figure.axes[0].get_lines()]
    assert "allowable ±40 mm" in deflection_labels
    assert "one-way coupling" in figure.axes[0].get_title()
    assert len(figure.axes) == 4  # deflection, moment, shear, stresses


def test_heat_maps_are_thinned_for_long_runs(deballast: tuple[fd.Scenario, xr.Dataset]):
    """A 5-hour run at 1 s output (18,001 times) draws at most HEAT_MAP_COLUMNS columns."""
    _, ds = deballast
    long = ds.interp(time=np.linspace(0.0, 18000.0, 18001))
    figure = figure_tank_volumes(long)
    (mesh,) = figure.axes[0].collections
    assert mesh.get_array().shape[1] <= HEAT_MAP_COLUMNS + 1
    assert mesh.get_array().shape[0] == ds.sizes["tank"]
