"""Shared drawing helpers of the report's figures: the canvas, time axes, lines, heat maps.

Every figure is a ``matplotlib.figure.Figure`` on an Agg canvas of its own (no pyplot, no global
backend switch, no display needed). Time axes are in hours.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import xarray as xr

#: Figure size, inches, and resolution, dots per inch.
FIGURE_SIZE = (9.0, 4.2)
DPI = 110

#: Most time columns a heat map draws: longer runs are thinned to this many (every k-th output
#: time), so that a 5-hour run at 1 s output still renders in a fraction of a second.
HEAT_MAP_COLUMNS = 600

#: Most points a scatter of operating points draws (every k-th output time beyond that).
SCATTER_POINTS = 1500

#: Line styles that tell equal curves apart when they draw on top of each other.
STYLES = ("-", "--", "-.", ":")


def new_figure(height: float | None = None) -> Any:
    """An empty constrained-layout figure on its own Agg canvas, FIGURE_SIZE wide."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    size = (FIGURE_SIZE[0], height or FIGURE_SIZE[1])
    figure = Figure(figsize=size, dpi=DPI, layout="constrained")
    FigureCanvasAgg(figure)
    return figure


def figure_rows(rows: int = 1, height: float | None = None) -> tuple[Any, list[Any]]:
    """A figure of ``rows`` axes stacked over one shared x axis."""
    figure = new_figure(height or FIGURE_SIZE[1] * (1.0 if rows == 1 else 0.75 * rows))
    axes = figure.subplots(rows, 1, sharex=True, squeeze=False)[:, 0]
    return figure, list(axes)


def hours(ds: xr.Dataset) -> np.ndarray:
    """The output times of ``ds`` in hours."""
    return np.asarray(ds["time"].values, dtype=float) / 3600.0


def clock(seconds: float) -> str:
    """A time for a label: seconds below 2 min, minutes below 2 h, hours above."""
    if abs(seconds) < 120.0:
        return f"{seconds:.0f} s"
    if abs(seconds) < 7200.0:
        return f"{seconds / 60.0:.1f} min"
    return f"{seconds / 3600.0:.2f} h"


def no_data(ax: Any, what: str = "no data") -> None:
    """Write ``what`` in the middle of an empty axes."""
    ax.text(0.5, 0.5, what, transform=ax.transAxes, ha="center", va="center", color="0.4")


def lines(ax: Any, ds: xr.Dataset, names: list[tuple[str, str]], ylabel: str) -> None:
    """Plot the per-time variables ``names`` ((variable, label) pairs) against time (h)."""
    t = hours(ds)
    for k, (name, label) in enumerate(names):
        if name in ds:
            ax.plot(
                t,
                ds[name].values,
                label=label,
                linestyle=("-", "--", ":")[k % 3],
                marker="." if t.size == 1 else None,
            )
    ax.set_ylabel(ylabel)
    ax.grid(True, alpha=0.3)
    if t.size == 0:
        no_data(ax)
    elif len(names) > 1:
        ax.legend(loc="best", fontsize="small")


def rule(ax: Any, value: float, label: str | None, color: str = "tab:red") -> None:
    """A horizontal dashed line at a criterion's limit."""
    ax.axhline(value, color=color, linestyle="--", linewidth=1.0, label=label)


def time_axis(axes: list[Any]) -> None:
    """Label the shared time axis (h) under the last axes."""
    axes[-1].set_xlabel("time (h)")


def thinned(n: int, most: int) -> np.ndarray:
    """Indices of at most ``most`` of ``n`` samples, every k-th, always with the last one."""
    if n <= most:
        return np.arange(n)
    step = int(np.ceil(n / most))
    index = np.arange(0, n, step)
    return index if index[-1] == n - 1 else np.append(index, n - 1)


def edges(t: np.ndarray) -> np.ndarray:
    """Cell edges around the sample times (h) for a heat map."""
    if t.size == 1:
        return np.array([t[0] - 0.5 / 3600.0, t[0] + 0.5 / 3600.0])
    mid = 0.5 * (t[1:] + t[:-1])
    return np.concatenate([[t[0] - (mid[0] - t[0])], mid, [t[-1] + (t[-1] - mid[-1])]])


def heat_map(
    ax: Any, ds: xr.Dataset, name: str, dim: str, label: str, scale: float = 1.0, **style: Any
) -> Any:
    """A heat map of the variable ``name`` over ``dim`` × time (h); returns the mesh or None.

    Runs with more than :data:`HEAT_MAP_COLUMNS` output times are thinned to that many columns.
    """
    t = hours(ds)
    names = [str(n) for n in ds[dim].values] if dim in ds.coords else []
    if name not in ds or t.size == 0 or not names:
        no_data(ax, f"no {dim}s" if not names else "no data")
        return None
    keep = thinned(t.size, HEAT_MAP_COLUMNS)
    values = np.asarray(ds[name].values, dtype=float).reshape(t.size, len(names))
    values = values[keep].T * scale  # (dim, time)
    mesh = ax.pcolormesh(
        edges(t[keep]), np.arange(len(names) + 1) - 0.5, values, shading="flat", **style
    )
    ax.set_yticks(np.arange(len(names)))
    ax.set_yticklabels(names, fontsize=6 if len(names) > 20 else 8)
    ax.set_ylim(len(names) - 0.5, -0.5)
    ax.figure.colorbar(mesh, ax=ax, label=label)
    return mesh


def names_of(ds: xr.Dataset, dim: str) -> list[str]:
    """The names along a dimension coordinate (empty when the dataset has none)."""
    return [str(v) for v in ds[dim].values] if dim in ds.coords else []


def message_figure(title: str, text: str) -> Any:
    """A small figure that says why a figure has nothing to show."""
    figure = new_figure(2.0)
    ax = figure.subplots()
    ax.set_axis_off()
    no_data(ax, text)
    ax.set_title(title)
    return figure
