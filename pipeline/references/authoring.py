"""Reference authoring: a face mesh plus its feature points becomes a rigged reference.

The skin weights are authored the way a rigger wants them: smooth, local, a root joint holding
what no feature point (FP) should move, at most 8 influences per vertex, normalised. Every
distance is measured *along the surface*, so the path from the upper to the lower lip goes
around the mouth opening (or through the mouth cavity) and the two lips, like the two eyelids,
stay apart.

Two methods:

``"biharmonic"`` (default)
    Biharmonic coordinates: each FP joint's weight ``w_j`` minimises the Laplacian energy
    ``w^T L^T M^{-1} L w`` on the surface (cotangent Laplacian ``L``, lumped mass ``M``), with
    ``w_j = 1`` at FP ``j``, ``0`` at the other FPs and on the root handle (the surface far, along
    the surface, from every FP). The solution is smooth and reproduces affine motion between
    the handles; it is then limited to a geodesic neighbourhood of its FP (a smooth cut-off at a
    few times the distance to its nearest other FP: farther for the chin and the lower lip,
    which move with the whole mandible, nearer for the mouth corners and upper lids, see
    :data:`FP_REACH`), clamped to be non-negative, pruned to ``max_influences`` and renormalised.
``"geodesic"``
    A Gaussian of the geodesic (surface) distance to each FP, radius from the FP spacing, plus
    a root weight: the simple local alternative, kept for comparison.
``"gaussian"``
    The naive baseline: a Gaussian of the straight-line distance, which leaks across the mouth.

Parts other than the skin (eyes, teeth, tongue) are bound rigidly to one joint each
(``part_joints``), by default the root.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import scipy.sparse as sp
import scipy.sparse.csgraph as csgraph
import scipy.sparse.linalg as spla
from scipy.spatial import cKDTree

from facerig.conventions import FP_NAMES, ROOT_JOINT
from facerig.errors import InputError
from facerig.mesh import FaceMesh
from facerig.method.shapes import ExpressionShapes
from facerig.references.falloff import falloff_weights, nearest_gaps
from facerig.references.package import Reference
from facerig.skinning.skeleton import star_skeleton
from facerig.skinning.weights import sparse_top_k

METHODS = ("biharmonic", "geodesic", "gaussian")


@dataclass(frozen=True)
class AuthoredWeights:
    """Result of :func:`author_weights`.

    Attributes
    ----------
    joint_names : tuple of str
        ``("root", fp_1, ..., fp_n)`` in the order of the columns.
    weights : scipy.sparse.csr_matrix, (V, J) float32
        Non-negative, each row summing to 1, at most ``max_influences`` non-zeros per row.
    handle_vertices : (n,) int64
        The surface vertex each FP was snapped to.
    root_handle : (R,) int64
        Vertices held by the root handle.
    spacing : float
        The FP spacing (median distance of each FP to its nearest other FP).
    """

    joint_names: tuple
    weights: sp.csr_matrix
    handle_vertices: np.ndarray
    root_handle: np.ndarray
    spacing: float


def cotangent_laplacian(vertices: np.ndarray, triangles: np.ndarray) -> tuple[sp.csr_matrix, sp.csr_matrix]:
    """The cotangent stiffness matrix ``L`` (positive semi-definite) and lumped mass ``M``.

    Parameters
    ----------
    vertices : (V, 3) float
    triangles : (T, 3) int

    Returns
    -------
    L : (V, V) csr_matrix
        ``L[i, j] = -(cot a_ij + cot b_ij) / 2`` off the diagonal, rows summing to zero.
    M : (V, V) csr_matrix
        Diagonal, a third of the area of the triangles around each vertex (never zero).
    """
    v = np.asarray(vertices, dtype=np.float64)
    t = np.asarray(triangles, dtype=np.int64)
    n = len(v)
    cots = []
    for k in range(3):
        i, j, o = t[:, (k + 1) % 3], t[:, (k + 2) % 3], t[:, k]
        a, b = v[i] - v[o], v[j] - v[o]
        cross = np.linalg.norm(np.cross(a, b), axis=1)
        cot = (a * b).sum(1) / np.maximum(cross, 1e-12)
        cots.append((i, j, np.clip(cot, -1e3, 1e3) / 2))
    rows = np.concatenate([c[0] for c in cots] + [c[1] for c in cots])
    cols = np.concatenate([c[1] for c in cots] + [c[0] for c in cots])
    vals = np.concatenate([c[2] for c in cots] * 2)
    off = sp.csr_matrix((-vals, (rows, cols)), shape=(n, n))
    lap = off - sp.diags(np.asarray(off.sum(axis=1)).ravel())
    area = np.linalg.norm(np.cross(v[t[:, 1]] - v[t[:, 0]], v[t[:, 2]] - v[t[:, 0]]), axis=1) / 2
    mass = np.bincount(t.ravel(), weights=np.repeat(area / 3, 3), minlength=n)
    mass = np.maximum(mass, max(mass.mean(), 1e-12) * 1e-6)
    return lap.tocsr(), sp.diags(mass).tocsr()


def edge_graph(vertices: np.ndarray, triangles: np.ndarray) -> sp.csr_matrix:
    """The mesh's edges as a symmetric sparse graph weighted by edge length."""
    t = np.asarray(triangles, dtype=np.int64)
    e = np.concatenate([t[:, [0, 1]], t[:, [1, 2]], t[:, [2, 0]]])
    e = np.unique(np.sort(e, axis=1), axis=0)
    length = np.linalg.norm(vertices[e[:, 0]] - vertices[e[:, 1]], axis=1)
    n = len(vertices)
    g = sp.csr_matrix((np.maximum(length, 1e-12), (e[:, 0], e[:, 1])), shape=(n, n))
    return (g + g.T).tocsr()


