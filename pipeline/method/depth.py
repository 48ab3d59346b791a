"""Step 3 — depth: the frontal orthographic depth image of a face (paper, section 2).

The mesh, brought into the canonical frame (face towards +z, +y up), is ray cast along -z on a
square pixel grid (Embree through trimesh/embreex). Each pixel keeps the depth (distance from
the viewer, so protrusions such as the nose tip are minima), the triangle hit and the 3D hit
point, so any pixel maps back to a point on the surface (the paper's re-projection).

Framing decides what part of the head the image shows, and both faces must be framed alike.
The raw bounding box does not do that (a face-only scan against a whole head with ears, neck and
shoulders), so the frame is found from the depth image itself: the most protruding point (nose
tip), the width of the front-facing surface around it, and a window of fixed proportions
around the nose; :func:`frame_face` documents the rule. Depths are divided by the window size,
so images of the same face at any scale are identical.
"""

from __future__ import annotations

import weakref
from dataclasses import dataclass, replace
from functools import cached_property

import numpy as np
from scipy import ndimage
from skimage.feature import peak_local_max

from facerig.errors import InputError
from facerig.mesh import FaceMesh, corner_bounds, used_vertices
from facerig.method.orient import Orientation, orientation, rows_times

#: Window proportions, in units of the face width W measured at the nose tip's height.
WINDOW_HALF_SIZE = 0.78
WINDOW_CENTER_ABOVE_NOSE = 0.12
#: A surface faces the viewer when its normal is within this angle (degrees) of +z.
FRONT_FACING_DEG = 60.0
#: The face front reaches at most this far behind the nose tip, in units of its width W.
FACE_DEPTH_CAP = 0.5
#: With ``uncapped=True``, a nose candidate also gets the window of the uncapped W when the cap
#: narrowed W: the uncapped W is wider than the capped one by more than this share (a scale
#: hypothesis for the registration to judge).
UNCAPPED_MIN_GAIN = 0.15
#: Where the face front at a nose candidate is narrower than half the silhouette, it is read
#: again on the surface smoothed this many times more (see :func:`_face_widths`).
WIDE_FRONT_SMOOTHING = 2.0
#: A nose-tip candidate this near the silhouette's outer edge (a fraction of the coarse view's
#: size) is none: a surface that rises towards the viewer up to its outline was cut there (the open
#: end of a neck under a head cut from its body, the rim of a crop), a nose tip lies inside
#: the face.
OUTLINE_CLEARANCE = 0.02
#: A nose tip falls away every way: the lightly smoothed depth this far (a fraction of the
#: coarse view's size) above and below a candidate, and to either side of it, lies behind it (by
#: :data:`TIP_RELIEF` of the view's size). A ridge, level one way while it falls away the
#: other (the front of a cylindrical neck), is no tip (:func:`is_tip`).
TIP_REACH = 0.01
TIP_RELIEF = 1e-5


