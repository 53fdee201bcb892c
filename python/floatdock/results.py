"""Results of a run: the ``xarray.Dataset``, its netCDF file and its plain-text summary.

The dataset is the one of docs/api_contract.md, "Results dataset".

:func:`results_dataset` turns a finished ``floatdock._core.Simulation`` into the dataset that
``floatdock.simulate`` returns and ``floatdock run`` writes to ``results.nc``:

- coordinates ``time`` (s) and the names ``tank``, ``valve``, ``pump``, ``line``, ``link``,
  ``crane`` (the dock's rail cranes, possibly none), plus ``xyz`` (x, y, z) and ``dof``
  (surge … yaw) for the vector variables;
- one variable per output of the engine, each with ``units`` and ``long_name``;
- attributes: ``status``, ``message``, ``floatdock_version``, ``scenario`` (the scenario
  file's text), ``scenario_name``, ``created``, ``conventions``, ``phases``, ``events`` and
  ``ida_statistics`` (JSON strings) and ``water_balance_error``.

With a vessel (a scenario's ``[vessel]``) the dataset also has the coordinates ``block`` (with
the blocks' dock-frame ``block_x``, ``block_y``), ``rope`` and ``fender`` (names), the variables
of :data:`VESSEL_VARIABLES` (the vessel's pose, draughts, velocity and displacement, rope
tensions, fender forces, block forces, penetrations and slips, the blocks' share of the weight,
the system GM, and the derived ``aft_block_force`` and ``virtual_gm_loss`` of the critical
period) and the attributes ``vessel_name``, ``vessel_mass``, ``vessel_on_blocks`` and
``critical_period`` (a JSON string: :func:`floatdock.critical_period.critical_period`).

Units are SI, angles in degrees (docs/conventions.md); masses in kg. A run that ended at once (zero
or one output times) still gives a complete dataset.
"""

from __future__ import annotations

import datetime as _datetime
import json
import math
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
import xarray as xr

from floatdock import _core

#: The frame conventions, stored in every dataset's ``conventions`` attribute (docs/conventions.md).
CONVENTIONS_TEXT = (
    "Body frame (dock D): origin at the aft end of the hull's length extent, on the centreline, "
    "on the baseline (keel); x forward, y to port, z up. "
    "Earth frame W: z up, the calm water surface is z = 0, the seabed at z = -water_depth. "
    "Angles in degrees: heel (roll) is a right-handed rotation about +x (positive = starboard "
    "down), trim (pitch) about +y (positive = bow down), yaw about +z; the body-to-earth "
    "rotation is R_WB = R_z(yaw) R_y(trim) R_x(heel). "
    "A draught is the body-frame z at which the water surface meets the line y = 0 at "
    "x = L/2 (mid), x = 0 (aft) or x = L (fwd): what a draught mark on the centreline reads. "
    "Units: SI (m, kg, s, N, m3, m3/s); angles in deg; dock_velocity in body axes, m/s and rad/s. "
    "Flows into a tank are positive."
)

#: Names of the components of ``dock_position`` and ``dock_velocity``.
XYZ = ("x", "y", "z")
DOF = ("surge", "sway", "heave", "roll", "pitch", "yaw")

#: The dimension coordinates besides time: dimension -> (Simulation attribute, long_name).
_NAMES: dict[str, tuple[str, str]] = {
    "tank": ("tank_names", "ballast tank"),
    "valve": ("valve_names", "motorised valve"),
    "pump": ("pump_names", "pump"),
    "line": ("line_names", "mooring line"),
    "link": ("link_names", "pipe-network link"),
    "crane": ("crane_names", "rail crane"),
    "block": ("block_names", "docking block"),
    "rope": ("rope_names", "dock-vessel rope"),
    "fender": ("fender_names", "fender"),
}

