"""Step 7b: expression shapes carried onto the target through the dense registration.

A reference may carry named expression shapes: per-vertex deltas on its mesh (the 52 ARKit
blendshapes, for instance). The target gets the same named shapes on its own topology, through
the dense registration's hits (where each target vertex landed on the reference surface).

Two methods:

``"deformation"`` (default)
    Deformation transfer (Sumner and Popovic 2004, in its gradient-domain form). Each
    reference triangle's deformation gradient ``Q`` (the 3x3 map of its edges and scaled normal
    from rest to expression) is carried to the target triangles whose corners landed on it,
    expressed in the target's frame by ``A``, the registration's global linear part with its
    stretch kept across the face only and its rotation the heads' own turn when the rig knows it
    (:func:`shape_frame`, :func:`facerig.method.shape_transfer.shape_turn`; ``A Q A^-1``), and the target's
    deltas solve the sparse Poisson system
    ``(L + w M) d = G^T M_T b + w M d_copy``: ``G`` the target's per-triangle gradient
    operator, ``L = G^T M_T G`` its cotangent Laplacian, ``b`` the carried gradients less the
    identity, and a weak pull (``w``) toward the delta copy that fixes what gradients cannot:
    the translation of rigid parts (teeth, eyes) and of each connected component. The matrix
    depends on the target alone: it is factorised once and back-substituted per shape. Shapes
    follow the target's proportions across the face: a smile on a wider face is wider by as
    much.
``"copy"``
    Plain delta copy, the baseline: each target vertex takes the barycentric interpolation of
    the reference deltas at its hit, mapped by ``A``.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp

from facerig.errors import InputError
from facerig.mesh import mesh_edges, used_vertices
from facerig.method.orient import rotation_angle
from facerig.method.proxy import Proxy, barycentric_matrix, carry_to_full
from facerig.method.transfer import SurfaceHits, blocks_in_order

SHAPE_METHODS = ("deformation", "copy")

#: A vertex whose delta is shorter than this fraction of the target's bounding-box diagonal does
#: not move (the Poisson solve leaves such traces everywhere; zero, they keep shapes sparse). At
#: 1e-4, the wide, faint motion of real expressions was cut too (ICT, benchmarks/expressions.py
#: seed 0: 11.8 % against 11.1 %, 28 % of the vertices moving against 37 %).
NEGLIGIBLE = 1e-5

#: Weight of the pull toward the delta copy, per vertex, relative to the Laplacian (scaled by
#: the squared mean edge length): the detail finer than a few edges comes from the gradients,
#: the rest from the copy (measured on ICT identities by benchmarks/expressions.py, seed 0: 0.02
#: left errors of the correspondence to spread as low-frequency drift, 17.0 %; with the
#: point-to-plane correspondence 1.0 scored 11.4 %, 3.0 11.2 % and 10.0 11.1 %, the gradients
#: spreading the blinks' few millimetres of lid motion onto the eyeball's side of the gap).
COPY_PULL = 10.0
#: A vertex whose motion differs from every neighbour's by more than :data:`SPIKE_RATIO` of its
#: own and by :data:`SPIKE_MIN` of the diagonal took the motion of another part (a vertex of
#: the upper lip carried with the jaw): it takes its neighbours' median motion
#: (:func:`despiked`). A vertex on the edge of a moving part keeps its motion: some neighbour
#: moves with it.
SPIKE_RATIO = 0.5
SPIKE_MIN = 0.01


@dataclass(frozen=True, eq=False)
class ExpressionShapes:
    """Named expression shapes on one mesh.

    Attributes
    ----------
    names : tuple of str
        One name a shape (``"jawOpen"``, ...), unique.
    deltas : (S, V, 3) float32 array
        Per-vertex offsets from the rest mesh, in the mesh's coordinates.
    method : str
        How they were made (``"faceunits01"``, ``"deformation"``, ...).
    inbetweens : tuple of (str, float)
        Intermediate shapes (USD ``BlendShape`` inbetweens): the shape each belongs to and the
        weight at which it is reached, e.g. ``("jawOpen", 0.5)``; weights strictly between 0
        and 1 (exclusive), distinct per shape.
    inbetween_deltas : (N, V, 3) float32 array
        The offsets of each inbetween at its weight.
    """

    names: tuple
    deltas: np.ndarray
    method: str = ""
    inbetweens: tuple = ()
    inbetween_deltas: np.ndarray | None = None

    def __post_init__(self):
        d = np.asarray(self.deltas, dtype=np.float32)
        if d.ndim != 3 or d.shape[2] != 3 or d.shape[0] != len(self.names):
            raise ValueError(f"deltas must be (S, V, 3) with S = {len(self.names)} names, got {d.shape}")
        if len(set(self.names)) != len(self.names):
            raise ValueError("shape names must be unique")
        if not np.all(np.isfinite(d)):
            raise ValueError("shape deltas must be finite")
        names = tuple(str(n) for n in self.names)
        inb = tuple((str(n), float(w)) for n, w in self.inbetweens)
        ib = np.zeros((0,) + d.shape[1:], np.float32) if self.inbetween_deltas is None else self.inbetween_deltas
        ib = np.asarray(ib, dtype=np.float32).reshape(len(inb), d.shape[1], 3)
        if any(n not in names for n, _ in inb) or len(set(inb)) != len(inb):
            raise ValueError("an inbetween names no shape, or repeats a weight of its shape")
        if not np.all(np.isfinite(ib)):
            raise ValueError("inbetween deltas must be finite")
        object.__setattr__(self, "names", names)
        object.__setattr__(self, "deltas", d)
        object.__setattr__(self, "inbetweens", inb)
        object.__setattr__(self, "inbetween_deltas", ib)

    def __len__(self) -> int:
        return len(self.names)

    def select(self, names) -> ExpressionShapes:
        """The shapes named in ``names`` (in that order)."""
        index = {n: i for i, n in enumerate(self.names)}
        unknown = [n for n in names if n not in index]
        if unknown:
            raise InputError(f"unknown shapes {unknown} (the reference has: {', '.join(self.names)})")
        keep = [k for k, (n, _) in enumerate(self.inbetweens) if n in names]
        return ExpressionShapes(
            tuple(names),
            self.deltas[[index[n] for n in names]],
            self.method,
            tuple(self.inbetweens[k] for k in keep),
            self.inbetween_deltas[keep],
        )

    def of(self, name: str) -> list[tuple[float, np.ndarray]]:
        """``(weight, deltas)`` of the inbetweens of shape ``name``, by increasing weight."""
        steps = [(w, self.inbetween_deltas[k]) for k, (n, w) in enumerate(self.inbetweens) if n == name]
        return sorted(steps, key=lambda s: s[0])

    def flattened(self) -> ExpressionShapes:
        """The shapes and then the inbetweens as plain shapes (named ``shape@weight``), for
        steps that treat every one alike (a transfer)."""
        names = (*self.names, *(f"{n}@{w!r}" for n, w in self.inbetweens))
        return ExpressionShapes(names, np.concatenate([self.deltas, self.inbetween_deltas]), self.method)

    def unflattened(self, flat: ExpressionShapes) -> ExpressionShapes:
        """``flat`` (what :meth:`flattened` became) split back into shapes and inbetweens."""
        s = len(self.names)
        return ExpressionShapes(self.names, flat.deltas[:s], flat.method, self.inbetweens, flat.deltas[s:])

    def evaluate(self, weights) -> np.ndarray:
        """(V, 3) offsets of the weighted shapes, inbetweens included (USD's rule: piecewise
        linear through the inbetweens from weight 0 to 1, the end pieces extended beyond)."""
        w = np.asarray(weights, dtype=np.float64).ravel()
        out = np.zeros(self.deltas.shape[1:], dtype=np.float64)
        for s, name in enumerate(self.names):
            if w[s] == 0:
                continue
            steps = [(0.0, 0.0), *self.of(name), (1.0, self.deltas[s])]
            k = 1
            while k < len(steps) - 1 and steps[k][0] < w[s]:
                k += 1
            (w0, d0), (w1, d1) = steps[k - 1], steps[k]
            t = (w[s] - w0) / (w1 - w0)
            out += (1 - t) * np.asarray(d0, dtype=np.float64) + t * np.asarray(d1, dtype=np.float64)
        return out


def parse_shape_choice(text: str) -> str | tuple:
    """``"all"``, ``"none"`` or a comma-separated list of names (a tuple)."""
    text = text.strip()
    if text in ("all", "none"):
        return text
    names = tuple(n.strip() for n in text.split(",") if n.strip())
    if not names:
        raise InputError("--shapes takes all, none or a comma-separated list of shape names")
    return names


def linear_part(hits: SurfaceHits, target_vertices: np.ndarray) -> np.ndarray:
    """The 3x3 linear part ``A`` of the least-squares affine map from the hits (on the
    reference) to the target vertices: the registration's frame, units and proportions."""
    p = np.asarray(hits.points, dtype=np.float64)
    t = np.asarray(target_vertices, dtype=np.float64)
    pc, tc = p - p.mean(axis=0), t - t.mean(axis=0)
    sol, *_ = np.linalg.lstsq(pc, tc, rcond=None)
    return sol.T


