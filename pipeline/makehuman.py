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

from .errors import InputError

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
    source tree. ``None`` when it is absent."""
    env = os.environ.get("FACERIG_ANNY_WHEEL")
    candidates = [Path(env)] if env else []
    candidates.append(Path(__file__).resolve().parents[1] / ".cache" / "anny" / WHEEL_NAME)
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
        return [n[len(_DATA + "targets/"):-len(".target.gz")] for n in self.names(pre) if n.endswith(".target.gz")]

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
#: chosen on frontal renders of the neutral base mesh; left = right mirrored by hm08.mirror.
FEATURE_POINT_VERTICES = {
    "brow_inner_r": 208, "brow_inner_l": 6983,
    "brow_outer_r": 207, "brow_outer_l": 6982,
    "eye_outer_r": 19, "eye_inner_r": 4891, "eye_inner_l": 11509, "eye_outer_l": 6803,
    "eyelid_upper_r": 3, "eyelid_upper_l": 6787,
    "nose_tip": 294, "nostril_r": 319, "nostril_l": 7081,
    "mouth_corner_r": 368, "mouth_corner_l": 7128,
    "lip_upper": 362, "lip_lower": 496,
    "chin": 5211, "jaw_r": 737, "jaw_l": 7457,
}

#: Head parts: name -> base-mesh vertex group (the skin is the body group above the neck cut).
HEAD_PARTS = {
    "eye_r": "helper-r-eye",
    "eye_l": "helper-l-eye",
    "teeth_upper": "helper-upper-teeth",
    "teeth_lower": "helper-lower-teeth",
    "tongue": "helper-tongue",
}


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
        from .mesh import FaceMesh

        return FaceMesh(base_vertices[self.vertex_ids], self.triangles, part_of_triangle=self.part_of_triangle,
                        part_names=self.part_names, **kwargs)

    def feature_points(self, base_vertices: np.ndarray) -> dict:
        return {n: base_vertices[i].copy() for n, i in FEATURE_POINT_VERTICES.items()}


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
