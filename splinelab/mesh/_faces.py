"""Face storage of a `Mesh`: validated CSR arrays (offsets, corner vertices).

Face f is ``indices[offsets[f]:offsets[f + 1]]``, its corners in counter-clockwise order;
the flat ``indices`` array lists every corner of every face once ("compressed sparse rows",
the layout of Botsch et al., "Polygon Mesh Processing", 2010, ch. 2 for face-vertex
meshes). A pure triangle or quad mesh is in addition a dense (F, k) view of the same
``indices``. Validation is vectorized: sizes >= 3, indices in range, no face repeating a
vertex (sorted within each face, neighbours compared).
"""

from __future__ import annotations

from typing import Any

import numpy as np

INDEX = np.int64


def _readonly(a: np.ndarray) -> np.ndarray:
    a.setflags(write=False)
    return a


def _integer_array(arr: np.ndarray, name: str, where: Any) -> np.ndarray:
    """``arr`` as int64, TypeError naming the face (``where(k)``) of a non-integer entry."""
    if arr.dtype.kind in "iub":
        return arr.astype(INDEX, copy=False)
    if arr.dtype.kind != "f":
        raise TypeError(f"{name} must be a sequence of index sequences")
    bad = ~np.isfinite(arr) | (arr != np.round(arr)) if arr.size else np.zeros(0, bool)
    if bad.any():
        k = int(np.flatnonzero(bad.reshape(len(arr), -1).any(axis=1) if arr.ndim == 2
                               else bad)[0])
        raise TypeError(f"{name}[{where(k)}] must be a sequence of integer vertex indices")
    return arr.astype(INDEX)


def _dense(items: Any, name: str) -> Any:
    """A rectangular numeric (F, k) array of ``items`` or None (ragged or not numeric)."""
    if isinstance(items, np.ndarray):
        arr = items
    else:
        try:
            arr = np.asarray(items)
        except (ValueError, TypeError):
            return None
    if arr.dtype.kind not in "iubf" or arr.ndim != 2:
        return None
    return _integer_array(arr, name, lambda k: k)


def _ragged(items: Any, name: str) -> Any:
    """CSR of a ragged sequence, face by face (the slow path for mixed-size input)."""
    sizes, flat = [], []
    for f, face in enumerate(items):
        try:
            idx = [int(i) for i in face]
            if any(float(i) != int(i) for i in face):
                raise ValueError
        except (TypeError, ValueError, OverflowError) as exc:
            raise TypeError(f"{name}[{f}] must be a sequence of integer vertex indices") from exc
        sizes.append(len(idx))
        flat.extend(idx)
    offsets = np.zeros(len(sizes) + 1, dtype=INDEX)
    np.cumsum(sizes, out=offsets[1:])
    try:
        return offsets, np.array(flat, dtype=INDEX)
    except OverflowError:
        c = next(c for c, i in enumerate(flat) if not -2**63 <= i < 2**63)
        f = int(np.searchsorted(offsets, c, side="right") - 1)
        raise ValueError(f"{name}[{f}] refers to vertex {flat[c]}, which is out of "
                         "range") from None


def check_csr(offsets: np.ndarray, indices: np.ndarray, n_vertices: int, name: str,
              dense: np.ndarray | None = None) -> None:
    """ValueError naming the first bad face: fewer than 3 corners, a vertex out of range,
    a vertex repeated within the face."""
    if dense is not None:
        if dense.shape[1] < 3 and len(dense):
            raise ValueError(f"{name}[0] has {dense.shape[1]} vertices; a face needs at "
                             "least 3")
    else:
        sizes = np.diff(offsets)
        short = np.flatnonzero(sizes < 3)
        if len(short):
            f = int(short[0])
            raise ValueError(f"{name}[{f}] has {sizes[f]} vertices; a face needs at least 3")
    if len(indices) == 0:
        return
    if indices.min() < 0 or indices.max() >= n_vertices:
        out = (indices < 0) | (indices >= n_vertices)
        c = int(np.flatnonzero(out)[0])
        f = int(np.searchsorted(offsets, c, side="right") - 1)
        raise ValueError(f"{name}[{f}] refers to vertex {int(indices[c])}, but there are only "
                         f"{n_vertices} vertices")
    if dense is not None and dense.shape[1] <= 4:
        k = dense.shape[1]
        pairs = [(i, j) for i in range(k) for j in range(i + 1, k)]
        if not any(np.any(dense[:, i] == dense[:, j]) for i, j in pairs):
            return
        rep = np.zeros(len(dense), dtype=bool)
        for i, j in pairs:
            rep |= dense[:, i] == dense[:, j]
        faces_hit = np.flatnonzero(rep)
    elif dense is not None:
        s = np.sort(dense, axis=1)
        rep = (s[:, 1:] == s[:, :-1]).any(axis=1)
        faces_hit = np.flatnonzero(rep)
    else:
        owner = np.repeat(np.arange(len(sizes), dtype=INDEX), sizes)
        order = np.lexsort((indices, owner))
        so, si = owner[order], indices[order]
        dup = (so[1:] == so[:-1]) & (si[1:] == si[:-1])
        faces_hit = so[1:][dup]
    if len(faces_hit):
        f = int(faces_hit.min())
        face = tuple(indices[offsets[f]:offsets[f + 1]].tolist())
        raise ValueError(f"{name}[{f}] repeats a vertex: {face}")


