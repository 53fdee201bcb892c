"""The ``floatdock`` command line: ``floatdock run``, ``floatdock check``, ``floatdock sweep``.

``floatdock run`` runs a scenario (default: the shipped deballasting scenario) and writes
``results.nc`` and ``report.html``; exit status 0 when it completed, 2 when it ended otherwise
(``dock_sank``, ``capsized``, ``solver_failure``: the results are still written).
``floatdock sweep`` runs the cases of a sweep file and writes one dataset, a summary table and a
report; exit status 0 when every case produced results (whatever its status), 2 when a case was
lost (its worker kept dying, or it raised). Each subcommand reports bad input as one clear line
on stderr and exit status 1, never a traceback.
"""

from __future__ import annotations

import argparse
import sys
import time
from collections.abc import Sequence
from pathlib import Path

import floatdock as fd


def _hull_summary(hull: fd.Hull) -> str:
    (x0, y0, z0), (x1, y1, z1) = hull.bounds
    cx, cy, cz = hull.centroid
    return "\n".join(
        [
            f"source         {hull.source}",
            f"vertices       {len(hull.vertices)}",
            f"triangles      {len(hull.triangles)}",
            f"length x       {x0:.3f} .. {x1:.3f} m",
            f"breadth y      {y0:.3f} .. {y1:.3f} m",
            f"depth z        {z0:.3f} .. {z1:.3f} m",
            f"volume         {hull.volume:.3f} m³",
            f"centroid       ({cx:.3f}, {cy:.3f}, {cz:.3f}) m",
            f"surface area   {hull.surface_area:.3f} m²",
        ]
    )


def _scenario_path(text: str | None) -> Path:
    """The scenario file of ``floatdock run``.

    A path, the name of a shipped scenario, or None: the shipped deballasting scenario.
    """
    from floatdock.reference import reference_scenario_names, reference_scenario_path

    if text is None:
        return reference_scenario_path()
    path = Path(text)
    if path.is_file():
        return path
    shipped = reference_scenario_names()
    if text in shipped:
        return reference_scenario_path(text)
    raise FileNotFoundError(
        f"scenario '{text}': no such file, and not the name of a shipped scenario "
        f"({', '.join(shipped) or 'none installed'})"
    )


def _run(args: argparse.Namespace) -> int:
    from floatdock.report import write_report
    from floatdock.results import results_dataset, summary_text, write_results

    scenario = fd.load_scenario(_scenario_path(args.scenario))
    out = Path(args.out) if args.out else Path("floatdock-out") / scenario.name
    out.mkdir(parents=True, exist_ok=True)  # before the run: a bad --out fails at once
    start = time.perf_counter()
    sim, _, phases, status, message = fd.run_scenario(scenario, progress=not args.no_progress)
    wall_time = time.perf_counter() - start
    ds = results_dataset(sim, scenario, phases, status, message, wall_time=wall_time)
    results = write_results(ds, out / "results.nc")
    print(summary_text(ds))
    print()
    print(f"results       {results}")
    if not args.no_report:
        print(f"report        {write_report(ds, out, scenario=scenario)}")
    if status != fd.RunStatus.completed:
        print(
            f"floatdock run: the run ended with status {status}"
            + (f": {message}" if message else ""),
            file=sys.stderr,
        )
        return 2
    return 0


def _sweep_path(text: str) -> Path:
    """The sweep file of ``floatdock sweep``: a path, or the name of a shipped sweep."""
    from floatdock.reference import reference_sweep_names, reference_sweep_path

    path = Path(text)
    if path.is_file():
        return path
    shipped = reference_sweep_names()
    if text in shipped:
        return reference_sweep_path(text)
    raise FileNotFoundError(
        f"sweep '{text}': no such file, and not the name of a shipped sweep "
        f"({', '.join(shipped) or 'none installed'})"
    )