def geodesic_distances(vertices: np.ndarray, triangles: np.ndarray, sources: np.ndarray) -> np.ndarray:
    """(S, V) shortest distances along the mesh edges from each source vertex (Dijkstra);
    ``inf`` where a vertex is not connected to the source."""
    g = edge_graph(vertices, triangles)
    return csgraph.dijkstra(g, directed=False, indices=np.asarray(sources, dtype=np.int64))


def boundary_loops(triangles: np.ndarray) -> list[np.ndarray]:
    """Vertices of each boundary loop (edges used by one triangle), largest loop first."""
    t = np.asarray(triangles, dtype=np.int64)
    e = np.sort(np.concatenate([t[:, [0, 1]], t[:, [1, 2]], t[:, [2, 0]]]), axis=1)
    uniq, count = np.unique(e, axis=0, return_counts=True)
    b = uniq[count == 1]
    if not len(b):
        return []
    n = int(t.max()) + 1
    g = sp.csr_matrix((np.ones(len(b)), (b[:, 0], b[:, 1])), shape=(n, n))
    _, lab = csgraph.connected_components(g, directed=False)
    bv = np.unique(b)
    loops = [bv[lab[bv] == l] for l in np.unique(lab[bv])]
    return sorted(loops, key=lambda l: (-len(l), int(l[0])))


def outer_boundary_vertices(triangles: np.ndarray, fp_distance: np.ndarray, clearance: float) -> np.ndarray:
    """Vertices of the outer rim of an open surface.

    A boundary loop is an opening (mouth, eye, nostril) when every vertex of it lies within
    ``clearance`` of a feature point (``fp_distance`` is each vertex's distance to the nearest
    FP); the other loops form the rim.
    """
    loops = [l for l in boundary_loops(triangles) if fp_distance[l].max() > clearance]
    return np.concatenate(loops) if loops else np.zeros(0, dtype=np.int64)


def fp_spacing(points: np.ndarray) -> float:
    """Median distance of each feature point to its nearest other feature point."""
    return float(np.median(nearest_gaps(points)))


@dataclass(frozen=True, eq=False)
class SkinHandles:
    """The skin of a face and its feature-point handles, measured along the surface.

    Attributes
    ----------
    vertices : (V, 3) float
        Every vertex of the mesh.
    triangles : (T', 3) int
        The skin triangles.
    skin_triangles : (T,) bool
        Which of the mesh's triangles are skin.
    skin_vertices : (S,) int64
        The vertices of the skin triangles.
    on_skin : (V,) bool
    points : (F, 3) float
        The feature points as given.
    handles : (F,) int64
        The skin vertex each feature point snapped to.
    spacing : float
        The FP spacing (:func:`fp_spacing`).
    geodesic : (F, V) float
        Distance along the skin from each handle (``inf`` where not connected).
    """

    vertices: np.ndarray
    triangles: np.ndarray
    skin_triangles: np.ndarray
    skin_vertices: np.ndarray
    on_skin: np.ndarray
    points: np.ndarray
    handles: np.ndarray
    spacing: float
    geodesic: np.ndarray

    @property
    def nearest(self) -> np.ndarray:
        """(V,) distance along the skin to the nearest feature point."""
        return self.geodesic.min(axis=0)


