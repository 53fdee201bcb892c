"""Pipe network vs EPANET 2.2 (through WNTR's EpanetSimulator) on the same inputs.

Reference: EPANET 2.2 (Rossman et al. 2020) run by WNTR ``EpanetSimulator`` with
``headloss = 'D-W'``: pipes by Darcy–Weisbach with the Swamee–Jain friction factor (EPANET's
hydcoeffs.c ``DWpipecoeff``; Hagen–Poiseuille below Re 2000, Dunlop's cubic in between), minor
losses K V²/2g, throttle-control valves (TCV, setting = K on the valve diameter: the butterfly
valves at a fixed opening), pumps by a 3-point head curve (EPANET fits H = A − B Q^C; the points
(0, 18), (Q_r, 12), (√3 Q_r, 0) give C = 2 exactly, our H = 18 − 6 (Q/Q_r)²) and relative speed
settings (affinity: H = n² A − B Q² for C = 2, ours with a₁ = 0).

Boundary losses (docs/physics.md §6): ours are the defaults, an entrance loss of 0.5 where the
water leaves a tank (on the tank valve's bore) and an exit loss of 1.0 where it enters the
outlet (on the discharge's bore); EPANET has none, so they are given to it as minor losses of
the same links (the tank valves' TCV settings + 0.5, the discharges' + 1.0): every tank drains
here, so the flow's direction at each boundary is known and the two laws are the same. The
pumps' run-out (ours: 1.2 Q_r by default) is set to the curve's last point √3 Q_r, where
EPANET's data end, and their NPSH check is off (EPANET has none).

Same inputs: EPANET's constants in ours (g = 32.2 ft/s² = 9.81456 m/s², its default viscosity
1.1e-5 ft²/s = 1.02193e-6 m²/s, hydcoeffs.c), reservoir heads = our boundary heads, and every K
given to ours multiplied by 0.02517/0.0251734 = 0.999864, because EPANET converts minor-loss
coefficients with that rounded constant (without it the heads differ by 1.4e-4 of the minor
losses, 2.7e-4 m here).

The network: two pump groups, each with three tanks on throttled butterfly valves (K at table
openings: 90° 0.24, 60° 3.91, 45° 18.7, 50° 10.8), DN300 branches with fittings K 1.5, a DN500
main, a pump and a DN500 discharge to a submerged outlet; a DN400 cross-over valve at 50°
joins the suction tees; group 2's pump runs at 0.9 of rated speed.

Tolerances:
- our Swamee–Jain run vs EPANET (same friction formula): flows 1e-5 relative, heads 1e-5 m.
  EPANET converges to ``accuracy`` (set to 1e-8: Σ|ΔQ|/Σ|Q|), and its binary output is single
  precision (6e-8 relative, ~1e-6 m on heads of ~10 m); our regularisation of Q|Q| moves flows
  by (v_ε/v)²/4 < 1e-6 at v > 0.5 m/s.
- our Colebrook–White run vs EPANET: the friction formulas differ (Swamee–Jain is an explicit fit
  of Colebrook–White); at each pipe's Re and ε/D the relative difference of f is computed from
  the two formulas (not from the network solutions); a friction-dominated flow scales as f^(−1/2),
  so flows may differ by half the largest |Δf/f| (plus 1e-4), and a head by at most
  |Δf/f| times the largest head drop in the network.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
import wntr

from floatdock import _core

G_EPANET = 32.2 * 0.3048  # m/s², EPANET's gravity
NU_EPANET = 1.1e-5 * 0.3048**2  # m²/s, EPANET's default kinematic viscosity
# EPANET converts K to its Q² basis with the rounded constant 0.02517 for 8/(g π²) =
# 0.0251734 (input.c / hydcoeffs.c, g = 32.2 ft/s²): its minor losses are this factor of ours.
MINOR_FACTOR = 0.02517 / (8.0 / (32.2 * math.pi**2))
Q_RATED = 2400.0 / 3600.0
ENTRANCE, EXIT = 0.5, 1.0  # our default boundary losses (tanks → valves, discharges → outlets)
K_TABLE = {90.0: 0.24, 80.0: 0.52, 70.0: 1.54, 60.0: 3.91, 50.0: 10.8, 45.0: 18.7, 40.0: 32.6}

TANKS = {  # name: (group, head m, valve opening deg)
    "T1": (1, -2.0, 90.0),
    "T2": (1, -3.0, 60.0),
    "T3": (1, -1.5, 45.0),
    "T4": (2, -2.5, 90.0),
    "T5": (2, -1.0, 50.0),
    "T6": (2, -3.5, 90.0),
}
OUTLET_HEAD = {1: 0.3, 2: 0.0}
TEE = {"T1": "j0", "T2": "j0", "T3": "j1", "T4": "j0", "T5": "j1", "T6": "j1"}
CROSSOVER_OPENING = 50.0
SPEED = {1: 1.0, 2: 0.9}
ROUGHNESS = 1e-4


def _pipes() -> list[tuple[str, str, str, float, float, float]]:
    """(name, from, to, diameter, length, K) of every pipe."""
    pipes = []
    for tank, (group, _, _) in TANKS.items():
        tee = f"G{group}.{TEE[tank]}"
        pipes.append((f"{tank}.branch", tee, f"{tank}.in", 0.3, 10.0, 1.5))
    for group in (1, 2):
        pipes.append((f"G{group}.main", f"G{group}.j0", f"G{group}.j1", 0.5, 18.75, 0.0))
        pipes.append((f"G{group}.to_pump", f"G{group}.j1", f"G{group}.suction", 0.5, 9.4, 0.0))
        pipes.append((f"G{group}.discharge", f"G{group}.out", f"G{group}.outlet", 0.5, 20.0, 0))
    return pipes


def _valves() -> list[tuple[str, str, str, float, float]]:
    """(name, from, to, diameter, K) of every valve; tank valves from branch to tank."""
    valves = [
        (f"{tank}.valve", f"{tank}.in", tank, 0.3, K_TABLE[opening])
        for tank, (_, _, opening) in TANKS.items()
    ]
    valves.append(("crossover", "G1.suction", "G2.suction", 0.4, K_TABLE[CROSSOVER_OPENING]))
    return valves


def _pumps() -> list[tuple[str, str, str, float]]:
    return [(f"G{g}.pump", f"G{g}.suction", f"G{g}.out", SPEED[g]) for g in (1, 2)]


def _junctions() -> list[str]:
    names = [f"{tank}.in" for tank in TANKS]
    for g in (1, 2):
        names += [f"G{g}.j0", f"G{g}.j1", f"G{g}.suction", f"G{g}.out"]
    return names


def _run_epanet(tmp_path: Path) -> tuple[dict[str, float], dict[str, float]]:
    wn = wntr.network.WaterNetworkModel()
    wn.options.hydraulic.headloss = "D-W"
    wn.options.hydraulic.accuracy = 1e-8
    wn.options.hydraulic.trials = 500
    wn.options.time.duration = 0
    for name in _junctions():
        wn.add_junction(name, base_demand=0.0, elevation=-12.0)
    for tank, (_, head, _) in TANKS.items():
        wn.add_reservoir(tank, base_head=head)
    for g in (1, 2):
        wn.add_reservoir(f"G{g}.outlet", base_head=OUTLET_HEAD[g])
    for name, a, b, d, length, k in _pipes():
        k += EXIT if b.endswith(".outlet") else 0.0
        wn.add_pipe(name, a, b, length=length, diameter=d, roughness=ROUGHNESS, minor_loss=k)
    for name, a, b, d, k in _valves():
        k += ENTRANCE if b in TANKS else 0.0
        wn.add_valve(name, a, b, diameter=d, valve_type="TCV", initial_setting=k)
    wn.add_curve("ballast", "HEAD", [(0.0, 18.0), (Q_RATED, 12.0), (math.sqrt(3) * Q_RATED, 0.0)])
    for name, a, b, speed in _pumps():
        wn.add_pump(name, a, b, pump_type="HEAD", pump_parameter="ballast", speed=speed)
    sim = wntr.sim.EpanetSimulator(wn)
    results = sim.run_sim(file_prefix=str(tmp_path / "epanet"))
    flows = results.link["flowrate"].iloc[0].to_dict()
    heads = results.node["head"].iloc[0].to_dict()
    return flows, heads


def _ours(friction_law: str) -> tuple[dict[str, float], dict[str, float], object]:
    spec = _core.NetworkSpec()
    options = _core.NetworkOptions()
    options.friction_law = getattr(_core.FrictionLaw, friction_law)
    options.g = G_EPANET
    options.kinematic_viscosity = NU_EPANET
    spec.options = options
    nodes = [_core.NodeSpec(name, _core.NodeKind.junction) for name in _junctions()]
    boundary = (ENTRANCE * MINOR_FACTOR, EXIT * MINOR_FACTOR)  # as EPANET converts its K
    nodes += [_core.NodeSpec(tank, _core.NodeKind.tank, *boundary) for tank in TANKS]
    nodes += [_core.NodeSpec(f"G{g}.outlet", _core.NodeKind.outlet, *boundary) for g in (1, 2)]
    links = []
    for name, a, b, d, length, k in _pipes():
        s = _core.LinkSpec()
        s.name, s.kind, s.from_node, s.to_node = name, _core.LinkKind.pipe, a, b
        s.diameter, s.length, s.roughness = d, length, ROUGHNESS
        s.loss_coefficient = k * MINOR_FACTOR
        links.append(s)
    for name, a, b, d, _k in _valves():
        s = _core.LinkSpec()
        s.name, s.kind, s.from_node, s.to_node = name, _core.LinkKind.valve, a, b
        s.diameter = d
        s.valve_opening = np.array(sorted(K_TABLE))
        s.valve_loss_coefficient = [K_TABLE[o] * MINOR_FACTOR for o in sorted(K_TABLE)]
        links.append(s)
    for name, a, b, _speed in _pumps():
        s = _core.LinkSpec()
        s.name, s.kind, s.from_node, s.to_node = name, _core.LinkKind.pump, a, b
        s.shutoff_head, s.head_quadratic, s.rated_flow = 18.0, -6.0 / Q_RATED**2, Q_RATED
        s.max_flow, s.npsh_required = math.sqrt(3.0) * Q_RATED, 0.0
        links.append(s)
    spec.nodes, spec.links = nodes, links
    net = _core.build_pipe_network(spec)
    inputs = _core.NetworkInputs(net)
    heads = {tank: head for tank, (_, head, _) in TANKS.items()}
    heads.update({f"G{g}.outlet": OUTLET_HEAD[g] for g in (1, 2)})
    inputs.boundary_head = np.array([heads[name] for name in net.boundary_names])
    openings = {f"{tank}.valve": o for tank, (_, _, o) in TANKS.items()}
    openings["crossover"] = CROSSOVER_OPENING
    inputs.valve_opening = np.array([openings[name] for name in net.valve_names])
    inputs.pump_speed = np.array([SPEED[int(name[1])] for name in net.pump_names])
    solution = _core.solve_steady(net, inputs)
    assert solution.report.converged, solution.report.message
    state = np.array(solution.state)
    flows = dict(zip(net.link_names, state[: net.link_count], strict=True))
    node_heads = dict(zip(net.node_names, _core.node_heads(net, inputs, state), strict=True))
    return flows, node_heads, net


def _friction_difference(flows: dict[str, float]) -> float:
    """Max over pipes of |f_SJ / f_CW − 1| at each pipe's Re and ε/D (formulas only)."""
    worst = 0.0
    for name, _a, _b, d, _length, _k in _pipes():
        re = abs(flows[name]) / (math.pi * d * d / 4) * d / NU_EPANET
        sj = _core.darcy_friction_factor(re, ROUGHNESS / d, _core.FrictionLaw.swamee_jain)
        cw = _core.darcy_friction_factor(re, ROUGHNESS / d, _core.FrictionLaw.colebrook_white)
        worst = max(worst, abs(sj / cw - 1.0))
    return worst