#: Variables derived from the engine's outputs over the whole run (a vessel's critical period):
#: name -> (units, long_name). Every per-time variable is the engine's own, declared once in the
#: engine (``Simulation.output_catalog``, docs/api_contract.md, "Results dataset").
DERIVED_VARIABLES: dict[str, tuple[str, str]] = {
    "aft_block_force": (
        "N",
        "upthrust P at the aft-most loaded docking block (NaN when no block carries load)",
    ),
    "virtual_gm_loss": (
        "m",
        "textbook virtual loss of the vessel's GM, P KM / W, during the critical period "
        "(first contact to keel landed; NaN outside)",
    ),
}


def long_name(spec: Mapping[str, Any]) -> str:
    """The dataset's ``long_name`` of an engine output: its long name and sign convention."""
    text = str(spec["long_name"])
    return f"{text} ({spec['convention']})" if spec.get("convention") else text


def output_variables(sim: Any, record: Mapping[str, Any], n: int) -> dict[str, Any]:
    """The dataset's variables of the engine's declared outputs (``Simulation.output_catalog``).

    Each is ``(dims, values, attrs)`` with dims ``("time",)`` or ``("time", dimension)``; an
    output whose unit is ``bool`` becomes a boolean array (units ``1``).
    """
    data: dict[str, Any] = {}
    for spec in sim.output_catalog:
        name, dim, size = str(spec["name"]), str(spec["dimension"]), int(spec["size"])
        units = str(spec["units"])
        shape = (n,) if not dim else (n, size)
        values = np.asarray(record.get(name, np.zeros(shape)), dtype=float).reshape(shape)
        if units == "bool":
            values, units = values > 0.5, "1"
        dims = ("time",) if not dim else ("time", dim)
        data[name] = (dims, values, {"units": units, "long_name": long_name(spec)})
    return data


def _names(sim: Any, attribute: str) -> np.ndarray:
    return np.array([str(n) for n in getattr(sim, attribute, [])], dtype=str)


def _json(value: Any) -> str:
    return json.dumps(value, default=_json_default, allow_nan=True)


def _json_default(value: Any) -> Any:
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, np.ndarray):
        return value.tolist()
    return str(value)


def water_balance_error(tank_volume: np.ndarray, water_from_sea: np.ndarray) -> float:
    """The relative water-balance error of a run (dimensionless).

    max over t of |Σ V(t) − Σ V(0) − W_sea(t)| / max over t of Σ V(t): the water in the tanks
    must change only by the water taken in from the sea (a conservation check of the DAE).

    Parameters
    ----------
    tank_volume
        Tank volumes, m³, shape (time, tank).
    water_from_sea
        Net water taken in from the sea since the start, m³, shape (time,).

    Returns
    -------
    float
        The error; 0.0 without output times. When the tanks hold no water at any time the
        denominator is 1 m³ (the error is then absolute, in m³).
    """
    volume = np.asarray(tank_volume, dtype=float)
    sea = np.asarray(water_from_sea, dtype=float).reshape(-1)
    if sea.size == 0:
        return 0.0
    total = volume.reshape(sea.size, -1).sum(axis=1)
    scale = float(np.max(total))
    if not scale > 0.0:
        scale = 1.0
    return float(np.max(np.abs(total - total[0] - sea)) / scale)