def skin_handles(mesh: FaceMesh, names: list, points: np.ndarray, skin_parts=()) -> SkinHandles:
    """Snap the feature points to the skin of ``mesh`` and measure along it.

    Raises
    ------
    InputError
        When ``skin_parts`` names no triangle, two feature points snap to one vertex, or the
        points coincide.
    """
    skin_tri = _skin_domain(mesh, skin_parts)
    tris = mesh.triangles[skin_tri]
    skin_vertices = np.unique(tris)
    handles = _snap(points, mesh.vertices, skin_vertices)
    if len(np.unique(handles)) < len(handles):
        dup = [names[i] for i in range(len(names)) if (handles == handles[i]).sum() > 1]
        raise InputError(f"feature points {dup} snap to the same vertex: the mesh is too coarse", mesh.source)
    spacing = fp_spacing(points)
    if spacing <= 0:
        raise InputError("feature points coincide", mesh.source)
    on_skin = np.zeros(mesh.n_vertices, dtype=bool)
    on_skin[skin_vertices] = True
    geo = geodesic_distances(mesh.vertices, tris, handles)
    return SkinHandles(mesh.vertices, tris, skin_tri, skin_vertices, on_skin, points, handles, spacing, geo)


def _skin_domain(mesh: FaceMesh, skin_parts) -> np.ndarray:
    if skin_parts:
        mask = mesh.part_mask(skin_parts)
        if not mask.any():
            raise InputError(f"mesh has no triangles in skin parts {list(skin_parts)}", mesh.source)
        return mask
    return np.ones(mesh.n_triangles, dtype=bool)


def _snap(points: np.ndarray, vertices: np.ndarray, candidates: np.ndarray) -> np.ndarray:
    _, k = cKDTree(vertices[candidates]).query(points)
    return candidates[k]


def _feature_points(mesh: FaceMesh, feature_points: dict) -> tuple[list, np.ndarray]:
    names = list(feature_points)
    if not names:
        raise InputError("no feature points given", mesh.source)
    points = np.asarray([feature_points[n] for n in names], dtype=np.float64).reshape(-1, 3)
    if not np.all(np.isfinite(points)):
        raise InputError("feature points must be finite numbers", mesh.source)
    return names, points


def root_handle(
    skin: SkinHandles, root_radius: float, outer_boundary: bool, rim_clearance: float, opening_size: float
) -> np.ndarray:
    """The vertices the root holds: the skin farther than ``root_radius`` x the spacing from
    every FP (along the surface) and, with ``outer_boundary``, the outer rim of an open surface
    farther than ``rim_clearance`` x the spacing (loops within ``opening_size`` x the spacing
    of an FP are openings, not the rim; :func:`outer_boundary_vertices`)."""
    nearest, spacing = skin.nearest, skin.spacing
    far = skin.on_skin & (nearest > root_radius * spacing)
    if outer_boundary:
        rim = outer_boundary_vertices(skin.triangles, nearest, opening_size * spacing)
        far |= np.isin(np.arange(len(far)), rim) & (nearest > rim_clearance * spacing)
    return np.flatnonzero(far)


def geodesic_weights(skin: SkinHandles, sigma: float) -> np.ndarray:
    """(V, 1 + F): a Gaussian of radius ``sigma`` x the spacing of the geodesic distance to
    each FP, and the root at the level an FP has at 1.5 radii."""
    w = np.zeros((len(skin.vertices), len(skin.handles) + 1))
    d = np.where(np.isfinite(skin.geodesic.T), skin.geodesic.T, np.inf)
    w[:, 1:] = np.exp(-0.5 * (d / (sigma * skin.spacing)) ** 2)
    w[:, 0] = np.exp(-0.5 * 1.5**2)
    return w


