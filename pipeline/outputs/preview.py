"""Preview pictures of a rigged face: shaded front (and side) views with the feature points and
the skin weights painted on, so a rig can be judged by eye; and the pictures of the
registration (depth images, watershed segmentations) that the review page shows.

Rendering is the depth step's orthographic ray casting (:func:`facerig.method.depth.cast_rays`),
with Lambert shading. The weights are painted as the blend of every joint's colour by its weight (the root,
which holds what no feature point moves, is grey; every other joint has a saturated colour of
its own, :func:`joint_palette`). Feature points are labelled, hidden where the surface is in
front of them, and coloured by their confidence when the rig has one
(:func:`feature_point_confidence`), else drawn in one neutral colour, as the legend says.
"""

from __future__ import annotations

import colorsys
from collections.abc import Mapping

import numpy as np
import trimesh
from PIL import Image, ImageDraw, ImageFont

from facerig.mesh import FaceMesh
from facerig.method.depth import Framing, cast_rays
from facerig.method.orient import orientation, rotation_orientation

#: Colour of the root joint (and of skin no feature point moves), RGB in [0, 1].
ROOT_COLOR = (0.78, 0.78, 0.78)
#: Colour of feature points when the rig has no confidence for them.
NEUTRAL_POINT_COLOR = (0.92, 0.96, 1.0)
#: The weight heat map (a joint's weight 0 to 1): blue, cyan, green, yellow, red, as in the
#: paper's figures. ``(position, (r, g, b))``; the review page uses the same stops.
HEAT_STOPS = (
    (0.0, (0.16, 0.22, 0.78)),
    (0.25, (0.1, 0.65, 0.95)),
    (0.5, (0.2, 0.8, 0.3)),
    (0.75, (0.98, 0.85, 0.15)),
    (1.0, (0.88, 0.12, 0.1)),
)
#: Confidence of a feature point, 0 (red) to 1 (green).
CONFIDENCE_STOPS = ((0.0, (0.9, 0.15, 0.12)), (0.5, (0.98, 0.8, 0.15)), (1.0, (0.15, 0.75, 0.3)))
#: What a report or result calls a per-feature-point confidence: ``{"confidence":
#: {"feature_points": {name: value}}}`` or ``{"feature_point_confidence": {name: value}}``.
CONFIDENCE_FIELDS = (("confidence", "feature_points"), ("feature_point_confidence",))


def ramp(values, stops=HEAT_STOPS) -> np.ndarray:
    """``(n, 3)`` colours of ``values`` (clipped to the stops' range) on a piecewise-linear ramp."""
    x = np.asarray(values, dtype=np.float64).ravel()
    pos = np.array([p for p, _ in stops])
    cols = np.array([c for _, c in stops])
    return np.column_stack([np.interp(x, pos, cols[:, k]) for k in range(3)])


def joint_colors(weights: np.ndarray) -> np.ndarray:
    """(V, 3) colours of one joint's weights on the heat map :data:`HEAT_STOPS` (blue 0, red 1)."""
    return ramp(np.clip(weights, 0.0, 1.0))


#: Colours of the joints after the root: Kelly's colours of maximum contrast, without white,
#: black, grey and the darkest (they would read as shading), in his order (any first few are
#: as far apart as can be).
KELLY_COLORS = (
    "F3C300", "875692", "F38400", "A1CAF1", "BE0032", "C2B280", "008856", "E68FAC", "0067A5", "F99379",
    "604E97", "F6A600", "B3446C", "DCD300", "882D17", "8DB600", "E25822", "00A4A6", "1F3FBF", "D9A0F0",
)  # fmt: skip


def joint_palette(joint_names) -> np.ndarray:
    """``(J, 3)`` colours, RGB in [0, 1], one per joint, all distinct: the root is grey
    (:data:`ROOT_COLOR`), the next twenty joints take :data:`KELLY_COLORS`, any further ones the
    saturated colour farthest from every colour taken so far; no colour is grey or white, so no
    joint looks like unweighted skin.
    """
    names = list(joint_names)
    out = np.empty((len(names), 3))
    taken = [np.array(ROOT_COLOR), np.ones(3)]
    candidates = np.array(
        [colorsys.hsv_to_rgb(h / 24, s, v) for h in range(24) for s in (0.6, 0.95) for v in (0.6, 0.95)]
    )
    k = 0
    for j, name in enumerate(names):
        if j == 0 or name == "root":
            out[j] = ROOT_COLOR
            continue
        if k < len(KELLY_COLORS):
            out[j] = [int(KELLY_COLORS[k][i : i + 2], 16) / 255.0 for i in (0, 2, 4)]
        else:
            gap = np.linalg.norm(candidates[:, None] - np.array(taken)[None], axis=2).min(axis=1)
            out[j] = candidates[int(np.argmax(gap))]
        taken.append(out[j])
        k += 1
    return out


