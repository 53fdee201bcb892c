"""Batch sweeps (issue 11): the sweep file, its cases, local and Dask runs, retries, outputs.

The mechanism tests use short runs (tens of simulated seconds) so that they stay quick:
- the pump-failure sweep file itself (data/sweeps/pump_failure.toml, its 13 [[case]] tables
  and [study]) on a copy of its base scenario shortened to 20 s, run on 2 local processes and
  on a Dask LocalCluster on the loopback interface: the datasets are identical, and each case
  equals the same scenario run directly with floatdock.simulate;
- a worker killed mid-sweep (the test hook of floatdock.sweep.execute), locally and on Dask:
  every case is still there and equal to an undisturbed run;
- the combined dataset's NaN padding, the outputs (CSV, HTML, PNG), the CLI and the errors.
The full pump-failure study runs in tests/validation/test_pump_failure_study.py.
"""

from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

import floatdock as fd
from floatdock import cli
from floatdock.io.schema import ModelError
from floatdock.results import read_results
from floatdock.studies import corner_drafts, mark_draft
from floatdock.sweep import load_sweep, run_sweep
from floatdock.sweep.cases import CaseBuilder
from floatdock.sweep.execute import KILL_MARKER, KILL_VARIABLE, CaseJob, run_case
from floatdock.sweep.paths import parse_path, set_value

ROOT = Path(__file__).resolve().parents[2]
SCENARIOS = ROOT / "data" / "scenarios"
SWEEPS = ROOT / "data" / "sweeps"


def _short_scenario(directory: Path, name: str, duration: str) -> Path:
    """A copy of a shipped scenario whose (single) phase lasts ``duration``."""
    text = (SCENARIOS / f"{name}.toml").read_text()
    text = text.replace('"../docks/fd150.toml"', f'"{SCENARIOS.parent / "docks" / "fd150.toml"}"')
    text, count = re.subn(r'max_duration = "[^"]+"', f'max_duration = "{duration}"', text)
    assert count == 1
    path = directory / f"{name}_short.toml"
    path.write_text(text)
    return path


def _sweep_file(directory: Path, text: str, name: str = "sweep.toml") -> Path:
    path = directory / name
    path.write_text(text)
    return path


def _mini_sweep(directory: Path, duration: str = "20 s") -> Path:
    """Four cheap cases: two explicit cases (a failed pump or none) × two controller gains."""
    base = _short_scenario(directory, "deballasting_auto_ideal", duration)
    return _sweep_file(
        directory,
        f"""kind = "sweep"
name = "mini"
scenario = "{base.name}"

[[parameter]]
path = "control.gain"
values = [500.0, 2000.0]

[[case]]
label = "normal"
failed_pump = "none"

[[case]]
label = "FS failed"
failed_pump = "FS.pump"
""",
    )


def _data_equal(a: xr.Dataset, b: xr.Dataset) -> None:
    """Bit-identical values, coordinates and attributes."""
    xr.testing.assert_identical(a, b)


# --- paths ---------------------------------------------------------------------------------------


def test_paths_parse_and_set() -> None:
    document = {
        "control": {"gain": 1.0},
        "initial": {"valve_opening": {"AP-AS": 0.0}},
        "phase": [
            {"name": "deballast", "action": [{"value": 1}, {"value": 2}]},
            {"name": "hold", "max_duration": 5},
        ],
    }
    assert parse_path("control.gain").steps == ("control", "gain")
    assert parse_path("phase[2].action[1].value").steps == ("phase", 1, "action", 0, "value")
    assert parse_path('initial.valve_opening."AP-AS"').steps == (
        "initial",
        "valve_opening",
        "AP-AS",
    )
    assert parse_path("dock:lightship.mass").file == "dock"
    set_value(document, parse_path("phase.deballast.action[2].value"), 7)
    set_value(document, parse_path("phase[2].max_duration"), "1 h")
    set_value(document, parse_path('initial.valve_opening."AP-AS"'), 90.0)
    set_value(document, parse_path("control.dead_band"), "1 cm")  # an optional key is added
    set_value(document, parse_path("solver.output_interval"), 5.0)  # and a missing table
    assert document["phase"][0]["action"][1]["value"] == 7
    assert document["phase"][1]["max_duration"] == "1 h"
    assert document["initial"]["valve_opening"]["AP-AS"] == 90.0
    assert document["control"]["dead_band"] == "1 cm"
    assert document["solver"] == {"output_interval": 5.0}
    for text, reason in (
        ("control..gain", "has no key at character 9"),
        ("phase[0].name", "counting from [1]"),
        ("control.gain!", 'has "!" at character 13'),
    ):
        with pytest.raises(ValueError, match=re.escape(reason)):
            parse_path(text)
    for text, reason in (
        ("phase.deballst.max_duration", 'no element named "deballst" (did you mean "deballast"?)'),
        ("phase[3].max_duration", "phase has 2 elements; expected an index from [1] to [2]"),
        ("control.gain.value", "control.gain is a value, not a table"),
        ("phase.deballast", "is an element of an array of tables; expected a key after it"),
    ):
        with pytest.raises(ValueError, match=re.escape(reason)):
            set_value(document, parse_path(text), 1)


