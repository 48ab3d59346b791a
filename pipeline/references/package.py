"""Reference rigs: a face mesh an artist (or the authoring step) already rigged.

A reference package is a directory::

    reference.json   manifest: name, kind, units, facing axis, feature points, joints, files
    rig.npz          mesh (vertices, triangles, parts, uv) and skin weights (fixed-K influences),
                     and optionally expression shapes (``shape_names``, ``shape_deltas`` (S, V, 3))
                     and their inbetweens (``inbetween_shapes``, ``inbetween_weights``,
                     ``inbetween_deltas`` (N, V, 3))

The manifest's ``shapes`` (optional) lists the shapes' names and says how they were made
(``method``, ``description``, ``credits``).

``reference.json`` is validated by ``schemas/reference.schema.json``. Joint 0 is always the
root joint that holds what no feature point should move; every standard feature point is a joint
of the same name; references imported from artist rigs may carry extra joints.
"""

from __future__ import annotations

import json
import os
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path

import numpy as np
import scipy.sparse as sp

from facerig.conventions import FP_NAMES, ROOT_JOINT
from facerig.errors import InputError
from facerig.io.arrays import load_arrays, save_arrays
from facerig.io.atomic import atomic_write_text
from facerig.mesh import FaceMesh
from facerig.method.shapes import ExpressionShapes
from facerig.skinning.weights import csr_to_influences, influences_to_csr

MANIFEST = "reference.json"
FORMAT_VERSION = 1


@dataclass(frozen=True, eq=False)
class Reference:
    """A rigged reference face.

    Parameters
    ----------
    name, kind : str
        Registry name and family (``human``, ``cartoon``, ...).
    mesh : FaceMesh
        The reference surface (all parts).
    feature_points : dict of str to (3,) array
        FP positions on the surface, in the mesh's coordinates.
    joint_names : tuple of str
        ``joint_names[0]`` is the root; the others are FPs or extra joints.
    joint_parents : tuple of int
        Parent index of each joint (-1 for the root).
    joint_positions : (J, 3) array
        Joint positions (an FP joint sits at its FP).
    weights : scipy.sparse.csr_matrix, (V, J) float32
        Skin weights, non-negative, each row summing to 1.
    facing, up : str
        Axis the face looks along and the up axis, as ``"+z"``, ``"+y"``.
    units : str
        Name of the length unit; ``meters_per_unit`` its size in metres.
    depth_parts : tuple of str
        Parts used for the depth image (empty: all parts).
    shapes : ExpressionShapes or None
        Named expression shapes on the mesh (``None``: the reference has none).
    """

    name: str
    kind: str
    mesh: FaceMesh
    feature_points: dict
    joint_names: tuple
    joint_parents: tuple
    joint_positions: np.ndarray
    weights: sp.csr_matrix
    facing: str = "+z"
    up: str = "+y"
    units: str = "unit"
    meters_per_unit: float = 1.0
    depth_parts: tuple = ()
    description: str = ""
    credits: str = ""
    path: Path | None = None
    manifest: dict = field(default_factory=dict)
    shapes: ExpressionShapes | None = None

    @cached_property
    def dense_weights(self) -> np.ndarray:
        """(V, J) float32 weights as a dense array."""
        return np.asarray(self.weights.todense(), dtype=np.float32)

    def check(self) -> None:
        """Raise :class:`InputError` when the rig is inconsistent."""
        where = self.path or self.name
        missing = [n for n in FP_NAMES if n not in self.feature_points]
        if missing:
            raise InputError(f"reference lacks standard feature points {missing}", where)
        if self.joint_names[0] != ROOT_JOINT:
            raise InputError(f"joint 0 must be '{ROOT_JOINT}'", where)
        if self.weights.shape != (self.mesh.n_vertices, len(self.joint_names)):
            raise InputError(
                f"weights are {self.weights.shape}, expected {(self.mesh.n_vertices, len(self.joint_names))}", where
            )
        w = self.weights
        if w.nnz and (w.data.min() < 0 or not np.all(np.isfinite(w.data))):
            raise InputError("weights must be finite and non-negative", where)
        sums = np.asarray(w.sum(axis=1)).ravel()
        if not np.allclose(sums, 1.0, atol=1e-4):
            raise InputError(f"weights of {int((abs(sums - 1) > 1e-4).sum())} vertices do not sum to 1", where)
        if self.shapes is not None and self.shapes.deltas.shape[1] != self.mesh.n_vertices:
            raise InputError(
                f"shapes have {self.shapes.deltas.shape[1]} vertices, the mesh {self.mesh.n_vertices}", where
            )