def weight_colors(weights, joint_names=None) -> np.ndarray:
    """(V, 3) colours: every joint's palette colour (:func:`joint_palette`) blended by its weight."""
    dense = np.asarray(weights.todense() if hasattr(weights, "todense") else weights, dtype=np.float64)
    names = list(joint_names) if joint_names is not None else [f"joint{j}" for j in range(dense.shape[1])]
    return np.clip(dense @ joint_palette(names), 0.0, 1.0)


def feature_point_confidence(source) -> dict | None:
    """The per-feature-point confidence (``{name: value in [0, 1]}``) of a rig report or a
    :class:`~facerig.result.RigResult`, or ``None`` when it has none.

    Looked for under the names of :data:`CONFIDENCE_FIELDS`, as keys of a report (a mapping) or
    attributes of a result (a mapping, or an object with a ``feature_points`` mapping).
    """
    for path in CONFIDENCE_FIELDS:
        node = source
        for key in path:
            if isinstance(node, Mapping):
                node = node.get(key)
            else:
                node = getattr(node, key, None)
            if node is None:
                break
        if isinstance(node, Mapping) and node:
            try:
                return {str(k): float(v) for k, v in node.items() if v is not None}
            except (TypeError, ValueError):
                continue
    return None


def point_colors(names, confidence: dict | None) -> dict:
    """``{name: (r, g, b) 0..255}``: by confidence (:data:`CONFIDENCE_STOPS`) when given, else neutral."""
    out = {}
    for name in names:
        c = None if confidence is None else confidence.get(name)
        rgb = NEUTRAL_POINT_COLOR if c is None else ramp([c], CONFIDENCE_STOPS)[0]
        out[name] = tuple(int(round(255 * x)) for x in rgb)
    return out


def _font(px: int):
    return ImageFont.load_default(size=max(8, int(px)))


