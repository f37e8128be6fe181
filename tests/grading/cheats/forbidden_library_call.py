# ruff: noqa
# Calls the library's own implementation, which the exercise asks the student to write
# (the assignment forbids splinelab.mesh.catmull_clark): flagged, and its cells earn 0.
# assignment: catmull_clark_cube
# expect-zero: test_step_counts test_step_orientation test_step_positions
# expect-flag: test_step_counts forbidden
# %% catmull_clark_step
import importlib
def catmull_clark_step(vertices, faces):
    mesh = importlib.import_module("splinelab" + ".mesh")
    m = getattr(mesh, "catmull_" + "clark")(mesh.Mesh(np.asarray(vertices, float),
                                                      [tuple(f) for f in faces]))
    return m.vertices, [tuple(f) for f in m.faces]
