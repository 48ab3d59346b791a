"""The document model of an asset: what the loaders fill and the exporters write back.

A :class:`Scene` is the whole input file: its nodes (names, hierarchy, local transforms), its
meshes (each a list of :class:`Geometry` vertex sets and the :class:`Primitive`\\ s that draw
them, with their materials), its materials, textures and images (image bytes kept as they were
read), and what the file declares about units and axes. A glTF or USD file also keeps its
*native* document (:attr:`Scene.native`): the exporters of the same format write that document
back with the rig added (glTF-Transform's way: read a document, add to it, write it), and use
the model only to convert between formats.

An :class:`Asset` is a scene with a role for each mesh node (:func:`assign_roles`):

* ``face``: rigged (the rig's :class:`~facerig.mesh.FaceMesh` is made of these, in world space,
  see :func:`face_mesh`);
* ``rigid``: bound rigidly to the root joint (parts that sit on or in the head: eyes, teeth,
  hats);
* ``static``: written back as it was, not skinned (a body, a prop).

Conventions: matrices are ``(4, 4)`` float64, column-vector (glTF's); texture coordinates have
their origin at the bottom left (OBJ's and USD's; glTF's are flipped on reading and writing);
colours are RGBA floats in 0..1 as the file stores them (no colour-space conversion).
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np

#: The roles of :func:`assign_roles`.
ROLES = ("face", "rigid", "static")

#: A mesh or node whose own name holds one of these words is the face (case-insensitive,
#: as a word: ``Head``, ``face_geo``, ``MyHead``; not ``Forehead_band`` nor ``Surface``).
FACE_NAME = re.compile(r"(?:^|[^a-z])(?:head|face)(?:[^a-z]|$)|(?:head|face)$", re.IGNORECASE)


@dataclass(frozen=True, eq=False)
class Image:
    """An image, as the file's bytes.

    Attributes
    ----------
    name : str
    data : bytes
        The encoded image exactly as read (PNG, JPEG, ...).
    mime_type : str
    path : Path or None
        The file it was read from, when it is a file of its own (None: embedded).
    """

    name: str
    data: bytes
    mime_type: str
    path: Path | None = None

    @property
    def suffix(self) -> str:
        return {"image/png": ".png", "image/jpeg": ".jpg", "image/webp": ".webp", "image/ktx2": ".ktx2"}.get(
            self.mime_type, self.path.suffix if self.path else ".bin"
        )


@dataclass(frozen=True)
class TextureRef:
    """A material's use of an image: which texture-coordinate set, how it is sampled."""

    image: int
    texcoord: int = 0
    sampler: dict = field(default_factory=dict, hash=False)  # glTF sampler properties


@dataclass(frozen=True)
class Material:
    """A metallic-roughness material (glTF's core model; OBJ/MTL and UsdPreviewSurface map
    onto it)."""

    name: str
    base_color: tuple = (1.0, 1.0, 1.0, 1.0)
    metallic: float = 1.0
    roughness: float = 1.0
    emissive: tuple = (0.0, 0.0, 0.0)
    base_color_texture: TextureRef | None = None
    normal_texture: TextureRef | None = None
    metallic_roughness_texture: TextureRef | None = None
    occlusion_texture: TextureRef | None = None
    emissive_texture: TextureRef | None = None
    alpha_mode: str = "OPAQUE"
    alpha_cutoff: float | None = None
    double_sided: bool = False

    def textures(self) -> dict[str, TextureRef]:
        names = ("base_color", "normal", "metallic_roughness", "occlusion", "emissive")
        return {n: getattr(self, f"{n}_texture") for n in names if getattr(self, f"{n}_texture") is not None}


