"""The face-vertex Mesh: validation, edges, Euler characteristic, canonical form."""

import numpy as np
import pytest

from splinelab.mesh import Mesh

CUBE_V = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0, 0, 1], [1, 0, 1], [1, 1, 1], [0, 1, 1]]
CUBE_F = [(0, 3, 2, 1), (4, 5, 6, 7), (0, 1, 5, 4), (1, 2, 6, 5), (2, 3, 7, 6), (3, 0, 4, 7)]


def test_cube_counts_and_euler_characteristic():
    cube = Mesh(CUBE_V, CUBE_F)
    assert (cube.n_vertices, cube.n_edges, cube.n_faces) == (8, 12, 6)
    assert cube.euler_characteristic() == 2
    # every edge appears in exactly two faces
    counts = {}
    for f in cube.faces:
        for i in range(4):
            key = tuple(sorted((f[i], f[(i + 1) % 4])))
            counts[key] = counts.get(key, 0) + 1
    assert set(counts.values()) == {2}
    assert set(map(tuple, cube.edges.tolist())) == set(counts)
    assert cube.triangles().shape == (12, 3)


def test_canonical_form_ignores_face_order_and_rotation():
    a = Mesh(CUBE_V, CUBE_F)
    rotated = [f[1:] + f[:1] for f in reversed(CUBE_F)]
    b = Mesh(CUBE_V, rotated)
    assert a != b and a.canonical() == b.canonical()


def test_immutable_and_not_aliased():
    v = np.array(CUBE_V, dtype=float)
    m = Mesh(v, CUBE_F)
    v[0, 0] = 99
    assert m.vertices[0, 0] == 0
    with pytest.raises(ValueError):
        m.vertices[0, 0] = 1


@pytest.mark.parametrize(
    "faces, match",
    [([(0, 1)], "at least 3"), ([(0, 1, 1)], "repeats"), ([(0, 1, 9)], "vertex 9"),
     ([(0, 1, "a")], "integer"), ("abc", "sequence")],
)
def test_bad_faces(faces, match):
    with pytest.raises((ValueError, TypeError), match=match):
        Mesh(CUBE_V, faces)
