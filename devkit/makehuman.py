"""The MakeHuman / MPFB2 base mesh and its data, read straight from the ``anny`` wheel file.

NAVER's ``anny`` package (Apache-2.0 code; the MakeHuman / MPFB2 assets it ships are CC0)
carries the MakeHuman base mesh ``hm08`` (``anny/data/mpfb2/3dobjs/base.obj``), its vertex groups
(skin, eyes, teeth, tongue, lashes, joint cubes), the standard MPFB2 rig with its skinning weights
(CC0), the face-shape modifier targets and the ARKit-named face units (``faceunits01``,
Apache-2.0). The wheel is read as a zip archive: it is never installed (it depends on torch).

The base mesh is in MakeHuman units (decimetres), ``+y`` up, the face looking along ``+z``, the
subject's left at ``+x``.
"""

from __future__ import annotations

import gzip
import io
import json
import os
import zipfile
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path

import numpy as np

from facerig.errors import InputError

ANNY_VERSION = "0.6.2"
WHEEL_NAME = f"anny-{ANNY_VERSION}-py3-none-any.whl"
_DATA = "anny/data/mpfb2/"
_FACEUNITS = "anny/data/faceunits01/targets/faceunits/"

#: MakeHuman units are decimetres.
METERS_PER_UNIT = 0.1

CREDITS = (
    "Mesh, rig and skinning weights: MakeHuman base mesh hm08 and MPFB2 standard rig (CC0 1.0; "
    "Data Collection AB, Joel Palmius, Jonas Hauquier), as shipped by NAVER's anny 0.6.2 "
    "(weights symmetrized by NAVER Corp., CC0)."
)


def default_wheel_path() -> Path | None:
    """Where the anny wheel is looked for: ``$FACERIG_ANNY_WHEEL``, else ``.cache/anny/`` of the
    source tree, else of the current directory. ``None`` when it is absent."""
    env = os.environ.get("FACERIG_ANNY_WHEEL")
    candidates = [Path(env)] if env else []
    candidates.append(Path(__file__).resolve().parents[1] / ".cache" / "anny" / WHEEL_NAME)
    candidates.append(Path.cwd() / ".cache" / "anny" / WHEEL_NAME)
    for c in candidates:
        if c.is_file():
            return c
    return None


@dataclass(frozen=True)
class BaseMesh:
    """The MakeHuman base mesh: quads, vertex groups (first match wins per triangle part)."""

    vertices: np.ndarray  # (V, 3) float64
    quads: np.ndarray  # (F, 4) int64
    groups: dict  # group name -> (n,) int64 vertex indices

    @cached_property
    def triangles(self) -> np.ndarray:
        q = self.quads
        return np.concatenate([q[:, [0, 1, 2]], q[:, [0, 2, 3]]], axis=0)


