"""glTF 2.0 (``.glb``, ``.gltf``) into a :class:`~facerig.io.scene.Scene`.

The document is read through :func:`facerig.io.gltf.read_gltf` (the one accessor reader) and
kept as the scene's native document, so that a glTF output writes it back with the rig added.
The model gets the nodes of the default scene (names, hierarchy, transforms), every mesh (one
:class:`~facerig.io.scene.Geometry` per set of primitives that share their attribute
accessors; triangle strips and fans as triangles; points and lines kept only in the native
document), the materials, textures and images (bytes as stored, whether embedded in a buffer
view, a ``data:`` URI or a file beside the asset).

Everything referred to is checked (indices in range, a hierarchy without cycles, index values
within the vertex count, finite positions), each failure one :class:`InputError`.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from facerig.errors import InputError
from facerig.io.gltf import GltfAsset, decode_data_uri, read_external, read_gltf
from facerig.io.scene import Geometry, Image, Material, Node, Primitive, Scene, SceneMesh, TextureRef

#: glTF primitive modes.
MODES = {0: "points", 1: "lines", 2: "lines", 3: "lines", 4: "triangles", 5: "triangles", 6: "triangles"}


class _Reader:
    def __init__(self, asset: GltfAsset):
        self.asset = asset
        self.doc = asset.json
        self.path = asset.path

    def fail(self, problem: str):
        raise InputError(problem, self.path)

    def items(self, key: str) -> list:
        return self.doc.get(key) or []

    def index(self, value, key: str, what: str) -> int:
        n = len(self.items(key))
        if not isinstance(value, int) or isinstance(value, bool) or not 0 <= value < n:
            self.fail(f"{what} refers to {key[:-1]} {value!r}, but the file has {n} {key}")
        return value

    def accessor(self, index, what: str, *, kinds=None, ncomp=None) -> np.ndarray:
        index = self.index(index, "accessors", what)
        a = self.asset.accessor(index)
        if ncomp is not None and a.shape[1] not in ncomp:
            self.fail(f"{what}: accessor {index} has {a.shape[1]} components, expected {' or '.join(map(str, ncomp))}")
        if kinds is not None and a.dtype.kind not in kinds:
            self.fail(f"{what}: accessor {index} has the wrong component type")
        return a


def _trs_matrix(t, q, s) -> np.ndarray:
    """The column-vector matrix ``T @ R @ S`` of a glTF node (``q``: x, y, z, w)."""
    from scipy.spatial.transform import Rotation

    m = np.eye(4)
    m[:3, :3] = Rotation.from_quat(q).as_matrix() * np.asarray(s, dtype=np.float64)[None, :]
    m[:3, 3] = t
    return m


def _local_matrix(node: dict, where: str, fail) -> np.ndarray:
    def numbers(key, n, default):
        value = node.get(key, default)
        a = np.asarray(value, dtype=np.float64) if isinstance(value, list) else None
        if a is None or a.shape != (n,) or not np.all(np.isfinite(a)):
            fail(f"{where} has a {key} that is not {n} finite numbers")
        return a

    if "matrix" in node:
        return numbers("matrix", 16, None).reshape(4, 4).T  # column-major
    t = numbers("translation", 3, [0, 0, 0])
    q = numbers("rotation", 4, [0, 0, 0, 1])
    s = numbers("scale", 3, [1, 1, 1])
    if np.linalg.norm(q) < 1e-8:
        fail(f"{where} has a zero rotation quaternion")
    return _trs_matrix(t, q / np.linalg.norm(q), s)


def _scene_nodes(r: _Reader) -> list[tuple[int, int]]:
    """``(glTF node, parent position)`` of every node of the default scene, parents first."""
    nodes = r.items("nodes")
    parent_of: dict[int, int] = {}
    for i, node in enumerate(nodes):
        children = node.get("children", [])
        if not isinstance(children, list):
            r.fail(f"node {i} has children that are not a list")
        for c in children:
            c = r.index(c, "nodes", f"node {i}")
            if c in parent_of:
                r.fail(f"node {c} is the child of two nodes ({parent_of[c]} and {i})")
            parent_of[c] = i
    scenes = r.items("scenes")
    if scenes:
        s = r.index(r.doc.get("scene", 0), "scenes", "the document's scene")
        roots = scenes[s].get("nodes", [])
        if not isinstance(roots, list):
            r.fail(f"scene {s} has nodes that are not a list")
        roots = [r.index(n, "nodes", f"scene {s}") for n in roots]
    else:  # no scene: every node without a parent
        roots = [i for i in range(len(nodes)) if i not in parent_of]
    out: list[tuple[int, int]] = []
    seen: set[int] = set()
    stack = [(n, -1) for n in reversed(roots)]
    while stack:
        n, parent = stack.pop()
        if n in seen:
            r.fail(f"node {n} appears twice in the hierarchy (a cycle, or a root that is also a child)")
        seen.add(n)
        out.append((n, parent))
        here = len(out) - 1
        stack.extend((c, here) for c in reversed(nodes[n].get("children", [])))
    return out


def _triangles(r: _Reader, prim: dict, mode: int, n_vertices: int, where: str) -> np.ndarray:
    if "indices" in prim:
        idx = r.accessor(prim["indices"], f"{where} indices", kinds="u", ncomp=(1,)).ravel().astype(np.int64)
    else:
        idx = np.arange(n_vertices, dtype=np.int64)
    if len(idx) and idx.max() >= n_vertices:
        r.fail(f"{where} refers to vertex {int(idx.max())}, but it has {n_vertices} vertices")
    if mode == 4:
        if len(idx) % 3:
            r.fail(f"{where} has {len(idx)} indices, not a multiple of 3 (triangles)")
        return idx.reshape(-1, 3)
    if len(idx) < 3:
        return np.zeros((0, 3), np.int64)
    k = np.arange(len(idx) - 2)
    if mode == 5:  # strip: every other triangle reversed, to keep the winding
        tris = np.stack([idx[k], idx[k + 1], idx[k + 2]], axis=1)
        tris[1::2] = tris[1::2][:, [1, 0, 2]]
        return tris
    return np.stack([np.full(len(k), idx[0]), idx[k + 1], idx[k + 2]], axis=1)  # fan


def _geometry(r: _Reader, attributes: dict, where: str) -> Geometry:
    if not isinstance(attributes, dict) or "POSITION" not in attributes:
        r.fail(f"{where} has no POSITION attribute")
    pos = r.accessor(attributes["POSITION"], f"{where} POSITION", kinds="f", ncomp=(3,)).astype(np.float64)
    if not np.all(np.isfinite(pos)):
        r.fail(f"{where} has NaN or infinite vertex positions")
    n = len(pos)

    def attr(name, ncomp, kinds="fui"):
        if name not in attributes:
            return None
        a = r.accessor(attributes[name], f"{where} {name}", kinds=kinds, ncomp=ncomp).astype(np.float64)
        if len(a) != n:
            r.fail(f"{where} has {len(a)} {name} values for {n} positions")
        return a

    uvs = []
    s = 0
    while f"TEXCOORD_{s}" in attributes:
        uv = attr(f"TEXCOORD_{s}", (2,))
        uvs.append(np.column_stack([uv[:, 0], 1.0 - uv[:, 1]]))  # glTF's origin is the top left
        s += 1
    colors = attr("COLOR_0", (3, 4))
    if colors is not None and colors.shape[1] == 3:
        colors = np.column_stack([colors, np.ones(n)])
    return Geometry(pos, attr("NORMAL", (3,), "f"), tuple(uvs), colors, attr("TANGENT", (4,), "f"))


def _mesh(r: _Reader, m: int, mesh: dict) -> tuple[SceneMesh, list[str]]:
    where = f"mesh {m}"
    prims = mesh.get("primitives")
    if not isinstance(prims, list) or not prims or not all(isinstance(p, dict) for p in prims):
        r.fail(f"{where} has no primitives")
    groups: dict = {}
    geometries: list[Geometry] = []
    primitives: list[Primitive] = []
    notes: list[str] = []
    for p, prim in enumerate(prims):
        pw = f"primitive {p} of {where}"
        mode = prim.get("mode", 4)
        if mode not in MODES:
            r.fail(f"{pw} has an unknown mode {mode!r}")
        attributes = prim.get("attributes")
        key = tuple(sorted(attributes.items())) if isinstance(attributes, dict) else None
        if key not in groups:
            groups[key] = len(geometries)
            geometries.append(_geometry(r, attributes, pw))
        g = groups[key]
        material = prim.get("material")
        if material is not None:
            material = r.index(material, "materials", pw)
        if MODES[mode] == "triangles":
            tris = _triangles(r, prim, mode, geometries[g].n_vertices, pw)
        else:
            tris = np.zeros((0, 3), np.int64)
            notes.append(f"{pw} draws {MODES[mode]}: kept as it is, not rigged")
        if prim.get("targets"):
            notes.append(f"{pw} has {len(prim['targets'])} morph targets: kept in glTF outputs only")
        primitives.append(Primitive(g, tris, material, name=f"primitive{p}", mode=MODES[mode]))
    return SceneMesh(str(mesh.get("name") or f"mesh{m}"), tuple(geometries), tuple(primitives)), notes


def read_gltf_image(asset: GltfAsset, i: int) -> tuple[bytes, str]:
    """The bytes and media type of image ``i`` of a glTF document, however it is stored (a
    buffer view, a ``data:`` URI, a file beside the asset)."""
    r = _Reader(asset)
    image = r.items("images")[i]
    what = f"image {i}"
    if "bufferView" in image:
        v = r.index(image["bufferView"], "bufferViews", what)
        view = r.items("bufferViews")[v]
        data = r.asset.buffer(r.index(view.get("buffer"), "buffers", f"buffer view {v}"))
        start, length = view.get("byteOffset", 0), view.get("byteLength")
        if not isinstance(length, int) or not isinstance(start, int) or start < 0 or start + length > len(data):
            r.fail(f"{what}: buffer view {v} runs past the end of its buffer")
        data = bytes(data[start : start + length])
        return data, str(image.get("mimeType") or _sniff(data))
    uri = image.get("uri")
    if isinstance(uri, str) and uri.startswith("data:"):
        data, mime = decode_data_uri(uri, r.path, what)
        return data, mime or _sniff(data)
    if uri is None:
        r.fail(f"{what} has neither a uri nor a bufferView")
    data = read_external(uri, r.path, what)
    return data, str(image.get("mimeType") or _sniff(data))


def _image(r: _Reader, i: int, image: dict) -> Image:
    from facerig.io.gltf import resolve_uri

    data, mime = read_gltf_image(r.asset, i)
    uri = image.get("uri")
    path = resolve_uri(uri, r.path, f"image {i}") if isinstance(uri, str) and not uri.startswith("data:") else None
    return Image(str(image.get("name") or f"image{i}"), data, mime, path)


def _sniff(data: bytes) -> str:
    if data[:8] == b"\x89PNG\r\n\x1a\n":
        return "image/png"
    if data[:3] == b"\xff\xd8\xff":
        return "image/jpeg"
    if data[:4] == b"RIFF" and data[8:12] == b"WEBP":
        return "image/webp"
    return "application/octet-stream"


def _texture(r: _Reader, info, textures: list, what: str) -> TextureRef | None:
    if info is None:
        return None
    if not isinstance(info, dict):
        r.fail(f"{what} is not an object")
    t = r.index(info.get("index"), "textures", what)
    tex = textures[t]
    if "source" not in tex:
        return None  # an image only an extension knows (KTX2, WebP): kept in glTF outputs
    image = r.index(tex["source"], "images", f"texture {t}")
    sampler = {}
    if "sampler" in tex:
        sampler = dict(r.items("samplers")[r.index(tex["sampler"], "samplers", f"texture {t}")])
    texcoord = info.get("texCoord", 0)
    return TextureRef(image, texcoord if isinstance(texcoord, int) else 0, sampler)


def _material(r: _Reader, i: int, m: dict) -> Material:
    textures = r.items("textures")
    pbr = m.get("pbrMetallicRoughness") or {}
    what = f"material {i}"

    def floats(value, n, default):
        a = np.asarray(value if value is not None else default, dtype=np.float64).ravel()
        return tuple(float(x) for x in a) if a.shape == (n,) and np.all(np.isfinite(a)) else tuple(default)

    return Material(
        name=str(m.get("name") or f"material{i}"),
        base_color=floats(pbr.get("baseColorFactor"), 4, (1.0, 1.0, 1.0, 1.0)),
        metallic=floats(pbr.get("metallicFactor"), 1, (1.0,))[0],
        roughness=floats(pbr.get("roughnessFactor"), 1, (1.0,))[0],
        emissive=floats(m.get("emissiveFactor"), 3, (0.0, 0.0, 0.0)),
        base_color_texture=_texture(r, pbr.get("baseColorTexture"), textures, f"{what} base colour texture"),
        normal_texture=_texture(r, m.get("normalTexture"), textures, f"{what} normal texture"),
        metallic_roughness_texture=_texture(
            r, pbr.get("metallicRoughnessTexture"), textures, f"{what} metallic-roughness texture"
        ),
        occlusion_texture=_texture(r, m.get("occlusionTexture"), textures, f"{what} occlusion texture"),
        emissive_texture=_texture(r, m.get("emissiveTexture"), textures, f"{what} emissive texture"),
        alpha_mode=str(m.get("alphaMode", "OPAQUE")),
        alpha_cutoff=m.get("alphaCutoff"),
        double_sided=bool(m.get("doubleSided", False)),
    )


#: Extensions whose data facerig cannot read: a file that requires one is refused.
UNREADABLE_EXTENSIONS = ("KHR_draco_mesh_compression", "EXT_meshopt_compression", "KHR_mesh_quantization")


def read_gltf_scene(path: str | Path) -> Scene:
    """Read a ``.glb``/``.gltf`` file as a :class:`Scene` (its native document kept).

    Raises
    ------
    InputError
        Anything the file gets wrong (see the module's docstring), or a compression extension
        the file requires (:data:`UNREADABLE_EXTENSIONS`).
    """
    r = _Reader(read_gltf(path))
    required = r.doc.get("extensionsRequired") or []
    unreadable = [e for e in required if e in UNREADABLE_EXTENSIONS]
    if unreadable:
        r.fail(f"the file requires {', '.join(unreadable)}, which facerig cannot read (decompress it first)")
    meshes, notes = [], []
    for m, mesh in enumerate(r.items("meshes")):
        sm, n = _mesh(r, m, mesh)
        meshes.append(sm)
        notes.extend(n)
    nodes = []
    for i, parent in _scene_nodes(r):
        node = r.items("nodes")[i]
        mesh = node.get("mesh")
        if mesh is not None:
            mesh = r.index(mesh, "meshes", f"node {i}")
        nodes.append(
            Node(
                str(node.get("name") or f"node{i}"),
                parent,
                _local_matrix(node, f"node {i}", r.fail),
                mesh,
                key=i,
            )
        )
    for key in ("animations", "skins", "cameras"):
        if r.items(key):
            notes.append(f"the input's {len(r.items(key))} {key}: kept in glTF outputs only")
    if r.doc.get("extensionsUsed"):
        notes.append(
            f"the input's extensions ({', '.join(map(str, r.doc['extensionsUsed']))}): kept in glTF outputs only"
        )
    return Scene(
        nodes=tuple(nodes),
        meshes=tuple(meshes),
        materials=tuple(_material(r, i, m) for i, m in enumerate(r.items("materials"))),
        images=tuple(_image(r, i, im) for i, im in enumerate(r.items("images"))),
        format="gltf",
        source=Path(path),
        up_axis="Y",
        meters_per_unit=1.0,
        native=r.asset,
        notes=tuple(notes),
    )
