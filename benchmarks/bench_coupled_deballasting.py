"""Speed and memory of the coupled simulation: FD150 deballasting (and ballasting, maintenance).

Each scenario runs in a fresh Python subprocess pinned to one CPU core (``sched_setaffinity``;
BLAS/OpenMP threads limited to 1), so the figures are single-core and the peak memory is the
scenario's own:
- wall time: ``floatdock.run_scenario(scenario)`` (the whole run: assembling the dock model,
  the initial state, the integration with its output recording), best of ``--repeat`` runs
  (default 3); the scenario file is loaded once beforehand (not timed);
- setup: ``floatdock.assembly.build_simulation`` alone (the dock model, the initial ballast
  and equilibrium, IDA started), best of the same number of calls; the integration's share is
  the difference;
- real-time factor: simulated time / wall time (also for the integration alone);
- peak memory: ``resource.getrusage(RUSAGE_SELF).ru_maxrss`` of the subprocess at its end, MB,
  next to the same figure right after ``import floatdock`` (the interpreter + extension);
- IDA counters of the last run (``Simulation.statistics()``).
The issue's targets for the deballasting run: ≥ 2000× real time on one core, ≤ 300 MB peak.
They are printed next to the figures; nothing is asserted (docs/conventions.md, "Tests": no timed
assertions).

Usage: python benchmarks/bench_coupled_deballasting.py [--repeat 3] [--core N]
"""

from __future__ import annotations

import argparse
import json
import os
import sys
from pathlib import Path

from pinned_runs import default_core, print_ida_counters, run_pinned

SCENARIOS = Path(__file__).resolve().parents[1] / "data" / "scenarios"
CASES = ["deballasting", "ballasting", "gravity_ballasting_maintenance"]
TARGET_REAL_TIME_FACTOR = 2000.0
TARGET_PEAK_MB = 300.0


def child(name: str, repeat: int) -> None:
    """Run one scenario in this (fresh, pinned) process and print its figures as JSON."""
    import resource
    import time

    import floatdock as fd
    from floatdock.assembly import build_simulation

    baseline = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0
    scenario = fd.load_scenario(SCENARIOS / f"{name}.toml")
    walls, setups = [], []
    for _ in range(repeat):
        start = time.perf_counter()
        build_simulation(scenario)
        setups.append(time.perf_counter() - start)
    for _ in range(repeat):
        start = time.perf_counter()
        sim, _, phases, status, message = fd.run_scenario(scenario)
        walls.append(time.perf_counter() - start)
    figures = {
        "name": name,
        "status": status,
        "message": message,
        "simulated": phases[-1].end - phases[0].start if phases else 0.0,
        "wall": min(walls),
        "setup": min(setups),
        "peak_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0,
        "baseline_mb": baseline,
        "outputs": len(sim.record()["time"]),
        "statistics": sim.statistics(),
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
        run_pinned("bench_coupled_deballasting", name, args.repeat, core) for name in args.scenarios
    ]
    cpus = results[0]["cpus"]
    print(
        f"FD150 coupled simulation, one core (affinity {cpus}), best of {args.repeat} runs; "
        f"Python {sys.version.split()[0]}"
    )
    header = (
        f"{'scenario':32s} {'status':>9s} {'sim s':>7s} {'wall s':>7s} {'setup s':>7s} "
        f"{'RTF':>8s} {'RTF int':>8s} {'peak MB':>8s} {'import MB':>9s}"
    )
    print(header)
    print("-" * len(header))
    for r in results:
        integration = max(r["wall"] - r["setup"], 1e-12)
        print(
            f"{r['name']:32s} {r['status']:>9s} {r['simulated']:7.0f} {r['wall']:7.3f} "
            f"{r['setup']:7.3f} {r['simulated'] / r['wall']:8.0f} "
            f"{r['simulated'] / integration:8.0f} {r['peak_mb']:8.1f} {r['baseline_mb']:9.1f}"
        )
    print()
    print_ida_counters(results, 32)
    print()
    for r in results:
        if r["name"] != "deballasting":
            continue
        rtf = r["simulated"] / r["wall"]
        print(
            f"targets (deballasting): real-time factor {rtf:.0f}× "
            f"vs ≥ {TARGET_REAL_TIME_FACTOR:.0f}× "
            f"({'met' if rtf >= TARGET_REAL_TIME_FACTOR else 'NOT met'}); peak memory "
            f"{r['peak_mb']:.0f} MB vs ≤ {TARGET_PEAK_MB:.0f} MB "
            f"({'met' if r['peak_mb'] <= TARGET_PEAK_MB else 'NOT met'})"
        )
    print(
        "RTF: simulated / wall time of run_scenario; RTF int: of the integration alone "
        "(wall − setup). Peak MB: ru_maxrss of the run's subprocess; import MB: after "
        "`import floatdock`."
    )


if __name__ == "__main__":
    main()
