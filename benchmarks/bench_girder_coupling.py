"""Cost of the girder coupling: none, one-way and two-way on a dock-vessel scenario.

Each coupling mode runs in a fresh Python subprocess pinned to one CPU core (pinned_runs.py):
``floatdock.run_scenario`` of the scenario with ``girder_coupling`` replaced, best of
``--repeat`` runs; the IDA counters of the last run; the girder's CHOLMOD numeric
factorisations (two-way refactorises when the block contacts change); the largest deflection
and bending moment and the largest dock roll and pitch of each mode, so that the two couplings'
results are compared next to their cost. ``two_way`` bends the vessel's hull girder with the
dock's (the default ``[girder] vessel = "flexible"``); ``two_way_rigid`` is the previous
version's two-way coupling with a rigid vessel, printed beside it with the ratio of the two.
The issue's target: two-way at most 1.5× one-way.
Nothing is asserted (docs/conventions.md, "Tests": no timed assertions).

Usage: python benchmarks/bench_girder_coupling.py [--scenario vessel_docking] [--repeat 3]
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import sys
from pathlib import Path

from pinned_runs import default_core, print_ida_counters, run_pinned

SCENARIOS = Path(__file__).resolve().parents[1] / "data" / "scenarios"
MODES = ["none", "one_way", "two_way", "two_way_rigid"]
TARGET_RATIO = 1.5


def child(name: str, repeat: int) -> None:
    """Run one coupling mode (``scenario:mode``) here and print its figures as JSON."""
    import time

    import numpy as np

    import floatdock as fd

    scenario_name, mode = name.split(":")
    scenario = dataclasses.replace(
        fd.load_scenario(SCENARIOS / f"{scenario_name}.toml"),
        girder_coupling=mode.removesuffix("_rigid"),
        vessel_hull_girder="rigid" if mode.endswith("_rigid") else "flexible",
    )
    walls = []
    for _ in range(repeat):
        start = time.perf_counter()
        sim, _, phases, status, message = fd.run_scenario(scenario)
        walls.append(time.perf_counter() - start)
    record = sim.record()
    figures = {
        "name": mode,
        "status": status,
        "message": message[:200],
        "simulated": phases[-1].end - phases[0].start if phases else 0.0,
        "wall": min(walls),
        "outputs": len(record["time"]),
        "statistics": sim.statistics(),
        "factorizations": int(sim.girder_factorizations),
        "max_roll": float(np.abs(record["dock_heel"]).max()),
        "max_pitch": float(np.abs(record["dock_trim"]).max()),
    }
    if "deflection" in record:
        figures["max_deflection"] = float(np.abs(record["deflection"]).max())
        figures["max_moment"] = float(np.abs(record["bending_moment"]).max())
    if "block_force" in record and len(record["block_force"]):
        figures["max_block_force"] = float(np.max(record["block_force"]))
    print(json.dumps(figures))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenario", default="vessel_docking")
    parser.add_argument("--repeat", type=int, default=3, help="runs per mode (best taken)")
    parser.add_argument("--core", type=int, default=None, help="the CPU core to pin to")
    args = parser.parse_args()
    core = args.core if args.core is not None else default_core()
    results = [
        run_pinned("bench_girder_coupling", f"{args.scenario}:{mode}", args.repeat, core)
        for mode in MODES
    ]
    print(
        f"{args.scenario}: girder coupling modes, one core, best of {args.repeat} runs; "
        f"Python {sys.version.split()[0]}"
    )
    header = (
        f"{'coupling':13s} {'status':>15s} {'sim s':>7s} {'wall s':>7s} {'RTF':>7s} "
        f"{'factor.':>7s} {'max w m':>8s} {'max M MN m':>10s} {'block MN':>8s} {'roll deg':>8s} "
        f"{'pitch deg':>9s}"
    )
    print(header)
    print("-" * len(header))
    for r in results:
        print(
            f"{r['name']:13s} {r['status']:>15s} {r['simulated']:7.0f} {r['wall']:7.2f} "
            f"{r['simulated'] / r['wall']:7.0f} {r['factorizations']:7d} "
            f"{r.get('max_deflection', float('nan')):8.4f} "
            f"{r.get('max_moment', float('nan')) / 1e6:10.1f} "
            f"{r.get('max_block_force', float('nan')) / 1e6:8.2f} {r['max_roll']:8.3f} "
            f"{r['max_pitch']:9.3f}"
        )
    print()
    print_ida_counters(results, 10)
    one, two, rigid = results[1], results[2], results[3]
    ratio = two["wall"] / one["wall"]
    verdict = "met" if ratio <= TARGET_RATIO else "NOT met"
    print()
    print(
        f"two-way / one-way wall time: {ratio:.2f}× (target ≤ {TARGET_RATIO}×: {verdict}); "
        f"one-way / none: {one['wall'] / results[0]['wall']:.2f}×; two-way with the flexible "
        f"vessel / with the rigid one (the previous version): {two['wall'] / rigid['wall']:.2f}×"
    )


if __name__ == "__main__":
    main()
