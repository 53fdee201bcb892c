"""``floatdock check``: a model's summary, hydrostatics, tank table and class-rule criteria.

For a dock the three critical conditions of the rules (docs/physics.md §8) are set up from the
model: the dock at its maximum submerged draught, the water just below the block tops, and the
working condition (the vessel on the blocks when one is given, else the dock alone at its working
draught). In each, the ballast is spread as one fill fraction over all tanks and found so that
the free-floating equilibrium reaches the draught; GM is free-surface corrected. This is
orchestration only: every number comes from the engine.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from floatdock import _core
from floatdock.io import DockModel, UDockHull, VesselModel

# Water level below the block tops in the "blocks just immersed" condition (m).
BLOCK_TOP_CLEARANCE = 0.1


@dataclass
class ConditionResult:
    """One loading condition of the dock: its ballast and free-floating equilibrium."""

    condition: str
    description: str
    target_draft: float
    fill_fraction: float
    equilibrium: _core.EquilibriumResult
    reached: bool


@dataclass
class DockCheck:
    """Everything ``floatdock check`` prints for a dock."""

    dock: DockModel
    vessel: VesselModel | None
    sections: _core.HullSections
    tanks: _core.TankSet
    lightship: _core.EquilibriumResult
    conditions: list[ConditionResult] = field(default_factory=list)
    criteria: list[_core.CriterionResult] = field(default_factory=list)


def dock_stations(dock: DockModel, spacing: float | None = None) -> list[float]:
    """Stations for the hull's slabs (body x, m).

    The hull's transverse knuckles, every tank bulkhead and block row, and optionally every
    `spacing` metres (docs/physics.md §1).
    """
    hull = dock.hull()
    xs = set(_core.HullSections.knuckles(hull))
    xs |= {x for t in dock.tanks for x in t.x}
    if dock.blocks is not None:
        xs |= {b.x for b in dock.blocks.blocks}
    if spacing is not None:
        (x0, _, _), (x1, _, _) = hull.bounds
        xs |= set(np.arange(x0, x1, spacing).tolist())
    return sorted(xs)


def tank_set(dock: DockModel) -> _core.TankSet:
    """The engine's tanks of a dock model (box tanks, in the model's order)."""
    return _core.TankSet(
        [
            _core.Tank.box(t.name, *t.x, *t.y, *t.z, permeability=t.permeability)
            for t in dock.tanks
        ]
    )


def _equilibrium(
    sections: _core.HullSections, mass: float, cog: np.ndarray, tanks: _core.TankSet, fill: float
) -> _core.EquilibriumResult:
    capacities = np.array([t.capacity for t in tanks.tanks])
    return _core.equilibrium(sections, mass, cog, tanks=tanks, volumes=fill * capacities)


def _ballast_to_draft(
    sections: _core.HullSections,
    mass: float,
    cog: np.ndarray,
    tanks: _core.TankSet,
    draft: float,
) -> tuple[float, _core.EquilibriumResult, bool]:
    """Uniform fill fraction whose equilibrium reaches the mid-ship draught (bisection)."""
    empty = _equilibrium(sections, mass, cog, tanks, 0.0)
    if empty.converged and empty.draft >= draft:
        return 0.0, empty, abs(empty.draft - draft) < 1e-3
    full = _equilibrium(sections, mass, cog, tanks, 1.0)
    if full.converged and full.draft <= draft:
        return 1.0, full, abs(full.draft - draft) < 1e-3
    lo, hi = 0.0, 1.0
    for _ in range(40):
        mid = 0.5 * (lo + hi)
        result = _equilibrium(sections, mass, cog, tanks, mid)
        if result.status == "sinks" or (result.converged and result.draft > draft):
            hi = mid
        else:
            lo = mid
    fill = 0.5 * (lo + hi)
    result = _equilibrium(sections, mass, cog, tanks, fill)
    return fill, result, result.converged and abs(result.draft - draft) < 1e-3


def check_dock(dock: DockModel, vessel: VesselModel | None = None) -> DockCheck:
    """Hydrostatics, conditions and criteria of a dock model (and a vessel on its blocks)."""
    hull = dock.hull()
    sections = _core.HullSections(hull, dock_stations(dock))
    tanks = tank_set(dock)
    tanks.check_inside(hull)
    mass = dock.lightship.total_mass
    cog = np.array(dock.lightship.centre_of_mass)
    lightship = _equilibrium(sections, mass, cog, tanks, 0.0)
    check = DockCheck(dock, vessel, sections, tanks, lightship)
    spec = dock.hull_spec
    operating = dock.operating
    plans: list[tuple[str, str, float, float, np.ndarray]] = []
    if operating is not None:
        plans.append(
            ("maximum_submergence", "dock at its maximum submerged draught",
             operating.max_submerged_draft, mass, cog)
        )
    if dock.blocks is not None:
        plans.append(
            ("blocks_just_immersed",
             f"water {BLOCK_TOP_CLEARANCE:g} m below the block tops",
             dock.blocks.top - BLOCK_TOP_CLEARANCE, mass, cog)
        )
    if operating is not None:
        if vessel is not None and dock.blocks is not None:
            # The vessel on the keel blocks, its LCG over the dock's mid-length.
            c = vessel.docking_condition
            (x0, _, _), (x1, _, _) = spec.bounds  # any hull type, not only a u_dock's length
            v_cog = np.array([0.5 * (x0 + x1), c.tcg, dock.blocks.top + c.vcg])
            total = mass + c.mass
            both_cog = (mass * cog + c.mass * v_cog) / total
            plans.append(
                ("working", f"vessel '{vessel.name}' ({c.mass / 1e3:,.0f} t) on the blocks",
                 operating.working_draft, total, both_cog)
            )
        else:
            plans.append(
                ("working", "dock alone at its working draught (no vessel given)",
                 operating.working_draft, mass, cog)
            )
    for name, description, draft, m, g in plans:
        fill, result, reached = _ballast_to_draft(sections, m, g, tanks, draft)
        check.conditions.append(ConditionResult(name, description, draft, fill, result, reached))
    if isinstance(spec, UDockHull):
        decks = _core.DockDecks(
            spec.length, spec.breadth, spec.pontoon_depth, spec.wall_width, spec.wall_top
        )
        check.criteria = _core.check_dock_criteria(
            decks,
            [
                {"condition": c.condition, "gm_t": c.equilibrium.gm_t,
                 "gm_l": c.equilibrium.gm_l, "draft": c.equilibrium.draft,
                 "heel": c.equilibrium.heel, "trim": c.equilibrium.trim}
                for c in check.conditions
                if c.equilibrium.converged
            ],
        )
    return check


def format_dock_check(check: DockCheck) -> str:
    """The report ``floatdock check`` prints for a dock."""
    dock, spec = check.dock, check.dock.hull_spec
    lines = [f"dock '{dock.name}' ({dock.source})"]
    for key, value in dock.summary().items():
        lines.append(f"  {key:<40} {value}")
    eq = check.lightship
    lines += [
        "",
        f"lightship: {eq.total_mass / 1e3:,.1f} t at draught {eq.draft:.3f} m, heel "
        f"{eq.heel:.3f} deg, trim {eq.trim:.3f} deg, GM_T {eq.gm_t:.2f} m, GM_L {eq.gm_l:.1f} m",
        "",
        "hydrostatics (upright)",
        f"  {'draft m':>8} {'volume m3':>11} {'displ t':>10} {'A_wp m2':>9} {'KB m':>7} "
        f"{'BM_T m':>8} {'KM_T m':>8} {'TPC t/cm':>8}",
    ]
    drafts = sorted({0.5, 1.0, 2.0, 3.0, 4.0, 4.4, 4.6, 6.0, 8.0, 10.0, 12.0, 13.0})
    drafts += [c.target_draft for c in check.conditions]
    table = _core._curves_of_form(check.sections, sorted(set(drafts)))
    for i, d in enumerate(table["draft"]):
        lines.append(
            f"  {d:8.2f} {table['volume'][i]:11.1f} {table['displacement'][i] / 1e3:10.1f} "
            f"{table['waterplane_area'][i]:9.1f} {table['kb'][i]:7.3f} {table['bmt'][i]:8.3f} "
            f"{table['kmt'][i]:8.3f} {table['tpc'][i] / 1000:7.2f}"
        )
    lines += ["", f"tanks: {len(check.tanks)}, capacity {check.tanks.total_capacity:,.1f} m³"]
    lines.append(f"  {'name':<6} {'x m':>13} {'y m':>13} {'z m':>11} {'mu':>5} {'capacity m3':>12}")
    for t in dock.tanks:
        lines.append(
            f"  {t.name:<6} {t.x[0]:6.2f}..{t.x[1]:<6.2f} {t.y[0]:6.1f}..{t.y[1]:<6.1f} "
            f"{t.z[0]:5.1f}..{t.z[1]:<5.1f} {t.permeability:5.2f} {t.capacity:12.1f}"
        )
    lines += ["", "conditions (uniform ballast fill to reach the draught)"]
    for c in check.conditions:
        e = c.equilibrium
        status = "" if c.reached else "  (draught NOT reached)"
        lines.append(
            f"  {c.condition:<21} {c.description}: fill {100 * c.fill_fraction:5.1f} %, "
            f"draught {e.draft:.3f} m, heel {e.heel:.3f} deg, trim {e.trim:.3f} deg, "
            f"GM_T {e.gm_t:.2f} m (solid {e.gm_t_solid:.2f}), GM_L {e.gm_l:.1f} m{status}"
        )
    unreached = [c.condition for c in check.conditions
                 if not (c.reached and c.equilibrium.converged)]
    if unreached:
        lines += ["", f"NOT REACHED: {', '.join(unreached)} — the ballast cannot bring the dock "
                  "to that draught; its criteria below are at the draught reached (if any)"]
    if check.criteria:
        lines += ["", "class-rule criteria (docs/physics.md §8)"]
        for r in check.criteria:
            verdict = "pass" if r.passed else "FAIL"
            lines.append(
                f"  {verdict:<4} {r.name:<24} {r.condition:<21} {r.value:9.3f} m  "
                f"limit {r.limit:6.3f} m  margin {r.margin:+9.3f} m"
            )
    elif not hasattr(spec, "pontoon_depth"):
        lines.append("criteria: need a u_dock hull (deck heights) to check freeboards")
    return "\n".join(lines)
