"""The pump-failure study of FD150's automatic de-ballasting (issue 8), as a sweep (issue 11).

data/sweeps/pump_failure.toml: deballasting_auto_ideal.toml (13.0 m → 2.7 m under the modified
P-controller, at most 5 h) with each pump failing at t = 0, alone and with each admissible
helper (its cross-over valve opened at t = 0), and the no-failure baseline: 13 cases, run once
on 2 local worker processes: about 10 CPU-minutes (the failure cases take 45-60 s each on a
free core, the baseline 2.4 s), so about 6 min on 2 free cores. The table is printed
("[ measured ]" lines). References, none of them our own output:

- **Symmetry.** FD150 is symmetric under the half-turn about the vertical axis through
  (L/2, 0): (x, y) → (L − x, −y) maps the hull, the tank grid, the cranes (port at x = 50,
  starboard at x = 100), the pump groups (AP ↔ FS, AS ↔ FP) and the cross-overs (AP-AS ↔ FP-FS,
  AP-FP ↔ AS-FS) onto themselves, and turns heel and trim into −heel and −trim. So the baseline
  stays level, and each case equals its image with the signs of heel and trim reversed: the
  same de-ballasting time, the same extremes. The integrator solves the image with its
  equations in another order and takes its own steps; tolerances below.
- **Conservation of water** in every case (the engine's water balance, 1e-6 as
  tests/validation/test_coupled_conservation.py).
- **What a pump is worth.** A failure cannot make the de-ballasting faster than with four
  pumps. With the controller holding the dock level, the failed group's tanks set the pace:
  without a helper they drain only by gravity through the stopped pump (once their water
  stands above the sea outside), so the dock rises more slowly than with a helper pumping
  them, or does not reach 2.7 m in the 5 h at all.
- **The corner draughts** against the engine's own draught marks at y = 0.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import floatdock as fd
from floatdock.studies import format_pump_failure_table, mark_draft
from floatdock.sweep import run_sweep

ROOT = Path(__file__).resolve().parents[2]
SWEEP = ROOT / "data" / "sweeps" / "pump_failure.toml"

#: The half-turn about the vertical midship axis: pump → its image.
IMAGE = {"none": "none", "AP.pump": "FS.pump", "FS.pump": "AP.pump", "AS.pump": "FP.pump",
         "FP.pump": "AS.pump"}

# Tolerances of the symmetric pairs. The image is the same continuous problem, but the
# integrator (relative tolerance 1e-6) takes its own steps and the controller switches its
# valves on thresholds every 10 s, so small differences grow where it chatters inside its dead
# band δ = 5 mm: the dock's attitude is only held to within the dead band, δ / (L/2) =
# 0.005 / 75 rad = 0.0038 deg in trim, and a run and its image may sit at opposite edges of
# it. Hence: heel and trim over time within 2 × 0.0038 ≈ 0.008 deg of minus the image's
# (measured at most 0.004 deg, in a chattering stretch of a trim history; mostly 1e-4);
# their extremes and the corner-draught spread within 2 % or 0.002 deg (measured 0.6 %);
# the de-ballasting time, located by the stop event, within 0.1 % (measured 2e-5). The
# baseline is level: heel and trim below 1e-4 deg (0.07 mm across the 40 m breadth; measured
# 2.6e-6 deg, the same with or without the controller, which leaves every valve open).
TIME_RTOL = 1e-3
EXTREME_RTOL = 2e-2
EXTREME_ATOL = 2e-3
ANGLE_ATOL = 8e-3
LEVEL = 1e-4


@pytest.fixture(scope="module")
def study(tmp_path_factory):
    out = tmp_path_factory.mktemp("pump_failure")
    result = run_sweep(SWEEP, out, workers=2, progress=False)
    for line in format_pump_failure_table(result.study).splitlines():
        print(f"[ measured ] {line}")
    return result


def _row(table, failed: str, helper: str):
    rows = table[(table.failed_pump == failed) & (table.helper_pump == helper)]
    assert len(rows) == 1
    return rows.iloc[0]


def _index(ds, failed: str, helper: str) -> int:
    chosen = (ds.failed_pump.values == failed) & (ds.helper_pump.values == helper)
    return int(np.flatnonzero(chosen)[0])


pytestmark = pytest.mark.slow


def test_every_case_ran_and_conserved_water(study) -> None:
    assert study.complete
    assert len(study.study) == 13
    assert set(study.study.status) == {"completed"}
    assert float(study.dataset.water_balance_error.max()) < 1e-6
    for name in ("report", "study", "summary", "dataset"):
        assert study.files[name].is_file()


def test_baseline_is_the_scenario_and_stays_level(study) -> None:
    table = study.study
    base = _row(table, "none", "none")
    direct = fd.simulate(fd.load_scenario(ROOT / "data/scenarios/deballasting_auto_ideal.toml"),
                         progress=False)
    assert base.deballast_time_s == float(direct.time[-1])  # the same run, bit for bit
    assert base.reached
    assert base.max_abs_heel_deg < LEVEL and base.max_abs_trim_deg < LEVEL


@pytest.mark.parametrize(
    ("failed", "helper"),
    [("AP.pump", "none"), ("AS.pump", "none"), ("AP.pump", "AS.pump"), ("AP.pump", "FP.pump"),
     ("AS.pump", "AP.pump"), ("AS.pump", "FS.pump")],
)
def test_each_case_equals_its_half_turn_image(study, failed: str, helper: str) -> None:
    table = study.study
    case, image = _row(table, failed, helper), _row(table, IMAGE[failed], IMAGE[helper])
    assert case.reached == image.reached
    if case.reached:
        assert case.deballast_time_s == pytest.approx(image.deballast_time_s, rel=TIME_RTOL)
    for column in ("max_abs_heel_deg", "max_abs_trim_deg", "max_corner_draft_difference_m"):
        assert case[column] == pytest.approx(image[column], rel=EXTREME_RTOL, abs=EXTREME_ATOL)
    # and over time: heel(t) and trim(t) of the image are minus the case's
    ds = study.dataset
    a = ds.isel(case=_index(ds, failed, helper))
    b = ds.isel(case=_index(ds, IMAGE[failed], IMAGE[helper]))
    both = np.isfinite(a.dock_heel.values) & np.isfinite(b.dock_heel.values)
    for name in ("dock_heel", "dock_trim"):
        np.testing.assert_allclose(a[name].values[both], -b[name].values[both], atol=ANGLE_ATOL)


def test_a_helper_buys_the_de_ballasting(study) -> None:
    table = study.study
    base = _row(table, "none", "none")
    limit = 5 * 3600.0  # the phase's max_duration: a case that does not reach 2.7 m
    for failed in ("AP.pump", "AS.pump", "FP.pump", "FS.pump"):
        alone = _row(table, failed, "none")
        alone_time = alone.deballast_time_s if alone.reached else limit
        helped = table[(table.failed_pump == failed) & (table.helper_pump != "none")]
        assert len(helped) == 2
        assert helped.reached.all()
        assert (helped.deballast_time_s < alone_time).all()  # what the helper buys
        assert (helped.deballast_time_s > base.deballast_time_s).all()  # 3 pumps, not 4


def test_best_helpers_follow_the_rule_and_the_symmetry(study) -> None:
    table = study.study
    best = {}
    for failed in ("AP.pump", "AS.pump", "FP.pump", "FS.pump"):
        rows = table[(table.failed_pump == failed) & table.qualifies]
        chosen = table[(table.failed_pump == failed) & table.best]
        assert len(chosen) == 1
        assert chosen.iloc[0].deballast_time_s == rows.deballast_time_s.min()
        best[failed] = chosen.iloc[0].helper_pump
    for failed, helper in best.items():
        assert best[IMAGE[failed]] == IMAGE[helper]


def test_corner_drafts_agree_with_the_marks(study) -> None:
    ds = study.dataset
    k = int(np.argmax(ds.max_abs_heel.values))
    case = ds.isel(case=k)
    ok = np.isfinite(case.dock_heel.values)
    z = case.dock_position.sel(xyz="z").values[ok]
    heel, trim = case.dock_heel.values[ok], case.dock_trim.values[ok]
    # the engine's marks (C++) against the formula at y = 0; 1e-9 m: round-off
    np.testing.assert_allclose(mark_draft(0.0, 0.0, z, heel, trim),
                               case.dock_draft_aft.values[ok], atol=1e-9)
    np.testing.assert_allclose(mark_draft(150.0, 0.0, z, heel, trim),
                               case.dock_draft_fwd.values[ok], atol=1e-9)