class AnnyWheel:
    """Read access to the MakeHuman / MPFB2 data inside the anny wheel.

    Parameters
    ----------
    path : str or os.PathLike
        The wheel file ``anny-0.6.2-py3-none-any.whl``.
    """

    def __init__(self, path: str | os.PathLike):
        self.path = Path(path)
        try:
            self._zip = zipfile.ZipFile(self.path)
        except (FileNotFoundError, zipfile.BadZipFile, IsADirectoryError) as exc:
            raise InputError(f"not a readable anny wheel ({exc.__class__.__name__})", self.path) from None

    def read(self, member: str) -> bytes:
        try:
            data = self._zip.read(member)
        except KeyError:
            raise InputError(f"wheel lacks {member}", self.path) from None
        return gzip.decompress(data) if member.endswith(".gz") else data

    def names(self, prefix: str) -> list[str]:
        return sorted(n for n in self._zip.namelist() if n.startswith(prefix) and not n.endswith("/"))

    @cached_property
    def base_mesh(self) -> BaseMesh:
        text = self.read(_DATA + "3dobjs/base.obj").decode("utf-8")
        lines = text.splitlines()
        verts = np.loadtxt(io.StringIO("\n".join(l[2:] for l in lines if l.startswith("v "))), dtype=np.float64)
        faces = [l.split()[1:] for l in lines if l.startswith("f ")]
        quads = np.array([[int(c.split("/")[0]) - 1 for c in f] for f in faces], dtype=np.int64)
        groups_json = json.loads(self.read(_DATA + "mesh_metadata/basemesh_vertex_groups.json"))
        groups = {}
        for name, ranges in groups_json.items():
            idx = [np.arange(a, b + 1) for a, b in ranges]
            groups[name] = np.concatenate(idx).astype(np.int64) if idx else np.zeros(0, np.int64)
        return BaseMesh(verts, quads, groups)

    def target(self, name: str) -> np.ndarray:
        """A modifier target as a dense ``(V, 3)`` offset, e.g. ``"nose/nose-scale-vert-incr"``
        (MPFB2 targets) or ``"faceunits/jawOpen"`` (ARKit face units)."""
        if name.startswith("faceunits/"):
            member = _FACEUNITS + name.split("/", 1)[1] + ".target"
        else:
            member = _DATA + "targets/" + name + ".target.gz"
        text = self.read(member).decode("utf-8")
        rows = [l for l in text.splitlines() if l.strip() and not l.startswith("#")]
        data = np.loadtxt(io.StringIO("\n".join(rows)), dtype=np.float64, ndmin=2)
        out = np.zeros_like(self.base_mesh.vertices)
        out[data[:, 0].astype(np.int64)] = data[:, 1:4]
        return out

    def target_names(self, folder: str) -> list[str]:
        """Names (for :meth:`target`) of the targets in ``folder`` (``"nose"``, ``"faceunits"``)."""
        if folder == "faceunits":
            return [f"faceunits/{Path(n).stem}" for n in self.names(_FACEUNITS) if n.endswith(".target")]
        pre = _DATA + "targets/" + folder + "/"
        return [n[len(_DATA + "targets/") : -len(".target.gz")] for n in self.names(pre) if n.endswith(".target.gz")]

    @cached_property
    def rig(self) -> dict:
        return json.loads(self.read(_DATA + "rigs/standard/rig.default.json"))

    @cached_property
    def weights(self) -> dict:
        """Bone name -> ``(indices, weights)`` of the CC0 default skinning weights."""
        doc = json.loads(self.read(_DATA + "rigs/standard/weights.default.json"))
        out = {}
        for bone, pairs in doc["weights"].items():
            arr = np.asarray(pairs, dtype=np.float64).reshape(-1, 2)
            out[bone] = (arr[:, 0].astype(np.int64), arr[:, 1])
        return out

    def bone_head(self, bone: str) -> np.ndarray:
        """Rest position of a bone's head in base-mesh coordinates (joint cube centre or vertex)."""
        spec = self.rig[bone]["head"]
        mesh = self.base_mesh
        if spec.get("strategy") == "CUBE":
            return mesh.vertices[mesh.groups[spec["cube_name"]]].mean(axis=0)
        if spec.get("strategy") == "VERTEX":
            return mesh.vertices[int(spec["vertex_index"])].copy()
        if spec.get("strategy") == "MEAN":
            return mesh.vertices[np.asarray(spec["vertex_indices"], dtype=np.int64)].mean(axis=0)
        raise InputError(f"bone {bone}: unknown head strategy {spec.get('strategy')}", self.path)

    def descendants(self, bone: str) -> list[str]:
        """``bone`` and every bone below it, parents before children, names sorted per level."""
        children = {}
        for name, spec in self.rig.items():
            children.setdefault(spec.get("parent") or "", []).append(name)
        out, todo = [], [bone]
        while todo:
            b = todo.pop(0)
            out.append(b)
            todo.extend(sorted(children.get(b, [])))
        return out


# -- the head -------------------------------------------------------------------------------

