"""The HTML summary report of a sweep: ``report.html`` with its figures, and the PNGs.

:func:`write_sweep_report` draws with matplotlib's Agg canvas (no pyplot, no display) and
writes a self-contained ``report.html`` (the PNGs embedded as base64 data URIs) and the same
PNGs in ``figures/``. Figures: the time histories of every case (midship draught, heel, trim);
the per-case summary (run time, max |heel|, max |trim|, max corner-draught difference) as bars;
with a pump-failure study, the de-ballasting time per case with the best helpers marked.
"""

from __future__ import annotations

import base64
import html
import io
import json
import math
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import xarray as xr

from floatdock.status import RunStatus

#: Figure width, inches, and resolution, dots per inch (as the run report).
FIGURE_WIDTH = 9.0
DPI = 110

#: Above this many cases the history figure has no legend (the table numbers the cases).
LEGEND_CASES = 16

_STYLE = """
body { font-family: system-ui, sans-serif; margin: 2em auto; max-width: 1100px; color: #222; }
table { border-collapse: collapse; font-size: 0.85em; margin: 1em 0; }
th, td { border: 1px solid #ccc; padding: 0.2em 0.5em; text-align: right; }
th { background: #f0f0f0; }
pre { background: #f5f5f5; padding: 0.8em; overflow-x: auto; font-size: 0.85em; }
figure { margin: 1.5em 0; } figure img { max-width: 100%; }
figcaption { color: #555; font-size: 0.9em; }
"""


def _figure(rows: int, height: float) -> tuple[Any, list[Any]]:
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    figure = Figure(figsize=(FIGURE_WIDTH, height), dpi=DPI, layout="constrained")
    FigureCanvasAgg(figure)
    axes = figure.subplots(rows, 1, sharex=True, squeeze=False)[:, 0]
    return figure, list(axes)


def _flat(ds: xr.Dataset, name: str) -> np.ndarray:
    """A variable with the sweep dimensions flattened to one case axis (sweep order)."""
    dims = json.loads(str(ds.attrs.get("sweep_dims", "[]")))
    variable = ds[name]
    other = [d for d in variable.dims if d not in dims]
    values = variable.transpose(*dims, *other).values
    count = math.prod(ds.sizes[d] for d in dims)
    return values.reshape((count, *values.shape[len(dims):]))