@dataclass(frozen=True)
class Framing:
    """The square window of the canonical xy plane that an image shows.

    Normalised image coordinates ``uv`` run from 0 to 1, ``u`` to the right (+x) and ``v`` up
    (+y); pixel ``(row, col)`` centres sit at ``uv = ((col + .5) / n, 1 - (row + .5) / n)``.
    """

    center: tuple  # canonical (x, y) of the window centre
    half_size: float
    z_top: float  # the camera plane (canonical z)
    resolution: int
    nose_uv: tuple = (0.5, 0.5)
    method: str = "face"
    stretch: float = 1.0  # the window's height over its width (a face longer than usual: > 1)
    #: What set the face width W (:func:`frame_candidates`): ``"front"``, the face front at the
    #: nose's height; ``"silhouette"``, half the head's silhouette there (a front narrower than
    #: that: a snout, or ears that widen the silhouette); ``"eyes"``, the eye pits
    #: (:func:`eye_window`).
    width_from: str = "front"

    @property
    def pixel_size(self) -> float:
        return 2.0 * self.half_size / self.resolution

    @property
    def nose_xy(self) -> np.ndarray:
        """The nose candidate the window is placed around, canonical ``(x, y)``."""
        return self.uv_to_xy(np.asarray(self.nose_uv, dtype=np.float64))

    @property
    def face_width(self) -> float:
        """The face width W the window was made for (its half size is
        :data:`WINDOW_HALF_SIZE` times W)."""
        return self.half_size / WINDOW_HALF_SIZE

    @property
    def _extent(self) -> np.ndarray:
        return 2.0 * self.half_size * np.array([1.0, self.stretch])

    def xy_to_uv(self, xy: np.ndarray) -> np.ndarray:
        xy = np.asarray(xy, dtype=np.float64)
        return (xy - np.asarray(self.center)) / self._extent + 0.5

    def uv_to_xy(self, uv: np.ndarray) -> np.ndarray:
        uv = np.asarray(uv, dtype=np.float64)
        return (uv - 0.5) * self._extent + np.asarray(self.center)

    def uv_to_pixel(self, uv: np.ndarray) -> np.ndarray:
        """Continuous (row, col) of normalised coordinates."""
        uv = np.asarray(uv, dtype=np.float64)
        n = self.resolution
        return np.stack([(1.0 - uv[..., 1]) * n - 0.5, uv[..., 0] * n - 0.5], axis=-1)

    def pixel_to_uv(self, rc: np.ndarray) -> np.ndarray:
        rc = np.asarray(rc, dtype=np.float64)
        n = self.resolution
        return np.stack([(rc[..., 1] + 0.5) / n, 1.0 - (rc[..., 0] + 0.5) / n], axis=-1)


@dataclass(frozen=True, eq=False)
class DepthImage:
    """A frontal depth image with its re-projection buffers.

    Attributes
    ----------
    depth : (n, n) float64
        Distance from the camera plane divided by the window size ``2 * half_size``; background
        pixels hold the largest face depth (so filters see no cliff), see ``mask``.
    mask : (n, n) bool
        Pixels whose ray hit the face.
    triangle : (n, n) int64
        Triangle hit at each pixel (-1 on background).
    points : (n, n, 3) float64
        Hit point of each pixel in canonical coordinates (NaN on background).
    framing : Framing
    orientation : Orientation
        How the mesh's coordinates map to the canonical frame.
    mesh_c : FaceMesh
        The imaged mesh in the canonical frame (its triangles are what ``triangle`` indexes).
    """

    depth: np.ndarray
    mask: np.ndarray
    triangle: np.ndarray
    points: np.ndarray
    framing: Framing
    orientation: Orientation
    mesh_c: FaceMesh | None = None

    @property
    def resolution(self) -> int:
        return self.framing.resolution

    @property
    def face_scale_px(self) -> float:
        """The face width W in pixels (descriptor radii are fractions of it)."""
        return self.resolution / (2.0 * WINDOW_HALF_SIZE)

    @cached_property
    def barycentric(self) -> np.ndarray:
        """(n, n, 3) barycentric coordinates of each pixel's hit in its triangle (NaN on
        background): with ``triangle`` this maps any pixel back to the mesh."""
        import trimesh

        out = np.full(self.points.shape, np.nan)
        if self.mesh_c is not None and self.mask.any():
            tri = self.mesh_c.vertices[self.mesh_c.triangles[self.triangle[self.mask]]]
            out[self.mask] = trimesh.triangles.points_to_barycentric(tri, self.points[self.mask])
        return out

    @cached_property
    def _nearest_face_pixel(self) -> tuple[np.ndarray, np.ndarray]:
        _, (rows, cols) = ndimage.distance_transform_edt(~self.mask, return_indices=True)
        return rows, cols

    def surface_points(self, uv: np.ndarray, *, canonical: bool = False) -> np.ndarray:
        """Re-project normalised image points to 3D points on the surface.

        Each point takes the hit of its pixel; a point falling on background takes the nearest
        face pixel. Returns mesh coordinates unless ``canonical``.
        """
        rc = np.rint(self.framing.uv_to_pixel(uv)).astype(np.int64)
        n = self.resolution
        rc = np.clip(rc, 0, n - 1)
        rows, cols = self._nearest_face_pixel
        r, c = rows[rc[..., 0], rc[..., 1]], cols[rc[..., 0], rc[..., 1]]
        p = self.points[r, c]
        return p if canonical else self.orientation.from_canonical(p)

    def uv_of(self, points: np.ndarray) -> np.ndarray:
        """Normalised image coordinates of points given in mesh coordinates (their frontal
        projection; the inverse of :meth:`surface_points` on the surface)."""
        p = np.asarray(points, dtype=np.float64).reshape(-1, 3)
        return self.framing.xy_to_uv(self.orientation.to_canonical(p)[:, :2])

    def sample(self, image: np.ndarray, uv: np.ndarray) -> np.ndarray:
        """Values of ``image`` (same grid) at normalised points (nearest pixel, clipped)."""
        rc = np.rint(self.framing.uv_to_pixel(uv)).astype(np.int64)
        rc = np.clip(rc, 0, self.resolution - 1)
        return image[rc[..., 0], rc[..., 1]]


