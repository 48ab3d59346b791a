"""The reference's expression shapes carried onto the target (:mod:`facerig.method.shapes`, after
the dense registration).

Which shapes (:func:`chosen_shapes`); where each target vertex and triangle centroid finds its
motion on the reference: the reference fitted onto the target through the warp, surface-aware at
the lips and lids (:func:`shape_correspondence`, :func:`shape_match`,
:mod:`facerig.method.correspond`); the turn between the two heads' frames when both lie in their
axes (:func:`shape_turn`); then deformation transfer (:func:`transfer_reference_shapes`), for a
scan through a proxy (:func:`proxy_shapes`), and the shapes of a head cut from a body embedded
in the whole mesh (:func:`embed_shapes`).
"""

from __future__ import annotations

import time
from dataclasses import replace
from typing import TYPE_CHECKING

import numpy as np

from facerig.errors import InputError
from facerig.mesh import FaceMesh
from facerig.method.correspond import LANDMARKS, fit_reference
from facerig.method.orient import frame_rotation, parse_axis
from facerig.method.pose import Pose
from facerig.method.proxy import PROXY_ABOVE, PROXY_TRIANGLES, proxy_of
from facerig.method.refine import Refinement
from facerig.method.shapes import ExpressionShapes, shapes_through_proxy, transfer_shapes
from facerig.method.transfer import SurfaceHits, Warp3D, closest_points

if TYPE_CHECKING:
    from facerig.references.package import Reference


def chosen_shapes(reference: Reference, choice) -> ExpressionShapes | None:
    """The reference's shapes picked by ``choice`` (``"all"``, ``"none"`` or names); ``None``
    when there is nothing to transfer."""
    if choice == "none" or reference.shapes is None:
        if choice not in ("all", "none"):
            raise InputError(f"reference '{reference.name}' has no expression shapes (asked for {', '.join(choice)})")
        return None
    return reference.shapes if choice == "all" else reference.shapes.select(choice)


def shape_turn(pose: Pose, reference: Reference) -> np.ndarray | None:
    """The rotation that takes the reference's shapes into the target's coordinates, when both
    heads lie in axis-aligned frames: the reference's declared axes, and the target's pose
    given or found to be its file's axes (``"given"``, ``"auto-axis"``, within
    :data:`facerig.method.pose.SNAP_DEG`); None for a head turned in its file, whose shapes
    take the registration's own rotation (:func:`facerig.method.shapes.in_plane_frame`).

    Measured with benchmarks/expressions.py, seed 0: the registration's rotation turned the
    shapes of five ICT identities that are not turned 0.7 to 1.9 degrees (with the true
    correspondence too), 9.4 % of the motion off on average against 9.0 % with this one."""
    if pose.method not in ("given", "auto-axis"):
        return None
    return pose.rotation.T @ frame_rotation(reference.facing, reference.up)


def transfer_reference_shapes(
    warp: Warp3D,
    hits: SurfaceHits,
    target: FaceMesh,
    reference: Reference,
    shapes: ExpressionShapes,
    options,
    refinement: Refinement | None = None,
    feature_points: dict | None = None,
    turn: np.ndarray | None = None,
) -> tuple[ExpressionShapes, dict]:
    """The reference's ``shapes`` on the target (:func:`facerig.method.shapes.transfer_shapes`),
    through the surface-aware correspondence of :func:`shape_correspondence` (or, given a
    ``refinement``, through ``hits`` and the refined surface), the target triangles' gradients
    taken where their centroids land on the reference; ``turn``: :func:`shape_turn`.

    A target of more than :data:`facerig.method.proxy.PROXY_ABOVE` triangles gets them through
    a proxy of about :data:`facerig.method.proxy.PROXY_TRIANGLES` (:func:`proxy_shapes`).
    """
    if options.shape_method == "deformation" and target.n_triangles > PROXY_ABOVE:
        return proxy_shapes(warp, target, reference, shapes, options, feature_points=feature_points, turn=turn)
    if refinement is None:
        hits, centre_hits = shape_correspondence(warp, target, reference, feature_points)
    else:
        centre_hits = closest_points(refinement.mesh, _centroids(target))
    return transfer_shapes(
        shapes,
        reference.mesh.vertices,
        reference.mesh.triangles,
        target.vertices,
        target.triangles,
        hits,
        options.shape_method,
        centre_hits,
        parse_axis(reference.facing),
        turn,
    )


def in_reference_frame(warp: Warp3D, mesh: FaceMesh) -> tuple[np.ndarray, np.ndarray]:
    """A target mesh's vertices and unit vertex normals carried into the reference's
    coordinates by the warp (the normals through a step of a thousandth of the diagonal)."""
    back = warp.target_to_source(mesh.vertices)
    step = 1e-3 * mesh.diagonal
    normals = warp.target_to_source(mesh.vertices + step * mesh.vertex_normals) - back
    return back, normals / np.maximum(np.linalg.norm(normals, axis=1, keepdims=True), 1e-30)