def biharmonic_weights(
    skin: SkinHandles, names: list, root: np.ndarray, support: float, handle_radius: float, fp_reach: dict
) -> np.ndarray:
    """(V, 1 + F): biharmonic coordinates of the FP handles, cut off smoothly at each FP's
    support (x its nearest gap), clamped to 0..1; the root takes what is left.

    Each FP handle is the patch of skin nearest to it within ``handle_radius`` x the spacing,
    or within its own handle radius of ``fp_reach`` x its nearest gap when larger (the nose
    tip), along the surface.
    """
    nf = len(names)
    gaps = nearest_gaps(skin.points)
    fp_support = np.array([fp_reach.get(n, (None, 0.0))[0] or support for n in names], dtype=np.float64)
    fp_handle = np.array([fp_reach.get(n, (None, 0.0))[1] for n in names], dtype=np.float64)
    own = np.argmin(skin.geodesic, axis=0)
    patch = skin.on_skin & (skin.nearest <= np.maximum(handle_radius * skin.spacing, fp_handle[own] * gaps[own]))
    patch[skin.handles] = True
    patch_of = np.where(patch, own, -1)
    patch_of[skin.handles] = np.arange(nf)
    w = np.zeros((len(skin.vertices), nf + 1))
    coordinates = _biharmonic(skin.vertices, skin.triangles, skin.skin_vertices, patch_of, root)
    w[:, 1:] = coordinates * _cutoff(skin.geodesic.T / (fp_support * gaps), 1.0)
    w[:, 1:] = np.clip(w[:, 1:], 0.0, 1.0)
    w[:, 0] = np.clip(1.0 - w[:, 1:].sum(axis=1), 0.0, 1.0)
    return w


def rigid_joints(mesh: FaceMesh, skin: SkinHandles, names: list, part_joints: dict | None) -> np.ndarray:
    """(V,) the joint column each vertex off the skin is bound to: its part's joint in
    ``part_joints``, else the root (0).

    Raises
    ------
    InputError
        When ``part_joints`` names a joint that is neither the root nor a feature point.
    """
    joint_index = {ROOT_JOINT: 0, **{n: i + 1 for i, n in enumerate(names)}}
    out = np.zeros(mesh.n_vertices, dtype=np.int64)
    if part_joints and mesh.part_of_triangle is not None:
        for part, joint in part_joints.items():
            if joint not in joint_index:
                raise InputError(f"part_joints names joint '{joint}', which is not a feature point", mesh.source)
            tri_mask = mesh.part_mask(part) & ~skin.skin_triangles
            out[np.unique(mesh.triangles[tri_mask])] = joint_index[joint]
    return out