def results_dataset(
    sim: Any,
    scenario: Any,
    phases: Sequence[Any],
    status: str,
    message: str,
    *,
    wall_time: float | None = None,
) -> xr.Dataset:
    """The results of a run as the ``xarray.Dataset`` of docs/api_contract.md.

    Parameters
    ----------
    sim
        The ``floatdock._core.Simulation`` after the run (``run_scenario``).
    scenario
        The ``Scenario`` that was run (its text, name and source go into the attributes).
    phases
        The ``PhaseRecord`` of each phase that ran (name, start and end in s, end reason).
    status
        ``completed``, ``dock_sank``, ``capsized`` or ``solver_failure``.
    message
        The engine's message (empty when completed).
    wall_time
        Wall-clock time of the run, s; stored as the ``wall_time`` attribute when given.

    Returns
    -------
    xarray.Dataset
        Coordinates ``time`` (s), ``tank``, ``valve``, ``pump``, ``line``, ``link``, ``crane``,
        ``xyz`` and ``dof``; the variables of :data:`VARIABLES`, each with ``units`` and
        ``long_name``; the attributes of the module docstring. All output up to the end of the
        run.
    """
    record = sim.record()
    end = float(phases[-1].end) if phases else math.inf
    record = _until(record, end)  # a run that Python ended (a slide) stops at its last phase
    time = np.asarray(record.get("time", np.zeros(0)), dtype=float).reshape(-1)
    n = time.size
    coords: dict[str, Any] = {
        "time": ("time", time, {"units": "s", "long_name": "simulated time"}),
        "xyz": ("xyz", np.array(XYZ), {"long_name": "earth-frame axis"}),
        "dof": ("dof", np.array(DOF), {"long_name": "degree of freedom (body axes)"}),
    }
    data = output_variables(sim, record, n)
    used = {dims[1] for dims, _, _ in data.values() if len(dims) > 1}
    for dim, (attribute, what) in _NAMES.items():
        if dim in used:
            coords[dim] = (dim, _names(sim, attribute), {"long_name": f"{what} name"})
    if "station" in used:
        stations = np.asarray(sim.girder_stations, dtype=float)
        station = {"units": "m", "long_name": "girder station, body x"}
        coords["station"] = ("station", stations, station)
    phase_list = [
        {"name": str(p.name), "start": float(p.start), "end": float(p.end), "reason": str(p.reason)}
        for p in phases
    ]
    events = [
        {key: (float(e[key]) if key == "time" else e[key]) for key in e}
        for e in sim.events()
        if float(e["time"]) <= end + 1e-9 * max(1.0, abs(end))
    ]
    attrs: dict[str, Any] = {
        "title": f"floatdock results: {scenario.name}",
        "status": str(status),
        "message": str(message or ""),
        "floatdock_version": str(_core.__version__),
        "scenario": str(scenario.text),
        "scenario_name": str(scenario.name),
        "scenario_source": str(scenario.source or ""),
        "dock_name": str(getattr(scenario.dock, "name", "")),
        "created": _datetime.datetime.now(_datetime.timezone.utc).isoformat(timespec="seconds"),
        "conventions": CONVENTIONS_TEXT,
        "phases": _json(phase_list),
        "events": _json(events),
        "ida_statistics": _json(dict(sim.statistics())),
        "water_balance_error": water_balance_error(
            data["tank_volume"][1], data["water_from_sea"][1]
        ),
    }
    if wall_time is not None:
        attrs["wall_time"] = float(wall_time)
    has_vessel = bool(getattr(sim, "has_vessel", False)) and getattr(scenario, "vessel", None)
    ds = _with_girder(xr.Dataset(data, coords=coords, attrs=attrs), scenario)
    if has_vessel:
        ds = _with_vessel(ds, scenario)
    from floatdock.safety import with_safety_assessment

    return with_safety_assessment(ds, scenario)


def _until(record: Mapping[str, Any], end: float) -> dict[str, Any]:
    """The recorded outputs at times up to ``end`` (s), all of them when none is later."""
    time = np.asarray(record.get("time", np.zeros(0)), dtype=float).reshape(-1)
    if not math.isfinite(end):
        return dict(record)
    keep = time <= end + 1e-9 * max(1.0, abs(end))
    if keep.all():
        return dict(record)
    return {key: np.asarray(value)[keep] for key, value in record.items()}


