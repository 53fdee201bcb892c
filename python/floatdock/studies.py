"""Studies built on sweeps: corner draughts and the pump-failure study (issue 8).

**Corner draughts.** The results hold the draught marks on the centreline (aft, mid, forward);
the draught at the dock's four corners (x = 0 and L, y = ±B/2, the keel plane z = 0) follows
from the pose (docs/conventions.md): with R = R_y(θ) R_x(φ) (heel φ, trim θ; yaw does not change
heights), a body point p is at earth height z_o − sin θ p_x + cos θ (sin φ p_y + cos φ p_z),
z_o the body origin's height (``dock_position`` z). The mark at (x, y) reads the body z at which
the water (z = 0) meets the vertical body line there:

    T(x, y) = (x sin θ − z_o − y cos θ sin φ) / (cos θ cos φ)

At y = 0 this is the engine's own ``dock_draft_aft`` / ``dock_draft_fwd`` (a check in the tests).

**Pump failure.** FD150 has four pump groups (AP, AS, FP, FS), each with one pump, joined in
pairs by the four cross-over valves (role ``"crossover"``: AP-AS, FP-FS, AP-FP, AS-FS). When a
pump fails its group's tanks can only be emptied by a **helper**: the pump of a group joined to
the failed group by a cross-over valve, which opens. :func:`helper_pumps` finds the helpers from
the network (not from the names), :func:`pump_failure_cases` lists the study's cases (the
no-failure baseline; per failure, no helper and each admissible helper) and
:func:`pump_failure_table` turns a sweep's dataset into the study's table and names the best
helper per failure by the ranking rule of :func:`best_helpers`.
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from floatdock.errors import InputError
from floatdock.status import RunStatus

#: The corners of the dock's keel plane: name → (x as a fraction of L, y as a fraction of B/2).
CORNERS = {
    "aft_port": (0.0, 1.0),
    "aft_starboard": (0.0, -1.0),
    "fwd_port": (1.0, 1.0),
    "fwd_starboard": (1.0, -1.0),
}

#: Default operational limits of the pump-failure ranking (deg): a helper case that heels or
#: trims more than this during the de-ballasting does not qualify.
HEEL_LIMIT = 0.5
TRIM_LIMIT = 0.5

#: The value of ``failed_pump`` and ``helper_pump`` that means none.
NONE = "none"


# --- corner draughts ---------------------------------------------------------------------------


def mark_draft(
    x: float | np.ndarray,
    y: float | np.ndarray,
    z_origin: np.ndarray,
    heel: np.ndarray,
    trim: np.ndarray,
) -> np.ndarray:
    """The draught-mark reading at body plan position (x, y), m (module docstring).

    Parameters
    ----------
    x, y
        Body-frame plan position of the mark, m (x forward from the aft end, y to port).
    z_origin
        Earth height of the body origin, m (``dock_position`` z).
    heel, trim
        deg (+ starboard down, + bow down).
    """
    phi, theta = np.radians(heel), np.radians(trim)
    return (x * np.sin(theta) - z_origin - y * np.cos(theta) * np.sin(phi)) / (
        np.cos(theta) * np.cos(phi)
    )


def corner_drafts(ds: Any, length: float, breadth: float) -> Any:
    """The draughts at the four corners of the keel plane over time, m.

    Parameters
    ----------
    ds
        A results dataset with ``dock_position`` (time, xyz), ``dock_heel`` and ``dock_trim``.
    length, breadth
        The dock's hull length L and breadth B (m): corners at x = 0, L and y = ±B/2.

    Returns
    -------
    xarray.DataArray
        ``dock_draft_corner`` (time, corner), corner names of :data:`CORNERS`.
    """
    import xarray as xr

    z = np.asarray(ds["dock_position"].sel(xyz="z").values, dtype=float)
    heel = np.asarray(ds["dock_heel"].values, dtype=float)
    trim = np.asarray(ds["dock_trim"].values, dtype=float)
    columns = [
        mark_draft(fx * length, fy * 0.5 * breadth, z, heel, trim) for fx, fy in CORNERS.values()
    ]
    values = np.stack(columns, axis=-1) if columns else np.zeros((z.size, 0))
    return xr.DataArray(
        values,
        dims=("time", "corner"),
        coords={"time": ds["time"].values, "corner": list(CORNERS)},
        name="dock_draft_corner",
        attrs={
            "units": "m",
            "long_name": "draught at the keel-plane corners (x = 0, L; y = ±B/2)",
            "length": float(length),
            "breadth": float(breadth),
        },
    )


# --- pump groups and helpers -------------------------------------------------------------------


def crossover_groups(dock: Any) -> dict[str, tuple[str, str]]:
    """The pump groups each cross-over valve joins: valve name → (group, group).

    A valve's two end nodes are each traced through the network (every link except the
    cross-over valves, stopping at the sea: outlets and sea chests) to the pump group whose
    pump suction or tanks they reach.

    Raises
    ------
    ValueError
        If the dock has no network, or a cross-over end reaches no group or several.
    """
    network = dock.network
    if network is None:
        raise InputError(f"dock {dock.name} has no [network]; expected one with pump groups")
    boundary = {n.name for n in network.nodes if n.type in ("outlet", "sea_chest")}
    crossovers = [link for link in network.valves if link.role == "crossover"]
    crossover_names = {link.name for link in crossovers}
    neighbours: dict[str, set[str]] = {}
    for link in network.links:
        if link.name in crossover_names:
            continue
        neighbours.setdefault(link.from_node, set()).add(link.to_node)
        neighbours.setdefault(link.to_node, set()).add(link.from_node)
    pumps = {p.name: p for p in network.pumps}
    owner: dict[str, str] = {}
    for group in dock.pump_groups:
        for node in (*group.tanks, pumps[group.pump].from_node):
            owner[node] = group.name
    result: dict[str, tuple[str, str]] = {}
    for valve in crossovers:
        ends = []
        for start in (valve.from_node, valve.to_node):
            seen, todo = {start}, [start]
            while todo:
                node = todo.pop()
                for other in neighbours.get(node, ()):
                    if other not in seen and other not in boundary:
                        seen.add(other)
                        todo.append(other)
            groups = sorted({owner[node] for node in seen if node in owner})
            if len(groups) != 1:
                found = ", ".join(groups) or "none"
                raise InputError(
                    f'dock {dock.name}: cross-over valve "{valve.name}" end "{start}" reaches the '
                    f"pump groups {found}; expected exactly one"
                )
            ends.append(groups[0])
        result[valve.name] = (ends[0], ends[1])
    return result


def helper_pumps(dock: Any, failed_pump: str) -> dict[str, str]:
    """The admissible helpers of a failed pump: helper pump → the cross-over valve to open.

    A helper is the pump of a group joined to the failed pump's group by a cross-over valve;
    in network (valve) order.
    """
    group_of_pump = {g.pump: g.name for g in dock.pump_groups}
    pump_of_group = {g.name: g.pump for g in dock.pump_groups}
    if failed_pump not in group_of_pump:
        raise InputError(
            f'"{failed_pump}" is not the pump of a [[pump_group]] of dock {dock.name}; expected '
            "one of " + ", ".join(f'"{p}"' for p in group_of_pump)
        )
    failed = group_of_pump[failed_pump]
    helpers: dict[str, str] = {}
    for valve, (a, b) in crossover_groups(dock).items():
        if failed in (a, b) and a != b:
            helpers.setdefault(pump_of_group[b if a == failed else a], valve)
    return helpers


def pump_failure_cases(dock: Any) -> list[tuple[str, str]]:
    """The cases of the pump-failure study: (failed pump, helper pump), ``"none"`` for none.

    The no-failure baseline first; then for each pump group in file order the failure alone
    and with each admissible helper (:func:`helper_pumps`).
    """
    cases = [(NONE, NONE)]
    for group in dock.pump_groups:
        cases.append((group.pump, NONE))
        cases += [(group.pump, helper) for helper in helper_pumps(dock, group.pump)]
    return cases


# --- the study's table -------------------------------------------------------------------------


def _case_values(ds: Any, name: str) -> list[Any]:
    values = ds[name].values
    return [v.item() if hasattr(v, "item") else v for v in np.asarray(values).reshape(-1)]


def pump_failure_table(
    ds: Any,
    *,
    heel_limit: float = HEEL_LIMIT,
    trim_limit: float = TRIM_LIMIT,
    crossovers: Mapping[tuple[str, str], str] | None = None,
) -> Any:
    """The pump-failure study's table from a sweep dataset, with the best helper per failure.

    Parameters
    ----------
    ds
        The combined dataset of a sweep whose cases set ``failed_pump`` and ``helper_pump``
        (coordinates along ``case``), e.g. data/sweeps/pump_failure.toml; it holds the
        summary variables of :func:`floatdock.sweep.combine.combine_cases`.
    heel_limit, trim_limit
        The operational limits of the ranking rule (deg).
    crossovers
        (failed pump, helper pump) → the cross-over valve opened, for the table's ``crossover``
        column (:func:`helper_pumps`); default: the column is left out.

    Returns
    -------
    pandas.DataFrame
        One row per case, in sweep order: ``failed_pump``, ``helper_pump``, [``crossover``],
        ``status``, ``reached`` (the target draught reached by the stop condition),
        ``deballast_time_s`` (the run's end when reached, else NaN), ``deballast_time_h``,
        ``time_vs_baseline`` (ratio to the no-failure case), ``max_corner_draft_difference_m``
        (the largest difference between the four corner draughts at any time),
        ``max_abs_heel_deg``, ``max_abs_trim_deg``, ``within_limits``, ``qualifies`` and
        ``best`` (the rule of :func:`best_helpers`).
    """
    import pandas as pd

    for name in ("failed_pump", "helper_pump"):
        if name not in ds.coords:
            raise InputError(
                f"the sweep dataset has no {name} coordinate; expected a sweep whose cases set "
                "failed_pump and helper_pump (e.g. data/sweeps/pump_failure.toml)"
            )
    if json.loads(str(ds.attrs.get("sweep_dims", "[]"))) != ["case"]:
        raise InputError(
            "the pump-failure table needs a sweep of [[case]] tables only (dimension case); "
            f"this one has the dimensions {ds.attrs.get('sweep_dims')}"
        )
    reached = np.asarray(ds["stop_reached"].values, dtype=float).reshape(-1) == 1.0
    end = np.asarray(ds["end_time"].values, dtype=float).reshape(-1)
    time = np.where(reached, end, math.nan)
    rows = {
        "failed_pump": [str(v) for v in _case_values(ds, "failed_pump")],
        "helper_pump": [str(v) for v in _case_values(ds, "helper_pump")],
    }
    if crossovers is not None:
        rows["crossover"] = [
            crossovers.get((f, h), "-") for f, h in zip(*rows.values(), strict=True)
        ]
    rows["status"] = [str(v) for v in _case_values(ds, "status")]
    rows["reached"] = list(reached)
    rows["deballast_time_s"] = list(time)
    rows["deballast_time_h"] = list(time / 3600.0)
    table = pd.DataFrame(rows)
    baseline = table.index[(table.failed_pump == NONE) & (table.helper_pump == NONE)]
    base_time = float(table.loc[baseline[0], "deballast_time_s"]) if len(baseline) else math.nan
    table["time_vs_baseline"] = table["deballast_time_s"] / base_time
    for column, name in (
        ("max_corner_draft_difference_m", "max_corner_draft_difference"),
        ("max_abs_heel_deg", "max_abs_heel"),
        ("max_abs_trim_deg", "max_abs_trim"),
    ):
        table[column] = np.asarray(ds[name].values, dtype=float).reshape(-1)
    table["within_limits"] = (table.max_abs_heel_deg <= heel_limit) & (
        table.max_abs_trim_deg <= trim_limit
    )
    table["qualifies"] = (
        (table.helper_pump != NONE)
        & (table.status == RunStatus.completed.value)
        & table.reached
        & table.within_limits
    )
    best = best_helpers(table)
    pairs = zip(table.failed_pump, table.helper_pump, strict=True)
    table["best"] = [best.get(f) == h and h != NONE for f, h in pairs]
    table.attrs.update(heel_limit=heel_limit, trim_limit=trim_limit)
    return table


def best_helpers(table: Any) -> dict[str, str | None]:
    """The best helper per failed pump: failed pump → helper pump, or None if none qualifies.

    The ranking rule: among a failure's helper cases that qualify (the run completed, the
    target draught was reached by the stop condition, and max |heel| and max |trim| stayed
    within the limits), the shortest de-ballasting time wins; a tie (equal times) goes to the
    smaller maximum corner-draught difference.
    """
    result: dict[str, str | None] = {}
    for failed in dict.fromkeys(table.failed_pump):
        if failed == NONE:
            continue
        rows = table[(table.failed_pump == failed) & table.qualifies]
        if rows.empty:
            result[failed] = None
            continue
        ranked = rows.sort_values(
            ["deballast_time_s", "max_corner_draft_difference_m"], kind="stable"
        )
        result[failed] = str(ranked.iloc[0].helper_pump)
    return result


def format_pump_failure_table(table: Any) -> str:
    """The study's table as fixed-width text, with the ranking rule and the best helpers."""
    lines = [
        f"{'failed':<8} {'helper':<8} {'valve':<6} {'status':<10} {'time h':>7} {'×base':>6} "
        f"{'ΔT corner m':>11} {'|heel| deg':>10} {'|trim| deg':>10}  best"
    ]
    for row in table.itertuples():
        time = "-" if math.isnan(row.deballast_time_h) else f"{row.deballast_time_h:.3f}"
        ratio = "-" if math.isnan(row.time_vs_baseline) else f"{row.time_vs_baseline:.2f}"
        valve = getattr(row, "crossover", "-")
        lines.append(
            f"{row.failed_pump:<8} {row.helper_pump:<8} {valve:<6} {row.status:<10} {time:>7} "
            f"{ratio:>6} {row.max_corner_draft_difference_m:>11.4f} "
            f"{row.max_abs_heel_deg:>10.4f} {row.max_abs_trim_deg:>10.4f}  "
            + ("best" if row.best else "")
        )
    heel = table.attrs.get("heel_limit", HEEL_LIMIT)
    trim = table.attrs.get("trim_limit", TRIM_LIMIT)
    lines += [
        "",
        "time h: to the target draught by the stop condition ('-': not reached); ×base: over "
        "the no-failure time; ΔT corner: the largest difference between the four corner "
        "draughts at any time.",
        f"Best helper: the shortest time among the helper cases that complete, reach the target "
        f"and stay within |heel| ≤ {heel:g} deg and |trim| ≤ {trim:g} deg (ties: the smaller "
        "ΔT corner).",
    ]
    for failed, helper in best_helpers(table).items():
        lines.append(f"  {failed} failed: best helper {helper or 'none qualifies'}")
    return "\n".join(lines)


def crossover_of_cases(dock: Any, cases: Sequence[tuple[str, str]]) -> dict[tuple[str, str], str]:
    """(failed, helper) → the cross-over valve the helper uses, for the cases with a helper."""
    result = {}
    for failed, helper in cases:
        if failed != NONE and helper != NONE:
            valve = helper_pumps(dock, failed).get(helper)
            if valve is not None:
                result[(failed, helper)] = valve
    return result


__all__ = [
    "CORNERS",
    "HEEL_LIMIT",
    "NONE",
    "TRIM_LIMIT",
    "best_helpers",
    "corner_drafts",
    "crossover_groups",
    "crossover_of_cases",
    "format_pump_failure_table",
    "helper_pumps",
    "mark_draft",
    "pump_failure_cases",
    "pump_failure_table",
]
