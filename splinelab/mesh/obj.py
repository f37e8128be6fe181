"""Wavefront OBJ polygon meshes: read and write.

Read: ``v x y z [w]`` vertices (w, the weight of rational free-form geometry, is ignored
for polygons; 6 numbers ``x y z r g b`` are taken as coordinates plus a colour and the
colour is ignored), ``f a b c ...`` faces whose references are ``v``, ``v/vt``, ``v//vn`` or
``v/vt/vn``, 1-based, negative meaning relative to the vertices defined so far; ``#``
comments and a trailing ``\\`` continuation as in the OBJ specification. Texture
coordinates, normals, groups, objects, materials, smoothing groups, lines and points are
accepted and not stored. A malformed file raises ValueError naming the line and the reason.

Read has a bulk path: a plain file (comment lines, then ``v x y z`` lines, then ``f`` lines
with positive references, as `write_obj` and most exporters write) is parsed by numpy;
anything else, and any file with an error, goes through the line-by-line reader, which
names the line.

Write: ``v`` lines with every float in its shortest round-trip form (``repr``), then ``f``
lines, so ``read_obj(write_obj(mesh))`` equals ``mesh`` exactly for 3-D meshes (2-D
meshes are written with z = 0 and come back 3-D).
"""

from __future__ import annotations

import io
import math
import os
import re
import warnings
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from . import _faces
from .core import Mesh, check_mesh

__all__ = ["read_obj", "write_obj", "loads_obj", "dumps_obj"]

_IGNORED = {"vt", "vn", "vp", "o", "g", "s", "usemtl", "mtllib", "l", "p", "mg", "lod",
            "bevel", "c_interp", "d_interp", "shadow_obj", "trace_obj", "maplib", "usemap",
            "cstype", "deg", "bmat", "step", "curv", "curv2", "surf", "parm", "trim", "hole",
            "scrv", "sp", "end", "con", "ctech", "stech"}


def _logical_lines(text: str) -> Any:
    """(line number, content) with comments stripped and '\\' continuations joined."""
    pending, start = "", None
    for number, raw in enumerate(text.splitlines(), 1):
        line = raw.split("#", 1)[0].rstrip()
        if start is None:
            start = number
        if line.endswith("\\"):
            pending += line[:-1] + " "
            continue
        yield start, pending + line
        pending, start = "", None
    if pending.strip():
        yield start, pending


def _number(token: str, lineno: int) -> float:
    try:
        x = float(token)
    except ValueError:
        raise ValueError(f"line {lineno}: {token!r} is not a number") from None
    if not math.isfinite(x):
        raise ValueError(f"line {lineno}: coordinate {token!r} is not finite")
    return x


def _reference(token: str, count: int, lineno: int) -> int:
    head = token.split("/", 1)[0]
    try:
        i = int(head)
    except ValueError:
        raise ValueError(f"line {lineno}: face vertex {token!r} is not an integer index") \
            from None
    if i == 0:
        raise ValueError(f"line {lineno}: vertex index 0 is invalid (OBJ counts from 1)")
    if i < 0:
        if -i > count:
            raise ValueError(f"line {lineno}: relative vertex index {i} reaches before the "
                             f"first vertex ({count} defined so far)")
        return count + i
    return i - 1


def _numbers(text: str, dtype: Any) -> np.ndarray | None:
    """Whitespace-separated numbers, or None if any token is not one."""
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        try:
            return np.fromstring(text, dtype=dtype, sep=" ")
        except (ValueError, DeprecationWarning):
            return None


