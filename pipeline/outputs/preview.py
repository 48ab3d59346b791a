"""Preview pictures of a rigged face: shaded front (and side) views with the feature points and
the skin weights painted on, so a rig can be judged by eye.

Rendering is the depth step's orthographic ray casting (:func:`facerig.method.depth.cast_rays`),
with Lambert shading; weights are shown as the colour of the most influential joint, faded by its weight.
"""

from __future__ import annotations

import numpy as np
import trimesh
from PIL import Image, ImageDraw

from facerig.mesh import FaceMesh
from facerig.method.depth import Framing, cast_rays
from facerig.method.orient import orientation, rotation_orientation

# a palette of 24 well-separated colours, for joints
_PALETTE = (
    np.array(
        [
            [230, 25, 75],
            [60, 180, 75],
            [255, 225, 25],
            [0, 130, 200],
            [245, 130, 48],
            [145, 30, 180],
            [70, 240, 240],
            [240, 50, 230],
            [210, 245, 60],
            [250, 190, 212],
            [0, 128, 128],
            [220, 190, 255],
            [170, 110, 40],
            [255, 250, 200],
            [128, 0, 0],
            [170, 255, 195],
            [128, 128, 0],
            [255, 215, 180],
            [0, 0, 128],
            [128, 128, 128],
            [255, 99, 71],
            [46, 139, 87],
            [106, 90, 205],
            [218, 165, 32],
        ],
        dtype=np.float64,
    )
    / 255.0
)


def _view_rotation(view: str) -> np.ndarray:
    if view == "front":
        return np.eye(3)
    if view == "side":  # the subject's right profile: look along +x
        return np.array([[0.0, 0.0, -1.0], [0.0, 1.0, 0.0], [1.0, 0.0, 0.0]])
    raise ValueError(f"unknown view '{view}' (front or side)")


def render_view(
    mesh: FaceMesh,
    *,
    size: int = 512,
    facing: str | None = None,
    up: str | None = None,
    view: str = "front",
    vertex_colors: np.ndarray | None = None,
    points: dict | None = None,
    point_color=(255, 0, 0),
    background=(0.12, 0.12, 0.12),
    rotation: np.ndarray | None = None,
) -> Image.Image:
    """An orthographic shaded picture of ``mesh``.

    Parameters
    ----------
    mesh : FaceMesh
    size : int
        Picture width and height in pixels.
    facing, up : str, optional
        The mesh's axes (as in :func:`facerig.method.depth.frontal_depth`).
    view : {"front", "side"}
    vertex_colors : (V, 3) float array in [0, 1], optional
        Colours interpolated over the triangles (grey when absent).
    points : dict of str to (3,) array, optional
        Points to draw (feature points), in mesh coordinates.
    background : RGB in [0, 1]
    rotation : (3, 3) array, optional
        The mesh's pose (``canonical = R @ p``, any rotation: a rig's ``result.rotation``);
        it overrides ``facing`` and ``up``.
    """
    o = orientation(facing, up, mesh.up_axis) if rotation is None else rotation_orientation(rotation)
    r = _view_rotation(view)
    v = o.to_canonical(mesh.vertices) @ r.T
    m = FaceMesh(v, mesh.triangles)
    lo, hi = m.bounds
    half = 0.52 * max(hi[0] - lo[0], hi[1] - lo[1])
    c = (lo[:2] + hi[:2]) / 2
    framing = Framing(tuple(c), float(half), float(hi[2] + 1.0 + 0.1 * m.diagonal), int(size))
    triangle, hit_points = cast_rays(m, framing)
    ray = np.flatnonzero(triangle.ravel() >= 0)  # the pixels that see the mesh
    tri, loc = triangle.ravel()[ray], hit_points.reshape(-1, 3)[ray]
    img = np.tile(np.asarray(background, dtype=np.float64), (size * size, 1))
    n = m.triangle_normals[tri]
    light = np.array([0.35, 0.45, 0.82])
    light /= np.linalg.norm(light)
    shade = 0.25 + 0.75 * np.abs(n @ light)
    if vertex_colors is not None:
        bary = trimesh.triangles.points_to_barycentric(m.vertices[m.triangles[tri]], loc)
        bary = np.nan_to_num(np.clip(bary, 0, 1), nan=1 / 3)
        col = np.einsum("pk,pkc->pc", bary, np.asarray(vertex_colors, dtype=np.float64)[m.triangles[tri]])
    else:
        col = np.full((len(tri), 3), 0.78)
    img[ray] = col * shade[:, None]
    pic = Image.fromarray((np.clip(img, 0, 1) * 255).astype(np.uint8).reshape(size, size, 3))
    if points:
        draw = ImageDraw.Draw(pic)
        rad = max(2, size // 160)
        for p in points.values():
            q = o.to_canonical(np.asarray(p)[None])[0] @ r.T
            px = ((q[0] - c[0]) / (2 * half) + 0.5) * size
            py = (0.5 - (q[1] - c[1]) / (2 * half)) * size
            draw.ellipse([px - rad, py - rad, px + rad, py + rad], fill=tuple(point_color), outline=(255, 255, 255))
    return pic


def joint_colors(weights: np.ndarray) -> np.ndarray:
    """(V, 3) colours of one joint's weights: a white-blue-red ramp (0, 0.5, 1)."""
    w = np.clip(np.asarray(weights, dtype=np.float64), 0.0, 1.0)[:, None]
    low, mid, high = np.array([0.92, 0.92, 0.92]), np.array([0.24, 0.43, 0.9]), np.array([0.9, 0.16, 0.12])
    return np.where(w < 0.5, low + (mid - low) * (w * 2), mid + (high - mid) * (w * 2 - 1))


def weight_colors(weights, joint_names=None) -> np.ndarray:
    """(V, 3) colours: the palette colour of each vertex's strongest joint, faded to grey by
    its weight (the root, joint 0, is grey)."""
    dense = np.asarray(weights.todense() if hasattr(weights, "todense") else weights, dtype=np.float64)
    top = dense.argmax(axis=1)
    w = dense.max(axis=1)
    base = _PALETTE[(top - 1) % len(_PALETTE)]
    base[top == 0] = 0.78
    grey = np.full_like(base, 0.78)
    return grey + (base - grey) * w[:, None]


def preview_rig(result, size: int = 512) -> Image.Image:
    """Front and side views of a rigged face: feature points on the left pair, weights on the right."""
    mesh = result.mesh
    kw = dict(size=size, rotation=result.rotation)
    cols = weight_colors(result.weights)
    pics = [
        render_view(mesh, points=result.feature_points, **kw),
        render_view(mesh, points=result.feature_points, view="side", **kw),
        render_view(mesh, vertex_colors=cols, **kw),
        render_view(mesh, vertex_colors=cols, view="side", **kw),
    ]
    out = Image.new("RGB", (size * len(pics), size))
    for i, p in enumerate(pics):
        out.paste(p, (i * size, 0))
    return out