def canonical_mesh(mesh: FaceMesh, orient: Orientation, depth_parts=()) -> FaceMesh:
    """The mesh (restricted to ``depth_parts`` when given) in the canonical frame."""
    return rotated_view(mesh.restricted_to(depth_parts), orient.rotation)


class _RotatedIntersector:
    """Ray casts on a rotated mesh done on the mesh itself: the rays are turned back instead of
    building a new ray-casting structure for every rotation tried (the pose search tries many)."""

    def __init__(self, base, rotation: np.ndarray):
        self.base = base
        self.rotation = rotation

    def intersects_id(self, origins, directions, multiple_hits=True, max_hits=20, return_locations=False):
        r = self.rotation
        out = self.base.intersects_id(
            rows_times(origins, r),
            rows_times(directions, r),
            multiple_hits=multiple_hits,
            max_hits=max_hits,
            return_locations=return_locations,
        )
        if return_locations:
            tri, ray, loc = out
            return tri, ray, rows_times(np.asarray(loc, dtype=np.float64).reshape(-1, 3), r.T)
        return out


_USED_VERTICES: weakref.WeakKeyDictionary[FaceMesh, np.ndarray] = weakref.WeakKeyDictionary()


def rotated_view(mesh: FaceMesh, rotation: np.ndarray) -> FaceMesh:
    """``mesh`` turned by ``rotation`` (``p' = R @ p``), casting its rays on ``mesh``'s own
    intersector (built once per mesh, whatever the number of rotations); its triangle normals
    and bounds come from ``mesh``'s too."""
    r = np.asarray(rotation, dtype=np.float64)
    view = FaceMesh(rows_times(mesh.vertices, r.T), mesh.triangles, source=mesh.source)
    used = _USED_VERTICES.get(mesh)
    if used is None:
        used = _USED_VERTICES.setdefault(mesh, used_vertices(mesh.n_vertices, mesh.triangles))
    # the slots of the view's cached properties, filled from the mesh's
    slots = view.__dict__
    slots["intersector"] = mesh.intersector if np.allclose(r, np.eye(3)) else _RotatedIntersector(mesh.intersector, r)
    slots["triangle_normals"] = rows_times(mesh.triangle_normals, r.T)
    if len(used):
        slots["bounds"] = corner_bounds(view.vertices, used)
    return view


def cast_rays(mesh_c: FaceMesh, framing: Framing) -> tuple[np.ndarray, np.ndarray]:
    """Ray cast a canonical mesh along -z from the camera plane, one ray per pixel centre of the
    framing's grid (vectorised, one Embree call).

    Returns
    -------
    triangle : (n, n) int64
        The first triangle each ray hits (-1: none).
    points : (n, n, 3) float64
        Where it hits it (NaN: nowhere).
    """
    n = framing.resolution
    idx = (np.arange(n) + 0.5) / n
    u, v = np.meshgrid(idx, 1.0 - idx)  # rows go down the image, v goes up
    xy = framing.uv_to_xy(np.stack([u, v], axis=-1)).reshape(-1, 2)
    origins = np.column_stack([xy, np.full(len(xy), framing.z_top)])
    directions = np.tile([0.0, 0.0, -1.0], (len(xy), 1))
    tri, ray, loc = mesh_c.intersector.intersects_id(origins, directions, multiple_hits=False, return_locations=True)
    triangle = np.full(n * n, -1, dtype=np.int64)
    points = np.full((n * n, 3), np.nan)
    triangle[ray] = tri
    points[ray] = loc
    return triangle.reshape(n, n), points.reshape(n, n, 3)