def _with_girder(ds: xr.Dataset, scenario: Any) -> xr.Dataset:
    """Adds the girder's summary attributes: maxima, where and when, allowables (§9)."""
    if "station" not in ds.coords:
        return ds
    n = ds.sizes["time"]
    stations = ds["station"].values
    girder = scenario.dock.girder
    ds.attrs["girder_coupling"] = str(getattr(scenario, "girder_coupling", "one_way"))
    moment = ds["bending_moment"].values
    deflection = ds["deflection"].values
    if n:
        sag = np.unravel_index(np.argmax(moment), moment.shape)
        hog = np.unravel_index(np.argmin(moment), moment.shape)
        worst = np.unravel_index(np.argmax(np.abs(deflection)), deflection.shape)
        ds.attrs["max_sagging_moment"] = float(max(moment[sag], 0.0))
        ds.attrs["max_sagging_moment_at"] = _json(
            {"time": float(ds.time[sag[0]]), "x": float(stations[sag[1]])}
        )
        ds.attrs["max_hogging_moment"] = float(max(-moment[hog], 0.0))
        ds.attrs["max_hogging_moment_at"] = _json(
            {"time": float(ds.time[hog[0]]), "x": float(stations[hog[1]])}
        )
        ds.attrs["max_abs_deflection"] = float(abs(deflection[worst]))
        ds.attrs["max_abs_deflection_at"] = _json(
            {"time": float(ds.time[worst[0]]), "x": float(stations[worst[1]])}
        )
    if girder is not None and girder.allowable_deflection is not None:
        ds.attrs["allowable_deflection"] = float(girder.allowable_deflection)
    if girder is not None and girder.allowable_stress is not None:
        from floatdock.girder import girder_section_properties

        section = girder_section_properties(girder)
        modulus = min(section.section_modulus_deck, section.section_modulus_bottom)
        ds.attrs["allowable_bending_moment"] = float(girder.allowable_stress * modulus)
    return ds


def _with_vessel(ds: xr.Dataset, scenario: Any) -> xr.Dataset:
    """Add the vessel's coordinates, variables and critical-period summary to ``ds``."""
    from floatdock.critical_period import (
        KEEL_LANDED_TRIM,
        aft_block_force,
        critical_period,
        vessel_reference,
        virtual_gm_loss,
    )

    n = ds.sizes["time"]
    blocks = getattr(scenario.dock, "blocks", None)
    where = {b.name: (b.x, b.y) for b in (blocks.blocks if blocks is not None else ())}
    block_names = [str(b) for b in ds["block"].values]
    xy = np.array([where.get(b, (math.nan, math.nan)) for b in block_names], dtype=float)
    xy = xy.reshape(len(block_names), 2)
    ds = ds.assign_coords(
        block_x=("block", xy[:, 0], {"units": "m", "long_name": "block x, dock frame"}),
        block_y=("block", xy[:, 1], {"units": "m", "long_name": "block y, dock frame"}),
    )
    settings = scenario.vessel
    reference = vessel_reference(settings.model, rho=scenario.rho, g=scenario.g)
    on_blocks = bool(getattr(scenario.initial, "vessel_on_blocks", False))
    ds.attrs.update(
        vessel_name=str(settings.model.name),
        vessel_mass=float(reference.mass),
        vessel_on_blocks=on_blocks,
    )
    aft = aft_block_force(ds)
    summary = critical_period(ds, reference, starts_on_blocks=on_blocks)
    loss = np.full(n, np.nan)
    time = np.asarray(ds["time"].values, dtype=float)
    start = summary.get("first_contact_time")
    end = summary.get("keel_landed_time")
    if summary.get("kind") == "undocking":
        start, end = summary.get("keel_lifted_time"), summary.get("float_off_time")
    if start is not None and end is not None:
        inside = (time >= start - 1e-9) & (time <= end + 1e-9) & np.isfinite(aft)
        loss[inside] = virtual_gm_loss(reference, aft[inside])[0]
    for name, values in (("aft_block_force", aft), ("virtual_gm_loss", loss)):
        units, text = DERIVED_VARIABLES[name]
        ds[name] = (("time",), values, {"units": units, "long_name": text})
    ds["virtual_gm_loss"].attrs["keel_landed_trim"] = KEEL_LANDED_TRIM
    ds.attrs["critical_period"] = _json(summary)
    return ds


# --- files -------------------------------------------------------------------------------------


def _netcdf_attribute(value: Any) -> Any:
    if isinstance(value, (bool, np.bool_)):
        return np.int8(value)
    if value is None:
        return ""
    if isinstance(value, (str, int, float, np.integer, np.floating)):
        return value
    if isinstance(value, Path):
        return str(value)
    if isinstance(value, np.ndarray) and value.dtype.kind in "iuf":
        return value
    return _json(value)