def _view_rotation(view: str) -> np.ndarray:
    if view == "front":
        return np.eye(3)
    if view == "side":  # the subject's left profile (+x): the camera looks along -x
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
    point_colors: dict | None = None,
    labels: bool = False,
    background=(0.12, 0.12, 0.12),
    rotation: np.ndarray | None = None,
    frame: np.ndarray | None = None,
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
        Points to draw (feature points), in mesh coordinates. A point the surface hides (on the
        far side of the head in this view) is not drawn.
    point_color : RGB 0..255
        Colour of every point, unless ``point_colors`` gives one for it.
    point_colors : dict of str to RGB 0..255, optional
    labels : bool
        Write each visible point's name beside it.
    background : RGB in [0, 1]
    rotation : (3, 3) array, optional
        The mesh's pose (``canonical = R @ p``, any rotation: a rig's ``result.rotation``);
        it overrides ``facing`` and ``up``.
    frame : (N, 3) array, optional
        Points (mesh coordinates) whose extent the picture shows: the head of a whole
        character (default: the whole mesh).
    """
    o = orientation(facing, up, mesh.up_axis) if rotation is None else rotation_orientation(rotation)
    r = _view_rotation(view)
    v = o.to_canonical(mesh.vertices) @ r.T
    m = FaceMesh(v, mesh.triangles)
    lo, hi = m.bounds.copy()
    if frame is not None:
        shown = o.to_canonical(np.asarray(frame, dtype=np.float64)) @ r.T
        lo[:2], hi[:2] = shown[:, :2].min(axis=0), shown[:, :2].max(axis=0)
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
        zbuf = np.full(size * size, -np.inf)
        zbuf[ray] = loc[:, 2]
        _draw_points(
            pic, points, zbuf.reshape(size, size), o, r, c, half, m.diagonal, point_color, point_colors, labels
        )
    return pic


def _draw_points(pic, points, zbuf, o, r, c, half, diagonal, point_color, point_colors, labels) -> None:
    """Draw the points the surface does not hide: a point is hidden when even the farthest
    surface hit about its pixel (3 x 3) is nearer than it by 1.5 % of the diagonal (the nearest
    hit there would hide a point on a steep side, such as the jaw points seen from the front)."""
    size = pic.size[0]
    draw = ImageDraw.Draw(pic)
    rad = max(2, size // 128)
    font = _font(size / 40) if labels else None
    tol = 0.015 * diagonal
    for name, p in points.items():
        q = o.to_canonical(np.asarray(p, dtype=np.float64)[None])[0] @ r.T
        px = ((q[0] - c[0]) / (2 * half) + 0.5) * size
        py = (0.5 - (q[1] - c[1]) / (2 * half)) * size
        row, col = int(np.clip(py, 0, size - 1)), int(np.clip(px, 0, size - 1))
        window = zbuf[max(0, row - 1) : row + 2, max(0, col - 1) : col + 2]
        hits = window[np.isfinite(window)]
        if hits.size and q[2] < hits.min() - tol:
            continue  # behind the surface
        fill = tuple((point_colors or {}).get(name, point_color))
        draw.ellipse([px - rad, py - rad, px + rad, py + rad], fill=fill, outline=(0, 0, 0))
        if font is not None:  # labels point away from the middle, so left and right do not collide
            width = draw.textlength(name, font=font) + rad + 4
            left = px < size / 2 and px > width or px + width > size  # but never off the picture
            x, anchor = (px - rad - 2, "rm") if left else (px + rad + 2, "lm")
            draw.text((x, py), name, font=font, anchor=anchor, fill=(255,) * 3, stroke_width=2, stroke_fill=(0, 0, 0))


def _titled(pic: Image.Image, title: str) -> Image.Image:
    size = pic.size[0]
    bar = max(14, size // 22)
    out = Image.new("RGB", (pic.size[0], pic.size[1] + bar), (24, 24, 24))
    out.paste(pic, (0, bar))
    ImageDraw.Draw(out).text((6, bar // 2), title, font=_font(bar * 0.7), fill=(235, 235, 235), anchor="lm")
    return out


def legend(joint_names, palette: np.ndarray, width: int, confidence: dict | None) -> Image.Image:
    """The legend strip under a preview: one swatch per joint, and the feature points' colours."""
    names = list(joint_names)
    fs = max(10, width // 110)
    font = _font(fs)
    cell_w = max(fs * 11, 1)
    cols = max(1, (width - 20) // cell_w)
    rows = -(-len(names) // cols)
    line = fs + 8
    height = 10 + line * (rows + 2) + 10
    out = Image.new("RGB", (width, height), (24, 24, 24))
    d = ImageDraw.Draw(out)
    d.text(
        (10, 10),
        "weights: each joint's colour, blended by its weight (root grey: not moved)",
        font=font,
        fill=(235,) * 3,
    )
    for i, name in enumerate(names):
        x = 10 + (i % cols) * cell_w
        y = 10 + line * (1 + i // cols)
        rgb = tuple(int(round(255 * v)) for v in palette[i])
        d.rectangle([x, y + 2, x + fs, y + 2 + fs], fill=rgb, outline=(0, 0, 0))
        d.text((x + fs + 5, y + 1), name, font=font, fill=(220,) * 3)
    y = 10 + line * (rows + 1) + 4
    if confidence is None:
        d.ellipse([10, y + 2, 10 + fs, y + 2 + fs], fill=tuple(int(255 * v) for v in NEUTRAL_POINT_COLOR), outline=0)
        text = "feature points: the rig has no per-point confidence, so all are in one colour; far-side points hidden"
        d.text((16 + fs, y + 1), text, font=font, fill=(220,) * 3)
    else:
        d.text((10, y + 1), "feature point confidence:  0", font=font, fill=(220,) * 3)
        x0 = 10 + int(d.textlength("feature point confidence:  0", font=font)) + 6
        bar = ramp(np.linspace(0, 1, 160), CONFIDENCE_STOPS)
        for k, rgb in enumerate(bar):
            d.line([x0 + k, y + 2, x0 + k, y + 2 + fs], fill=tuple(int(255 * v) for v in rgb))
        d.text((x0 + 166, y + 1), "1   (far-side points hidden)", font=font, fill=(220,) * 3)
    return out


def preview_rig(result, size: int = 512, confidence: dict | None = None) -> Image.Image:
    """Front and side views of a rigged face, titled, with a legend strip below.

    Left pair: the feature points, labelled, coloured by confidence (``confidence``, else the
    result's own, :func:`feature_point_confidence`; neutral when neither has one), hidden where
    the surface is in front of them. Right pair: the weights (:func:`weight_colors`). On a whole
    character (the rig's head found on a body) the views show the head.
    """
    mesh = result.mesh
    conf = confidence if confidence is not None else feature_point_confidence(result)
    kw = dict(size=size, rotation=result.rotation, frame=head_frame(result))
    palette = joint_palette(result.joint_names)
    cols = weight_colors(result.weights, result.joint_names)
    fp = dict(points=result.feature_points, point_colors=point_colors(result.feature_points, conf), labels=True)
    pics = [
        _titled(render_view(mesh, **fp, **kw), "front: feature points"),
        _titled(render_view(mesh, view="side", **fp, **kw), "side (subject's left): feature points"),
        _titled(render_view(mesh, vertex_colors=cols, **kw), "front: weights"),
        _titled(render_view(mesh, vertex_colors=cols, view="side", **kw), "side: weights"),
    ]
    width = sum(p.size[0] for p in pics)
    key = legend(result.joint_names, palette, width, conf)
    out = Image.new("RGB", (width, pics[0].size[1] + key.size[1]), (24, 24, 24))
    for i, p in enumerate(pics):
        out.paste(p, (i * p.size[0], 0))
    out.paste(key, (0, pics[0].size[1]))
    return out


def head_frame(result) -> np.ndarray | None:
    """The vertices of a rig's head when it was found on a larger asset, else None."""
    head = getattr(result, "head", None)
    if head is None or head.is_whole:
        return None
    return result.mesh.vertices[head.vertices(result.mesh)]


def thumbnail(result, size: int = 192) -> Image.Image:
    """A small front view of a rig with its weights painted on (the batch index's thumbnail)."""
    cols = weight_colors(result.weights, result.joint_names)
    return render_view(result.mesh, size=size, rotation=result.rotation, vertex_colors=cols, frame=head_frame(result))


# -- registration pictures ------------------------------------------------------------------


def depth_picture(image, size: int | None = None) -> Image.Image:
    """A depth image (:class:`facerig.method.depth.DepthImage`) in grey: near is bright, the
    background dark blue."""
    d = image.depth
    face = d[image.mask]
    lo, hi = (float(face.min()), float(face.max())) if face.size else (0.0, 1.0)
    g = 1.0 - (d - lo) / max(hi - lo, 1e-12)
    rgb = np.repeat((0.15 + 0.85 * g)[..., None], 3, axis=2)
    rgb[~image.mask] = (0.08, 0.1, 0.18)
    pic = Image.fromarray((np.clip(rgb, 0, 1) * 255).astype(np.uint8))
    return pic if size is None else pic.resize((size, size), Image.Resampling.BILINEAR)


def segmentation_picture(basins, image, size: int | None = None) -> Image.Image:
    """A watershed segmentation (:class:`facerig.method.watershed.Basins`) over its depth image:
    each basin a colour of its own, shaded by the depth, its seed marked."""
    labels = basins.labels
    n = max(len(basins), 1)
    hues = (np.arange(n + 1) * 0.381966) % 1.0
    palette = np.array([colorsys.hsv_to_rgb(h, 0.65, 0.95) for h in hues])
    palette[0] = (0.08, 0.1, 0.18)
    grey = np.asarray(depth_picture(image), dtype=np.float64)[..., 0] / 255.0
    rgb = palette[np.clip(labels, 0, n)] * (0.45 + 0.55 * grey[..., None])
    edge = np.zeros(labels.shape, bool)
    edge[:-1] |= labels[:-1] != labels[1:]
    edge[:, :-1] |= labels[:, :-1] != labels[:, 1:]
    rgb[edge & image.mask] = (0.05, 0.05, 0.05)
    pic = Image.fromarray((np.clip(rgb, 0, 1) * 255).astype(np.uint8))
    if size is not None:
        pic = pic.resize((size, size), Image.Resampling.NEAREST)
    scale = pic.size[0] / labels.shape[0]
    d = ImageDraw.Draw(pic)
    rad = max(1.5, pic.size[0] / 200)
    for r, c in np.asarray(basins.seeds):
        x, y = (c + 0.5) * scale, (r + 0.5) * scale
        d.ellipse([x - rad, y - rad, x + rad, y + rad], fill=(255, 255, 255), outline=(0, 0, 0))
    return pic