def front_sign(mesh_c: FaceMesh, triangles: np.ndarray) -> float:
    """+1 when the ``triangles`` of canonical ``mesh_c`` a view sees face it by their winding
    (the most of their normals towards +z), -1 when the mesh is wound inwards."""
    return 1.0 if float(np.sum(mesh_c.triangle_normals[triangles, 2])) >= 0 else -1.0


def render_depth(mesh_c: FaceMesh, framing: Framing, orient: Orientation) -> DepthImage:
    """The depth image of a canonical mesh through a given framing."""
    triangle, points = cast_rays(mesh_c, framing)
    hit = triangle >= 0
    # A ray through an opening (mouth, lids, a scan's hole) can reach the inside of the head:
    # those hits see a triangle from its back and are holes of the face, not face. The mesh's
    # own winding tells which side is the front: the side most hits see.
    nz = mesh_c.triangle_normals[triangle[hit], 2]
    backface = np.zeros_like(hit)
    backface[hit] = front_sign(mesh_c, triangle[hit]) * nz < -0.05
    triangle = np.where(backface, -1, triangle)
    points[backface] = np.nan
    mask = triangle >= 0
    if mask.sum() < 16:
        raise InputError("the face covers almost none of the depth image (is the facing axis right?)", mesh_c.source)
    depth = (framing.z_top - points[..., 2]) / (2.0 * framing.half_size)
    depth = np.where(mask, depth, depth[mask].max())
    return DepthImage(depth, mask, triangle, points, framing, orient, mesh_c)


def bbox_framing(mesh_c: FaceMesh, resolution: int, margin: float = 0.04) -> Framing:
    """The window of the canonical mesh's bounding box (the paper's framing)."""
    lo, hi = mesh_c.bounds
    center = (lo[:2] + hi[:2]) / 2.0
    half = 0.5 * max(hi[0] - lo[0], hi[1] - lo[1]) * (1.0 + 2.0 * margin)
    z_top = hi[2] + 0.05 * mesh_c.diagonal
    return Framing(tuple(center), float(half), float(z_top), int(resolution), method="bbox")


@dataclass(frozen=True, eq=False)
class _Probe:
    """The coarse whole-bounding-box view the framing is found in."""

    image: DepthImage
    smooth: np.ndarray  # lightly smoothed depth, inf off the face
    front: np.ndarray  # labels of the connected front-facing regions
    wide_front: np.ndarray  # the same of the surface smoothed WIDE_FRONT_SMOOTHING times more


def _smoothed(probe: DepthImage, sigma: float) -> np.ndarray:
    num = ndimage.gaussian_filter(np.where(probe.mask, probe.depth, 0.0), sigma)
    den = ndimage.gaussian_filter(probe.mask.astype(float), sigma)
    return np.where(probe.mask & (den > 0.3), num / np.maximum(den, 1e-9), np.inf)


def _front_labels(probe: DepthImage, smooth: np.ndarray) -> np.ndarray:
    """Labels of the connected parts of ``probe`` facing the viewer, by the normals of the
    smoothed surface: small folds (lips, wrinkles, scan noise) do not cut the face front into
    pieces the way the raw triangle normals would."""
    px = probe.framing.pixel_size
    gy, gx = np.gradient(np.where(np.isfinite(smooth), smooth, np.nan), px / (2.0 * probe.framing.half_size))
    slope2 = np.nan_to_num(gx**2 + gy**2, nan=np.inf)
    front = probe.mask & (1.0 / np.sqrt(1.0 + slope2) > np.cos(np.radians(FRONT_FACING_DEG)))
    return ndimage.label(front)[0]


def _probe(mesh_c: FaceMesh, orient: Orientation, probe_resolution: int) -> _Probe | None:
    probe = render_depth(mesh_c, bbox_framing(mesh_c, probe_resolution), orient)
    # smoothing of 1 % of the probe width: enough to ignore a spike, not enough to move the nose
    sigma = max(1.0, 0.01 * probe_resolution)
    smooth = _smoothed(probe, sigma)
    if not np.isfinite(smooth).any():
        return None
    wide = _front_labels(probe, _smoothed(probe, WIDE_FRONT_SMOOTHING * sigma))
    return _Probe(probe, smooth, _front_labels(probe, smooth), wide)