#: Degrees within which the heads' known turn replaces the registration's rotation
#: (:func:`in_plane_frame`). The fit's rotation strays 0.7 to 1.9 degrees on the unturned ICT
#: identities of benchmarks/expressions.py seed 0 (the turn takes their mean error 9.4 -> 9.0 %);
#: the same identities tilted 4 degrees in their files, and rigged in the files' axes, fit 2.3
#: to 5.6 degrees off the axes (the axes' turn alone: 10.0 -> 11.7 %).
TURN_AGREEMENT = 2.5


def in_plane_frame(linear: np.ndarray, depth_axis, turn: np.ndarray | None = None) -> np.ndarray:
    """The shapes' frame: the registration's linear part ``linear`` (``A``, reference to target)
    with its stretch kept in the face's plane only. ``A = R S`` (a rotation after a symmetric
    stretch); the stretch is kept across the face (the target's width and height: a smile on a
    wider face is wider by as much) and replaced by the uniform scale ``det(A)^(1/3)`` along the
    reference's ``depth_axis`` (its facing direction) and between depth and plane. The depth
    stretch of a fit to a face is mostly that of its crop (how much of the sides and of the
    neck the mesh holds), not of the face: taken whole, it scales lid and lip motion along the
    depth by it (ICT identities, benchmarks/expressions.py seed 0: 9.6 % against 9.9 %).

    ``turn``, when given, replaces ``R`` where the two agree within :data:`TURN_AGREEMENT`:
    the rotation from the reference to the target that the rig already knows
    (:func:`facerig.method.shape_transfer.shape_turn`: both heads in axis-aligned frames). ``R`` of a fit to
    another identity turns with that identity's shape (a longer chin, a flatter forehead), not
    only with its head; but a head tilted a few degrees in its file is rigged in its file's
    axes, and there ``R`` follows the tilt and the axes do not."""
    u, sv, vt = np.linalg.svd(linear)
    rotation = u @ vt
    if turn is not None and rotation_angle(rotation, turn) <= TURN_AGREEMENT:
        rotation = np.asarray(turn, dtype=np.float64)
    stretch = vt.T @ np.diag(sv) @ vt
    n = np.asarray(depth_axis, dtype=np.float64)
    n = n / np.linalg.norm(n)
    plane = np.eye(3) - np.outer(n, n)
    return rotation @ (plane @ stretch @ plane + float(np.prod(sv)) ** (1.0 / 3.0) * np.outer(n, n))


