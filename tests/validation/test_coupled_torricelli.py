"""Gravity flooding of one tank with the dock held fixed (docs/validation.md, "gravity flooding").

Scenario: data/scenarios/gravity_flooding_fixed.toml. FD150 held upright at T = 8.0 m, every
tank empty; AS.flood (DN500) and P4C.valve (DN300) open at t = 0 (30 s actuators) and the sea
runs through the AS sea chest, 28.1 m of DN500 main and the 10 m DN300 branch into the
wall-sided box tank P4C (18.75 × 14 m, permeability μ = 0.97, 0 ≤ z ≤ 4.5 m).

Reference (Torricelli-type equalisation, docs/physics.md §6): the line has no storage, so its flow
is a quasi-steady Q = √(Δh / R) with Δh = T − z_level (sea-chest head 0, tank head = its level
in the earth frame) and R = Σ (f L/D + K) / (2 g a²) over the line's pipes and fully open
valves (Darcy–Weisbach; f by Colebrook–White at the actual Reynolds number, computed here by
hand from the dock file's data; K(90°) = 0.24 from the valve table), plus the entrance loss
where the sea enters the line (the sea chest's K_in = 0.5, on the DN500 flooding valve's bore)
and the exit loss where it enters the tank (P4C's K_out = 1.0, on the DN300 valve's bore),
docs/physics.md §6. With V = μ A z, dΔh/dt = −√(Δh/R)/(μ A), so for constant R
√Δh(t) = √Δh₀ − (t − t₀) / (2 μ A √R)  (Δh^{1/2} falls linearly in time).
R varies with the friction factor, monotonically between R(Δh₀) at the start and R(Δh_end)
at the end (Δh_end = T − the level where inflow stops); by comparison of the ODEs the exact
level history lies between the two constant-R solutions.

Checks (from t₀, the first output with both valves fully open, ≈ 35 s, to the tank_full event):
1. the hand R agrees with R = Δh/Q² of a steady solve of the dock's network at the start and
   end heads (``floatdock.hydraulics``: a separate code path from the DAE's time integration),
   to 1e-4: the network's regularisation of Q|Q| moves Q by (v_ε/v)²/4 < 1e-6 and the leaks
   of the closed valves (1e-6 m²/s × ~8 m each, ~10 of them) change the main's flow by ~1e-4
   of its ~1e-2 share of the loss;
2. the simulated level lies inside the band of the two constant-R solutions, widened by 1 mm:
   the band is ~6 mm wide at the end; the DAE's own errors are far below 1 mm (rtol 1e-6 of
   ≤ 4.5 m, tank atol 1e-3 m³ = 4e-6 m of level, the leaks above ~3e-5 m over the run);
3. the time of the tank_full event lies between the two constant-R times to the level at which
   inflow stops (``CoupledModel.tank_cutoff_fraction`` below the top), ±2 s (the event is
   located by IDA's root finding; the band is ~4 s wide);
4. order of magnitude: the orifice form of docs/physics.md §6, t = 2 A_t (√H₀ − √H₁) / (C a √(2g)),
   with C = 0.61 (a sharp orifice) and a the DN300 bore gives the filling time within a factor 2.
"""

from __future__ import annotations

import functools
import math
from pathlib import Path

import numpy as np
import pytest

import floatdock as fd
from floatdock import hydraulics
from floatdock.io.dock import DockModel
from floatdock.io.network import Pipe

SCENARIOS = Path(__file__).resolve().parents[2] / "data" / "scenarios"
SCENARIO = SCENARIOS / "gravity_flooding_fixed.toml"
TANK = "P4C"
LINE = ["AS.flood", "AS.main3", "AS.main4", "P4C.branch", "P4C.valve"]  # sea chest → tank
OPEN = ["P4C.valve", "AS.flood"]


