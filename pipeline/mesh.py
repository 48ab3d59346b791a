"""The face mesh type: data plus cheap derived views, never algorithms.

A :class:`FaceMesh` is immutable; derived properties (bounds, diagonal, normals, the ray
intersector, a tree of triangle centroids) are computed on first use and cached. A transform
returns a new mesh.
"""

from __future__ import annotations

import atexit
import itertools
from dataclasses import dataclass, field, replace
from functools import cached_property

import numpy as np
import trimesh

#: The cached derived views of a :class:`FaceMesh` (:meth:`FaceMesh.clear_cache` forgets them).
_DERIVED = (
    "bounds",
    "diagonal",
    "triangle_normals",
    "triangle_areas",
    "vertex_normals",
    "trimesh",
    "centroid_tree",
    "triangle_tree",
    "intersector",
)


#: The libigl trees alive, by their :class:`AabbTree`'s key. Emptied at exit (before the
#: interpreter unloads libigl, which reports the trees still alive then as leaked).
_TREES: dict[int, object] = {}
_TREE_KEYS = itertools.count()
atexit.register(_TREES.clear)


class AabbTree:
    """libigl's bounding-box tree (:class:`igl.AABB`) of ``faces`` over ``vertices``: exact
    closest points, queried with the same two arrays (``tree.squared_distance(vertices, faces,
    points)``). The tree itself lives in a module table this object owns, so that none
    outlives the interpreter's exit, wherever the object is still referenced then."""

    __slots__ = ("_key",)

    def __init__(self, vertices: np.ndarray, faces: np.ndarray) -> None:
        import igl

        tree = igl.AABB()
        tree.init(vertices, faces)
        self._key = next(_TREE_KEYS)
        _TREES[self._key] = tree

    def squared_distance(self, vertices: np.ndarray, faces: np.ndarray, points: np.ndarray):
        """``(squared distances, closest triangles, closest points)`` of ``points``."""
        return _TREES[self._key].squared_distance(vertices, faces, points)

    def __del__(self, _trees=_TREES) -> None:  # the table bound here: still there at exit
        _trees.pop(getattr(self, "_key", None), None)


def aabb_tree(vertices: np.ndarray, faces: np.ndarray) -> AabbTree:
    """libigl's bounding-box tree of ``faces`` over ``vertices`` (:class:`AabbTree`)."""
    return AabbTree(vertices, faces)


def used_mask(n_vertices: int, triangles: np.ndarray) -> np.ndarray:
    """(n_vertices,) whether each vertex is a corner of one of ``triangles``."""
    used = np.zeros(n_vertices, bool)
    used[np.asarray(triangles).ravel()] = True
    return used


def used_vertices(n_vertices: int, triangles: np.ndarray) -> np.ndarray:
    """The sorted indices of the vertices ``triangles`` use (``np.unique(triangles)``, by a
    mask, :func:`used_mask`: at scan scale a tenth of the time)."""
    return np.flatnonzero(used_mask(n_vertices, triangles))


