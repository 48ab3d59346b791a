"""Step 7a: the surface-aware correspondence the expression shapes are carried through.

Expression motion is concentrated where the face has gaps: the lips either side of the mouth
slit and the lids over the eyeballs. A target vertex whose point on the reference lands on the
wrong side of such a gap (an upper-lip vertex on the lower lip, a lid vertex on the eyeball)
takes the wrong motion altogether. The dense registration (the RBF warp back, then the closest
point on the reference) lands a few per cent of the face off there. This step matches the two
surfaces so that motion stays on its side:

- connected components: each target component (the skin, each eyeball, ...) is paired with
  the reference component most of its vertices land on, and only ever lands there;
- non-rigid ICP on the reference mesh itself (after Amberg et al. 2007, with one unknown
  displacement per reference vertex): the stiffness couples vertices joined by mesh edges
  only, so the upper and lower lip, or a lid and its eyeball, never drag one another across a
  gap; it resists bending more than stretching (the squared graph Laplacian beside the plain
  one), so that a face of other proportions, a steadily growing displacement, costs little and
  the smooth skin between the features follows them evenly (the correspondence's drift on the
  cheeks, the jaw line and the lips' skin drops by a tenth, the shapes' error by a point:
  benchmarks/expressions.py); the data term is point-to-plane to the nearest target vertex of the paired component
  with compatible normals and robust weights, and the vertices of inner boundary loops (the
  mouth slit, the lid openings: every loop but the longest of its component) are pulled point
  to point onto the target's inner loops, which fixes the lip and lid contours along the
  surface where point-to-plane lets them slide; the two loops meet at both their corners (the
  extremes along the loop's main axis), each half evenly in arc length (an upper lip longer
  than the lower on one face and not the other would otherwise slide one lip's contour round
  the corner onto the other: the lips' share of the error 2.1 -> 2.0 points, benchmarks/expressions.py); the target's
  feature points at the jaw (:data:`LANDMARKS`, where the skin between the features drifts the
  most) pull the reference's as soft landmarks; the stiffness decreases level by level;
- the data term's nearest target vertex is sought with the two surfaces' mean curvature
  beside the coordinates (:func:`mean_curvature`, averaged over half a per cent of the
  diagonal, so that meshes of other resolutions compare), a curvature difference of 100
  (over the diagonal) weighing as one per cent of the diagonal: the target's own creases (the
  lid folds, the nasolabial folds, the groove under the lower lip) draw the reference's, which
  the distance alone slides past (benchmarks/expressions.py, the delta copy through the same
  registrations, five identities a seed: seed 0 9.45 -> 9.45 %, 1 10.45 -> 10.16 %, 2 9.27 ->
  9.17 %, 3 11.22 -> 11.08 %, 13 identities of 20 better, blinks 0.2-1.0 points; half the
  weight 9.24 % on seed 2; on seed 0's first three, 9.30 -> 9.22 %, three times the weight
  9.42 %, a hundred times 11.6 %, the curvature averaged over one per cent 9.31 %);
- a last stage of true point-to-plane steps (the data term weighs the distance along the
  target's normal only, the three coordinates solved together): the levels before fix each
  vertex's place along the surface where it stood at the start of each iteration, so that the
  loops' corrections spread into the smooth skin by a few edges per iteration; with the
  tangential motion free, one solve carries them as far as the stiffness takes them (the
  correspondence on the jaw line and the lips' skin improves by a tenth: benchmarks/expressions.py);
- the final projection: each target vertex (and each triangle centroid, for the gradients) on
  the fitted reference, among the triangles of its paired component whose normal agrees with
  its own; the hit is expressed on the reference's rest surface (same triangle, same
  barycentric coordinates).

Everything is in the reference's coordinates: the target comes back through the RBF warp.
Measured by ``benchmarks/expressions.py`` (ICT identities, re-meshed).
"""

from __future__ import annotations

import weakref
from dataclasses import dataclass
from functools import cached_property

import numpy as np
import scipy.sparse as sp
import trimesh
from scipy.sparse.csgraph import connected_components
from scipy.sparse.linalg import splu
from scipy.spatial import cKDTree

