"""Combining a sweep's case results into one dataset, and its summary table.

The combined dataset has the sweep's dimensions first (``case`` for ``[[case]]`` tables, then
one per parameter, with their values as coordinates; the ``[[case]]`` paths are coordinates
along ``case``), then each variable's own dimensions (``time``, ``tank``, ...).

**Time grid.** Cases end at different times (a stop condition, an early end), so the combined
``time`` is the union of the cases' output times (the common output grid plus each case's
final time); a case's values at times outside its run are NaN. Boolean variables
(``pump_running``) become 1.0 / 0.0 so that they can hold the NaN. A case without results
(status ``error`` or ``worker_died``) is NaN throughout.

**Per-case variables** (sweep dimensions only; :data:`SUMMARY_VARIABLES`): ``status``,
``message``, ``case_key`` (its directory), ``case_label``, the run's ``end_time``,
``stop_reached``, the extremes of heel, trim, corner draughts, GM and freeboard, and
``phase_end`` / ``phase_reason`` per phase of the base scenario. They are also the columns of
:func:`summary_table` (``summary.csv``).

The dataset holds no wall-clock figures, so the same cases give identical datasets whether they
ran locally or on a Dask cluster.
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
import xarray as xr

from floatdock.io.schema import toml_repr
from floatdock.status import RunStatus
from floatdock.sweep.execute import CaseOutcome
from floatdock.sweep.spec import Case, Sweep

#: The per-case summary variables: name → (units, long name).
SUMMARY_VARIABLES = {
    "end_time": ("s", "the run's last output time"),
    "stop_reached": ("1", "the final phase ended by its stop condition (1) or not (0)"),
    "max_abs_heel": ("deg", "largest |dock heel|"),
    "max_abs_trim": ("deg", "largest |dock trim|"),
    "max_corner_draft_difference": (
        "m",
        "largest difference between the four corner draughts at one time",
    ),
    "final_draft_mid": ("m", "midship draught at the end"),
    "min_gm_t": ("m", "least transverse GM (free-surface corrected)"),
    "min_freeboard_top_deck": ("m", "least top-deck freeboard"),
    "water_balance_error": ("1", "the run's water-balance error (relative)"),
}

#: Text variables per case.
TEXT_VARIABLES = ("status", "message", "case_key", "case_label")


def _finite_or_nan(values: np.ndarray, how: str) -> float:
    values = values[np.isfinite(values)]
    if values.size == 0:
        return math.nan
    return float(values.max() if how == "max" else values.min())


def case_summary(ds: xr.Dataset) -> dict[str, float]:
    """The summary figures of one case's results (:data:`SUMMARY_VARIABLES`)."""

    def values(name: str) -> np.ndarray:
        if name not in ds:
            return np.zeros(0)
        return np.asarray(ds[name].values, dtype=float)

    corner = values("dock_draft_corner")
    spread = corner
    if corner.ndim == 2 and corner.size:
        spread = corner.max(axis=-1) - corner.min(axis=-1)
    phases = json.loads(str(ds.attrs.get("phases", "[]")) or "[]")
    time = values("time")
    draft = values("dock_draft_mid")
    return {
        "end_time": float(time[-1]) if time.size else math.nan,
        "stop_reached": float(
            ds.attrs.get("status") == RunStatus.completed
            and bool(phases)
            and phases[-1].get("reason") == RunStatus.stop_condition
        ),
        "max_abs_heel": _finite_or_nan(np.abs(values("dock_heel")), "max"),
        "max_abs_trim": _finite_or_nan(np.abs(values("dock_trim")), "max"),
        "max_corner_draft_difference": _finite_or_nan(spread, "max"),
        "final_draft_mid": float(draft[-1]) if draft.size else math.nan,
        "min_gm_t": _finite_or_nan(values("gm_t"), "min"),
        "min_freeboard_top_deck": _finite_or_nan(values("freeboard_top_deck"), "min"),
        "water_balance_error": float(ds.attrs.get("water_balance_error", math.nan)),
    }


def coordinate(values: Sequence[Any]) -> np.ndarray:
    """Sweep values as a coordinate array: numbers, booleans or strings (else TOML text)."""
    items = list(values)
    if items and all(isinstance(v, bool) for v in items):
        return np.array(items, dtype=bool)
    if items and all(isinstance(v, int) and not isinstance(v, bool) for v in items):
        return np.array(items, dtype=np.int64)
    if items and all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in items):
        return np.array(items, dtype=float)
    return np.array([v if isinstance(v, str) else toml_repr(v, 10_000) for v in items], dtype=str)


def _prepared(ds: xr.Dataset, variables: Sequence[str] | None) -> xr.Dataset:
    """A case's dataset ready to concatenate: chosen variables, no attributes or encodings."""
    if variables is not None:
        ds = ds[[name for name in variables if name in ds]]
    ds = ds.copy()
    ds.attrs = {}
    for name in list(ds.data_vars):
        if ds[name].dtype == bool:
            ds[name] = ds[name].astype(float)
    for variable in ds.variables.values():
        variable.encoding = {}
    return ds