def _netcdf_safe(attrs: Mapping[str, Any]) -> dict[str, Any]:
    return {key: _netcdf_attribute(value) for key, value in attrs.items()}


def write_results(ds: xr.Dataset, path: str | Path) -> Path:
    """Write a results dataset to a netCDF-4 file (the netCDF4 engine).

    Attributes are made netCDF-safe on a copy: booleans become int8, None an empty string,
    other non-numeric values JSON strings. Boolean variables are stored as int8 and read back
    as booleans (xarray's encoding).

    Parameters
    ----------
    ds
        A dataset of :func:`results_dataset`.
    path
        The file to write (``results.nc``); its directory must exist.

    Returns
    -------
    pathlib.Path
        The path written.
    """
    path = Path(path)
    out = ds.copy()
    out.attrs = _netcdf_safe(ds.attrs)
    for name in out.variables:
        out[name].attrs = _netcdf_safe(ds[name].attrs)
    out.to_netcdf(path, engine="netcdf4", format="NETCDF4")
    return path


def read_results(path: str | Path) -> xr.Dataset:
    """Read a results file written by :func:`write_results`, into memory (the file is closed).

    Parameters
    ----------
    path
        A ``results.nc`` file.

    Returns
    -------
    xarray.Dataset
        The dataset, as written.
    """
    with xr.open_dataset(Path(path), engine="netcdf4") as ds:
        return ds.load()


# --- the summary -------------------------------------------------------------------------------


def _duration(seconds: float) -> str:
    if not math.isfinite(seconds):
        return "-"
    if abs(seconds) < 120.0:
        return f"{seconds:.1f} s"
    if abs(seconds) < 7200.0:
        return f"{seconds / 60.0:.1f} min"
    return f"{seconds / 3600.0:.2f} h"


def _values(ds: xr.Dataset, name: str) -> np.ndarray:
    if name not in ds:
        return np.zeros(0)
    return np.asarray(ds[name].values, dtype=float)


def _stat(values: np.ndarray, how: str) -> float:
    if values.size == 0:
        return math.nan
    return float(
        {
            "final": values[-1],
            "min": np.min(values),
            "max": np.max(values),
            "maxabs": np.max(np.abs(values)),
        }[how]
    )


def _criterion(value: float, limit: float) -> str:
    if not math.isfinite(value):
        return ""
    return f"rule >= {limit:g} m: {'ok' if value >= limit else 'BELOW'}"


def _fixed(value: float, width: int = 0, digits: int = 3) -> str:
    """``value`` with ``digits`` decimals, without a negative zero."""
    if math.isfinite(value):
        value = round(value, digits) + 0.0
    return f"{value:{width}.{digits}f}"


def rule_limits() -> tuple[float, float, float, float]:
    """(min GM, top-deck freeboard, pontoon centreline, pontoon wing) of the class rules, m."""
    limits = _core.DockRuleLimits()
    return (
        limits.min_gm,
        limits.min_top_deck_freeboard,
        limits.min_pontoon_freeboard_centreline,
        limits.min_pontoon_freeboard_wing,
    )


def phases_of(ds: xr.Dataset) -> list[dict[str, Any]]:
    """The phases of a results dataset: dicts of name, start and end (s) and reason."""
    try:
        phases = json.loads(str(ds.attrs.get("phases", "[]")))
    except json.JSONDecodeError:
        return []
    return phases if isinstance(phases, list) else []


def pump_totals(ds: xr.Dataset) -> list[tuple[str, float, float]]:
    """Per pump: (name, running time in s, volume pumped in m³), by the trapezoidal rule."""
    time = _values(ds, "time")
    out: list[tuple[str, float, float]] = []
    if "pump" not in ds.sizes:
        return out
    shape = (time.size, ds.sizes["pump"])
    flow = _values(ds, "pump_flow").reshape(shape)
    running = _values(ds, "pump_running").reshape(shape)
    dt = np.diff(time)
    for k, name in enumerate(ds["pump"].values):
        if time.size < 2:
            out.append((str(name), 0.0, 0.0))
            continue
        on = float(np.sum(dt * 0.5 * (running[1:, k] + running[:-1, k])))
        q = np.abs(flow[:, k])
        volume = float(np.sum(dt * 0.5 * (q[1:] + q[:-1])))
        out.append((str(name), on, volume))
    return out