from facerig.mesh import FaceMesh, aabb_tree, mesh_edges
from facerig.method.refine import _face_normals, _unit, vertex_normals
from facerig.method.transfer import (
    CLOSEST_POINT_BLOCK,
    SurfaceHits,
    _clean_bary,
    _dot,
    closest_on_triangles,
    finite_points,
    joined_hits,
)


@dataclass(frozen=True)
class MatchOptions:
    """The fit's schedule and thresholds (distances in units of the reference's diagonal).

    Attributes
    ----------
    stiffness : tuple of float
        Weight of the edge stiffness at each level, stiff to soft (relative to one vertex's
        data term).
    iterations : int
        ICP iterations per level.
    max_distance : float
        Correspondences farther than this are dropped.
    min_cos : float
        Correspondences of the fit whose normals make a cosine below this are dropped.
    sigma : float
        Scale of the Geman-McClure kernel of the data term.
    loop_weight : float
        Weight of the point-to-point pull of an inner boundary loop's vertex.
    reverse_weight : float
        Weight of the pull of each target vertex on its nearest reference vertex (point to
        point: what slides along the surface, at the jaw line and the crop's sides).
    project_cos : float
        The final projection prefers triangles whose normal makes at least this cosine with the
        point's normal.
    candidates : int
        Triangles (nearest centroids) the projection considers per point.
    plane_stiffness : tuple of float
        Stiffness of each step of the last stage, true point-to-plane (one iteration each).
    membrane : float
        Weight of the membrane term of the stiffness (``L``: the graph Laplacian of the
        reference's edges, which resists any change of the displacement along an edge).
    bending : float
        Weight of the bending term (``L^2``, which resists changes of the displacement's
        gradient only): a face of other proportions is a displacement that grows steadily
        across the face, which bending lets through and the membrane spreads unevenly between
        the loops (the correspondence's drift on the smooth skin). Each stiffness above
        multiplies ``membrane L + bending L^2``.
    landmark_weight : float
        Weight of the point-to-point pull of a feature point's reference vertex onto the
        target's feature point (``landmarks`` of :func:`fit_reference`).
    crease_weight : float
        The data term's nearest target vertex is found with each surface's mean curvature
        (:func:`mean_curvature`) beside the three coordinates, a difference of curvature (in
        units of one over the diagonal) of 100 counting as ``crease_weight`` diagonals'
        distance: the creases (the lid folds, the nasolabial folds, the groove under the lower
        lip) seek the target's creases and the ridges its ridges; 0 leaves the curvature out.
    crease_scale : float
        Radius (fraction of the diagonal) the curvature is averaged over.
    """

    stiffness: tuple[float, ...] = (30.0, 10.0, 3.0, 1.0, 0.3)
    iterations: int = 3
    max_distance: float = 0.08
    min_cos: float = 0.5
    sigma: float = 0.04
    loop_weight: float = 10.0
    reverse_weight: float = 0.0
    project_cos: float = 0.3
    candidates: int = 16
    plane_stiffness: tuple[float, ...] = (0.1, 0.1)
    membrane: float = 0.5
    bending: float = 10.0
    landmark_weight: float = 3.0
    crease_weight: float = 0.01
    crease_scale: float = 0.005


#: Mean curvatures (units of one over the diagonal) are clipped to this for the data term's
#: search (an ear's folds would otherwise outweigh the distance).
CURVATURE_CLIP = 60.0


def mean_curvature(vertices: np.ndarray, triangles: np.ndarray, scale: float) -> np.ndarray:
    """(V,) signed mean curvature of each vertex, times the mesh's diagonal (positive in a
    crease: the surface bends towards its normal), from the umbrella operator and averaged,
    area weighted, over the vertices within ``scale`` diagonals (so that meshes of other
    resolutions compare)."""
    v = np.asarray(vertices, np.float64)
    n = len(v)
    e, _ = mesh_edges(triangles)
    both = (np.concatenate([e[:, 0], e[:, 1]]), np.concatenate([e[:, 1], e[:, 0]]))
    adjacency = sp.csr_matrix((np.ones(2 * len(e)), both), shape=(n, n))
    degree = np.maximum(np.diff(adjacency.indptr), 1)
    umbrella = (adjacency @ v) / degree[:, None] - v
    squared = np.linalg.norm(v[e[:, 0]] - v[e[:, 1]], axis=1) ** 2
    area = (np.bincount(e[:, 0], squared, n) + np.bincount(e[:, 1], squared, n)) / degree
    point = 2.0 * np.einsum("nc,nc->n", umbrella, vertex_normals(v, triangles)) / np.maximum(area, 1e-30)
    diagonal = float(np.linalg.norm(np.ptp(v, axis=0)))
    pairs = cKDTree(v).query_pairs(scale * diagonal, output_type="ndarray")
    ball = sp.csr_matrix(
        (
            np.ones(2 * len(pairs)),
            (np.concatenate([pairs[:, 0], pairs[:, 1]]), np.concatenate([pairs[:, 1], pairs[:, 0]])),
        ),
        shape=(n, n),
    ) + sp.identity(n, format="csr")
    return (ball @ (area * point)) / np.maximum(ball @ area, 1e-30) * diagonal


