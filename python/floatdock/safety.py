"""The safety assessment of a run: every criterion's timeline, first violation and worst margin.

:func:`with_safety_assessment` adds to a results dataset (:mod:`floatdock.results`) the
coordinate ``criterion`` and the variables

- ``criterion_value`` (time, criterion): the judged quantity (|heel|, the least freeboard, …);
- ``criterion_limit`` (criterion): its limit;
- ``criterion_margin`` (time, criterion): the signed margin in the quantity's units, ≥ 0
  satisfied, < 0 violated, NaN where the criterion does not apply at that time;
- ``criterion_first_violation`` (criterion): the first time the margin is negative (s, linearly
  interpolated between the output times around the crossing; NaN if never);
- ``criterion_worst_margin`` (criterion): the least margin over the run (NaN if it never applies);

with the coordinates ``criterion_units``, ``criterion_kind`` ("minimum": the value must stay at
or above the limit; "maximum": at or below it) and ``criterion_applies`` (when it is judged),
and the dataset attribute ``first_violation``: a JSON string ``{"criterion": name, "time": s}``
of the earliest violation (``{}`` if none). Only the criteria that apply to the run are listed.

The criteria (docs/physics.md §8 and docs/accidents.md):

- ``gm_t`` ≥ 1.0 m, the dock's free-surface corrected GM_T, at every output time (the rule asks
  for it in the three critical conditions, which are the worst points of any operation);
- ``gm_t_system`` ≥ 1.0 m, dock and vessel as one system, while the vessel rests on the blocks
  (they carry at least :data:`LANDED_FRACTION` of its weight);
- ``freeboard_top_deck`` ≥ 1.0 m at every time (its least value is at the maximum submergence,
  where the rule asks for it);
- ``freeboard_pontoon_cl`` ≥ 0.3 m and ``freeboard_pontoon_wing`` ≥ 0.075 m in the working
  condition: while the dock floats at its ``[operating] working_draft`` (at most
  :data:`WORKING_DRAFT_TOLERANCE` deeper); a lift that ends (``completed``) short of it is judged
  in the condition it ends in, at its final output time (:func:`working_condition`);
- ``heel`` and ``trim``: |heel| ≤ ``[limits] max_heel``, |trim| ≤ ``[limits] max_trim``
  (operating limits, default 1.0° and 0.5°);
- ``block_pressure`` ≤ the blocks' ``crushing_pressure`` (the wood's cap pressure limit): the
  largest block force over the cap area;
- ``lifted_mass`` ≤ ``[operating] lifting_capacity``: the vessel mass the blocks carry;
- ``vessel_offset`` ≤ half the keel-block cap width: the vessel's sideways offset relative to the
  dock (:func:`vessel_lateral_offset`) while it rests on the blocks; beyond it the run ends as
  ``vessel_slid_off_blocks`` (:class:`SlideCheck`);
- ``bending_moment`` ≤ the dataset attribute ``allowable_bending_moment`` (N·m) and
  ``deflection`` ≤ ``allowable_deflection`` (m): the largest |value| over the stations, when the
  dataset has the girder variables ``bending_moment`` and ``deflection`` (time, station).
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np
import xarray as xr

from floatdock.status import RunStatus

#: The variables the assessment adds to a dataset, in order.
SAFETY_VARIABLES = (
    "criterion_value",
    "criterion_limit",
    "criterion_margin",
    "criterion_first_violation",
    "criterion_worst_margin",
)

#: The blocks' share of the vessel's weight above which it rests on them (the sideways offset
#: and the sliding-off status are judged only then).
RESTING_FRACTION = 0.5

#: The share at which the vessel is fully landed: the system GM applies from there
#: (``floatdock.critical_period.FULLY_LANDED_FRACTION``).
LANDED_FRACTION = 0.999

#: How far below its working draught (m) the dock may float and still be in its working condition.
WORKING_DRAFT_TOLERANCE = 0.1

#: The least fall of the mid draught over a run (m) for it to count as a lift.
LIFT_THRESHOLD = 0.1

#: The fraction of half the keel-block cap width the vessel's centreline may move sideways
#: relative to the dock before it counts as slid off the blocks.
SLIDE_FRACTION_OF_HALF_CAP = 1.0

#: The slip speed on the blocks (m/s) above which the vessel slides rather than creeps: 10 times
#: v_reg of the blocks' regularised Coulomb friction (1 mm/s, floatdock/contact/block_law.hpp).
#: Below the friction limit the regularised law creeps at v_reg atanh(T / (μ F_n)), which stays
#: under 4 v_reg up to 99.9 % of the limit; a vessel really sliding accelerates far beyond it.
SLIDING_SPEED = 0.01


@dataclass(frozen=True)
class Criterion:
    """One criterion: its name, units, kind ("minimum" or "maximum"), limit and when it applies."""

    name: str
    units: str
    kind: str
    limit: float
    applies: str
    long_name: str


@dataclass(frozen=True)
class SafetyLimits:
    """The limits of the safety assessment (SI; angles in deg); None: the criterion is left out.

    Class-rule limits as ``floatdock.DockRuleLimits`` (docs/physics.md §8); operating heel and trim
    limits of the scenario's ``[limits]``; the dock's working draught and lifting capacity
    (``[operating]``), the blocks' crushing pressure and cap area, and the vessel's sideways
    offset limit and LCG (``[blocks]``, ``[vessel]``).
    """

    min_gm: float = 1.0
    min_top_deck_freeboard: float = 1.0
    min_pontoon_freeboard_centreline: float = 0.3
    min_pontoon_freeboard_wing: float = 0.075
    max_heel: float = 1.0
    max_trim: float = 0.5
    working_draft: float | None = None
    block_pressure: float | None = None
    cap_area: float | None = None
    lifting_capacity: float | None = None
    vessel_offset: float | None = None
    vessel_lcg: float | None = None

    @classmethod
    def from_scenario(cls, scenario: Any) -> SafetyLimits:
        """The limits of a loaded scenario (``floatdock.load_scenario``)."""
        from floatdock._core import DockRuleLimits

        rules = DockRuleLimits()
        dock = scenario.dock
        limits = scenario.limits
        operating = getattr(dock, "operating", None)
        blocks = getattr(dock, "blocks", None)
        vessel = getattr(scenario, "vessel", None)
        slide = SlideCheck.from_scenario(scenario)
        with_blocks = vessel is not None and blocks is not None
        return cls(
            min_gm=rules.min_gm,
            min_top_deck_freeboard=rules.min_top_deck_freeboard,
            min_pontoon_freeboard_centreline=rules.min_pontoon_freeboard_centreline,
            min_pontoon_freeboard_wing=rules.min_pontoon_freeboard_wing,
            max_heel=float(getattr(limits, "max_heel", 1.0)),
            max_trim=float(getattr(limits, "max_trim", 0.5)),
            working_draft=operating.working_draft if operating is not None else None,
            block_pressure=blocks.crushing_pressure if with_blocks and blocks is not None else None,
            cap_area=blocks.cap_area if with_blocks and blocks is not None else None,
            lifting_capacity=(
                operating.lifting_capacity if with_blocks and operating is not None else None
            ),
            vessel_offset=slide.limit if slide is not None else None,
            vessel_lcg=slide.lcg if slide is not None else None,
        )


# --- the vessel's sideways offset and the sliding-off status -----------------------------------


def rotation_matrices(heel: Any, trim: Any, yaw: Any) -> np.ndarray:
    """Body-to-earth rotations R = R_z(yaw) R_y(trim) R_x(heel), shape (n, 3, 3).

    The convention of docs/conventions.md, "Angles".

    Angles in degrees, arrays of shape (n,) (or scalars).
    """
    phi, theta, psi = (
        np.radians(np.atleast_1d(np.asarray(a, dtype=float))) for a in (heel, trim, yaw)
    )
    cf, sf = np.cos(phi), np.sin(phi)
    ct, st = np.cos(theta), np.sin(theta)
    cp, sp = np.cos(psi), np.sin(psi)
    r = np.empty((phi.size, 3, 3))
    r[:, 0, 0] = cp * ct
    r[:, 0, 1] = cp * st * sf - sp * cf
    r[:, 0, 2] = cp * st * cf + sp * sf
    r[:, 1, 0] = sp * ct
    r[:, 1, 1] = sp * st * sf + cp * cf
    r[:, 1, 2] = sp * st * cf - cp * sf
    r[:, 2, 0] = -st
    r[:, 2, 1] = ct * sf
    r[:, 2, 2] = ct * cf
    return r


def vessel_lateral_offset(outputs: Mapping[Any, Any], lcg: float) -> np.ndarray:
    """The vessel's sideways offset relative to the dock (m, + to port), shape (n,).

    The dock-frame y of the point of the vessel's centreline on its keel at its LCG (vessel
    frame (lcg, 0, 0)): p_D = R_WDᵀ (p_WSo + R_WS (lcg, 0, 0) − p_WDo). The keel blocks stand on
    the dock's centreline, so this is how far the vessel's keel has moved off them. ``outputs``:
    a results dataset, ``Simulation.record()`` or ``current_outputs()`` (dock and vessel
    position, heel, trim and yaw).
    """
    def vector(key: str) -> np.ndarray:
        return np.asarray(outputs[key], dtype=float).reshape(-1, 3)

    def angle(key: str) -> np.ndarray:
        return np.asarray(outputs[key], dtype=float).reshape(-1)

    r_wd = rotation_matrices(angle("dock_heel"), angle("dock_trim"), angle("dock_yaw"))
    r_ws = rotation_matrices(angle("vessel_heel"), angle("vessel_trim"), angle("vessel_yaw"))
    keel = vector("vessel_position") + r_ws[:, :, 0] * lcg
    relative = keel - vector("dock_position")
    # y component of R_WDᵀ relative: the dock's y axis (second column of R_WD) dotted with it
    return np.einsum("ni,ni->n", r_wd[:, :, 1], relative)


@dataclass(frozen=True)
class SlideCheck:
    """When a vessel resting on the blocks has slid off them (status ``vessel_slid_off_blocks``).

    Slid off: the blocks carry at least :data:`RESTING_FRACTION` of its weight, its keel at its
    LCG is more than ``limit`` sideways from the dock's centreline (the keel-block row):
    :data:`SLIDE_FRACTION_OF_HALF_CAP` × half the cap width — the keel has moved off the caps'
    middle — and it is sliding: the largest slip speed on the blocks exceeds
    :data:`SLIDING_SPEED`, beyond the creep of the regularised friction (a creep past the limit
    violates the ``vessel_offset`` criterion but does not end the run). ``run_scenario`` checks it
    between integrator chunks on the recorded outputs: the status time is the first output time
    at which it holds (accurate to one output interval).
    """

    lcg: float  # m, vessel frame
    limit: float  # m

    @classmethod
    def from_scenario(cls, scenario: Any) -> SlideCheck | None:
        """The check of a scenario with a vessel and docking blocks, else None."""
        vessel = getattr(scenario, "vessel", None)
        blocks = getattr(scenario.dock, "blocks", None)
        if vessel is None or blocks is None:
            return None
        limit = SLIDE_FRACTION_OF_HALF_CAP * 0.5 * blocks.cap_width
        return cls(float(vessel.model.docking_condition.lcg), float(limit))

    def slid(self, outputs: Mapping[str, Any]) -> np.ndarray:
        """Per output: whether the vessel has slid off the blocks (bool, shape (n,))."""
        offset = vessel_lateral_offset(outputs, self.lcg)
        fraction = np.asarray(outputs["block_load_fraction"], dtype=float).reshape(-1)
        return (
            (np.abs(offset) > self.limit)
            & (fraction >= RESTING_FRACTION)
            & (self.slip_speed(outputs) > SLIDING_SPEED)
        )

    @staticmethod
    def slip_speed(outputs: Mapping[str, Any]) -> np.ndarray:
        """Per output: the largest slip speed of the hull on any block (m/s, shape (n,))."""
        fraction = np.asarray(outputs["block_load_fraction"], dtype=float).reshape(-1)
        slip = np.abs(np.asarray(outputs["block_slip"], dtype=float))
        slip = slip.reshape(fraction.size, slip.size // max(fraction.size, 1))
        return slip.max(axis=1, initial=0.0)


# --- the criteria ------------------------------------------------------------------------------


def _values(ds: xr.Dataset, name: str) -> np.ndarray:
    return np.asarray(ds[name].values, dtype=float)


def _per_time(ds: xr.Dataset, name: str) -> np.ndarray:
    """A (time, …) variable as a (time, k) array (k ≥ 1; also with no output times)."""
    values = _values(ds, name)
    if values.ndim == 1:
        return values[:, None]
    return values.reshape(values.shape[0], int(np.prod(values.shape[1:])))


def working_condition(ds: xr.Dataset, working_draft: float | None) -> np.ndarray:
    """Per output time: whether the dock is in its working condition (bool, shape (time,)).

    Where the mid draught is at most ``working_draft`` + :data:`WORKING_DRAFT_TOLERANCE` (the
    dock at its working draught, not ballasted down for an operation); in a ``completed`` run
    that lifted the dock (its mid draught fell by more than :data:`LIFT_THRESHOLD`) without
    reaching it, the final output: the condition the lift ends in.
    """
    draft = _values(ds, "dock_draft_mid")
    mask = np.zeros(draft.size, dtype=bool)
    if draft.size == 0:
        return mask
    if working_draft is not None:
        mask = draft <= working_draft + WORKING_DRAFT_TOLERANCE
        if mask.any():
            return mask
    lifted = draft[-1] < draft[0] - LIFT_THRESHOLD
    if lifted and str(ds.attrs.get("status", RunStatus.completed)) == RunStatus.completed:
        mask[-1] = True
    return mask


def _timelines(ds: xr.Dataset, limits: SafetyLimits) -> list[tuple[Criterion, np.ndarray]]:
    """(criterion, value per time with NaN where it does not apply) of those that apply."""
    n = ds.sizes.get("time", 0)
    out: list[tuple[Criterion, np.ndarray]] = []
    everywhere = np.ones(n, dtype=bool)

    def add(name: str, units: str, kind: str, limit: float | None, applies: str,
            long_name: str, value: np.ndarray, mask: np.ndarray = everywhere) -> None:
        if limit is None or not math.isfinite(limit):
            return
        out.append(
            (Criterion(name, units, kind, float(limit), applies, long_name),
             np.where(mask, np.asarray(value, dtype=float).reshape(n), np.nan))
        )

    if "gm_t" in ds:
        add("gm_t", "m", "minimum", limits.min_gm, "always",
            "dock GM_T, free-surface corrected", _values(ds, "gm_t"))
    fraction = _values(ds, "block_load_fraction") if "block_load_fraction" in ds else None
    if "gm_t_system" in ds and fraction is not None:
        add("gm_t_system", "m", "minimum", limits.min_gm, "vessel landed on the blocks",
            "GM_T of dock and vessel as one system", _values(ds, "gm_t_system"),
            fraction >= LANDED_FRACTION)
    if "freeboard_top_deck" in ds:
        add("freeboard_top_deck", "m", "minimum", limits.min_top_deck_freeboard, "always",
            "least freeboard of the top deck", _values(ds, "freeboard_top_deck"))
    if "dock_draft_mid" in ds:
        working = working_condition(ds, limits.working_draft)
        for name, limit, where in (
            ("freeboard_pontoon_cl", limits.min_pontoon_freeboard_centreline, "centreline"),
            ("freeboard_pontoon_wing", limits.min_pontoon_freeboard_wing, "wing walls"),
        ):
            if name in ds:
                add(name, "m", "minimum", limit, "working condition",
                    f"freeboard of the pontoon deck at the {where}", _values(ds, name), working)
    for name, limit in (("heel", limits.max_heel), ("trim", limits.max_trim)):
        if f"dock_{name}" in ds:
            add(name, "deg", "maximum", limit, "always", f"|dock {name}|",
                np.abs(_values(ds, f"dock_{name}")))
    if fraction is not None:
        if limits.vessel_offset is not None and limits.vessel_lcg is not None and (
            "vessel_position" in ds
        ):
            offset = np.abs(vessel_lateral_offset(ds, limits.vessel_lcg))
            add("vessel_offset", "m", "maximum", limits.vessel_offset,
                "vessel resting on the blocks",
                "sideways offset of the vessel's keel from the keel blocks", offset,
                fraction >= RESTING_FRACTION)
        if "block_force" in ds and limits.block_pressure is not None and limits.cap_area:
            force = _per_time(ds, "block_force")
            pressure = force.max(axis=1, initial=0.0) / limits.cap_area
            add("block_pressure", "Pa", "maximum", limits.block_pressure, "always",
                "largest block cap pressure", pressure)
        mass = ds.attrs.get("vessel_mass")
        if limits.lifting_capacity is not None and mass is not None:
            add("lifted_mass", "kg", "maximum", limits.lifting_capacity, "always",
                "vessel mass carried by the blocks", fraction * float(mass))
    for name, attribute, units in (
        ("bending_moment", "allowable_bending_moment", "N m"),
        ("deflection", "allowable_deflection", "m"),
    ):
        if name in ds and attribute in ds.attrs:
            values = np.abs(_per_time(ds, name))
            largest = np.full(n, np.nan)
            finite = np.isfinite(values).any(axis=1)
            largest[finite] = np.nanmax(values[finite], axis=1)
            add(name, units, "maximum", float(ds.attrs[attribute]), "always",
                f"largest |{name.replace('_', ' ')}| over the stations", largest)
    return out


def margins(value: np.ndarray, criterion: Criterion) -> np.ndarray:
    """The signed margin: value − limit for a minimum, limit − value for a maximum."""
    if criterion.kind == "minimum":
        return value - criterion.limit
    return criterion.limit - value


def first_violation(time: np.ndarray, margin: np.ndarray) -> float:
    """The first time the margin is negative (s; NaN if never).

    Linearly interpolated between the output before (where the margin is ≥ 0) and the first
    negative one; the first output time itself when there is no such output before it.
    """
    bad = np.flatnonzero(margin < 0.0)
    if bad.size == 0:
        return math.nan
    k = int(bad[0])
    if k > 0 and np.isfinite(margin[k - 1]) and margin[k - 1] >= 0.0:
        m0, m1 = float(margin[k - 1]), float(margin[k])
        return float(time[k - 1] + (time[k] - time[k - 1]) * m0 / (m0 - m1))
    return float(time[k])


def with_safety_assessment(
    ds: xr.Dataset, scenario: Any = None, *, limits: SafetyLimits | None = None
) -> xr.Dataset:
    """The dataset with its safety assessment (the module docstring).

    Parameters
    ----------
    ds
        A results dataset (``floatdock.simulate``), or any dataset with some of its variables.
    scenario
        The scenario that was run, for its limits (:meth:`SafetyLimits.from_scenario`).
    limits
        The limits instead (default: the scenario's, else :class:`SafetyLimits` defaults).

    Returns
    -------
    xarray.Dataset
        A new dataset with the ``criterion`` coordinate and variables and the ``first_violation``
        attribute.
    """
    if limits is None:
        limits = SafetyLimits.from_scenario(scenario) if scenario is not None else SafetyLimits()
    time = _values(ds, "time") if "time" in ds.coords else np.zeros(0)
    timelines = _timelines(ds, limits)
    criteria = [c for c, _ in timelines]
    n, k = time.size, len(criteria)
    value = np.full((n, k), np.nan)
    margin = np.full((n, k), np.nan)
    first = np.full(k, np.nan)
    worst = np.full(k, np.nan)
    for j, (criterion, v) in enumerate(timelines):
        value[:, j] = v
        margin[:, j] = margins(v, criterion)
        first[j] = first_violation(time, margin[:, j])
        if np.isfinite(margin[:, j]).any():
            worst[j] = float(np.nanmin(margin[:, j]))
    units = [c.units for c in criteria]
    per_criterion = "; ".join(f"{c.name}: {c.units}" for c in criteria)
    coords = {
        "criterion": ("criterion", np.array([c.name for c in criteria], dtype=str),
                      {"long_name": "safety criterion"}),
        "criterion_units": ("criterion", np.array(units, dtype=str),
                            {"long_name": "units of the criterion's value, limit and margin"}),
        "criterion_kind": ("criterion", np.array([c.kind for c in criteria], dtype=str),
                           {"long_name": "minimum: value >= limit; maximum: value <= limit"}),
        "criterion_applies": ("criterion", np.array([c.applies for c in criteria], dtype=str),
                              {"long_name": "when the criterion is judged"}),
        "criterion_long_name": ("criterion", np.array([c.long_name for c in criteria], dtype=str),
                                {"long_name": "what the criterion judges"}),
    }
    data = {
        "criterion_value": (("time", "criterion"), value,
                            {"units": per_criterion, "long_name": "the judged quantity"}),
        "criterion_limit": (("criterion",), np.array([c.limit for c in criteria], dtype=float),
                            {"units": per_criterion, "long_name": "the criterion's limit"}),
        "criterion_margin": (("time", "criterion"), margin, {
            "units": per_criterion,
            "long_name": "signed margin: >= 0 satisfied, < 0 violated, NaN where it does not "
            "apply",
        }),
        "criterion_first_violation": (("criterion",), first, {
            "units": "s",
            "long_name": "first time the criterion is violated (NaN: never)",
        }),
        "criterion_worst_margin": (("criterion",), worst, {
            "units": per_criterion,
            "long_name": "least margin over the run (NaN: never applies)",
        }),
    }
    out = ds.assign_coords(coords).assign(data)
    earliest: dict[str, Any] = {}
    if k and np.isfinite(first).any():
        j = int(np.nanargmin(first))
        earliest = {"criterion": criteria[j].name, "time": float(first[j]),
                    "worst_margin": float(worst[j]), "units": criteria[j].units}
    out.attrs["first_violation"] = json.dumps(earliest)
    return out


def first_violation_of(ds: xr.Dataset) -> dict[str, Any]:
    """The ``first_violation`` attribute of a dataset as a dict (empty: none, or no assessment)."""
    try:
        value = json.loads(str(ds.attrs.get("first_violation", "{}")))
    except json.JSONDecodeError:
        return {}
    return value if isinstance(value, dict) else {}


def safety_table(ds: xr.Dataset) -> list[dict[str, Any]]:
    """Per criterion of an assessed dataset: name, units, limit, worst margin, first violation."""
    if "criterion" not in ds.coords:
        return []
    return [
        {
            "criterion": str(name),
            "units": str(ds["criterion_units"].values[j]),
            "limit": float(ds["criterion_limit"].values[j]),
            "worst_margin": float(ds["criterion_worst_margin"].values[j]),
            "first_violation": float(ds["criterion_first_violation"].values[j]),
        }
        for j, name in enumerate(ds["criterion"].values)
    ]


__all__ = [
    "LANDED_FRACTION",
    "RESTING_FRACTION",
    "SAFETY_VARIABLES",
    "SLIDING_SPEED",
    "Criterion",
    "SafetyLimits",
    "SlideCheck",
    "first_violation",
    "first_violation_of",
    "margins",
    "rotation_matrices",
    "safety_table",
    "vessel_lateral_offset",
    "with_safety_assessment",
    "working_condition",
]