def shape_landmarks(warp: Warp3D, reference: Reference, feature_points: dict | None):
    """The fit's soft landmarks (:data:`facerig.method.correspond.LANDMARKS`): the reference
    vertex nearest each of those feature points the reference has, and the target's feature
    point in the reference's coordinates; ``None`` without target feature points."""
    names = [n for n in LANDMARKS if n in reference.feature_points and n in (feature_points or {})]
    if not names:
        return None
    at = np.array([reference.feature_points[n] for n in names], np.float64)
    ids = np.argmin(((reference.mesh.vertices[None] - at[:, None]) ** 2).sum(axis=2), axis=1)
    return ids, warp.target_to_source(np.array([feature_points[n] for n in names], np.float64))


def shape_match(warp: Warp3D, mesh: FaceMesh, reference: Reference, feature_points: dict | None = None):
    """The reference fitted onto ``mesh`` (:func:`facerig.method.correspond.fit_reference`),
    with the mesh's vertices and normals in the reference's coordinates; the target's
    ``feature_points`` at the jaw as soft landmarks (:func:`shape_landmarks`)."""
    back, normals = in_reference_frame(warp, mesh)
    landmarks = shape_landmarks(warp, reference, feature_points)
    return fit_reference(reference.mesh, back, mesh.triangles, normals, landmarks=landmarks), back, normals


def shape_correspondence(
    warp: Warp3D, mesh: FaceMesh, reference: Reference, feature_points: dict | None = None
) -> tuple[SurfaceHits, SurfaceHits]:
    """Where the shapes find each vertex and each triangle centroid of ``mesh`` on the
    reference: surface-aware at the lips and lids (:mod:`facerig.method.correspond`)."""
    match, back, normals = shape_match(warp, mesh, reference, feature_points)
    return match.mesh_hits(back, mesh.triangles, normals)


def _centroids(mesh: FaceMesh) -> np.ndarray:
    v, t = mesh.vertices, mesh.triangles
    return (v[t[:, 0]] + v[t[:, 1]] + v[t[:, 2]]) / 3.0


#: Candidate triangles of the shapes' projection of each vertex of a target shaped through a proxy.
PROXY_CANDIDATES = 8


def proxy_shapes(
    warp: Warp3D,
    target: FaceMesh,
    reference: Reference,
    shapes: ExpressionShapes,
    options,
    n_triangles: int = PROXY_TRIANGLES,
    feature_points: dict | None = None,
    turn: np.ndarray | None = None,
) -> tuple[ExpressionShapes, dict]:
    """The shapes of a dense target through a clustered proxy of it
    (:func:`facerig.method.proxy.cluster_proxy`): the delta copy on every vertex of the
    target, plus what deformation transfer changes from the delta copy, solved on the proxy
    and carried to each vertex (:func:`facerig.method.proxy.carry_to_full`), all through the
    reference fitted onto the proxy (:func:`shape_match`). The Poisson solve's and the fit's
    cost stay those of the proxy."""
    t0 = time.perf_counter()
    proxy = proxy_of(target, n_triangles)
    pmesh = proxy.mesh
    match, back, normals = shape_match(warp, pmesh, reference, feature_points)
    p_hits, p_centres = match.mesh_hits(back, pmesh.triangles, normals)
    back, normals = in_reference_frame(warp, target)
    # every vertex of the scan: fewer candidate triangles (the reference is the coarser mesh)
    dense = replace(match, options=replace(match.options, candidates=PROXY_CANDIDATES))
    hits, _ = dense.mesh_hits(back, target.triangles, normals, centres=False)
    built = time.perf_counter() - t0
    shapes, timings = shapes_through_proxy(
        shapes,
        reference.mesh.vertices,
        reference.mesh.triangles,
        target,
        hits,
        proxy,
        p_hits,
        p_centres,
        parse_axis(reference.facing),
        turn,
    )
    return shapes, {"proxy": built, **timings}


def embed_shapes(shapes, rows: np.ndarray):
    """Expression shapes made on the rows selected, with no motion on the others."""
    if shapes is None or rows.all():
        return shapes

    def embedded(d):
        full = np.zeros((d.shape[0], len(rows), 3), dtype=np.float32)
        full[:, rows] = d
        return full

    if not shapes.inbetweens:
        return replace(shapes, deltas=embedded(shapes.deltas))
    return replace(shapes, deltas=embedded(shapes.deltas), inbetween_deltas=embedded(shapes.inbetween_deltas))