def shape_frame(hits: SurfaceHits, target_vertices: np.ndarray, depth_axis=None, turn=None) -> np.ndarray:
    """The 3x3 map of the shapes from the reference to the target: :func:`linear_part`, its
    stretch kept in the face's plane (:func:`in_plane_frame`, turned by ``turn`` when given)
    when ``depth_axis`` is given."""
    linear = linear_part(hits, target_vertices)
    return linear if depth_axis is None else in_plane_frame(linear, depth_axis, turn)


def interpolate_at_hits(values: np.ndarray, triangles: np.ndarray, hits: SurfaceHits) -> np.ndarray:
    """Barycentric interpolation of per-vertex ``values`` (..., V, 3) at the hits."""
    corners = triangles[hits.triangles]  # (N, 3)
    return np.einsum("...nkc,nk->...nc", values[..., corners, :], hits.barycentric)


def hit_matrix(ref_triangles: np.ndarray, hits: SurfaceHits, n_vertices: int, dtype=np.float64) -> sp.csr_matrix:
    """(N, V) sparse barycentric interpolation at the hits: its product with per-vertex values
    (V, C) of the reference is :func:`interpolate_at_hits` (:func:`facerig.method.proxy.barycentric_matrix`)."""
    return barycentric_matrix(ref_triangles[hits.triangles], hits.barycentric, n_vertices, dtype)


def delta_copy(deltas: np.ndarray, ref_triangles: np.ndarray, hits: SurfaceHits, frame: np.ndarray) -> np.ndarray:
    """(S, N, 3) the reference deltas at each hit, mapped by ``frame`` (the baseline)."""
    flat = delta_copy_columns(deltas, ref_triangles, hits, frame)
    return np.ascontiguousarray(flat.reshape(-1, len(deltas), 3).transpose(1, 0, 2))


def delta_copy_columns(deltas: np.ndarray, ref_triangles: np.ndarray, hits: SurfaceHits, frame: np.ndarray):
    """(N, 3S) :func:`delta_copy` with one column per shape and coordinate (column ``3 s + c``:
    coordinate ``c`` of shape ``s``), the layout of the Poisson solve's right-hand sides."""
    # mapped on the reference's vertices, then interpolated (the same, linear, and cheaper)
    d = np.asarray(deltas, dtype=np.float64) @ frame.T
    n_shapes, n_ref = d.shape[:2]
    return hit_matrix(ref_triangles, hits, n_ref) @ d.transpose(1, 0, 2).reshape(n_ref, 3 * n_shapes)