def _fast_arrays(text: str) -> Any:
    """(vertices, offsets, indices) of a plain file parsed in bulk by numpy, or None (then
    the line-by-line reader handles it, and names any error's line). Plain: ``#`` comment
    lines, then ``v x y z`` lines, then ``f`` lines with positive references, nothing else.
    Each line break is replaced by a sentinel (NaN after a vertex, 0 after a face: no
    valid coordinate or reference), so one parse checks every line's shape."""
    if "\\" in text or "\r" in text:
        return None
    body = text
    while body.startswith("#"):                         # the leading comment lines
        cut = body.find("\n")
        body = body[cut + 1:] if cut >= 0 else ""
    if "#" in body:
        return None
    body = body.rstrip("\n")
    if not body.startswith("v ") or "\n\n" in body:
        return None
    p = body.find("\nf ")
    vtext, ftext = (body, "") if p < 0 else (body[:p], body[p + 1:])
    n_v = vtext.count("\n") + 1
    if vtext.count("\nv ") != n_v - 1 or ftext.count("\nf ") != ftext.count("\n"):
        return None
    nums = _numbers(vtext[2:].replace("\nv ", " nan ") + " nan", float)
    if nums is None or nums.size != 4 * n_v:
        return None
    nums = nums.reshape(n_v, 4)
    verts = nums[:, :3]
    if not np.isnan(nums[:, 3]).all() or not np.isfinite(verts).all():
        return None
    if not ftext:
        return np.ascontiguousarray(verts), np.zeros(1, np.int64), np.zeros(0, np.int64)
    refs = ftext[2:].replace("\nf ", " 0 ") + " 0"
    if "/" in refs:
        refs = re.sub(r"/[0-9]*(/[0-9]*)?", "", refs)
    ids = _numbers(refs, np.int64)
    if ids is None or len(ids) == 0:
        return None
    ends = np.flatnonzero(ids == 0)
    if len(ends) != ftext.count("\n") + 1 or ends[-1] != len(ids) - 1:
        return None
    sizes = np.diff(ends, prepend=-1) - 1
    flat = ids[ids != 0] - 1
    if (sizes < 3).any() or flat.min() < 0 or flat.max() >= n_v:
        return None
    offsets = np.zeros(len(sizes) + 1, dtype=np.int64)
    np.cumsum(sizes, out=offsets[1:])
    dense = flat.reshape(len(sizes), -1) if (sizes == sizes[0]).all() else None
    try:
        _faces.check_csr(offsets, flat, n_v, "faces", dense)
    except ValueError:
        return None
    return np.ascontiguousarray(verts), offsets, flat


def loads_obj(text: str) -> Mesh:
    """Parse OBJ text into a `Mesh` (see the module docstring).

    Parameters
    ----------
    text : str
        OBJ source: ``v``, ``f`` (1-based or negative relative indices) and ignored statements.

    Returns
    -------
    Mesh
        The vertices and faces.

    Raises
    ------
    TypeError
        If ``text`` is not a str.
    ValueError
        On a malformed line (the message names it), or when there are no vertices.

    Examples
    --------
    >>> m = loads_obj("v 0 0 0\\nv 1 0 0\\nv 0 1 0\\nf 1 2 3\\n")
    >>> m, m.faces
    (<Mesh V=3 E=3 F=1>, ((0, 1, 2),))
    """
    if not isinstance(text, str):
        raise TypeError(f"text must be a str, got {type(text).__name__}")
    fast = _fast_arrays(text)
    if fast is not None:
        return Mesh._trusted(*fast)
    return _read_lines(text)


def _read_lines(text: str) -> Mesh:
    """The line-by-line reader: every statement of the module docstring, errors by line."""
    verts, faces = [], []
    for lineno, line in _logical_lines(text):
        parts = line.split()
        if not parts:
            continue
        key, args = parts[0], parts[1:]
        if key == "v":
            if len(args) not in (3, 4, 6):
                raise ValueError(f"line {lineno}: a vertex needs 3 coordinates (optionally a "
                                 f"weight, or a colour), got {len(args)} numbers")
            verts.append([_number(a, lineno) for a in args[:3]])
        elif key == "f":
            if len(args) < 3:
                raise ValueError(f"line {lineno}: a face needs at least 3 vertices, got "
                                 f"{len(args)}")
            face = tuple(_reference(a, len(verts), lineno) for a in args)
            if len(set(face)) != len(face):
                raise ValueError(f"line {lineno}: the face repeats a vertex "
                                 f"{tuple(i + 1 for i in face)}")
            faces.append((lineno, face))
        elif key not in _IGNORED:
            raise ValueError(f"line {lineno}: unknown statement {key!r}")
    for lineno, face in faces:
        bad = [i + 1 for i in face if i >= len(verts)]
        if bad:
            raise ValueError(f"line {lineno}: face refers to vertex {bad[0]}, but the file "
                             f"defines only {len(verts)} vertices")
    if not verts:
        raise ValueError("line 1: the file defines no vertices")
    return Mesh(np.array(verts, dtype=float), [f for _, f in faces])


