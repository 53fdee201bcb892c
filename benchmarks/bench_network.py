"""Speed of a warm-started steady solve of the FD150 ballast network vs EPANET (through WNTR).

Case: FD150 fixed at 11.7 m draught, full tanks, all tank valves open, flooding valves and
cross-overs closed, four pumps running (examples/fd150_pump_failure.py, "normal").

- floatdock: ``SteadySolver.solve_in_place`` (Newton, analytic sparse Jacobian, the heads'
  Schur complement by a static sparse LDLᵀ; the state array updated in place), warm-started
  from the previous solution while the tank heads move by ±1 mm between solves (what a
  quasi-static step of the coupled simulation asks for). Python call included (setting the
  heads, the GIL release); median over repetitions of the mean time per call. Also the friendly
  ``SteadySolver.solve`` (returns a SteadySolution, copies the state), and the C++ benchmark's
  figure when ``FLOATDOCK_BENCH_NETWORK`` names the ``bench_network`` executable.
- EPANET 2.2 through WNTR, the same network and inputs (EPANET's D-W, i.e. Swamee–Jain; TCVs at
  the valves' K; check valves as 1 cm CV pipes with the same K; closed valves CLOSED):
  (a) ``EpanetSimulator.run_sim`` as a WNTR user calls it (writes the .inp, runs, reads the
  results); (b) the toolkit alone (``ENinitH`` without flow re-initialisation + ``ENrunH`` on an
  opened project): EPANET's own warm solve.
Before timing, floatdock with Swamee–Jain and EPANET's constants (and the full-tank inflow
cut-off lifted, since EPANET reservoirs always take water) is compared with EPANET on the pump
flows (printed).

Usage: python benchmarks/bench_network.py [--quick]
"""

from __future__ import annotations

import argparse
import math
import statistics
import tempfile
import timeit
from pathlib import Path

import numpy as np

import floatdock as fd
from floatdock import _core, hydraulics

DOCK = Path(__file__).resolve().parents[1] / "data" / "docks" / "fd150.toml"
DRAFT = 11.7
G_EPANET = 32.2 * 0.3048
NU_EPANET = 1.1e-5 * 0.3048**2


def _case(friction_law: str = "colebrook_white", epanet_constants: bool = False):
    dock = fd.load_dock(DOCK)
    kwargs = {"g": G_EPANET, "kinematic_viscosity": NU_EPANET} if epanet_constants else {}
    model = hydraulics.pipe_network(dock.network, friction_law=friction_law, **kwargs)
    openings = {v.name: 90.0 for v in dock.network.valves if v.role == "tank"}
    inputs = hydraulics.upright_inputs(
        model, dock.network, dock.tanks, DRAFT, valve_openings=openings
    )
    if epanet_constants:
        # EPANET's reservoirs always take water: lift the full-tank cut-off for the comparison
        inputs.inflow_factor = np.ones(model.boundary_count)
    return dock, model, inputs


def _median_call_time(call, repeat: int, number: int) -> float:
    return statistics.median(t / number for t in timeit.repeat(call, repeat=repeat, number=number))


def bench_floatdock(repeat: int, number: int) -> tuple[float, float, float]:
    """Median µs per warm solve: (solve_in_place, solve returning a SteadySolution, iterations)."""
    _, model, inputs = _case()
    solver = _core.SteadySolver(model)
    base = np.array(inputs.boundary_head)
    tanks = np.array([kind == _core.NodeKind.tank for kind in model.node_kinds])
    is_tank = tanks[[model.node_index(n) for n in model.boundary_names]]
    heads = (base + 1e-3 * is_tank, base - 1e-3 * is_tank)
    state = np.array(solver.solve(inputs, _core.initial_state(model, inputs)).state)
    count = [0, 0]  # calls, Newton iterations

    def in_place() -> None:
        inputs.boundary_head = heads[count[0] & 1]
        count[0] += 1
        count[1] += solver.solve_in_place(inputs, state).iterations

    def returning() -> None:
        nonlocal state
        inputs.boundary_head = heads[count[0] & 1]
        count[0] += 1
        state = np.asarray(solver.solve(inputs, state).state)

    in_place()
    count[:] = [0, 0]
    fast = _median_call_time(in_place, repeat, number)
    iterations = count[1] / count[0]
    friendly = _median_call_time(returning, repeat, number)
    return fast, friendly, iterations


