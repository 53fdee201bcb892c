"""Speed and memory of the coupled dock-vessel simulation: RV115 docked in FD150.

Also the undocking (vessel_undocking.toml).

Each scenario runs in a fresh Python subprocess pinned to one CPU core (``sched_setaffinity``;
BLAS/OpenMP threads limited to 1), so the figures are single-core and the peak memory is the
scenario's own (the style of bench_coupled_deballasting.py):
- wall time: ``floatdock.run_scenario(scenario)`` (the whole run: the dock and vessel models
  with the vessel's hull-bottom height map, the initial state, the integration with its
  output recording), best of ``--repeat`` runs (default 3); the scenario file is loaded once
  beforehand (not timed);
- setup: ``floatdock.assembly.build_simulation`` alone, best of the same number of calls;
  the integration's share is the difference;
- results: ``floatdock.results.results_dataset`` of the last run (the dataset with the vessel
  variables and the critical-period summary, which computes the vessel's free-floating
  hydrostatics), best of the same number of calls;
- real-time factor: simulated time / wall time (also for the integration alone);
- peak memory: ``resource.getrusage(RUSAGE_SELF).ru_maxrss`` of the subprocess at its end, MB,
  next to the same figure right after ``import floatdock`` (the interpreter + extension);
- IDA counters of the last run (``Simulation.statistics()``).
The issue's target for vessel_docking.toml: ≥ 1000× real time. It is printed next to the
figures; nothing is asserted (docs/conventions.md, "Tests": no timed assertions).

Usage: python benchmarks/bench_vessel_docking.py [--repeat 3] [--core N]
"""

from __future__ import annotations

import argparse
import json
import os
import sys
from pathlib import Path

from pinned_runs import default_core, print_ida_counters, run_pinned

SCENARIOS = Path(__file__).resolve().parents[1] / "data" / "scenarios"
CASES = ["vessel_docking", "vessel_docking_manual", "vessel_undocking"]
TARGET_REAL_TIME_FACTOR = 1000.0


def child(name: str, repeat: int) -> None:
    """Run one scenario in this (fresh, pinned) process and print its figures as JSON."""
    import resource
    import time

    import floatdock as fd
    from floatdock.assembly import build_simulation
    from floatdock.results import results_dataset

    baseline = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0
    scenario = fd.load_scenario(SCENARIOS / f"{name}.toml")
    walls, setups, datasets = [], [], []
    for _ in range(repeat):
        start = time.perf_counter()
        build_simulation(scenario)
        setups.append(time.perf_counter() - start)
    for _ in range(repeat):
        start = time.perf_counter()
        sim, _, phases, status, message = fd.run_scenario(scenario)
        walls.append(time.perf_counter() - start)
    for _ in range(repeat):
        start = time.perf_counter()
        ds = results_dataset(sim, scenario, phases, status, message)
        datasets.append(time.perf_counter() - start)
    critical = json.loads(ds.attrs.get("critical_period", "{}"))
    figures = {
        "name": name,
        "status": status,
        "message": message,
        "simulated": phases[-1].end - phases[0].start if phases else 0.0,
        "phases": [(p.name, p.end - p.start, p.reason) for p in phases],
        "wall": min(walls),
        "setup": min(setups),
        "dataset": min(datasets),
        "peak_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0,
        "baseline_mb": baseline,
        "outputs": len(sim.record()["time"]),
        "blocks": len(sim.block_names),
        "statistics": sim.statistics(),
        "critical": {k: v for k, v in critical.items() if k != "vessel"},
        "cpus": sorted(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else [],
    }
    print(json.dumps(figures))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=3, help="runs per scenario (best taken)")
    parser.add_argument(
        "--core",
        type=int,
        default=None,
        help="the CPU core to pin to (default: the first one allowed)",
    )
    parser.add_argument("--scenarios", nargs="+", default=CASES, choices=CASES)
    args = parser.parse_args()
    core = args.core if args.core is not None else default_core()
    results = [
        run_pinned("bench_vessel_docking", name, args.repeat, core) for name in args.scenarios
    ]
    cpus = results[0]["cpus"]
    print(
        f"FD150 + RV115 coupled simulation, one core (affinity {cpus}), best of {args.repeat} "
        f"runs; Python {sys.version.split()[0]}"
    )
    header = (
        f"{'scenario':20s} {'status':>9s} {'sim s':>7s} {'wall s':>7s} {'setup s':>7s} "
        f"{'RTF':>8s} {'RTF int':>8s} {'dataset s':>9s} {'peak MB':>8s} {'import MB':>9s}"
    )
    print(header)
    print("-" * len(header))
    for r in results:
        integration = max(r["wall"] - r["setup"], 1e-12)
        print(
            f"{r['name']:20s} {r['status']:>9s} {r['simulated']:7.0f} {r['wall']:7.3f} "
            f"{r['setup']:7.3f} {r['simulated'] / r['wall']:8.0f} "
            f"{r['simulated'] / integration:8.0f} {r['dataset']:9.3f} {r['peak_mb']:8.1f} "
            f"{r['baseline_mb']:9.1f}"
        )
    print()
    print_ida_counters(results, 20)
    print()
    for r in results:
        phases = ", ".join(
            f"{name} {duration:.0f} s ({why})" for name, duration, why in r["phases"]
        )
        print(f"{r['name']}: {r['blocks']} blocks; phases {phases}")
    print()
    for r in results:
        if r["name"] != "vessel_docking":
            continue
        rtf = r["simulated"] / r["wall"]
        verdict = "met" if rtf >= TARGET_REAL_TIME_FACTOR else "NOT met"
        print(
            f"target (vessel_docking): real-time factor {rtf:.0f}× vs ≥ "
            f"{TARGET_REAL_TIME_FACTOR:.0f}× ({verdict}); peak memory {r['peak_mb']:.0f} MB"
        )
    print(
        "RTF: simulated / wall time of run_scenario; RTF int: of the integration alone "
        "(wall − setup). dataset s: results_dataset (with the critical period). Peak MB: "
        "ru_maxrss of the run's subprocess; import MB: after `import floatdock`."
    )


if __name__ == "__main__":
    main()