def _frames(vertices: np.ndarray, triangles: np.ndarray) -> np.ndarray:
    """(..., T, 3, 3) Sumner's triangle frames: columns edge 1, edge 2, scaled normal."""
    p = vertices[..., triangles, :]
    e1, e2 = p[..., 1, :] - p[..., 0, :], p[..., 2, :] - p[..., 0, :]
    n = np.cross(e1, e2)
    n = n / np.sqrt(np.maximum(np.linalg.norm(n, axis=-1, keepdims=True), 1e-30))
    return np.stack([e1, e2, n], axis=-1)


def rest_frames_inverse(rest: np.ndarray, triangles: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(T, 3, 3) the inverse of each rest triangle's frame (:func:`deformation_gradients`; zero
    on degenerate triangles) and the (T,) mask of the others."""
    v0 = _frames(rest, triangles)
    det = np.abs(np.linalg.det(v0))
    ok = det > 1e-12 * max(float(np.median(det)), 1e-30)
    inv = np.zeros_like(v0)
    inv[ok] = np.linalg.inv(v0[ok])
    return inv, ok


def deformation_gradients(
    rest: np.ndarray, triangles: np.ndarray, deltas: np.ndarray, rest_inverse: tuple | None = None
) -> np.ndarray:
    """(S, T, 3, 3) per-triangle deformation gradients ``Q`` of each shape (identity on
    degenerate triangles); ``rest_inverse``: :func:`rest_frames_inverse`, when made already."""
    inv, ok = rest_frames_inverse(rest, triangles) if rest_inverse is None else rest_inverse
    q = _frames(rest[None] + deltas, triangles) @ inv[None]
    q[:, ~ok] = np.eye(3)
    return q


def gradient_operator(vertices: np.ndarray, triangles: np.ndarray) -> tuple[sp.csr_matrix, np.ndarray]:
    """The (3T, V) per-triangle gradient of piecewise-linear functions and the triangle areas
    (degenerate triangles have zero rows and zero area)."""
    p = vertices[triangles]
    n = np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0])
    twice = np.linalg.norm(n, axis=1)
    ok = twice > 1e-12 * max(float(np.median(twice)), 1e-30)
    unit = np.zeros_like(n)
    unit[ok] = n[ok] / twice[ok, None]
    rows, cols, vals = [], [], []
    t_idx = np.arange(len(triangles))
    for i in range(3):
        edge = p[:, (i + 2) % 3] - p[:, (i + 1) % 3]  # the edge opposite corner i
        g = np.zeros_like(edge)
        g[ok] = np.cross(unit[ok], edge[ok]) / twice[ok, None]
        for k in range(3):
            rows.append(3 * t_idx + k)
            cols.append(triangles[:, i])
            vals.append(g[:, k])
    shape = (3 * len(triangles), len(vertices))
    grad = sp.csr_matrix((np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))), shape=shape)
    return grad, np.where(ok, 0.5 * twice, 0.0)


@dataclass(frozen=True, eq=False)
class PoissonSolver:
    """The target's factorised system ``(G^T M_T G + w M) d = rhs`` (built once per target)."""

    grad: sp.csr_matrix
    areas: np.ndarray
    pull: np.ndarray
    solve: object

    @classmethod
    def build(cls, vertices: np.ndarray, triangles: np.ndarray, pull: float = COPY_PULL) -> PoissonSolver:
        vertices = np.asarray(vertices, dtype=np.float64)
        grad, areas = gradient_operator(vertices, triangles)
        mass_t = sp.diags(np.repeat(areas, 3))
        lap = (grad.T @ mass_t @ grad).tocsc()
        vert_area = np.bincount(triangles.ravel(), np.repeat(areas / 3.0, 3), minlength=len(vertices))
        vert_area = np.maximum(vert_area, max(float(vert_area.mean()), 1e-30) * 1e-3)
        edges = vertices[triangles] - vertices[np.roll(triangles, 1, axis=1)]
        h2 = max(float(np.mean(np.linalg.norm(edges, axis=2)) ** 2), 1e-30)
        w = pull / h2 * vert_area
        return cls(grad, areas, w, cholesky_columns((lap + sp.diags(w)).tocsc()))

    def carrying_operator(self, reference_triangles: np.ndarray, weights: np.ndarray, n_reference: int):
        """(V, 3 T_ref) sparse ``H``: the gradient term ``G^T M_T b`` of the right-hand side
        as a product ``H @ J`` with the reference triangles' Jacobians (:func:`jacobian_columns`)
        when each target triangle ``t`` takes the Jacobian ``sum_k weights[t, k]
        J[reference_triangles[t, k]]`` ((T, K) both). One sparse product then makes the
        right-hand sides of every shape, without a (S, T, 3, 3) array of the target's size. The
        projection onto each triangle's plane that ``b`` would carry is left out: the rows of
        ``G`` lie in that plane already (``G^T P = G^T``)."""
        n_tri = len(self.areas)
        tri = np.asarray(reference_triangles, dtype=np.int64).reshape(n_tri, -1)
        w = (np.asarray(weights, dtype=np.float64).reshape(tri.shape) * self.areas[:, None]).ravel()
        rows = np.repeat(np.arange(n_tri), tri.shape[1])
        carried = sp.csr_matrix((w, (rows, tri.ravel())), shape=(n_tri, n_reference))
        return sp.hstack([(self.grad[k::3].T @ carried) for k in range(3)], format="csr")

    def solve_columns(self, rhs: np.ndarray) -> np.ndarray:
        """(V, C) solutions of the system for each column of ``rhs`` (V, C), all at once."""
        return self.solve(rhs)


