"""Binding surface and glue of the ballast network (floatdock._core + floatdock.hydraulics).

References: the FD150 counts of docs/models.md; mass conservation (Σ boundary inflows = 0);
Torricelli/orifice law Q = C_d A √(2 g Δh) for a hole; central finite differences for the
Jacobian; the pump curve of docs/reference_dock.md.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

import floatdock as fd
from floatdock import _core, hydraulics

DOCK = Path(__file__).resolve().parents[2] / "data" / "docks" / "fd150.toml"
DRAFT = 11.7


@pytest.fixture(scope="module")
def dock():
    return fd.load_dock(DOCK)


@pytest.fixture(scope="module")
def model(dock):
    return hydraulics.pipe_network(dock.network)


def _tank_valves(dock) -> dict[str, float]:
    return {v.name: 90.0 for v in dock.network.valves if v.role == "tank"}


def test_fd150_model_has_every_named_component(dock, model) -> None:
    assert model.node_count == len(dock.network.nodes) == 100
    assert model.link_count == len(dock.network.links) == 100
    assert sorted(model.pump_names) == ["AP.pump", "AS.pump", "FP.pump", "FS.pump"]
    assert {"AP-AS", "FP-FS", "AP-FP", "AS-FS", "AP.flood", "P1P.valve"} <= set(model.valve_names)
    assert model.state_size == model.link_count + model.junction_count
    assert len(model.column_starts) == model.state_size + 1


def test_bad_network_raises_value_error() -> None:
    spec = _core.NetworkSpec()
    spec.nodes = [_core.NodeSpec("A", _core.NodeKind.tank), _core.NodeSpec("B")]
    link = _core.LinkSpec()
    link.name, link.from_node, link.to_node = "A", "A", "B"
    link.diameter, link.length = 0.3, 10.0
    spec.links = [link]
    with pytest.raises(ValueError, match="name also used by another node"):
        _core.build_pipe_network(spec)
    link.name, link.diameter = "p", -0.3
    spec.links = [link]
    with pytest.raises(ValueError, match=r"diameter -0\.3 m"):
        _core.build_pipe_network(spec)


def test_inputs_checked(dock, model) -> None:
    with pytest.raises(ValueError, match="valve 'nope'"):
        hydraulics.upright_inputs(
            model, dock.network, dock.tanks, DRAFT, valve_openings={"nope": 10.0}
        )
    inputs = _core.NetworkInputs(model)
    inputs.outflow_factor = np.full(model.boundary_count, 2.0)
    with pytest.raises(ValueError, match="outflow_factor"):
        inputs.check(model)


def test_fd150_solves_conserves_water_and_pumps_sit_on_their_curve(dock, model) -> None:
    inputs = hydraulics.upright_inputs(
        model, dock.network, dock.tanks, DRAFT, valve_openings=_tank_valves(dock)
    )
    solution = hydraulics.solve(model, inputs)
    assert solution.report.converged, solution.report.message
    # continuity: what leaves the tanks leaves through the outlets (1e-9 m³/s: the solve
    # tolerance on the junction rows, 1e-12 m³/s each, times ~100 junctions, with margin)
    assert abs(sum(solution.boundary_inflow.values())) < 1e-9
    q_rated = 2400.0 / 3600.0
    q_max = 1.2 * q_rated  # the default run-out
    # NPSH available: (p_atm − p_v)/(ρ g) + h_suction − z_pump, the pump at its suction node
    # (z = 0.5 m, body frame; earth frame 0.5 − draught); docs/physics.md §6.
    margin = (101325.0 - 1700.0) / (1025.0 * 9.80665)
    for pump in model.pump_names:
        q = solution.pump_flow[pump]
        assert q > 0.3
        # H = 18 − 6 (Q/Q_r)² (docs/reference_dock.md) up to the run-out; here (the tanks full
        # at 11.7 m, the pumps lift little) the flow is held at Q_max and the pump gives less
        # head than its curve (docs/physics.md §6); regularisation ≤ 1e-11 m
        curve = 18 - 6 * (q / q_rated) ** 2
        if solution.pump_runout[pump]:
            assert q == pytest.approx(q_max, rel=1e-9)
            assert solution.pump_head[pump] < curve
        else:
            assert solution.pump_head[pump] == pytest.approx(curve, abs=1e-8)
        group = pump.split(".")[0]
        lift = solution.node_head[f"{group}.pump_out"] - solution.node_head[f"{group}.suction"]
        assert lift == pytest.approx(solution.pump_head[pump], abs=1e-8)
        suction = solution.node_head[f"{group}.suction"]
        assert solution.pump_npsh_available[pump] == pytest.approx(
            margin + suction - (0.5 - DRAFT), abs=1e-9
        )
        assert solution.pump_npsh_required[pump] == pytest.approx(
            5.0 * (1.0 + (q / q_rated) ** 2) / 2.0, rel=1e-12
        )
        assert not solution.pump_cavitating[pump]
    assert any(solution.pump_runout.values())


def test_fd150_jacobian_matches_finite_differences(dock, model) -> None:
    """Central differences (h = 1e-7 (1 + |x|)); tolerance 1e-6 (1 + |J|) as in the C++ test."""
    inputs = hydraulics.upright_inputs(
        model, dock.network, dock.tanks, DRAFT, valve_openings={**_tank_valves(dock), "AP-AS": 40.0}
    )
    state = hydraulics.solve(model, inputs).state
    rng = np.random.default_rng(7)
    state = state + rng.normal(scale=0.01, size=state.size)
    analytic = hydraulics.jacobian_matrix(model, inputs, state)
    for column in range(model.state_size):
        h = 1e-7 * (1 + abs(state[column]))
        plus, minus = state.copy(), state.copy()
        plus[column] += h
        minus[column] -= h
        fd_column = (
            _core.network_residual(model, inputs, plus)
            - _core.network_residual(model, inputs, minus)
        ) / (2 * h)
        np.testing.assert_allclose(
            analytic[:, column], fd_column, rtol=0, atol=1e-6 * (1 + np.abs(fd_column).max())
        )


def test_malfunctions(dock, model) -> None:
    valves = _tank_valves(dock)
    failed = hydraulics.solve(
        model,
        hydraulics.upright_inputs(
            model, dock.network, dock.tanks, DRAFT, valve_openings=valves, failed_pumps=["AP.pump"]
        ),
    )
    assert failed.report.converged
    assert abs(failed.pump_flow["AP.pump"]) < 1e-6  # its non-return valve holds
    assert failed.pump_flow["AS.pump"] > 0.3
    dark = hydraulics.solve(
        model,
        hydraulics.upright_inputs(
            model, dock.network, dock.tanks, DRAFT, valve_openings=valves, power_loss=True
        ),
    )
    assert dark.report.converged
    assert max(abs(q) for q in dark.pump_flow.values()) < 1e-6
    stuck = hydraulics.upright_inputs(
        model,
        dock.network,
        dock.tanks,
        DRAFT,
        valve_openings=valves,
        stuck_valves={"P1P.valve": 0.0},
    )
    stuck_solution = hydraulics.solve(model, stuck)
    assert abs(stuck_solution.link_flow["P1P.valve"]) < 1e-6


def test_hole_fills_a_tank_by_the_orifice_law(dock) -> None:
    """A 0.05 m² hole (C_d 0.61) in P4C at half level, all valves closed, pumps off.

    Reference: Q = C_d A √(2 g Δh), Δh = sea head 0 − tank head (level − draught); 1e-7
    relative (the φ regularisation, (v_ε/v)²/4 with v ≈ 7 m/s, and the solve tolerance).
    A full tank (inflow factor 0) takes nothing.
    """
    hole = hydraulics.Hole("P4C.hole", "P4C", area=0.05)
    model = hydraulics.pipe_network(dock.network, holes=[hole])
    level = 2.25
    inputs = hydraulics.upright_inputs(
        model,
        dock.network,
        dock.tanks,
        DRAFT,
        tank_levels={"P4C": level},
        power_loss=True,
        holes=[hole],
    )
    solution = hydraulics.solve(model, inputs)
    assert solution.report.converged, solution.report.message
    expected = 0.61 * 0.05 * math.sqrt(2 * 9.80665 * (DRAFT - level))
    assert solution.boundary_inflow["P4C"] == pytest.approx(expected, rel=1e-7)
    full = hydraulics.upright_inputs(
        model, dock.network, dock.tanks, DRAFT, power_loss=True, holes=[hole]
    )
    assert abs(hydraulics.solve(model, full).boundary_inflow["P4C"]) < 1e-6


def test_warm_start_converges_fast(dock, model) -> None:
    inputs = hydraulics.upright_inputs(
        model, dock.network, dock.tanks, DRAFT, valve_openings=_tank_valves(dock)
    )
    solver = _core.SteadySolver(model)
    cold = solver.solve(inputs, _core.initial_state(model, inputs))
    assert cold.report.converged
    inputs.boundary_head = np.asarray(inputs.boundary_head) + 1e-3
    warm = solver.solve(inputs, cold.state)
    assert warm.report.converged
    assert warm.report.iterations <= 4  # Newton from 1 mm away: quadratic convergence
