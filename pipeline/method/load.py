"""Step 1 — load: read an asset file as a scene, and its face as a :class:`FaceMesh`.

Formats are one entry each in :data:`LOADERS` (suffix -> function returning a
:class:`facerig.io.scene.Scene`). :func:`load_target` reads the whole asset and says which
meshes are the face (:func:`facerig.io.scene.assign_roles`); :func:`load_mesh` returns the
face alone, as the method takes it. Multi-part files (eyes, teeth, eyelashes as separate
objects) stay multi-part: each object becomes a named part.
"""

from __future__ import annotations

import os
import warnings
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from facerig.errors import InputError
from facerig.io.scene import Asset, Scene, assign_roles, face_mesh
from facerig.mesh import FaceMesh, used_vertices

#: A mesh with more triangles than this is refused before it is rigged (the method's peak memory
#: grows about linearly, some 0.6 kB a triangle at the default resolution, 1.4 GB at 1.5M
#: triangles in benchmarks/results/speed.json: about 4 GB by that slope, not measured beyond
#: 1.5M). ``--max-triangles`` changes it.
DEFAULT_MAX_TRIANGLES = 5_000_000
#: Coordinates beyond this do not survive float32 (every output format stores float32).
FLOAT32_MAX = float(np.finfo(np.float32).max)


def _gltf(path: Path) -> Scene:
    from facerig.io.scene.gltf import read_gltf_scene

    return read_gltf_scene(path)


def _usd(path: Path) -> Scene:
    from facerig.io.scene.usd import read_usd_scene

    return read_usd_scene(path)


def _mesh_file(reader: str):
    def read(path: Path) -> Scene:
        from facerig.io.scene import meshfiles

        return getattr(meshfiles, reader)(path)

    read.__name__ = reader
    return read


#: File suffix -> scene reader. Adding a format is adding one entry (and its suffix to
#: :data:`facerig.io.files.MESH_SUFFIXES`).
LOADERS = {
    ".obj": _mesh_file("read_obj"),
    ".ply": _mesh_file("read_ply"),
    ".stl": _mesh_file("read_stl"),
    ".off": _mesh_file("read_off"),
    ".glb": _gltf,
    ".gltf": _gltf,
    ".usd": _usd,
    ".usda": _usd,
    ".usdc": _usd,
    ".usdz": _usd,
}


def check_mesh(mesh: FaceMesh, path, max_triangles: int | None = DEFAULT_MAX_TRIANGLES) -> FaceMesh:
    """``mesh`` when the method can work on it; an :class:`InputError` naming ``path`` says
    what is wrong otherwise (no triangles, too many, coordinates that are not finite or do not
    fit float32, indices out of range, no extent, no area)."""
    if mesh.n_triangles == 0:
        raise InputError("the mesh is empty (no triangles)", path)
    if max_triangles is not None and mesh.n_triangles > max_triangles:
        raise InputError(
            f"the mesh has {mesh.n_triangles} triangles, more than the limit of {max_triangles} "
            "(--max-triangles; decimate the mesh, or raise the limit if the machine has the memory)",
            path,
        )
    if not np.all(np.isfinite(mesh.vertices)):
        raise InputError("the mesh has NaN or infinite vertex coordinates", path)
    if np.abs(mesh.vertices).max() > FLOAT32_MAX:
        raise InputError("the mesh has coordinates too large for float32 (beyond 3.4e38)", path)
    if mesh.triangles.min() < 0 or mesh.triangles.max() >= mesh.n_vertices:
        raise InputError("a triangle refers to a vertex that does not exist", path)
    if not mesh.diagonal > 0:
        raise InputError("the mesh has no extent (all its vertices are at one point)", path)
    scale = np.abs(mesh.vertices[used_vertices(mesh.n_vertices, mesh.triangles)]).max()
    if not _has_area(mesh, scale, 1e-12 * (mesh.diagonal / scale) ** 2):
        raise InputError("the mesh has no area (its vertices lie on a line)", path)
    return mesh


