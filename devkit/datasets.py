"""Faces built from the ICT Face Model (ICT-FaceKit, MIT), for tests and benchmarks.

The model is never shipped with facerig: these loaders read the packed ``ict_face_model.npz``
from wherever it lies (``shared_dir() / "data/ict-facekit"`` by default, ``$FACERIG_SHARED``
overriding ``shared_dir()``) and build faces from it
at run time: ``neutral + identity_deltas . w + expression_deltas . e`` (cm, +z forward, +y up).

Crops
-----
``"narrow"``
    The model's "Narrow face area" (brows to chin, cheek to cheek: a mask-like cut) and the
    eyeballs.
``"face"``
    The Face part (the model's "Full face area": forehead, ears, front of the neck) and the
    eyeballs: a face-only mesh.
``"whole"``
    The whole head: Face, Head and Neck, mouth socket, eye sockets and eyeballs.

Every crop leaves out the eye add-ons (eyelashes, eye occlusion, lacrimal fluid, eye blend):
the model's README warns that they are strips and films standing in front of the lids, which a
frontal depth image would see instead of the skin. Gums, tongue and teeth (closed inner shells)
are left out as well.

Feature points come from ``landmarks68_jaw_substituted`` through the Multi-PIE indices of
:data:`facerig.conventions.MULTIPIE68`: one landmark vertex, or the midpoint of two snapped to
the nearest point of the Face part.
"""

from __future__ import annotations

import os
from functools import lru_cache
from pathlib import Path

import numpy as np
import scipy.sparse as sp

from facerig.conventions import FP_NAMES, MULTIPIE68
from facerig.errors import InputError
from facerig.mesh import FaceMesh
from facerig.references.falloff import falloff_weights, nearest_gaps
from facerig.references.package import Reference
from facerig.skinning.skeleton import star_skeleton
from facerig.skinning.weights import sparse_top_k

ICT_FILE = "ict_face_model.npz"
CROPS = ("narrow", "face", "whole")
_EYES = ("Eyeball left", "Eyeball right")
CROP_PARTS = {
    "narrow": ("Face",) + _EYES,
    "face": ("Face",) + _EYES,
    "whole": ("Face", "Head and Neck", "Mouth socket", "Eye socket left", "Eye socket right") + _EYES,
}


def shared_dir(start: str | os.PathLike | None = None) -> Path:
    """The shared data folder (``shared/`` beside the source checkout).

    ``$FACERIG_SHARED`` wins. Otherwise ``shared/`` beside the checkout that holds ``start``
    (a test or benchmark file: ``start/../../shared``), else beside this package's own checkout,
    else beside the current directory. When none exists, the first candidate is returned.
    """
    env = os.environ.get("FACERIG_SHARED")
    if env:
        return Path(env)
    candidates = []
    if start is not None:
        candidates.append(Path(start).resolve().parents[1].parent / "shared")
    candidates.append(Path(__file__).resolve().parents[1].parent / "shared")  # source checkout
    candidates.append(Path.cwd().resolve().parent / "shared")  # run from the checkout's root
    for c in candidates:
        if c.is_dir():
            return c
    return candidates[0]


def ict_model_path(start: str | os.PathLike | None = None) -> Path:
    """Where the ICT Face Model npz is expected (it may be absent); see :func:`shared_dir`."""
    return shared_dir(start) / "data" / "ict-facekit" / ICT_FILE


@lru_cache(maxsize=2)
def _load(path: str) -> dict:
    try:
        with np.load(path) as npz:
            return {k: npz[k] for k in npz.files}  # decompress each array once
    except (OSError, ValueError) as exc:
        raise InputError(f"cannot read the ICT Face Model ({exc})", path) from None


def ict_model(path: str | os.PathLike | None = None) -> dict:
    """The ICT Face Model arrays (a dict, read once per path and then cached).

    Parameters
    ----------
    path : path-like, optional
        The npz file or the folder holding it; default :func:`ict_model_path`.

    Raises
    ------
    InputError
        When the file is missing or unreadable.
    """
    p = ict_model_path() if path is None else Path(path)
    if p.is_dir():
        p = p / ICT_FILE
    if not p.is_file():
        raise InputError("ICT Face Model not found", p)
    return _load(str(p.resolve()))


def _part_triangles(model: dict, crop: str) -> tuple[np.ndarray, np.ndarray, tuple[str, ...]]:
    """Triangle indices (into ``faces_tri``) of a crop, their part index, and the part names."""
    if crop not in CROPS:
        raise ValueError(f"crop must be one of {CROPS}, not {crop!r}")
    names = [str(n) for n in model["part_names"]]
    wanted = CROP_PARTS[crop]
    tris, part = [], []
    for k, name in enumerate(wanted):
        a, b = model["part_tri_ranges"][names.index(name)]
        if crop == "narrow" and name == "Face":
            areas = [str(n) for n in model["face_area_names"]]
            poly_stop = model["face_area_face_ranges"][areas.index("Narrow face area")][1]
            b = int(model["faces_poly_first_tri"][poly_stop])
        tris.append(np.arange(a, b))
        part.append(np.full(b - a, k, np.int32))
    return np.concatenate(tris), np.concatenate(part), tuple(wanted)


