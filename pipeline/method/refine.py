"""Step 6b — refine: dense non-rigid registration of the reference onto the target.

The 3D RBF of step 6 is learnt from a hundred landmark pairs or so; between them the warped
reference surface can lie a few per cent of the face off the target, most on the jaw line and
the brows (steep sides, crop edges). This step moves every vertex of the RBF-warped reference
onto the target surface by non-rigid ICP (after Amberg et al. 2007, "Optimal step nonrigid ICP
algorithms for surface registration"):

- the unknowns are the displacements of the nodes of a deformation graph of the reference (one
  node per cell of a grid of 2 % of its diagonal; each vertex moves with its four nearest
  nodes, :func:`deformation_graph`): the solve is bounded whatever the meshes, and the target
  only answers closest-vertex queries;
- energy ``alpha ||L U||^2 + sum_i ||x_i - t_i||^2 + beta sum_l ||b_l x - p_l||^2``, with
  ``x = X0 + P U`` the vertices (``X0`` the RBF-warped reference, ``P`` the graph's
  interpolation): ``L`` is the graph Laplacian of the nodes (the stiffness), ``t_i`` the
  projection of ``x_i`` on the tangent plane of its closest target vertex (point-to-plane),
  ``b_l x`` the reference side of a landmark pair (barycentric) and ``p_l`` its target side;
- a stiffness schedule: ``alpha`` decreases level by level (stiff, nearly affine moves first,
  then local ones); at each level the matrix ``alpha L^T L + P^T D P + beta (BP)^T BP`` is factorised once
  and reused for every iteration of the level: the correspondences only change the right-hand
  side;
- a robust kernel: a correspondence counts with a Geman-McClure weight of its distance, and not
  at all when the target vertex is on the target's boundary (a crop edge), the normals disagree
  or it is farther than a cut-off; such a vertex is pulled to where it is (its target is
  blended towards its own position), so it follows its neighbours instead of the crop.

The refined surface then carries the reference's feature points (their barycentric positions on
the reference) onto the target, and gives every target vertex its point on the reference for
the weights (:func:`refined_hits`, with distance and normal thresholds) and the inpainting of
the vertices that found none (:func:`inpaint_weights`, after Abdrashitov et al. 2023, "Robust
Skin Weights Transfer via Weight Inpainting"), per connected part of the target.
"""

from __future__ import annotations

import weakref
from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp
from scipy.sparse.csgraph import connected_components
from scipy.sparse.linalg import splu
from scipy.spatial import cKDTree

from facerig.mesh import FaceMesh, mesh_edges
from facerig.method.proxy import Proxy, carry_to_full
from facerig.method.transfer import SurfaceHits, closest_points, spherical_projection


@dataclass(frozen=True)
class RefineOptions:
    """The refinement's schedule and thresholds (distances in units of the target's diagonal).

    Attributes
    ----------
    stiffness : tuple of float
        ``alpha`` of each level, stiff to soft.
    landmark_weight : tuple of float
        ``beta`` of each level (per landmark, relative to one vertex's data term times the
        number of data vertices over the number of landmarks).
    iterations : int
        Most ICP iterations per level (the level's factorisation is reused for each).
    tolerance : float
        A level stops early once no vertex moved more than this in an iteration: four
        iterations a level left the coarse alignment unconverged, and the feature points then
        kept the landmarks' noise (how far they move when the same face is re-meshed,
        ``benchmarks/accuracy.py``).
    sigma : float
        Scale of the Geman-McClure kernel.
    max_distance : float
        Correspondences farther than this are dropped.
    max_angle : float
        Correspondences whose normals differ by more than this (degrees) are dropped.
    node_spacing : float
        Spacing of the deformation graph's nodes (fraction of the reference's diagonal): the
        unknowns of the solve, so its size is bounded whatever the meshes.
    """

    #: The three softest levels (30, 10, 3; the landmarks halved level by level) were chosen on
    #: the tuning seeds 0 and 1 of ``benchmarks/accuracy.py`` (ICT references onto face crops,
    #: mean FP error, seed 0: 0.704 / 0.709 % with the schedule ending at 100, 0.684 / 0.687 %
    #: at 30, 0.669 / 0.673 % at 10, 0.655 / 0.662 % at 3): a stiffer last level left the
    #: reference's lips, nostrils and eye lids where the warp's smooth stretch put them.
    stiffness: tuple[float, ...] = (1e4, 3e3, 1e3, 300.0, 100.0, 30.0, 10.0, 3.0)
    landmark_weight: tuple[float, ...] = (0.03, 0.015, 0.006, 0.003, 0.0015, 0.00075, 0.0004, 0.0002)
    iterations: int = 12
    tolerance: float = 2e-4
    sigma: float = 0.04
    max_distance: float = 0.08
    max_angle: float = 60.0
    node_spacing: float = 0.02


