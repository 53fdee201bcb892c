"""The dock girder inside the coupled simulation (docs/physics.md §9): loads, one- and two-way.

Cases and references:
- FD150 afloat at 13.0 m with level ballast (deballasting.toml's first output; upright, at
  rest): the still-water shear force and bending moment from an independent numpy integration
  of the load curve, built here from the dock file alone — buoyancy ρ g A(T) of the prismatic
  U-section (A = B d_p + 2 b_w (T − d_p)), the uniform lightship, the two cranes as point
  loads and every tank's water uniform over its length (box tanks, level) — and the deflection
  relative to the chord by integrating Timoshenko's beam, θ' = M / EI, w' = θ − V / kGA
  (beam_model.hpp's signs). The engine builds the same loads from its slab clipping, its tank
  states and its beam FE, a different path.
- RV115 resting on the blocks (vessel_undocking.toml's start, held 600 s to settle, as
  tests/validation/test_vessel_on_blocks.py): both the dock and the vessel are rigid bodies
  apart from the girder's deflection w, and the block law is linear, so under the flat bottom
  each block's compression less the deflection of its station (a block top raised by w is
  compressed w more) is the distance between two planes: δ_i − w_i = a + b x_i + c y_i for
  two-way coupling with a rigid vessel ([girder] vessel = "rigid"), δ_i − w_i + w_S(s_i) with
  the flexible vessel (its bottom raised by its own deflection w_S at the block's s_i is
  compressed that much less), δ_i = a + b x_i + c y_i for one-way (the dynamics never see w).
  The girders' loads are in equilibrium: the end shear force and moment (the chord reactions)
  vanish against the loads, the dock's and the vessel's.
- The stiff limit: with E × 1000 the two-way deflection tends to the one-way one (the feedback
  vanishes) — for the rigid vessel, and for the flexible one when it is stiffened as much.

Tolerances: the independent load curve integrates the same physics exactly (trapezoid rule on
0.5 mm steps, error below 1e-7 relative); the engine's equilibrium draught is converged to
1e-9 m and its tank volumes and buoyancy are exact, so 1e-4 of the largest moment and 1e-3 of
the largest deflection are margins for the remaining imbalance (the chord reactions, 3e-4 of
the total load at most in these runs). The plane fits hold to the integrator's accuracy on the
compressions (1e-6 m absolute on positions → 2e-5 m).
"""

from __future__ import annotations

import dataclasses
from pathlib import Path
from typing import Any

import numpy as np
import pytest

import floatdock as fd
from floatdock.girder import girder_section_properties
from floatdock.io.scenario import Phase
from floatdock.results import results_dataset

ROOT = Path(__file__).resolve().parents[2]
SCENARIOS = ROOT / "data" / "scenarios"
SETTLE = 600.0


def _first_output(name: str, coupling: str) -> Any:
    scenario = fd.load_scenario(SCENARIOS / f"{name}.toml")
    held = dataclasses.replace(
        scenario,
        girder_coupling=coupling,
        phases=(Phase(name="hold", max_duration=1.0, stop_when=(), actions=()),),
    )
    sim, _, phases, status, message = fd.run_scenario(held)
    assert status == "completed", message
    return held, results_dataset(sim, held, phases, status, message)


def _cumulative(y: np.ndarray, x: np.ndarray) -> np.ndarray:
    out = np.zeros_like(y)
    out[1:] = np.cumsum(0.5 * (y[1:] + y[:-1]) * np.diff(x))
    return out


def test_still_water_moment_and_deflection_match_independent_integration() -> None:
    scenario, ds = _first_output("deballasting", "one_way")
    dock = scenario.dock
    spec = dock.hull_spec
    rho, g = scenario.rho, scenario.g
    draft = float(ds["dock_draft_mid"].values[0])
    assert abs(float(ds["dock_heel"].values[0])) < 1e-6
    assert abs(float(ds["dock_trim"].values[0])) < 1e-6
    x = np.linspace(0.0, spec.length, 300_001)
    area = spec.breadth * spec.pontoon_depth + 2.0 * spec.wall_width * (draft - spec.pontoon_depth)
    q = np.full_like(x, rho * g * area)
    ls = dock.lightship
    q -= np.where((x >= ls.x_start) & (x <= ls.x_end), ls.mass / (ls.x_end - ls.x_start) * g, 0.0)
    volumes = ds["tank_volume"].values[0]
    for tank, volume in zip(dock.tanks, volumes, strict=True):
        (x0, x1) = tank.x
        inside = (x >= x0) & (x < x1) if x1 < spec.length else (x >= x0) & (x <= x1)
        q -= np.where(inside, rho * volume / (x1 - x0) * g, 0.0)
    shear = _cumulative(q, x)
    for p in ls.point_masses:
        shear -= np.where(x > p.position[0], p.mass * g, 0.0)
    moment = _cumulative(shear, x)
    stations = ds["station"].values
    expected_m = np.interp(stations, x, moment)
    engine_m = ds["bending_moment"].values[0]
    scale = np.abs(expected_m).max()
    print(f"still-water moment: max |M| {scale / 1e6:.2f} MN m, largest difference "
          f"{np.abs(engine_m - expected_m).max() / scale:.2e} of it")
    assert np.abs(engine_m - expected_m).max() < 1e-4 * scale
    # Deflection relative to the chord: θ' = M/EI, w' = θ − V/kGA.
    section = girder_section_properties(dock.girder)
    theta = _cumulative(moment / section.bending_stiffness, x)
    w = _cumulative(theta - shear / section.shear_stiffness, x)
    w -= w[0] + (w[-1] - w[0]) * (x - x[0]) / (x[-1] - x[0])
    expected_w = np.interp(stations, x, w)
    engine_w = ds["deflection"].values[0]
    scale_w = np.abs(expected_w).max()
    print(f"still-water deflection: max |w| {scale_w * 1e3:.3f} mm, largest difference "
          f"{np.abs(engine_w - expected_w).max() / scale_w:.2e} of it")
    assert np.abs(engine_w - expected_w).max() < 1e-3 * scale_w


