"""The [hydrodynamics] table of model files, its files and the rigid transformation.

References: hand-made matrices (the loader must return them as written, to rounding of the
TOML text: exact here, the numbers are short); the kinetic energy of a single added-mass term
at an offset point, expanded by hand (below); the error format of docs/models.md. Capytaine
itself is validated in tests/validation/test_capytaine.py.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import floatdock as fd
from floatdock.hydrodynamics import (
    hydrodynamics_toml,
    matrix_about_origin,
    read_hydrodynamic_table,
    write_hydrodynamic_table,
)
from floatdock.io import ModelError, load_dock
from floatdock.io.dock import DOCK_SCHEMA, HYDRODYNAMICS_TABLE

REPO = Path(__file__).resolve().parents[2]
# FD150 without its own [hydrodynamics] table (each test appends one).
DOCK_TEXT = (REPO / "data" / "docks" / "fd150.toml").read_text().split("\n[hydrodynamics]")[0]
DEPTH = 16.0  # FD150's wall top

DIAGONAL = [2.0e6, 8.0e6, 1.5e8, 9.0e9, 1.2e12, 3.0e11]


def matrix(scale: float = 1.0) -> list[list[float]]:
    """A symmetric 6×6 with couplings (heave–pitch, sway–roll), as TOML rows."""
    a = np.diag(DIAGONAL) * scale
    a[2, 4] = a[4, 2] = -1.1e10 * scale
    a[1, 3] = a[3, 1] = 2.5e7 * scale
    return a.tolist()


def rows(m: list[list[float]]) -> str:
    return "[" + ", ".join("[" + ", ".join(repr(x) for x in row) + "]" for row in m) + "]"


def point(draft: float, added_mass: str, damping: str | None = None) -> str:
    text = f"\n[[hydrodynamics.point]]\ndraft = {draft!r}\nadded_mass = {added_mass}\n"
    return text + (f"damping = {damping}\n" if damping is not None else "")


TABLE = (
    '\n[hydrodynamics]\nsource = "table"\n'
    + point(2.7, rows(matrix(1.0)), rows((np.eye(6) * 1e5).tolist()))
    + point(13.0, rows(matrix(2.0)))
)


def write(tmp_path: Path, extra: str, name: str = "dock.toml") -> Path:
    path = tmp_path / name
    path.write_text(DOCK_TEXT + extra)
    return path


def test_inline_table(tmp_path: Path) -> None:
    dock = load_dock(write(tmp_path, TABLE))
    table = dock.hydrodynamics
    assert isinstance(table, fd.hydrodynamics.HydrodynamicTable)
    assert table.drafts == [2.7, 13.0]
    np.testing.assert_array_equal(table.added_mass_table, [matrix(1.0), matrix(2.0)])
    np.testing.assert_array_equal(table.linear_damping_table[0], np.eye(6) * 1e5)
    np.testing.assert_array_equal(table.linear_damping_table[1], np.zeros((6, 6)))  # default
    # linear between the points (the engine's interpolation)
    np.testing.assert_allclose(table.added_mass(7.85), matrix(1.5), rtol=1e-12)
    assert "dock.toml: [hydrodynamics]" in table.source
    summary = dock.summary()
    assert summary["hydrodynamic_drafts_m"] == (2.7, 13.0, 2)
    assert "dock.toml" in summary["hydrodynamics"]


def test_diagonal_shorthand_and_units_of_draft(tmp_path: Path) -> None:
    text = '\n[hydrodynamics]\nsource = "table"\n' + point(2.7, repr(DIAGONAL)).replace(
        "draft = 2.7", 'draft = "270 cm"'
    )
    table = load_dock(write(tmp_path, text)).hydrodynamics
    assert table is not None
    assert table.drafts == [pytest.approx(2.7, rel=1e-15)]
    np.testing.assert_array_equal(table.added_mass_table[0], np.diag(DIAGONAL))


def test_no_table_or_estimate_is_none(tmp_path: Path) -> None:
    shipped = load_dock(REPO / "data" / "docks" / "fd150.toml").hydrodynamics
    assert shipped is not None and "capytaine" in shipped.source  # FD150 ships a table
    dock = load_dock(write(tmp_path, '\n[hydrodynamics]\nsource = "estimate"\n'))
    assert dock.hydrodynamics is None
    assert dock.summary()["hydrodynamics"].startswith("box estimate")


def test_matrix_about_origin_by_hand() -> None:
    """A single added-mass term a at a point P = (x, y, z) (body axes), moved to the origin.

    Heave at P: w_P = w − q x + p y (w × r, z component), so ½ a w_P² gives A33 = a,
    A35 = −a x, A34 = a y, A44 = a y², A45 = −a x y, A55 = a x². Surge at P: u_P = u + q z − r y
    gives A11 = a, A15 = a z, A16 = −a y, A55 = a z², A56 = −a y z, A66 = a y².
    """
    a, x, y, z = 3.0e7, 75.0, -2.0, 2.7
    heave = np.zeros((6, 6))
    heave[2, 2] = a
    expected = np.zeros((6, 6))
    expected[2, 2] = a
    expected[2, 4] = expected[4, 2] = -a * x
    expected[2, 3] = expected[3, 2] = a * y
    expected[3, 3] = a * y * y
    expected[3, 4] = expected[4, 3] = -a * x * y
    expected[4, 4] = a * x * x
    np.testing.assert_allclose(matrix_about_origin(heave, (x, y, z)), expected, rtol=1e-15)
    surge = np.zeros((6, 6))
    surge[0, 0] = a
    expected = np.zeros((6, 6))
    expected[0, 0] = a
    expected[0, 4] = expected[4, 0] = a * z
    expected[0, 5] = expected[5, 0] = -a * y
    expected[4, 4] = a * z * z
    expected[4, 5] = expected[5, 4] = -a * y * z
    expected[5, 5] = a * y * y
    np.testing.assert_allclose(matrix_about_origin(surge, (x, y, z)), expected, rtol=1e-15)
    with pytest.raises(ValueError, match="expected"):
        matrix_about_origin(np.zeros((5, 5)), (0.0, 0.0, 0.0))


def test_reference_point_is_moved_to_the_origin(tmp_path: Path) -> None:
    text = TABLE.replace('source = "table"\n', 'source = "table"\nreference = [75.0, 0, "2.7 m"]\n')
    table = load_dock(write(tmp_path, text)).hydrodynamics
    assert table is not None
    for k, scale in enumerate((1.0, 2.0)):
        moved = matrix_about_origin(np.array(matrix(scale)), (75.0, 0.0, 2.7))
        np.testing.assert_allclose(table.added_mass_table[k], moved, rtol=1e-14)
    np.testing.assert_allclose(
        table.linear_damping_table[0], matrix_about_origin(np.eye(6) * 1e5, (75, 0, 2.7))
    )


def test_netcdf_file_round_trip(tmp_path: Path) -> None:
    drafts = [2.7, 6.0, 8.4]
    a = np.array([np.array(matrix(1.0 + t)) for t in drafts])
    b = np.array([np.eye(6) * 1e4 * t for t in drafts])
    table = fd.hydrodynamics.HydrodynamicTable(drafts, a, b, source="hand-made")
    write_hydrodynamic_table(table, tmp_path / "fd150_hydrodynamics.nc", description="test")
    got = read_hydrodynamic_table(tmp_path / "fd150_hydrodynamics.nc")
    np.testing.assert_array_equal(got[0], drafts)
    np.testing.assert_array_equal(got[1], a)
    np.testing.assert_array_equal(got[2], b)
    assert got[3] == "hand-made"
    text = '\n[hydrodynamics]\nsource = "file"\nfile = "fd150_hydrodynamics.nc"\n'
    loaded = load_dock(write(tmp_path, text)).hydrodynamics
    assert loaded is not None
    assert loaded.drafts == drafts
    np.testing.assert_array_equal(loaded.added_mass_table, a)
    np.testing.assert_array_equal(loaded.linear_damping_table, b)
    assert "fd150_hydrodynamics.nc (hand-made)" in loaded.source


def test_netcdf_with_permuted_dofs(tmp_path: Path) -> None:
    """A file whose DOF coordinates are in another order is read by label."""
    import xarray as xr

    table = fd.hydrodynamics.HydrodynamicTable([3.0], np.array([matrix()]), np.zeros((1, 6, 6)))
    path = write_hydrodynamic_table(table, tmp_path / "t.nc")
    with xr.open_dataset(path) as dataset:
        permuted = dataset.load().isel(
            influenced_dof=[5, 4, 3, 2, 1, 0], radiating_dof=[2, 0, 1, 3, 5, 4]
        )
    permuted.to_netcdf(tmp_path / "p.nc")
    np.testing.assert_array_equal(read_hydrodynamic_table(tmp_path / "p.nc")[1][0], matrix())


def test_toml_writer_round_trip(tmp_path: Path) -> None:
    drafts = [2.7, 13.0]
    a = np.array([matrix(1.0 / 3.0), matrix(2.0 / 7.0)])  # numbers that need rounding
    b = np.array([np.zeros((6, 6)), np.eye(6) * 1.234567891e5])
    table = fd.hydrodynamics.HydrodynamicTable(drafts, a, b, source="capytaine, somewhere")
    text = hydrodynamics_toml(table)
    assert text.startswith('[hydrodynamics]\nsource = "table"\nreference = "origin"\n')
    assert text.count("damping =") == 1  # zero damping is left out
    loaded = load_dock(write(tmp_path, "\n" + text)).hydrodynamics
    assert loaded is not None
    assert loaded.drafts == drafts
    np.testing.assert_allclose(loaded.added_mass_table, a, rtol=5e-8)  # 8 significant figures
    np.testing.assert_allclose(loaded.linear_damping_table, b, rtol=5e-8)
    with pytest.raises(ValueError, match="digits"):
        hydrodynamics_toml(table, digits=0)


def _replace_entry(m: list[list[float]], i: int, j: int, value: object) -> str:
    text = [[repr(x) for x in row] for row in m]
    text[i][j] = value if isinstance(value, str) else repr(value)
    return "[" + ", ".join("[" + ", ".join(row) + "]" for row in text) + "]"


BAD = [
    # (replacement for the first point's added_mass, table label, key, phrase of the reason)
    (
        _replace_entry(matrix(), 0, 5, 2.0e7),
        "[[hydrodynamics.point]] #1",
        "added_mass",
        r"not symmetric: \(surge, yaw\) = 2e\+07 but \(yaw, surge\) = 0",
    ),
    (
        _replace_entry(matrix(), 2, 2, -1.0),
        "[[hydrodynamics.point]] #1",
        "added_mass",
        r"\(heave, heave\) = -1 < 0; expected a nonnegative diagonal",
    ),
    (
        _replace_entry(matrix(), 3, 3, "nan"),
        "[[hydrodynamics.point]] #1",
        "added_mass",
        r"\(roll, roll\) is nan; expected finite",
    ),
    (
        _replace_entry(matrix(), 1, 0, '"1e6 kg"'),
        "[[hydrodynamics.point]] #1",
        "added_mass",
        r"entry \(sway, surge\) = '1e6 kg' is not a number",
    ),
    (
        _replace_entry(matrix(), 1, 0, "true"),
        "[[hydrodynamics.point]] #1",
        "added_mass",
        r"is not a number",
    ),
    ("[[1.0, 2.0], [3.0]]", "[[hydrodynamics.point]] #1", "added_mass", r"has 2 elements"),
    (
        rows([row[:5] for row in matrix()]),
        "[[hydrodynamics.point]] #1",
        "added_mass",
        r"row 1 has 5 elements",
    ),
    (
        "[1.0, 2.0, 3.0, 4.0, 5.0, [6.0]]",
        "[[hydrodynamics.point]] #1",
        "added_mass",
        r"mixes numbers and rows",
    ),
    ('"big"', "[[hydrodynamics.point]] #1", "added_mass", r"is not an array"),
]


@pytest.mark.parametrize(("added_mass", "table", "key", "reason"), BAD)
def test_bad_matrices(tmp_path: Path, added_mass: str, table: str, key: str, reason: str) -> None:
    text = '\n[hydrodynamics]\nsource = "table"\n' + point(2.7, added_mass)
    path = write(tmp_path, text)
    with pytest.raises(ModelError, match=reason) as info:
        load_dock(path)
    error = info.value
    assert (error.file, error.table, error.key) == (str(path), table, key)
    assert str(error).startswith(f"{path}: {table} {key} = ")


@pytest.mark.parametrize(
    ("extra", "table", "key", "reason"),
    [
        (
            point(5.0, rows(matrix()), _replace_entry(np.eye(6).tolist(), 4, 4, -2.0)),
            "[[hydrodynamics.point]] #2",
            "damping",
            r"\(pitch, pitch\) = -2 < 0",
        ),
        (
            point(2.0, rows(matrix())),
            "[[hydrodynamics.point]] #2",
            "draft",
            r"is not above the previous point's \(2\.7 m\); expected strictly increasing",
        ),
        (
            point(17.0, rows(matrix())),
            "[[hydrodynamics.point]] #2",
            "draft",
            r"expected 0 < draft ≤ the hull's depth \(16 m\)",
        ),
        (
            point(-1.0, rows(matrix())),
            "[[hydrodynamics.point]] #2",
            "draft",
            r"expected a positive length",
        ),
        (
            "\n[[hydrodynamics.point]]\ndraft = 5.0\n",
            "[[hydrodynamics.point]] #2",
            "added_mass",
            r"missing; expected the added mass A\(T\)",
        ),
        (
            "\n[[hydrodynamics.point]]\ndraft = 5.0\nadded_mas = [1, 1, 1, 1, 1, 1]\n",
            "[[hydrodynamics.point]] #2",
            "added_mas",
            r'unknown key \(did you mean "added_mass"\?\)',
        ),
    ],
)
def test_bad_points(tmp_path: Path, extra: str, table: str, key: str, reason: str) -> None:
    text = '\n[hydrodynamics]\nsource = "table"\n' + point(2.7, rows(matrix())) + extra
    path = write(tmp_path, text)
    with pytest.raises(ModelError, match=reason) as info:
        load_dock(path)
    assert (info.value.table, info.value.key) == (table, key)


@pytest.mark.parametrize(
    ("text", "key", "reason"),
    [
        ('source = "tabel"\n', "source", r'not a valid choice \(did you mean "table"\?\)'),
        ('source = "table"\n', "point", r"missing; expected an array of tables"),
        (
            'source = "table"\nreference = "centre"\n' + point(2.7, rows(matrix())),
            "reference",
            r'expected "origin" or a point \[x, y, z\]',
        ),
        (
            'source = "table"\nreference = [1.0, 2.0]\n' + point(2.7, rows(matrix())),
            "reference",
            r"has 2 elements",
        ),
        ('source = "file"\nfile = "missing.nc"\n', "file", r"no such file"),
        (
            'source = "file"\nfile = "not_netcdf.nc"\n',
            "file",
            r"cannot read it as a hydrodynamic table",
        ),
        (
            'source = "estimate"\nfile = "x.nc"\n',
            "file",
            r'unknown key for source = "estimate" \(it belongs to source = "file"\)',
        ),
        (
            'source = "file"\nreference = "origin"\nfile = "x.nc"\n',
            "reference",
            r'unknown key for source = "file" \(it belongs to source = "table"\)',
        ),
    ],
)
def test_bad_tables(tmp_path: Path, text: str, key: str, reason: str) -> None:
    (tmp_path / "not_netcdf.nc").write_text("this is not netCDF\n")
    path = write(tmp_path, "\n[hydrodynamics]\n" + text)
    with pytest.raises(ModelError, match=reason) as info:
        load_dock(path)
    assert (info.value.table, info.value.key) == ("[hydrodynamics]", key)


def test_bad_file_contents(tmp_path: Path) -> None:
    """The file's matrices are checked like inline ones; the error names the file key."""
    a = np.array([matrix(), matrix()])
    table = fd.hydrodynamics.HydrodynamicTable([3.0, 4.0], a, np.zeros((2, 6, 6)))
    write_hydrodynamic_table(table, tmp_path / "deep.nc")
    import xarray as xr

    with xr.open_dataset(tmp_path / "deep.nc") as dataset:
        changed = dataset.load().assign_coords(draft=[3.0, 20.0])
    changed.to_netcdf(tmp_path / "too_deep.nc")
    path = write(tmp_path, '\n[hydrodynamics]\nsource = "file"\nfile = "too_deep.nc"\n')
    with pytest.raises(ModelError, match=r"file = \"too_deep.nc\": point #2 \(draft 20 m\)"):
        load_dock(path)


def test_schema_is_part_of_the_dock_schema() -> None:
    assert any(
        f.key == "hydrodynamics" and f.kind is HYDRODYNAMICS_TABLE for f in DOCK_SCHEMA.fields
    )
