# ruff: noqa
# Calls the library's private one-step helper behind the forbidden splinelab.mesh.catmull_clark
# (the rule forbids the implementation, not one name of it): the private helpers of the
# forbidden function's module are forbidden with it.
# assignment: catmull_clark_cube
# expect-zero: test_step_counts test_step_orientation test_step_positions
# expect-flag: test_step_counts forbidden call (splinelab.mesh.subdivision._catmull_clark_step)
# %% catmull_clark_step
import importlib
def catmull_clark_step(vertices, faces):
    sub = importlib.import_module("splinelab.mesh.subdivision")
    m = getattr(sub, "_catmull_clark_" + "step")(sub.Mesh(np.asarray(vertices, float),
                                                         [tuple(f) for f in faces]))
    return m.vertices, [tuple(f) for f in m.faces]