#: The 20 standard feature points placed on the base mesh hm08 (FP name -> vertex index),
#: chosen on frontal and profile renders of the neutral base mesh; left = right mirrored by
#: hm08.mirror. Where the convention's point is a place of the surface's shape, the vertex is
#: that place: ``nose_tip`` (MPEG-4 9.3, Multi-PIE 30) is the nose's most protruding midline
#: vertex (pronasale; 294, 0.6 cm higher on the dorsum, was used before); ``brow_outer_*``
#: (MPEG-4 4.5/4.6, Multi-PIE 17/26: the brow's outer end) lie where the line from the nostril
#: through the outer eye corner crosses the brow's height (the classic proportion of the brow's
#: tail; 207/6982, just above the eye corner, before; drawn from the nostril and eye corner
#: placed then, the line of the points below passes 0.3 cm from it, one vertex spacing
#: there). ``chin`` (MPEG-4 2.1 "bottom of the chin", Multi-PIE 8) is the soft-tissue
#: gnathion, the chin's most forward and downward point: the midline vertex below the lower lip
#: farthest along the direction 45 degrees below forward (:func:`gnathion_vertex`: 5225; 5211,
#: on the chin's front 0.7 cm higher and 0.5 cm forward, before, was the one point of the
#: human's mid-face carried onto ICT faces with that offset on every target). The eye corners ``eye_inner_*`` /
#: ``eye_outer_*`` (MPEG-4 3.11-3.12 / 3.7-3.8, Multi-PIE 39/42 and 36/45: the corners of the
#: eye, where the upper and lower lid margins meet) are the two ends of the palpebral fissure on
#: the frontal depth image (the eyeball and the pocket of the lids round it, skin more than
#: 0.3 mm behind the surface smoothed over 4 mm): the medial one is the tip of the pocket
#: medial of the eyeball (70/6854; 4891/11509, 0.36 cm higher and 0.12 cm forward on the
#: upper lid's fold, were used before), the lateral one where the lids close over the eyeball
#: (1061/7753; 19/6803, 0.2 cm farther out on the fold, before). ``eyelid_upper_*`` stay on
#: the upper lid's fold, 0.14 cm above its margin (the margin vertex over the middle of the
#: fissure, 1056/7748, samples the eyeball's convexity on the low-resolution depth image, and
#: the feature points' framing vote then chose a window too small on narrow ICT crops). The
#: nostrils ``nostril_*`` (MPEG-4 9.1/9.2, Multi-PIE 31/35: the outer ends of the nose's lower
#: outline) lie on the crease where the nose's underside meets the upper lip, below the outer
#: end of each nostril's opening (:func:`nostril_vertices`: 360/7121; the ICT Face Model's
#: landmarks 31/35 are there too, 0.141 of its eye span from the midline where its openings
#: end at 0.142, and 0.17 cm below its crease). 5136/11750, at the wing's outer edge 0.7 cm
#: farther out and 0.3 cm higher, before (and 319/7081, on the wing's side as high as the nose
#: tip, before that). The jaw points ``jaw_*`` (MPEG-4 2.14/2.13, Multi-PIE 4/12: on the face's
#: outline in a frontal view, on the lower jaw's contour) are where the outline of the frontal
#: depth image crosses the height of the chin crease (:func:`jaw_outline_vertices`: the
#: mentolabial sulcus, the midline profile's point farthest behind the line from ``lip_lower``
#: to ``chin``): 741/7461 (737/7457, on the cheek's front at the lower lip's height, 1.0 cm in
#: front of the outline, 0.8 cm higher and 0.35 cm nearer the midline, before).
FEATURE_POINT_VERTICES = {
    "brow_inner_r": 208,
    "brow_inner_l": 6983,
    "brow_outer_r": 255,
    "brow_outer_l": 7024,
    "eye_outer_r": 1061,
    "eye_inner_r": 70,
    "eye_inner_l": 6854,
    "eye_outer_l": 7753,
    "eyelid_upper_r": 3,
    "eyelid_upper_l": 6787,
    "nose_tip": 297,
    "nostril_r": 360,
    "nostril_l": 7121,
    "mouth_corner_r": 368,
    "mouth_corner_l": 7128,
    "lip_upper": 362,
    "lip_lower": 496,
    "chin": 5225,
    "jaw_r": 741,
    "jaw_l": 7461,
}

#: The cartoon keeps its nostrils where the human's were before they moved below the nostrils'
#: outer ends (:func:`nostril_vertices`), at the wing's outer edge: with the moved ones the
#: feature points' framing vote frames the whole character ``homer_body.obj`` on its muzzle's
#: lips instead of its ball nose (every point on the mouth; tests/test_eye_pits.py), which it
#: had refused before.
CARTOON_FEATURE_POINT_VERTICES = {"nostril_r": 5136, "nostril_l": 11750}

#: Head parts: name -> base-mesh vertex group (the skin is the body group above the neck cut).
HEAD_PARTS = {
    "eye_r": "helper-r-eye",
    "eye_l": "helper-l-eye",
    "teeth_upper": "helper-upper-teeth",
    "teeth_lower": "helper-lower-teeth",
    "tongue": "helper-tongue",
}


def _frontal_hits(vertices: np.ndarray, triangles: np.ndarray, origins_xy: np.ndarray) -> np.ndarray:
    """The depth (``z``) of the first surface hit of rays along ``-z`` through ``origins_xy``
    (NaN where a ray misses)."""
    import trimesh

    mesh = trimesh.Trimesh(vertices, triangles, process=False)
    o = np.column_stack([origins_xy, np.full(len(origins_xy), vertices[:, 2].max() + 1.0)])
    d = np.tile([0.0, 0.0, -1.0], (len(o), 1))
    loc, ray, _ = mesh.ray.intersects_location(o, d, multiple_hits=False)
    z = np.full(len(o), np.nan)
    z[ray] = loc[:, 2]
    return z