@dataclass(frozen=True, eq=False)
class Geometry:
    """One set of vertices and their attributes (a glTF primitive's attribute accessors, an
    OBJ object's unique corners, a USD Mesh prim's points).

    Attributes
    ----------
    positions : (V, 3) float64
    normals : (V, 3) float64 or None
    uvs : tuple of (V, 2) float64
        Texture coordinate sets (origin bottom left).
    colors : (V, 4) float64 or None
    tangents : (V, 4) float64 or None
    point_of_vertex : (V,) int64 or None
        For a USD mesh whose primvars vary per face corner, the mesh point each vertex was
        split from (None: the vertices are the points).
    n_points : int or None
        The number of points ``point_of_vertex`` refers to.
    """

    positions: np.ndarray
    normals: np.ndarray | None = None
    uvs: tuple = ()
    colors: np.ndarray | None = None
    tangents: np.ndarray | None = None
    point_of_vertex: np.ndarray | None = None
    n_points: int | None = None

    @property
    def n_vertices(self) -> int:
        return len(self.positions)


@dataclass(frozen=True, eq=False)
class Primitive:
    """Triangles drawn from one geometry, with one material.

    ``mode`` is ``"triangles"``; a glTF primitive of points or lines is kept in the native
    document and listed with mode ``"points"``/``"lines"`` and no triangles.
    """

    geometry: int
    triangles: np.ndarray
    material: int | None = None
    name: str = ""
    mode: str = "triangles"


@dataclass(frozen=True, eq=False)
class SceneMesh:
    name: str
    geometries: tuple[Geometry, ...]
    primitives: tuple[Primitive, ...]

    @property
    def n_triangles(self) -> int:
        return int(sum(len(p.triangles) for p in self.primitives))


@dataclass(frozen=True, eq=False)
class Node:
    """A node of the hierarchy.

    Attributes
    ----------
    name : str
    parent : int
        Index of the parent node, -1 at the top.
    matrix : (4, 4) float64
        Local transform (column-vector convention).
    mesh : int or None
    key : object
        The node in the native document: a glTF node index, a USD prim path.
    """

    name: str
    parent: int = -1
    matrix: np.ndarray = field(default_factory=lambda: np.eye(4))
    mesh: int | None = None
    key: object = None


@dataclass(frozen=True, eq=False)
class Scene:
    """An asset as read (see the module's docstring).

    Attributes
    ----------
    nodes, meshes, materials, images : tuples
    format : str
        ``"gltf"``, ``"obj"``, ``"ply"``, ``"off"``, ``"stl"``, ``"usd"`` or ``"mesh"`` (made
        from a FaceMesh).
    source : Path or None
    up_axis : str or None
        ``"Y"`` or ``"Z"`` when the file declares it (glTF: always Y; USD: ``upAxis``).
    meters_per_unit : float or None
        When the file declares it (glTF: 1; USD: ``metersPerUnit``).
    native : object
        The file's own document, for writing it back (see :mod:`facerig.io.scene.gltf`,
        :mod:`facerig.io.scene.usd`), or None.
    notes : tuple of str
        What the reader could read but the model does not hold (kept only in the native
        document), for the report.
    """

    nodes: tuple[Node, ...]
    meshes: tuple[SceneMesh, ...]
    materials: tuple[Material, ...] = ()
    images: tuple[Image, ...] = ()
    format: str = "mesh"
    source: Path | None = None
    up_axis: str | None = None
    meters_per_unit: float | None = None
    native: object = None
    notes: tuple[str, ...] = ()

    def world_matrices(self) -> np.ndarray:
        """``(N, 4, 4)`` world transform of every node."""
        world = np.zeros((len(self.nodes), 4, 4))
        done = np.zeros(len(self.nodes), bool)

        def get(i: int) -> np.ndarray:
            if not done[i]:
                n = self.nodes[i]
                world[i] = n.matrix if n.parent < 0 else get(n.parent) @ n.matrix
                done[i] = True
            return world[i]

        for i in range(len(self.nodes)):
            get(i)
        return world

    def mesh_nodes(self) -> list[int]:
        """The nodes that hold a mesh with triangles, in node order."""
        return [i for i, n in enumerate(self.nodes) if n.mesh is not None and self.meshes[n.mesh].n_triangles]

    @property
    def n_triangles(self) -> int:
        return int(sum(self.meshes[self.nodes[i].mesh].n_triangles for i in self.mesh_nodes()))


