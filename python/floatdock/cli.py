"""The ``floatdock`` command line: ``floatdock run``, ``floatdock check MODEL``.

Subcommands grow with the engine; each reports bad input as one clear line on stderr and a
non-zero exit status, never a traceback.
"""

from __future__ import annotations

import argparse
import sys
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


def _run(args: argparse.Namespace) -> int:
    if args.scenario is not None:
        print(
            f"floatdock run: '{args.scenario}': scenarios need the coupled simulation, which is "
            "not built yet; without a scenario `floatdock run` checks the reference dock",
            file=sys.stderr,
        )
        return 2
    from floatdock.model_check import check_dock, format_dock_check
    from floatdock.reference import reference_dock_path, reference_vessel_path

    dock, vessel = fd.load_dock(reference_dock_path()), fd.load_vessel(reference_vessel_path())
    print(
        f"floatdock {fd.__version__}: the coupled simulation is not built yet; the default case "
        f"is the reference dock {dock.name} with {vessel.name} on its blocks, checked statically."
    )
    print()
    print(format_dock_check(check_dock(dock, vessel)))
    return 0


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


def _check(args: argparse.Namespace) -> int:
    path = Path(args.model)
    if path.suffix.lower() in {".stl", ".obj", ".off", ".ply", ".gdf"}:
        hull = fd.Hull.from_file(path)
        print("mesh is closed, manifold, outward-oriented and free of self-intersections")
        print(_hull_summary(hull))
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

    run = sub.add_parser("run", help="run a scenario (default: check the reference dock)")
    run.add_argument("scenario", nargs="?", help="a scenario TOML file (not supported yet)")
    run.set_defaults(handler=_run)

    check = sub.add_parser(
        "check", help="validate a dock, vessel or mesh file and print its summary and criteria"
    )
    check.add_argument("model", help="a dock or vessel TOML file, or a mesh file")
    check.add_argument(
        "--vessel", help="a vessel TOML file: the dock's working condition with it on the blocks"
    )
    check.add_argument(
        "--strict",
        action="store_true",
        help="exit with status 3 when a criterion fails or a condition's draught is not reached",
    )
    check.set_defaults(handler=_check)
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
