"""The critical period of a docking or undocking (docs/physics.md §8), from a run's results.

While a vessel trimmed by the stern lands on the docking blocks, its stern first touches the
aft-most block and the whole upthrust P acts there; the vessel pivots on that block until its
keel takes the blocks fore and aft. Textbook stability (e.g. Derrett & Barrass, *Ship Stability
for Masters and Mates*, ch. "Drydocking and grounding"):

- the upthrust from the change of trim t (cm) since the vessel floated free,
  ``P = MCTC · t / l`` with MCTC the moment to change trim 1 cm (t·m/cm) and l the block's
  distance from the centre of flotation (m);
- the virtual loss of metacentric height, in two forms with the **same** righting moment: the
  upthrust as a force at the keel, ``GG' = P · KM / W`` (the ship keeps its displacement W and
  KM), or as a weight removed at the keel, ``GG' = P · KG / (W − P)`` (the ship of
  displacement W − P with its centre of gravity raised). With KM unchanged both give
  W·GM − P·KM for the righting moment per radian; they differ as GM's referred to W or W − P.

:func:`vessel_reference` gives the vessel's free-floating figures (W, KG, KM_T, GM_T, MCTC,
LCF) from the exact hydrostatics (``floatdock.equilibrium``), a code path separate from the
simulation; :func:`critical_period` reads the timeline from a results dataset
(:mod:`floatdock.results`): the first contact, the keel landing, the full landing, the upthrust
at the aft block and its peak, the virtual loss of GM, the least system GM and the freeboards.
All values SI (N, m, s), angles in degrees; MCTC in the textbook's t·m/cm.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import asdict, dataclass
from typing import Any

import numpy as np

from floatdock import _core
from floatdock.errors import InputError

#: The keel is landed fore and aft when the vessel's trim is within this of the dock's, deg
#: (0.01° is 14 mm over RV115's 80 m of flat keel, about 15 × a block's compression under load).
KEEL_LANDED_TRIM = 0.01

#: The vessel is fully landed (or starts lifting off) at this share of its weight on the blocks.
FULLY_LANDED_FRACTION = 0.999


@dataclass(frozen=True)
class VesselReference:
    """The vessel's figures free-floating in its docking condition (SI; MCTC in t·m/cm).

    ``draft``, ``trim``: the equilibrium (mark at L/2; deg, + bow down); ``lcf``: the centre of
    flotation's x in the vessel frame; ``mctc`` = Δ GM_L / (100 L) with Δ in tonnes and L the
    hull length between the draught marks; ``trim_stiffness`` = W GM_L (N·m per radian).
    """

    name: str
    mass: float
    weight: float
    kg: float
    draft: float
    trim: float
    kmt: float
    gmt: float
    kml: float
    gml: float
    lcf: float
    length: float
    mctc: float
    trim_stiffness: float


def vessel_reference(vessel: Any, *, rho: float = 1025.0, g: float = 9.80665) -> VesselReference:
    """The free-floating reference of a vessel model (``floatdock.load_vessel``).

    Parameters
    ----------
    vessel
        A ``VesselModel`` (its ``hull()`` and ``docking_condition``).
    rho, g
        Water density (kg/m³) and gravity (m/s²).

    Returns
    -------
    VesselReference
        From ``floatdock.equilibrium`` (exact hydrostatics at the free-floating pose).
    """
    condition = vessel.docking_condition
    hull = vessel.hull()
    cog = np.array([condition.lcg, condition.tcg, condition.vcg], dtype=float)
    e = _core.equilibrium(hull, condition.mass, cog, rho=rho)
    if not e.converged:
        raise InputError(f"vessel {vessel.name}: no floating equilibrium ({e.status})")
    h = e.hydrostatics
    (x0, _, _), (x1, _, _) = hull.bounds
    length = float(x1 - x0)
    weight = condition.mass * g
    gml = float(h.kml) - condition.vcg
    return VesselReference(
        name=str(vessel.name),
        mass=float(condition.mass),
        weight=float(weight),
        kg=float(condition.vcg),
        draft=float(e.draft),
        trim=float(e.trim),
        kmt=float(h.kmt),
        gmt=float(h.kmt) - condition.vcg,
        kml=float(h.kml),
        gml=gml,
        lcf=float(h.cof[0]),
        length=length,
        mctc=condition.mass / 1000.0 * gml / (100.0 * length),
        trim_stiffness=weight * gml,
    )


def horizontal_lever(reference: VesselReference, vessel_x: float, block_x: float) -> float:
    """The textbook's lever l: a block's horizontal distance from the centre of flotation.

    l (m) from an earth-frame block position ``block_x`` aft to the free-floating centre of
    flotation of the vessel with its origin at earth x ``vessel_x``.

    The centre of flotation is on the waterplane, ``draft + (LCF − L/2) tan(trim)`` above the
    keel; at 0.5° of trim by the stern it lies 4 cm (1e-3 of l) further from a keel block than
    the body-frame difference LCF − x_block says.
    """
    theta = math.radians(reference.trim)
    z_f = reference.draft + (reference.lcf - 0.5 * reference.length) * math.tan(theta)
    x_f = vessel_x + math.cos(theta) * reference.lcf + math.sin(theta) * z_f
    return x_f - block_x


def textbook_upthrust(reference: VesselReference, trim_change: float, lever: float) -> float:
    """The textbook upthrust P = MCTC · t / l, in N.

    ``trim_change`` is the change of trim in degrees (+ bow down, so that
    a stern landing gives t > 0), ``lever`` l the block's distance aft of the centre of flotation
    (m). Equivalently W GM_L δθ / l.
    """
    t_cm = math.radians(trim_change) * reference.length * 100.0
    g = reference.weight / reference.mass
    return reference.mctc * t_cm / lever * 1000.0 * g if lever else math.nan


def virtual_gm_loss(reference: VesselReference, upthrust: Any) -> tuple[Any, Any]:
    """The textbook virtual losses of GM (m) for an upthrust P (N): (P KM / W, P KG / (W − P))."""
    p = np.asarray(upthrust, dtype=float)
    w = reference.weight
    return p * reference.kmt / w, p * reference.kg / (w - p)


# --- reading a results dataset -----------------------------------------------------------------


def rotation(heel: float, trim: float, yaw: float) -> np.ndarray:
    """R_WB = R_z(yaw) R_y(trim) R_x(heel), angles in degrees (docs/conventions.md)."""
    phi, theta, psi = (math.radians(a) for a in (heel, trim, yaw))
    cx, sx, cy, sy, cz, sz = (
        math.cos(phi),
        math.sin(phi),
        math.cos(theta),
        math.sin(theta),
        math.cos(psi),
        math.sin(psi),
    )
    rx = np.array([[1.0, 0.0, 0.0], [0.0, cx, -sx], [0.0, sx, cx]])
    ry = np.array([[cy, 0.0, sy], [0.0, 1.0, 0.0], [-sy, 0.0, cy]])
    rz = np.array([[cz, -sz, 0.0], [sz, cz, 0.0], [0.0, 0.0, 1.0]])
    return rz @ ry @ rx


def vessel_origin_in_dock(ds: Any, index: int) -> np.ndarray:
    """p_DS_D: the vessel origin in the dock frame at output ``index`` (m)."""
    r = rotation(*(float(ds[f"dock_{a}"].values[index]) for a in ("heel", "trim", "yaw")))
    p_wd = np.asarray(ds["dock_position"].values[index], dtype=float)
    p_ws = np.asarray(ds["vessel_position"].values[index], dtype=float)
    return r.T @ (p_ws - p_wd)


def _crossing(time: np.ndarray, values: np.ndarray, k: int, level: float) -> float:
    """The time between outputs k − 1 and k at which ``values`` crosses ``level`` (linear)."""
    if k <= 0:
        return float(time[0])
    a, b = float(values[k - 1]), float(values[k])
    if not (math.isfinite(a) and math.isfinite(b)) or a == b:
        return float(time[k])
    s = min(max((level - a) / (b - a), 0.0), 1.0)
    return float(time[k - 1] + s * (time[k] - time[k - 1]))


def _at(time: np.ndarray, values: np.ndarray, t: float) -> float:
    """``values`` linearly interpolated at time t."""
    if time.size == 0:
        return math.nan
    return float(np.interp(t, time, values))


def aft_block_force(ds: Any) -> np.ndarray:
    """Per output time, the normal force (N) of the aft-most loaded block.

    The block of least dock-frame x among those with a force > 0; NaN when no block carries
    load.
    """
    force = np.asarray(ds["block_force"].values, dtype=float)
    n = force.shape[0]
    out = np.full(n, np.nan)
    if force.size == 0:
        return out
    x = _block_x(ds)
    order = np.argsort(x, kind="stable")
    loaded = force[:, order] > 0.0
    has = loaded.any(axis=1)
    first = np.argmax(loaded, axis=1)
    out[has] = force[np.arange(n)[has], order[first[has]]]
    return out


def _block_x(ds: Any) -> np.ndarray:
    if "block_x" in ds.coords:
        return np.asarray(ds["block_x"].values, dtype=float)
    return np.arange(ds.sizes.get("block", 0), dtype=float)


def _freeboards(ds: Any, time: np.ndarray, t: float) -> dict[str, float]:
    return {
        key: _at(time, np.asarray(ds[f"freeboard_{key}"].values, dtype=float), t)
        for key in ("top_deck", "pontoon_cl", "pontoon_wing")
        if f"freeboard_{key}" in ds
    }


def critical_period(
    ds: Any, reference: VesselReference | None = None, *, starts_on_blocks: bool | None = None
) -> dict[str, Any]:
    """The critical-period timeline of a run with a vessel (a JSON-able dict).

    Docking (the vessel starts afloat): ``first_contact_time`` (s; where the first loaded
    block's penetration crosses zero, linear between the outputs), ``first_contact_block`` and
    its dock-frame x, the dock's draughts and the vessel's trim there, ``lever`` l (m: the
    block's distance aft of the vessel's free-floating centre of flotation), ``keel_landed_time``
    (the vessel's trim within :data:`KEEL_LANDED_TRIM` of the dock's: the end of the critical
    period proper), ``peak_upthrust`` (N) at the first block and its time between first contact
    and keel landing (or full landing), with the textbook ``MCTC · t / l`` for the trim change
    of that moment, the virtual losses of GM (m) for it, ``fully_landed_time`` (the blocks
    carry :data:`FULLY_LANDED_FRACTION` of the weight), the least ``gm_t_system`` (m) from
    first contact on, and the freeboards at landing and at the end.

    Undocking (the vessel starts on the blocks): ``lift_off_time`` (the blocks' share first
    below :data:`FULLY_LANDED_FRACTION`), ``keel_lifted_time``, ``float_off_time`` (the last
    loaded block's penetration crosses zero), ``last_contact_block`` and the peak upthrust on it
    while the vessel pivots on it, likewise.

    Parameters
    ----------
    ds
        A results dataset with the vessel variables (``block_force``, ``block_penetration``,
        ``block_load_fraction``, ``vessel_trim``, ``dock_trim``, ``gm_t_system``, ...).
    reference
        The vessel's free-floating figures (:func:`vessel_reference`) for the textbook values;
        without it those are left out.
    starts_on_blocks
        Whether the vessel started on the blocks (the scenario's ``vessel_on_blocks``); default
        the dataset's ``vessel_on_blocks`` attribute, else whether the blocks carry load at the
        second output time.
    """
    time = np.asarray(ds["time"].values, dtype=float)
    out: dict[str, Any] = {"kind": "docking"}
    if reference is not None:
        out["vessel"] = asdict(reference)
    if time.size == 0 or "block_load_fraction" not in ds:
        out["kind"] = "none"
        return out
    blf = np.asarray(ds["block_load_fraction"].values, dtype=float)
    force = np.asarray(ds["block_force"].values, dtype=float).reshape(time.size, -1)
    penetration = np.asarray(ds["block_penetration"].values, dtype=float).reshape(force.shape)
    names = [str(n) for n in ds["block"].values]
    block_x = _block_x(ds)
    relative_trim = np.asarray(ds["vessel_trim"].values, dtype=float) - np.asarray(
        ds["dock_trim"].values, dtype=float
    )
    if starts_on_blocks is None:
        flag = ds.attrs.get("vessel_on_blocks")
        starts_on_blocks = (
            bool(int(flag)) if flag not in (None, "") else bool(blf[min(1, blf.size - 1)] > 0.0)
        )
    loaded = force > 0.0
    if starts_on_blocks:
        out["kind"] = "undocking"
        return _undocking(
            ds, out, time, blf, force, penetration, names, block_x, relative_trim, reference, loaded
        )
    contact = np.flatnonzero(loaded.any(axis=1))
    if contact.size == 0:
        out["first_contact_time"] = None
        return out
    k = int(contact[0])
    loaded_here = np.flatnonzero(loaded[k])
    first = int(loaded_here[np.argmax(force[k, loaded_here])])
    t_contact = _crossing(time, penetration[:, first], k, 0.0)
    out.update(
        first_contact_time=t_contact,
        first_contact_block=names[first],
        first_contact_block_x=float(block_x[first]),
        first_contact_dock_draft_mid=_at(time, ds["dock_draft_mid"].values, t_contact),
        first_contact_dock_draft_aft=_at(time, ds["dock_draft_aft"].values, t_contact),
        first_contact_vessel_trim=_at(time, ds["vessel_trim"].values, t_contact),
    )
    full = np.flatnonzero(blf >= FULLY_LANDED_FRACTION)
    full = full[full >= k]
    t_full = _crossing(time, blf, int(full[0]), FULLY_LANDED_FRACTION) if full.size else None
    out["fully_landed_time"] = t_full
    parallel = np.flatnonzero(np.abs(relative_trim) <= KEEL_LANDED_TRIM)
    parallel = parallel[parallel >= k]
    t_keel = float(time[parallel[0]]) if parallel.size else t_full
    out["keel_landed_time"] = t_keel
    end = t_keel if t_keel is not None else float(time[-1])
    window = (time >= time[k]) & (time <= end + 1e-9)
    _peak(ds, out, time, force[:, first], window, first, names, block_x, t_contact, reference)
    after = time >= time[k]
    gm_sys = np.asarray(ds["gm_t_system"].values, dtype=float)
    if after.any():
        j = int(np.flatnonzero(after)[np.argmin(gm_sys[after])])
        out["min_gm_t_system"] = float(gm_sys[j])
        out["min_gm_t_system_time"] = float(time[j])
    if t_full is not None:
        out["gm_t_system_at_landing"] = _at(time, gm_sys, t_full)
        out["freeboards_at_landing"] = _freeboards(ds, time, t_full)
    out["freeboards_at_end"] = _freeboards(ds, time, float(time[-1]))
    return out


def _peak(
    ds: Any,
    out: dict[str, Any],
    time: np.ndarray,
    force: np.ndarray,
    window: np.ndarray,
    block: int,
    names: list[str],
    block_x: np.ndarray,
    t_contact: float,
    reference: VesselReference | None,
) -> None:
    """The peak upthrust on ``block`` within ``window``, with its textbook counterparts."""
    if not window.any():
        return
    j = int(np.flatnonzero(window)[np.argmax(force[window])])
    p = float(force[j])
    out["peak_upthrust"] = p
    out["peak_upthrust_time"] = float(time[j])
    out["peak_upthrust_block"] = names[block]
    if reference is None:
        return
    # l at the moment of contact (t_contact), from the recorded positions: the block's earth x
    # (the dock's trim there, ~0, moves the block top by sin θ × its height: ignored).
    dock_x = _at(time, np.asarray(ds["dock_position"].values, dtype=float)[:, 0], t_contact)
    dock_trim = math.radians(_at(time, ds["dock_trim"].values, t_contact))
    vessel_x = _at(time, np.asarray(ds["vessel_position"].values, dtype=float)[:, 0], t_contact)
    lever = horizontal_lever(
        reference, vessel_x, dock_x + math.cos(dock_trim) * float(block_x[block])
    )
    trim_change = float(ds["vessel_trim"].values[j]) - _at(
        time, ds["vessel_trim"].values, t_contact
    )
    out["lever"] = lever
    out["trim_change_at_peak"] = trim_change
    out["textbook_upthrust_at_peak"] = textbook_upthrust(reference, trim_change, lever)
    by_km, by_kg = virtual_gm_loss(reference, p)
    out["virtual_gm_loss"] = float(by_km)
    out["virtual_gm_loss_kg_form"] = float(by_kg)
    out["vessel_effective_gm_t"] = reference.gmt - float(by_km)


def _undocking(
    ds: Any,
    out: dict[str, Any],
    time: np.ndarray,
    blf: np.ndarray,
    force: np.ndarray,
    penetration: np.ndarray,
    names: list[str],
    block_x: np.ndarray,
    relative_trim: np.ndarray,
    reference: VesselReference | None,
    loaded: np.ndarray,
) -> dict[str, Any]:
    # Skip the first outputs while the vessel settles onto the blocks from its start pose.
    settled = np.flatnonzero(blf >= FULLY_LANDED_FRACTION)
    start = int(settled[0]) if settled.size else 0
    below = np.flatnonzero(blf[start:] < FULLY_LANDED_FRACTION) + start
    out["lift_off_time"] = (
        _crossing(time, blf, int(below[0]), FULLY_LANDED_FRACTION) if below.size else None
    )
    contact = np.flatnonzero(loaded.any(axis=1))
    if contact.size == 0 or not below.size:
        out["float_off_time"] = None
        return out
    k = int(contact[-1])
    loaded_here = np.flatnonzero(loaded[k])
    last = int(loaded_here[np.argmax(force[k, loaded_here])])
    t_off = _crossing(time, penetration[:, last], k + 1, 0.0) if k + 1 < time.size else None
    out.update(
        float_off_time=t_off,
        last_contact_block=names[last],
        last_contact_block_x=float(block_x[last]),
    )
    parallel = np.flatnonzero(np.abs(relative_trim[: k + 1]) <= KEEL_LANDED_TRIM)
    parallel = parallel[parallel >= below[0]]
    t_keel = float(time[parallel[-1]]) if parallel.size else float(time[below[0]])
    out["keel_lifted_time"] = t_keel
    window = (time >= t_keel - 1e-9) & (time <= time[k])
    t_ref = t_off if t_off is not None else float(time[k])
    _peak(ds, out, time, force[:, last], window, last, names, block_x, t_ref, reference)
    gm_sys = np.asarray(ds["gm_t_system"].values, dtype=float)
    span = (time >= time[below[0]]) & (time <= time[k])
    if span.any():
        j = int(np.flatnonzero(span)[np.argmin(gm_sys[span])])
        out["min_gm_t_system"] = float(gm_sys[j])
        out["min_gm_t_system_time"] = float(time[j])
    out["freeboards_at_end"] = _freeboards(ds, time, float(time[-1]))
    return out


def as_reference(value: Mapping[str, Any] | None) -> VesselReference | None:
    """A :class:`VesselReference` back from its dict (as stored in a dataset's attributes)."""
    if not value:
        return None
    return VesselReference(**{k: value[k] for k in VesselReference.__dataclass_fields__})


__all__ = [
    "FULLY_LANDED_FRACTION",
    "KEEL_LANDED_TRIM",
    "VesselReference",
    "aft_block_force",
    "as_reference",
    "critical_period",
    "horizontal_lever",
    "rotation",
    "textbook_upthrust",
    "vessel_origin_in_dock",
    "vessel_reference",
    "virtual_gm_loss",
]