#: Right-hand sides back-substituted together by :func:`cholesky_columns` (four shapes): more at
#: once is no faster and needs CHOLMOD's dense workspace for all of them (156 columns of a 50k-vertex
#: target: 240 MB against 64 MB for twelve).
SOLVE_COLUMNS = 12


def cholesky_columns(matrix: sp.spmatrix):
    """A solver of the symmetric positive-definite sparse ``matrix`` (N, N) for (N, C)
    right-hand sides: CHOLMOD's supernodal Cholesky factorisation (through ``cholespy``), its
    back-substitution of :data:`SOLVE_COLUMNS` columns at a time. On the 100k-triangle scan's
    Poisson system (50k vertices, the 52 shapes' 156 columns) it takes 0.40 + 0.28 CPU s against
    SuperLU's 0.41 + 1.47 s (a symmetric ordering, one column at a time: its own multi-column
    solve is slower still), with the same solutions to 1e-15."""
    from cholespy import CholeskySolverD, MatrixType

    coo = sp.coo_matrix(matrix)
    rows, cols = coo.row.astype(np.int32), coo.col.astype(np.int32)
    factor = CholeskySolverD(matrix.shape[0], rows, cols, coo.data.astype(np.float64), MatrixType.COO)

    def solve(rhs: np.ndarray) -> np.ndarray:
        out = np.empty(rhs.shape, dtype=np.float64)
        for start in range(0, rhs.shape[1], SOLVE_COLUMNS):
            block = np.ascontiguousarray(rhs[:, start : start + SOLVE_COLUMNS], dtype=np.float64)
            solved = np.zeros_like(block)
            factor.solve(block, solved)
            out[:, start : start + SOLVE_COLUMNS] = solved
        return out

    return solve


#: Shapes whose deformation gradients on the reference are made together (a bound on their memory).
SHAPES_PER_SOLVE = 8


def transfer_shapes(
    shapes: ExpressionShapes,
    ref_vertices: np.ndarray,
    ref_triangles: np.ndarray,
    tgt_vertices: np.ndarray,
    tgt_triangles: np.ndarray,
    hits: SurfaceHits,
    method: str = "deformation",
    centre_hits: SurfaceHits | None = None,
    depth_axis=None,
    turn: np.ndarray | None = None,
) -> tuple[ExpressionShapes, dict]:
    """The reference's ``shapes`` on the target.

    Parameters
    ----------
    shapes : ExpressionShapes
        On the reference's vertices.
    ref_vertices, ref_triangles, tgt_vertices, tgt_triangles : arrays
        The two meshes.
    hits : SurfaceHits
        Where each target vertex landed on the reference (the dense registration).
    method : {"deformation", "copy"}
    centre_hits : SurfaceHits, optional
        Where each target triangle's centroid landed (sharper gradients than the corners').
    depth_axis : (3,) array, optional
        The reference's facing direction: the shapes follow the target's proportions across
        the face only (:func:`shape_frame`); without it, along every axis.
    turn : (3, 3) array, optional
        The rotation from the reference to the target when the rig knows it
        (:func:`facerig.method.shape_transfer.shape_turn`); without it, the registration's (:func:`in_plane_frame`).

    Returns
    -------
    ExpressionShapes, dict
        The target's shapes (float32 deltas, its coordinates; a delta under
        :data:`NEGLIGIBLE` of the diagonal is zero) and timings in seconds (``factorise``,
        ``solve``).
    """
    if shapes.inbetweens:  # each inbetween is carried like a shape of its own
        flat, timings = transfer_shapes(
            shapes.flattened(),
            ref_vertices,
            ref_triangles,
            tgt_vertices,
            tgt_triangles,
            hits,
            method,
            centre_hits,
            depth_axis,
            turn,
        )
        return shapes.unflattened(flat), timings
    out, timings = transferred_deltas(
        shapes, ref_vertices, ref_triangles, tgt_vertices, tgt_triangles, hits, method, centre_hits, depth_axis, turn
    )
    return ExpressionShapes(shapes.names, cleaned_deltas(out, tgt_vertices, tgt_triangles), method), timings


