"""Figures of the ballast network: pump flows and heads, pump operating points, valve openings."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import xarray as xr

from floatdock.report._axes import (
    SCATTER_POINTS,
    STYLES,
    figure_rows,
    heat_map,
    hours,
    message_figure,
    names_of,
    new_figure,
    no_data,
    thinned,
    time_axis,
)
from floatdock.report.model import scenario_of

#: m³/s to m³/h, the unit pump curves are read in.
PER_HOUR = 3600.0


def figure_pumps(ds: xr.Dataset) -> Any:
    """Pump flows (m³/s) and heads (m) against time."""
    figure, axes = figure_rows(2)
    t = hours(ds)
    pumps = names_of(ds, "pump")
    for k, pump in enumerate(pumps):
        style = STYLES[k % len(STYLES)]  # equal pumps draw on top of each other: tell them apart
        axes[0].plot(t, ds["pump_flow"].values[:, k], label=pump, linestyle=style)
        axes[1].plot(t, ds["pump_head"].values[:, k], label=pump, linestyle=style)
    axes[0].set_ylabel("flow (m³/s)")
    axes[1].set_ylabel("head (m)")
    for ax in axes:
        ax.grid(True, alpha=0.3)
        if not pumps or t.size == 0:
            no_data(ax, "no pumps" if not pumps else "no data")
    if pumps and t.size:
        axes[0].legend(loc="best", fontsize="small", ncol=min(4, len(pumps)))
    axes[0].set_title("Pumps")
    time_axis(axes)
    return figure


def pump_head(coefficients: tuple[float, float, float], flow: Any, speed: float = 1.0) -> Any:
    """Pump head H(Q, n) = n² H₀ + n a₁ Q + a₂ Q² (m), Q in m³/s (docs/physics.md §6).

    ``coefficients`` are (H₀, a₁, a₂) of the pump model (``PumpModel.coefficients``).
    """
    h0, a1, a2 = coefficients
    q = np.asarray(flow, dtype=float)
    return speed**2 * h0 + speed * a1 * q + a2 * q * q


def pump_models(scenario: Any) -> dict[str, Any]:
    """The ``PumpModel`` of each pump link of the scenario's dock, by pump name."""
    network = scenario.dock.network
    if network is None:
        return {}
    return {p.name: network.pump_models[p.model] for p in network.pumps}


def figure_pump_curves(ds: xr.Dataset, scenario: Any | None = None) -> Any:
    """Each pump's operating points (flow, head), coloured by time, on its head curve.

    The curve H(Q) of the pump's model (dock file) at rated speed, and at the least and the
    largest speed the pump ran at when those differ from rated, with the end of its valid
    range (the run-out flow ``max_flow`` at rated speed: beyond it the engine's head breaks
    down, docs/physics.md §6); points only while the pump runs (effective speed > 0). Flows in
    m³/h.
    """
    scenario = scenario if scenario is not None else scenario_of(ds)
    if scenario is None:
        return message_figure("Pump operating points", "the dock model is not available")
    models = pump_models(scenario)
    pumps = [p for p in names_of(ds, "pump") if p in models]
    if not pumps:
        return message_figure("Pump operating points", "no pumps")
    rows = math.ceil(len(pumps) / 2)
    figure = new_figure(0.9 + 2.7 * rows)
    axes = figure.subplots(rows, 2, squeeze=False, sharex=True, sharey=True).reshape(-1)
    t = hours(ds)
    keep = thinned(t.size, SCATTER_POINTS)
    column = {p: k for k, p in enumerate(names_of(ds, "pump"))}
    flow = np.asarray(ds["pump_flow"].values, dtype=float).reshape(t.size, -1)[keep]
    head = np.asarray(ds["pump_head"].values, dtype=float).reshape(t.size, -1)[keep]
    speed = np.asarray(ds["pump_speed"].values, dtype=float).reshape(t.size, -1)[keep]
    points = None
    for ax, pump in zip(axes, pumps, strict=False):  # a spare axes when odd
        model, k = models[pump], column[pump]
        running = speed[:, k] > 0.0
        top = max(math.sqrt(model.shutoff_head / -model.coefficients[2]), model.rated_flow)
        if running.any():
            top = max(top, float(np.max(flow[running, k])))
        q = np.linspace(0.0, 1.05 * top, 200)
        ax.plot(q * PER_HOUR, pump_head(model.coefficients, q), color="k", label="n = 1 (rated)")
        ran = np.unique(np.round(speed[running, k], 3))
        for n, style in ((ran.min(), "--"), (ran.max(), ":")) if ran.size else ():
            if abs(n - 1.0) > 1e-3:
                ax.plot(
                    q * PER_HOUR,
                    pump_head(model.coefficients, q, float(n)),
                    color="0.4",
                    linestyle=style,
                    label=f"n = {n:.2f}",
                )
        ax.plot(
            model.rated_flow * PER_HOUR, model.rated_head, "s", color="tab:red", label="rated point"
        )
        ax.axvline(
            model.max_flow * PER_HOUR, color="tab:orange", linestyle="-.", label="run-out (n = 1)"
        )
        if running.any():
            points = ax.scatter(
                flow[running, k] * PER_HOUR,
                head[running, k],
                c=t[keep][running],
                cmap="viridis",
                vmin=t[0],
                vmax=t[-1],
                s=9,
                zorder=3,
            )
        else:
            no_data(ax, "never ran")
        ax.set_ylim(bottom=0.0)
        ax.set_title(f"{pump} ({model.name})", fontsize="small")
        ax.grid(True, alpha=0.3)
        ax.legend(loc="upper right", fontsize="xx-small")
    for ax in axes[len(pumps) :]:
        ax.set_axis_off()
    for ax in axes[-2:]:
        ax.set_xlabel("flow (m³/h)")
    for ax in axes[::2]:
        ax.set_ylabel("head (m)")
    if points is not None:
        figure.colorbar(points, ax=list(axes), label="time (h)", shrink=0.9)
    figure.suptitle("Pump operating points on their head curves (while running)")
    return figure


def has_pump_curves(ds: xr.Dataset, scenario: Any | None) -> bool:
    """Whether the operating-point figure is drawn: pump models, and a pump that ran."""
    if scenario is None or "pump_speed" not in ds or ds.sizes.get("time", 0) == 0:
        return False
    models = pump_models(scenario)
    ran = np.asarray(ds["pump_speed"].values, dtype=float).reshape(ds.sizes["time"], -1) > 0.0
    return any(p in models and ran[:, k].any() for k, p in enumerate(names_of(ds, "pump")))


def figure_valves(ds: xr.Dataset) -> Any:
    """Effective valve openings (deg): a heat map over valve × time."""
    n = ds.sizes.get("valve", 0)
    figure, axes = figure_rows(height=max(3.0, 1.2 + 0.16 * n))
    heat_map(
        axes[0], ds, "valve_opening", "valve", "opening (deg)", cmap="Greens", vmin=0.0, vmax=90.0
    )
    axes[0].set_title("Valve openings (0 closed, 90 open)")
    time_axis(axes)
    return figure


__all__ = [
    "figure_pump_curves",
    "figure_pumps",
    "figure_valves",
    "has_pump_curves",
    "pump_head",
    "pump_models",
]