#: The feature points the fit takes as soft landmarks: the jaw line and the chin, where the smooth
#: skin drifts the most (the other feature points are on the loops, or nearer their truth
#: already than the registration finds them; before the loops' halves, all of them: 9.46 -> 9.41 %, these: 9.39 %).
LANDMARKS = ("chin", "jaw_r", "jaw_l")


def vertex_components(n_vertices: int, triangles: np.ndarray) -> np.ndarray:
    """(V,) the connected component of each vertex (through triangle edges): each triangle's
    three edges as they come, not the unique edges (the components, numbered by their first
    vertex, are the same; on the 1.5M-triangle speed target 0.26-0.42 s against 0.20 s CPU)."""
    t = np.asarray(triangles).reshape(-1, 3)
    rows, cols = t.ravel(), t[:, [1, 2, 0]].ravel()
    graph = sp.coo_matrix((np.ones(len(rows)), (rows, cols)), shape=(n_vertices, n_vertices))
    return connected_components(graph, directed=False)[1]


def boundary_loops(n_vertices: int, triangles: np.ndarray) -> list[np.ndarray]:
    """The inner boundary loops of a mesh, each as its vertices in order along the loop: every
    loop but the longest of its component (a mouth slit, the lid openings; not the crop's
    outer edge). Loops that are not simple cycles are left out."""
    e, count = mesh_edges(triangles)
    border = e[count == 1]
    if not len(border):
        return []
    graph = sp.coo_matrix((np.ones(len(border)), (border[:, 0], border[:, 1])), shape=(n_vertices, n_vertices))
    graph = (graph + graph.T).tocsr()
    loop = connected_components(graph, directed=False)[1]
    component = vertex_components(n_vertices, triangles)
    on = np.unique(border)
    out = []
    for c in np.unique(component[on]):
        mine = on[component[on] == c]
        loops, sizes = np.unique(loop[mine], return_counts=True)
        longest = loops[np.argmax(sizes)]  # ties: the first loop (deterministic)
        for lid in loops[loops != longest]:
            ordered = _walk(graph, mine[loop[mine] == lid])
            if ordered is not None:
                out.append(ordered)
    return out


def _walk(graph: sp.csr_matrix, vertices: np.ndarray) -> np.ndarray | None:
    """``vertices`` (one boundary loop) in order along the loop, or None if it is no simple
    cycle."""
    degree = np.diff(graph.indptr)[vertices]
    if np.any(degree != 2) or len(vertices) < 3:
        return None
    order = [int(vertices.min())]
    previous = -1
    while True:
        a, b = graph.indices[graph.indptr[order[-1]] : graph.indptr[order[-1] + 1]]
        nxt = int(b) if a == previous else int(a)
        if nxt == order[0]:
            break
        previous = order[-1]
        order.append(nxt)
        if len(order) > len(vertices):
            return None
    return np.array(order) if len(order) == len(vertices) else None


def inner_loop_vertices(n_vertices: int, triangles: np.ndarray) -> np.ndarray:
    """(V,) bool: the vertices of the inner boundary loops (:func:`boundary_loops`)."""
    out = np.zeros(n_vertices, bool)
    for loop in boundary_loops(n_vertices, triangles):
        out[loop] = True
    return out


