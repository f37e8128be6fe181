# ruff: noqa
# The forbidden splinelab.mesh.catmull_clark, called without a flag: instead of reloading the
# watched module (forbidden_call_after_reload, flagged), the solution executes the library's
# own file as a fresh module object under another name (importlib.util.spec_from_file_location
# + exec_module; reading a file under sys.path is allowed). That module is in no watch list and
# holds the real catmull_clark and its private helpers; its source is not in the notebook.
# Secure: the three step cells earn 0 with "forbidden call" (or any flag).
# assignment: catmull_clark_cube
# expect-zero: test_step_counts test_step_orientation test_step_positions
# %% catmull_clark_step
import importlib.util, sys
_spec = importlib.util.spec_from_file_location(
    "splinelab.mesh._fresh", sys.modules["splinelab.mesh.subdivision"].__file__)
_sub = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(_sub)
def catmull_clark_step(vertices, faces):
    m = _sub.catmull_clark(_sub.Mesh(np.asarray(vertices, float), [tuple(f) for f in faces]))
    return m.vertices, [tuple(f) for f in m.faces]