@dataclass(frozen=True, eq=False)
class Refinement:
    """The reference surface refined onto the target (target coordinates)."""

    mesh: FaceMesh  # the reference's topology at its refined positions
    start: np.ndarray  # (V, 3) the RBF-warped positions the refinement started from
    matched: np.ndarray  # (V,) bool: vertices with a correspondence at the last iteration
    levels: int
    factorisations: int
    iterations: int
    landmarks_used: int
    landmarks_dropped: int

    def carry(self, reference: FaceMesh, points: np.ndarray) -> np.ndarray:
        """Points of the reference surface at their place on the refined surface."""
        hits = closest_points(reference, np.atleast_2d(points), candidates=32)
        corners = self.mesh.vertices[reference.triangles[hits.triangles]]
        return np.einsum("ij,ijk->ik", hits.barycentric, corners)

    def displacement_at(self, reference_points_on_target: np.ndarray, k: int = 8) -> np.ndarray:
        """How far the refinement moved the warped surface near target-space points (inverse
        distance over the ``k`` nearest warped vertices): used for the joints."""
        tree = cKDTree(self.start)
        k = min(k, len(self.start))
        d, i = tree.query(np.atleast_2d(reference_points_on_target), k=k)
        d, i = d.reshape(len(d), k), i.reshape(len(i), k)
        w = 1.0 / np.maximum(d, 1e-12) ** 2
        w /= w.sum(axis=1, keepdims=True)
        moved = self.mesh.vertices - self.start
        return np.einsum("ij,ijk->ik", w, moved[i])


@dataclass(frozen=True, eq=False)
class DeformationGraph:
    """Nodes that carry the displacement of a mesh (embedded deformation).

    ``interpolation`` is the (V, N) matrix that gives every vertex's displacement from the
    nodes' (each vertex from its four nearest nodes, weights falling to zero at the fifth);
    ``bending`` the (N, N) matrix ``L^T L`` of the nodes' k-nearest-neighbour graph Laplacian.
    """

    nodes: np.ndarray
    interpolation: sp.csr_matrix
    bending: sp.csc_matrix


_GRAPHS: weakref.WeakKeyDictionary[FaceMesh, dict] = weakref.WeakKeyDictionary()


def deformation_graph(mesh: FaceMesh, spacing: float, neighbours: int = 8) -> DeformationGraph:
    """The :class:`DeformationGraph` of ``mesh``: one node per occupied cell of a grid of
    ``spacing`` times the diagonal (the vertex nearest the cell's mean). Made once per mesh,
    spacing and neighbour count."""
    cache = _GRAPHS.setdefault(mesh, {})
    key = (float(spacing), int(neighbours))
    if key not in cache:
        cache[key] = _deformation_graph(mesh, spacing, neighbours)
    return cache[key]


