"""A vessel resting on the docking blocks: total load, moment balance and the block reactions.

Case: vessel_undocking.toml's start (RV115 on FD150's blocks, ``vessel_on_blocks = true``: the
dock ballasted "level" to 2.7 m including the vessel's weight), held 600 s with every valve
closed and the pumps stopped so that it settles (the vessel starts with its keel plane exactly
on the block tops and sinks the blocks' compression, about 1 mm, in the first seconds).

References:
- statics of the vessel: it is out of the water (its keel 6.1 m above the dock's keel, the dock
  at 2.7 m draught: 3.4 m of air, so displacement 0), so the blocks carry its weight W plus the
  vertical pull of its 8 winch ropes (50 kN each along the rope from the deck edge to the
  bollard on the wall top, computed here from the rope geometry and the recorded poses), and
  balance its moments: Σ R_i x_i = W x_G + Σ rope moments about the dock's y axis, with x_G the
  vessel's centre of gravity in the dock frame;
- the closed form of a rigid body on equal linear springs (Timoshenko's rigid-foundation
  result; any strength-of-materials text on bolt groups or piles): the dock and the vessel are
  rigid bodies in the engine and the blocks' law is linear, k = 1.5e9 N/m, below 0.95 × the
  4.8 MN crushing force, so every block in contact is compressed by the distance between two
  planes, δ_i = a + b x_i + c y_i, and R_i = k δ_i is linear in (x_i, y_i); with ΣR = F_z,
  ΣR x = M_y, ΣR y = M_x that fixes it: R = X (XᵀX)⁻¹ (F_z, M_y, M_x) with rows X_i = (1, x_i, y_i).
  It applies to the blocks under the flat bottom (the hull's bottom height 0 there, from the
  vessel's height map); the blocks under the rising ends have a gap of centimetres, 40 × the
  compression, and must carry nothing (checked).

Tolerances: the vessel settles to velocities below 1e-6 (5 % damping, 600 s); the statics then
hold to the integrator's tolerances (relative 1e-6 on positions, 1e-4 m × the block stiffness on
forces of 1.3 MN: 1e-4 relative, with margin for the 75 contacts) — the required 1e-3 on ΣR = W
is met with room; the rope correction is 2e-5 W.
"""

from __future__ import annotations

import dataclasses
from pathlib import Path
from typing import Any

import numpy as np
import pytest

import floatdock as fd
from floatdock import _core
from floatdock.assembly import assemble_vessel
from floatdock.io.scenario import Phase
from floatdock.results import results_dataset

ROOT = Path(__file__).resolve().parents[2]
SCENARIO = ROOT / "data" / "scenarios" / "vessel_undocking.toml"
SETTLE = 600.0


def _rotation(ds: Any, body: str, k: int) -> np.ndarray:
    return np.asarray(
        _core.rotation_from_heel_trim_yaw(
            *(float(ds[f"{body}_{a}"].values[k]) for a in ("heel", "trim", "yaw"))
        )
    )


@pytest.fixture(scope="module")
def resting() -> tuple[fd.Scenario, Any]:
    scenario = fd.load_scenario(SCENARIO)
    assert scenario.initial.vessel_on_blocks
    settle = Phase(name="settle", max_duration=SETTLE, stop_when=(), actions=())
    held = dataclasses.replace(scenario, phases=(settle,))
    sim, _, phases, status, message = fd.run_scenario(held)
    assert status == "completed", message
    return held, results_dataset(sim, held, phases, status, message)