def _sweep(args: argparse.Namespace) -> int:
    from floatdock.sweep import load_sweep, run_sweep

    if args.workers is not None and args.workers < 1:
        raise fd.InputError(f"--workers {args.workers}: expected at least 1 worker process")
    sweep = load_sweep(_sweep_path(args.sweep))
    out = Path(args.out) if args.out else Path("floatdock-out") / sweep.name
    where = f"the Dask cluster at {args.dask}" if args.dask else (
        f"{args.workers or 'one per core'} local worker process(es)"
    )
    print(f"sweep '{sweep.name}': {sweep.size} cases over {', '.join(sweep.dims)} on {where}")
    try:
        result = run_sweep(
            sweep,
            out,
            workers=args.workers,
            dask=args.dask,
            progress=not args.no_progress,
            report=not args.no_report,
        )
    except ImportError as error:  # --dask without the distributed package
        raise fd.InputError(str(error)) from None
    columns = [
        c
        for c in ("number", "case_label", "status", "end_time", "max_abs_heel", "max_abs_trim")
        if c in result.summary
    ]
    print(result.summary[columns].to_string(index=False, float_format=lambda v: f"{v:.4g}"))
    if result.study is not None:
        print()
        print(result.study_text)
    print()
    for label, path in result.files.items():
        print(f"{label:<13} {path}")
    lost = [o for o in result.outcomes if o.results is None]
    for outcome in lost:
        print(
            f"floatdock sweep: {outcome.key} produced no results ({outcome.status}: "
            f"{outcome.message})",
            file=sys.stderr,
        )
    return 2 if lost else 0


def _reference_check() -> int:
    from floatdock.model_check import check_dock, format_dock_check
    from floatdock.reference import reference_dock_path, reference_vessel_path

    dock, vessel = fd.load_dock(reference_dock_path()), fd.load_vessel(reference_vessel_path())
    print(
        f"floatdock {fd.__version__}: the reference dock {dock.name} with {vessel.name} on its "
        "blocks, checked statically."
    )
    print()
    print(format_dock_check(check_dock(dock, vessel)))
    return 0


#: Units of an action's value in the scenario report, by ``set``.
_ACTION_UNITS = {
    "valve_opening": " deg",
    "valve_stuck": " deg",
    "hole_area": " m²",
    "crane_target": " m",
}


def _scenario_report(scenario: fd.Scenario) -> str:
    lines = [f"scenario '{scenario.name}' ({scenario.source})"]
    if scenario.description:
        lines.append(f"  {scenario.description}")
    for key, value in scenario.summary().items():
        if key in ("name", "source", "phases"):
            continue
        if isinstance(value, float):
            value = f"{value:g}"
        lines.append(f"  {key:<40} {value}")
    lines += ["", "phases:"]
    for index, phase in enumerate(scenario.phases, start=1):
        stops = ", ".join(
            f"{c.quantity} = {c.value:g} {'m' if c.quantity.startswith('draft') else 'deg'}"
            for c in phase.stop_when
        )
        lines.append(
            f"  {index:>2}. {phase.name:<24} at most {phase.max_duration:g} s"
            + (f", stop when {stops}" if stops else "")
            + f"; {len(phase.actions)} action{'s' if len(phase.actions) != 1 else ''}"
        )
        for action in phase.actions:
            targets = ", ".join(action.targets)
            if len(targets) > 60:
                targets = f"{len(action.targets)} targets ({action.targets[0]}, ...)"
            unit = _ACTION_UNITS.get(action.set, "")
            lines.append(
                f"        at {action.at:g} s set {action.set} = {action.value:g}{unit}"
                + (f" on {targets}" if targets else "")
            )
    return "\n".join(lines)


def _vessel_report(vessel: fd.io.VesselModel) -> str:
    c = vessel.docking_condition
    lines = [f"vessel '{vessel.name}' ({vessel.source})"]
    lines += [f"  {key:<40} {value}" for key, value in vessel.summary().items()]
    eq = fd.equilibrium(vessel.hull(), c.mass, c.centre_of_gravity)
    h = eq.hydrostatics
    lines += [
        "",
        f"docking condition: {c.mass / 1e3:,.1f} t, LCG {c.lcg:.3f} m, KG {c.vcg:.3f} m",
        f"  equilibrium {eq.status}: draught mid {h.draft_mid:.3f} m, aft {h.draft_aft:.3f} m, "
        f"fwd {h.draft_fwd:.3f} m (trim {h.draft_aft - h.draft_fwd:.3f} m by the stern)",
        f"  LCB {h.cob[0]:.3f} m, KB {h.kb:.3f} m, waterplane {h.waterplane_area:.1f} m², "
        f"GM_T {eq.gm_t:.3f} m, GM_L {eq.gm_l:.1f} m",
    ]
    return "\n".join(lines)


def _sweep_report(path: Path) -> str:
    """Check a sweep file: every case is written and loaded as ``floatdock sweep`` would.

    A case that is not a valid scenario raises the ModelError that names the sweep file, the
    case and the settings it makes.
    """
    import tempfile

    from floatdock.sweep import load_sweep
    from floatdock.sweep.cases import CaseBuilder

    sweep = load_sweep(path)
    builder = CaseBuilder(sweep)
    cases = sweep.expand()
    with tempfile.TemporaryDirectory() as folder:
        for case in cases:
            builder.check(case, builder.write(case, Path(folder) / case.key))
    lines = [
        f"sweep '{sweep.name}' ({sweep.source})",
        f"  base scenario {sweep.scenario}",
        f"  {sweep.size} cases over {', '.join(sweep.dims)} (shape "
        f"{' x '.join(str(n) for n in sweep.shape)}); every case is a valid scenario",
        "",
    ]
    lines += [f"  {case.key:<12} {case.label}" for case in cases]
    return "\n".join(lines)