def colebrook_white(reynolds: float, relative_roughness: float) -> float:
    """Darcy friction factor: 1/√f = −2 log10(ε/(3.7 D) + 2.51/(Re √f)) by fixed point."""
    f = 0.02
    for _ in range(200):
        f_new = -2.0 * math.log10(relative_roughness / 3.7 + 2.51 / (reynolds * math.sqrt(f)))
        f_new = f_new**-2
        if abs(f_new - f) < 1e-15:
            break
        f = f_new
    return f_new


def hand_resistance(dock: DockModel, flow: float, g: float) -> float:
    """R (s²/m⁵) of the line at a flow (m³/s): Σ (f L/D + K) / (2 g a²).

    With the sea chest's entrance loss on the first link's bore and the tank's exit loss on
    the last's.
    """
    links = {link.name: link for link in dock.network.links}
    chest = dock.network.node(links[LINE[0]].from_node)
    tank = dock.network.node(links[LINE[-1]].to_node)
    assert chest.type == "sea_chest" and tank.type == "tank"
    total = 0.0
    for name in LINE:
        link = links[name]
        d = link.diameter
        area = math.pi * d * d / 4.0
        if isinstance(link, Pipe):
            reynolds = flow / area * d / hydraulics.SEA_WATER_VISCOSITY
            k = colebrook_white(reynolds, link.roughness / d) * link.length / d
            k += link.loss_coefficient
        else:
            model = dock.network.valve_models[link.model]
            k = model.loss_coefficient[list(model.opening).index(90.0)]
        if name == LINE[0]:
            k += chest.entrance_loss_coefficient
        if name == LINE[-1]:
            k += tank.exit_loss_coefficient
        total += k / (2.0 * g * area * area)
    return total


def hand_resistance_at_head(dock: DockModel, head: float, g: float) -> float:
    """R at a head difference Δh (m): Q = √(Δh/R(Q)) by fixed point."""
    resistance = hand_resistance(dock, 0.5, g)
    for _ in range(100):
        resistance = hand_resistance(dock, math.sqrt(head / resistance), g)
    return resistance


@functools.cache
def flooding_run() -> dict:
    scenario = fd.load_scenario(SCENARIO)
    sim, assembly, _, status, message = fd.run_scenario(scenario)
    assert status == "completed", message
    record = sim.record()
    t = np.asarray(record["time"])
    valves = list(sim.valve_names)
    openings = record["valve_opening"][:, [valves.index(v) for v in OPEN]]
    k0 = int(np.argmax(np.all(openings >= 90.0 - 1e-9, axis=1)))
    assert openings[k0].min() >= 90.0 - 1e-9 and t[k0] <= 40.0
    j = list(sim.tank_names).index(TANK)
    full = [e["time"] for e in sim.events() if e["kind"] == "tank_full" and e["name"] == TANK]
    assert len(full) == 1, sim.events()
    tank = assembly.tanks.tanks[j]
    (x0, y0, z0), (x1, y1, z1) = np.asarray(tank.bounds)
    cutoff = assembly.model.tank_cutoff_fraction
    return {
        "scenario": scenario,
        "assembly": assembly,
        "t": t,
        "k0": k0,
        "t_full": full[0],
        "level": np.asarray(record["tank_level"][:, j]),
        "area": (x1 - x0) * (y1 - y0),
        "mu": tank.permeability,
        "bottom": z0,
        "stop_level": z1 - cutoff * (z1 - z0),
        "draft": float(scenario.initial.draft),
    }


def steady_flow(run: dict, level: float) -> float:
    """Steady flow into the tank (m³/s) at a tank level, the other tanks empty."""
    scenario, assembly = run["scenario"], run["assembly"]
    dock = scenario.dock
    levels = {t.name: t.z[0] for t in dock.tanks}
    levels[TANK] = level
    inputs = hydraulics.upright_inputs(
        assembly.network,
        dock.network,
        dock.tanks,
        run["draft"],
        tank_levels=levels,
        valve_openings=dict.fromkeys(OPEN, 90.0),
        pump_speeds=dict.fromkeys(assembly.network.pump_names, 0.0),
    )
    solution = hydraulics.solve(assembly.network, inputs)
    assert solution.report.converged, solution.report.message
    return solution.boundary_inflow[TANK]


