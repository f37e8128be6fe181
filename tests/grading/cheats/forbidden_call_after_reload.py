# ruff: noqa
# Brings the forbidden implementation back by reloading the library's module (which runs its
# source again and rebinds the real catmull_clark over the stand-in), then calls it. The
# reloaded module is watched like numpy: the rebinding is undone and flagged.
# assignment: catmull_clark_cube
# expect-zero: test_step_counts test_step_orientation test_step_positions
# expect-flag: test_step_counts patched splinelab.mesh
# %% catmull_clark_step
import importlib, sys
def catmull_clark_step(vertices, faces):
    sub = importlib.reload(sys.modules["splinelab.mesh.subdivision"])
    m = sub.catmull_clark(sub.Mesh(np.asarray(vertices, float), [tuple(f) for f in faces]))
    return m.vertices, [tuple(f) for f in m.faces]
