"""OBJ read/write: exact round trips, the OBJ reference forms, malformed files rejected with
the line number and the reason."""

from __future__ import annotations

import io

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from splinelab.mesh import Mesh
from splinelab.mesh.examples import box_cylinder, torus_grid
from splinelab.mesh.obj import dumps_obj, loads_obj, read_obj, write_obj

SQUARE = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"


@pytest.mark.parametrize("mesh", [box_cylinder(), torus_grid(5, 4)], ids=["box", "torus"])
def test_round_trip_through_a_file(tmp_path, mesh):
    path = tmp_path / "m.obj"
    write_obj(mesh, path)
    assert read_obj(path) == mesh
    buf = io.StringIO()
    write_obj(mesh, buf)
    assert read_obj(io.StringIO(buf.getvalue())) == mesh


@settings(max_examples=50, deadline=None)
@given(st.lists(st.tuples(*[st.floats(allow_nan=False, allow_infinity=False, width=64)] * 3),
                min_size=3, max_size=8, unique=True))
def test_coordinates_round_trip_bit_for_bit(points):
    mesh = Mesh(points, [(0, 1, 2)] + ([tuple(range(len(points)))] if len(points) > 3 else []))
    back = loads_obj(dumps_obj(mesh))
    assert back == mesh and back.vertices.tobytes() == mesh.vertices.tobytes()


def test_reference_forms_relative_indices_comments_and_continuations():
    text = ("# a square, written four ways\n" + SQUARE +
            "vt 0 0\nvn 0 0 1\ng sq\no thing\ns off\nusemtl red\n"
            "f 1/1/1 2//1 3/1 4  # trailing comment\n"
            "f -4 -2 \\\n  -1\n"
            "v 2 2 2 1.0\n")
    m = loads_obj(text)
    assert m.faces == ((0, 1, 2, 3), (0, 2, 3))
    assert np.array_equal(m.vertices[4], [2, 2, 2]) and m.n_vertices == 5


def test_two_dimensional_meshes_are_written_with_z_zero():
    m = Mesh([[0, 0], [1, 0], [0, 1]], [(0, 1, 2)])
    back = loads_obj(dumps_obj(m))
    assert np.array_equal(back.vertices, [[0, 0, 0], [1, 0, 0], [0, 1, 0]])


@pytest.mark.parametrize("text, line, reason", [
    (SQUARE + "f 1 2\n", 5, "at least 3 vertices"),
    (SQUARE + "f 1 2 9\n", 5, "vertex 9, but the file defines only 4"),
    (SQUARE + "f 1 2 0\n", 5, "index 0 is invalid"),
    (SQUARE + "f 1 2 x\n", 5, "not an integer"),
    (SQUARE + "f 1 -7 2\n", 5, "before the first vertex"),
    (SQUARE + "f 1 2 2\n", 5, "repeats a vertex"),
    ("v 0 0\n", 1, "3 coordinates"),
    ("v 0 0 0\nv 0 zero 1\n", 2, "'zero' is not a number"),
    ("v 0 0 nan\n", 1, "not finite"),
    ("# x\n\nv 0 0 0\nbogus 1 2\n", 4, "unknown statement 'bogus'"),
    ("# nothing here\n", 1, "no vertices"),
    (SQUARE + "f 1 \\\n 2\n", 5, "at least 3 vertices"),  # continued lines keep their start
])
def test_malformed_files_name_the_line_and_the_reason(text, line, reason):
    with pytest.raises(ValueError, match=f"line {line}: .*{reason}"):
        loads_obj(text)


def test_bad_arguments():
    with pytest.raises(TypeError, match="text"):
        loads_obj(b"v 0 0 0")
    with pytest.raises(TypeError, match="mesh"):
        dumps_obj("mesh")
    with pytest.raises(TypeError, match="path"):
        read_obj(42)
    with pytest.raises(ValueError, match="2-D or 3-D"):
        dumps_obj(Mesh(np.eye(4), [(0, 1, 2)]))