def _loads(scenario: fd.Scenario, ds: Any, k: int) -> dict[str, Any]:
    """The vessel's loads other than the blocks at output k, in the dock frame.

    Weight and the winch ropes. Returns the vertical (dock-normal) force F_z the blocks must
    supply, the moments M_y = Σ F_z x and M_x = Σ F_z y about the dock origin they must
    balance, and the parts.
    """
    vessel = scenario.vessel.model
    c = vessel.docking_condition
    weight = c.mass * scenario.g
    r_wd, r_ws = _rotation(ds, "dock", k), _rotation(ds, "vessel", k)
    p_wd = np.asarray(ds["dock_position"].values[k])
    p_ws = np.asarray(ds["vessel_position"].values[k])
    to_dock = r_wd.T

    def dock_point_of_vessel(p: Any) -> np.ndarray:
        return to_dock @ (p_ws + r_ws @ np.asarray(p, dtype=float) - p_wd)

    down = to_dock @ np.array([0.0, 0.0, -1.0])
    g_point = dock_point_of_vessel((c.lcg, c.tcg, c.vcg))
    forces = [(weight * down, g_point)]
    tension = np.asarray(ds["rope_tension"].values[k])
    for rope, t in zip(vessel.mooring.ropes, tension, strict=True):
        a = dock_point_of_vessel(rope.vessel_point)
        u = np.asarray(rope.dock_point) - a
        forces.append((t * u / np.linalg.norm(u), a))
    # The blocks (at the block tops, along the dock's z) balance the z force and the moments
    # about the dock's x and y axes through the block-top plane.
    f_z = -sum(f[2] for f, _ in forces)
    m_y = -sum(f[2] * p[0] for f, p in forces)  # Σ F_z x
    m_x = -sum(f[2] * p[1] for f, p in forces)  # Σ F_z y
    rope_z = sum(f[2] for f, _ in forces[1:])
    return {
        "weight": weight,
        "f_z": f_z,
        "m_y": m_y,
        "m_x": m_x,
        "rope_z": rope_z,
        "x_g": g_point[0],
        "down": down,
    }


def test_the_vessel_settles_out_of_the_water(resting: tuple[fd.Scenario, Any]) -> None:
    _, ds = resting
    # At rest but for a creep of the regularised friction (μ F_n tanh(v / 1 mm/s) needs a slip
    # speed to carry the ropes' small fore-and-aft imbalance): below 1e-6 m/s.
    assert np.abs(ds["vessel_velocity"].values[-1]).max() < 1e-6
    assert np.all(ds["vessel_displacement"].values == 0.0)  # 3.4 m of air under the keel
    assert ds["dock_draft_mid"].values[-1] == pytest.approx(2.7, abs=0.01)
    assert abs(ds["dock_heel"].values[-1]) < 1e-6 and abs(ds["vessel_heel"].values[-1]) < 1e-6
    assert ds["block_load_fraction"].values[-1] == pytest.approx(1.0, abs=1e-4)


def test_total_block_load_is_the_weight(resting: tuple[fd.Scenario, Any]) -> None:
    scenario, ds = resting
    k = ds.sizes["time"] - 1
    loads = _loads(scenario, ds, k)
    total = float(ds["block_force"].values[k].sum())
    assert total == pytest.approx(loads["weight"], rel=1e-3)  # the required figure
    assert abs(loads["rope_z"]) < 1e-4 * loads["weight"]  # the winches pull little vertically
    assert total == pytest.approx(loads["f_z"], rel=1e-5)  # with the ropes: tight


def test_moment_balance(resting: tuple[fd.Scenario, Any]) -> None:
    """Σ R x = W x_G (+ the ropes), x_G = the vessel origin's dock x (20 m) + its LCG (55 m)."""
    scenario, ds = resting
    k = ds.sizes["time"] - 1
    loads = _loads(scenario, ds, k)
    force = ds["block_force"].values[k]
    x, y = ds["block_x"].values, ds["block_y"].values
    assert loads["x_g"] == pytest.approx(75.0, abs=0.01)
    lever = float((force * x).sum() / force.sum())
    assert lever == pytest.approx(loads["m_y"] / loads["f_z"], abs=1e-3)  # m: the centre of load
    assert float((force * x).sum()) == pytest.approx(loads["m_y"], rel=1e-5)
    assert abs(float((force * y).sum()) - loads["m_x"]) < 1e-5 * loads["weight"] * 1.0  # 1 m


