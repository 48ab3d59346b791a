"""Steps 6 and 7 — transfer: feature points by a 3D RBF, then dense registration and weights
(paper, §3).

The 3D landmark pairs define ``RBF_src->tar`` (and, inverted, ``RBF_tar->src``), a polyharmonic
spline (the 3D biharmonic kernel ``r`` with an affine part) learnt in each face's normalised
frame, so the spline does not care about the meshes' units. Every reference joint goes
through it; feature points are then snapped to the target surface.

Dense registration: each target vertex V goes through ``RBF_tar->src``; V' is projected onto the
reference surface (the paper's spherical projection along the ray from a face-centre point, or
the closest surface point), landing at a point P of a reference triangle. The weights of V are
interpolated from the three vertices of that triangle (barycentric by default, or inverse
distance), then pruned to the K largest and renormalised.
"""

from __future__ import annotations

import ctypes
import os
import weakref
from collections import deque
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass

import numpy as np
import trimesh
from scipy.interpolate import RBFInterpolator

from facerig.errors import InputError
from facerig.mesh import FaceMesh
from facerig.method.depth import DepthImage


@dataclass(frozen=True, eq=False)
class Warp3D:
    """The 3D RBF between two faces, in each mesh's own coordinates."""

    forward: RBFInterpolator  # normalised source -> normalised target
    inverse: RBFInterpolator
    src: DepthImage
    tgt: DepthImage

    @staticmethod
    def _to_norm(img: DepthImage, p_mesh: np.ndarray) -> np.ndarray:
        f = img.framing
        c = img.orientation.to_canonical(p_mesh)
        return (c - np.array([f.center[0], f.center[1], f.z_top])) / (2.0 * f.half_size)

    @staticmethod
    def _from_norm(img: DepthImage, n: np.ndarray) -> np.ndarray:
        f = img.framing
        c = n * (2.0 * f.half_size) + np.array([f.center[0], f.center[1], f.z_top])
        return img.orientation.from_canonical(c)

    def source_to_target(self, points: np.ndarray) -> np.ndarray:
        points = np.atleast_2d(points)
        return self._from_norm(self.tgt, self.forward(self._to_norm(self.src, points)))

    def target_to_source(self, points: np.ndarray) -> np.ndarray:
        points = np.atleast_2d(points)
        return self._from_norm(self.src, self.inverse(self._to_norm(self.tgt, points)))


def fit_warp_3d(
    source_3d: np.ndarray, target_3d: np.ndarray, src: DepthImage, tgt: DepthImage, smoothing: float = 1e-3
) -> Warp3D:
    """Learn ``RBF_src->tar`` and ``RBF_tar->src`` from 3D landmark pairs (mesh coordinates).

    Raises
    ------
    InputError
        With fewer than 5 landmark pairs (the spline's affine part needs 4).
    """
    ok = np.isfinite(source_3d).all(1) & np.isfinite(target_3d).all(1)
    s, t = source_3d[ok], target_3d[ok]
    if len(s) < 5:
        raise InputError(f"only {len(s)} landmark pairs were found: the faces could not be registered")
    sn, tn = Warp3D._to_norm(src, s), Warp3D._to_norm(tgt, t)
    # drop exact duplicates, which make the spline singular
    _, u = np.unique(np.round(np.hstack([sn, tn]), 9), axis=0, return_index=True)
    u = np.sort(u)
    sn, tn = sn[u], tn[u]
    fwd = RBFInterpolator(sn, tn, kernel="linear", degree=1, smoothing=smoothing)
    inv = RBFInterpolator(tn, sn, kernel="linear", degree=1, smoothing=smoothing)
    return Warp3D(fwd, inv, src, tgt)


@dataclass(frozen=True, eq=False)
class SurfaceHits:
    """Where points landed on a mesh: the point, its triangle and barycentric coordinates."""

    points: np.ndarray
    triangles: np.ndarray
    barycentric: np.ndarray
    distance: np.ndarray


#: Points per block of the closest-point query (its candidates' memory is bounded by this).
CLOSEST_POINT_BLOCK = 32_768