def ict_vertices(model: dict, identity=None, expression=None) -> np.ndarray:
    """``neutral + identity_deltas . identity + expression_deltas . expression`` (V, 3) float64.

    ``identity`` has up to 100 weights in standard deviations; ``expression`` up to 53 weights in
    [0, 1] (model order, see ``model["expression_names"]``), or a dict name -> weight.
    """
    v = model["neutral"].astype(np.float64)
    if identity is not None:
        w = np.asarray(identity, dtype=np.float64).ravel()
        if len(w) > len(model["identity_deltas"]):
            raise ValueError(f"at most {len(model['identity_deltas'])} identity weights")
        v = v + np.tensordot(w, model["identity_deltas"][: len(w)].astype(np.float64), 1)
    if expression is not None:
        if isinstance(expression, dict):
            names = [str(n) for n in model["expression_names"]]
            e = np.zeros(len(names))
            for name, value in expression.items():
                if name not in names:
                    raise ValueError(f"the ICT model has no expression {name!r}")
                e[names.index(name)] = value
        else:
            e = np.asarray(expression, dtype=np.float64).ravel()
        if len(e) > len(model["expression_deltas"]):
            raise ValueError(f"at most {len(model['expression_deltas'])} expression weights")
        v = v + np.tensordot(e, model["expression_deltas"][: len(e)].astype(np.float64), 1)
    return v


def ict_feature_points(model: dict, vertices: np.ndarray) -> dict:
    """The 20 FP of a face built from the model (``vertices`` as from :func:`ict_vertices`)."""
    import trimesh

    lm = model["landmarks68_jaw_substituted"]
    fp = {}
    pairs = {}
    for name in FP_NAMES:
        idx = MULTIPIE68[name]
        if len(idx) == 1:
            fp[name] = vertices[lm[idx[0]]].copy()
        else:
            pairs[name] = vertices[lm[list(idx)]].mean(0)
    if pairs:
        a, b = model["part_tri_ranges"][[str(n) for n in model["part_names"]].index("Face")]
        face = trimesh.Trimesh(vertices, model["faces_tri"][a:b], process=False, validate=False)
        closest, _, _ = trimesh.proximity.closest_point(face, np.array(list(pairs.values())))
        fp.update(zip(pairs, closest.astype(np.float64)))
    return {name: fp[name] for name in FP_NAMES}


def ict_face(model: dict, identity=None, expression=None, crop: str = "face") -> tuple[FaceMesh, dict]:
    """A face of the ICT model as a :class:`FaceMesh` and its 20 feature points.

    Parameters
    ----------
    model : dict
        From :func:`ict_model`.
    identity : (<=100,) array, optional
        Identity weights in standard deviations (``rng.standard_normal(100)`` for a random one).
    expression : (<=53,) array or dict, optional
        Expression weights in [0, 1].
    crop : {"narrow", "face", "whole"}
        Which parts to keep (see the module notes).

    Returns
    -------
    mesh : FaceMesh
        Parts named as in the model; units cm (``meters_per_unit`` 0.01); +z forward, +y up.
    feature_points : dict of str to (3,) array
        The 20 standard FP on that mesh.
    """
    vertices = ict_vertices(model, identity, expression)
    tri_index, part, names = _part_triangles(model, crop)
    full = FaceMesh(
        vertices,
        model["faces_tri"][tri_index],
        part_of_triangle=part,
        part_names=names,
        meters_per_unit=0.01,
        source=f"ICT Face Model ({crop})",
    )
    mesh, _keep = full.submesh(np.ones(full.n_triangles, bool))
    return mesh, ict_feature_points(model, vertices)


def ict_vertex_ids(model: dict, crop: str = "face") -> np.ndarray:
    """The model vertex index of each vertex of :func:`ict_face`'s mesh for ``crop``, in order
    (to restrict per-vertex model data, such as the expression deltas, to that mesh)."""
    tri_index, _, _ = _part_triangles(model, crop)
    return np.unique(model["faces_tri"][tri_index])


def gaussian_fp_weights(
    vertices: np.ndarray, feature_points: dict, max_influences: int = 8, spread: float = 0.6, root_level: float = 2.0
) -> sp.csr_matrix:
    """Smooth stand-in skin weights: a Gaussian of the distance to each FP, plus a root joint.

    The radius of FP ``j`` is ``spread`` times the distance to its nearest other FP. The root
    joint gets the constant raw weight of an FP at ``root_level`` radii, so what lies far from
    every FP follows the root. The ``max_influences`` largest weights of each vertex are kept
    and normalised.

    Returns
    -------
    scipy.sparse.csr_matrix (V, 1 + n_fp) float32
        Column 0 is the root, then the FPs in the order of ``feature_points``.
    """
    names = list(feature_points)
    p = np.array([feature_points[n] for n in names], dtype=np.float64)
    w = falloff_weights(vertices, p, sigma=spread * nearest_gaps(p), root_level=root_level)
    return sparse_top_k(w, max_influences)


def ict_reference(
    model: dict, crop: str = "face", identity=None, expression=None, name: str | None = None
) -> Reference:
    """A rigged reference built from the ICT model with stand-in weights.

    Joint 0 is the root (at the centroid of the FPs), then one joint per standard FP at the FP,
    parented to the root. Weights come from :func:`gaussian_fp_weights`.
    """
    mesh, fp = ict_face(model, identity, expression, crop)
    skeleton = star_skeleton(np.mean(list(fp.values()), axis=0), fp)
    ref = Reference(
        name=name or f"ict-neutral-{crop}",
        kind="human",
        mesh=mesh,
        feature_points=fp,
        joint_names=skeleton.names,
        joint_parents=skeleton.parents,
        joint_positions=skeleton.positions,
        weights=gaussian_fp_weights(mesh.vertices, fp),
        facing="+z",
        up="+y",
        units="cm",
        meters_per_unit=0.01,
        description=f"ICT Face Model neutral ({crop} crop), Gaussian stand-in weights",
        credits="ICT Face Model, USC Institute for Creative Technologies (MIT)",
    )
    ref.check()
    return ref