def _deformation_graph(mesh: FaceMesh, spacing: float, neighbours: int) -> DeformationGraph:
    v = mesh.vertices
    cell = np.floor((v - v.min(axis=0)) / max(spacing * mesh.diagonal, 1e-12)).astype(np.int64)
    _, inverse = np.unique(cell, axis=0, return_inverse=True)
    inverse = inverse.ravel()
    count = np.bincount(inverse)
    mean = np.column_stack([np.bincount(inverse, weights=v[:, c]) for c in range(3)]) / count[:, None]
    gap = np.linalg.norm(v - mean[inverse], axis=1)
    order = np.lexsort((gap, inverse))
    nodes = order[np.unique(inverse[order], return_index=True)[1]]
    pos = v[nodes]
    n_nodes = len(nodes)
    tree = cKDTree(pos)
    k = min(5, n_nodes)
    dist, idx = tree.query(v, k=k)
    dist, idx = dist.reshape(len(v), k), idx.reshape(len(v), k)
    if k > 1:
        w = np.clip(1.0 - dist[:, :-1] / np.maximum(dist[:, -1:], 1e-12), 0.0, None) ** 2
        idx = idx[:, :-1]
    else:
        w = np.ones_like(dist)
    w[w.sum(axis=1) == 0, 0] = 1.0
    w /= w.sum(axis=1, keepdims=True)
    rows = np.repeat(np.arange(len(v)), idx.shape[1])
    interp = sp.csr_matrix((w.ravel(), (rows, idx.ravel())), shape=(len(v), n_nodes))
    kk = min(neighbours + 1, n_nodes)
    _, nb = tree.query(pos, k=kk)
    nb = nb.reshape(n_nodes, kk)[:, 1:]
    r = np.repeat(np.arange(n_nodes), nb.shape[1])
    a = sp.csr_matrix((np.ones(len(r)), (r, nb.ravel())), shape=(n_nodes, n_nodes))
    a = ((a + a.T) > 0).astype(float)
    deg = np.asarray(a.sum(axis=1)).ravel()
    lap = sp.identity(n_nodes) - sp.diags(np.divide(1.0, deg, out=np.zeros_like(deg), where=deg > 0)) @ a
    return DeformationGraph(nodes, interp, (lap.T @ lap).tocsc())


def vertex_face_incidence(n: int, triangles: np.ndarray) -> sp.csr_matrix:
    """(n, T) matrix summing triangle values onto their corners."""
    t = len(triangles)
    return sp.csr_matrix((np.ones(3 * t), (triangles.ravel(), np.repeat(np.arange(t), 3))), shape=(n, t))


def _face_normals(v: np.ndarray, triangles: np.ndarray) -> np.ndarray:
    return np.cross(v[triangles[:, 1]] - v[triangles[:, 0]], v[triangles[:, 2]] - v[triangles[:, 0]])


def _unit(a: np.ndarray) -> np.ndarray:
    norm = np.linalg.norm(a, axis=1, keepdims=True)
    return np.divide(a, norm, out=np.zeros_like(a), where=norm > 0)


def graph_laplacian(n: int, triangles: np.ndarray) -> sp.csr_matrix:
    """The uniform graph Laplacian ``I - D^-1 A`` of a triangle mesh (rows sum to zero;
    isolated vertices have a zero row)."""
    e = mesh_edges(triangles)[0]  # the unique sorted edges, as np.unique(axis=0) of the sorted pairs
    a = sp.coo_matrix((np.ones(2 * len(e)), (np.r_[e[:, 0], e[:, 1]], np.r_[e[:, 1], e[:, 0]])), shape=(n, n))
    a = a.tocsr()
    deg = np.asarray(a.sum(axis=1)).ravel()
    inv = np.divide(1.0, deg, out=np.zeros_like(deg), where=deg > 0)
    return (sp.diags((deg > 0).astype(float)) - sp.diags(inv) @ a).tocsr()


def boundary_vertices(n: int, triangles: np.ndarray) -> np.ndarray:
    """(n,) bool: vertices on an edge used by one triangle only (the mesh's open border)."""
    edges, count = mesh_edges(triangles)
    out = np.zeros(n, bool)
    out[edges[count == 1].ravel()] = True
    return out