def transferred_deltas(
    shapes: ExpressionShapes,
    ref_vertices: np.ndarray,
    ref_triangles: np.ndarray,
    tgt_vertices: np.ndarray,
    tgt_triangles: np.ndarray,
    hits: SurfaceHits,
    method: str = "deformation",
    centre_hits: SurfaceHits | None = None,
    depth_axis=None,
    turn: np.ndarray | None = None,
) -> tuple[np.ndarray, dict]:
    """(S, V, 3) float64 deltas of :func:`transfer_shapes`, before the negligible ones are zeroed."""
    if method not in SHAPE_METHODS:
        raise InputError(f"shape method must be one of {', '.join(SHAPE_METHODS)}, not '{method}'")
    ref_vertices = np.asarray(ref_vertices, dtype=np.float64)
    tgt_vertices = np.asarray(tgt_vertices, dtype=np.float64)
    timings = {"factorise": 0.0, "solve": 0.0}
    if not len(shapes):
        return np.zeros((0, len(tgt_vertices), 3)), timings
    frame = shape_frame(hits, tgt_vertices, depth_axis, turn)
    t0 = time.perf_counter()
    copy = delta_copy_columns(shapes.deltas, ref_triangles, hits, frame)  # (V, 3S)
    if method == "copy":
        timings["solve"] = time.perf_counter() - t0
        return np.ascontiguousarray(copy.reshape(-1, len(shapes), 3).transpose(1, 0, 2)), timings
    n_ref_tri = len(ref_triangles)
    solver = PoissonSolver.build(tgt_vertices, tgt_triangles)
    if centre_hits is not None:  # the gradient where the centroid landed
        carried = solver.carrying_operator(centre_hits.triangles[:, None], np.ones((len(tgt_triangles), 1)), n_ref_tri)
    else:  # the mean of those where the corners landed
        corners = hits.triangles[tgt_triangles]
        carried = solver.carrying_operator(corners, np.full(corners.shape, 1.0 / 3.0), n_ref_tri)
    timings["factorise"] = time.perf_counter() - t0
    t0 = time.perf_counter()
    n_shapes = len(shapes)
    moving = np.flatnonzero(np.abs(shapes.deltas).reshape(n_shapes, -1).max(axis=1) > 0)
    columns = (3 * moving[:, None] + np.arange(3)).ravel()
    rhs = np.empty((len(tgt_vertices), len(columns)))
    rest_inverse = rest_frames_inverse(ref_vertices, ref_triangles)
    for start in range(0, len(moving), SHAPES_PER_SOLVE):
        chunk = moving[start : start + SHAPES_PER_SOLVE]
        cols = slice(3 * start, 3 * start + 3 * len(chunk))
        jac = jacobian_columns(ref_vertices, ref_triangles, shapes.deltas[chunk], frame, rest_inverse)
        rhs[:, cols] = carried @ jac
        rhs[:, cols] += solver.pull[:, None] * copy[:, columns[cols]]
    del copy
    solved = solver.solve_columns(rhs)
    del rhs
    out = np.zeros((n_shapes, len(tgt_vertices), 3))
    out[moving] = solved.reshape(len(tgt_vertices), len(moving), 3).transpose(1, 0, 2)
    timings["solve"] = time.perf_counter() - t0
    return out, timings


def jacobian_columns(
    ref_vertices: np.ndarray,
    ref_triangles: np.ndarray,
    deltas: np.ndarray,
    frame: np.ndarray,
    rest_inverse: tuple | None = None,
):
    """(3 T_ref, 3S) the shapes' deformation gradients less the identity on the reference's
    triangles, in the target's frame (``A (Q - I) A^-1``), laid out for
    :meth:`PoissonSolver.carrying_operator`: row ``k T_ref + r`` holds column ``k`` of triangle
    ``r``'s Jacobian, column ``3 s + c`` its row ``c`` for shape ``s`` (``rest_inverse``:
    :func:`rest_frames_inverse`, when made already)."""
    q = deformation_gradients(ref_vertices, ref_triangles, np.asarray(deltas, dtype=np.float64), rest_inverse)
    q -= np.eye(3)
    # A (Q - I) A^-1 is linear in the nine entries of Q - I: one (9, 9) map for all triangles
    # (numpy's own loop: a BLAS call of this size waits on its threads where cores are busy)
    conjugation = np.einsum("ca,bk->ckab", frame, np.linalg.inv(frame)).reshape(9, 9)
    jac = np.einsum("nj,ij->ni", q.reshape(-1, 9), conjugation).reshape(q.shape)  # (S, T_ref, c, k)
    n_shapes, n_tri = jac.shape[:2]
    return jac.transpose(3, 1, 0, 2).reshape(3 * n_tri, 3 * n_shapes)