def _wntr_model(dock, model, inputs):
    import wntr

    network = dock.network
    wn = wntr.network.WaterNetworkModel()
    wn.options.hydraulic.headloss = "D-W"
    wn.options.time.duration = 0
    heads = dict(zip(model.boundary_names, np.array(inputs.boundary_head), strict=True))
    for node in network.nodes:
        if node.type == "junction":
            wn.add_junction(node.name, base_demand=0.0, elevation=node.position[2] - DRAFT)
        else:
            wn.add_reservoir(node.name, base_head=heads[node.name])
    openings = dict(zip(model.valve_names, np.array(inputs.valve_opening), strict=True))
    for link in network.links:
        if link.type == "pipe":
            wn.add_pipe(
                link.name,
                link.from_node,
                link.to_node,
                length=link.length,
                diameter=link.diameter,
                roughness=link.roughness,
                minor_loss=link.loss_coefficient,
            )
        elif link.type == "valve":
            vm = network.valve_models[link.model]
            theta = openings[link.name]
            if theta <= 0.0:
                wn.add_pipe(
                    link.name,
                    link.from_node,
                    link.to_node,
                    length=0.01,
                    diameter=link.diameter,
                    roughness=1e-6,
                    initial_status="CLOSED",
                )
                continue
            k = float(np.exp(np.interp(theta, vm.opening, np.log(vm.loss_coefficient))))
            wn.add_valve(
                link.name,
                link.from_node,
                link.to_node,
                diameter=link.diameter,
                valve_type="TCV",
                initial_setting=k,
            )
        elif link.type == "check_valve":
            wn.add_pipe(
                link.name,
                link.from_node,
                link.to_node,
                length=0.01,
                diameter=link.diameter,
                roughness=1e-6,
                minor_loss=link.loss_coefficient,
                check_valve=True,
            )
        else:
            pm = network.pump_models[link.model]
            name = f"curve_{link.model}"
            if name not in wn.curve_name_list:
                h0, _, a2 = pm.coefficients
                q_max = math.sqrt(h0 / -a2)
                wn.add_curve(
                    name, "HEAD", [(0.0, h0), (pm.rated_flow, pm.rated_head), (q_max, 0.0)]
                )
            wn.add_pump(
                link.name, link.from_node, link.to_node, pump_type="HEAD", pump_parameter=name
            )
    return wn


def bench_epanet(repeat: int, number: int) -> tuple[float, float, dict[str, float]]:
    import wntr
    from wntr.epanet import toolkit

    dock, model, inputs = _case("swamee_jain", epanet_constants=True)
    wn = _wntr_model(dock, model, inputs)
    with tempfile.TemporaryDirectory() as tmp:
        prefix = str(Path(tmp) / "fd150")
        results = wntr.sim.EpanetSimulator(wn).run_sim(file_prefix=prefix)
        flows = {p: float(results.link["flowrate"].iloc[0][p]) for p in model.pump_names}

        def run_sim() -> None:
            wntr.sim.EpanetSimulator(wn).run_sim(file_prefix=prefix)

        sim_time = _median_call_time(run_sim, repeat, max(1, number // 20))
        inp = prefix + "_bench.inp"
        wntr.network.write_inpfile(wn, inp)
        en = toolkit.ENepanet()
        en.ENopen(inp, prefix + "_bench.rpt", prefix + "_bench.bin")
        en.ENopenH()
        en.ENinitH(0)
        en.ENrunH()

        def toolkit_solve() -> None:
            en.ENinitH(0)
            en.ENrunH()

        toolkit_time = _median_call_time(toolkit_solve, repeat, number)
        en.ENcloseH()
        en.ENclose()
    return sim_time, toolkit_time, flows


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="fewer repetitions")
    args = parser.parse_args()
    repeat, number = (5, 20) if args.quick else (15, 100)

    _, model, inputs = _case("swamee_jain", epanet_constants=True)
    ours = hydraulics.solve(model, inputs)
    print(
        f"FD150 network: {model.node_count} nodes, {model.link_count} links, "
        f"{model.state_size} unknowns"
    )
    ours_time, friendly_time, iterations = bench_floatdock(repeat, number)
    print(
        f"floatdock warm steady solve, SteadySolver.solve_in_place (Python call): "
        f"median {ours_time * 1e6:9.1f} µs ({iterations:.2f} Newton iterations)"
    )
    print(
        f"floatdock warm steady solve, SteadySolver.solve -> SteadySolution:       "
        f"median {friendly_time * 1e6:9.1f} µs"
    )
    cpp = _cpp_benchmark_time()
    if cpp is not None:
        print(
            f"floatdock warm steady solve, C++ (benchmarks/cpp/bench_network):     "
            f"median {cpp * 1e6:9.1f} µs"
        )
    try:
        sim_time, toolkit_time, flows = bench_epanet(repeat, number)
    except ImportError:
        print("EPANET (wntr): not installed")
        return
    diff = max(abs(ours.pump_flow[p] / flows[p] - 1.0) for p in flows)
    print(
        f"pump flows vs EPANET (Swamee–Jain, EPANET constants): max relative difference {diff:.1e}"
    )
    print(f"EPANET toolkit warm solve (ENinitH(0)+ENrunH): median {toolkit_time * 1e6:9.1f} µs")
    print(f"  floatdock (Python, solve_in_place) / EPANET toolkit = {ours_time / toolkit_time:.2f}")
    print(
        f"  floatdock (Python, solve)          / EPANET toolkit = "
        f"{friendly_time / toolkit_time:.2f}"
    )
    if cpp is not None:
        print(f"  floatdock (C++)                    / EPANET toolkit = {cpp / toolkit_time:.2f}")
    print(
        f"WNTR EpanetSimulator.run_sim:                 median {sim_time * 1e6:9.1f} µs"
        f"  -> floatdock / WNTR = {ours_time / sim_time:.4f}"
    )


def _cpp_benchmark_time() -> float | None:
    """Median seconds per warm solve printed by the C++ benchmark, if it is available.

    ``FLOATDOCK_BENCH_NETWORK`` names its executable (e.g. build/benchmarks/cpp/bench_network).
    """
    import os
    import re
    import subprocess

    exe = os.environ.get("FLOATDOCK_BENCH_NETWORK")
    if not exe:
        return None
    out = subprocess.run([exe], capture_output=True, text=True, check=True).stdout
    match = re.search(r"median ([0-9.]+) us per solve", out)
    return float(match.group(1)) * 1e-6 if match else None


if __name__ == "__main__":
    main()