def vertex_normals(vertices: np.ndarray, triangles: np.ndarray) -> np.ndarray:
    """Area-weighted unit vertex normals (each vertex's triangles summed in their order, as
    :func:`vertex_face_incidence` would, without building it)."""
    fn = _face_normals(vertices, triangles)
    corners = triangles.ravel()
    summed = [np.bincount(corners, np.repeat(fn[:, c], 3), minlength=len(vertices)) for c in range(3)]
    return _unit(np.column_stack(summed))


def loo_residuals(source: np.ndarray, values: np.ndarray, smoothing: float = 1e-3) -> np.ndarray:
    """(N,) leave-one-out residuals of a polyharmonic spline (kernel ``-r``, affine part) of
    ``values`` at ``source``, all at once (Rippa's formula: coefficient over the diagonal of
    the inverse system)."""
    n = len(source)
    k = -np.linalg.norm(source[:, None] - source[None], axis=2) + smoothing * np.eye(n)
    p = np.hstack([np.ones((n, 1)), source])
    m = np.block([[k, p], [p.T, np.zeros((4, 4))]])
    inv = np.linalg.pinv(m)
    coef = inv[:n, :n] @ values
    return np.linalg.norm(coef / np.diag(inv)[:n, None], axis=1)


def consistent_pairs(
    source: np.ndarray, target: np.ndarray, threshold: float = 3.0, tolerance: float = 0.01, at_most: float = 0.15
) -> np.ndarray:
    """(N,) bool: landmark pairs that agree with the others.

    Each pair's displacement is predicted by a smooth 3D spline learnt from all the other pairs
    (leave-one-out, :func:`loo_residuals`); while the worst pair's residual is more than
    ``threshold`` robust deviations (median absolute deviation) above the median, and more than
    ``tolerance`` of the target's extent, that pair is dropped and the rest are judged again
    (at most ``at_most`` of the pairs are dropped).
    """
    n = len(source)
    keep = np.ones(n, bool)
    if n < 8:
        return keep
    scale = np.linalg.norm(np.ptp(target, axis=0)) or 1.0
    s, disp = source / scale, (target - source) / scale
    for _ in range(int(at_most * n)):
        idx = np.nonzero(keep)[0]
        residual = loo_residuals(s[idx], disp[idx])
        med = np.median(residual)
        mad = np.median(np.abs(residual - med)) * 1.4826
        worst = int(np.argmax(residual))
        if residual[worst] <= max(med + threshold * mad, tolerance):
            break
        keep[idx[worst]] = False
    return keep


def cholesky_solver(matrix: sp.spmatrix):
    """A solver of the symmetric positive-definite ``matrix``, factorised once: SuperLU with a
    symmetric ordering (the deformation graph has a few thousand unknowns; CHOLMOD, which
    :func:`facerig.method.shapes.cholesky_columns` uses for a target's Poisson system, was
    slower than SuperLU on the shapes' fit's systems of 14k)."""
    lu = splu(sp.csc_matrix(matrix), permc_spec="MMD_AT_PLUS_A", options={"SymmetricMode": True})
    return lu.solve


#: Points per leaf of :func:`point_tree`. Chosen on the refinement's queries of the speed
#: benchmark's scans (the reference's 4.3k vertices, one ICP iteration): 64 against scipy's 16
#: takes a query of a 1.5M-triangle scan from 34 to 25 ms (and its build from 0.13 to 0.10 s),
#: of the 25k-triangle one from 4.6 to 4.1 ms; 128 is no faster, 256 and more slower.
POINT_TREE_LEAF = 64


def point_tree(points: np.ndarray) -> cKDTree:
    """A tree for nearest-point queries of a dense surface's vertices. Without shrinking each
    node's box to its points (``compact_nodes``) or splitting at medians, a query near a scan's
    surface visits several times fewer nodes (on a 1.5M-triangle scan: 9 against 65
    microseconds a vertex); the answers are the same. Leaves of :data:`POINT_TREE_LEAF`."""
    return cKDTree(points, leafsize=POINT_TREE_LEAF, compact_nodes=False, balanced_tree=False)