def _band_width(region: np.ndarray, r0: int, px: float) -> float | None:
    """Width of ``region`` in the three rows around row ``r0`` (None when empty)."""
    band = region[max(0, r0 - 1) : r0 + 2]
    cols = np.nonzero(band.any(axis=0))[0]
    return None if len(cols) == 0 else (cols.max() - cols.min() + 1) * px


def _face_widths(p: _Probe, r0: int, c0: int) -> tuple[tuple[float, str], tuple[float, str]] | None:
    """W at probe pixel (r0, c0) as read with and without the depth cap (None: no face front).

    Both are floored at half the silhouette's width; they differ only where the cap narrowed
    the front, which is either hair beside the cheeks or a face whose cheeks lie steeply
    behind a long nose."""
    probe = p.image
    px = probe.framing.pixel_size
    lab = p.front[r0, c0]
    if lab == 0:
        return None
    region = p.front == lab
    width = _band_width(region, r0, px)
    sil = np.nonzero(probe.mask[max(0, r0 - 1) : r0 + 2].any(axis=0))[0]
    floor = 0.5 * (sil.max() - sil.min() + 1) * px
    wide = p.wide_front[r0, c0]
    if width < floor and wide:
        # steep sides round a big nose can cut it off from the cheeks at this smoothing (it
        # is a share of the bounding box: a head and shoulders is smoothed more than the head
        # alone); the front of the more smoothed surface joins them again
        wide_region = p.wide_front == wide
        wide_width = _band_width(wide_region, r0, px)
        if wide_width > width:
            region, width = wide_region, wide_width
    # Hair, a hood or a scan's rim beside the cheeks can face the viewer too, but lies far
    # behind the nose tip: keep only the front within FACE_DEPTH_CAP * W of the tip's depth
    # (one pass: a bald head's W does not change).
    depth_world = p.smooth * (2.0 * probe.framing.half_size)
    relief = depth_world - depth_world[r0, c0]
    capped = _band_width(region & (relief < FACE_DEPTH_CAP * width), r0, px)
    capped = width if capped is None else min(width, capped)
    # a protruding snout or jaw can leave only a narrow front at the tip's height: the face is
    # never narrower than half the head's silhouette there
    return (max(capped, floor), _width_from(capped, floor)), (max(width, floor), _width_from(width, floor))


def _width_from(width: float, floor: float) -> str:
    """What set the face width: the face front, or the silhouette floor (ears, a snout)."""
    return "silhouette" if floor > width else "front"


def _framings_at(
    p: _Probe, mesh_c: FaceMesh, r0: int, c0: int, resolution: int, uncapped: bool = False
) -> list[Framing]:
    """The face windows around the nose tip at probe pixel (r0, c0): the capped W's, and with
    ``uncapped`` also the uncapped W's when that is wider by more than
    :data:`UNCAPPED_MIN_GAIN`."""
    widths = _face_widths(p, r0, c0)
    px = p.image.framing.pixel_size
    if widths is None or widths[0][0] <= 2 * px:
        return []
    nose_xy = p.image.framing.uv_to_xy(p.image.framing.pixel_to_uv(np.array([r0, c0], dtype=float)))
    (capped, capped_from), (full, full_from) = widths
    out = [replace(_window(mesh_c, nose_xy, capped, resolution, "face"), width_from=capped_from)]
    if uncapped and full > (1.0 + UNCAPPED_MIN_GAIN) * capped:
        out.append(replace(_window(mesh_c, nose_xy, full, resolution, "face"), width_from=full_from))
    return out


def _window(mesh_c: FaceMesh, nose_xy, width: float, resolution: int, method: str) -> Framing:
    half = WINDOW_HALF_SIZE * width
    center = np.asarray(nose_xy, dtype=np.float64) + np.array([0.0, WINDOW_CENTER_ABOVE_NOSE * width])
    z_top = mesh_c.bounds[1][2] + 0.05 * mesh_c.diagonal
    fr = Framing(tuple(center), float(half), float(z_top), int(resolution), method=method)
    return Framing(fr.center, fr.half_size, fr.z_top, fr.resolution, tuple(fr.xy_to_uv(nose_xy)), method)


