"""Step 7c: a coarse proxy of a dense target, for the steps that need not see every vertex.

The expression shapes' Poisson solve (:mod:`facerig.method.shapes`) factorises a matrix of the
target's size, and its cost grows faster than the target. A scan of a million triangles does not
need it: expressions are smooth at the scale of a few millimetres. :func:`cluster_proxy` makes a
proxy of about :data:`PROXY_TRIANGLES` triangles by vertex clustering (Rossignac and Borrel
1993): the vertices of one cell of a regular grid, connected to each other inside the cell,
become one vertex at their mean, and the triangles that keep three distinct corners remain.
Clustering by connectivity inside a cell means that two sheets that only pass close to each
other (closed lips, an eyelid over the eye) stay apart, and clustering by part keeps the parts
(eyes, teeth) apart. It is linear in the target's size, and deterministic.

:func:`carry_to_full` brings per-vertex values of the proxy back to every vertex of the target:
each target vertex takes the barycentric interpolation of the values at its closest point on the
proxy triangles of its own part. What is carried should be smooth: the shapes carry only what
deformation transfer changes from the plain delta copy (computed on the proxy, both), and add it
to the delta copy made on every vertex of the target (:func:`facerig.method.shape_transfer.proxy_shapes`).
"""

from __future__ import annotations

import weakref
from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp
from scipy.sparse.csgraph import connected_components

from facerig.mesh import FaceMesh
from facerig.method.transfer import closest_points

#: The proxy's triangle count, about (vertex clustering lands within some 20 % of it).
PROXY_TRIANGLES = 40_000
#: Clustering on a grid of step ``h`` keeps about 1.4 times the triangles of a regular mesh of
#: edge ``h`` (measured on scans): the step is this much longer.
CELL_FACTOR = 1.18
#: Targets with more triangles than this get their shapes through a proxy (fewer: on the mesh).
PROXY_ABOVE = 150_000
#: Targets with more triangles than this are also posed, and their unmatched weights inpainted,
#: on the proxy (:func:`facerig.method.headpose.pose_mesh`, :func:`facerig.method.refine.inpaint_on_proxy`):
#: the pose search renders a view of every triangle dozens of times, and the inpainting's sparse
#: factorisation grows faster than the target (on a 1.5M-triangle scan it took minutes and
#: most of the memory).
SCAN_PROXY_ABOVE = 500_000


@dataclass(frozen=True, eq=False)
class Proxy:
    """A coarse copy of a mesh: ``mesh`` and, for each vertex of the full mesh, its proxy vertex."""

    mesh: FaceMesh
    cluster: np.ndarray


def vertex_parts(mesh: FaceMesh) -> np.ndarray:
    """(V,) the part of each vertex (that of the last triangle using it; 0 for unused ones)."""
    part = np.zeros(mesh.n_vertices, dtype=np.int64)
    if mesh.part_of_triangle is not None:
        part[mesh.triangles.ravel()] = np.repeat(mesh.part_of_triangle, 3)
    return part


def cell_size(mesh: FaceMesh, n_triangles: int) -> float:
    """The grid step at which clustering leaves about ``n_triangles`` triangles (a regular
    mesh of edge ``h`` has about 2 area / h^2 triangles; see :data:`CELL_FACTOR`)."""
    p = mesh.vertices[mesh.triangles]
    area = 0.5 * float(np.linalg.norm(np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]), axis=1).sum())
    return CELL_FACTOR * float(np.sqrt(2.0 * max(area, 1e-30) / max(int(n_triangles), 1)))


def cluster_proxy(mesh: FaceMesh, n_triangles: int = PROXY_TRIANGLES) -> Proxy:
    """A proxy of ``mesh`` with about ``n_triangles`` triangles (see the module notes)."""
    h = cell_size(mesh, n_triangles)
    cells = np.floor((mesh.vertices - mesh.vertices.min(axis=0)) / h).astype(np.int64)
    cell = _row_keys(np.column_stack([vertex_parts(mesh), cells]))
    # the vertices of a cell that are connected inside it
    e = np.concatenate([mesh.triangles[:, [0, 1]], mesh.triangles[:, [1, 2]], mesh.triangles[:, [2, 0]]])
    inside = e[cell[e[:, 0]] == cell[e[:, 1]]]
    n = mesh.n_vertices
    graph = sp.coo_matrix((np.ones(len(inside), np.int8), (inside[:, 0], inside[:, 1])), shape=(n, n))
    # components are numbered in the order of their first vertex (deterministic)
    k, cluster = connected_components(graph, directed=False)
    counts = np.bincount(cluster, minlength=k).astype(np.float64)
    verts = (
        np.column_stack([np.bincount(cluster, mesh.vertices[:, i], minlength=k) for i in range(3)]) / counts[:, None]
    )
    tris = cluster[mesh.triangles]
    keep = (tris[:, 0] != tris[:, 1]) & (tris[:, 1] != tris[:, 2]) & (tris[:, 2] != tris[:, 0])
    _, unique_rows = np.unique(_row_keys(np.sort(tris[keep], axis=1)), return_index=True)
    kept = np.flatnonzero(keep)[np.sort(unique_rows)]
    part = None if mesh.part_of_triangle is None else mesh.part_of_triangle[kept]
    proxy = FaceMesh(
        verts, tris[kept], part_of_triangle=part, part_names=mesh.part_names, up_axis=mesh.up_axis, source=mesh.source
    )
    return Proxy(proxy, cluster)


