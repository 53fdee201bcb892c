"""Water conservation and tank bounds in every shipped scenario.

docs/validation.md, "Conservation".

Reference: conservation of mass. The only water that enters or leaves the dock's tanks comes
from (or goes to) the sea through the sea chests, outlets and holes, which the engine counts in
its own state ``water_from_sea`` (∫ Σ Q_sea dt, + into the dock). Hence at every output time
Σ_i V_i(t) − Σ_i V_i(0) = water_from_sea(t), and 0 ≤ V_i(t) ≤ capacity_i.

Tolerances:
- balance: the issue's requirement, 1e-6 × the largest total tank volume of the run. The
  continuous model conserves exactly (every junction balances; the tank and sea rows take the
  same boundary flows), and a BDF step conserves any linear invariant of the DAE up to the
  Newton corrections (the iteration matrix has the same invariant, so one Newton step restores
  it to rounding) and the network's steady solve (to 1e-12): we expect ~1e-12 relative, so
  1e-6 leaves room while still catching a lost flow the size of one closed valve's leak
  (1e-6 m²/s at ~10 m head for an hour: 0.036 m³, against 1e-6 × ≤ 3e4 m³ = 0.03 m³).
- bounds: 1e-9 × capacity (rounding of volumes of ~1e3 m³ at the empty/full events, which stop
  the flow at 1e-3 × capacity from either end: ``CoupledModel.tank_cutoff_fraction``).
- status: every shipped scenario runs to ``completed``.
The runs are the session's shared ones (``shipped_runs``, tests/conftest.py: the controlled
dockings and de-ballastings are also checked by test_ballast_control and test_report). The three
longest (vessel_docking, deballasting_slow_pump_auto, deballasting_auto: 20-50 s each on a busy
2-core machine) are marked slow; the others run in a few seconds.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

SCENARIOS = sorted((Path(__file__).resolve().parents[2] / "data" / "scenarios").glob("*.toml"))
SLOW = {"vessel_docking", "deballasting_slow_pump_auto", "deballasting_auto"}
PATHS = [
    pytest.param(p, id=p.stem, marks=[pytest.mark.slow] if p.stem in SLOW else [])
    for p in SCENARIOS
]


def run(shipped_runs, path: Path) -> tuple[str, str, dict, np.ndarray]:
    shared = shipped_runs(path)
    capacity = np.array([tank.capacity for tank in shared.assembly.tanks.tanks])
    return shared.status, shared.message, shared.sim.record(), capacity


@pytest.mark.parametrize("path", PATHS)
def test_scenario_completes(shipped_runs, path: Path) -> None:
    """Every shipped scenario ends with status "completed"."""
    status, message, _, _ = run(shipped_runs, path)
    assert status == "completed", message


@pytest.mark.parametrize("path", PATHS)
def test_total_water_is_conserved(shipped_runs, path: Path) -> None:
    """|Σ V(t) − Σ V(0) − water_from_sea(t)| ≤ 1e-6 × max_t Σ V(t) at every output time."""
    _, _, record, _ = run(shipped_runs, path)
    total = np.asarray(record["tank_volume"]).sum(axis=1)
    from_sea = np.asarray(record["water_from_sea"])
    assert from_sea[0] == 0.0
    imbalance = np.abs(total - total[0] - from_sea)
    scale = total.max()
    print(
        f"{path.stem}: {len(total)} outputs, Σ V {total[0]:.1f} → {total[-1]:.1f} m³, "
        f"from the sea {from_sea[-1]:+.1f} m³, max imbalance {imbalance.max():.2e} m³ "
        f"({imbalance.max() / scale:.1e} of {scale:.0f} m³)"
    )
    assert imbalance.max() <= 1e-6 * scale


@pytest.mark.parametrize("path", PATHS)
def test_tanks_stay_within_empty_and_full(shipped_runs, path: Path) -> None:
    """0 ≤ V_i(t) ≤ capacity_i for every tank at every output time, to 1e-9 × capacity."""
    _, _, record, capacity = run(shipped_runs, path)
    fraction = np.asarray(record["tank_volume"]) / capacity
    print(f"{path.stem}: V/capacity in [{fraction.min():.3e}, {fraction.max():.6f}]")
    assert fraction.min() >= -1e-9
    assert fraction.max() <= 1.0 + 1e-9