# --- the sweep file --------------------------------------------------------------------------


def test_cases_expand_in_c_order_with_coordinates(tmp_path: Path) -> None:
    sweep = load_sweep(_mini_sweep(tmp_path))
    assert sweep.dims == ("case", "control.gain")
    assert sweep.shape == (2, 2)
    cases = sweep.expand()
    assert [c.key for c in cases] == ["case-0001", "case-0002", "case-0003", "case-0004"]
    assert [(c.coords["case"], c.coords["control.gain"]) for c in cases] == [
        ("normal", 500.0),
        ("normal", 2000.0),
        ("FS failed", 500.0),
        ("FS failed", 2000.0),
    ]
    assert cases[3].label == "FS failed, control.gain=2000.0"


def test_case_files_apply_fields_models_and_shortcuts(tmp_path: Path) -> None:
    base = _short_scenario(tmp_path, "deballasting_auto_ideal", "20 s")
    path = _sweep_file(
        tmp_path,
        f"""kind = "sweep"
name = "files"
scenario = "{base}"

[[case]]
failed_pump = "AP.pump"
helper_pump = "FP.pump"
"dock:lightship.mass" = "7600 t"
"dock:lightship.total_mass" = "7900 t"   # the dock file checks that they agree
control.gain = 250.0
""",
    )
    sweep = load_sweep(path)
    builder = CaseBuilder(sweep)
    (case,) = sweep.expand()
    scenario_file = builder.write(case, tmp_path / "case")
    assert (tmp_path / "case" / "dock.toml").is_file()
    scenario = builder.check(case, scenario_file)
    assert scenario.control.gain == 250.0
    assert scenario.dock.lightship.mass == pytest.approx(7600e3)
    actions = [(a.set, a.targets, a.value) for a in scenario.phases[0].actions]
    assert ("pump_failed", ("AP.pump",), 1.0) in actions
    assert ("valve_opening", ("AP-FP",), 90.0) in actions  # the AP–FP cross-over
    assert len(actions) == 4  # the base's two, and the two shortcuts'
    # without total_mass the dock loader's own check fails, reported against the sweep file
    text = path.read_text().replace('"dock:lightship.total_mass" = "7900 t"', "")
    message = _error(tmp_path, text, build=True)
    assert "case-0001 (" in message and "is not a valid scenario: " in message
    assert '[lightship] total_mass = "8000 t": mass plus point masses is 7900 t' in message
    assert '[[case]] #1 "dock:lightship.mass" = "7600 t"' in message


def test_vessel_model_path(tmp_path: Path) -> None:
    path = _sweep_file(
        tmp_path,
        f"""kind = "sweep"
name = "vessel"
scenario = "{SCENARIOS / "vessel_docking.toml"}"

[[parameter]]
path = "vessel:docking_condition.lcg"
values = ["54 m", "56 m"]
""",
    )
    sweep = load_sweep(path)
    builder = CaseBuilder(sweep)
    lcgs = []
    for case in sweep.expand():
        scenario = builder.check(case, builder.write(case, tmp_path / case.key))
        lcgs.append(scenario.vessel.model.docking_condition.lcg)
        assert scenario.vessel.model.hull().volume > 0.0  # the mesh found from the copy
    assert lcgs == [54.0, 56.0]


def _error(tmp_path: Path, text: str, *, build: bool = False) -> str:
    path = _sweep_file(tmp_path, text, "bad.toml")
    with pytest.raises(ModelError) as caught:
        sweep = load_sweep(path)
        if build:
            builder = CaseBuilder(sweep)
            for case in sweep.expand():
                builder.check(case, builder.write(case, tmp_path / "cases" / case.key))
    message = str(caught.value)
    assert message.startswith(str(path)), message
    return message