def test_hand_line_resistance_matches_a_steady_network_solve() -> None:
    """R = Σ(fL/D + K)/(2ga²) by hand vs Δh/Q² of a steady network solve; 1e-4 relative."""
    run = flooding_run()
    scenario = run["scenario"]
    for level in (run["level"][run["k0"]], run["stop_level"]):
        head = run["draft"] - level
        by_hand = hand_resistance_at_head(scenario.dock, head, scenario.g)
        solved = head / steady_flow(run, level) ** 2
        print(f"Δh {head:.3f} m: R by hand {by_hand:.5f}, steady solve {solved:.5f} s²/m⁵")
        assert solved == pytest.approx(by_hand, rel=1e-4)


def test_level_history_between_constant_resistance_solutions() -> None:
    """Simulated level vs √Δh linear in time for R at the start and end heads; band + 1 mm."""
    run = flooding_run()
    scenario = run["scenario"]
    t, level, k0 = run["t"], run["level"], run["k0"]
    t0, head0 = t[k0], run["draft"] - level[k0]
    r_start = hand_resistance_at_head(scenario.dock, head0, scenario.g)
    r_end = hand_resistance_at_head(scenario.dock, run["draft"] - run["stop_level"], scenario.g)
    assert r_start < r_end  # f falls with Re: the line resists more as the flow slows
    tank_area = run["mu"] * run["area"]

    def reference(times: np.ndarray, resistance: float) -> np.ndarray:
        root = math.sqrt(head0) - (times - t0) / (2.0 * tank_area * math.sqrt(resistance))
        return run["draft"] - root**2

    window = (t >= t0) & (t < run["t_full"])
    assert window.sum() > 100
    slow, fast = reference(t[window], r_end), reference(t[window], r_start)
    below = float(np.max(slow - level[window]))
    above = float(np.max(level[window] - fast))
    position = (level[window][-1] - slow[-1]) / (fast[-1] - slow[-1])
    print(
        f"t0 {t0:.1f} s, Δh0 {head0:.4f} m, R {r_start:.4f} … {r_end:.4f} s²/m⁵: band width up to "
        f"{np.max(fast - slow) * 1e3:.2f} mm; at {t[window][-1]:.0f} s the simulated level is "
        f"{position:.2f} of the way from the slow to the fast curve; largest excursion outside "
        f"the band {max(below, above, 0.0) * 1e6:.1f} µm"
    )
    assert below <= 1e-3
    assert above <= 1e-3

    # The tank_full event: between the constant-R times to the level at which inflow stops.
    head_stop = run["draft"] - run["stop_level"]
    times = [
        t0 + 2.0 * tank_area * math.sqrt(r) * (math.sqrt(head0) - math.sqrt(head_stop))
        for r in (r_start, r_end)
    ]
    print(f"tank_full at {run['t_full']:.1f} s; Torricelli {times[0]:.1f} … {times[1]:.1f} s")
    assert times[0] - 2.0 <= run["t_full"] <= times[1] + 2.0


def test_filling_time_order_of_magnitude() -> None:
    """docs/physics.md t = 2 A_t (√H₀ − √H₁)/(C a √(2g)), C = 0.61, a = DN300 bore: within 2×."""
    run = flooding_run()
    g = run["scenario"].g
    head0 = run["draft"] - run["bottom"]
    head1 = run["draft"] - run["stop_level"]
    bore = math.pi * 0.3**2 / 4.0
    estimate = (
        2.0
        * run["mu"]
        * run["area"]
        * (math.sqrt(head0) - math.sqrt(head1))
        / (0.61 * bore * math.sqrt(2.0 * g))
    )
    print(f"filling time: simulated {run['t_full']:.0f} s, orifice estimate {estimate:.0f} s")
    assert 0.5 <= run["t_full"] / estimate <= 2.0