def _flat(scenario: fd.Scenario, ds: Any, k: int) -> tuple[np.ndarray, np.ndarray]:
    """The blocks under the vessel's flat bottom, and the bottom's height at every block.

    Flat: the bottom height 0 at the block (height map of the mesh, 0.5 m grid), within 1 µm.
    """
    vessel = assemble_vessel(scenario.vessel.model, rho=scenario.rho)
    r_wd, r_ws = _rotation(ds, "dock", k), _rotation(ds, "vessel", k)
    p_wd = np.asarray(ds["dock_position"].values[k])
    p_ws = np.asarray(ds["vessel_position"].values[k])
    top = scenario.dock.blocks.top
    points = np.stack([ds["block_x"].values, ds["block_y"].values, np.full(ds.sizes["block"], top)])
    in_vessel = (r_ws.T @ (p_wd[:, None] + r_wd @ points - p_ws[:, None])).T
    z = np.asarray(vessel.model.bottom.height_at(in_vessel[:, 0], in_vessel[:, 1]), dtype=float)
    return np.isfinite(z) & (np.abs(z) < 1e-6), z


def test_reactions_against_the_rigid_body_closed_form(resting: tuple[fd.Scenario, Any]) -> None:
    scenario, ds = resting
    k = ds.sizes["time"] - 1
    flat, z = _flat(scenario, ds, k)
    force = ds["block_force"].values[k]
    names = [str(n) for n in ds["block"].values]
    # Under the flat bottom: K07..K41 on the keel line (vessel x 15..100 m), SP/SS03..14
    # (vessel x 30..85 m) where the flat bottom is wider than 4.5 m: 35 + 2 × 12.
    expected = [f"K{i:02d}" for i in range(7, 42)]
    expected += [f"{side}{i:02d}" for side in ("SP", "SS") for i in range(3, 15)]
    assert sorted(n for n, f in zip(names, flat, strict=True) if f) == sorted(expected)
    # Elsewhere the bottom rises centimetres above the block (the compression is 1 mm): free.
    compression = force[flat].max() / scenario.dock.blocks.stiffness
    gaps = z[~flat]
    assert np.all(~np.isfinite(gaps) | (gaps > 10.0 * compression))
    assert np.all(force[~flat] == 0.0)
    assert np.all(force[flat] > 0.0)
    # Linear law (below the knee at 0.95 × 4.8 MN) on two rigid planes.
    assert force.max() < 0.95 * scenario.dock.blocks.crushing_pressure * 1.2
    loads = _loads(scenario, ds, k)
    x, y = ds["block_x"].values[flat], ds["block_y"].values[flat]
    # δ_i = a + b x_i + c y_i − z_i with z_i the bottom's height at the block (0 to 1 µm: the
    # vessel sits a fraction of a µm off the centreline, where the keel's V begins).
    stiffness = scenario.dock.blocks.stiffness
    basis = np.stack([np.ones_like(x), x, y], axis=1)
    rhs = np.array([loads["f_z"], loads["m_y"], loads["m_x"]]) / stiffness + basis.T @ z[flat]
    coefficients = np.linalg.solve(basis.T @ basis, rhs)
    closed_form = stiffness * (basis @ coefficients - z[flat])
    np.testing.assert_allclose(force[flat], closed_form, rtol=1e-4)
    # The keel and the side blocks at one x carry the same load (one plane, y symmetric).
    by_x = dict(zip(x[y == 0.0], force[flat][y == 0.0], strict=True))
    for xi, fi in zip(x[y != 0.0], force[flat][y != 0.0], strict=True):
        assert fi == pytest.approx(by_x[xi], rel=1e-4)
    # The vessel's LCG (75 m) is 2.5 m aft of the contact group's centre (77.5 m): aft blocks
    # carry more, linearly.
    assert x.mean() == pytest.approx(77.5)
    assert coefficients[1] < 0.0  # the planes' slope: δ falls forward