def _check(args: argparse.Namespace) -> int:
    if args.model is None:
        return _reference_check()
    path = Path(args.model)
    if path.suffix.lower() in {".stl", ".obj", ".off", ".ply", ".gdf"}:
        hull = fd.Hull.from_file(path)
        print("mesh is closed, manifold, outward-oriented and free of self-intersections")
        print(_hull_summary(hull))
        return 0
    from floatdock.io.schema import read_model_file

    data, _ = read_model_file(path, None)
    if data.get("kind") == "scenario":
        print(_scenario_report(fd.load_scenario(path)))
        return 0
    if data.get("kind") == "sweep":
        print(_sweep_report(path))
        return 0
    model = fd.load_model(path)
    if isinstance(model, fd.io.VesselModel):
        print(_vessel_report(model))
        return 0
    from floatdock.model_check import check_dock, format_dock_check

    vessel = fd.load_vessel(args.vessel) if args.vessel else None
    check = check_dock(model, vessel)
    print(format_dock_check(check))
    reached = all(c.reached and c.equilibrium.converged for c in check.conditions)
    passed = reached and all(r.passed for r in check.criteria)
    return 0 if passed or not args.strict else 3


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of the ``floatdock`` command."""
    parser = argparse.ArgumentParser(prog="floatdock", description=__doc__.splitlines()[0])
    parser.add_argument("--version", action="version", version=f"floatdock {fd.__version__}")
    sub = parser.add_subparsers(dest="command", required=True)

    run = sub.add_parser(
        "run",
        help="run a scenario; write results.nc and report.html (default: the shipped "
        "deballasting scenario)",
    )
    run.add_argument(
        "scenario",
        nargs="?",
        help="a scenario TOML file or the name of a shipped scenario (e.g. ballasting); "
        "default: deballasting",
    )
    run.add_argument(
        "--out", metavar="DIR", help="output directory (default: ./floatdock-out/<scenario name>)"
    )
    run.add_argument("--no-progress", action="store_true", help="no progress bar")
    run.add_argument("--no-report", action="store_true", help="write results.nc only")
    run.set_defaults(handler=_run)

    check = sub.add_parser(
        "check",
        help="validate a dock, vessel, scenario, sweep or mesh file and print its summary and "
        "criteria "
        "(default: the reference dock with the reference vessel)",
    )
    check.add_argument(
        "model",
        nargs="?",
        help="a dock, vessel, scenario or sweep TOML file, or a mesh file; default: FD150 with "
        "RV115",
    )
    check.add_argument(
        "--vessel", help="a vessel TOML file: the dock's working condition with it on the blocks"
    )
    check.add_argument(
        "--strict",
        action="store_true",
        help="exit with status 3 when a criterion fails or a condition's draught is not reached",
    )
    check.set_defaults(handler=_check)

    sweep = sub.add_parser(
        "sweep",
        help="run the cases of a sweep file (a base scenario and the fields to vary); write "
        "one dataset (sweep.nc), summary.csv and report.html",
    )
    sweep.add_argument(
        "sweep", help="a sweep TOML file (kind = \"sweep\") or the name of a shipped sweep"
    )
    sweep.add_argument(
        "--out", metavar="DIR", help="output directory (default: ./floatdock-out/<sweep name>)"
    )
    sweep.add_argument(
        "--workers",
        type=int,
        metavar="N",
        help="local worker processes (default: one per CPU core)",
    )
    sweep.add_argument(
        "--dask",
        metavar="ADDRESS",
        help="run on the Dask cluster at ADDRESS (e.g. tcp://127.0.0.1:8786) instead; the "
        "workers must see DIR and the model files at the same paths",
    )
    sweep.add_argument("--no-progress", action="store_true", help="no progress bar")
    sweep.add_argument("--no-report", action="store_true", help="no report.html")
    sweep.set_defaults(handler=_sweep)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``floatdock`` console script; returns the exit status."""
    args = build_parser().parse_args(argv)
    try:
        return int(args.handler(args))
    except (ValueError, OSError) as error:
        print(f"floatdock {args.command}: {error}", file=sys.stderr)
        return 1


if __name__ == "__main__":
    raise SystemExit(main())