def figure_histories(ds: xr.Dataset) -> Any:
    """Midship draught, heel and trim over time, one line per case."""
    figure, axes = _figure(3, 7.5)
    hours = np.asarray(ds["time"].values, dtype=float) / 3600.0 if "time" in ds.coords else None
    labels = _flat(ds, "case_label")
    from matplotlib import colormaps

    colormap = colormaps["tab10" if len(labels) <= 10 else "tab20"]
    palette = [colormap(i) for i in range(colormap.N)]  # the qualitative map's colours
    for ax, (name, ylabel) in zip(
        axes,
        (
            ("dock_draft_mid", "draught mid (m)"),
            ("dock_heel", "heel (deg)"),
            ("dock_trim", "trim (deg)"),
        ),
        strict=True,
    ):
        ax.set_ylabel(ylabel)
        ax.grid(True, alpha=0.3)
        if hours is None or name not in ds:
            ax.text(0.5, 0.5, "not in the dataset", transform=ax.transAxes, ha="center")
            continue
        values = _flat(ds, name)
        for k in range(values.shape[0]):
            ax.plot(
                hours,
                values[k],
                lw=1.0,
                color=palette[k % len(palette)],
                linestyle=("-", "--", ":")[(k // len(palette)) % 3],
                label=f"{k + 1}: {labels[k]}",
            )
    axes[-1].set_xlabel("time (h)")
    if 0 < len(labels) <= LEGEND_CASES:
        axes[0].legend(fontsize=7, ncol=2, loc="upper right")
    return figure


def figure_summary(ds: xr.Dataset) -> Any:
    """Per case: run time, max |heel|, max |trim| and max corner-draught difference."""
    figure, axes = _figure(4, 8.0)
    numbers = np.arange(1, len(_flat(ds, "case_key")) + 1)
    status = _flat(ds, "status")
    colours = ["tab:blue" if s == RunStatus.completed else "tab:red" for s in status]
    for ax, (name, ylabel, scale) in zip(
        axes,
        (
            ("end_time", "run time (h)", 1.0 / 3600.0),
            ("max_abs_heel", "max |heel| (deg)", 1.0),
            ("max_abs_trim", "max |trim| (deg)", 1.0),
            ("max_corner_draft_difference", "max ΔT corners (m)", 1.0),
        ),
        strict=True,
    ):
        ax.bar(numbers, _flat(ds, name) * scale, color=colours)
        ax.set_ylabel(ylabel)
        ax.grid(True, axis="y", alpha=0.3)
    axes[-1].set_xlabel("case (red: not completed)")
    axes[-1].set_xticks(numbers)
    return figure


def figure_pump_failure(table: Any) -> Any:
    """De-ballasting time per pump-failure case; the best helper per failure hatched."""
    figure, (ax,) = _figure(1, 4.5)
    labels = [
        "no failure" if f == "none" else f"{f.split('.')[0]} failed" + (
            f", {h.split('.')[0]} helps" if h != "none" else ""
        )
        for f, h in zip(table.failed_pump, table.helper_pump, strict=True)
    ]
    times = np.asarray(table.deballast_time_h, dtype=float)
    colours = [
        "tab:gray" if f == "none" else "tab:red" if h == "none" else "tab:blue"
        for f, h in zip(table.failed_pump, table.helper_pump, strict=True)
    ]
    bars = ax.bar(np.arange(len(labels)), np.nan_to_num(times, nan=0.0), color=colours)
    for bar, best, time in zip(bars, table.best, times, strict=True):
        if best:
            bar.set_hatch("//")
            bar.set_edgecolor("black")
        if math.isnan(time):
            ax.text(bar.get_x() + bar.get_width() / 2, 0.05, "not\nreached", ha="center",
                    va="bottom", fontsize=7, color="tab:red")
    ax.set_xticks(np.arange(len(labels)), labels, rotation=45, ha="right", fontsize=8)
    ax.set_ylabel("de-ballasting time (h)")
    ax.grid(True, axis="y", alpha=0.3)
    ax.set_title("hatched: the best helper for the failure", fontsize=9)
    return figure


def _png(figure: Any) -> bytes:
    buffer = io.BytesIO()
    figure.savefig(buffer, format="png", dpi=DPI)
    return buffer.getvalue()


def _table_html(table: Any) -> str:
    return table.to_html(index=False, float_format=lambda v: f"{v:.4g}", na_rep="-", border=0)


def write_sweep_report(
    ds: xr.Dataset,
    table: Any,
    out_dir: str | Path,
    *,
    study: Any = None,
    study_text: str = "",
) -> Path:
    """Write ``out_dir/report.html`` and its figures as PNGs in ``out_dir/figures/``.

    Parameters
    ----------
    ds
        The combined sweep dataset (:func:`floatdock.sweep.combine.combine_cases`).
    table
        Its summary table (:func:`floatdock.sweep.combine.summary_table`).
    out_dir
        The sweep's output directory.
    study
        The pump-failure study's table (:func:`floatdock.studies.pump_failure_table`), if any.
    study_text
        Its text form with the ranking rule (:func:`floatdock.studies.format_pump_failure_table`).

    Returns
    -------
    pathlib.Path
        The path of ``report.html``.
    """
    out = Path(out_dir)
    figures_dir = out / "figures"
    figures_dir.mkdir(parents=True, exist_ok=True)
    a = ds.attrs
    name = str(a.get("sweep_name", "sweep"))
    statuses = table["status"].value_counts().to_dict()
    parts = [
        "<!DOCTYPE html>",
        '<html lang="en"><head><meta charset="utf-8">',
        f"<title>floatdock sweep: {html.escape(name)}</title>",
        f"<style>{_STYLE}</style></head><body>",
        f"<h1>Sweep {html.escape(name)}</h1>",
        f"<p>{html.escape(str(a.get('sweep_description', '')))}</p>",
        f"<p>{len(table)} cases over {html.escape(', '.join(json.loads(a['sweep_dims'])))} "
        f"on {html.escape(str(a.get('scenario_source', '')))}; status: "
        + html.escape(", ".join(f"{k} {v}" for k, v in statuses.items()))
        + f". floatdock {html.escape(str(a.get('floatdock_version', '')))}.</p>",
    ]
    figures: list[tuple[str, str, Callable[[Any], Any], Any]] = [
        ("histories", "Midship draught, heel and trim of every case", figure_histories, ds),
        ("summary", "Per case: run time and the largest heel, trim, corner ΔT", figure_summary, ds),
    ]
    if study is not None:
        figures.insert(
            0,
            ("pump_failure", "Pump-failure study: de-ballasting time", figure_pump_failure, study),
        )
        parts += [
            "<h2>Pump-failure study</h2>",
            _table_html(study),
            f"<pre>{html.escape(study_text)}</pre>",
        ]
    parts += ["<h2>Cases</h2>", _table_html(table)]
    for stem, caption, draw, data in figures:
        png = _png(draw(data))
        (figures_dir / f"{stem}.png").write_bytes(png)
        encoded = base64.b64encode(png).decode("ascii")
        parts.append(
            f'<figure id="{stem}"><img alt="{html.escape(caption)}" '
            f'src="data:image/png;base64,{encoded}">'
            f"<figcaption>{html.escape(caption)} (figures/{stem}.png)</figcaption></figure>"
        )
    parts.append(
        f"<details><summary>Sweep file</summary><pre>{html.escape(str(a.get('sweep', '')))}"
        "</pre></details>"
    )
    parts.append("</body></html>")
    path = out / "report.html"
    path.write_text("\n".join(parts) + "\n", encoding="utf-8")
    return path


__all__ = ["figure_histories", "figure_pump_failure", "figure_summary", "write_sweep_report"]