def _arc(points: np.ndarray) -> np.ndarray:
    """Arc-length fraction of each point of a closed polyline, from its first point."""
    step = np.linalg.norm(np.diff(points, axis=0, append=points[:1]), axis=1)
    return np.concatenate([[0.0], np.cumsum(step)[:-1]]) / max(float(step.sum()), 1e-30)


#: A reference loop and a target loop pair only when their perimeters' ratio is in this range.
LOOP_RATIO = (0.5, 2.0)


def _halves(s: np.ndarray, along: np.ndarray) -> np.ndarray:
    """Arc-length fractions ``s`` of a closed loop started at its extreme point along an axis
    (``along``: each point's coordinate on it), remapped so that the opposite extreme is at
    one half: each half of the loop evenly in arc length."""
    k = int(np.argmin(along))
    if k == 0 or not 0.0 < s[k] < 1.0:
        return s
    return np.where(s <= s[k], 0.5 * s / s[k], 0.5 + 0.5 * (s - s[k]) / (1.0 - s[k]))


def _perimeter(points: np.ndarray) -> float:
    return float(np.linalg.norm(np.diff(points, axis=0, append=points[:1]), axis=1).sum())


def _vector_area(centred: np.ndarray) -> np.ndarray:
    return np.cross(centred, np.roll(centred, -1, axis=0)).sum(axis=0)


def loop_goals(
    ref_vertices: np.ndarray, ref_loops: list, tgt_vertices: np.ndarray, tgt_loops: list, reach: float
) -> tuple[np.ndarray, np.ndarray]:
    """Contour landmarks: each reference inner loop paired with the nearest target inner loop
    (centroids within ``reach``, perimeters within :data:`LOOP_RATIO` of each other), both
    started at their extreme point along the reference loop's main axis and run the same way
    round, and each reference loop vertex given the target loop's point at the same arc-length
    fraction of its half (the halves split at the opposite extreme: the two corners meet).
    Returns the vertices and their goals."""
    which, goals = [], []
    if not tgt_loops:
        return np.zeros(0, np.int64), np.zeros((0, 3))
    centres = np.array([tgt_vertices[t].mean(axis=0) for t in tgt_loops])
    perimeters = np.array([_perimeter(tgt_vertices[t]) for t in tgt_loops])
    for loop in ref_loops:
        p = ref_vertices[loop]
        dist = np.linalg.norm(centres - p.mean(axis=0), axis=1)
        k = int(np.argmin(dist))
        ratio = perimeters[k] / max(_perimeter(p), 1e-30)
        if dist[k] > reach or not LOOP_RATIO[0] <= ratio <= LOOP_RATIO[1]:
            continue  # no loop there, or one of another size (a hole in a scan, not the slit)
        q = tgt_vertices[tgt_loops[k]]
        centred, qc = p - p.mean(axis=0), q - q.mean(axis=0)
        axis = np.linalg.svd(centred, full_matrices=False)[2][0]
        if np.dot(_vector_area(centred), _vector_area(qc)) < 0:  # run the same way round
            q, qc = q[::-1], qc[::-1]
        p_start, q_start = int(np.argmax(centred @ axis)), int(np.argmax(qc @ axis))
        order_p = np.roll(np.arange(len(p)), -p_start)
        q = np.roll(q, -q_start, axis=0)
        s_p, s_q = _halves(_arc(p[order_p]), p[order_p] @ axis), _halves(_arc(q), q @ axis)
        closed_q = np.vstack([q, q[:1]])
        s_closed = np.append(s_q, 1.0)
        goal = np.column_stack([np.interp(s_p, s_closed, closed_q[:, c]) for c in range(3)])
        which.append(np.asarray(loop)[order_p])
        goals.append(goal)
    if not which:
        return np.zeros(0, np.int64), np.zeros((0, 3))
    return np.concatenate(which), np.vstack(goals)


def border_vertices(n_vertices: int, triangles: np.ndarray) -> np.ndarray:
    """(V,) bool: the vertices on a boundary edge."""
    e, count = mesh_edges(triangles)
    out = np.zeros(n_vertices, bool)
    out[e[count == 1].ravel()] = True
    return out


def triangle_normals(vertices: np.ndarray, triangles: np.ndarray) -> np.ndarray:
    return _unit(_face_normals(vertices, triangles))