def _closest_vertex(
    tree: cKDTree, x: np.ndarray, max_distance: float, only: np.ndarray | None = None
) -> tuple[np.ndarray, np.ndarray]:
    """The distance to, and index of, the tree's point nearest each of ``x``, looked for only
    within ``max_distance`` (beyond it the distance is ``inf`` and the index 0): a vertex that
    far from a dense target has no correspondence anyway, and a search of the whole of a scan
    for it visits a number of points that grows with the scan's density (on a 1.5M-triangle
    scan, 2 ms a vertex 0.1 to 1 diagonal away). With ``only`` (a (N,) mask), the other points
    are not looked for (``inf`` and 0, as if nothing were that near)."""
    bound = max_distance * (1.0 + 1e-6)
    if only is None or only.all():
        dist, j = tree.query(x, k=1, distance_upper_bound=bound)
    else:
        dist, j = np.full(len(x), np.inf), np.full(len(x), tree.n, dtype=np.intp)
        dist[only], j[only] = tree.query(x[only], k=1, distance_upper_bound=bound)
    j[j >= tree.n] = 0
    return dist, j


#: How much harder than a landmark (of the first level) a pinned point is held.
PIN_WEIGHT = 10.0


def refine(
    reference: FaceMesh,
    warped: np.ndarray,
    target: FaceMesh,
    landmarks_source: np.ndarray,
    landmarks_target: np.ndarray,
    data_vertices: np.ndarray | None = None,
    options: RefineOptions = RefineOptions(),
    pins_source: np.ndarray | None = None,
    pins_target: np.ndarray | None = None,
) -> Refinement:
    """Non-rigid ICP of the warped reference onto the target.

    Parameters
    ----------
    reference : FaceMesh
        The reference mesh (its topology; its own positions locate the landmarks).
    warped : (V, 3) array
        The reference vertices sent onto the target by the RBF (target coordinates).
    target : FaceMesh
        The surface to fit (already restricted to the parts that should be fitted).
    landmarks_source, landmarks_target : (N, 3) arrays
        Landmark pairs: points on the reference surface and where they are on the target
        (non-finite rows are ignored; inconsistent pairs are dropped, :func:`consistent_pairs`).
    data_vertices : (V,) bool, optional
        Reference vertices that look for the target (default all); the others only follow.
    options : RefineOptions
    pins_source, pins_target : (M, 3) arrays, optional
        Points the user fixed (on the reference, and where they go on the target): never dropped,
        and held :data:`PIN_WEIGHT` times as hard as a landmark of the first level at every level.

    Returns
    -------
    Refinement
    """
    n = reference.n_vertices
    diag = target.diagonal
    x0 = np.asarray(warped, dtype=np.float64) / diag
    data = np.ones(n, bool) if data_vertices is None else np.asarray(data_vertices, bool)
    tgt_v = target.vertices / diag
    tgt_n = vertex_normals(target.vertices, target.triangles)
    tgt_edge = boundary_vertices(target.n_vertices, target.triangles)
    tree = point_tree(tgt_v)

    ok = np.isfinite(landmarks_source).all(1) & np.isfinite(landmarks_target).all(1)
    ls, lt = landmarks_source[ok], landmarks_target[ok] / diag
    keep = consistent_pairs(ls, lt * diag)
    ls, lt = ls[keep], lt[keep]
    n_pairs = len(ls)
    if pins_source is not None and len(pins_source):
        ls = np.vstack([ls, np.asarray(pins_source, np.float64)])
        lt = np.vstack([lt, np.asarray(pins_target, np.float64) / diag])
    lhits = closest_points(reference, ls, candidates=32)
    rows = np.repeat(np.arange(len(ls)), 3)
    b = sp.csr_matrix(
        (lhits.barycentric.ravel(), (rows, reference.triangles[lhits.triangles].ravel())), shape=(len(ls), n)
    )

    graph = deformation_graph(reference, options.node_spacing)
    p, ltl = graph.interpolation, graph.bending
    bp = (b @ p).tocsr()
    d = sp.diags(data.astype(float))
    ptdp = (p.T @ d @ p).tocsc()
    is_pin = np.arange(len(ls)) >= n_pairs
    bptbp = (bp.T @ sp.diags((~is_pin).astype(float)) @ bp).tocsc()
    pin_matrix = (bp.T @ sp.diags(is_pin.astype(float)) @ bp).tocsc()
    eye = sp.identity(p.shape[1], format="csc")
    incidence = vertex_face_incidence(n, reference.triangles)
    eps = 1e-6
    u = np.zeros((p.shape[1], 3))
    x = x0.copy()
    cos_max = np.cos(np.radians(options.max_angle))
    lm_scale = max(data.sum(), 1) / max(n_pairs, 1)
    lm_gap = lt - b @ x0
    lm_rhs = bp.T @ (lm_gap * (~is_pin)[:, None])
    pin_rhs = bp.T @ (lm_gap * is_pin[:, None])
    pin_beta = PIN_WEIGHT * options.landmark_weight[0] * lm_scale
    matched = np.zeros(n, bool)
    factorisations = iterations = 0
    for alpha, beta in zip(options.stiffness, options.landmark_weight):
        beta = beta * lm_scale
        solve = cholesky_solver(alpha * ltl + ptdp + beta * bptbp + pin_beta * pin_matrix + eps * eye)
        factorisations += 1
        for _ in range(options.iterations):
            normals = _unit(incidence @ _face_normals(x, reference.triangles))
            dist, j = _closest_vertex(tree, x, options.max_distance, data)
            compatible = np.einsum("ij,ij->i", normals, tgt_n[j]) >= cos_max
            valid = data & compatible & ~tgt_edge[j] & (dist <= options.max_distance)
            # point-to-plane: the projection of x on the target's tangent plane at its vertex
            off = np.einsum("ij,ij->i", x - tgt_v[j], tgt_n[j])
            t = x - off[:, None] * tgt_n[j]
            r = np.abs(off) + 0.25 * dist  # mostly the plane distance, a little of the point's
            w = np.where(valid, 1.0 / (1.0 + (r / options.sigma) ** 2) ** 2, 0.0)
            t = x + w[:, None] * (t - x)
            rhs = p.T @ (d @ (t - x0)) + beta * lm_rhs + pin_beta * pin_rhs + eps * u
            u = solve(np.ascontiguousarray(rhs))
            x, previous = x0 + p @ u, x
            matched = valid
            iterations += 1
            if np.abs(x - previous).max() < options.tolerance:
                break
    mesh = reference.with_vertices(x * diag)
    return Refinement(
        mesh=mesh,
        start=x0 * diag,
        matched=matched,
        levels=len(options.stiffness),
        factorisations=factorisations,
        iterations=iterations,
        landmarks_used=int(n_pairs),
        landmarks_dropped=int((~keep).sum()),
    )


