"""The Hull binding surface: builders, files, arrays, and every malformed-mesh error."""

from __future__ import annotations

import re
import struct
from pathlib import Path

import numpy as np
import pytest

import floatdock as fd


def test_box_properties_match_closed_form() -> None:
    hull = fd.Hull.box(150.0, 40.0, 4.5)
    assert hull.volume == pytest.approx(150 * 40 * 4.5, rel=1e-12)
    np.testing.assert_allclose(hull.centroid, [75.0, 0.0, 2.25], atol=1e-12)
    np.testing.assert_array_equal(hull.bounds, [[0, -20, 0], [150, 20, 4.5]])
    assert hull.vertices.shape == (8, 3)
    assert hull.triangles.shape == (12, 3)
    assert hull.triangles.dtype == np.int32
    assert "Hull.box" in repr(hull)


def test_vertex_view_is_read_only_and_keeps_the_hull_alive() -> None:
    vertices = fd.Hull.box(1.0, 1.0, 1.0).vertices  # the Hull itself is not kept by the caller
    assert not vertices.flags.writeable
    with pytest.raises(ValueError, match="read-only"):
        vertices[0, 0] = 5.0
    assert vertices.max() == 1.0


@pytest.mark.parametrize("bad", [0.0, -1.0, float("nan"), float("inf")])
def test_box_rejects_bad_dimensions(bad: float) -> None:
    with pytest.raises(fd.InputError, match="box breadth"):
        fd.Hull.box(10.0, bad, 2.0)


@pytest.mark.parametrize("extension", ["stl", "obj", "off", "ply", "gdf", "STL"])
def test_file_round_trip(tmp_path: Path, extension: str) -> None:
    hull = fd.Hull.box(150.0, 40.0, 4.5)
    path = tmp_path / f"box.{extension}"
    hull.to_file(path)
    read = fd.Hull.from_file(path)  # a CGAL path (reading, triangulation, self-intersection)
    assert read.volume == pytest.approx(hull.volume, rel=1e-6)  # binary STL is float32
    assert read.source == str(path)
    assert len(read.vertices) == 8


def test_from_file_accepts_str_and_path(tmp_path: Path) -> None:
    path = tmp_path / "box.off"
    fd.Hull.box(2.0, 2.0, 2.0).to_file(str(path))
    assert fd.Hull.from_file(str(path)).volume == pytest.approx(8.0)
    assert fd.Hull.from_file(path).volume == pytest.approx(8.0)


def test_quad_obj_is_triangulated(tmp_path: Path) -> None:
    path = tmp_path / "cube.obj"
    path.write_text(
        "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
        "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n"
    )
    hull = fd.Hull.from_file(path)
    assert len(hull.triangles) == 12
    assert hull.volume == pytest.approx(1.0, rel=1e-14)


def test_ascii_stl_with_repeated_vertices_is_merged(tmp_path: Path) -> None:
    hull = fd.Hull.box(3.0, 2.0, 1.0)
    lines = ["solid box"]
    for tri in hull.triangles:
        lines += ["facet normal 0 0 0", "outer loop"]
        lines += [f"vertex {x:.17g} {y:.17g} {z:.17g}" for x, y, z in hull.vertices[tri]]
        lines += ["endloop", "endfacet"]
    lines.append("endsolid box")
    path = tmp_path / "box.stl"
    path.write_text("\n".join(lines) + "\n")
    read = fd.Hull.from_file(path)
    assert len(read.vertices) == 8
    assert read.volume == pytest.approx(6.0, rel=1e-14)


# ---- malformed meshes: each a ValueError (MeshError) naming the problem, never a crash ----


def test_open_mesh(box_arrays) -> None:
    vertices, triangles = box_arrays
    with pytest.raises(ValueError, match="open surface"):
        fd.Hull(vertices, triangles[:-2])


def test_flipped_mesh(box_arrays) -> None:
    vertices, triangles = box_arrays
    with pytest.raises(ValueError, match=r"inward-oriented \(flipped\)"):
        fd.Hull(vertices, triangles[:, ::-1])


def test_one_flipped_triangle(box_arrays) -> None:
    vertices, triangles = box_arrays
    triangles[3] = triangles[3, ::-1]
    with pytest.raises(ValueError, match="inconsistently oriented"):
        fd.Hull(vertices, triangles)