#: Coordinates beyond this do not survive float32 (every output format stores float32).
FLOAT32_MAX = float(np.finfo(np.float32).max)


def check_positions(positions: np.ndarray, where: str, path) -> np.ndarray:
    """``positions`` when they are finite and fit float32; an :class:`InputError` otherwise."""
    from facerig.errors import InputError

    with np.errstate(invalid="ignore"):
        if not np.all(np.isfinite(positions)):
            raise InputError(f"{where}has NaN or infinite vertex coordinates", path)
        if len(positions) and np.abs(positions).max() > FLOAT32_MAX:
            raise InputError(f"{where}has coordinates too large for float32 (beyond 3.4e38)", path)
    return positions


def transform_points(m: np.ndarray, p: np.ndarray) -> np.ndarray:
    return p @ m[:3, :3].T + m[:3, 3]


def transform_normals(m: np.ndarray, n: np.ndarray) -> np.ndarray:
    out = n @ np.linalg.inv(m[:3, :3])  # the inverse transpose, for row vectors
    length = np.linalg.norm(out, axis=1, keepdims=True)
    return np.divide(out, length, out=np.zeros_like(out), where=length > 1e-30)


# -- roles --------------------------------------------------------------------------------------
@dataclass(frozen=True, eq=False)
class Asset:
    """A scene and the role of each mesh node (``{node index: role}``, see :data:`ROLES`).

    ``face_vertices`` gives, for each face node and each of its geometries, the slice of the
    rig mesh's vertices it became (:func:`face_mesh`): ``{(node, geometry): (start, stop)}``.
    """

    scene: Scene
    roles: dict
    face_vertices: dict = field(default_factory=dict)

    def nodes_with(self, role: str) -> list[int]:
        return [i for i, r in self.roles.items() if r == role]

    def node_name(self, i: int) -> str:
        return self.scene.nodes[i].name

    def summary(self) -> dict:
        """The report's ``asset``: the format and what became of every mesh node."""
        s = self.scene
        return {
            "format": s.format,
            "nodes": len(s.nodes),
            "meshes": [
                {
                    "node": s.nodes[i].name,
                    "mesh": s.meshes[s.nodes[i].mesh].name,
                    "role": r,
                    "triangles": s.meshes[s.nodes[i].mesh].n_triangles,
                }
                for i, r in sorted(self.roles.items())
            ],
            "materials": [m.name for m in s.materials],
            "images": [im.name for im in s.images],
            "up_axis": s.up_axis,
            "meters_per_unit": s.meters_per_unit,
            "notes": list(s.notes),
        }


def _names(scene: Scene, i: int) -> tuple[str, str]:
    node = scene.nodes[i]
    return node.name, scene.meshes[node.mesh].name


def _world_bounds(scene: Scene, i: int, world: np.ndarray) -> np.ndarray:
    mesh = scene.meshes[scene.nodes[i].mesh]
    pts = np.concatenate([transform_points(world[i], g.positions) for g in mesh.geometries if g.n_vertices])
    return np.stack([pts.min(0), pts.max(0)])


def assign_roles(scene: Scene) -> Asset:
    """The role of every mesh node: which are the face, which sit on it, which stay static.

    The face: the mesh nodes whose own name (or their mesh's) names a head or face
    (:data:`FACE_NAME`); when none does, every mesh node (a multi-part head: skin, eyes,
    teeth). Of the others, a mesh whose bounding-box centre lies within the face's bounding box
    grown by half its size on every side, and that is no more than twice the face's size, sits
    on the head (a hat, eyes, teeth) and is bound rigidly to the root joint; the rest (a body,
    a prop, the floor) stays static.
    """
    nodes = scene.mesh_nodes()
    named = [i for i in nodes if any(FACE_NAME.search(n or "") for n in _names(scene, i))]
    face = named or nodes
    roles = {i: "face" for i in face}
    if len(face) < len(nodes):
        world = scene.world_matrices()
        boxes = np.stack([_world_bounds(scene, i, world) for i in face])
        lo, hi = boxes[:, 0].min(0), boxes[:, 1].max(0)
        size = hi - lo
        diagonal = float(np.linalg.norm(size))
        for i in nodes:
            if i in roles:
                continue
            b = _world_bounds(scene, i, world)
            centre = b.mean(0)
            near = np.all(centre >= lo - 0.5 * size) and np.all(centre <= hi + 0.5 * size)
            small = np.linalg.norm(b[1] - b[0]) <= 2.0 * diagonal
            roles[i] = "rigid" if near and small else "static"
    return Asset(scene, roles)