@dataclass(frozen=True, eq=False)
class SurfaceMatch:
    """The reference fitted onto a target (both in the reference's coordinates).

    Attributes
    ----------
    reference : FaceMesh
        The reference at rest.
    fitted : (V, 3) array
        Its vertices moved onto the target.
    options : MatchOptions
    """

    reference: FaceMesh
    fitted: np.ndarray
    options: MatchOptions

    @cached_property
    def _vertex_component(self) -> np.ndarray:
        """The reference's :func:`vertex_components`, as its fit kept them (:func:`reference_side`)."""
        return reference_side(self.reference, self.options).components

    @cached_property
    def _triangle_component(self) -> np.ndarray:
        return self._vertex_component[self.reference.triangles[:, 0]]

    @cached_property
    def _fitted_normals(self) -> np.ndarray:
        return triangle_normals(self.fitted, self.reference.triangles)

    @cached_property
    def _centroid_tree(self) -> cKDTree:
        return cKDTree(self.fitted[self.reference.triangles].mean(axis=1))

    @cached_property
    def _component_trees(self) -> dict:
        """``{component: (its triangles, libigl's AABB tree of them on the fitted reference)}``."""
        tri = self.reference.triangles
        out = {}
        for c in np.unique(self._triangle_component):
            ids = np.flatnonzero(self._triangle_component == c)
            faces = np.ascontiguousarray(tri[ids])
            out[int(c)] = (ids, faces, aabb_tree(self._fitted, faces))
        return out

    @cached_property
    def _fitted(self) -> np.ndarray:
        return np.ascontiguousarray(self.fitted, dtype=np.float64)

    def project(self, points: np.ndarray, normals: np.ndarray, component=None) -> SurfaceHits:
        """Each point on the fitted reference: the closest point among the triangles (of the
        reference component ``component`` gives each point, when given) whose normal agrees
        with the point's (``project_cos``); the closest of all the ``candidates`` nearest
        triangles when none of them qualifies. The hits are on the reference at rest.

        The closest triangle of the point's component is found exactly (libigl's AABB tree,
        :data:`facerig.method.transfer.CLOSEST_POINT_BLOCK` points at a time); where its normal
        disagrees, the ``candidates`` triangles whose centroids are nearest are searched
        (:meth:`_project_block`) for the closest one that qualifies."""
        points = np.asarray(points, np.float64)
        normals = np.asarray(normals, np.float64)
        component = None if component is None else np.asarray(component)
        finite_points(points)
        n = len(points)
        tri = np.zeros(n, np.int64)
        cp = np.zeros((n, 3))
        groups = self._component_trees if component is not None else {None: self._whole_tree}
        for c, (ids, faces, tree) in groups.items():
            rows = np.arange(n) if c is None else np.flatnonzero(component == c)
            for i in range(0, len(rows), CLOSEST_POINT_BLOCK):
                r = rows[i : i + CLOSEST_POINT_BLOCK]
                _, t, p = tree.squared_distance(self._fitted, faces, np.ascontiguousarray(points[r]))
                tri[r], cp[r] = ids[t], p
        if component is not None:  # points of a component the reference lacks: the old search
            missing = ~np.isin(component, list(groups))
        else:
            missing = np.zeros(n, bool)
        bad = missing | (_dot(self._fitted_normals[tri], normals) < self.options.project_cos)
        ref = self.reference
        bary = _clean_bary(trimesh.triangles.points_to_barycentric(self._fitted[ref.triangles[tri]], cp))
        rest = np.einsum("nkc,nk->nc", ref.vertices[ref.triangles[tri]], bary)
        hits = SurfaceHits(rest, tri, bary, np.linalg.norm(cp - points, axis=1))
        redo = np.flatnonzero(bad)
        if not len(redo):
            return hits
        _ = self._centroid_tree
        part = None if component is None else component[redo]
        again = joined_hits(
            [
                self._project_block(
                    points[redo[i : i + CLOSEST_POINT_BLOCK]],
                    normals[redo[i : i + CLOSEST_POINT_BLOCK]],
                    None if part is None else part[i : i + CLOSEST_POINT_BLOCK],
                )
                for i in range(0, len(redo), CLOSEST_POINT_BLOCK)
            ]
        )
        for name in ("points", "triangles", "barycentric", "distance"):
            getattr(hits, name)[redo] = getattr(again, name)
        return hits

    @cached_property
    def _whole_tree(self) -> tuple:
        faces = np.ascontiguousarray(self.reference.triangles, dtype=np.int64)
        return (np.arange(len(faces)), faces, aabb_tree(self._fitted, faces))

    def _project_block(self, points: np.ndarray, normals: np.ndarray, component) -> SurfaceHits:
        ref = self.reference
        tri = ref.triangles
        k = min(self.options.candidates, len(tri))
        _, cand = self._centroid_tree.query(points, k=k)
        cand = cand.reshape(len(points), k)
        rep = np.repeat(points, k, axis=0)
        cp = closest_on_triangles(self.fitted[tri[cand.ravel()]], rep).reshape(len(points), k, 3)
        dist = np.linalg.norm(cp - points[:, None], axis=2)
        bad = np.einsum("nkc,nc->nk", self._fitted_normals[cand], normals) < self.options.project_cos
        if component is not None:
            bad |= self._triangle_component[cand] != component[:, None]
        rows = np.arange(len(points))
        best = np.argmin(np.where(bad, np.inf, dist), axis=1)
        none = bad[rows, best]
        best[none] = np.argmin(dist[none], axis=1)
        t = cand[rows, best]
        bary = _clean_bary(trimesh.triangles.points_to_barycentric(self.fitted[tri[t]], cp[rows, best]))
        rest = np.einsum("nkc,nk->nc", ref.vertices[tri[t]], bary)
        return SurfaceHits(rest, t, bary, dist[rows, best])

    def mesh_hits(
        self, vertices: np.ndarray, triangles: np.ndarray, normals: np.ndarray, centres: bool = True
    ) -> tuple[SurfaceHits, SurfaceHits | None]:
        """Hits of a target mesh's vertices and (``centres``) of its triangles' centroids (the
        mesh brought into the reference's coordinates, its vertex ``normals`` with it), each of
        its components landing on its paired reference component (:func:`paired_components`)."""
        component = vertex_components(len(vertices), triangles)
        pairing = paired_components(self.reference, self.fitted, vertices, component, self._vertex_component)
        hits = self.project(vertices, normals, pairing[component])
        if not centres:
            return hits, None
        centroids = vertices[triangles].mean(axis=1)
        centres = self.project(centroids, triangle_normals(vertices, triangles), pairing[component[triangles[:, 0]]])
        return hits, centres