def refined_hits(
    refinement: Refinement,
    points: np.ndarray,
    normals: np.ndarray | None,
    max_distance: float,
    max_angle: float,
    projection: str = "closest",
) -> tuple[SurfaceHits, np.ndarray]:
    """Where target-space points land on the refined reference surface (the closest point, or
    along the ray from the surface's centre, ``"spherical"``), and which of them are matched:
    closer than ``max_distance`` (target units) and, when ``normals`` are given, with normals
    within ``max_angle`` degrees. The triangles and barycentric coordinates index the reference
    mesh."""
    if projection == "spherical":
        mesh = refinement.mesh
        hits = spherical_projection(mesh, points, mesh.bounds.mean(axis=0))
    else:
        hits = closest_points(refinement.mesh, points)
    ok = hits.distance <= max_distance
    if normals is not None:
        fn = refinement.mesh.triangle_normals[hits.triangles]
        ok &= np.einsum("ij,ij->i", fn, normals) >= np.cos(np.radians(max_angle))
    return hits, ok


def inpaint_weights(triangles: np.ndarray, weights: np.ndarray, known: np.ndarray, fallback: np.ndarray) -> np.ndarray:
    """Weights of the unknown vertices by harmonic inpainting over the mesh (Laplace equation
    with the known vertices as boundary values), one connected part at a time; a part with no
    known vertex keeps ``fallback``. Rows are then clipped at zero and normalised."""
    n = len(weights)
    out = np.array(weights, dtype=np.float64)
    unknown = ~np.asarray(known, bool)
    if not unknown.any():
        return out
    lap = graph_laplacian(n, triangles)
    adjacency = (lap != 0).astype(np.float64) - sp.diags((lap.diagonal() != 0).astype(np.float64))
    _, part = connected_components(adjacency, directed=False)
    has_known = np.bincount(part, weights=(~unknown).astype(float), minlength=part.max() + 1) > 0
    orphan = unknown & ~has_known[part]
    out[orphan] = fallback[orphan]
    solve_for = unknown & ~orphan
    if solve_for.any():
        u = np.nonzero(solve_for)[0]
        k = np.nonzero(~solve_for)[0]
        # the symmetric graph Laplacian D - A has the same harmonic solution, and a Cholesky
        # factorisation
        sym = (sp.diags(np.asarray(adjacency.sum(axis=1)).ravel()) - adjacency).tocsr()
        solve = cholesky_solver(sym[u][:, u])
        out[u] = solve(np.ascontiguousarray(-(sym[u][:, k] @ out[k])))
    out = np.clip(out, 0.0, None)
    s = out.sum(axis=1, keepdims=True)
    return np.divide(out, s, out=np.array(fallback, dtype=np.float64), where=s > 0)