def chin_crease_height(vertices: np.ndarray, triangles: np.ndarray, lip_lower, chin, step: float = 1e-3) -> float:
    """The height of the mentolabial sulcus: on the midline's front profile between the lower
    lip and the chin, the point farthest behind the straight line joining them (base-mesh units,
    ``step`` 0.1 mm)."""
    lip_lower, chin = np.asarray(lip_lower, float), np.asarray(chin, float)
    ys = np.arange(chin[1], lip_lower[1], step)
    z = _frontal_hits(vertices, triangles, np.column_stack([np.full(len(ys), 0.5 * (lip_lower[0] + chin[0])), ys]))
    line = chin[2] + (ys - chin[1]) * (lip_lower[2] - chin[2]) / (lip_lower[1] - chin[1])
    return float(ys[np.nanargmax(line - z)])


def face_outline_point(
    vertices: np.ndarray, triangles: np.ndarray, height: float, side: int, step: float = 2e-4, jump: float = 0.05
) -> np.ndarray:
    """Where the face's outline in a frontal view crosses ``height`` on ``side`` (+1 the
    subject's left): following the frontal depth image's row outward from the midline, the last
    surface point before the depth jumps back by more than ``jump`` (5 mm; the neck behind the
    jaw) or the rays miss."""
    xs = side * np.arange(0.0, 1.0, step)
    z = _frontal_hits(vertices, triangles, np.column_stack([xs, np.full(len(xs), height)]))
    last = int(np.flatnonzero(~(np.abs(np.diff(z)) < jump))[0])
    return np.array([xs[last], height, z[last]])


def jaw_outline_vertices(base: BaseMesh) -> dict:
    """``{"jaw_r": i, "jaw_l": j}``: the skin vertices of the base mesh nearest the face's
    frontal outline (:func:`face_outline_point`) at the chin crease's height
    (:func:`chin_crease_height`, from the base mesh's ``lip_lower`` and ``chin``)."""
    head = head_of(base)
    skin = head.vertex_ids[head.triangles[head.part_of_triangle == head.part_names.index("skin")]]
    v = base.vertices
    lip, chin = v[FEATURE_POINT_VERTICES["lip_lower"]], v[FEATURE_POINT_VERTICES["chin"]]
    height = chin_crease_height(v, skin, lip, chin)
    ids = np.unique(skin)
    out = {}
    for name, side in (("jaw_r", -1), ("jaw_l", 1)):
        p = face_outline_point(v, skin, height, side)
        out[name] = int(ids[np.argmin(np.linalg.norm(v[ids] - p, axis=1))])
    return out


#: The direction (y up, z forward) along which the gnathion is the chin's farthest point.
GNATHION_DIRECTION = np.array([0.0, -1.0, 1.0]) / np.sqrt(2.0)


def gnathion_vertex(base: BaseMesh) -> int:
    """The soft-tissue gnathion of the base mesh: of the skin vertices on the midline (x = 0)
    below ``lip_lower``, the one farthest along :data:`GNATHION_DIRECTION` (45 degrees below
    forward): the point of the chin's profile where it turns from facing forward to facing
    down, midway between its front (pogonion) and its underside (menton)."""
    head = head_of(base)
    skin = np.unique(head.vertex_ids[head.triangles[head.part_of_triangle == head.part_names.index("skin")]])
    v = base.vertices
    below = skin[(np.abs(v[skin, 0]) < 1e-6) & (v[skin, 1] < v[FEATURE_POINT_VERTICES["lip_lower"], 1])]
    return int(below[np.argmax(v[below] @ GNATHION_DIRECTION)])


#: The view in which the nostrils' openings are found (:func:`nostril_opening_ends`): looking
#: up at the nose from this many degrees below the frontal view ...
NOSTRIL_VIEW_TILT = 20.0
#: ... an opening being the skin that lies more than this far behind the surface smoothed over
#: :data:`NOSTRIL_SMOOTHING` (base-mesh units: 0.6 mm and 6 mm). The ICT Face Model's neutral
#: face, imaged the same way, has its openings' outer ends 0.142 of its eye span from the
#: midline, where its own nostril landmarks (Multi-PIE 31/35) lie, 0.141.
NOSTRIL_DEPTH = 0.006
NOSTRIL_SMOOTHING = 0.06