def combine_cases(
    sweep: Sweep,
    cases: Sequence[Case],
    outcomes: Mapping[int, CaseOutcome],
    datasets: Mapping[int, xr.Dataset],
    *,
    phases: Sequence[str] = (),
    scenario_text: str = "",
) -> xr.Dataset:
    """The combined dataset of a sweep (module docstring).

    Parameters
    ----------
    sweep
        The loaded sweep.
    cases
        Its cases (:meth:`Sweep.expand`), in sweep order.
    outcomes
        Each case's outcome, by case index.
    datasets
        Each case's results dataset, by case index (cases without results left out).
    phases
        The base scenario's phase names (for ``phase_end`` and ``phase_reason``).
    scenario_text
        The base scenario file's text (an attribute).
    """
    dims = sweep.dims
    shape = sweep.shape
    flat = [
        _prepared(datasets[case.index], sweep.variables)
        if case.index in datasets
        else xr.Dataset()
        for case in cases
    ]
    attrs_source = next((datasets[c.index] for c in cases if c.index in datasets), None)
    if any(len(ds.variables) for ds in flat):
        joined = xr.concat(
            flat,
            dim="sweep_case",
            join="outer",
            fill_value=np.nan,
            coords="minimal",
            data_vars="all",
            combine_attrs="drop",
        )
    else:
        joined = xr.Dataset()
    data: dict[str, Any] = {}
    for name, variable in joined.data_vars.items():
        other = [d for d in variable.dims if d != "sweep_case"]
        array = variable.transpose("sweep_case", *other).values
        source = {}
        if attrs_source is not None and name in attrs_source:
            source = attrs_source[name].attrs
        data[str(name)] = (
            (*dims, *other),
            array.reshape(shape + array.shape[1:]),
            {k: v for k, v in source.items() if isinstance(v, (str, int, float))},
        )
    summaries = [
        case_summary(datasets[case.index]) if case.index in datasets else {} for case in cases
    ]
    for name, (units, long_name) in SUMMARY_VARIABLES.items():
        values = np.array([s.get(name, math.nan) for s in summaries], dtype=float)
        data[name] = (dims, values.reshape(shape), {"units": units, "long_name": long_name})
    texts = {
        "status": [outcomes[c.index].status for c in cases],
        "message": [outcomes[c.index].message for c in cases],
        "case_key": [c.key for c in cases],
        "case_label": [c.label for c in cases],
    }
    for name, items in texts.items():
        data[name] = (dims, np.array(items, dtype=str).reshape(shape), {"long_name": name})
    if phases:
        ends = np.full((len(cases), len(phases)), math.nan)
        reasons = np.full((len(cases), len(phases)), "", dtype=object)
        for row, case in enumerate(cases):
            if case.index not in datasets:
                continue
            records = json.loads(str(datasets[case.index].attrs.get("phases", "[]")) or "[]")
            for record in records:
                if record.get("name") in phases:
                    column = list(phases).index(record["name"])
                    ends[row, column] = float(record["end"])
                    reasons[row, column] = str(record["reason"])
        data["phase_end"] = (
            (*dims, "phase"),
            ends.reshape((*shape, len(phases))),
            {"units": "s", "long_name": "time the phase ended (NaN: it did not run)"},
        )
        data["phase_reason"] = (
            (*dims, "phase"),
            reasons.astype(str).reshape((*shape, len(phases))),
            {"long_name": "why the phase ended: stop_condition, max_duration or a status"},
        )
    coords: dict[str, Any] = {str(name): joined.coords[name] for name in joined.coords}
    for name, points in sweep.dim_values().items():
        coords[name] = (name, coordinate(points))
    if sweep.cases:
        for path in sweep.case_keys:
            given = [
                next(s.value for s in spec.settings if s.path == path) for spec in sweep.cases
            ]
            coords[path] = ("case", coordinate(given))
    if phases:
        coords["phase"] = ("phase", np.array(list(phases), dtype=str))
    first = attrs_source.attrs if attrs_source is not None else {}
    attrs = {
        "title": f"floatdock sweep: {sweep.name}",
        "sweep_name": sweep.name,
        "sweep_description": sweep.description,
        "sweep_source": str(sweep.source),
        "sweep": sweep.text,
        "scenario_source": str(sweep.scenario),
        "scenario": scenario_text,
        "sweep_dims": json.dumps(list(dims)),
        "floatdock_version": str(first.get("floatdock_version", "")),
        "conventions": str(first.get("conventions", "")),
        "time_grid": "the union of the cases' output times; NaN outside a case's run",
        "booleans": "boolean variables (pump_running) as 1.0 / 0.0, NaN outside a case's run",
    }
    return xr.Dataset(data, coords=coords, attrs=attrs)


def summary_table(ds: xr.Dataset) -> Any:
    """The per-case summary table (a pandas DataFrame, one row per case in sweep order).

    Columns: ``number`` (1, 2, ...), ``case_key``, ``case_label``, the sweep coordinates, then
    ``status``, ``message`` and the :data:`SUMMARY_VARIABLES`, and ``<phase>_end`` per phase.
    """
    import pandas as pd

    dims = json.loads(str(ds.attrs.get("sweep_dims", "[]")))
    shape = tuple(ds.sizes[d] for d in dims)
    count = math.prod(shape)
    grid = np.indices(shape).reshape(len(shape), -1) if shape else np.zeros((0, 1), dtype=int)
    columns: dict[str, Any] = {"number": np.arange(1, count + 1)}
    for name in ("case_key", "case_label"):
        columns[name] = np.asarray(ds[name].values).reshape(-1)
    for axis, dim in enumerate(dims):
        columns[dim] = np.asarray(ds[dim].values)[grid[axis]]
        for coord_name, coord in ds.coords.items():
            if coord_name != dim and coord.dims == (dim,):
                columns[str(coord_name)] = np.asarray(coord.values)[grid[axis]]
    for name in ("status", "message", *SUMMARY_VARIABLES):
        columns[name] = np.asarray(ds[name].values).reshape(-1)
    columns["stop_reached"] = columns["stop_reached"] == 1.0
    if "phase_end" in ds:
        for k, phase in enumerate(ds["phase"].values):
            columns[f"{phase}_end"] = np.asarray(ds["phase_end"].values)[..., k].reshape(-1)
    return pd.DataFrame(columns)


__all__ = ["SUMMARY_VARIABLES", "case_summary", "combine_cases", "coordinate", "summary_table"]