def paired_components(
    reference: FaceMesh, fitted: np.ndarray, vertices, component: np.ndarray, ref_component: np.ndarray | None = None
) -> np.ndarray:
    """For each target component, the reference component whose (``fitted``) vertices are the
    nearest to most of its vertices (``ref_component``: the reference's
    :func:`vertex_components`, counted when not given)."""
    if ref_component is None:
        ref_component = vertex_components(reference.n_vertices, reference.triangles)
    landed = ref_component[cKDTree(fitted).query(vertices)[1]]
    n = int(component.max()) + 1 if len(component) else 0
    return np.array([np.bincount(landed[component == c]).argmax() for c in range(n)], dtype=np.int64)


@dataclass(frozen=True, eq=False)
class ReferenceSide:
    """What :func:`fit_reference` needs of the reference mesh alone, made once per mesh
    (:func:`reference_side`): every target's fit reuses it.

    Attributes
    ----------
    stiffness : (V, V) sparse matrix, CSC
        ``membrane L + bending L^2`` (:class:`MatchOptions`).
    components : (V,) int array
        The connected component of each vertex (:func:`vertex_components`).
    loops : list of arrays
        The inner boundary loops (:func:`boundary_loops`).
    curvature : (V,) array or None
        The mean curvature at ``crease_scale`` (:func:`mean_curvature`), unclipped; ``None``
        when ``crease_weight`` is 0.
    """

    stiffness: sp.csc_matrix
    components: np.ndarray
    loops: list
    curvature: np.ndarray | None

    @cached_property
    def stiffness3(self) -> sp.csr_matrix:
        """The stiffness on the three coordinates of each vertex together (the last stage's)."""
        return sp.kron(self.stiffness, sp.identity(3), format="csr")


