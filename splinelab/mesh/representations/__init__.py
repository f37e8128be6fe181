"""Mesh representations with one query interface (see `base.Representation`).

=================  ============================================================
PolygonList        explicit polygons storing their corners' coordinates
FaceVertex         shared vertex list, face index lists, vertex -> face lists
EdgeList           vertex and edge lists, edge -> face pointers, faces as edge lists
VertexVertex       neighbour lists in rotation order; faces found by traversal
WingedEdge         per edge 2 vertices, 2 faces, 4 wing edges
RenderDynamic      face <-> vertex lists and edge -> (vertices, faces), no wings
HalfEdge           directed half-edges with origin, face and next
=================  ============================================================

``convert(rep, Target)`` converts any one into any other through the face-vertex `Mesh`.
"""

from .base import QUERIES, Representation, convert
from .edge_list import EdgeList
from .face_vertex import FaceVertex
from .half_edge import HalfEdge
from .polygon_list import PolygonList, renumber_by_first_appearance
from .render_dynamic import RenderDynamic
from .vertex_vertex import VertexVertex
from .winged_edge import WingedEdge

REPRESENTATIONS = (PolygonList, FaceVertex, EdgeList, VertexVertex, WingedEdge, RenderDynamic,
                   HalfEdge)

__all__ = ["Representation", "convert", "QUERIES", "REPRESENTATIONS", "PolygonList",
           "FaceVertex", "EdgeList", "VertexVertex", "WingedEdge", "RenderDynamic", "HalfEdge",
           "renumber_by_first_appearance"]

from .half_edge_ops import half_edge_collapse, half_edge_split  # noqa: E402

__all__ += ["half_edge_split", "half_edge_collapse"]
