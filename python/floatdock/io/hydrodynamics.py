"""The files of a hydrodynamic table: netCDF (``[hydrodynamics] source = "file"``) and TOML.

:func:`write_hydrodynamic_table` / :func:`read_hydrodynamic_table` (netCDF, written and read
with xarray, imported when called) and :func:`hydrodynamics_toml` (the inline
``[hydrodynamics]`` table of a model file). Computing a table (Capytaine) is
:mod:`floatdock.hydrodynamics`, which re-exports these. Matrices are about the body origin in
body axes, DOFs :data:`floatdock.dynamics.DOF_LABELS`; SI units.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from floatdock._core import HydrodynamicTable
from floatdock.dynamics import DOF_LABELS
from floatdock.errors import InputError


def write_hydrodynamic_table(
    table: HydrodynamicTable,
    path: str | Path,
    *,
    description: str = "",
    natural_frequencies: np.ndarray | None = None,
    frequency_methods: np.ndarray | None = None,
) -> Path:
    """Write a table to a netCDF file for ``[hydrodynamics] source = "file"``.

    Variables ``added_mass`` and ``damping`` with dimensions (draft, influenced_dof,
    radiating_dof); coordinate ``draft`` (m); DOFs named surge … yaw; attributes ``reference =
    "origin"``, ``source`` (the table's) and ``description``. Written with xarray (netCDF-4).
    Optionally, for a table made at each mode's natural frequency, ``natural_frequency``
    (draft, mode: heave, roll, pitch; rad/s) and ``frequency_method`` (the same shape, text),
    for the record only (the reader ignores them).

    Returns
    -------
    pathlib.Path
        The file written.
    """
    import xarray as xr

    dims = ("draft", "influenced_dof", "radiating_dof")
    coords = {
        "draft": ("draft", np.asarray(table.drafts, dtype=float), {"units": "m"}),
        "influenced_dof": list(DOF_LABELS),
        "radiating_dof": list(DOF_LABELS),
    }
    dataset = xr.Dataset(
        {
            "added_mass": (
                dims,
                np.asarray(table.added_mass_table),
                {"units": "kg, kg m, kg m2 (translation, coupling, rotation blocks)"},
            ),
            "damping": (
                dims,
                np.asarray(table.linear_damping_table),
                {"units": "N s/m, N s, N m s (translation, coupling, rotation blocks)"},
            ),
        },
        coords=coords,
        attrs={
            "title": "floatdock hydrodynamic table (docs/physics.md §2)",
            "reference": "origin",
            "axes": "body: x forward, y to port, z up; origin at the aft end, centreline, keel",
            "source": table.source,
            "description": description,
        },
    )
    if natural_frequencies is not None:
        dataset["natural_frequency"] = (
            ("draft", "mode"),
            np.asarray(natural_frequencies, dtype=float),
            {"units": "rad/s", "long_name": "natural frequency of each mode at that draught"},
        )
        dataset = dataset.assign_coords(mode=["heave", "roll", "pitch"])
    if frequency_methods is not None:
        dataset["frequency_method"] = (
            ("draft", "mode"),
            np.asarray(frequency_methods, dtype=str),
            {"long_name": "root: A(ω_n), B(ω_n); infinite (resonant): A∞, B at √(C/(M + A∞))"},
        )
    path = Path(path)
    dataset.to_netcdf(path)
    return path


def read_hydrodynamic_table(path: str | Path) -> tuple[np.ndarray, np.ndarray, np.ndarray, str]:
    """Read a file of :func:`write_hydrodynamic_table`.

    Returns drafts (n,) (m), added mass (n, 6, 6), damping (n, 6, 6) (zeros if the file has
    none) and the ``source`` attribute, unvalidated (the loader and ``HydrodynamicTable``
    validate). ValueError naming what is missing or of the wrong shape.
    """
    import xarray as xr

    with xr.open_dataset(Path(path)) as dataset:
        for name in ("added_mass", "draft"):
            if name not in dataset.variables:
                raise InputError(f"has no variable '{name}'; expected a floatdock table")
        reference = dataset.attrs.get("reference", "origin")
        if reference != "origin":
            raise InputError(f"reference = {reference!r}; expected 'origin'")
        order = {"influenced_dof": list(DOF_LABELS), "radiating_dof": list(DOF_LABELS)}

        def matrices(name: str) -> np.ndarray:
            data = dataset[name]
            if set(data.dims) != {"draft", "influenced_dof", "radiating_dof"}:
                raise InputError(
                    f"'{name}' has dimensions {data.dims}; expected (draft, influenced_dof, "
                    "radiating_dof)"
                )
            for dim, labels in order.items():
                if dim in data.coords and list(map(str, data[dim].values)) != labels:
                    data = data.sel({dim: labels})
            return np.asarray(
                data.transpose("draft", "influenced_dof", "radiating_dof").values, dtype=float
            )

        added_mass = matrices("added_mass")
        damping = matrices("damping") if "damping" in dataset.variables else None
        drafts = np.asarray(dataset["draft"].values, dtype=float)
        source = str(dataset.attrs.get("source", ""))
    if damping is None:
        damping = np.zeros_like(added_mass)
    if added_mass.shape[1:] != (6, 6) or damping.shape != added_mass.shape:
        raise InputError(
            f"added_mass {added_mass.shape}, damping {damping.shape}; expected (n, 6, 6) each"
        )
    return drafts, added_mass, damping, source


def hydrodynamics_toml(table: HydrodynamicTable, *, digits: int = 8) -> str:
    """The ``[hydrodynamics]`` table of a model file (``source = "table"``) holding ``table``.

    Append it to a dock file (or paste it in); numbers in SI with ``digits`` significant
    figures (equal entries round alike, so symmetric matrices stay symmetric). Damping is
    written only where it is not zero.
    """
    if not 1 <= digits <= 17:
        raise InputError(f"digits: {digits}; expected 1 to 17 significant figures")

    def number(x: float) -> str:
        return "0.0" if x == 0.0 else f"{x:.{digits - 1}e}"

    def matrix(m: np.ndarray) -> str:
        rows = ",\n".join("  [" + ", ".join(number(x) for x in row) + "]" for row in m)
        return "[\n" + rows + ",\n]"

    lines = [
        "[hydrodynamics]",
        'source = "table"',
        'reference = "origin"',
        f"# {table.source}",
        "# DOFs surge, sway, heave, roll, pitch, yaw; added mass kg, kg·m, kg·m²;",
        "# damping N·s/m, N·s, N·m·s; about the body origin, body axes.",
    ]
    for draft, a, b in zip(
        table.drafts, table.added_mass_table, table.linear_damping_table, strict=True
    ):
        lines += ["", "[[hydrodynamics.point]]", f"draft = {draft!r}"]
        lines.append(f"added_mass = {matrix(np.asarray(a))}")
        if np.any(np.asarray(b) != 0.0):
            lines.append(f"damping = {matrix(np.asarray(b))}")
    return "\n".join(lines) + "\n"


__all__ = ["hydrodynamics_toml", "read_hydrodynamic_table", "write_hydrodynamic_table"]