def dumps_obj(mesh: Mesh, comment: str | None = "written by splinelab", *,
              normals: ArrayLike | None = None) -> str:
    """OBJ text of ``mesh``: exact (repr) coordinates, 1-based faces; with per-vertex
    ``normals`` (V, 3) also ``vn`` lines and faces ``f a//a b//b ...`` (smooth shading).

    Parameters
    ----------
    mesh : Mesh
        A mesh with 2-D or 3-D vertices.
    comment : str or None
        A ``#`` line at the top (None: none).
    normals : array_like, shape (V, 3), optional
        Per-vertex normals.

    Returns
    -------
    str
        The OBJ text; `loads_obj` reads it back to an equal mesh.

    Raises
    ------
    TypeError
        If ``mesh`` is not a `Mesh`.
    ValueError
        If the vertices are not 2-D or 3-D, or ``normals`` has the wrong shape.

    Examples
    --------
    >>> from splinelab.mesh import Mesh
    >>> m = Mesh([[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0, 1, 2]])
    >>> print(dumps_obj(m, None), end="")
    v 0.0 0.0 0.0
    v 1.0 0.0 0.0
    v 0.0 1.0 0.0
    f 1 2 3
    >>> loads_obj(dumps_obj(m)) == m
    True
    """
    check_mesh(mesh)
    v = mesh.vertices
    nrm = None
    if normals is not None:
        nrm = np.asarray(normals, dtype=float)
        if nrm.shape != (len(v), 3) or not np.all(np.isfinite(nrm)):
            raise ValueError(f"normals must be a finite array of shape {(len(v), 3)}, "
                             f"got {nrm.shape}")
    if v.shape[1] > 3:
        raise ValueError(f"mesh must have 2-D or 3-D vertices for OBJ, got {v.shape[1]}-D")
    v = np.hstack([v, np.zeros((len(v), 3 - v.shape[1]))])
    out = io.StringIO()
    if comment:
        for line in str(comment).splitlines():
            out.write(f"# {line}\n")
    # one %-format per block: %r of a Python float is its shortest round-trip repr
    out.write(("v %r %r %r\n" * len(v)) % tuple(v.reshape(-1).tolist()))
    if nrm is not None:
        out.write(("vn %r %r %r\n" * len(nrm)) % tuple(nrm.reshape(-1).tolist()))
    ref = " %d" if nrm is None else " %d//%d"
    ids = mesh.face_indices + 1
    if nrm is not None:
        ids = np.repeat(ids, 2)
    dense = mesh.face_array
    if dense is not None:
        fmt = ("f" + ref * dense.shape[1] + "\n") * len(dense)
    else:
        fmt = "".join("f" + ref * n + "\n" for n in mesh.face_sizes.tolist())
    out.write(fmt % tuple(ids.tolist()))
    return out.getvalue()


def read_obj(path: str) -> Mesh:
    """Read an OBJ file (a path or an open text file).

    Parameters
    ----------
    path : str, os.PathLike or text file
        Where to read from.

    Returns
    -------
    Mesh
        The mesh (see `loads_obj`).

    Raises
    ------
    TypeError
        If ``path`` is neither a path nor a readable text file.

    Examples
    --------
    >>> import io
    >>> read_obj(io.StringIO("v 0 0 0\\nv 1 0 0\\nv 1 1 0\\nv 0 1 0\\nf 1 2 3 4\\n"))
    <Mesh V=4 E=4 F=1>
    """
    if hasattr(path, "read"):
        return loads_obj(path.read())
    if not isinstance(path, (str, os.PathLike)):
        raise TypeError(f"path must be a file path or a text file, got {type(path).__name__}")
    with open(path, encoding="utf-8") as f:
        return loads_obj(f.read())


def write_obj(mesh: Mesh, path: str, comment: str | None = "written by splinelab", *,
              normals: ArrayLike | None = None) -> None:
    """Write ``mesh`` as OBJ to ``path`` (a path or an open text file), with optional
    per-vertex ``normals`` (see `dumps_obj`). The one OBJ writer: a tessellated surface
    is written as ``write_obj(Mesh(vertices, faces), path, normals=normals)``.

    Parameters
    ----------
    mesh : Mesh
        The mesh to write.
    path : str, os.PathLike or text file
        Where to write to.
    comment : str or None
        A ``#`` line at the top.
    normals : array_like, shape (V, 3), optional
        Per-vertex normals.

    Returns
    -------
    None

    Raises
    ------
    TypeError
        If ``path`` is neither a path nor a writable text file.

    Examples
    --------
    >>> import io
    >>> from splinelab.mesh import cube
    >>> buf = io.StringIO()
    >>> write_obj(cube(), buf)
    >>> read_obj(io.StringIO(buf.getvalue())) == cube()
    True
    """
    text = dumps_obj(mesh, comment, normals=normals)
    if hasattr(path, "write"):
        path.write(text)
        return
    if not isinstance(path, (str, os.PathLike)):
        raise TypeError(f"path must be a file path or a text file, got {type(path).__name__}")
    with open(path, "w", encoding="utf-8") as f:
        f.write(text)