def _manifest_error(path, msg):
    return InputError(f"bad reference manifest: {msg}", path)


def read_reference_package(path: str | os.PathLike) -> Reference:
    """Read a reference package directory (or its ``reference.json``).

    Raises
    ------
    InputError
        When the directory, the manifest or the rig file is missing or malformed.
    """
    manifest_path, manifest = _read_manifest(Path(path))
    root = manifest_path.parent
    rig_file = root / manifest["files"]["rig"]
    arrays = _read_rig_arrays(rig_file)
    names, parents = _joint_tree(manifest["joints"], manifest_path)
    mesh = FaceMesh(
        arrays["vertices"],
        arrays["triangles"],
        part_of_triangle=arrays.get("part_of_triangle"),
        part_names=tuple(str(s) for s in arrays.get("part_names", np.array(["mesh"]))),
        uv=arrays.get("uv"),
        meters_per_unit=manifest.get("meters_per_unit"),
        source=str(rig_file),
    )
    ref = Reference(
        name=manifest["name"],
        kind=manifest["kind"],
        mesh=mesh,
        feature_points={k: np.asarray(v, dtype=np.float64) for k, v in manifest["feature_points"].items()},
        joint_names=names,
        joint_parents=parents,
        joint_positions=np.asarray([j["position"] for j in manifest["joints"]], dtype=np.float64),
        weights=_skin_weights(arrays, mesh.n_vertices, len(names), rig_file),
        facing=manifest.get("facing", "+z"),
        up=manifest.get("up", "+y"),
        units=manifest.get("units", "unit"),
        meters_per_unit=float(manifest.get("meters_per_unit", 1.0)),
        depth_parts=tuple(manifest.get("depth_parts", manifest.get("skin_parts", ()))),  # skin_parts: before 0.2
        description=manifest.get("description", ""),
        credits=manifest.get("credits", ""),
        path=root,
        manifest=manifest,
        shapes=_shapes(arrays, manifest, rig_file),
    )
    ref.check()
    return ref


