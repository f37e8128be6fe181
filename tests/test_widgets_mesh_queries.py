"""QueryExplorer (lesson 17): its readout is the representation's own answer, clicks select,
drags move a vertex in the view plane only, switching schemes keeps the geometry."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

from types import SimpleNamespace  # noqa: E402

import numpy as np  # noqa: E402
import pytest  # noqa: E402

from splinelab.mesh.examples import box_cylinder  # noqa: E402
from splinelab.widgets.mesh import QueryExplorer, view_matrix  # noqa: E402


@pytest.fixture
def explorer():
    e = QueryExplorer(box_cylinder(), "half-edge")
    yield e
    e.close()


def test_view_matrix_is_orthonormal():
    P = view_matrix(30.0, 20.0)
    assert np.allclose(P @ P.T, np.eye(2))


def test_readout_shows_the_schemes_answers(explorer):
    e = explorer
    for name in e.classes:
        e.controls["representation"].value = name
        e.select("face", 3)
        fv = e.rep.face_vertices(3)
        assert f"face_vertices(3) = {fv}" in e.readout_text
        verts, edges, faces = e.highlighted()
        assert verts == list(fv) and faces == [3]
        assert sorted(e.rep.edge_key(x) for x in edges) == \
            sorted(tuple(sorted((fv[i], fv[(i + 1) % 3]))) for i in range(3))


def test_click_selects_the_vertex_and_drag_moves_it_in_the_view_plane(explorer):
    e = explorer
    e.fig.canvas.draw()
    x, y = e.ax.transData.transform(e.position("vertices", 8))
    e.on_press(SimpleNamespace(x=x, y=y, xdata=None, ydata=None, inaxes=e.ax, button=1))
    assert (e.kind, e.index) == ("vertex", 8) and "vertex_edges(8)" in e.readout_text
    before = e.rep.position(8)
    target = e.position("vertices", 8) + [0.2, -0.1]
    e.drag("vertices", 8, target)
    moved = e.rep.position(8) - before
    P = e.view
    assert np.allclose(P @ moved, [0.2, -0.1])                     # on screen: as dragged
    assert np.isclose(np.cross(P[0], P[1]) @ moved, 0.0)           # no motion in depth
    e.controls["representation"].value = "winged-edge"             # geometry kept
    assert np.allclose(e.rep.position(8), before + moved)


def test_bad_selection_is_refused(explorer):
    with pytest.raises(ValueError, match="index"):
        explorer.select("face", 16)
    with pytest.raises(ValueError, match="kind"):
        explorer.select("corner", 0)
    with pytest.raises(ValueError, match="representation"):
        QueryExplorer(box_cylinder(), "linked list")