def shapes_through_proxy(
    shapes: ExpressionShapes,
    ref_vertices: np.ndarray,
    ref_triangles: np.ndarray,
    target,
    hits: SurfaceHits,
    proxy: Proxy,
    proxy_hits: SurfaceHits,
    proxy_centre_hits: SurfaceHits,
    depth_axis=None,
    turn: np.ndarray | None = None,
) -> tuple[ExpressionShapes, dict]:
    """Deformation transfer onto a dense ``target`` (a :class:`facerig.mesh.FaceMesh`) through
    its ``proxy`` (:func:`facerig.method.proxy.cluster_proxy`): the delta copy on every vertex
    of the target (``hits``), plus what deformation transfer changes from the delta copy, both
    computed on the proxy (``proxy_hits``, ``proxy_centre_hits``) and carried to each vertex
    (:func:`facerig.method.proxy.carry_to_full`). Returns the shapes and timings (``factorise``,
    ``solve``, ``carry``)."""
    if shapes.inbetweens:  # each inbetween is carried like a shape of its own
        flat, timings = shapes_through_proxy(
            shapes.flattened(),
            ref_vertices,
            ref_triangles,
            target,
            hits,
            proxy,
            proxy_hits,
            proxy_centre_hits,
            depth_axis,
            turn,
        )
        return shapes.unflattened(flat), timings
    pv, pt = proxy.mesh.vertices, proxy.mesh.triangles
    solved, timings = transferred_deltas(
        shapes,
        ref_vertices,
        ref_triangles,
        pv,
        pt,
        proxy_hits,
        "deformation",
        proxy_centre_hits,
        depth_axis,
        turn,
    )
    copied, _ = transferred_deltas(
        shapes, ref_vertices, ref_triangles, pv, pt, proxy_hits, "copy", None, depth_axis, turn
    )
    t0 = time.perf_counter()
    full = delta_copy_f32(shapes.deltas, ref_triangles, hits, shape_frame(hits, target.vertices, depth_axis, turn))
    carry_to_full((solved - copied).astype(np.float32), proxy, target, add_to=full)
    timings["carry"] = time.perf_counter() - t0
    cleaned = cleaned_deltas(full, target.vertices, target.triangles)
    return ExpressionShapes(shapes.names, cleaned, "deformation"), timings


def delta_copy_f32(deltas: np.ndarray, ref_triangles: np.ndarray, hits: SurfaceHits, frame: np.ndarray) -> np.ndarray:
    """(S, N, 3) float32 :func:`delta_copy`, one shape at a time (no float64 (S, N, 3) array)."""
    out = np.empty((len(deltas), len(hits.triangles), 3), np.float32)
    at_hits = hit_matrix(ref_triangles, hits, np.shape(deltas)[1], np.float32)
    lin = frame.T.astype(np.float32)
    for s in range(len(deltas)):  # mapped on the reference's vertices (fewer), then interpolated
        out[s] = at_hits @ (np.asarray(deltas[s], np.float32) @ lin)
    return out


#: Components below this (the square root of float32's smallest normal number) count as zero
#: in :func:`row_norms`: their squares would be subnormal, which the processor computes a
#: hundred times slower (a scan's carried shapes are mostly such components, 1e-20 and less,
#: where the Poisson solve left them: 4 of the 6 s of cleaning 52 shapes on 750k vertices).
SQUARE_TINY = np.float32(np.sqrt(np.finfo(np.float32).tiny))


def row_norms(x: np.ndarray) -> np.ndarray:
    """(N,) Euclidean norms of the rows of ``x`` (N, 3), in its dtype (no (N, 3) temporary;
    the squares summed in the order x, y, z, as ``einsum("ij,ij->i")`` does, twice as fast).
    Components smaller than :data:`SQUARE_TINY` are left out of the sum: a norm with one
    larger component is the same bits, one without any is zero instead of 1e-19 or less."""
    s = np.zeros(len(x), x.dtype)
    for c in range(x.shape[1]):
        col = x[:, c]
        col = np.where(np.abs(col) < SQUARE_TINY, x.dtype.type(0), col)
        s += col * col
    return np.sqrt(s, out=s)