def sea_exchange(ds: xr.Dataset) -> tuple[float, float]:
    """Water taken in from the sea and discharged to it, m³ (both ≥ 0).

    From the increments of ``water_from_sea`` between output times.
    """
    sea = _values(ds, "water_from_sea")
    if sea.size < 2:
        return 0.0, 0.0
    steps = np.diff(sea)
    return float(np.sum(steps[steps > 0.0])) + 0.0, float(-np.sum(steps[steps < 0.0])) + 0.0


def summary_text(ds: xr.Dataset) -> str:
    """A one-screen plain-text summary of a results dataset (at most 40 lines).

    Status and message, simulated (and wall) time, final and extreme draughts, the largest
    |heel| and |trim|, the least GM_T and freeboards against the class-rule limits, the water
    exchanged with the sea and pumped, the pumps' running times, the phases with their end
    reasons and the water-balance error.

    Parameters
    ----------
    ds
        A dataset of :func:`results_dataset` (or read by :func:`read_results`).

    Returns
    -------
    str
        The summary, lines joined by newlines (no trailing newline).
    """
    a = ds.attrs
    time = _values(ds, "time")
    gm_rule, top_rule, cl_rule, wing_rule = rule_limits()
    name = a.get("scenario_name", "?")
    lines = [
        f"floatdock {a.get('floatdock_version', '?')}: scenario '{name}'"
        + (f" ({a['scenario_source']})" if a.get("scenario_source") else "")
    ]
    status = str(a.get("status", "?"))
    message = str(a.get("message", ""))
    lines.append(f"status        {status}" + (f": {message}" if message else ""))
    simulated = float(time[-1] - time[0]) if time.size else 0.0
    run = f"simulated     {_duration(simulated)} ({simulated:.1f} s), {time.size} output "
    run += "time" if time.size == 1 else "times"
    if "wall_time" in a:
        run += f"; wall time {float(a['wall_time']):.2f} s"
    lines.append(run)
    phases = phases_of(ds)
    shown_phases = phases if len(phases) <= 6 else phases[:5]
    for i, p in enumerate(shown_phases):
        label = "phases" if i == 0 else ""
        lines.append(
            f"{label:<13} {p.get('name', '?'):<20} {float(p.get('start', 0.0)):9.1f} s .. "
            f"{float(p.get('end', 0.0)):9.1f} s  {p.get('reason', '?')}"
        )
    if len(phases) > len(shown_phases):
        last = phases[-1]
        lines.append(
            f"{'':<13} ... {len(phases) - len(shown_phases) - 1} more, then "
            f"{last.get('name', '?')} ending at {float(last.get('end', 0.0)):.1f} s: "
            f"{last.get('reason', '?')}"
        )
    if not phases:
        lines.append("phases        none ran")
    lines.append("")
    lines.append(f"{'':<26}{'start':>10}{'final':>10}{'min':>10}{'max':>10}")
    for key, label in (
        ("dock_draft_mid", "draught mid (m)"),
        ("dock_draft_aft", "draught aft (m)"),
        ("dock_draft_fwd", "draught fwd (m)"),
        ("dock_heel", "heel (deg)"),
        ("dock_trim", "trim (deg)"),
        ("gm_t", "GM_T (m)"),
        ("freeboard_top_deck", "freeboard top deck (m)"),
        ("freeboard_pontoon_cl", "freeboard pontoon CL (m)"),
    ):
        v = _values(ds, key)
        first = float(v[0]) if v.size else math.nan
        lines.append(
            f"{label:<26}{_fixed(first, 10)}{_fixed(_stat(v, 'final'), 10)}"
            f"{_fixed(_stat(v, 'min'), 10)}{_fixed(_stat(v, 'max'), 10)}"
        )
    lines.append("")
    heel, trim = (
        _stat(_values(ds, "dock_heel"), "maxabs"),
        _stat(_values(ds, "dock_trim"), "maxabs"),
    )
    lines.append(f"max |heel|    {_fixed(heel)} deg       max |trim|  {_fixed(trim)} deg")
    gm = _stat(_values(ds, "gm_t"), "min")
    lines.append(f"min GM_T      {_fixed(gm)} m         {_criterion(gm, gm_rule)}")
    top = _stat(_values(ds, "freeboard_top_deck"), "min")
    lines.append(f"min freeboard top deck {_fixed(top)} m  {_criterion(top, top_rule)}")
    cl_end = _stat(_values(ds, "freeboard_pontoon_cl"), "final")
    wing_end = _stat(_values(ds, "freeboard_pontoon_wing"), "final")
    lines.append(
        f"final freeboard pontoon deck: CL {_fixed(cl_end)} m, wing {_fixed(wing_end)} m "
        f"(working condition: >= {cl_rule:g} m, {wing_rule:g} m)"
    )
    lines.extend(_vessel_lines(ds, gm_rule))
    lines.extend(_safety_lines(ds))
    water_in, water_out = sea_exchange(ds)
    tanks = _values(ds, "tank_water_total")
    if tanks.size:
        lines.append(
            f"water         from the sea {water_in:,.1f} m3, to the sea {water_out:,.1f} m3; "
            f"in the tanks {tanks[0]:,.1f} -> {tanks[-1]:,.1f} m3"
        )
    totals = pump_totals(ds)
    if totals:
        pumped = sum(v for _, _, v in totals)
        lines.append(f"pumps         {pumped:,.1f} m3 pumped in all")
        shown = totals if len(totals) <= 8 else totals[:7]
        for pump, on, volume in shown:
            lines.append(f"  {pump:<20} running {_duration(on):>10}, pumped {volume:12,.1f} m3")
        if len(totals) > len(shown):
            lines.append(f"  ... and {len(totals) - len(shown)} more pumps")
    lines.append(
        f"water balance error {float(a.get('water_balance_error', math.nan)):.2e} "
        "(relative to the most water in the tanks)"
    )
    return "\n".join(lines[:40])