HEAD = 'kind = "sweep"\nname = "bad"\nscenario = "{base}"\n'


@pytest.mark.parametrize(
    ("body", "build", "expected"),
    [
        ("", False, "has no [[parameter]] and no [[case]]; expected at least one of them"),
        (
            '[[parameter]]\npath = "control.gain"\nvalues = [500.0, 500.0]\n',
            False,
            "[[parameter]] #1 values = [500.0, 500.0]: elements 1 and 2 are both 500.0; "
            "expected a non-empty array of distinct values",
        ),
        (
            '[[parameter]]\npath = "control.gain"\nvalues = []\n',
            False,
            "values = []: is not a non-empty array",
        ),
        (
            '[[parameter]]\npath = "control..gain"\nvalues = [1.0]\n',
            False,
            '[[parameter]] #1 path = "control..gain": path "control..gain" has no key at '
            "character 9",
        ),
        (
            '[[parameter]]\npath = "control.gain"\nname = "time"\nvalues = [1.0]\n',
            False,
            'name = "time": "time" is a dimension or coordinate of the results',
        ),
        (
            '[[parameter]]\npath = "control.gain"\nvalues = [1.0]\n'
            '[[parameter]]\npath = "control.gain"\nvalues = [2.0]\n',
            False,
            '[[parameter]] #2 path = "control.gain": "control.gain" also names [[parameter]] #1',
        ),
        (
            '[[case]]\nfailed_pump = "AP.pump"\n[[case]]\nhelper_pump = "none"\n',
            False,
            "[[case]] #2: sets other paths than [[case]] #1 (missing failed_pump; extra "
            "helper_pump)",
        ),
        (
            '[[parameter]]\npath = "phase.deballst.max_duration"\nvalues = ["1 h"]\n',
            True,
            '[[parameter]] #1 path = "phase.deballst.max_duration": path '
            '"phase.deballst.max_duration" does not fit the base scenario file: phase has no '
            'element named "deballst" (did you mean "deballast"?)',
        ),
        (
            '[[case]]\nfailed_pump = "AP.pmp"\n',
            True,
            '[[case]] #1 "failed_pump" = "AP.pmp": is not a pump of dock FD150 (did you mean '
            '"AP.pump"?); expected "none" or one of "AP.pump", "AS.pump", "FP.pump", "FS.pump"',
        ),
        (
            '[[case]]\nfailed_pump = "AP.pump"\nhelper_pump = "FS.pump"\n',
            True,
            '[[case]] #1 "helper_pump" = "FS.pump": is not joined to AP.pump\'s pump group by '
            'a cross-over valve of dock FD150; expected "none" or one of "AS.pump" (through '
            'AP-AS), "FP.pump" (through AP-FP)',
        ),
        (
            '[[case]]\nfailed_pump = "none"\nhelper_pump = "AS.pump"\n',
            True,
            'needs a failed_pump other than "none" in the same case',
        ),
        (
            '[actions]\nphase = "deballst"\n[[case]]\nfailed_pump = "AP.pump"\n',
            True,
            '[actions] phase = "deballst": is not a phase of the base scenario (did you mean '
            '"deballast"?)',
        ),
        (
            '[[parameter]]\npath = "control.gain"\nvalues = [-5.0]\n',
            True,
            "case-0001 (control.gain=-5.0) is not a valid scenario: ",
        ),
        (
            '[[parameter]]\npath = "vessel:docking_condition.lcg"\nvalues = ["50 m"]\n',
            True,
            "sets the vessel model, but the base scenario has no [vessel]",
        ),
        (
            '[study]\ntype = "pump_failure"\n[[parameter]]\npath = "control.gain"\n'
            "values = [1.0]\n",
            False,
            '[study] type = "pump_failure": needs [[case]] tables that set failed_pump and '
            "helper_pump",
        ),
    ],
)
def test_bad_sweep_files_name_file_field_value_and_expectation(
    tmp_path: Path, body: str, build: bool, expected: str
) -> None:
    base = _short_scenario(tmp_path, "deballasting_auto_ideal", "20 s")
    message = _error(tmp_path, HEAD.format(base=base) + body, build=build)
    assert expected in message, message
    if "not a valid scenario" in expected:
        # the loader's reason, about the case file, and the setting in the sweep file
        assert "[control] gain = -5.0: expected a nonnegative" in message, message
        assert "the case sets [[parameter]] #1 values = -5.0" in message, message