def test_self_intersecting_mesh(box_arrays) -> None:
    vertices, triangles = box_arrays
    shifted = vertices + np.array([5.0, 1.0, 0.5])
    with pytest.raises(fd.MeshError, match="self-intersecting"):
        fd.Hull(np.vstack([vertices, shifted]), np.vstack([triangles, triangles + 8]))


def test_empty_mesh() -> None:
    with pytest.raises(ValueError, match="empty"):
        fd.Hull(np.zeros((0, 3)), np.zeros((0, 3), dtype=int))


def test_nan_vertex(box_arrays) -> None:
    vertices, triangles = box_arrays
    vertices[2, 2] = np.nan
    with pytest.raises(ValueError, match="vertex 2 has a non-finite coordinate"):
        fd.Hull(vertices, triangles)


def test_index_out_of_range(box_arrays) -> None:
    vertices, triangles = box_arrays
    triangles[0, 0] = 99
    with pytest.raises(ValueError, match="refers to vertex 99"):
        fd.Hull(vertices, triangles)
    triangles[0, 0] = -1
    with pytest.raises(ValueError, match="out of range"):
        fd.Hull(vertices, triangles)


def test_wrong_array_shapes(box_arrays) -> None:
    vertices, triangles = box_arrays
    with pytest.raises(ValueError, match=r"vertices must have shape \(n, 3\)"):
        fd.Hull(vertices[:, :2], triangles)
    with pytest.raises(ValueError, match=r"triangles must have shape \(m, 3\)"):
        fd.Hull(vertices, triangles.ravel())


def test_malformed_files_are_value_errors(tmp_path: Path) -> None:
    cases = {
        "garbage.obj": "v 0 0 zero\nf 1 2 3\n",
        "text.off": "this is not an OFF file\n",
        "short.gdf": "header\n1 9.81\n0 0\n3\n0 0 0 1 0 0\n",
        "nan.gdf": "header\n1 9.81\n0 0\n1\n0 0 0 1 0 0 1 1 0 nan 1 0\n",
    }
    for name, text in cases.items():
        path = tmp_path / name
        path.write_text(text)
        with pytest.raises(ValueError, match=re.escape(name)):
            fd.Hull.from_file(path)


def test_truncated_binary_stl(tmp_path: Path) -> None:
    path = tmp_path / "truncated.stl"
    # 80-byte header, a count of 12 facets, and the bytes of only one.
    path.write_bytes(b"\0" * 80 + struct.pack("<I", 12) + b"\0" * 50)
    with pytest.raises(ValueError, match=r"truncated\.stl"):
        fd.Hull.from_file(path)


def test_open_stl_file(tmp_path: Path) -> None:
    path = tmp_path / "open.stl"
    hull = fd.Hull.box(1.0, 1.0, 1.0)
    hull.to_file(path)
    data = path.read_bytes()
    count = struct.unpack("<I", data[80:84])[0]
    path.write_bytes(data[:80] + struct.pack("<I", count - 1) + data[84 : 84 + 50 * (count - 1)])
    with pytest.raises(fd.MeshError, match="open surface"):
        fd.Hull.from_file(path)


def test_missing_file_and_bad_extension(tmp_path: Path) -> None:
    with pytest.raises(FileNotFoundError, match=r"nothing\.stl"):
        fd.Hull.from_file(tmp_path / "nothing.stl")
    with pytest.raises(ValueError, match="unsupported extension 'iges'"):
        fd.Hull.from_file(tmp_path / "hull.iges")
    with pytest.raises(ValueError, match="unsupported extension"):
        fd.Hull.box(1, 1, 1).to_file(tmp_path / "hull.xyz")


def test_a_message_quoting_bytes_that_are_not_utf8(tmp_path: Path) -> None:
    """The engine quotes the offending token; bytes that are not UTF-8 come out escaped.

    A MeshError that names the file, not a UnicodeDecodeError that hides it.
    """
    path = tmp_path / "panel.gdf"
    path.write_bytes(b"header\n1 9.81\n0 0\n1\n0 0 \xff\xfe 0\n")
    with pytest.raises(fd.MeshError, match=r"panel\.gdf.*'\\xff\\xfe' is not a number"):
        fd.Hull.from_file(path)


def test_unwritable_path(tmp_path: Path) -> None:
    with pytest.raises(ValueError, match="cannot"):
        fd.Hull.box(1, 1, 1).to_file(tmp_path / "no" / "such" / "dir" / "hull.obj")


def test_error_hierarchy() -> None:
    assert issubclass(fd.MeshError, fd.InputError)
    assert issubclass(fd.InputError, ValueError)