def with_resolution(framing: Framing, resolution: int) -> Framing:
    """The same window sampled at another resolution."""
    return replace(framing, resolution=int(resolution))


def rescaled(framing: Framing, scale: float = 1.0, stretch: float = 1.0, lower: float = 1.0) -> Framing:
    """The face window of the same nose tip for a face of other proportions than the rule of
    :func:`frame_candidates` measured (ears that widen the face front, a long jaw).

    The window is ``scale`` times the size and ``stretch`` times as tall for its width, placed
    by the same proportions around the nose; then its bottom edge is moved so that it lies
    ``lower`` times as far below the nose (the top edge stays): with the nose a landmark of the
    first warp, a lower face that is long for its upper face maps onto the reference's.
    """
    nose_xy = framing.nose_xy
    width = scale * framing.half_size / WINDOW_HALF_SIZE
    half = float(WINDOW_HALF_SIZE * width)
    stretch = stretch * framing.stretch
    center_y = nose_xy[1] + WINDOW_CENTER_ABOVE_NOSE * width * stretch
    top, bottom = center_y + half * stretch, center_y - half * stretch
    bottom = nose_xy[1] - lower * (nose_xy[1] - bottom)
    stretch = (top - bottom) / (2.0 * half)
    center = (float(nose_xy[0]), float(0.5 * (top + bottom)))
    fr = replace(framing, center=center, half_size=half, stretch=float(stretch))
    return replace(fr, nose_uv=tuple(float(c) for c in fr.xy_to_uv(nose_xy)))


#: The height-for-width of an eye-placed window (:func:`eye_window`) is kept within this range.
EYE_STRETCH = (0.7, 1.5)


def eye_window(framing: Framing, pits, reference_pits, reference_nose_uv) -> Framing:
    """The window around ``framing``'s nose tip that shows the eyes where the reference shows
    its own: a face whose eyes lie far above a snout or a muzzle, or far apart, for the width
    measured at the nose (:func:`frame_candidates`).

    ``pits`` are the target's two eye pits (canonical ``(x, y)``, subject's right first) and
    ``reference_pits``, ``reference_nose_uv`` the reference's eye pits and nose tip in its
    window's normalised coordinates. The window is as wide as makes the two pits as far apart
    as the reference's, and as tall (``stretch``, within :data:`EYE_STRETCH`) as makes the
    eyes as high above the nose; the nose tip lies where the reference's does.

    Examples
    --------
    >>> fr = Framing((0.0, 0.0), 1.0, 5.0, 64, nose_uv=(0.5, 0.4))
    >>> w = eye_window(fr, [(-1.0, 1.2), (1.0, 1.2)], [(0.4, 0.6), (0.6, 0.6)], (0.5, 0.4))
    >>> round(w.half_size, 3), round(w.stretch, 3), [round(c, 3) for c in w.nose_uv]
    (5.0, 0.7, [0.5, 0.4])
    """
    right, left = (np.asarray(p, dtype=np.float64) for p in pits)
    (ur, vr), (ul, vl) = reference_pits
    un, vn = reference_nose_uv
    nose = framing.nose_xy
    width = float(left[0] - right[0]) / max(ul - ur, 1e-6)
    rise = 0.5 * (right[1] + left[1]) - nose[1]
    stretch = float(np.clip(rise / max(0.5 * (vr + vl) - vn, 1e-6) / width, *EYE_STRETCH))
    height = stretch * width
    center = (float(nose[0] - (un - 0.5) * width), float(nose[1] - (vn - 0.5) * height))
    fr = replace(framing, center=center, half_size=0.5 * width, stretch=stretch, width_from="eyes")
    return replace(fr, nose_uv=tuple(float(c) for c in fr.xy_to_uv(nose)))


