"""The report's figures, in report order, and which of them a dataset gets.

Each entry is (file stem, caption, drawing function); a drawing function takes the dataset and
returns a ``matplotlib.figure.Figure``. Figures of optional results (criteria, girder, mooring
lines, a vessel) are left out when the dataset lacks them; figures drawn from the dock model
(tanks per group and in plan, pump curves, GZ curves) when the scenario cannot be found
(:func:`floatdock.report.model.scenario_of`).
"""

from __future__ import annotations

import functools
from collections.abc import Callable, Sequence
from typing import Any

import xarray as xr

from floatdock.report.balance import figure_water_balance
from floatdock.report.girder import figure_girder_envelopes, figure_girder_history, has_girder
from floatdock.report.hydraulics import (
    figure_pump_curves,
    figure_pumps,
    figure_valves,
    has_pump_curves,
)
from floatdock.report.model import scenario_of
from floatdock.report.mooring import figure_mooring_lines, figure_ropes_fenders, has_mooring_lines
from floatdock.report.pose import figure_drafts, figure_heel_trim, figure_vessel_pose
from floatdock.report.safety import figure_safety_timeline, has_safety
from floatdock.report.stability import (
    figure_freeboards,
    figure_gz_curves,
    figure_stability,
    has_gz,
)
from floatdock.report.tanks import (
    figure_tank_groups,
    figure_tank_plan,
    figure_tank_volumes,
    has_tanks,
)
from floatdock.report.vessel import (
    figure_block_loads,
    figure_critical_period,
    figure_system_stability,
)

Draw = Callable[[xr.Dataset], Any]

#: The report's figures: (file stem, caption, drawing function), in report order.
FIGURES: list[tuple[str, str, Draw]] = [
    (
        "safety_timeline",
        "Safety timeline: each criterion satisfied or violated over time",
        figure_safety_timeline,
    ),
    ("drafts", "Draughts at the midship, aft and forward marks", figure_drafts),
    ("heel_trim", "Heel (+ starboard down) and trim (+ bow down)", figure_heel_trim),
    ("tank_volumes", "Tank volumes", figure_tank_volumes),
    (
        "tank_groups",
        "Water per pump group, in m³ and as a fill of the group's capacity",
        figure_tank_groups,
    ),
    ("tank_plan", "The tanks in plan, coloured by fill, at a few instants", figure_tank_plan),
    ("pumps", "Pump flows and heads", figure_pumps),
    ("pump_curves", "Pump operating points on their head curves", figure_pump_curves),
    ("valves", "Valve openings", figure_valves),
    ("mooring_lines", "Mooring-line tensions", figure_mooring_lines),
    ("stability", "GM_T and GM_L with the class-rule minimum", figure_stability),
    ("gz_curves", "GZ curves at the critical instants", figure_gz_curves),
    ("freeboards", "Freeboards with the class-rule lines", figure_freeboards),
    (
        "girder_envelopes",
        "Girder envelopes along x: deflection, bending moment, shear force, stresses",
        figure_girder_envelopes,
    ),
    ("girder_history", "Girder: the largest bending moment and deflection over time",
     figure_girder_history),
    ("water_balance", "Water balance: tanks against the sea", figure_water_balance),
]

#: The vessel's figures (with a vessel only): (file stem, caption, drawing function).
VESSEL_FIGURES: list[tuple[str, str, Draw]] = [
    ("vessel_pose", "Draughts, heel and trim of the dock and the vessel", figure_vessel_pose),
    (
        "block_loads",
        "Docking block loads (block × time) and their total against the vessel's weight",
        figure_block_loads,
    ),
    ("ropes_fenders", "Rope tensions and fender forces", figure_ropes_fenders),
    (
        "system_stability",
        "GM_T of the dock and of dock and vessel as one system, with the 1 m criterion",
        figure_system_stability,
    ),
    (
        "critical_period",
        "The critical period: upthrust at the aft block against MCTC·t/l and "
        "the virtual loss of GM",
        figure_critical_period,
    ),
]

#: When an optional figure is drawn: stem → predicate(dataset, scenario or None).
WHEN: dict[str, Callable[[xr.Dataset, Any], bool]] = {
    "safety_timeline": lambda ds, _: has_safety(ds) and ds.sizes.get("time", 0) > 0,
    "tank_groups": lambda ds, sc: has_tanks(ds, sc) and bool(sc.dock.pump_groups),
    "tank_plan": has_tanks,
    "pump_curves": has_pump_curves,
    "mooring_lines": lambda ds, _: has_mooring_lines(ds),
    "gz_curves": has_gz,
    "girder_envelopes": lambda ds, _: has_girder(ds),
    "girder_history": lambda ds, _: has_girder(ds),
}

#: The figures drawn from the scenario's dock model: left out when it cannot be found.
NEEDS_SCENARIO = ("tank_groups", "tank_plan", "pump_curves", "gz_curves")

class _Find:
    """The default of ``scenario`` arguments: find it with :func:`scenario_of`."""

    def __repr__(self) -> str:
        return "FIND"


#: Sentinel: find the scenario with :func:`scenario_of` (None means: no scenario).
FIND = _Find()


def figures_of(
    ds: xr.Dataset, scenario: Any = FIND, *, plan_times: Sequence[float] | None = None
) -> list[tuple[str, str, Draw]]:
    """The figures of a dataset's report, in order.

    :data:`FIGURES`, with :data:`VESSEL_FIGURES` after heel and trim when the dataset has a
    vessel, less the optional figures whose results are missing (:data:`WHEN`).

    Parameters
    ----------
    ds
        A results dataset.
    scenario
        The ``Scenario`` of the run, for the figures drawn from the dock model; by default
        found with :func:`floatdock.report.model.scenario_of`; None leaves those figures out.
    plan_times
        Times (s) of the tank plan view; default :func:`floatdock.report.tanks.plan_instants`.

    Returns
    -------
    list of (str, str, callable)
        (file stem, caption, drawing function of the dataset alone: the scenario is bound).
    """
    if scenario is FIND:
        scenario = scenario_of(ds)
    figures: list[tuple[str, str, Callable[..., Any]]] = list(FIGURES)
    if "vessel_heel" in ds:
        stems = [stem for stem, _, _ in figures]
        at = stems.index("heel_trim") + 1
        figures = figures[:at] + VESSEL_FIGURES + figures[at:]
    chosen: list[tuple[str, str, Callable[..., Any]]] = []
    for stem, caption, draw in figures:
        when = WHEN.get(stem)
        if when is not None and not when(ds, scenario):
            continue
        if stem in NEEDS_SCENARIO:
            extra = {"times": plan_times} if stem == "tank_plan" else {}
            draw = functools.partial(draw, scenario=scenario, **extra)
        chosen.append((stem, caption, draw))
    return chosen


__all__ = ["FIGURES", "NEEDS_SCENARIO", "VESSEL_FIGURES", "WHEN", "figures_of"]