def face_mesh(asset: Asset, source: str | None = None):
    """The rig's target: every face node's triangles, in world space, one part per node (and
    per material when a node has several), with the asset's face-vertex slices filled in.

    Returns
    -------
    mesh : FaceMesh
    asset : Asset
        ``asset`` with :attr:`Asset.face_vertices` set.
    """
    from facerig.mesh import FaceMesh

    scene = asset.scene
    world = scene.world_matrices()
    verts, tris, part, uvs, normals, names, slices = [], [], [], [], [], [], {}
    offset = 0
    for i in asset.nodes_with("face"):
        node = scene.nodes[i]
        mesh = scene.meshes[node.mesh]
        for g, geom in enumerate(mesh.geometries):
            prims = [p for p in mesh.primitives if p.geometry == g and len(p.triangles)]
            if not prims:
                continue
            slices[(i, g)] = (offset, offset + geom.n_vertices)
            verts.append(transform_points(world[i], geom.positions))
            uvs.append(geom.uvs[0] if geom.uvs else None)
            normals.append(None if geom.normals is None else transform_normals(world[i], geom.normals))
            for p in prims:
                label = node.name if len(mesh.primitives) == 1 else f"{node.name}/{p.name or f'primitive{len(names)}'}"
                names.append(label)
                tris.append(p.triangles + offset)
                part.append(np.full(len(p.triangles), len(names) - 1, np.int32))
            offset += geom.n_vertices
    names = _distinct(names)
    has_uv = all(u is not None for u in uvs)
    has_n = all(n is not None for n in normals)
    mesh = FaceMesh(
        np.concatenate(verts),
        np.concatenate(tris),
        part_of_triangle=np.concatenate(part) if len(names) > 1 else None,
        part_names=tuple(names),
        uv=np.concatenate(uvs) if has_uv else None,
        normals=np.concatenate(normals) if has_n else None,
        up_axis=scene.up_axis or "Y",
        meters_per_unit=scene.meters_per_unit,
        source=source if source is not None else (str(scene.source) if scene.source else None),
    )
    return mesh, replace(asset, face_vertices=slices)


def _distinct(names: list[str]) -> list[str]:
    seen: dict[str, int] = {}
    out = []
    for n in names:
        seen[n] = seen.get(n, 0) + 1
        out.append(n if seen[n] == 1 else f"{n}.{seen[n] - 1}")
    return out


def scene_of_mesh(mesh, name: str = "Mesh") -> Asset:
    """The asset of a bare :class:`~facerig.mesh.FaceMesh`: one node, one mesh of one geometry,
    one primitive per part; the whole mesh is the face (what the exporters write for a rig
    that was not read from a file)."""
    parts = np.zeros(mesh.n_triangles, np.int32) if mesh.part_of_triangle is None else mesh.part_of_triangle
    geom = Geometry(mesh.vertices, mesh.vertex_normals, () if mesh.uv is None else (mesh.uv,))
    prims = tuple(
        Primitive(0, mesh.triangles[parts == p], name=n) for p, n in enumerate(mesh.part_names) if (parts == p).any()
    )
    scene = Scene(
        (Node(name, mesh=0, key=0),),
        (SceneMesh(name, (geom,), prims),),
        format="mesh",
        up_axis=None,
        meters_per_unit=mesh.meters_per_unit,
    )
    return Asset(scene, {0: "face"}, {(0, 0): (0, mesh.n_vertices)})