def is_tip(smooth: np.ndarray, r0: int, c0: int, reach: int) -> bool:
    """Whether the local minimum ``(r0, c0)`` of the depth ``smooth`` (inf off the surface) is
    no ridge: the surface ``reach`` pixels above and below it lies behind it (by
    :data:`TIP_RELIEF`; the depth's unit is the view's size) as it does to either side, or
    neither does. A ridge, level one way while it falls away the other, is the front of a
    cylinder (a neck under a head, a limb); a plateau, level every way (a box's face), is left
    to the registration to judge, as any protruding surface.

    Examples
    --------
    >>> dome = np.add.outer(np.arange(-5.0, 6.0) ** 2, np.arange(-5.0, 6.0) ** 2) / 100.0
    >>> is_tip(dome, 5, 5, 3), is_tip(np.tile(dome[5], (11, 1)), 5, 5, 3)
    (True, False)
    """
    n_rows, n_cols = smooth.shape
    around = smooth[
        [max(r0 - reach, 0), min(r0 + reach, n_rows - 1), r0, r0],
        [c0, c0, max(c0 - reach, 0), min(c0 + reach, n_cols - 1)],
    ]
    behind = around - smooth[r0, c0] >= TIP_RELIEF
    return bool(behind[:2].all() == behind[2:].all())


def frame_candidates(
    mesh_c: FaceMesh,
    orient: Orientation,
    resolution: int = 512,
    max_candidates: int = 3,
    probe_resolution: int = 192,
    uncapped: bool = False,
    ridges: bool = True,
) -> list[Framing]:
    """Face windows for the most likely nose tips, most protruding first.

    A coarse depth image of the whole bounding box is made first. In it:

    1. nose-tip candidates are the most protruding local minima of the lightly smoothed depth
       (a cartoon's snout, lips or chin can protrude more than its nose, so more than one is
       kept; :func:`facerig.rig.rig_face` keeps the one that registers best), not within
       :data:`OUTLINE_CLEARANCE` of the silhouette's edge (where the surface was cut), and
       without ``ridges`` not on a ridge (:func:`is_tip`: the front of a cylindrical neck);
    2. the front-facing surface is where the smoothed surface's normal is within 60 degrees of
       the view direction; its connected part around the candidate is the face front;
    3. W, the width of that face front at the candidate's height (cheek to cheek: the sides of
       a head turn away, so ears and the back of the head do not count, and a face-only crop
       gives about the same W as a whole head), leaving out what lies more than
       ``FACE_DEPTH_CAP * W`` behind the tip (hair beside the cheeks), but at least half the
       silhouette's width; a front narrower than that is read again on the surface smoothed
       :data:`WIDE_FRONT_SMOOTHING` times more (a big nose's steep sides can cut it off from
       the cheeks);
    4. the window is a square of half size ``WINDOW_HALF_SIZE * W``, centred on the candidate
       horizontally and ``WINDOW_CENTER_ABOVE_NOSE * W`` above it.

    ``max_candidates`` nose tips are kept. With ``uncapped``, a tip whose W the depth cap of
    step 3 narrowed (the uncapped W wider by more than :data:`UNCAPPED_MIN_GAIN`) also gets the
    window of the uncapped W, right after its capped one: the cap cannot tell hair beside the
    cheeks from cheeks that lie steeply behind a long nose, and the registration can.

    Returns at least one framing: the bounding box (``method="bbox"``) when no face front can
    be found.
    """
    p = _probe(mesh_c, orient, probe_resolution)
    if p is None:
        return [bbox_framing(mesh_c, resolution)]
    n = probe_resolution
    finite = np.isfinite(p.smooth)
    height = np.where(finite, -p.smooth, 0.0)
    height[~finite] = height[finite].min() - 1.0
    peaks = peak_local_max(
        height,
        min_distance=max(2, int(0.06 * n)),
        labels=finite.astype(np.int32),
        num_peaks=4 * max_candidates,
        exclude_border=False,
    )
    if len(peaks):
        depth_at = p.smooth[peaks[:, 0], peaks[:, 1]]
        peaks = peaks[np.lexsort((peaks[:, 1], peaks[:, 0], depth_at))]
    clearance = max(2, int(round(OUTLINE_CLEARANCE * n)))
    # (a hole in the face, an open mouth or an eye socket, is no outline)
    near_outline = ndimage.binary_dilation(~ndimage.binary_fill_holes(p.image.mask), iterations=clearance)
    out, noses = [], 0
    for r0, c0 in peaks:
        if near_outline[r0, c0]:
            continue  # the surface ends there, cut: no nose tip
        if not ridges and not is_tip(p.smooth, int(r0), int(c0), max(1, int(round(TIP_REACH * n)))):
            continue  # it runs on level one way: no nose tip
        found = _framings_at(p, mesh_c, int(r0), int(c0), resolution, uncapped)
        out.extend(found)
        noses += bool(found)
        if noses == max_candidates:
            break
    return out or [bbox_framing(mesh_c, resolution)]