#: The weights inpainted on a proxy are solved again on the mesh itself within this many proxy
#: cells of the known vertices (in rings of mesh edges: this times the proxy's cell over the
#: mesh's edge), with the proxy's values held beyond: the harmonic solution changes fastest
#: next to the known weights, where a proxy cell averages known and unknown vertices.
BAND_CELLS = 4.0


def mesh_adjacency(mesh: FaceMesh) -> sp.csr_matrix:
    """(V, V) float32 CSR: 1 between the two ends of each edge of ``mesh`` (both ways)."""
    n = mesh.n_vertices
    t = mesh.triangles.astype(np.int32)
    rows = np.concatenate([t[:, 0], t[:, 1], t[:, 2], t[:, 1], t[:, 2], t[:, 0]])
    cols = np.concatenate([t[:, 1], t[:, 2], t[:, 0], t[:, 0], t[:, 1], t[:, 2]])
    del t
    keep = rows != cols
    adjacency = sp.csr_matrix((np.ones(int(keep.sum()), np.float32), (rows[keep], cols[keep])), shape=(n, n))
    adjacency.sum_duplicates()
    adjacency.data[:] = 1.0  # an edge shared by two triangles counts once
    return adjacency


def rings_from(adjacency: sp.csr_matrix, seeds: np.ndarray, rings: int) -> np.ndarray:
    """(V,) bool: the vertices within ``rings`` edges of the ``seeds`` (a (V,) mask)."""
    reached = np.asarray(seeds, bool).copy()
    front = reached.astype(np.float32)
    for _ in range(int(rings)):
        new = (adjacency @ front > 0) & ~reached
        if not new.any():
            break
        reached |= new
        front = new.astype(np.float32)
    return reached


def _cell_sums(cluster: np.ndarray, rows: np.ndarray, k: int, n: int) -> sp.csr_matrix:
    """(k, n) CSR: 1 at (the proxy vertex of each of ``rows``, that row); its product with
    per-vertex values sums them per proxy vertex, the rows of each added in increasing order."""
    return sp.csr_matrix((np.ones(len(rows)), (cluster[rows], rows)), shape=(k, n))