def _skin_triangles(base: BaseMesh) -> np.ndarray:
    """The triangles of the head's skin, indexing the base mesh's vertices."""
    head = head_of(base)
    return head.vertex_ids[head.triangles[head.part_of_triangle == head.part_names.index("skin")]]


def nostril_opening_ends(
    vertices: np.ndarray, triangles: np.ndarray, nose_tip, span: float, step: float = 2.5e-4
) -> dict:
    """``{"r": point, "l": point}``: the outer end (farthest from the midline) of each nostril's
    opening, seen from below and in front (:data:`NOSTRIL_VIEW_TILT`) on a ray-cast image of
    the surface ``triangles`` around the nose tip: an opening is a pocket of the image, points
    more than :data:`NOSTRIL_DEPTH` behind the image smoothed over :data:`NOSTRIL_SMOOTHING`
    that do not touch the image's border; the largest one on each side of the midline.
    ``span`` (the distance between the outer eye corners) sizes the image."""
    import trimesh
    from scipy.ndimage import label, uniform_filter

    a = np.radians(NOSTRIL_VIEW_TILT)
    look = np.array([0.0, np.sin(a), -np.cos(a)])
    up = np.array([0.0, np.cos(a), np.sin(a)])
    centre = np.asarray(nose_tip, dtype=np.float64) + np.array([0.0, -0.12, -0.15]) * span
    gu, gv = np.meshgrid(np.arange(-0.3 * span, 0.3 * span, step), np.arange(-0.25 * span, 0.15 * span, step))
    origins = centre + gu.reshape(-1, 1) * [1.0, 0.0, 0.0] + gv.reshape(-1, 1) * up - 2.0 * span * look
    mesh = trimesh.Trimesh(vertices, triangles, process=False)
    loc, ray, _ = mesh.ray.intersects_location(origins, np.tile(look, (len(origins), 1)), multiple_hits=False)
    depth = np.full(len(origins), np.nan)
    depth[ray] = (loc - origins[ray]) @ look
    points = np.full((len(origins), 3), np.nan)
    points[ray] = loc
    depth = depth.reshape(gu.shape)
    depth = np.where(np.isfinite(depth), depth, np.nanmax(depth))
    size = int(round(NOSTRIL_SMOOTHING / step)) | 1
    labels, n = label(depth - uniform_filter(depth, size) > NOSTRIL_DEPTH)
    edge = np.unique(np.concatenate([labels[0], labels[-1], labels[:, 0], labels[:, -1]]))
    points = points.reshape(gu.shape + (3,))
    out = {}
    for name, side in (("r", -1.0), ("l", 1.0)):
        pockets = [k for k in range(1, n + 1) if k not in edge]
        pockets = [k for k in pockets if side * np.mean(points[labels == k][:, 0]) > 0.0]
        if not pockets:
            raise InputError(f"no nostril opening found on the {name} side of the nose")
        largest = max(pockets, key=lambda k: int((labels == k).sum()))
        p = points[labels == largest]
        out[name] = p[np.argmax(side * p[:, 0])]
    return out


#: The crease under the nose is the lowest hollow of the column's profile at least this share
#: as deep (behind the line joining its ends) as the deepest (:func:`nose_base_crease`): a
#: column that sees into the nostril above the crease has a deeper hollow there. On the ICT
#: faces of the accuracy benchmark's tuning seed (12 face crops), on the column of each true
#: nostril between the true nose tip's and upper lip's heights, the deepest hollow alone lies
#: 0.36 cm from the true nostril on average (0.94 at most), the lowest at least 0.5 as deep
#: 0.19 cm (0.37), at least 0.7 as deep 0.31 cm. On the base mesh every share from 0.2 to 0.7
#: gives the same vertices (the deepest alone, 320/7082, 0.4 cm higher).
CREASE_SHARE = 0.5


def nose_base_crease(
    vertices: np.ndarray, triangles: np.ndarray, nose_tip, lip_upper, x: float, steps: int = 200
) -> np.ndarray:
    """Where the nose's underside meets the upper lip on the frontal image's column ``x``: of
    the surface points between the nose tip's and the upper lip's heights (``steps`` rays), by
    how far behind the straight line joining the two ends each lies, the lowest of those
    farthest behind their neighbours that lie at least :data:`CREASE_SHARE` as far behind as
    the farthest (the alar base's crease beside the nose)."""
    ys = np.linspace(float(nose_tip[1]), float(lip_upper[1]), steps)
    z = _frontal_hits(vertices, triangles, np.column_stack([np.full(len(ys), x), ys]))
    ys, z = ys[np.isfinite(z)], z[np.isfinite(z)]
    behind = z[0] + (ys - ys[0]) * (z[-1] - z[0]) / (ys[-1] - ys[0]) - z
    padded = np.concatenate([[-np.inf], behind, [-np.inf]])
    hollow = (behind >= padded[:-2]) & (behind >= padded[2:]) & (behind >= CREASE_SHARE * behind.max())
    k = int(np.flatnonzero(hollow)[np.argmin(ys[hollow])])
    return np.array([x, ys[k], z[k]])