def frame_face(mesh_c: FaceMesh, orient: Orientation, resolution: int = 512, probe_resolution: int = 192) -> Framing:
    """The face window of the most protruding nose-tip candidate (see :func:`frame_candidates`)."""
    return frame_candidates(mesh_c, orient, resolution, 1, probe_resolution)[0]


def frame_at_nose(mesh_c: FaceMesh, orient: Orientation, nose_tip_c: np.ndarray, resolution: int = 512) -> Framing:
    """The face window of the candidate nearest a known nose tip (canonical coordinates).

    A reference knows its nose tip; its window is still found by the same rule as a target's
    (so that a target identical to the reference is framed identically), but among the
    candidates the one at the known tip is taken.
    """
    candidates = [c for c in frame_candidates(mesh_c, orient, resolution, max_candidates=6) if c.method == "face"]
    if not candidates:
        return bbox_framing(mesh_c, resolution)

    def miss(fr: Framing) -> float:
        nose_xy = fr.nose_xy
        return float(np.linalg.norm(nose_xy - np.asarray(nose_tip_c)[:2]) / fr.half_size)

    return min(candidates, key=miss)


def frontal_depth(
    mesh: FaceMesh,
    resolution: int = 512,
    facing: str | None = None,
    up: str | None = None,
    depth_parts=(),
    framing: str | Framing = "face",
    nose_tip: np.ndarray | None = None,
) -> DepthImage:
    """The framed frontal depth image of a face mesh.

    Parameters
    ----------
    mesh : FaceMesh
        The face, in its own coordinates.
    resolution : int
        Width and height of the image in pixels (default 512, as in the paper).
    facing, up : str, optional
        The axis the face looks along and the up axis (``"+z"``, ``"-y"``, ...). By default
        ``+z``/``+y``, or ``-y``/``+z`` for a file that declares Z up.
    depth_parts : sequence of str
        Parts to image (for example only the skin, not the eyelashes); all parts when empty.
    framing : {"face", "bbox"} or Framing
        ``"face"`` frames by the face itself (:func:`frame_candidates`); ``"bbox"`` by the
        bounding box, as in the paper; a :class:`Framing` is used as given.
    nose_tip : (3,) array, optional
        A known nose tip (mesh coordinates), as references have: the face window is placed
        around it instead of being searched for.

    Returns
    -------
    DepthImage

    Examples
    --------
    >>> import trimesh
    >>> from facerig.mesh import FaceMesh
    >>> s = trimesh.creation.icosphere(4)
    >>> img = frontal_depth(FaceMesh(s.vertices, s.faces), resolution=64)
    >>> img.depth.shape
    (64, 64)
    """
    if int(resolution) < 32:
        raise InputError(f"resolution {resolution} is too small (at least 32)")
    orient = orientation(facing, up, mesh.up_axis)
    mesh_c = canonical_mesh(mesh, orient, depth_parts)
    if isinstance(framing, Framing):
        fr = with_resolution(framing, resolution)
    elif framing == "bbox":
        fr = bbox_framing(mesh_c, resolution)
    elif framing == "face":
        if nose_tip is not None:
            fr = frame_at_nose(mesh_c, orient, orient.to_canonical(np.asarray(nose_tip)[None])[0], resolution)
        else:
            fr = frame_face(mesh_c, orient, resolution)
    else:
        raise InputError(f"unknown framing '{framing}' (expected 'face' or 'bbox')")
    return render_depth(mesh_c, fr, orient)