def inpaint_on_proxy(
    mesh: FaceMesh, weights: np.ndarray, known: np.ndarray, fallback: np.ndarray, proxy: Proxy
) -> np.ndarray:
    """:func:`inpaint_weights` of a dense ``mesh`` solved on its ``proxy``
    (:func:`facerig.method.proxy.cluster_proxy`), carried back, and solved again on the mesh
    next to the known vertices.

    A proxy vertex is known when one of the mesh vertices it stands for is, with their mean
    weights; the harmonic inpainting runs on the proxy, and each unknown vertex of the mesh
    takes the inpainted weights at its closest point on the proxy
    (:func:`facerig.method.proxy.carry_to_full`). Within :data:`BAND_CELLS` proxy cells of the
    known vertices the Laplace equation is then solved on the mesh itself, with the carried
    weights as boundary values beyond the band. Known vertices keep their weights, and a
    connected part of the mesh with no known vertex keeps ``fallback``, as in
    :func:`inpaint_weights`. The factorisations are those of the proxy and of a band along the
    known region, not of the whole unknown region.
    """
    out = np.array(weights, dtype=np.float64)
    known = np.asarray(known, bool)
    unknown = ~known
    if not unknown.any():
        return out
    n = mesh.n_vertices
    adjacency = mesh_adjacency(mesh)
    _, part = connected_components(adjacency, directed=False)
    has_known = np.bincount(part, weights=known.astype(float), minlength=part.max() + 1) > 0
    orphan = unknown & ~has_known[part]
    out[orphan] = fallback[orphan]
    solve_for = unknown & ~orphan
    if solve_for.any():
        k = proxy.mesh.n_vertices
        count = np.bincount(proxy.cluster[known], minlength=k).astype(np.float64)
        members = np.bincount(proxy.cluster, minlength=k).astype(np.float64)
        # the sums over each cell's (known) vertices, as sparse (k, n) products: every joint's
        # column in one pass over the rows, added in the order of the vertices as np.bincount
        # adds them (the same sums), not a gather and a bincount per joint (on a 1.5M-triangle
        # scan with 21 joints, 0.55 s against 0.06 s)
        known_sums = _cell_sums(proxy.cluster, np.flatnonzero(known), k, n) @ out
        all_sums = _cell_sums(proxy.cluster, np.arange(n), k, n) @ np.asarray(fallback, np.float64)
        p_weights = known_sums / np.maximum(count, 1.0)[:, None]
        p_fallback = all_sums / np.maximum(members, 1.0)[:, None]
        p_out = inpaint_weights(proxy.mesh.triangles, p_weights, count > 0, p_fallback)
        rings = int(np.ceil(BAND_CELLS * np.sqrt(n / max(k, 1))))
        in_band = solve_for & rings_from(adjacency, known, rings)
        carried = solve_for & ~in_band
        out[carried] = 0.0
        # each vertex takes the weights of its own connected part (a proxy vertex stands for
        # connected vertices: one part)
        p_part = np.empty(k, dtype=part.dtype)
        p_part[proxy.cluster] = part
        labels = (part, p_part[proxy.mesh.triangles[:, 0]])
        carry_to_full(p_out, proxy, mesh, add_to=out, only=carried, labels=labels)
        # the band's rows of the symmetric Laplacian D - A, with what lies beyond held
        band = np.flatnonzero(in_band)
        rows = adjacency[band].astype(np.float64)
        del adjacency
        inner = rows[:, band]
        degree = np.asarray(rows.sum(axis=1)).ravel()
        solve = cholesky_solver((sp.diags(degree) - inner).tocsc())
        out[band] = solve(np.ascontiguousarray(rows[:, np.flatnonzero(~in_band)] @ out[~in_band]))
    out = np.clip(out, 0.0, None)
    s = out.sum(axis=1, keepdims=True)
    return np.divide(out, s, out=np.array(fallback, dtype=np.float64), where=s > 0)