def test_bad_kind_and_missing_scenario(tmp_path: Path) -> None:
    message = _error(tmp_path, 'kind = "sweeps"\nname = "x"\nscenario = "a.toml"\n')
    assert 'kind = "sweeps": is not a valid choice (did you mean "sweep"?)' in message
    text = HEAD.format(base="nowhere.toml") + '[[case]]\nfailed_pump = "none"\n'
    message = _error(tmp_path, text)
    assert 'scenario = "nowhere.toml": no such file' in message


# --- running: local and Dask, the pump-failure sweep file ---------------------------------------


@pytest.fixture(scope="module")
def cluster():
    """A Dask LocalCluster of 2 single-threaded worker processes on the loopback interface."""
    import distributed  # the test extra

    with distributed.LocalCluster(
        n_workers=2,
        threads_per_worker=1,
        processes=True,
        host="127.0.0.1",
        dashboard_address=None,
    ) as local:
        yield local


def _short_pump_failure_sweep(directory: Path) -> Path:
    """data/sweeps/pump_failure.toml, its base scenario shortened to 20 s."""
    base = _short_scenario(directory, "deballasting_auto_ideal", "20 s")
    text = (SWEEPS / "pump_failure.toml").read_text()
    text, count = re.subn(r'^scenario = ".*"$', f'scenario = "{base}"', text, flags=re.M)
    assert count == 1
    return _sweep_file(directory, text, "pump_failure_short.toml")


@pytest.mark.slow
def test_pump_failure_sweep_local_and_dask_are_identical(tmp_path: Path, cluster) -> None:
    path = _short_pump_failure_sweep(tmp_path)
    local = run_sweep(path, tmp_path / "local", workers=2, progress=False, report=False)
    dask = run_sweep(path, tmp_path / "dask", dask=cluster.scheduler_address, progress=False,
                     report=False)
    assert local.complete and dask.complete
    assert local.dataset.sizes["case"] == 13
    _data_equal(local.dataset, dask.dataset)
    _data_equal(read_results(local.files["dataset"]), read_results(dask.files["dataset"]))
    # The Dask run really ran on the cluster's processes, the local one on others.
    assert {o.worker for o in dask.outcomes}.isdisjoint({o.worker for o in local.outcomes})
    # Each case is the same scenario run directly (no mix-up, no loss in the combining).
    case = 4  # "AP failed, FP helps"
    assert str(local.dataset.case.values[case - 1]) == "AP failed, FP helps"
    scenario = fd.load_scenario(tmp_path / "local" / "cases" / f"case-{case:04d}" / "scenario.toml")
    direct = fd.simulate(scenario, progress=False)
    combined = local.dataset.isel(case=case - 1).sel(time=direct.time)
    for name in ("dock_heel", "dock_trim", "tank_volume", "pump_flow", "valve_opening"):
        np.testing.assert_array_equal(combined[name].values, direct[name].values)
    np.testing.assert_array_equal(combined["pump_running"].values, direct["pump_running"].values)
    # The study table: one row per case, the failures and helpers of the file.
    assert list(local.study.failed_pump[:4]) == ["none", "AP.pump", "AP.pump", "AP.pump"]
    assert list(local.study.crossover[:4]) == ["-", "-", "AP-AS", "AP-FP"]
    assert local.study.equals(dask.study)


# --- a worker that dies ------------------------------------------------------------------------


@pytest.fixture(scope="module")
def undisturbed(tmp_path_factory):
    """The mini sweep run serially in this process: the reference for the kill tests."""
    directory = tmp_path_factory.mktemp("undisturbed")
    return run_sweep(_mini_sweep(directory), directory / "out", serial=True, progress=False,
                     report=False)


def _without_source(ds: xr.Dataset) -> xr.Dataset:
    ds = ds.copy()
    for key in ("sweep", "sweep_source", "scenario_source", "scenario"):
        ds.attrs.pop(key, None)
    return ds