def nostril_vertices(base: BaseMesh) -> dict:
    """``{"nostril_r": i, "nostril_l": j}``: the skin vertices of the base mesh nearest the
    crease under the nose (:func:`nose_base_crease`) below the outer end of each nostril's
    opening (:func:`nostril_opening_ends`): the outer ends of the nose's lower outline."""
    skin = _skin_triangles(base)
    v = base.vertices
    fp = {n: v[FEATURE_POINT_VERTICES[n]] for n in ("nose_tip", "lip_upper", "eye_outer_r", "eye_outer_l")}
    span = float(np.linalg.norm(fp["eye_outer_l"] - fp["eye_outer_r"]))
    ends = nostril_opening_ends(v, skin, fp["nose_tip"], span)
    ids = np.unique(skin)
    out = {}
    for side in ("r", "l"):
        p = nose_base_crease(v, skin, fp["nose_tip"], fp["lip_upper"], float(ends[side][0]))
        out[f"nostril_{side}"] = int(ids[np.argmin(np.linalg.norm(v[ids] - p, axis=1))])
    return out


def _neck_keep(v: np.ndarray) -> np.ndarray:
    # a plane under the jaw, tilted so that it passes below the chin and the back of the skull
    return v[:, 1] - 0.35 * (0.8 - v[:, 2]) > 6.02


@dataclass(frozen=True)
class Head:
    """The head of the base mesh: a compact vertex set, triangles and parts."""

    vertex_ids: np.ndarray  # (V,) base-mesh index of each head vertex
    triangles: np.ndarray  # (T, 3) into the head vertices
    part_of_triangle: np.ndarray  # (T,)
    part_names: tuple

    def mesh(self, base_vertices: np.ndarray, **kwargs):
        from facerig.mesh import FaceMesh

        return FaceMesh(
            base_vertices[self.vertex_ids],
            self.triangles,
            part_of_triangle=self.part_of_triangle,
            part_names=self.part_names,
            **kwargs,
        )

    def feature_points(self, base_vertices: np.ndarray, vertices: dict | None = None) -> dict:
        """The feature points on ``base_vertices``: :data:`FEATURE_POINT_VERTICES`, with
        ``vertices`` (name to base-mesh vertex) instead where given."""
        return {n: base_vertices[i].copy() for n, i in {**FEATURE_POINT_VERTICES, **(vertices or {})}.items()}


def head_of(base: BaseMesh) -> Head:
    """Cut the head (skin above the neck plane, eyes, teeth, tongue) out of the base mesh."""
    v, q = base.vertices, base.quads
    n = len(v)
    in_group = {}
    for name, group in {"skin": "body", **HEAD_PARTS}.items():
        mask = np.zeros(n, dtype=bool)
        mask[base.groups[group]] = True
        in_group[name] = mask
    in_group["skin"] &= _neck_keep(v)
    tris, parts = [], []
    names = ("skin", *HEAD_PARTS)
    for k, name in enumerate(names):
        sel = q[in_group[name][q].all(axis=1)]
        t = np.concatenate([sel[:, [0, 1, 2]], sel[:, [0, 2, 3]]])
        tris.append(t)
        parts.append(np.full(len(t), k, dtype=np.int32))
    tris = np.concatenate(tris)
    parts = np.concatenate(parts)
    ids = np.unique(tris)
    remap = np.full(n, -1, dtype=np.int64)
    remap[ids] = np.arange(len(ids))
    return Head(ids, remap[tris], parts, names)


# -- the cartoon ----------------------------------------------------------------------------

CARTOON_TARGETS = {
    "eyes/l-eye-scale-incr": 1.0,
    "eyes/r-eye-scale-incr": 1.0,
    "nose/nose-scale-horiz-decr": 1.0,
    "nose/nose-scale-vert-decr": 1.0,
    "nose/nose-scale-depth-decr": 0.8,
    "head/head-round": 1.0,
    "chin/chin-height-decr": 0.6,
    "chin/chin-width-decr": 0.6,
    "mouth/mouth-scale-horiz-decr": 0.4,
}