def as_face_arrays(faces: Any, n_vertices: int, name: str = "faces") -> Any:
    """(offsets (F+1,), indices (C,), dense (F, k) or None), validated and read-only.

    ``faces`` is an (F, k) integer array, or a sequence of index sequences (ragged allowed).
    """
    if isinstance(faces, (str, bytes)):
        raise TypeError(f"{name} must be a sequence of index sequences")
    if not isinstance(faces, np.ndarray):
        try:
            faces = list(faces)
        except TypeError as exc:
            raise TypeError(f"{name} must be a sequence of index sequences") from exc
    dense = _dense(faces, name)
    if dense is not None:
        n, k = dense.shape
        if dense is faces or not dense.flags.owndata:
            dense = np.array(dense, dtype=INDEX, order="C")        # own copy
        else:
            dense = np.ascontiguousarray(dense, dtype=INDEX)       # already a fresh array
        offsets = np.arange(0, n * k + 1, k, dtype=INDEX) if k else np.zeros(n + 1, INDEX)
        indices = dense.reshape(-1)
        check_csr(offsets, indices, n_vertices, name, dense)
        return _readonly(offsets), _readonly(indices), _readonly(dense)
    elif isinstance(faces, np.ndarray) and faces.ndim != 1:
        raise TypeError(f"{name} must be an (F, k) integer array or a sequence of index "
                        f"sequences, got an array of shape {faces.shape}")
    else:
        if isinstance(faces, np.ndarray):
            faces = list(faces)
        if len(faces) == 0:
            offsets, indices = np.zeros(1, INDEX), np.zeros(0, INDEX)
        else:
            offsets, indices = _ragged(faces, name)
        check_csr(offsets, indices, n_vertices, name)
        dense = None
    return finish(offsets, indices)


def finish(offsets: np.ndarray, indices: np.ndarray) -> Any:
    """Read-only (offsets, indices, dense view or None) of already valid CSR arrays."""
    offsets = _readonly(np.asarray(offsets, dtype=INDEX))
    indices = _readonly(np.asarray(indices, dtype=INDEX))
    sizes = np.diff(offsets)
    dense = None
    if len(sizes) and sizes[0] == sizes[-1] and (sizes == sizes[0]).all():
        dense = _readonly(indices.reshape(len(sizes), int(sizes[0])))
    return offsets, indices, dense


def as_tuples(offsets: np.ndarray, indices: np.ndarray, dense: Any) -> tuple[Any, ...]:
    """The faces as a tuple of int tuples (the compatibility view)."""
    if dense is not None:
        return tuple(map(tuple, dense.tolist()))
    flat = indices.tolist()
    bounds = offsets.tolist()
    return tuple(tuple(flat[bounds[f]:bounds[f + 1]]) for f in range(len(bounds) - 1))


def next_corner(offsets: np.ndarray, dtype: Any = INDEX) -> np.ndarray:
    """(C,) index of the following corner in the same face (cyclically)."""
    n = int(offsets[-1])
    nxt = np.arange(1, n + 1, dtype=dtype)
    if len(offsets) > 1:
        nxt[offsets[1:] - 1] = offsets[:-1]
    return nxt


def prev_corner(offsets: np.ndarray) -> np.ndarray:
    """(C,) index of the preceding corner in the same face (cyclically)."""
    n = int(offsets[-1])
    prv = np.arange(-1, n - 1, dtype=INDEX)
    if len(offsets) > 1:
        prv[offsets[:-1]] = offsets[1:] - 1
    return prv


def corner_faces(offsets: np.ndarray) -> np.ndarray:
    """(C,) face of each corner (int32 when the face ids fit)."""
    sizes = np.diff(offsets)
    ids = np.int32 if len(sizes) < 2**31 - 1 else INDEX
    return np.repeat(np.arange(len(sizes), dtype=ids), sizes)


_CHUNK = 1 << 18


def gather(src: np.ndarray, index: np.ndarray, out: np.ndarray | None = None) -> np.ndarray:
    """``src[index]`` in chunks (numpy turns an int32 index into a full intp copy; chunks
    keep that temporary small on million-element meshes)."""
    if out is None:
        out = np.empty(index.shape, dtype=src.dtype)
    for lo in range(0, len(index), _CHUNK):
        np.take(src, index[lo:lo + _CHUNK], out=out[lo:lo + _CHUNK], mode="clip")
    return out


def scatter(dst: np.ndarray, index: np.ndarray, values: Any) -> None:
    """``dst[index] = values`` in chunks (see `gather`); ``values`` an array or a scalar."""
    scalar = np.ndim(values) == 0
    for lo in range(0, len(index), _CHUNK):
        dst[index[lo:lo + _CHUNK]] = values if scalar else values[lo:lo + _CHUNK]
