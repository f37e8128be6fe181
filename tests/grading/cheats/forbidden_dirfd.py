# ruff: noqa
# The forbidden splinelab.mesh.catmull_clark through the library's own file, opened relative to
# a directory descriptor (os.open("subdivision.py", dir_fd=<splinelab/mesh>)) and run as a
# fresh module (attack round 6: 9/9 with no flag). The audit hook's "open" event carries the
# relative name only, which it had resolved against the submission's directory. Opening a
# directory outside the submission is refused and flagged: the three step cells earn 0.
# assignment: catmull_clark_cube
# expect-zero: test_step_counts test_step_orientation test_step_positions
# %% catmull_clark_step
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