def _safety_lines(ds: xr.Dataset) -> list[str]:
    """The summary's line about the safety assessment (none without one)."""
    from floatdock.safety import first_violation_of, safety_table

    table = safety_table(ds)
    if not table:
        return []
    violated = [row["criterion"] for row in table if math.isfinite(row["first_violation"])]
    first = first_violation_of(ds)
    if not first:
        return [f"safety        no criterion violated ({len(table)} judged)"]
    return [
        f"safety        first violation: {first['criterion']} at {first['time']:.1f} s "
        f"(worst margin {first['worst_margin']:.4g} {first['units']}); violated: "
        + ", ".join(violated)
    ]


#: The blocks' share of the vessel's weight at which it counts as fully landed
#: (``floatdock.critical_period.FULLY_LANDED_FRACTION``).
FULLY_LANDED = 0.999


def critical_period_of(ds: xr.Dataset) -> dict[str, Any]:
    """The critical-period summary of a results dataset (empty without a vessel)."""
    try:
        value = json.loads(str(ds.attrs.get("critical_period", "{}")))
    except json.JSONDecodeError:
        return {}
    return value if isinstance(value, dict) else {}


def _time_or_dash(value: Any) -> str:
    return f"{float(value):.1f} s" if isinstance(value, (int, float)) else "-"