def despiked(deltas: np.ndarray, edges: np.ndarray, diagonal: float, degree: np.ndarray | None = None) -> int:
    """Give each spike of one shape's (V, 3) ``deltas`` (:data:`SPIKE_RATIO`) its neighbours'
    median motion, in place; ``edges`` (E, 2) the mesh's, ``degree`` (V,) how many of them each
    vertex has (counted when not given). Returns how many vertices changed."""
    if degree is None:
        degree = np.bincount(edges.ravel(), minlength=len(deltas))
    return len(_despiked(deltas, edges, diagonal, edge_incidence(edges, degree))[0])


def edge_incidence(edges: np.ndarray, degree: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``(degree, starts, edge ids)``: the edges of vertex ``v`` are
    ``ids[starts[v] : starts[v] + degree[v]]`` (``degree``: how many edges each vertex has)."""
    starts = np.concatenate([[0], np.cumsum(degree)[:-1]])
    return degree, starts, np.argsort(edges.ravel(), kind="stable") // 2


def _edges_of(vertices: np.ndarray, incidence) -> np.ndarray:
    """The ids of the edges touching any of ``vertices``, sorted, each once."""
    degree, starts, ids = incidence
    count = degree[vertices]
    first = np.cumsum(count) - count
    # every edge is listed at both its ends: len(ids) // 2 edges; a mask, not np.unique (no sort)
    return used_vertices(len(ids) // 2, ids[np.arange(int(count.sum())) + np.repeat(starts[vertices] - first, count)])


def _despiked(deltas, edges, diagonal, incidence) -> tuple[np.ndarray, np.ndarray]:
    """:func:`despiked`, given the mesh's :func:`edge_incidence`, returning the spikes and the
    (V,) motion of every vertex before (of the others, after: only the spikes change)."""
    size = row_norms(deltas)
    # a spike moves, or all its neighbours move, by more than half SPIKE_MIN (it differs from
    # each by more than SPIKE_MIN): only the edges touching such motion are read (found from
    # the moving vertices, a few per cent of a shape's, not by a pass over every edge)
    moving = size > 0.5 * SPIKE_MIN * diagonal
    if not moving.any():
        return np.zeros(0, np.int64), size
    degree = incidence[0]
    near = edges[_edges_of(np.flatnonzero(moving), incidence)]
    diff = row_norms(deltas[near[:, 0]] - deltas[near[:, 1]])
    nearest = np.full(len(deltas), np.inf, np.float32)
    np.minimum.at(nearest, near[:, 0], diff)
    np.minimum.at(nearest, near[:, 1], diff)
    # a still vertex with a still neighbour is no spike: a spike has every edge read
    every_edge_read = np.bincount(near.ravel(), minlength=len(deltas)) == degree
    spikes = np.flatnonzero(
        every_edge_read & (nearest > SPIKE_RATIO * size) & (nearest > SPIKE_MIN * diagonal) & np.isfinite(nearest)
    )
    if len(spikes):
        around = edges[_edges_of(spikes, incidence)]
        pairs = np.concatenate([around, around[:, ::-1]])
        pairs = pairs[np.isin(pairs[:, 0], spikes)]
        medians = [np.median(deltas[pairs[pairs[:, 0] == v, 1]], axis=0) for v in spikes]
        deltas[spikes] = np.asarray(medians, dtype=deltas.dtype)
    return spikes, size


def cleaned_deltas(deltas: np.ndarray, vertices: np.ndarray, triangles: np.ndarray | None = None) -> np.ndarray:
    """float32 ``deltas`` without spikes (:func:`despiked`, when the ``triangles`` are given)
    and with the negligible ones (:data:`NEGLIGIBLE`) zero (float32 ``deltas`` are changed in
    place)."""
    diagonal = float(np.linalg.norm(np.ptp(vertices, axis=0)))
    out = deltas.astype(np.float32, copy=False)
    edges = None if triangles is None or not len(triangles) else mesh_edges(triangles)[0]
    if edges is not None:
        incidence = edge_incidence(edges, np.bincount(edges.ravel(), minlength=out.shape[1]))

    def clean(s):
        if edges is None:
            size = row_norms(out[s])
        else:  # the motion despiked measured, again at the spikes only
            spikes, size = _despiked(out[s], edges, diagonal, incidence)
            size[spikes] = row_norms(out[s][spikes])
        np.copyto(out[s], np.float32(0.0), where=(size < NEGLIGIBLE * diagonal)[:, None])

    # one shape at a time (no (S, V) temporaries), two at once: each shape's rows are its own
    if len(out):
        for _ in blocks_in_order(clean, len(out), 1):
            pass
    return out