def test_killed_local_worker_loses_no_case(tmp_path: Path, monkeypatch, undisturbed) -> None:
    monkeypatch.setenv(KILL_VARIABLE, "case-0002")
    result = run_sweep(_mini_sweep(tmp_path), tmp_path / "out", workers=2, progress=False,
                       report=False)
    marker = tmp_path / "out" / "cases" / "case-0002" / KILL_MARKER
    assert marker.is_file(), "the hook did not kill a worker"
    assert result.complete
    assert result.attempts[1] == 2
    assert list(result.dataset.status.values.reshape(-1)) == ["completed"] * 4
    _data_equal(_without_source(result.dataset), _without_source(undisturbed.dataset))


def test_killed_dask_worker_loses_no_case(
    tmp_path: Path, monkeypatch, undisturbed, cluster
) -> None:
    monkeypatch.setenv(KILL_VARIABLE, "case-0003")  # the killed worker's nanny restarts it
    result = run_sweep(_mini_sweep(tmp_path), tmp_path / "out", dask=cluster.scheduler_address,
                       progress=False, report=False)
    assert (tmp_path / "out" / "cases" / "case-0003" / KILL_MARKER).is_file()
    assert result.complete
    _data_equal(_without_source(result.dataset), _without_source(undisturbed.dataset))


# --- the combined dataset and the outputs -------------------------------------------------------


def test_cases_of_different_lengths_are_padded_with_nan(tmp_path: Path) -> None:
    base = _short_scenario(tmp_path, "deballasting_auto_ideal", "20 s")
    path = _sweep_file(
        tmp_path,
        f"""kind = "sweep"
name = "lengths"
scenario = "{base}"

variables = ["dock_heel", "dock_draft_mid", "pump_running"]

[[parameter]]
path = "phase.deballast.max_duration"
name = "duration"
values = ["20 s", "40 s"]
""",
    )
    result = run_sweep(path, tmp_path / "out", serial=True, progress=False, report=False)
    ds = result.dataset
    assert "tank_volume" not in ds and "max_abs_trim" in ds  # the summary is always there
    np.testing.assert_array_equal(ds.time.values, [0.0, 10.0, 20.0, 30.0, 40.0])
    short, long = ds.sel(duration="20 s"), ds.sel(duration="40 s")
    assert np.isnan(short.dock_heel.sel(time=[30.0, 40.0]).values).all()
    assert np.isnan(short.pump_running.sel(time=40.0).values).all()
    assert np.isfinite(long.dock_heel.values).all()
    assert list(ds.end_time.values) == [20.0, 40.0]
    # the first 20 s are the same run (the same start, the same actions): bit for bit up to
    # 10 s; at 20 s the short run's value is IDA's step at its stop time, the long run's the
    # interpolant at a controller sample (docs/control.md: samples do not restart the integrator
    # unless a command changes), equal within the integrator's relative tolerance (1e-6)
    np.testing.assert_array_equal(
        short.dock_draft_mid.sel(time=[0.0, 10.0]).values,
        long.dock_draft_mid.sel(time=[0.0, 10.0]).values,
    )
    np.testing.assert_allclose(
        short.dock_draft_mid.sel(time=20.0).values,
        long.dock_draft_mid.sel(time=20.0).values,
        rtol=1e-6,
    )


def test_corner_drafts_agree_with_the_engines_marks(tmp_path: Path, undisturbed) -> None:
    ds = undisturbed.dataset.sel(case="FS failed", **{"control.gain": 500.0})
    assert float(ds.max_abs_heel) > 1e-3 and float(ds.max_abs_trim) > 1e-3  # a real pose
    z = ds.dock_position.sel(xyz="z").values
    heel, trim = ds.dock_heel.values, ds.dock_trim.values
    # At y = 0 the formula is the engine's draught marks (C++, computed independently);
    # 1e-9 m: round-off of the same trigonometry in another order.
    np.testing.assert_allclose(mark_draft(0.0, 0.0, z, heel, trim), ds.dock_draft_aft, atol=1e-9)
    np.testing.assert_allclose(mark_draft(150.0, 0.0, z, heel, trim), ds.dock_draft_fwd,
                               atol=1e-9)
    corners = ds.dock_draft_corner
    # The signs and sizes across the corners (the same formula, so a consistency check of the
    # stored variable): across the breadth the marks differ by B tan(heel), the starboard one
    # deeper for heel > 0 (+ = starboard down, y to port); along the length by
    # L tan(trim) / cos(heel).
    b_tan = 40.0 * np.tan(np.radians(heel))
    np.testing.assert_allclose(
        corners.sel(corner="aft_starboard") - corners.sel(corner="aft_port"), b_tan, atol=1e-9
    )
    l_tan = 150.0 * np.tan(np.radians(trim)) / np.cos(np.radians(heel))
    np.testing.assert_allclose(
        corners.sel(corner="fwd_port") - corners.sel(corner="aft_port"), l_tan, atol=1e-9
    )
    again = corner_drafts(ds, 150.0, 40.0)
    np.testing.assert_array_equal(again.values, corners.values)
    spread = float((corners.max("corner") - corners.min("corner")).max())
    assert float(ds.max_corner_draft_difference) == spread