def _read_manifest(path: Path) -> tuple[Path, dict]:
    """The manifest's path and its content, checked against ``reference.schema.json``."""
    manifest_path = path if path.name == MANIFEST else path / MANIFEST
    if not manifest_path.parent.is_dir():
        raise InputError("reference not found (no such directory)", manifest_path.parent)
    if not manifest_path.is_file():
        raise InputError(f"not a reference package (no {MANIFEST})", manifest_path.parent)
    try:
        manifest = json.loads(manifest_path.read_text(encoding="utf-8"))
    except (UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise _manifest_error(manifest_path, f"invalid JSON ({exc})") from None
    from facerig.io.schemas import validate_manifest

    validate_manifest(manifest, manifest_path)
    return manifest_path, manifest


def _read_rig_arrays(rig_file: Path) -> dict:
    arrays = load_arrays(rig_file)
    need = {"vertices", "triangles", "influence_joints", "influence_weights"}
    if not need <= arrays.keys():
        raise InputError(f"rig file lacks arrays {sorted(need - arrays.keys())}", rig_file)
    return arrays


def _joint_tree(joints: list, manifest_path: Path) -> tuple[tuple, tuple]:
    """Joint names and parent indices (-1 for a root) of the manifest's ``joints``."""
    names = tuple(j["name"] for j in joints)
    index = {n: i for i, n in enumerate(names)}
    parents = tuple(-1 if j.get("parent") is None else index.get(j["parent"], -2) for j in joints)
    if -2 in parents:
        raise _manifest_error(manifest_path, "a joint names a parent that is not a joint")
    return names, parents


def _skin_weights(arrays: dict, n_vertices: int, n_joints: int, rig_file: Path) -> sp.csr_matrix:
    inf_j, inf_w = arrays["influence_joints"], arrays["influence_weights"]
    if inf_j.shape != inf_w.shape or inf_j.shape[0] != n_vertices:
        raise InputError("influence arrays do not match the vertices", rig_file)
    if inf_j.size and (inf_j.min() < 0 or inf_j.max() >= n_joints):
        raise InputError("an influence names a joint that does not exist", rig_file)
    return influences_to_csr(inf_j, inf_w, n_joints)


def _shapes(arrays: dict, manifest: dict, rig_file: Path) -> ExpressionShapes | None:
    """The package's expression shapes: the rig file's arrays, named as in the manifest."""
    info = manifest.get("shapes")
    if info is None and "shape_deltas" not in arrays:
        return None
    if info is None or "shape_deltas" not in arrays or "shape_names" not in arrays:
        raise InputError("expression shapes need the manifest's shapes and the rig's shape arrays", rig_file)
    names = tuple(str(n) for n in arrays["shape_names"])
    if list(names) != list(info["names"]):
        raise InputError("the rig's shape names differ from the manifest's", rig_file)
    try:
        inbetweens = ()
        if "inbetween_shapes" in arrays:
            inbetweens = tuple(zip((str(n) for n in arrays["inbetween_shapes"]), arrays["inbetween_weights"]))
        return ExpressionShapes(
            names, arrays["shape_deltas"], info.get("method", ""), inbetweens, arrays.get("inbetween_deltas")
        )
    except ValueError as exc:
        raise InputError(f"bad expression shapes: {exc}", rig_file) from None


def shapes_manifest(shapes: ExpressionShapes, description: str = "", credits: str = "") -> dict:
    """The manifest's ``shapes``: names and how they were made."""
    return {"names": list(shapes.names), "method": shapes.method, "description": description, "credits": credits}


def _round(a, nd=6):
    return [round(float(x), nd) for x in a]


def reference_manifest(ref: Reference, rig_file: str = "rig.npz", extra: dict | None = None) -> dict:
    """The ``reference.json`` dict of a reference (JSON-ready, stable key order)."""
    manifest = {
        "format_version": FORMAT_VERSION,
        "name": ref.name,
        "kind": ref.kind,
        "description": ref.description,
        "credits": ref.credits,
        "units": ref.units,
        "meters_per_unit": ref.meters_per_unit,
        "facing": ref.facing,
        "up": ref.up,
        "depth_parts": list(ref.depth_parts),
        "max_influences": int(np.diff(ref.weights.indptr).max(initial=0)),
        "feature_points": {n: _round(ref.feature_points[n]) for n in ref.feature_points},
        "joints": [
            {
                "name": n,
                "parent": None if p < 0 else ref.joint_names[p],
                "position": _round(ref.joint_positions[i]),
            }
            for i, (n, p) in enumerate(zip(ref.joint_names, ref.joint_parents))
        ],
        "files": {"rig": rig_file},
    }
    if ref.shapes is not None:
        manifest["shapes"] = {**shapes_manifest(ref.shapes), **ref.manifest.get("shapes", {})}
        manifest["shapes"]["names"] = list(ref.shapes.names)
    if extra:
        manifest.update(extra)
    return manifest


def save_reference(
    ref: Reference, directory: str | os.PathLike, max_influences: int = 8, extra: dict | None = None
) -> Path:
    """Write ``ref`` as a reference package in ``directory`` (reproducible bytes)."""
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    ref.check()
    idx, val = csr_to_influences(ref.weights, max_influences)
    arrays = {
        "vertices": ref.mesh.vertices.astype(np.float64),
        "triangles": ref.mesh.triangles.astype(np.int32),
        "part_names": np.array(ref.mesh.part_names),
        "influence_joints": idx,
        "influence_weights": val,
    }
    if ref.mesh.part_of_triangle is not None:
        arrays["part_of_triangle"] = ref.mesh.part_of_triangle
    if ref.mesh.uv is not None:
        arrays["uv"] = ref.mesh.uv
    if ref.shapes is not None:
        arrays["shape_names"] = np.array(ref.shapes.names)
        arrays["shape_deltas"] = ref.shapes.deltas.astype(np.float32)
        if ref.shapes.inbetweens:
            arrays["inbetween_shapes"] = np.array([n for n, _ in ref.shapes.inbetweens])
            arrays["inbetween_weights"] = np.array([w for _, w in ref.shapes.inbetweens], dtype=np.float64)
            arrays["inbetween_deltas"] = ref.shapes.inbetween_deltas.astype(np.float32)
    save_arrays(directory / "rig.npz", arrays)
    manifest = reference_manifest(ref, "rig.npz", extra)
    manifest["max_influences"] = int(min(max_influences, manifest["max_influences"] or max_influences))
    atomic_write_text(directory / MANIFEST, json.dumps(manifest, indent=1) + "\n")
    return directory