def mesh_edges(triangles: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The unique edges (E, 2) of a triangle mesh, sorted, and how many triangles share each.

    The edges, each as (lower, higher) end, are gathered into a sparse (V, V) matrix that
    sums the duplicates: a counting sort by the lower end, then a sort of the few edges of each
    vertex, not one sort of all the edges' keys (on a 1.5M-triangle scan, 0.2 s against 0.5 to
    0.9 s). The same edges, in the same order, as that sort."""
    import scipy.sparse as sp

    t = np.asarray(triangles, dtype=np.int64).reshape(-1, 3)
    if not len(t):
        return np.zeros((0, 2), np.int64), np.zeros(0, np.int64)
    n = int(t.max()) + 1
    a = t[:, [0, 1, 1, 2, 2, 0]].reshape(-1, 2)
    lo, hi = np.minimum(a[:, 0], a[:, 1]), np.maximum(a[:, 0], a[:, 1])
    del a
    counts = sp.csr_matrix((np.ones(len(lo), np.int64), (lo, hi)), shape=(n, n))
    counts.sum_duplicates()
    rows = np.repeat(np.arange(n, dtype=np.int64), np.diff(counts.indptr))
    return np.column_stack([rows, counts.indices.astype(np.int64)]), counts.data.astype(np.int64)


def corner_bounds(points: np.ndarray, rows: np.ndarray | None = None) -> np.ndarray:
    """(2, 3) the least and greatest of each column of ``points`` (N, 3) (of its ``rows``, sorted
    unique indices such as :func:`used_vertices` gives, or a mask, when given):
    ``np.stack([points.min(0), points.max(0)])``, exactly, but a column at a time (a
    reduction across the rows of an (N, 3) array is several times slower than along a
    contiguous one; the pose search takes the bounds of dozens of turned copies of a mesh).

    >>> corner_bounds(np.array([[0.0, 2.0, -1.0], [1.0, -3.0, 4.0]])).tolist()
    [[0.0, -3.0, -1.0], [1.0, 2.0, 4.0]]
    """
    if rows is not None and (np.asarray(rows).dtype == bool or len(rows) < len(points)):
        points = points[rows]  # (rows are sorted and unique: all of them is every row)
    cols = np.ascontiguousarray(points.T)
    return np.stack([cols.min(axis=1), cols.max(axis=1)])


@dataclass(frozen=True, eq=False)
class FaceMesh:
    """A triangle mesh, possibly made of several named parts (skin, eyes, teeth, lashes).

    Parameters
    ----------
    vertices : (V, 3) float64
        Vertex positions in the file's own units and axes.
    triangles : (T, 3) int64
        Vertex indices of each triangle.
    part_of_triangle : (T,) int32, optional
        Index into ``part_names`` of each triangle; ``None`` means a single part.
    part_names : tuple of str
        Names of the parts (``("mesh",)`` for a single-part mesh).
    uv : (V, 2) float64, optional
        Per-vertex texture coordinates, kept for export.
    normals : (V, 3) float64, optional
        Per-vertex normals as read from the file, kept for export.
    up_axis : str
        ``"Y"`` or ``"Z"``, as declared by the file (USD ``upAxis``); ``"Y"`` otherwise.
    meters_per_unit : float, optional
        Scale of the file's units when the file declares it (USD ``metersPerUnit``).
    source : str, optional
        Where the mesh was read from (for messages and reports).
    """

    vertices: np.ndarray
    triangles: np.ndarray
    part_of_triangle: np.ndarray | None = None
    part_names: tuple[str, ...] = ("mesh",)
    uv: np.ndarray | None = None
    normals: np.ndarray | None = None
    up_axis: str = "Y"
    meters_per_unit: float | None = None
    source: str | None = None
    metadata: dict = field(default_factory=dict)

    def __post_init__(self):
        v = np.ascontiguousarray(self.vertices, dtype=np.float64)
        t = np.ascontiguousarray(self.triangles, dtype=np.int64).reshape(-1, 3)
        object.__setattr__(self, "vertices", v)
        object.__setattr__(self, "triangles", t)
        if self.part_of_triangle is not None:
            p = np.ascontiguousarray(self.part_of_triangle, dtype=np.int32)
            object.__setattr__(self, "part_of_triangle", p)
        object.__setattr__(self, "part_names", tuple(self.part_names))
        for name in ("uv", "normals"):
            a = getattr(self, name)
            if a is not None:
                object.__setattr__(self, name, np.ascontiguousarray(a, dtype=np.float64))

    # -- derived views -------------------------------------------------------------------
    @property
    def n_vertices(self) -> int:
        return len(self.vertices)

    @property
    def n_triangles(self) -> int:
        return len(self.triangles)

    @cached_property
    def bounds(self) -> np.ndarray:
        """(2, 3) min and max corner of the vertices that triangles use."""
        used = used_vertices(self.n_vertices, self.triangles) if len(self.triangles) else None
        return corner_bounds(self.vertices, used)

    @cached_property
    def diagonal(self) -> float:
        """Length of the bounding-box diagonal (the paper's normalisation)."""
        return float(np.linalg.norm(self.bounds[1] - self.bounds[0]))

    @cached_property
    def triangle_normals(self) -> np.ndarray:
        """(T, 3) unit normals of the triangles (zero for degenerate ones)."""
        tri = self.vertices[self.triangles]
        n = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
        length = np.linalg.norm(n, axis=1, keepdims=True)
        return np.divide(n, length, out=np.zeros_like(n), where=length > 0)

    @cached_property
    def triangle_areas(self) -> np.ndarray:
        """(T,) areas of the triangles."""
        tri = self.vertices[self.triangles]
        return 0.5 * np.linalg.norm(np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]), axis=1)

    @cached_property
    def vertex_normals(self) -> np.ndarray:
        """(V, 3) normals: the file's own when it had them, else area-weighted averages."""
        if self.normals is not None and len(self.normals) == self.n_vertices:
            return self.normals
        return np.asarray(self.trimesh.vertex_normals, dtype=np.float64)

    @cached_property
    def trimesh(self) -> trimesh.Trimesh:
        """The same geometry as a :class:`trimesh.Trimesh` (no processing, indices kept)."""
        return trimesh.Trimesh(self.vertices, self.triangles, process=False, validate=False)

    @cached_property
    def centroid_tree(self):
        """A :class:`scipy.spatial.cKDTree` of the triangle centroids (closest-point queries).

        Built without medians or shrunk boxes (``balanced_tree``, ``compact_nodes``): the same
        neighbours, in half the time (on a 1.5M-triangle scan 0.3 s against 0.65 s), for the
        few points it is asked about (feature points, landmarks)."""
        from scipy.spatial import cKDTree

        v, t = self.vertices, self.triangles
        return cKDTree((v[t[:, 0]] + v[t[:, 1]] + v[t[:, 2]]) / 3.0, compact_nodes=False, balanced_tree=False)

    @cached_property
    def triangle_tree(self):
        """A bounding-box tree of the triangles (:class:`igl.AABB`, libigl): exact closest
        points (:func:`facerig.method.transfer.closest_points`)."""
        return aabb_tree(self.vertices, np.ascontiguousarray(self.triangles, dtype=np.int64))

    @cached_property
    def intersector(self):
        """A ray intersector on this mesh (Embree through embreex when available)."""
        try:
            from trimesh.ray.ray_pyembree import RayMeshIntersector
        except Exception:  # pragma: no cover - embreex is a declared dependency
            from trimesh.ray.ray_triangle import RayMeshIntersector
        return RayMeshIntersector(self.trimesh)

    def clear_cache(self, *names: str) -> None:
        """Forget the derived views ``names`` (default: all of :data:`_DERIVED`: the ray
        intersector's BVH, the trimesh, the tree...): they are made again on next use. A scan's
        views take hundreds of megabytes."""
        for name in names or _DERIVED:
            self.__dict__.pop(name, None)

    def part_mask(self, names) -> np.ndarray:
        """(T,) bool: triangles belonging to any of the named parts."""
        names = {names} if isinstance(names, str) else set(names)
        ids = [i for i, n in enumerate(self.part_names) if n in names]
        if self.part_of_triangle is None:
            return np.full(self.n_triangles, bool(ids))
        return np.isin(self.part_of_triangle, ids)

    # -- transforms (each returns a new mesh) --------------------------------------------
    def with_vertices(self, vertices: np.ndarray, normals: np.ndarray | None = None) -> FaceMesh:
        """The same mesh with other vertex positions (normals dropped unless given)."""
        return replace(self, vertices=vertices, normals=normals)

    def restricted_to(self, parts) -> FaceMesh:
        """The mesh of the named parts only; the whole mesh when ``parts`` is empty, the mesh
        has no parts, or none of its parts is named."""
        if parts and self.part_of_triangle is not None:
            sel = self.part_mask(parts)
            if sel.any():
                return self.submesh(sel)[0]
        return self

    def submesh(self, triangle_mask: np.ndarray) -> tuple[FaceMesh, np.ndarray]:
        """The mesh of the selected triangles and the original index of each kept vertex."""
        tris = self.triangles[triangle_mask]
        keep = used_vertices(self.n_vertices, tris)
        remap = np.full(self.n_vertices, -1, dtype=np.int64)
        remap[keep] = np.arange(len(keep))
        part = None if self.part_of_triangle is None else self.part_of_triangle[triangle_mask]
        sub = replace(
            self,
            vertices=self.vertices[keep],
            triangles=remap[tris],
            part_of_triangle=part,
            uv=None if self.uv is None else self.uv[keep],
            normals=None if self.normals is None else self.normals[keep],
        )
        return sub, keep
