"""``report.html``: the self-contained page of a run, its figures embedded, and the PNG files."""

from __future__ import annotations

import base64
import html
import io
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import xarray as xr

from floatdock.report._axes import DPI
from floatdock.report.catalogue import FIND, NEEDS_SCENARIO, figures_of
from floatdock.report.model import scenario_of
from floatdock.report.safety import safety_table_html
from floatdock.results import summary_text
from floatdock.status import RunStatus

STYLE = """
body { font-family: system-ui, sans-serif; margin: 2em auto; max-width: 1040px; color: #222; }
h1 { margin-bottom: 0.2em; }
.status { font-weight: bold; padding: 0.1em 0.5em; border-radius: 0.3em; color: white; }
.completed { background: #2e7d32; } .failed { background: #c62828; }
pre { background: #f5f5f5; padding: 0.8em; overflow-x: auto; font-size: 0.85em; }
figure { margin: 1.5em 0; } figure img { max-width: 100%; }
figcaption { color: #555; font-size: 0.9em; }
nav { font-size: 0.9em; columns: 2; } .note { color: #8a5a00; }
table.criteria { border-collapse: collapse; font-size: 0.9em; }
table.criteria td, table.criteria th { border: 1px solid #ccc; padding: 0.2em 0.6em; }
table.criteria td:nth-child(n+3) { text-align: right; font-variant-numeric: tabular-nums; }
tr.violated td:last-child { color: #c62828; font-weight: bold; }
tr.ok td:last-child { color: #2e7d32; }
"""


def png_bytes(figure: Any) -> bytes:
    """The figure as PNG bytes (at :data:`~floatdock.report._axes.DPI`)."""
    buffer = io.BytesIO()
    figure.savefig(buffer, format="png", dpi=DPI)
    return buffer.getvalue()


def write_report(
    ds: xr.Dataset,
    out_dir: str | Path,
    *,
    scenario: Any = FIND,
    plan_times: Sequence[float] | None = None,
) -> Path:
    """Write ``out_dir/report.html`` and its figures as PNG files in ``out_dir/figures/``.

    The HTML is self-contained (the figures embedded as base64 PNG data URIs): a header with
    the scenario name, the status, the message and :func:`floatdock.results.summary_text`,
    the table of the safety criteria when the run watched any, then the figures of
    :func:`figures_of` and the scenario file's text.

    Parameters
    ----------
    ds
        A results dataset (:func:`floatdock.results.results_dataset` or ``read_results``).
    out_dir
        The output directory; created if missing.
    scenario
        The run's ``Scenario`` for the figures drawn from the dock model (tanks per pump group
        and in plan, pump curves, GZ curves); by default read again from the file the dataset
        names (:func:`floatdock.report.model.scenario_of`); None leaves those figures out.
    plan_times
        Times (s) of the tanks' plan view; by default four, evenly spaced over the run.

    Returns
    -------
    pathlib.Path
        The path of ``report.html``.
    """
    if scenario is FIND:
        scenario = scenario_of(ds)
    out = Path(out_dir)
    figures_dir = out / "figures"
    figures_dir.mkdir(parents=True, exist_ok=True)
    a = ds.attrs
    name = str(a.get("scenario_name", "scenario"))
    status = str(a.get("status", "?"))
    completed = status == RunStatus.completed
    message = str(a.get("message", ""))
    figures = figures_of(ds, scenario, plan_times=plan_times)
    parts = [
        "<!DOCTYPE html>",
        '<html lang="en"><head><meta charset="utf-8">',
        f"<title>floatdock: {html.escape(name)}</title>",
        f"<style>{STYLE}</style></head><body>",
        f"<h1>{html.escape(name)}</h1>",
        f'<p>Status: <span class="status {"completed" if completed else "failed"}'
        f'">{html.escape(status)}</span>'
        + (f" &mdash; {html.escape(message)}" if message else "")
        + "</p>",
        f"<p>floatdock {html.escape(str(a.get('floatdock_version', '')))}, created "
        f"{html.escape(str(a.get('created', '')))}</p>",
        f"<pre>{html.escape(summary_text(ds))}</pre>",
    ]
    table = safety_table_html(ds)
    if table:
        parts += ["<h2>Criteria</h2>", table]
    if scenario is None:
        source = str(a.get("scenario_source", "")) or "(none)"
        parts.append(
            f'<p class="note">The scenario file {html.escape(source)} is not available or has '
            "changed since the run: the figures drawn from the dock model ("
            + ", ".join(NEEDS_SCENARIO)
            + ") are left out.</p>"
        )
    parts.append(
        "<nav><ul>"
        + "".join(
            f'<li><a href="#{stem}">{html.escape(caption)}</a></li>' for stem, caption, _ in figures
        )
        + "</ul></nav>"
    )
    for stem, caption, draw in figures:
        data = png_bytes(draw(ds))
        (figures_dir / f"{stem}.png").write_bytes(data)
        encoded = base64.b64encode(data).decode("ascii")
        parts.append(
            f'<figure id="{stem}"><img alt="{html.escape(caption)}" '
            f'src="data:image/png;base64,{encoded}">'
            f"<figcaption>{html.escape(caption)} (figures/{stem}.png)</figcaption></figure>"
        )
    text = str(a.get("scenario", ""))
    if text:
        parts.append(
            f"<details><summary>Scenario file</summary><pre>{html.escape(text)}</pre></details>"
        )
    parts.append("</body></html>")
    path = out / "report.html"
    path.write_text("\n".join(parts) + "\n", encoding="utf-8")
    return path


__all__ = ["png_bytes", "write_report"]
