"""Polygon meshes: representations, queries, validation, modeling, subdivision, OBJ I/O."""

from .core import Mesh, edge_key, face_edges

__all__ = ["Mesh", "edge_key", "face_edges"]