@pytest.fixture(scope="module")
def resting() -> dict[str, Any]:
    scenario = fd.load_scenario(SCENARIOS / "vessel_undocking.toml")
    settle = Phase(name="settle", max_duration=SETTLE, stop_when=(), actions=())
    out = {}
    for name, coupling, vessel in (
        ("one_way", "one_way", "flexible"),
        ("two_way", "two_way", "flexible"),
        ("two_way_rigid", "two_way", "rigid"),
    ):
        held = dataclasses.replace(
            scenario, phases=(settle,), girder_coupling=coupling, vessel_hull_girder=vessel
        )
        sim, _, phases, status, message = fd.run_scenario(held)
        assert status == "completed", message
        out[name] = results_dataset(sim, held, phases, status, message)
    return out


def _plane_residual(ds: Any, with_deflection: bool) -> tuple[float, int]:
    k = -1
    x = np.asarray(ds["block_x"].values, dtype=float)
    y = np.asarray(ds["block_y"].values, dtype=float)
    force = ds["block_force"].values[k]
    delta = ds["block_penetration"].values[k]
    loaded = np.isfinite(delta) & (force > 1e3) & (delta > 0.0)
    gap = delta.copy()
    if with_deflection:
        w = np.interp(x, ds["station"].values, ds["deflection"].values[k])
        gap = delta - w
        if "vessel_deflection" in ds:
            # the vessel's bottom at the blocks' s: a station under every loaded block
            s = x - (ds["vessel_position"].values[k][0] - ds["dock_position"].values[k][0])
            w_s = np.interp(s, ds["vessel_station"].values, ds["vessel_deflection"].values[k])
            stations = ds["vessel_station"].values
            on_station = np.abs(s[:, None] - stations[None, :]).min(axis=1) < 1e-2
            loaded &= on_station
            gap = gap + w_s
    a = np.column_stack([np.ones(loaded.sum()), x[loaded], y[loaded]])
    coefficients, *_ = np.linalg.lstsq(a, gap[loaded], rcond=None)
    return float(np.abs(a @ coefficients - gap[loaded]).max()), int(loaded.sum())


@pytest.mark.parametrize("two_way", ["two_way", "two_way_rigid"])
def test_blocks_follow_the_deflected_girder_in_two_way_coupling(
    resting: dict[str, Any], two_way: str
) -> None:
    """One-way and two-way (flexible or rigid vessel): the compressions on their planes.

    With the flexible vessel only the blocks under its stations are fitted: between its
    stations its deflection also has the element's own bending (the validation in
    tests/validation/test_flexible_vessel_on_blocks.py checks those blocks against an
    independent solution).
    """
    one, two = resting["one_way"], resting[two_way]
    residual_one, n_one = _plane_residual(one, with_deflection=False)
    residual_two, n_two = _plane_residual(two, with_deflection=True)
    print(f"one-way: {n_one} loaded blocks, plane residual {residual_one:.2e} m; {two_way}: "
          f"{n_two} loaded blocks, plane residual of δ − w {residual_two:.2e} m")
    assert residual_one < 2e-5
    assert residual_two < 2e-5
    assert n_two >= 10
    # Without the deflection the two-way compressions are not planar: the girder's sag is
    # centimetres, a thousand times the fit's tolerance.
    assert _plane_residual(two, with_deflection=False)[0] > 1e-3
    # Both carry the vessel: the same total block force (weight and the ropes' pull) to 1e-3
    # (the vessel settles at a slightly different pose, which changes the winch ropes' angles;
    # measured 2.8e-4).
    total_one = float(one["block_force"].values[-1].sum())
    total_two = float(two["block_force"].values[-1].sum())
    print(f"total block force: two-way vs one-way {abs(total_two - total_one) / total_one:.1e}")
    assert abs(total_two - total_one) < 1e-3 * total_one