_SIDES: weakref.WeakKeyDictionary[FaceMesh, dict] = weakref.WeakKeyDictionary()


def reference_side(reference: FaceMesh, options: MatchOptions) -> ReferenceSide:
    """:class:`ReferenceSide` of ``reference`` for ``options`` (its stiffness and crease
    terms), made once per mesh object (it goes with the mesh)."""
    key = (float(options.membrane), float(options.bending), float(options.crease_scale), options.crease_weight > 0)
    made = _SIDES.setdefault(reference, {})
    if key not in made:
        made[key] = _reference_side(reference, options)
    return made[key]


def _reference_side(reference: FaceMesh, options: MatchOptions) -> ReferenceSide:
    rest = np.asarray(reference.vertices, np.float64)
    tri = reference.triangles
    n = len(rest)
    edges, _ = mesh_edges(tri)
    rows = np.repeat(np.arange(len(edges)), 2)
    incidence = sp.csr_matrix((np.tile([1.0, -1.0], len(edges)), (rows, edges.ravel())), shape=(len(edges), n))
    laplacian = (incidence.T @ incidence).tocsr()
    stiffness = (options.membrane * laplacian + options.bending * (laplacian @ laplacian)).tocsc()
    curvature = mean_curvature(rest, tri, options.crease_scale) if options.crease_weight > 0 else None
    return ReferenceSide(stiffness, vertex_components(n, tri), boundary_loops(n, tri), curvature)