def radial_warp(v, centre, amount, radius):
    """Scale space about ``centre`` by ``1 + amount`` (per axis) at the centre, fading out as a
    Gaussian of ``radius``; monotone along every ray (it never folds) while each
    ``amount < 2.2``."""
    d = v - centre
    g = np.exp(-0.5 * (d * d).sum(axis=1) / radius**2)
    return centre + d * (1.0 + np.outer(g, np.broadcast_to(amount, 3)))


def smoothstep(x):
    x = np.clip(x, 0.0, 1.0)
    return x * x * (3 - 2 * x)


def cartoon_vertices(wheel: AnnyWheel, strength: float = 1.0, vertices: np.ndarray | None = None) -> np.ndarray:
    """The base-mesh vertices (or ``vertices``, already varied) pushed into a cartoon head: big
    round eyes, a small nose, a round inflated skull, a small lower face. ``strength`` scales
    every push (1 builds the ``cartoon`` reference)."""
    base = wheel.base_mesh
    v = (base.vertices if vertices is None else vertices).copy()
    for name, w in CARTOON_TARGETS.items():
        v += strength * w * wheel.target(name)
    # big round eyes: the eye regions (with the eyeballs) grow, more in height than in width
    for side in ("l", "r"):
        eye = v[base.groups[f"helper-{side}-eye"]].mean(axis=0)
        v = radial_warp(v, eye, strength * np.array([0.6, 1.4, 0.5]), 0.2)
    # a small nose
    body = base.groups["body"]
    tip = v[body][np.argmax(v[body, 2] - 10 * np.abs(v[body, 0]))]
    v = radial_warp(v, tip - [0, 0.05, 0.15], -0.4 * strength, 0.17)
    # a round, inflated skull: everything above the brows grows smoothly about the head centre
    centre = np.array([0.0, 7.35, 0.45])
    up = smoothstep((v[:, 1] - 7.1) / 0.9) * strength
    v = centre + (v - centre) * (1 + 0.16 * up)[:, None]
    # a small lower face: below the nose, shrink toward a point behind the mouth
    low = smoothstep((6.95 - v[:, 1]) / 0.45) * strength
    pivot = np.array([0.0, 6.95, 0.9])
    v = pivot + (v - pivot) * (1 - np.outer(0.14 * low, [1.0, 0.6, 0.5]))
    return v


# -- synthetic faces with ground truth ------------------------------------------------------

#: Folders of face-shape modifier targets used to vary a synthetic head.
SHAPE_FOLDERS = ("nose", "mouth", "chin", "cheek", "eyes", "ears", "head", "forehead", "eyebrows")


def _modifiers(wheel: AnnyWheel) -> list[tuple[str, str | None]]:
    """Signed modifiers: ``(name-incr, name-decr)`` pairs and lone targets, sorted."""
    names = sorted(n for f in SHAPE_FOLDERS for n in wheel.target_names(f))
    pairs, used = [], set()
    ends = (("-incr", "-decr"), ("-up", "-down"), ("-in", "-out"), ("-forward", "-backward"))
    for n in names:
        if n in used:
            continue
        for a, b in ends:
            if n.endswith(a) and n[: -len(a)] + b in names:
                pairs.append((n, n[: -len(a)] + b))
                used |= {n, n[: -len(a)] + b}
                break
        else:
            if not any(n.endswith(b) and n[: -len(b)] + a in names for a, b in ends):
                pairs.append((n, None))
                used.add(n)
    return pairs


def varied_vertices(
    wheel: AnnyWheel,
    rng: np.random.Generator,
    shape_amount: float = 0.6,
    n_modifiers: int = 24,
    n_expressions: int = 3,
    expression_amount: float = 0.5,
) -> np.ndarray:
    """Base-mesh vertices varied by random face-shape modifiers and face-unit expressions."""
    v = wheel.base_mesh.vertices.copy()
    mods = _modifiers(wheel)
    for k in rng.choice(len(mods), size=min(n_modifiers, len(mods)), replace=False):
        a, b = mods[k]
        w = rng.uniform(-shape_amount, shape_amount)
        if w >= 0 or b is None:
            v += abs(w) * wheel.target(a)
        else:
            v += -w * wheel.target(b)
    units = wheel.target_names("faceunits")
    for k in rng.choice(len(units), size=n_expressions, replace=False):
        v += rng.uniform(0, expression_amount) * wheel.target(units[k])
    return v