_PROXIES: weakref.WeakKeyDictionary[FaceMesh, dict] = weakref.WeakKeyDictionary()


def proxy_of(mesh: FaceMesh, n_triangles: int | None = None) -> Proxy:
    """:func:`cluster_proxy` of ``mesh`` (``n_triangles``: default :data:`PROXY_TRIANGLES`),
    made once per mesh object and size (the pose search, the weights and the shapes of one rig
    share it; it goes with the mesh)."""
    made = _PROXIES.setdefault(mesh, {})
    key = int(PROXY_TRIANGLES if n_triangles is None else n_triangles)
    if key not in made:
        made[key] = cluster_proxy(mesh, key)
    return made[key]


#: Target vertices carried per block (bounds the (S, block, 3, 3) corner values).
CARRY_BLOCK = 16_384


def _row_keys(rows: np.ndarray) -> np.ndarray:
    """One int64 per row of non-negative integers, equal for equal rows (a mixed radix)."""
    radix = [int(col.max(initial=0)) + 1 for col in rows.T]
    if np.prod([float(r) for r in radix]) > 2.0**62:
        return np.unique(rows, axis=0, return_inverse=True)[1].ravel()
    key = np.zeros(len(rows), dtype=np.int64)
    for col in rows.T:
        key = key * (int(col.max(initial=0)) + 1) + col
    return key


def carry_to_full(
    values: np.ndarray,
    proxy: Proxy,
    full: FaceMesh,
    block: int = CARRY_BLOCK,
    add_to: np.ndarray | None = None,
    only: np.ndarray | None = None,
    labels: tuple[np.ndarray, np.ndarray] | None = None,
) -> np.ndarray:
    """(..., V, C) per-vertex ``values`` (..., Vp, C) of the proxy, on every vertex of ``full``:
    interpolated at each vertex's closest point on the proxy triangles of its part (added to
    ``add_to``, in place, when given). With ``only`` (a (V,) mask), only those vertices are
    carried (the others stay zero, or as they are in ``add_to``). ``labels``, ``(per vertex of
    full, per proxy triangle)``, stand for the parts when given (the connected components, say)."""
    values = np.asarray(values)
    shape = (*values.shape[:-2], full.n_vertices, values.shape[-1])
    out = np.zeros(shape, dtype=values.dtype) if add_to is None else add_to
    vpart = vertex_parts(full) if labels is None else labels[0]
    pmesh = proxy.mesh
    tpart = pmesh.part_of_triangle if labels is None else labels[1]
    if only is not None:  # vertices of each label, without a pass over all of them per label
        rows_of = np.flatnonzero(only)
        order = np.argsort(vpart[rows_of], kind="stable")
        rows_of = rows_of[order]
        uniq, starts = np.unique(vpart[rows_of], return_index=True)
        groups = dict(zip(uniq.tolist(), np.split(rows_of, starts[1:])))
    flat = np.moveaxis(values, -2, 0).reshape(values.shape[-2], -1)  # (Vp, ...) for the products
    for p in np.unique(vpart) if only is None else groups:
        sel = np.flatnonzero(vpart == p) if only is None else groups[p]
        tri_mask = np.ones(pmesh.n_triangles, bool) if tpart is None else tpart == p
        if not tri_mask.any():
            out[..., sel, :] += values[..., proxy.cluster[sel], :]
            continue
        sub, keep = pmesh.submesh(tri_mask)
        for start in range(0, len(sel), block):  # exact closest points (libigl's AABB tree)
            rows = sel[start : start + block]
            hits = closest_points(sub, full.vertices[rows])
            got = _interpolated(flat, keep[sub.triangles[hits.triangles]], hits.barycentric, values)
            if rows[-1] - rows[0] + 1 == len(rows):  # consecutive rows (a part of one piece): no gather
                out[..., rows[0] : rows[-1] + 1, :] += got
            else:
                out[..., rows, :] += got
    return out


def barycentric_matrix(corners: np.ndarray, bary: np.ndarray, n_vertices: int, dtype=np.float64) -> sp.csr_matrix:
    """(N, V) sparse interpolation: row i holds the weights ``bary[i]`` (N, 3) at the vertices
    ``corners[i]`` (N, 3) of a mesh of ``n_vertices``; its product with per-vertex values (V, C)
    interpolates them without gathering (N, 3, C) corner values."""
    n = len(corners)
    data = np.asarray(bary, dtype=dtype).ravel()
    return sp.csr_matrix((data, np.asarray(corners).ravel(), np.arange(0, 3 * n + 1, 3)), (n, n_vertices))


def _interpolated(flat: np.ndarray, corners: np.ndarray, bary: np.ndarray, values: np.ndarray) -> np.ndarray:
    """(..., N, C) ``values`` (..., Vp, C) interpolated with weights ``bary`` (N, 3) at the proxy
    vertices ``corners`` (N, 3) (:func:`barycentric_matrix`), ``flat`` the values as one
    (Vp, ...) array."""
    n = len(corners)
    at = barycentric_matrix(corners, bary, values.shape[-2], values.dtype)
    got = (at @ flat).reshape(n, *values.shape[:-2], values.shape[-1])
    return np.moveaxis(got, 0, -2)