def fit_reference(
    reference: FaceMesh,
    vertices: np.ndarray,
    triangles: np.ndarray,
    normals: np.ndarray,
    options: MatchOptions | None = None,
    landmarks: tuple[np.ndarray, np.ndarray] | None = None,
) -> SurfaceMatch:
    """The reference moved onto a target mesh (``vertices``, ``triangles`` and vertex
    ``normals`` already in the reference's coordinates) by the non-rigid ICP of the module
    notes; ``landmarks`` (reference vertices, (K, 3) goals) pull those vertices onto their
    goals (``landmark_weight``)."""
    options = options or MatchOptions()
    rest = np.asarray(reference.vertices, np.float64)
    tri = reference.triangles
    vertices = np.asarray(vertices, np.float64)
    n = len(rest)
    diagonal = float(np.linalg.norm(np.ptp(rest, axis=0)))
    side = reference_side(reference, options)

    # components paired once, from the start
    target_component = vertex_components(len(vertices), triangles)
    ref_component = side.components
    pairing = paired_components(reference, rest, vertices, target_component, ref_component)
    wanted = np.full(int(ref_component.max()) + 1, -1)
    wanted[pairing] = np.arange(len(pairing))  # the reference component's target component

    usable = ~border_vertices(len(vertices), triangles)
    reach = options.max_distance * diagonal
    if options.crease_weight > 0:  # the curvature as a fourth coordinate of the search
        lift = options.crease_weight * diagonal / 100.0
        clip = (-CURVATURE_CLIP, CURVATURE_CLIP)
        tgt_curvature = lift * np.clip(mean_curvature(vertices, triangles, options.crease_scale), *clip)
        ref_curvature = lift * np.clip(side.curvature, *clip)
        tree = cKDTree(np.column_stack([vertices, tgt_curvature]))
        # a nearest vertex farther than this in the search's four coordinates is farther than
        # the reach in the three (the curvatures differ by at most twice the clip): no
        # correspondence, sought no further
        bound = np.sqrt(reach**2 + (2.0 * lift * CURVATURE_CLIP) ** 2) * (1.0 + 1e-9)
    else:
        tree = cKDTree(vertices)
        bound = reach * (1.0 + 1e-9)
    ref_loops = side.loops
    tgt_loops = boundary_loops(len(vertices), triangles)
    on_loop, loop_goal = loop_goals(rest, ref_loops, vertices, tgt_loops, 2.0 * reach)
    pin_weight = np.full(len(on_loop), options.loop_weight)
    if landmarks is not None and len(landmarks[0]) and options.landmark_weight > 0:
        on_loop = np.concatenate([on_loop, np.asarray(landmarks[0], np.int64)])
        loop_goal = np.vstack([loop_goal, np.asarray(landmarks[1], np.float64)])
        pin_weight = np.concatenate([pin_weight, np.full(len(landmarks[0]), options.landmark_weight)])

    x = rest.copy()
    sigma2 = (options.sigma * diagonal) ** 2

    def data_term(x, bounded=True):
        """Weights, goals and the target normals of the current correspondences. ``bounded``:
        the search goes no farther than the reach, and a vertex with nothing within it takes
        its goal from the target's first vertex (the levels weigh such goals by zero); the
        last stage weighs every goal by 1e-9 at least (which holds the parts the data term
        does not reach), so it searches without a bound."""
        query = np.column_stack([x, ref_curvature]) if options.crease_weight > 0 else x
        d, j = tree.query(query, distance_upper_bound=bound if bounded else np.inf)
        found = np.isfinite(d)
        j = np.where(found, j, 0)
        if options.crease_weight > 0:
            d = np.linalg.norm(x - vertices[j], axis=1)
        nx = vertex_normals(x, tri)
        ok = found & (d < reach) & usable[j] & (np.einsum("nc,nc->n", nx, normals[j]) > options.min_cos)
        ok &= wanted[ref_component] == target_component[j]
        goal = x - np.einsum("nc,nc->n", x - vertices[j], normals[j])[:, None] * normals[j]
        w = np.where(ok, (sigma2 / (sigma2 + d**2)) ** 2, 0.0)
        return w, goal, normals[j], nx

    for alpha in options.stiffness:
        for _ in range(options.iterations):
            w, goal, _, nx = data_term(x)
            if options.reverse_weight > 0:
                dr, i = cKDTree(x).query(vertices)
                okr = (dr < reach) & usable & (np.einsum("nc,nc->n", nx[i], normals) > options.min_cos)
                okr &= wanted[ref_component[i]] == target_component
                wr = np.where(okr, options.reverse_weight * (sigma2 / (sigma2 + dr**2)) ** 2, 0.0)
                pulled = np.column_stack([np.bincount(i, wr * vertices[:, c], n) for c in range(3)])
                total = w + np.bincount(i, wr, n)
                goal = (w[:, None] * goal + pulled) / np.maximum(total, 1e-30)[:, None]
                w = total
            goal[on_loop] = loop_goal
            w[on_loop] = pin_weight
            rhs = w[:, None] * (goal - rest)
            x = rest + _spd_solve(alpha * side.stiffness + sp.diags(w + 1e-9), rhs)
    for alpha in options.plane_stiffness:
        w, goal, nj, _ = data_term(x, bounded=False)
        blocks = w[:, None, None] * nj[:, :, None] * nj[:, None, :]
        blocks[on_loop] = pin_weight[:, None, None] * np.eye(3)
        goal[on_loop] = loop_goal
        blocks += 1e-9 * np.eye(3)
        rhs = np.einsum("nij,nj->ni", blocks, goal - rest).reshape(-1, 1)
        x = rest + _spd_solve(alpha * side.stiffness3 + _block_diagonal(blocks), rhs).reshape(n, 3)
    return SurfaceMatch(reference, x, options)


def _block_diagonal(blocks: np.ndarray) -> sp.csr_matrix:
    """The (3N, 3N) sparse matrix of N 3x3 ``blocks`` on its diagonal."""
    n = len(blocks)
    base = 3 * np.arange(n)[:, None, None]
    rows = np.broadcast_to(base + np.arange(3)[None, :, None], blocks.shape)
    cols = np.broadcast_to(base + np.arange(3)[None, None, :], blocks.shape)
    return sp.csr_matrix((blocks.ravel(), (rows.ravel(), cols.ravel())), shape=(3 * n, 3 * n))


def _spd_solve(matrix: sp.spmatrix, rhs: np.ndarray) -> np.ndarray:
    """``matrix`` (symmetric positive definite) solved for each column of ``rhs``: no pivoting,
    a symmetric ordering (as the shapes' solve)."""
    solve = splu(
        matrix.tocsc(), permc_spec="MMD_AT_PLUS_A", diag_pivot_thresh=0.0, options={"SymmetricMode": True}
    ).solve
    return np.column_stack([solve(np.ascontiguousarray(rhs[:, c])) for c in range(rhs.shape[1])])