def author_weights(
    mesh: FaceMesh,
    feature_points: dict,
    method: str = "biharmonic",
    *,
    skin_parts=(),
    part_joints: dict | None = None,
    root_radius: float = 3.5,
    support: float = 3.0,
    sigma: float | None = None,
    max_influences: int = 8,
    outer_boundary: bool = True,
    rim_clearance: float = 0.5,
    opening_size: float = 1.2,
    handle_radius: float = 0.0,
    fp_reach: dict | None = None,
) -> AuthoredWeights:
    """Author skin weights for the FP joints and the root joint of a face mesh.

    Distances are along the skin and in units of the FP spacing (the median distance of each
    FP to its nearest other FP) unless said otherwise.

    Parameters
    ----------
    mesh : FaceMesh
        The face; only the triangles of ``skin_parts`` (all when empty) are skinned smoothly.
    feature_points : dict of str to (3,) array
        FP name -> position in the mesh's coordinates (snapped to the nearest skin vertex).
    method : {"biharmonic", "geodesic", "gaussian"}
        See the module docstring.
    skin_parts : sequence of str
        Parts that form the skin surface.
    part_joints : dict of str to str, optional
        Part name -> joint (FP name or ``"root"``) that moves the part rigidly; parts not
        listed and not skin follow the root. (The ``gaussian`` method binds no part rigidly.)
    root_radius : float
        The root handle is the skin farther than ``root_radius`` x FP spacing, along the
        surface, from every FP.
    support : float
        The biharmonic weight of each FP is cut off smoothly at ``support`` times the distance
        from that FP to its nearest other FP (along the surface), so that it stays local where
        the FPs are dense (the eyelids) and reaches far where they are sparse (the jaw).
    sigma : float, optional
        Gaussian radius (x spacing) of the ``geodesic`` (default 0.9) and ``gaussian``
        (default 0.6) methods, each method's best on the ICT expression benchmark.
    max_influences : int
        Influences kept per vertex (the largest), renormalised.
    outer_boundary : bool
        The root also holds the outer rim of an open surface (a face-only mesh's edge, not its
        mouth and eye openings), so that the rim does not follow the FPs near it.
    rim_clearance : float
        Rim vertices nearer than ``rim_clearance`` x spacing to an FP are not held by the root.
    opening_size : float
        A boundary loop all of whose vertices lie within ``opening_size`` x spacing of an FP is
        an opening (mouth, eye, nostril), not the rim.
    handle_radius : float
        Every FP handle of the ``biharmonic`` method is the patch of skin nearer to that FP
        than to any other and within ``handle_radius`` x spacing (0: the FP's vertex alone).
    fp_reach : dict of str to (float or None, float), optional
        Per-FP ``(support, handle radius)`` of the ``biharmonic`` method (both x the FP's
        nearest gap, along the surface), overriding ``support`` (``None``: ``support``) and
        widening the handle; default :data:`FP_REACH` (``{}``: every FP alike).

    Returns
    -------
    AuthoredWeights

    Raises
    ------
    InputError
        When the method is unknown, there are no feature points or they cannot be used
        (not finite, coinciding, two on one vertex), or ``part_joints`` names an unknown joint.
    """
    if method not in METHODS:
        raise InputError(f"unknown authoring method '{method}' (choose from {', '.join(METHODS)})")
    names, points = _feature_points(mesh, feature_points)
    skin = skin_handles(mesh, names, points, skin_parts)
    root = root_handle(skin, root_radius, outer_boundary, rim_clearance, opening_size)
    if sigma is None:
        sigma = 0.6 if method == "gaussian" else 0.9
    if method == "gaussian":
        # the root takes over beyond 1.5 radii
        w = falloff_weights(mesh.vertices, points, sigma=sigma * skin.spacing, root_level=1.5)
    elif method == "geodesic":
        w = geodesic_weights(skin, sigma)
    else:
        reach = FP_REACH if fp_reach is None else fp_reach
        w = biharmonic_weights(skin, names, root, support, handle_radius, reach)
    bound = rigid_joints(mesh, skin, names, part_joints)
    if method != "gaussian":
        # vertices off the skin: rigidly bound to their part's joint (root by default)
        rigid = np.flatnonzero(~skin.on_skin)
        w[rigid] = 0.0
        w[rigid, bound[rigid]] = 1.0
    nf = len(names)
    w[skin.handles, :] = 0.0
    w[skin.handles, np.arange(1, nf + 1)] = 1.0
    weights = sparse_top_k(w, max_influences)
    return AuthoredWeights((ROOT_JOINT, *names), weights, skin.handles, root, skin.spacing)


#: Per-FP ``(support, handle radius)`` of the biharmonic weights, both x the FP's nearest gap
#: (``None`` and FPs not listed: the ``support`` argument; a handle radius of 0: the handle is
#: the FP's vertex alone). What the jaw carries reaches far (the
#: chin and the lower lip move with the whole mandible), the mouth corners and the upper lids
#: stay tight (they fold, the cheek beside them does not follow), and the nose tip holds the
#: tip of the nose as one piece. The direction came from weights fitted to the ICT expressions
#: (broad chin, tight mouth corners); each entry was kept only where a sweep of that FP group
#: (support 2 / 5, handle 0.3 / 0.6 / 1) helped on both the ICT expressions and the MakeHuman
#: face units (benchmarks/authoring.py), with a single value per direction.
FP_REACH = {
    "chin": (5.0, 0.0),
    "lip_lower": (5.0, 0.0),
    "mouth_corner_r": (2.0, 0.0),
    "mouth_corner_l": (2.0, 0.0),
    "eyelid_upper_r": (2.0, 0.0),
    "eyelid_upper_l": (2.0, 0.0),
    "nose_tip": (None, 0.6),
}


def _cutoff(d: np.ndarray, radius: float) -> np.ndarray:
    """Smooth C1 cut-off: 1 at distance 0, 0 from ``radius`` on."""
    x = np.clip(np.where(np.isfinite(d), d, np.inf) / radius, 0.0, 1.0)
    return (1 - x * x) ** 2


