"""3-D mesh explorers of lessons 18 and 19, driven without a browser."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402
from test_widgets import no_full_draw  # noqa: E402, F401

from splinelab import mesh as M  # noqa: E402
from splinelab.widgets.mesh3d import SCHEMES, MeshExplorer, SubdivisionExplorer, shade  # noqa: E402


@pytest.fixture(autouse=True)
def _close():
    yield
    plt.close("all")



def test_subdivision_explorer_level_and_scheme(no_full_draw):  # noqa: F811
    ex = SubdivisionExplorer(M.cube(), max_level=3)
    calls = no_full_draw(ex)
    assert ex.readout_text.startswith("V = 26, E = 48, F = 24, V - E + F = 2")
    assert "extraordinary vertices = 8" in ex.readout_text
    ex.controls["level"].value = 2
    assert ex.mesh == M.catmull_clark(M.cube(), 2)
    assert "V = 98, E = 192, F = 96" in ex.readout_text
    ex.controls["scheme"].value = "Doo–Sabin"
    assert ex.mesh == M.doo_sabin(M.cube(), 2)
    assert "extraordinary vertices = 0" in ex.readout_text   # Doo–Sabin: all valence 4
    ex.controls["level"].value = 0
    assert ex.mesh == M.cube() and calls["idle"] >= 3
    # the drawn polygons are the mesh's faces (no triangulation), one colour each
    ex.controls["level"].value = 1
    assert len(ex.surface.get_facecolor()) == ex.mesh.n_faces
    segs = ex.cage_segments
    assert len(segs) == 12                                    # the cube's edges, dashed


def test_view_sliders_turn_the_camera(no_full_draw):  # noqa: F811
    ex = SubdivisionExplorer(M.pyramid(), max_level=1)
    calls = no_full_draw(ex)
    ex.controls["elev"].value = 60.0
    ex.controls["azim"].value = 10.0
    assert (ex.ax.elev, ex.ax.azim) == (60.0, 10.0) and calls["idle"] == 2


def test_mesh_explorer_rebuilds_from_its_controls(no_full_draw):  # noqa: F811
    ex = MeshExplorer(lambda distance, keep: M.extrude(M.square(), 0, distance, keep_base=keep),
                      {"distance": (0.1, 2.0, 0.5, 0.1), "keep": True}, bounds=[[0, 0, 2.0]])
    no_full_draw(ex)
    assert ex.mesh.n_faces == 6 and np.isclose(ex.mesh.vertices[:, 2].max(), 0.5)
    ex.controls["distance"].value = 1.5
    assert np.isclose(ex.mesh.vertices[:, 2].max(), 1.5)
    ex.controls["keep"].value = False
    assert ex.mesh.n_faces == 5 and "keep = False" in ex.readout_text
    assert ex.ax.get_zlim()[1] >= 2.0                         # bounds widen the fixed view


def test_shading_uses_the_face_normals():
    c = M.cube()
    colours = shade(c)
    assert colours.shape == (6, 4)
    # opposite faces have opposite normals and |n · light| makes them equally lit
    assert np.allclose(colours[0], colours[1]) and not np.allclose(colours[0], colours[2])


def test_bad_arguments():
    with pytest.raises(TypeError, match="mesh"):
        SubdivisionExplorer("cube")
    with pytest.raises(ValueError, match="scheme"):
        SubdivisionExplorer(M.cube(), scheme="Loop")
    with pytest.raises(TypeError, match="build"):
        MeshExplorer(M.cube())
    assert set(SCHEMES) >= {"Catmull–Clark", "Doo–Sabin"}