def test_a_case_that_ends_badly_is_a_result(tmp_path: Path) -> None:
    base = _short_scenario(tmp_path, "deballasting", "120 s")
    path = _sweep_file(
        tmp_path,
        f"""kind = "sweep"
name = "capsize"
scenario = "{base}"

[[parameter]]
path = "limits.capsize_heel"
values = ["0.02 deg", "15 deg"]

[[case]]
failed_pump = "AP.pump"
""",
    )
    result = run_sweep(path, tmp_path / "out", workers=2, progress=False, report=False)
    assert result.complete
    status = list(result.dataset.status.values.reshape(-1))
    assert status == ["capsized", "completed"]
    capsized = result.dataset.isel({"case": 0, "limits.capsize_heel": 0})
    # the engine stops at the crossing, located as an event (to its root tolerance)
    assert float(capsized.max_abs_heel) == pytest.approx(0.02, rel=1e-6)
    assert float(capsized.end_time) < 120.0
    assert math.isnan(float(capsized.dock_heel.sel(time=120.0)))


def test_a_case_that_raises_is_reported_not_raised(tmp_path: Path) -> None:
    outcome = run_case(CaseJob(0, "case-0001", str(tmp_path)))  # no scenario.toml there
    assert outcome.status == "error" and outcome.results is None
    assert "scenario.toml" in outcome.message


def test_cli_sweep_writes_dataset_table_and_report(tmp_path: Path, capsys) -> None:
    path = _mini_sweep(tmp_path)
    out = tmp_path / "out"
    status = cli.main(["sweep", str(path), "--out", str(out), "--workers", "2", "--no-progress"])
    printed = capsys.readouterr().out
    assert status == 0
    assert "sweep 'mini': 4 cases over case, control.gain on 2 local worker" in printed
    ds = read_results(out / "sweep.nc")
    assert ds.sizes["case"] == 2 and ds.sizes["control.gain"] == 2
    table = (out / "summary.csv").read_text().splitlines()
    assert len(table) == 5
    assert table[0].startswith(
        "number,case_key,case_label,case,failed_pump,control.gain,status,message,end_time,"
    )
    assert table[0].endswith(",deballast_end,attempts,wall_time,worker")
    report = (out / "report.html").read_text()
    assert report.count("data:image/png;base64,") == 2
    assert not re.search(r'src="(?!data:)', report)  # self-contained
    for stem in ("histories", "summary"):
        png = (out / "figures" / f"{stem}.png").read_bytes()
        assert png.startswith(b"\x89PNG")


def test_cli_sweep_bad_input_is_one_line(tmp_path: Path, capsys) -> None:
    assert cli.main(["sweep", str(tmp_path / "nowhere.toml")]) == 1
    error = capsys.readouterr().err
    assert "floatdock sweep: sweep '" in error and "no such file" in error
    assert "Traceback" not in error
    path = _mini_sweep(tmp_path)
    assert cli.main(["sweep", str(path), "--workers", "0"]) == 1
    assert "--workers 0: expected at least 1" in capsys.readouterr().err


def test_shipped_sweep_matches_the_network() -> None:
    """The pump-failure file lists exactly the study's cases, found from FD150's network."""
    from floatdock.reference import reference_sweep_names, reference_sweep_path
    from floatdock.studies import pump_failure_cases

    assert "pump_failure" in reference_sweep_names()
    sweep = load_sweep(reference_sweep_path("pump_failure"))
    listed = [
        (c.coords["failed_pump"], c.coords["helper_pump"]) for c in sweep.expand()
    ]
    dock = fd.load_dock(ROOT / "data" / "docks" / "fd150.toml")
    assert listed == pump_failure_cases(dock)
    assert len(listed) == 13