@pytest.fixture(scope="module")
def epanet(tmp_path_factory: pytest.TempPathFactory) -> tuple[dict, dict]:
    return _run_epanet(tmp_path_factory.mktemp("epanet"))


def _report(flows: dict, heads: dict, ref_flows: dict, ref_heads: dict) -> tuple[float, float]:
    flow_err = max(
        abs(flows[k] / ref_flows[k] - 1.0) for k in ref_flows if abs(ref_flows[k]) > 1e-3
    )
    head_err = max(abs(heads[k] - ref_heads[k]) for k in ref_heads)
    print(f"max relative flow difference {flow_err:.2e}, max head difference {head_err:.2e} m")
    return flow_err, head_err


def test_swamee_jain_matches_epanet(epanet: tuple[dict, dict]) -> None:
    ref_flows, ref_heads = epanet
    flows, heads, _ = _ours("swamee_jain")
    assert all(abs(ref_flows[f"G{g}.pump"]) > 0.3 for g in (1, 2))  # pumps are delivering
    flow_err, head_err = _report(flows, heads, ref_flows, ref_heads)
    assert flow_err < 1e-5
    assert head_err < 1e-5


def test_colebrook_white_within_the_friction_formula_difference(
    epanet: tuple[dict, dict],
) -> None:
    ref_flows, ref_heads = epanet
    flows, heads, _ = _ours("colebrook_white")
    df = _friction_difference(flows)
    drop = max(ref_heads.values()) - min(ref_heads.values())
    flow_err, head_err = _report(flows, heads, ref_flows, ref_heads)
    print(f"max |f_SJ/f_CW - 1| over the pipes: {df:.2e}")
    assert flow_err < 0.5 * df + 1e-4
    assert head_err < df * drop + 1e-4