def closest_points(
    mesh: FaceMesh, points: np.ndarray, candidates: int | None = None, block: int = CLOSEST_POINT_BLOCK
) -> SurfaceHits:
    """Closest surface point of each point.

    By default the exact closest point of the whole mesh, found in a bounding-box tree of its
    triangles (libigl's AABB, :attr:`facerig.mesh.FaceMesh.triangle_tree`, made once per mesh),
    ``block`` points at a time. Given ``candidates``, the closest among that many triangles
    whose centroids are nearest (a cKDTree), the exact point-triangle closest point computed
    for each candidate, vectorised, the blocks on :func:`block_threads` threads. Either way
    the answer does not depend on ``block``.
    """
    points = np.asarray(points, dtype=np.float64)
    if candidates is None:
        finite_points(points)
        tree = mesh.triangle_tree
        return joined_hits(
            [_exact_block(mesh, tree, points[i : i + block]) for i in range(0, max(len(points), 1), block)]
        )
    _ = mesh.centroid_tree  # built once, before the blocks share it
    block = shared_block(block)
    parts = in_blocks(lambda i: _closest_block(mesh, points[i : i + block], candidates), len(points), block)
    return joined_hits(parts)


#: Triangles a block of :func:`longest_edge` reads at a time.
FEW_BLOCK = 262144

_LONGEST_EDGE: weakref.WeakKeyDictionary[FaceMesh, float] = weakref.WeakKeyDictionary()


def longest_edges(vertices: np.ndarray, triangles: np.ndarray) -> np.ndarray:
    """(T,) the length of each triangle's longest edge."""
    corners = vertices[triangles]
    return np.linalg.norm(corners - np.roll(corners, 1, axis=1), axis=2).max(axis=1)


def longest_edge(mesh: FaceMesh) -> float:
    """The longest edge of ``mesh`` (:func:`longest_edges`, :data:`FEW_BLOCK` triangles at a
    time), measured once per mesh object (every later query of it reuses it)."""
    known = _LONGEST_EDGE.get(mesh)
    if known is None:
        t = mesh.triangles
        blocks = (longest_edges(mesh.vertices, t[i : i + FEW_BLOCK]) for i in range(0, len(t), FEW_BLOCK))
        known = max((float(b.max()) for b in blocks), default=0.0)
        _LONGEST_EDGE[mesh] = known
    return known


def closest_points_few(mesh: FaceMesh, points: np.ndarray) -> np.ndarray:
    """``closest_points(mesh, points).points`` for a few points without a tree of the whole
    mesh (a scan's bounding-box tree costs a second and a quarter of a gigabyte at 1.5M
    triangles): each point's closest surface point lies no farther than its nearest vertex, so
    its triangle has a corner within that distance plus its own longest edge; libigl's tree of
    those triangles alone gives the same point. The triangles measured are those with a corner
    within that distance plus the mesh's longest edge (:func:`longest_edge`, once per mesh),
    which hold all of them: on a 1.5M-triangle scan 0.4 s a call becomes 0.05 s after the
    first, the same triangles."""
    points = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    finite_points(points)
    reach = longest_edge(mesh)
    t = mesh.triangles
    out = np.empty_like(points)
    for k, p in enumerate(points):
        distance = np.linalg.norm(mesh.vertices - p, axis=1)
        nearest = distance.min()
        near = distance <= nearest + reach
        rows = np.flatnonzero(near[t[:, 0]] | near[t[:, 1]] | near[t[:, 2]])
        rows = rows[distance[t[rows]].min(axis=1) <= nearest + longest_edges(mesh.vertices, t[rows])]
        out[k] = closest_points(FaceMesh(mesh.vertices, t[rows]), p.reshape(1, 3)).points[0]
    return out


def finite_points(points: np.ndarray) -> None:
    """Raise ValueError when ``points`` hold a NaN or an infinity (the AABB tree's answer for
    one would be no triangle at all; the centroids' cKDTree refused them so)."""
    if not np.isfinite(points).all():
        raise ValueError("closest points of non-finite points: check for nan or inf values")


def _exact_block(mesh: FaceMesh, tree, points: np.ndarray) -> SurfaceHits:
    """:func:`closest_points` of one block, exact (libigl's AABB tree ``tree`` of ``mesh``)."""
    if not len(points):
        return SurfaceHits(np.zeros((0, 3)), np.zeros(0, np.int64), np.zeros((0, 3)), np.zeros(0))
    _, tri, p = tree.squared_distance(mesh.vertices, mesh.triangles, np.ascontiguousarray(points))
    bary = trimesh.triangles.points_to_barycentric(mesh.vertices[mesh.triangles[tri]], p)
    return SurfaceHits(p, tri, _clean_bary(bary), np.linalg.norm(p - points, axis=1))


def joined_hits(parts: list[SurfaceHits]) -> SurfaceHits:
    """The hits of consecutive blocks of points as one."""
    fields = ("points", "triangles", "barycentric", "distance")
    if len(parts) == 1:
        return parts[0]
    return SurfaceHits(*(np.concatenate([getattr(p, f) for p in parts]) for f in fields))


