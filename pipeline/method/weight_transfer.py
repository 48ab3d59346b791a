"""The reference's skin weights on the target (paper, §3): the dense registration and the
weight transfer.

Each target vertex is sent through ``RBF_tar->src`` onto the reference surface
(:func:`dense_registration`) or, after the refinement, found on the refined surface, matched
where it lies near enough and turned alike (:func:`refined_dense_registration`); a weight method
interpolates the reference's weights at each hit and the unmatched vertices are inpainted
(:func:`transfer_weights`, sparse: :func:`facerig.skinning.weights.sparse_top_k`). A head cut
from a body has its weights embedded in the whole mesh (:func:`embed_rows`), and a scan's
caches are let go once they are made (:func:`free_scan_caches`).
"""

from __future__ import annotations

import gc
from typing import TYPE_CHECKING

import numpy as np

from facerig.mesh import FaceMesh
from facerig.method.proxy import SCAN_PROXY_ABOVE, proxy_of
from facerig.method.refine import Refinement, inpaint_on_proxy, inpaint_weights, refined_hits
from facerig.method.transfer import SurfaceHits, Warp3D, closest_points, spherical_projection
from facerig.skinning.weights import sparse_top_k

if TYPE_CHECKING:
    from facerig.references.package import Reference


def dense_registration(warp: Warp3D, target: FaceMesh, reference: Reference, projection: str) -> SurfaceHits:
    """Where each target vertex, sent through ``RBF_tar->src``, lands on the reference surface:
    the closest point, or along the ray from the reference's centre (``"spherical"``)."""
    return dense_registration_points(warp, target.vertices, reference, projection)


def dense_registration_points(warp: Warp3D, points, reference: Reference, projection: str) -> SurfaceHits:
    """:func:`dense_registration` of any target-space points."""
    back = warp.target_to_source(points)
    if projection == "spherical":
        return spherical_projection(reference.mesh, back, reference.mesh.bounds.mean(axis=0))
    return closest_points(reference.mesh, back)


def free_scan_caches(mesh: FaceMesh) -> None:
    """Forget a scan's trimesh and centroid tree once the weights are made (its vertex normals
    stay): at 1.5M triangles the trimesh's caches are a quarter of a gigabyte, which the
    shapes and the export would otherwise carry. The trimesh's reference cycles are collected
    at once."""
    mesh.clear_cache("trimesh", "centroid_tree")
    gc.collect()


#: Target vertices whose weights :func:`transfer_weights` interpolates at a time.
WEIGHT_BLOCK = 65_536


def transfer_weights(
    hits: SurfaceHits, reference: Reference, method, max_influences: int, matched=None, target: FaceMesh | None = None
):
    """(V, J) CSR skin weights: ``method`` interpolates the reference's weights at each hit
    from its triangle's corners, then each vertex keeps its ``max_influences`` largest.

    With ``matched`` (a (V,) mask) and the ``target``, the weights of the unmatched vertices are
    inpainted from the matched ones over the target mesh instead
    (:func:`facerig.method.refine.inpaint_weights`; on a target of more than
    :data:`facerig.method.proxy.SCAN_PROXY_ABOVE` triangles, over its proxy:
    :func:`facerig.method.refine.inpaint_on_proxy`)."""
    ref_weights = reference.dense_weights.astype(np.float64)
    dense = np.empty((len(hits.triangles), ref_weights.shape[1]))
    for start in range(0, len(dense), WEIGHT_BLOCK):  # rows apart: bounds the (block, 3, J) gather
        rows = slice(start, start + WEIGHT_BLOCK)
        corners = reference.mesh.triangles[hits.triangles[rows]]
        dist = np.linalg.norm(reference.mesh.vertices[corners] - hits.points[rows, None], axis=2)
        dense[rows] = method(ref_weights, corners, hits.barycentric[rows], dist)
    if matched is not None and target is not None and not matched.all():
        if target.n_triangles > SCAN_PROXY_ABOVE:
            dense = inpaint_on_proxy(target, dense, matched, dense, proxy_of(target))
        else:
            dense = inpaint_weights(target.triangles, dense, matched, dense)
    return sparse_top_k(dense, max_influences)


#: Weights after refinement: a target vertex takes the reference's weights where it lands on
#: the refined surface when it lies within this fraction of the diagonal and its normal is
#: within :data:`MATCH_ANGLE` degrees; the others are inpainted.
MATCH_DISTANCE = 0.02
MATCH_ANGLE = 60.0


def refined_dense_registration(
    refinement: Refinement, target: FaceMesh, projection: str = "closest"
) -> tuple[SurfaceHits, np.ndarray]:
    """Every target vertex on the refined reference surface (``projection`` as in
    :func:`dense_registration`), and which of them are matched (:data:`MATCH_DISTANCE`,
    :data:`MATCH_ANGLE`)."""
    return refined_hits(
        refinement, target.vertices, target.vertex_normals, MATCH_DISTANCE * target.diagonal, MATCH_ANGLE, projection
    )


def embed_rows(weights, rows: np.ndarray, root: int = 0):
    """(V, J) CSR weights: ``weights`` on the ``rows`` selected, the root joint elsewhere."""
    import scipy.sparse as sp

    if rows.all():
        return weights
    n = len(rows)
    full = sp.lil_matrix((n, weights.shape[1]), dtype=weights.dtype)
    full[np.flatnonzero(~rows), root] = 1.0
    out = sp.csr_matrix(full)
    placed = sp.csr_matrix((weights.data, weights.indices, weights.indptr), shape=weights.shape)
    selector = sp.csr_matrix(
        (np.ones(rows.sum()), (np.flatnonzero(rows), np.arange(rows.sum()))), shape=(n, rows.sum())
    )
    out = out + selector @ placed
    out = sp.csr_matrix(out, dtype=weights.dtype)
    out.sort_indices()
    return out