def _biharmonic(v, tris, skin_vertices, patch_of, root_handle) -> np.ndarray:
    """(V, F) biharmonic coordinates of the FP handles on the skin (zero off the skin).

    ``patch_of[i]`` is the FP whose handle vertex ``i`` belongs to (-1: free).
    """
    handle_vertices = np.flatnonzero(patch_of >= 0)
    handle_fp = patch_of[handle_vertices]
    nf = int(patch_of.max()) + 1
    nv = len(v)
    sub = np.full(nv, -1, dtype=np.int64)
    sub[skin_vertices] = np.arange(len(skin_vertices))
    lap, mass = cotangent_laplacian(v[skin_vertices], sub[tris])
    q = (lap.T @ sp.diags(1.0 / mass.diagonal()) @ lap).tocsc()
    root_handle = np.setdiff1d(root_handle, handle_vertices)
    fixed = np.concatenate([sub[handle_vertices], sub[root_handle]])
    values = np.zeros((len(fixed), nf))
    values[np.arange(len(handle_vertices)), handle_fp] = 1.0
    free = np.setdiff1d(np.arange(len(skin_vertices)), fixed)
    # every connected piece of the skin needs a handle, else its system is singular
    n_comp, comp = csgraph.connected_components(edge_graph(v[skin_vertices], sub[tris]), directed=False)
    anchored = np.zeros(n_comp, dtype=bool)
    anchored[comp[fixed]] = True
    loose = free[~anchored[comp[free]]]
    free = free[anchored[comp[free]]]
    qff = q[free][:, free].tocsc()
    rhs = -(q[free][:, fixed] @ values)
    solve = spla.factorized(qff + sp.identity(len(free), format="csc") * 1e-12 * abs(qff.diagonal()).mean())
    sol = np.column_stack([solve(rhs[:, k]) for k in range(nf)])
    out = np.zeros((nv, nf))
    out[skin_vertices[free]] = sol
    out[skin_vertices[fixed]] = values
    out[skin_vertices[loose]] = 0.0
    return out


def author_reference(
    mesh: FaceMesh,
    feature_points: dict,
    name: str,
    kind: str = "human",
    method: str = "biharmonic",
    *,
    skin_parts=(),
    depth_parts=None,
    part_joints: dict | None = None,
    facing: str = "+z",
    up: str = "+y",
    units: str = "unit",
    meters_per_unit: float = 1.0,
    description: str = "",
    credits: str = "",
    max_influences: int = 8,
    shapes: ExpressionShapes | None = None,
    **options,
) -> Reference:
    """A :class:`~facerig.references.package.Reference` whose joints are the root and the FPs, with
    weights from :func:`author_weights`.

    Parameters
    ----------
    mesh : FaceMesh
        The reference face, in its own coordinates and units.
    feature_points : dict
        ``{name: xyz}`` with at least the 20 standard feature points; each is snapped to the
        nearest vertex, which becomes its joint's handle.
    name, kind : str
        The reference's name (``facerig rig --reference NAME``) and family (``human``,
        ``cartoon``, ...).
    method : {"biharmonic", "geodesic", "gaussian"}
        How the weights are authored (see :func:`author_weights`).
    skin_parts : sequence of str
        Parts skinned smoothly (empty: all); the others are bound rigidly (``part_joints``).
    depth_parts : sequence of str, optional
        Parts the frontal depth image shows (default: ``skin_parts``), for instance the skin
        and the eyeballs, so that the eye openings are not seen through.
    part_joints : dict, optional
        ``{part: joint name}``: the joint a rigid part follows (default: the root).
    facing, up : str
        The mesh's facing and up axes (``"+z"``, ``"+y"``, ...).
    units, meters_per_unit : str, float
        The name and size in metres of the mesh's length unit.
    description, credits : str
        Free text stored in the manifest.
    max_influences : int
        Joints per vertex at most (default 8).
    shapes : ExpressionShapes, optional
        Expression shapes on ``mesh`` (:func:`read_expressions`) carried with the reference.
    **options
        Passed on to :func:`author_weights` (``support``, ``fp_reach``, ...).

    Returns
    -------
    Reference

    Raises
    ------
    InputError
        When a standard feature point is missing or the points cannot be used.
    """
    missing = [n for n in FP_NAMES if n not in feature_points]
    if missing:
        raise InputError(f"feature points lack the standard names {missing}", mesh.source)
    authored = author_weights(
        mesh,
        feature_points,
        method,
        skin_parts=skin_parts,
        part_joints=part_joints,
        max_influences=max_influences,
        **options,
    )
    fp_names = authored.joint_names[1:]
    snapped = {n: mesh.vertices[h].copy() for n, h in zip(fp_names, authored.handle_vertices)}
    skeleton = star_skeleton(mesh.vertices[np.unique(mesh.triangles)].mean(axis=0), snapped)
    ref = Reference(
        name=name,
        kind=kind,
        mesh=mesh,
        feature_points=snapped,
        joint_names=skeleton.names,
        joint_parents=skeleton.parents,
        joint_positions=skeleton.positions,
        weights=authored.weights,
        facing=facing,
        up=up,
        units=units,
        meters_per_unit=meters_per_unit,
        depth_parts=tuple(skin_parts if depth_parts is None else depth_parts),
        description=description,
        credits=credits,
        shapes=shapes,
    )
    ref.check()
    return ref