#: Triangles whose area :func:`check_mesh` sums at a time.
AREA_BLOCK = 65_536


def _has_area(mesh: FaceMesh, scale: float, least: float) -> bool:
    """Whether the triangles of ``mesh`` scaled by ``1 / scale`` (tiny or huge meshes alike)
    have more than ``least`` area between them: summed a block at a time, done as soon as the
    sum passes ``least`` (on a real mesh, the first block; the areas are not negative, so the
    answer is that of the whole sum)."""
    area = 0.0
    for start in range(0, mesh.n_triangles, AREA_BLOCK):
        tri = mesh.vertices[mesh.triangles[start : start + AREA_BLOCK]] / scale
        area += float(np.linalg.norm(np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]), axis=1).sum())
        if area > least:
            return True
    return False


@dataclass(frozen=True, eq=False)
class Target:
    """What :func:`load_target` read: the face to rig and the asset it is part of.

    ``mesh`` is the face in world space (the method's input); ``asset`` is the whole scene with
    the role of each mesh (face, rigid, static) and where each face mesh's vertices sit in
    ``mesh``.
    """

    mesh: FaceMesh
    asset: Asset


def load_scene(path: str | os.PathLike) -> Scene:
    """Read an asset file as a :class:`facerig.io.scene.Scene`.

    Raises
    ------
    InputError
        When the file is missing, not a regular file, of an unknown type, or unreadable, with
        one line that says what is wrong.
    """
    from facerig.io.files import check_mesh_file

    path = check_mesh_file(path)
    try:
        # a reader library's numeric warnings on a broken file (NaN, overflow) are not shown:
        # what is wrong with the data is checked and said afterwards, in one line
        with warnings.catch_warnings(), np.errstate(all="ignore"):
            warnings.simplefilter("ignore", RuntimeWarning)
            return LOADERS[path.suffix.lower()](path)
    except InputError:
        raise
    except (MemoryError, RecursionError):
        raise InputError("the file is too large or too deeply nested to read", path) from None


def load_target(path: str | os.PathLike, max_triangles: int | None = DEFAULT_MAX_TRIANGLES) -> Target:
    """Read an asset and its face (see :class:`Target`).

    Parameters
    ----------
    path : path-like
        An OBJ (with its MTL), PLY, STL, OFF, glTF/GLB or USD (usda/usdc/usdz) file.
    max_triangles : int or None
        Refuse a face of more triangles (None: no limit).

    Raises
    ------
    InputError
        See :func:`load_scene` and :func:`check_mesh`.
    """
    scene = load_scene(path)
    if max_triangles is not None and scene.n_triangles > max_triangles:
        raise InputError(
            f"the asset has {scene.n_triangles} triangles, more than the limit of {max_triangles} "
            "(--max-triangles; decimate it, or raise the limit if the machine has the memory)",
            path,
        )
    if not scene.mesh_nodes():
        raise InputError("the mesh is empty (no triangles)", path)
    mesh, asset = face_mesh(assign_roles(scene))
    return Target(check_mesh(mesh, path, max_triangles), asset)


def load_mesh(path: str | os.PathLike) -> FaceMesh:
    """Read the face of a mesh file.

    Parameters
    ----------
    path : str or PathLike
        An OBJ, PLY, STL, OFF, glTF/GLB or USD (usda/usdc/usdz) file.

    Returns
    -------
    FaceMesh
        The face's vertices and triangles in world space, in the file's own units and axes,
        with parts, UVs and normals when the file has them. When some meshes of the file are
        named as a head or face, the face is those (see :func:`facerig.io.scene.assign_roles`);
        otherwise it is every mesh.

    Raises
    ------
    InputError
        When the file is missing, of an unknown type, unreadable, or holds no usable mesh.
    """
    return load_target(path, max_triangles=None).mesh