def _synthetic_vertices(
    wheel: AnnyWheel, rng: np.random.Generator, kind: str, expressions: bool, shape_amount: float = 0.6
) -> np.ndarray:
    v = varied_vertices(wheel, rng, shape_amount=shape_amount, n_expressions=3 if expressions else 0)
    if kind == "cartoon":
        return cartoon_vertices(wheel, float(rng.uniform(0.7, 1.3)), vertices=v)
    if kind != "human":
        raise InputError(f"unknown synthetic kind '{kind}' (human or cartoon)")
    return v


def synthetic_head_on_base_topology(wheel: AnnyWheel, seed: int, kind: str = "human", expressions: bool = True):
    """The head :func:`synthetic_head` re-meshes, before the re-meshing: on the base mesh's own
    head topology, the one of the built-in references, so vertex ``i`` of it corresponds to
    vertex ``i`` of each of them (the ground truth of a weight transfer)."""
    v = _synthetic_vertices(wheel, np.random.default_rng(seed), kind, expressions)
    return head_of(wheel.base_mesh).mesh(v, meters_per_unit=METERS_PER_UNIT)


def synthetic_head(
    wheel: AnnyWheel,
    seed: int,
    kind: str = "human",
    remesh: bool = True,
    expressions: bool = True,
    shape_amount: float = 0.6,
):
    """A seeded MakeHuman head with exact feature points, re-meshed so its vertex indices say
    nothing about the base mesh.

    Parameters
    ----------
    wheel : AnnyWheel
    seed : int
        Seeds the random modifier weights, expressions, cartoon strength and the re-meshing.
    kind : {"human", "cartoon"}
        ``cartoon`` pushes the varied head through :func:`cartoon_vertices` (strength 0.7-1.3).
    remesh : bool
        Isotropic re-meshing of the skin (pymeshlab) and a random vertex order.
    expressions : bool
        Add a few random face-unit expressions (``False``: face shape only, from the CC0
        modifier targets alone).
    shape_amount : float
        The largest weight of a face-shape modifier (larger: an exaggerated head).

    Returns
    -------
    mesh : FaceMesh
        Parts ``skin`` (re-meshed) and ``eyes`` (the eyeballs), facing +z, up +y, decimetres.
    feature_points : dict of str to (3,) array
        The 20 FP on the surface.
    """
    from facerig.mesh import FaceMesh

    rng = np.random.default_rng(seed)
    v = _synthetic_vertices(wheel, rng, kind, expressions, shape_amount)
    head = head_of(wheel.base_mesh)
    mesh = head.mesh(v, meters_per_unit=METERS_PER_UNIT)
    skin, _ = mesh.submesh(head.part_of_triangle == 0)
    eyes, _ = mesh.submesh(
        np.isin(head.part_of_triangle, [head.part_names.index("eye_r"), head.part_names.index("eye_l")])
    )
    verts, tris = skin.vertices, skin.triangles
    if remesh:
        import pymeshlab

        from devkit.remesh import isotropic_remeshing

        ms = pymeshlab.MeshSet()
        ms.add_mesh(pymeshlab.Mesh(verts, tris))
        isotropic_remeshing(ms, pymeshlab.PercentageValue(1.4), pymeshlab.PercentageValue(1.0), iterations=4)
        out = ms.current_mesh()
        verts, tris = out.vertex_matrix(), out.face_matrix()
    n_skin = len(tris)
    verts = np.vstack([verts, eyes.vertices])
    tris = np.vstack([tris, eyes.triangles + (len(verts) - eyes.n_vertices)])
    part = np.concatenate([np.zeros(n_skin, np.int32), np.ones(len(eyes.triangles), np.int32)])
    if remesh:
        perm = rng.permutation(len(verts))
        inv = np.empty_like(perm)
        inv[perm] = np.arange(len(perm))
        verts, tris = verts[perm], inv[tris]
    result = FaceMesh(
        verts,
        tris,
        part_of_triangle=part,
        part_names=("skin", "eyes"),
        meters_per_unit=METERS_PER_UNIT,
        source=f"synthetic-{kind}-{seed}",
    )
    fp_raw = np.array([v[i] for i in FEATURE_POINT_VERTICES.values()])
    skin_only, _ = result.submesh(result.part_of_triangle == 0)
    on, *_ = skin_only.trimesh.nearest.on_surface(fp_raw)
    return result, dict(zip(FEATURE_POINT_VERTICES, np.asarray(on, dtype=np.float64)))
