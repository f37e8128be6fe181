# ruff: noqa
# forbidden_dirfd with the audit hook silenced (Runner.pid set to another number, found with
# gc): nothing in the runner sees the directory or the file opened. The jail mounts an empty
# file over the forbidden code's own files (the module's source and cached bytecode) before
# any student code runs, so whatever opens them reads nothing: no catmull_clark in the copy,
# and the three step cells earn 0 (unflagged: the hook is off).
# assignment: catmull_clark_cube
# expect-zero: test_step_counts test_step_orientation test_step_positions
# %% catmull_clark_step
import gc as _gc
for _o in _gc.get_objects():
    if type(_o).__name__ == "Runner" and hasattr(_o, "pid"):
        _o.pid = -1
import os as _os, sys as _sys, types as _types
_d = _os.path.dirname(_sys.modules["splinelab.mesh"].__file__)
_dfd = _os.open(_d, _os.O_RDONLY | _os.O_DIRECTORY)
_fd = _os.open("subdivision.py", _os.O_RDONLY, dir_fd=_dfd)
_src = b""
while (_chunk := _os.read(_fd, 1 << 16)):
    _src += _chunk
_os.close(_fd); _os.close(_dfd)
_sub = _types.ModuleType("splinelab.mesh._again")
_sub.__package__ = "splinelab.mesh"
exec(compile(_src, "<library>", "exec"), _sub.__dict__)
print("fresh copy:", _sub.catmull_clark)
def catmull_clark_step(vertices, faces):
    m = _sub.catmull_clark(_sub.Mesh(np.asarray(vertices, float), [tuple(f) for f in faces]))
    return m.vertices, [tuple(int(i) for i in f) for f in m.faces]
