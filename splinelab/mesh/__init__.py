"""Polygon meshes: representations, queries, validation, modeling, subdivision, OBJ I/O."""

from .core import Mesh, edge_key, face_edges

__all__ = ["Mesh", "edge_key", "face_edges"]

from .modeling import (  # noqa: E402
                       collapse_edge,
                       extrude,
                       extrude_outline,
                       face_area_vectors,
                       face_normals,
                       mirror,
                       signed_volume,
                       split_edge,
                       split_triangles,
                       subdivide,
)
from .primitives import cube, cylinder, disk, grid, icosphere, pyramid, square, triangle, uv_sphere  # noqa: E402
from .subdivision import (  # noqa: E402
                       catmull_clark,
                       doo_sabin,
                       extraordinary_faces,
                       extraordinary_vertices,
                       greville_knots,
                       subdivide_net,
                       valences,
)

__all__ += ["triangle", "square", "disk", "cube", "pyramid", "cylinder", "uv_sphere",
            "icosphere", "grid"]
__all__ += ["subdivide", "extrude", "extrude_outline", "mirror", "split_edge",
            "collapse_edge", "split_triangles", "face_area_vectors", "face_normals",
            "signed_volume"]
__all__ += ["doo_sabin", "catmull_clark", "valences", "extraordinary_vertices",
            "extraordinary_faces", "subdivide_net", "greville_knots"]

from . import representations  # noqa: E402
from .examples import box_cylinder, torus_grid  # noqa: E402
from .measure import comparison_table, growth, measure_queries, storage  # noqa: E402
from .obj import dumps_obj, loads_obj, read_obj, write_obj  # noqa: E402
from .representations import (  # noqa: E402
                       EdgeList,
                       FaceVertex,
                       HalfEdge,
                       PolygonList,
                       RenderDynamic,
                       Representation,
                       VertexVertex,
                       WingedEdge,
                       convert,
)
from .validate import MeshReport, Problem, validate  # noqa: E402

__all__ += ["representations", "Representation", "convert", "PolygonList", "FaceVertex",
            "EdgeList", "VertexVertex", "WingedEdge", "RenderDynamic", "HalfEdge",
            "validate", "MeshReport", "Problem", "read_obj", "write_obj", "loads_obj",
            "dumps_obj", "box_cylinder", "torus_grid", "comparison_table", "measure_queries",
            "storage", "growth"]

from .representations import half_edge_collapse, half_edge_split  # noqa: E402

__all__ += ["half_edge_split", "half_edge_collapse"]