def _vessel_lines(ds: xr.Dataset, gm_rule: float) -> list[str]:
    """The summary's lines about the vessel and the critical period (none without a vessel)."""
    if "vessel_heel" not in ds:
        return []
    a = ds.attrs
    cp = critical_period_of(ds)
    heel = _stat(_values(ds, "vessel_heel"), "maxabs")
    trim = _stat(_values(ds, "vessel_trim"), "maxabs")
    draft = _values(ds, "vessel_draft_mid")
    first = float(draft[0]) if draft.size else math.nan
    mass = float(a.get("vessel_mass", math.nan)) / 1000.0
    lines = [
        f"vessel        {a.get('vessel_name', '?')} ({mass:,.0f} t): max |heel| {_fixed(heel)} deg,"
        f" max |trim| {_fixed(trim)} deg; draught mid {_fixed(first)} -> "
        f"{_fixed(_stat(draft, 'final'))} m",
    ]
    kind = cp.get("kind")
    if kind == "docking" and cp.get("first_contact_time") is not None:
        x = float(cp.get("first_contact_block_x", math.nan))
        lines.append(
            f"critical      first contact {_time_or_dash(cp.get('first_contact_time'))} at "
            f"{cp.get('first_contact_block', '?')} (dock x {x:.1f} m), dock draught "
            f"{_fixed(float(cp.get('first_contact_dock_draft_mid', math.nan)))} m"
        )
        lines.append(
            f"{'':<14}keel landed {_time_or_dash(cp.get('keel_landed_time'))}, fully landed "
            f"{_time_or_dash(cp.get('fully_landed_time'))} (blocks carry "
            f"{100.0 * FULLY_LANDED:.1f} % of the weight)"
        )
    elif kind == "undocking":
        lines.append(
            f"critical      lift-off {_time_or_dash(cp.get('lift_off_time'))}, keel lifted "
            f"{_time_or_dash(cp.get('keel_lifted_time'))}, floats off "
            f"{_time_or_dash(cp.get('float_off_time'))} from {cp.get('last_contact_block', '-')}"
        )
    else:
        lines.append("critical      the vessel never touched the blocks")
    if "peak_upthrust" in cp:
        p = float(cp["peak_upthrust"])
        g = float(cp.get("vessel", {}).get("weight", math.nan)) / max(
            float(cp.get("vessel", {}).get("mass", math.nan)), 1e-300
        )
        text = (
            f"upthrust      peak P {p / 1e6:.3f} MN ({p / g / 1000.0:,.1f} t) at "
            f"{cp.get('peak_upthrust_block', '?')}, {_time_or_dash(cp.get('peak_upthrust_time'))}"
        )
        if "textbook_upthrust_at_peak" in cp:
            text += f"; MCTC t/l = {float(cp['textbook_upthrust_at_peak']) / 1e6:.3f} MN"
        lines.append(text)
    if "virtual_gm_loss" in cp:
        vessel = cp.get("vessel", {})
        lines.append(
            f"virtual GM    loss {_fixed(float(cp['virtual_gm_loss']))} m (P KM/W), "
            f"{_fixed(float(cp['virtual_gm_loss_kg_form']))} m (P KG/(W-P)); vessel GM_T "
            f"{_fixed(float(vessel.get('gmt', math.nan)))} -> "
            f"{_fixed(float(cp.get('vessel_effective_gm_t', math.nan)))} m"
        )
    if "min_gm_t_system" in cp:
        gm = float(cp["min_gm_t_system"])
        lines.append(
            f"system GM_T   min {_fixed(gm)} m at {_time_or_dash(cp.get('min_gm_t_system_time'))}"
            f" (dock + vessel, the vessel on the blocks)  {_criterion(gm, gm_rule)}"
        )
    for key, label in (
        ("freeboards_at_landing", "at landing"),
        ("freeboards_at_end", "at the end"),
    ):
        f = cp.get(key)
        if f:
            lines.append(
                f"freeboards    {label}: top deck {_fixed(float(f.get('top_deck', math.nan)))} m, "
                f"pontoon CL {_fixed(float(f.get('pontoon_cl', math.nan)))} m, wing "
                f"{_fixed(float(f.get('pontoon_wing', math.nan)))} m"
            )
    return lines


__all__ = [
    "CONVENTIONS_TEXT",
    "DERIVED_VARIABLES",
    "DOF",
    "XYZ",
    "critical_period_of",
    "long_name",
    "output_variables",
    "phases_of",
    "pump_totals",
    "read_results",
    "results_dataset",
    "rule_limits",
    "sea_exchange",
    "summary_text",
    "water_balance_error",
    "write_results",
]