#: Threads the blocks of a closest-point query run on (:func:`in_blocks`): numpy's array
#: arithmetic and cKDTree's queries release the GIL, so two blocks run at once on two cores.
BLOCK_THREADS = 2


def block_threads() -> int:
    """How many threads :func:`in_blocks` uses: :data:`BLOCK_THREADS`, at most the cores
    this process may run on."""
    try:
        cores = len(os.sched_getaffinity(0))
    except AttributeError:  # not on Linux
        cores = os.cpu_count() or 1
    return max(1, min(BLOCK_THREADS, cores))


def shared_block(block: int) -> int:
    """``block`` split between the :func:`block_threads` threads: the blocks in work at once
    hold the memory one block did."""
    return max(1, block // block_threads())


def in_blocks(work, n: int, block: int) -> list:
    """``[work(0), work(block), work(2 * block), ...]`` over ``n`` items (at least one call),
    on :func:`block_threads` threads when there are several blocks (:func:`blocks_in_order`)."""
    return list(blocks_in_order(work, n, block))


def blocks_in_order(work, n: int, block: int):
    """``work(0), work(block), work(2 * block), ...`` over ``n`` items (at least one call), one
    at a time as they come: on :func:`block_threads` threads when there are several blocks, at
    most one block ahead of each thread (the results waiting stay few). Each block's result is
    its own and they come in order: the answer is the same as one block at a time, bit for bit."""
    starts = range(0, max(n, 1), block)
    threads = min(block_threads(), len(starts))
    if threads == 1:
        yield from (work(i) for i in starts)
        return
    pool = ThreadPoolExecutor(threads)
    try:
        pending = deque(pool.submit(work, i) for i in starts[: 2 * threads])
        for i in starts[2 * threads :]:
            yield pending.popleft().result()
            pending.append(pool.submit(work, i))
        while pending:
            yield pending.popleft().result()
    finally:  # on an error or an interrupt, the blocks not started are not started
        pool.shutdown(wait=True, cancel_futures=True)
        _give_back_thread_heaps()


def _give_back_thread_heaps() -> None:
    """Return the memory the worker threads freed to the system: glibc keeps a heap per thread
    and holds on to what the blocks' arrays freed in it (on a 1.5M-triangle scan, 120 MB more
    at the peak than one thread). Nothing where there is no glibc."""
    global _MALLOC_TRIM
    if _MALLOC_TRIM is None:
        try:
            _MALLOC_TRIM = ctypes.CDLL("libc.so.6").malloc_trim
        except (OSError, AttributeError):
            _MALLOC_TRIM = False
    if _MALLOC_TRIM:
        _MALLOC_TRIM(0)


_MALLOC_TRIM = None


def _closest_block(mesh: FaceMesh, points: np.ndarray, candidates: int) -> SurfaceHits:
    k = min(candidates, mesh.n_triangles)
    _, cand = mesh.centroid_tree.query(points, k=k)
    cand = cand.reshape(len(points), k)
    flat = cand.ravel()
    rep = np.repeat(points, k, axis=0)
    cp = closest_on_triangles(mesh.vertices[mesh.triangles[flat]], rep).reshape(len(points), k, 3)
    d = np.linalg.norm(cp - points[:, None], axis=2)
    best = np.argmin(d, axis=1)
    rows = np.arange(len(points))
    tri = cand[rows, best]
    p = cp[rows, best]
    bary = trimesh.triangles.points_to_barycentric(mesh.vertices[mesh.triangles[tri]], p)
    return SurfaceHits(p, tri, _clean_bary(bary), d[rows, best])


def _dot(u: np.ndarray, v: np.ndarray) -> np.ndarray:
    """Row-wise dot products of (N, 3) arrays, summed in the order x, y, z."""
    w = u * v
    return w[:, 0] + w[:, 1] + w[:, 2]


def closest_on_triangles(tri: np.ndarray, p: np.ndarray) -> np.ndarray:
    """(N, 3) the point of each triangle ``tri`` (N, 3, 3) closest to each point ``p`` (N, 3).

    The regions and formulas of Ericson's "Real-Time Collision Detection" (5.1.5), as
    :func:`trimesh.triangles.closest_point` has them and with the same results, bit for bit:
    every pair is solved as inside its triangle, then the pairs of each edge and corner region
    are overwritten, the regions that test first last, instead of gathering and scattering
    the pairs that remain after each test (at scan scale, two and a half times faster).
    """
    a, b, c = tri[:, 0], tri[:, 1], tri[:, 2]
    ab = b - a
    ac = c - a
    ap = p - a
    d1 = _dot(ab, ap)
    d2 = _dot(ac, ap)
    bp = p - b
    d3 = _dot(ab, bp)
    d4 = _dot(ac, bp)
    cp = p - c
    d5 = _dot(ab, cp)
    d6 = _dot(ac, cp)
    vc = d1 * d4 - d3 * d2
    vb = d5 * d2 - d1 * d6
    va = d3 * d6 - d5 * d4
    with np.errstate(divide="ignore", invalid="ignore"):
        denom = 1.0 / (va + vb + vc)
        out = a + ab * (vb * denom)[:, None] + ac * (vc * denom)[:, None]
        d43 = d4 - d3
        d56 = d5 - d6
        is_bc = (va <= 0.0) & (d43 >= 0.0) & (d56 >= 0.0)
        sel = np.flatnonzero(is_bc)
        out[sel] = b[sel] + (d43[sel] / (d43[sel] + d56[sel]))[:, None] * (c[sel] - b[sel])
        is_ac = (vb <= 0.0) & (d2 >= 0.0) & (d6 <= 0.0)
        sel = np.flatnonzero(is_ac)
        out[sel] = a[sel] + (d2[sel] / (d2[sel] - d6[sel]))[:, None] * ac[sel]
        is_c = (d6 >= 0.0) & (d5 <= d6)
        out[is_c] = c[is_c]
        is_ab = (vc <= 0.0) & (d1 >= 0.0) & (d3 <= 0.0)
        sel = np.flatnonzero(is_ab)
        out[sel] = a[sel] + (d1[sel] / (d1[sel] - d3[sel]))[:, None] * ab[sel]
        is_b = (d3 >= 0.0) & (d4 <= d3)
        out[is_b] = b[is_b]
        collapsed = (ab == 0.0).all(axis=1)
        if collapsed.any():
            sel = np.flatnonzero(collapsed)
            seg = ac[sel]
            ls = np.sum(seg**2, axis=1)
            f = np.zeros(len(sel))
            np.divide(np.sum(ap[sel] * seg, axis=1), ls, out=f, where=ls > 0)
            out[sel] = a[sel] + np.clip(f, 0, 1)[:, None] * seg
        is_a = (d1 <= 0.0) & (d2 <= 0.0)
        out[is_a] = a[is_a]
    return out


def _clean_bary(b: np.ndarray) -> np.ndarray:
    b = np.nan_to_num(b, nan=1.0 / 3.0)
    b = np.clip(b, 0.0, None)
    s = b.sum(axis=1, keepdims=True)
    return np.divide(b, s, out=np.full_like(b, 1.0 / 3.0), where=s > 0)


def spherical_projection(mesh: FaceMesh, points: np.ndarray, centre: np.ndarray) -> SurfaceHits:
    """Project points onto ``mesh`` along the rays from ``centre`` through them (paper, §3).

    Of all the hits of a ray (both ways along its line), the one nearest the point is kept;
    points whose line misses the mesh fall back to the closest surface point.
    """
    points = np.asarray(points, dtype=np.float64)
    d = points - centre
    r = np.linalg.norm(d, axis=1)
    d = np.divide(d, r[:, None], out=np.zeros_like(d), where=r[:, None] > 0)
    n = len(points)
    # cast from far outside, through the centre, so hits on both sides of the point are seen
    far = 4.0 * mesh.diagonal
    origins = centre + d * far
    tri, ray, loc = mesh.intersector.intersects_id(origins, -d, multiple_hits=True, return_locations=True)
    best_tri = np.full(n, -1)
    best_loc = np.zeros((n, 3))
    if len(ray):
        err = np.linalg.norm(loc - points[ray], axis=1)
        order = np.lexsort((err, ray))
        first = order[np.unique(ray[order], return_index=True)[1]]
        best_tri[ray[first]] = tri[first]
        best_loc[ray[first]] = loc[first]
    hit = best_tri >= 0
    out = closest_points(mesh, points) if not hit.all() else None
    tris = np.where(hit, best_tri, out.triangles if out is not None else 0)
    pts = np.where(hit[:, None], best_loc, out.points if out is not None else best_loc)
    bary = _clean_bary(trimesh.triangles.points_to_barycentric(mesh.vertices[mesh.triangles[tris]], pts))
    return SurfaceHits(pts, tris, bary, np.linalg.norm(pts - points, axis=1))


def snap_to_surface(mesh: FaceMesh, points: np.ndarray) -> np.ndarray:
    """The closest surface points of ``mesh``."""
    return closest_points(mesh, points, candidates=32).points
