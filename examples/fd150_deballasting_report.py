"""FD150 de-ballasted for its first 30 minutes, with the HTML report and a GZ table.

Runs data/scenarios/deballasting.toml (all 32 tank valves open, the four pumps at rated speed
from 13.0 m) cut to 1800 s, writes ``results.nc`` and ``report.html`` (its figures also as PNG
in ``figures/``) to ``fd150_deballasting_report/`` in the working directory, then prints the
one-screen summary, the figures written and the GZ curve of the dock at the end of the run
(tank water re-levelled at every heel) next to the GM_T the run computed.

Usage: python examples/fd150_deballasting_report.py [--out DIR]
"""

from __future__ import annotations

import argparse
import dataclasses
import math
from pathlib import Path

import floatdock as fd
from floatdock.report import figures_of, write_report
from floatdock.report.stability import GzModel
from floatdock.results import summary_text, write_results

SCENARIO = Path(__file__).resolve().parents[1] / "data" / "scenarios" / "deballasting.toml"
DURATION = 1800.0  # s: the first half hour of the 1.8 h de-ballasting
HEELS = (0.0, 1.0, 2.0, 5.0, 8.0, 10.0, 15.0, 20.0, 30.0)  # deg


def main() -> None:
    """Run, write the results and the report, print the summary and the GZ table."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=Path("fd150_deballasting_report"))
    args = parser.parse_args()
    scenario = fd.load_scenario(SCENARIO)
    phases = tuple(dataclasses.replace(p, max_duration=DURATION) for p in scenario.phases)
    scenario = dataclasses.replace(scenario, phases=phases)
    ds = fd.simulate(scenario, progress=False)
    args.out.mkdir(parents=True, exist_ok=True)
    write_results(ds, args.out / "results.nc")
    report = write_report(ds, args.out, scenario=scenario)
    print(summary_text(ds))
    print()
    print(f"report {report} with {len(figures_of(ds, scenario))} figures:")
    for stem, caption, _ in figures_of(ds, scenario):
        print(f"  figures/{stem}.png  {caption}")
    end = ds.sizes["time"] - 1
    curve = GzModel(scenario).curve(ds, end, HEELS)
    print()
    print(f"GZ at t = {float(ds['time'][end]):.0f} s, draught {curve.draft[0]:.3f} m "
          f"(run: GM_T {float(ds['gm_t'][end]):.3f} m; GZ(1 deg)/sin(1 deg) "
          f"{curve.gz[1] / math.sin(math.radians(1.0)):.3f} m)")
    print(f"{'heel deg':>9} {'GZ m':>8} {'draught m':>10} {'trim deg':>9}")
    for heel, gz, draft, trim in zip(curve.heel, curve.gz, curve.draft, curve.trim, strict=True):
        print(f"{heel:9.1f} {gz:8.3f} {draft:10.3f} {trim:9.4f}")


if __name__ == "__main__":
    main()