def read_expressions(path: str | os.PathLike, mesh: FaceMesh) -> ExpressionShapes:
    """Expression shapes for ``mesh`` from ``path``.

    ``path`` is a folder of expression meshes of the same topology (one file a shape, named by
    the file: ``jawOpen.obj``), one such mesh file, or a glTF/GLB whose mesh carries morph
    targets (named by ``mesh.extras.targetNames`` or the primitives' extras). Each shape is
    its mesh's offsets from ``mesh``; a glTF's morph targets are matched to ``mesh``'s
    vertices by their rest positions.

    Raises
    ------
    InputError
        No expression found, a mesh of another topology, or a glTF whose vertices are not
        ``mesh``'s.
    """
    from facerig.method.load import LOADERS, load_mesh

    path = Path(path)
    if not path.exists():
        raise InputError("expressions not found", path)
    if path.is_dir():
        files = sorted(p for p in path.iterdir() if p.is_file() and p.suffix.lower() in LOADERS)
        if not files:
            raise InputError(f"the folder holds no expression mesh ({', '.join(sorted(LOADERS))})", path)
    elif path.suffix.lower() in (".glb", ".gltf") and _has_morph_targets(path):
        return _gltf_expressions(path, mesh)
    else:
        files = [path]
    names, deltas = [], []
    for f in files:
        shape = load_mesh(f)
        if shape.n_vertices != mesh.n_vertices or not np.array_equal(shape.triangles, mesh.triangles):
            raise InputError(
                f"not the topology of the mesh ({shape.n_vertices} vertices, {shape.n_triangles} triangles; "
                f"the mesh has {mesh.n_vertices}, {mesh.n_triangles})",
                f,
            )
        names.append(f.stem)
        deltas.append(shape.vertices - mesh.vertices)
    if len(set(names)) != len(names):
        raise InputError("two expression files have the same name", path)
    return ExpressionShapes(tuple(names), np.stack(deltas), "authored")


def _has_morph_targets(path: Path) -> bool:
    from facerig.io.gltf import read_gltf

    doc = read_gltf(path).document
    return any(p.targets for m in doc.meshes or [] for p in m.primitives)


def _gltf_expressions(path: Path, mesh: FaceMesh) -> ExpressionShapes:
    """The morph targets of a glTF's first mesh with targets, on ``mesh``'s vertices."""
    from scipy.spatial import cKDTree

    from facerig.io.gltf import read_gltf
    from facerig.references.rig_import import _gltf_shapes, _position

    asset = read_gltf(path)
    gmesh = next(m for m in asset.document.meshes if any(p.targets for p in m.primitives))
    seen, positions, targets = set(), [], []
    for prim in gmesh.primitives:
        if prim.attributes.POSITION in seen:
            continue
        seen.add(prim.attributes.POSITION)
        p = asset.accessor(prim.attributes.POSITION).astype(np.float64)
        positions.append(p)
        targets.append((len(p), [_position(t) for t in (prim.targets or [])]))
    shapes = _gltf_shapes(asset, gmesh, targets, path)
    if not shapes:
        raise InputError("the glTF's primitives disagree on their morph targets", path)
    rest = np.concatenate(positions)
    diagonal = float(np.linalg.norm(np.ptp(mesh.vertices, axis=0))) or 1.0
    distance, match = cKDTree(rest).query(mesh.vertices)
    if distance.max() > 1e-5 * diagonal:
        raise InputError("the glTF's vertices are not the mesh's (give the same file as MESH)", path)
    return ExpressionShapes(tuple(shapes["shape_names"]), shapes["shape_deltas"][:, match], "authored")