def test_girder_loads_are_in_equilibrium(resting: dict[str, Any]) -> None:
    for coupling, ds in resting.items():
        if "vessel_bending_moment" in ds:
            m_vessel = ds["vessel_bending_moment"].values
            v_vessel = ds["vessel_shear_force"].values
            ends = np.abs(m_vessel[:, [0, -1]]).max() / np.abs(m_vessel).max()
            print(f"{coupling}: the vessel's end moments {ends:.1e} of its largest")
            assert ends < 1e-3
            assert np.abs(v_vessel[:, -1]).max() < 1e-3 * np.abs(v_vessel).max()
        moment = ds["bending_moment"].values
        shear = ds["shear_force"].values
        m_end = np.abs(moment[:, -1]).max() / np.abs(moment).max()
        v_end = np.abs(shear[:, -1]).max() / np.abs(shear).max()
        print(f"{coupling}: end moment {m_end:.1e}, end shear {v_end:.1e} of the largest; "
              f"imbalance {float(ds['girder_load_imbalance'].max()):.1e}")
        assert m_end < 1e-3
        assert v_end < 1e-3
        # What the relief balances (added mass, damping, mooring: the dock's own accelerations
        # are in the loads) is small once the vessel has settled; two-way starts with a
        # transient (the deflection first appears at t = 0), 7e-2 in the first output.
        assert float(ds["girder_load_imbalance"].values[-10:].max()) < 1e-3


@pytest.mark.parametrize("vessel", ["rigid", "stiff"])
def test_two_way_tends_to_one_way_for_a_stiff_girder(tmp_path: Path, vessel: str) -> None:
    """E × 1000 on the dock, and the vessel rigid or its hull girder stiffened: two-way → one-way.

    The vessel's rules estimate (2.4e12 N·m², 1.4e10 N) times 1e5: on blocks of 1.5e9 N/m a
    vessel only 1000 times stiffer still bends by about 0.03 mm over its span under its
    overhangs, against compressions of 0.5 mm (measured 4.0 % here; 1e4: 1.8 %; 1e5: 1.54 %,
    against 1.43 % for the rigid vessel: the flexible vessel tends to the rigid one).
    """
    source = (ROOT / "data" / "docks" / "fd150.toml").read_text(encoding="utf-8")
    stiff = source.replace('youngs_modulus = "206 GPa"', 'youngs_modulus = "206000 GPa"')
    assert stiff != source
    (tmp_path / "docks").mkdir()
    (tmp_path / "docks" / "fd150.toml").write_text(stiff, encoding="utf-8")
    table = ROOT / "data" / "docks" / "fd150_hydrodynamics.nc"
    (tmp_path / "docks" / table.name).write_bytes(table.read_bytes())
    text = (SCENARIOS / "vessel_undocking.toml").read_text(encoding="utf-8")
    scenario_path = tmp_path / "scenarios" / "stiff.toml"
    scenario_path.parent.mkdir()
    scenario_path.write_text(text, encoding="utf-8")
    vessel_dir = tmp_path / "vessels"
    vessel_dir.mkdir()
    for f in (ROOT / "data" / "vessels").iterdir():
        (vessel_dir / f.name).write_bytes(f.read_bytes())
    if vessel == "stiff":
        with (vessel_dir / "rv115.toml").open("a", encoding="utf-8") as out:
            out.write(
                "\n[hull_girder]\nx = [0.0, 115.0]\nbending_stiffness = [2.4e17, 2.4e17]\n"
                "shear_stiffness = [1.4e15, 1.4e15]\n"
            )
    base = fd.load_scenario(scenario_path)
    base = dataclasses.replace(
        base, vessel_hull_girder="rigid" if vessel == "rigid" else "flexible"
    )
    settle = Phase(name="settle", max_duration=60.0, stop_when=(), actions=())
    results = {}
    for coupling in ("one_way", "two_way"):
        held = dataclasses.replace(base, phases=(settle,), girder_coupling=coupling)
        sim, _, phases, status, message = fd.run_scenario(held)
        assert status == "completed", message
        results[coupling] = results_dataset(sim, held, phases, status, message)
    m1 = results["one_way"]["bending_moment"].values[-1]
    m2 = results["two_way"]["bending_moment"].values[-1]
    difference = np.abs(m2 - m1).max() / np.abs(m1).max()
    print(f"E x 1000: two-way vs one-way bending moment, largest difference {difference:.2e}")
    assert difference < 2e-2
