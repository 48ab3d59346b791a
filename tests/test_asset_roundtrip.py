"""The whole asset in and out: every input format is rigged and written back, and the outputs
are checked field by field against the input (image bytes, materials, names, hierarchy, world
positions of every mesh), by the Khronos glTF-Validator and by UsdValidation.

Each asset is built here: a textured GLB (PBR material, PNG base-colour image), an OBJ with
its MTL and PNG, a PLY with vertex colours, a glTF scene of a transformed parent with head,
hat and body meshes, a USD asset with a UsdShade material binding and a sibling prim. The face
in each is a procedural head (low resolution: the rig still works).
"""

import io
import json
from pathlib import Path

import numpy as np
import pygltflib as gl
import pytest
from PIL import Image as PILImage

from devkit.clients import node_modules
from devkit.procedural import procedural_head
from facerig import load_reference
from facerig.io.gltf import read_gltf
from facerig.method.load import load_target
from facerig.outputs.export import write_rig_files
from facerig.outputs.validate import run_gltf_validator, validate_file
from facerig.rig import rig_face
from facerig.skinning.skeleton import linear_blend_skinning, trs_matrices

RESOLUTION = 128


@pytest.fixture(scope="module")
def reference():
    return load_reference("human")


@pytest.fixture(scope="module")
def head():
    mesh, _ = procedural_head(2, "human", subdivisions=4)
    skin, _ = mesh.submesh(mesh.part_mask("skin"))
    return skin


def _png(colour, size=8) -> bytes:
    buf = io.BytesIO()
    PILImage.new("RGB", (size, size), colour).save(buf, format="PNG")
    return buf.getvalue()


def _uv(v: np.ndarray) -> np.ndarray:
    """Planar texture coordinates (x, y) of the vertices, in 0..1."""
    lo, hi = v[:, :2].min(0), v[:, :2].max(0)
    return (v[:, :2] - lo) / (hi - lo)


#: The rig of each case's input (by path), for the checks that need it.
RIGS: dict = {}


def rig_and_write(path: Path, reference, outputs) -> dict:
    """What ``facerig rig PATH --out ... --report`` does, in this process: the report."""
    target = load_target(path)
    result = rig_face(target.mesh, reference, resolution=RESOLUTION)
    RIGS[path] = (target, result)
    report = path.parent / "report.json"
    write_rig_files(result, outputs, report=report, asset=target.asset, max_influences=4)
    return json.loads(report.read_text())


# -- reading the outputs back -------------------------------------------------------------------
def gltf_node_world(doc) -> list[np.ndarray]:
    local = []
    for n in doc.nodes:
        if n.matrix is not None:
            local.append(np.array(n.matrix, dtype=np.float64).reshape(4, 4).T)
        else:
            local.append(trs_matrices(n.translation or [0, 0, 0], n.rotation or [0, 0, 0, 1], n.scale or [1, 1, 1]))
    parent = {c: i for i, n in enumerate(doc.nodes) for c in (n.children or [])}
    world: dict = {}

    def get(i):
        if i not in world:
            world[i] = local[i] if i not in parent else get(parent[i]) @ local[i]
        return world[i]

    return [get(i) for i in range(len(doc.nodes))]


def gltf_world_points(path) -> dict[str, np.ndarray]:
    """The world positions of every mesh node's vertices (all primitives, in order), as a
    client puts them at rest: node transforms, or for a skinned mesh its joints and inverse
    binds. A skinned copy ``<name>.skinned`` counts as ``<name>``."""
    asset = read_gltf(path)
    doc, acc = asset.document, asset.accessor
    world = gltf_node_world(doc)
    out = {}
    for i, node in enumerate(doc.nodes):
        if node.mesh is None:
            continue
        pts = []
        for prim in doc.meshes[node.mesh].primitives:
            p = acc(prim.attributes.POSITION).astype(np.float64)
            if node.skin is not None:
                skin = doc.skins[node.skin]
                ibm = np.swapaxes(acc(skin.inverseBindMatrices).reshape(-1, 4, 4), 1, 2).astype(np.float64)
                mats = np.stack([world[j] for j in skin.joints]) @ ibm
                idx = acc(prim.attributes.JOINTS_0).astype(np.int64)
                w = acc(prim.attributes.WEIGHTS_0).astype(np.float64)
                p = linear_blend_skinning(p, idx, w, mats)
            else:
                p = p @ world[i][:3, :3].T + world[i][:3, 3]
            pts.append(p)
        out[(node.name or "").removesuffix(".skinned")] = np.concatenate(pts)
    return out


def usd_world_points(path) -> dict[str, np.ndarray]:
    """The world positions of every Mesh prim's points at rest, as UsdSkel puts them (skinned
    points in the skeleton's space, then the skeleton's world transform), by prim name."""
    from pxr import Usd, UsdGeom, UsdSkel

    stage = Usd.Stage.Open(str(path))
    cache = UsdGeom.XformCache()
    skel_cache = UsdSkel.Cache()
    out = {}
    for root in [p for p in stage.Traverse() if p.IsA(UsdSkel.Root)]:
        skel_cache.Populate(UsdSkel.Root(root), Usd.PrimDefaultPredicate)
    for prim in stage.Traverse():
        if not prim.IsA(UsdGeom.Mesh):
            continue
        pts = np.array(UsdGeom.Mesh(prim).GetPointsAttr().Get(), dtype=np.float64)
        query = skel_cache.GetSkinningQuery(prim)
        if query and query.HasJointInfluences():
            skel = UsdSkel.BindingAPI(prim).GetInheritedSkeleton()
            xforms = skel_cache.GetSkelQuery(skel).ComputeSkinningTransforms(Usd.TimeCode.Default())
            from pxr import Vt

            skinned = Vt.Vec3fArray.FromNumpy(pts.astype(np.float32))
            assert query.ComputeSkinnedPoints(xforms, skinned, Usd.TimeCode.Default())
            m = np.array(cache.GetLocalToWorldTransform(skel.GetPrim()), dtype=np.float64).T
            p = np.array(skinned, dtype=np.float64)
        else:
            m = np.array(cache.GetLocalToWorldTransform(prim), dtype=np.float64).T
            p = pts
        out[prim.GetName()] = p @ m[:3, :3].T + m[:3, 3]
    return out


def assert_same_points(got: dict, want: dict, diagonal: float, names=None):
    for name in names or want:
        assert name in got, (name, sorted(got))
        np.testing.assert_allclose(got[name], want[name], atol=1e-6 * diagonal, err_msg=name)


def assert_same_point_sets(got: dict, want: dict, diagonal: float, names):
    """The same points, in any order and with repeats (a USD mesh with face-varying texture
    coordinates has a glTF vertex per distinct corner)."""
    from scipy.spatial import cKDTree

    for name in names:
        a, b = got[name], want[name]
        assert cKDTree(b).query(a)[0].max() < 1e-6 * diagonal and cKDTree(a).query(b)[0].max() < 1e-6 * diagonal, name


def _read_asset(asset_path) -> bytes:
    from pxr import Ar

    return bytes(Ar.GetResolver().OpenAsset(Ar.ResolvedPath(asset_path.resolvedPath)).GetBuffer())


def khronos_clean(path):
    node_modules()
    (report,) = run_gltf_validator([path])
    issues = report["issues"]
    assert issues["numErrors"] == 0 and issues["numWarnings"] == 0, issues["messages"]


def facerig_valid(path):
    rep = validate_file(path)
    assert rep.ok, rep.summary()
    return rep


# -- a textured GLB -----------------------------------------------------------------------------
def textured_glb(path: Path, head) -> dict:
    """A GLB: node "Head" with a mesh, a PBR material and an embedded PNG base-colour texture."""
    v = (head.vertices * 0.01).astype(np.float32)  # glTF is in metres
    n = head.vertex_normals.astype(np.float32)
    uv = _uv(head.vertices).astype(np.float32)
    tris = head.triangles.astype(np.uint16).ravel()
    png = _png((200, 120, 90))
    blob = b""
    views = []
    for data, target in (
        (v, gl.ARRAY_BUFFER),
        (n, gl.ARRAY_BUFFER),
        (uv, gl.ARRAY_BUFFER),
        (tris, gl.ELEMENT_ARRAY_BUFFER),
    ):
        blob += b"\0" * (-len(blob) % 4)
        views.append(gl.BufferView(buffer=0, byteOffset=len(blob), byteLength=data.nbytes, target=target))
        blob += data.tobytes()
    blob += b"\0" * (-len(blob) % 4)
    views.append(gl.BufferView(buffer=0, byteOffset=len(blob), byteLength=len(png)))
    blob += png
    blob += b"\0" * (-len(blob) % 4)
    doc = gl.GLTF2(
        asset=gl.Asset(version="2.0", generator="a studio's exporter"),
        scene=0,
        scenes=[gl.Scene(nodes=[0])],
        nodes=[gl.Node(name="Head", mesh=0, extras={"asset_id": "H-001"})],
        meshes=[
            gl.Mesh(
                name="HeadMesh",
                primitives=[
                    gl.Primitive(attributes=gl.Attributes(POSITION=0, NORMAL=1, TEXCOORD_0=2), indices=3, material=0)
                ],
            )
        ],
        materials=[
            gl.Material(
                name="Skin",
                pbrMetallicRoughness=gl.PbrMetallicRoughness(
                    baseColorFactor=[1.0, 0.9, 0.8, 1.0],
                    baseColorTexture=gl.TextureInfo(index=0),
                    metallicFactor=0.0,
                    roughnessFactor=0.6,
                ),
            )
        ],
        textures=[gl.Texture(source=0, sampler=0)],
        samplers=[gl.Sampler(magFilter=9729, minFilter=9987, wrapS=33648, wrapT=33071)],
        images=[gl.Image(name="skin_albedo", bufferView=4, mimeType="image/png")],
        accessors=[
            gl.Accessor(
                bufferView=0,
                componentType=gl.FLOAT,
                count=len(v),
                type=gl.VEC3,
                min=v.min(0).tolist(),
                max=v.max(0).tolist(),
            ),
            gl.Accessor(bufferView=1, componentType=gl.FLOAT, count=len(n), type=gl.VEC3),
            gl.Accessor(bufferView=2, componentType=gl.FLOAT, count=len(uv), type=gl.VEC2),
            gl.Accessor(bufferView=3, componentType=gl.UNSIGNED_SHORT, count=len(tris), type=gl.SCALAR),
        ],
        bufferViews=views,
        buffers=[gl.Buffer(byteLength=len(blob))],
    )
    doc.set_binary_blob(blob)
    doc.save_binary(str(path))
    return {"png": png, "uv": uv, "positions": v}


@pytest.fixture(scope="module")
def glb_case(tmp_path_factory, head, reference):
    d = tmp_path_factory.mktemp("glb")
    facts = textured_glb(d / "head.glb", head)
    outs = [d / "out" / "head.glb", d / "out" / "head.gltf", d / "out" / "head.usda"]
    report = rig_and_write(d / "head.glb", reference, outs)
    return d, facts, outs, report


def _image_bytes(path, i=0) -> bytes:
    from facerig.io.scene.gltf import read_gltf_image

    return read_gltf_image(read_gltf(path), i)[0]


def test_textured_glb_comes_back_with_its_material_texture_and_image(glb_case):
    d, facts, (glb, gltf, _), report = glb_case
    src, out = read_gltf(d / "head.glb"), read_gltf(glb)
    assert _image_bytes(glb) == facts["png"]  # byte for byte
    assert _image_bytes(gltf) == facts["png"]  # a .gltf has it in its one .bin
    s, o = src.document, out.document
    assert [m.name for m in o.materials] == ["Skin"]
    assert o.materials[0].pbrMetallicRoughness.baseColorFactor == [1.0, 0.9, 0.8, 1.0]
    assert o.materials[0].pbrMetallicRoughness.roughnessFactor == 0.6
    assert o.samplers[0] == s.samplers[0] and o.textures[0].source == 0 and o.images[0].name == "skin_albedo"
    (node,) = [n for n in o.nodes if n.mesh is not None]
    assert node.name == "Head" and node.skin is not None and node.extras == {"asset_id": "H-001"}
    prim = o.meshes[node.mesh].primitives[0]
    assert prim.material == 0
    np.testing.assert_array_equal(out.accessor(prim.attributes.TEXCOORD_0), facts["uv"])  # the input's, unchanged
    np.testing.assert_array_equal(out.accessor(prim.attributes.POSITION), facts["positions"])
    assert o.asset.generator == "a studio's exporter"
    assert report["asset"]["format"] == "gltf" and report["not_carried"] == [] and report["changed"] == []
    assert sorted(p.name for p in glb.parent.iterdir()) == [
        "head.bin",
        "head.glb",
        "head.gltf",
        "head.skin_albedo.png",
        "head.usda",
    ]


def test_textured_glb_outputs_validate(glb_case):
    _, _, (glb, gltf, usda), _ = glb_case
    for path in (glb, gltf):
        khronos_clean(path)
        facerig_valid(path)
    facerig_valid(usda)


def test_textured_glb_to_usd_keeps_the_material_and_the_image(glb_case):
    from pxr import Usd, UsdGeom, UsdShade

    d, facts, (_, _, usda), _ = glb_case
    stage = Usd.Stage.Open(str(usda))
    (mesh,) = [p for p in stage.Traverse() if p.IsA(UsdGeom.Mesh)]
    material = UsdShade.MaterialBindingAPI(mesh).ComputeBoundMaterial()[0]
    assert material and material.GetPrim().GetName() == "Skin"
    tex = [
        UsdShade.Shader(p)
        for p in Usd.PrimRange(material.GetPrim())
        if UsdShade.Shader(p).GetIdAttr().Get() == "UsdUVTexture"
    ]
    (file,) = [t.GetInput("file").Get() for t in tex]
    assert file.path == "./head.skin_albedo.png" and Path(file.resolvedPath).read_bytes() == facts["png"]
    st = np.array(UsdGeom.PrimvarsAPI(mesh).GetPrimvar("st").Get())
    np.testing.assert_allclose(st[:, 1], 1 - facts["uv"][:, 1], atol=1e-6)  # glTF's origin is the top left
    assert UsdGeom.GetStageUpAxis(stage) == "Y" and UsdGeom.GetStageMetersPerUnit(stage) == 1.0


# -- OBJ + MTL + PNG ----------------------------------------------------------------------------
@pytest.fixture(scope="module")
def obj_case(tmp_path_factory, head, reference):
    d = tmp_path_factory.mktemp("obj")
    png = _png((180, 140, 120))
    (d / "textures").mkdir()
    (d / "textures" / "skin.png").write_bytes(png)
    (d / "head.mtl").write_text("newmtl skin\nKd 0.9 0.8 0.7\nNs 40\nmap_Kd textures/skin.png\n")
    uv = _uv(head.vertices)
    lines = ["mtllib head.mtl", "o head"]
    lines += [f"v {x:.6f} {y:.6f} {z:.6f}" for x, y, z in head.vertices]
    lines += [f"vt {u:.6f} {t:.6f}" for u, t in uv]
    lines += ["usemtl skin"] + [f"f {a}/{a} {b}/{b} {c}/{c}" for a, b, c in head.triangles + 1]
    (d / "head.obj").write_text("\n".join(lines) + "\n")
    outs = [d / "out" / "head.glb", d / "out" / "head.usdc"]
    return d, png, uv, outs, rig_and_write(d / "head.obj", reference, outs)


def test_obj_with_mtl_texture_comes_back_in_glb_and_usd(obj_case):
    from pxr import Usd, UsdGeom, UsdShade

    d, png, uv, (glb, usdc), report = obj_case
    out = read_gltf(glb)
    doc = out.document
    assert _image_bytes(glb) == png
    assert [m.name for m in doc.materials] == ["skin"]
    np.testing.assert_allclose(doc.materials[0].pbrMetallicRoughness.baseColorFactor, [0.9, 0.8, 0.7, 1.0])
    (node,) = [n for n in doc.nodes if n.mesh is not None]
    assert node.name == "head"
    prim = doc.meshes[node.mesh].primitives[0]
    np.testing.assert_allclose(out.accessor(prim.attributes.TEXCOORD_0)[:, 1], 1 - uv[:, 1], atol=1e-6)
    khronos_clean(glb)
    facerig_valid(glb)
    stage = Usd.Stage.Open(str(usdc))
    mesh = stage.GetPrimAtPath("/Face/head")
    assert mesh.IsA(UsdGeom.Mesh)
    material = UsdShade.MaterialBindingAPI(mesh).ComputeBoundMaterial()[0]
    assert material.GetPrim().GetName() == "skin"
    (tex,) = [p for p in Usd.PrimRange(material.GetPrim()) if UsdShade.Shader(p).GetIdAttr().Get() == "UsdUVTexture"]
    file = UsdShade.Shader(tex).GetInput("file").Get()
    assert file.path == "../textures/skin.png" and Path(file.resolvedPath) == (d / "textures" / "skin.png").resolve()
    np.testing.assert_allclose(np.array(UsdGeom.PrimvarsAPI(mesh).GetPrimvar("st").Get()), uv, atol=1e-6)
    facerig_valid(usdc)
    assert report["asset"]["materials"] == ["skin"] and report["asset"]["images"] == ["skin"]


# -- PLY with vertex colours --------------------------------------------------------------------
@pytest.fixture(scope="module")
def ply_case(tmp_path_factory, head, reference):
    import trimesh

    d = tmp_path_factory.mktemp("ply")
    rng = np.random.default_rng(0)
    colours = rng.integers(0, 256, (head.n_vertices, 4), dtype=np.uint8)
    colours[:, 3] = 255
    mesh = trimesh.Trimesh(head.vertices, head.triangles, vertex_colors=colours, process=False)
    mesh.export(d / "head.ply")
    outs = [d / "out" / "head.glb", d / "out" / "head.usda"]
    return d, colours, outs, rig_and_write(d / "head.ply", reference, outs)


def test_ply_vertex_colours_come_back(ply_case):
    from pxr import Usd, UsdGeom

    d, colours, (glb, usda), _ = ply_case
    out = read_gltf(glb)
    (node,) = [n for n in out.document.nodes if n.mesh is not None]
    prim = out.document.meshes[node.mesh].primitives[0]
    np.testing.assert_allclose(out.accessor(prim.attributes.COLOR_0), colours / 255.0, atol=1e-6)
    khronos_clean(glb)
    facerig_valid(glb)
    stage = Usd.Stage.Open(str(usda))
    (mesh,) = [p for p in stage.Traverse() if p.IsA(UsdGeom.Mesh)]
    shown = np.array(UsdGeom.PrimvarsAPI(mesh).GetPrimvar("displayColor").Get())
    np.testing.assert_allclose(shown, colours[:, :3] / 255.0, atol=1e-6)
    facerig_valid(usda)


# -- a multi-node glTF scene --------------------------------------------------------------------
def _box(centre, size):
    import trimesh

    b = trimesh.creation.box(extents=size)
    return np.asarray(b.vertices) + centre, np.asarray(b.faces)


def scene_gltf(path: Path, head) -> dict:
    """ "Character" (translated, scaled, turned 90 degrees about y) holding "Head" (turned back,
    so the face still looks along +z), "Hat" (on the head) and "Body" (under it)."""
    v = head.vertices * 0.01
    lo, hi = v.min(0), v.max(0)
    hat_v, hat_t = _box([0, hi[1] + 0.02, 0], [0.16, 0.05, 0.16])
    body_v, body_t = _box([0, lo[1] - 0.4, 0], [0.4, 0.6, 0.25])
    blob, views, accessors, meshes = b"", [], [], []
    for name, (pv, pt) in (
        ("HeadMesh", (v, head.triangles)),
        ("HatMesh", (hat_v, hat_t)),
        ("BodyMesh", (body_v, body_t)),
    ):
        pos = pv.astype(np.float32)
        for data, target in ((pos, gl.ARRAY_BUFFER), (pt.astype(np.uint16).ravel(), gl.ELEMENT_ARRAY_BUFFER)):
            blob += b"\0" * (-len(blob) % 4)
            views.append(gl.BufferView(buffer=0, byteOffset=len(blob), byteLength=data.nbytes, target=target))
            blob += data.tobytes()
        accessors.append(
            gl.Accessor(
                bufferView=len(views) - 2,
                componentType=gl.FLOAT,
                count=len(pos),
                type=gl.VEC3,
                min=pos.min(0).tolist(),
                max=pos.max(0).tolist(),
            )
        )
        accessors.append(
            gl.Accessor(bufferView=len(views) - 1, componentType=gl.UNSIGNED_SHORT, count=pt.size, type=gl.SCALAR)
        )
        meshes.append(
            gl.Mesh(
                name=name,
                primitives=[
                    gl.Primitive(attributes=gl.Attributes(POSITION=len(accessors) - 2), indices=len(accessors) - 1)
                ],
            )
        )
    quarter = [0.0, np.sin(np.pi / 4), 0.0, np.cos(np.pi / 4)]
    back = [0.0, -np.sin(np.pi / 4), 0.0, np.cos(np.pi / 4)]
    doc = gl.GLTF2(
        asset=gl.Asset(version="2.0"),
        scene=0,
        scenes=[gl.Scene(name="Shot", nodes=[0])],
        nodes=[
            gl.Node(
                name="Character",
                children=[1, 2, 3],
                translation=[1.0, 0.5, -2.0],
                rotation=quarter,
                scale=[1.5, 1.5, 1.5],
            ),
            gl.Node(name="Head", mesh=0, rotation=back, translation=[0.0, 0.1, 0.0]),
            gl.Node(name="Hat", mesh=1, rotation=back, translation=[0.0, 0.1, 0.0]),
            gl.Node(name="Body", mesh=2),
        ],
        meshes=meshes,
        accessors=accessors,
        bufferViews=views,
        buffers=[gl.Buffer(byteLength=len(blob))],
    )
    doc.set_binary_blob(blob)
    doc.save_binary(str(path))
    return gltf_world_points(path)


@pytest.fixture(scope="module")
def scene_case(tmp_path_factory, head, reference):
    d = tmp_path_factory.mktemp("scene")
    world = scene_gltf(d / "character.glb", head)
    outs = [d / "out" / "character.glb", d / "out" / "character.usda"]
    return d, world, outs, rig_and_write(d / "character.glb", reference, outs)


def test_a_scene_keeps_its_nodes_hierarchy_and_world_positions(scene_case):
    d, world, (glb, usda), report = scene_case
    roles = {m["node"]: m["role"] for m in report["asset"]["meshes"]}
    assert roles == {"Head": "face", "Hat": "rigid", "Body": "static"}
    assert report["bound_rigidly"] == ["Hat"]
    doc = read_gltf(glb).document
    names = [n.name for n in doc.nodes]
    src = read_gltf(d / "character.glb").document
    for i, n in enumerate(src.nodes):  # every node, with its name, transform and children
        o = doc.nodes[names.index(n.name)]
        assert (o.translation, o.rotation, o.scale) == (n.translation, n.rotation, n.scale), n.name
        assert [doc.nodes[c].name for c in o.children if not doc.nodes[c].name.endswith(".skinned")] == [
            src.nodes[c].name for c in n.children
        ] or i != 0
    assert doc.scenes[0].name == "Shot"
    character = doc.nodes[names.index("Character")]
    assert [doc.nodes[c].name for c in character.children] == ["Head", "Hat", "Body"]
    assert doc.nodes[names.index("Body")].mesh is not None  # static: where it was
    assert "Head.skinned" in names and "Hat.skinned" in names  # skinned meshes are drawn from root nodes
    diagonal = float(np.linalg.norm(np.ptp(np.concatenate(list(world.values())), axis=0)))
    assert_same_points(gltf_world_points(glb), world, diagonal)
    assert {c["what"].split("'")[1] for c in report["changed"] if c["output"].endswith(".glb")} == {"Head", "Hat"}
    khronos_clean(glb)
    facerig_valid(glb)


def test_a_scene_keeps_the_expression_shapes_on_the_face_in_its_own_frame(scene_case):
    """The face under a transformed parent: its morph targets (glTF) and BlendShapes (USD) are in
    the mesh's own frame, and move the vertices in world space by the shapes' deltas."""
    from pxr import Usd, UsdGeom, UsdSkel

    d, world, (glb, usda), report = scene_case
    target, result = RIGS[d / "character.glb"]
    shapes = result.shapes
    assert shapes is not None and len(shapes) == len(report["shapes"]["names"]) > 0
    (a, z) = target.asset.face_vertices[next(iter(target.asset.face_vertices))]
    asset = read_gltf(glb)
    doc = asset.document
    (node,) = [n for n in doc.nodes if n.name == "Head.skinned"]
    mesh = doc.meshes[node.mesh]
    assert mesh.extras["targetNames"] == list(shapes.names) and mesh.weights == [0.0] * len(shapes)
    src = read_gltf(d / "character.glb").document
    head = gltf_node_world(src)[[n.name for n in src.nodes].index("Head")]
    diagonal = float(np.linalg.norm(np.ptp(np.concatenate(list(world.values())), axis=0)))
    for k in (0, len(shapes) // 2, len(shapes) - 1):
        local = asset.accessor(mesh.primitives[0].targets[k]["POSITION"]).astype(np.float64)
        np.testing.assert_allclose(local @ head[:3, :3].T, shapes.deltas[k, a:z], atol=1e-6 * diagonal)
    stage = Usd.Stage.Open(str(usda))
    (prim,) = [p for p in stage.Traverse() if p.IsA(UsdGeom.Mesh) and p.GetName() == "Head"]
    binding = UsdSkel.BindingAPI(prim)
    assert len(binding.GetBlendShapesAttr().Get()) == len(shapes)
    m = np.array(UsdGeom.Xformable(prim).ComputeLocalToWorldTransform(Usd.TimeCode.Default())).T
    k = 0
    shape = UsdSkel.BlendShape(stage.GetPrimAtPath(binding.GetBlendShapeTargetsRel().GetTargets()[k]))
    offsets = np.zeros((z - a, 3))
    offsets[np.array(shape.GetPointIndicesAttr().Get())] = np.array(shape.GetOffsetsAttr().Get())
    np.testing.assert_allclose(offsets @ m[:3, :3].T, shapes.deltas[k, a:z], atol=1e-5 * diagonal)


def test_a_scene_in_usd_keeps_its_prims_and_world_positions(scene_case):
    from pxr import Usd, UsdGeom

    _, world, (_, usda), _ = scene_case
    stage = Usd.Stage.Open(str(usda))
    assert stage.GetPrimAtPath("/Face/Character").IsA(UsdGeom.Xform)
    assert [c.GetName() for c in stage.GetPrimAtPath("/Face/Character").GetChildren()] == ["Head", "Hat", "Body"]
    got = usd_world_points(usda)
    diagonal = float(np.linalg.norm(np.ptp(np.concatenate(list(world.values())), axis=0)))
    assert_same_points(got, world, diagonal)
    facerig_valid(usda)


# -- a USD asset with a material binding and a sibling prim -------------------------------------
def usd_asset(path: Path, head, texture: Path) -> None:
    from pxr import Gf, Kind, Sdf, Usd, UsdGeom, UsdShade

    stage = Usd.Stage.CreateNew(str(path))
    UsdGeom.SetStageUpAxis(stage, UsdGeom.Tokens.y)
    UsdGeom.SetStageMetersPerUnit(stage, 0.01)
    asset = UsdGeom.Xform.Define(stage, "/Asset")
    stage.SetDefaultPrim(asset.GetPrim())
    Usd.ModelAPI(asset).SetKind(Kind.Tokens.component)
    asset.AddTranslateOp().Set(Gf.Vec3d(0, 10, 0))
    geo = UsdGeom.Xform.Define(stage, "/Asset/Geo")
    geo.AddScaleOp().Set(Gf.Vec3f(2, 2, 2))
    mesh = UsdGeom.Mesh.Define(stage, "/Asset/Geo/Head")
    mesh.CreatePointsAttr([Gf.Vec3f(*p) for p in head.vertices])
    mesh.CreateFaceVertexCountsAttr([3] * head.n_triangles)
    mesh.CreateFaceVertexIndicesAttr(head.triangles.ravel().tolist())
    st = UsdGeom.PrimvarsAPI(mesh).CreatePrimvar("st", Sdf.ValueTypeNames.TexCoord2fArray, UsdGeom.Tokens.faceVarying)
    st.Set([Gf.Vec2f(*_uv(head.vertices)[i]) for i in head.triangles.ravel()])
    material = UsdShade.Material.Define(stage, "/Asset/Looks/Skin")
    shader = UsdShade.Shader.Define(stage, "/Asset/Looks/Skin/Surface")
    shader.CreateIdAttr("UsdPreviewSurface")
    shader.CreateInput("roughness", Sdf.ValueTypeNames.Float).Set(0.4)
    tex = UsdShade.Shader.Define(stage, "/Asset/Looks/Skin/Albedo")
    tex.CreateIdAttr("UsdUVTexture")
    tex.CreateInput("file", Sdf.ValueTypeNames.Asset).Set(f"./{texture.name}")
    shader.CreateInput("diffuseColor", Sdf.ValueTypeNames.Color3f).ConnectToSource(
        tex.CreateOutput("rgb", Sdf.ValueTypeNames.Float3)
    )
    material.CreateSurfaceOutput().ConnectToSource(shader.CreateOutput("surface", Sdf.ValueTypeNames.Token))
    UsdShade.MaterialBindingAPI.Apply(mesh.GetPrim()).Bind(material)
    prop = UsdGeom.Cube.Define(stage, "/Asset/Prop")  # a sibling prim that is not a mesh
    prop.AddTranslateOp().Set(Gf.Vec3d(40, 0, 0))
    prop.CreateSizeAttr(5.0)
    lamp = UsdGeom.Mesh.Define(stage, "/Asset/Lamp")  # and a mesh far away: static
    lamp.CreatePointsAttr([(100, 0, 0), (110, 0, 0), (100, 10, 0)])
    lamp.CreateFaceVertexCountsAttr([3])
    lamp.CreateFaceVertexIndicesAttr([0, 1, 2])
    vs = asset.GetPrim().GetVariantSets().AddVariantSet("look")
    for name in ("day", "night"):
        vs.AddVariant(name)
    vs.SetVariantSelection("day")
    stage.GetRootLayer().Save()


@pytest.fixture(scope="module")
def usd_case(tmp_path_factory, head, reference):
    d = tmp_path_factory.mktemp("usd")
    (d / "skin.png").write_bytes(_png((160, 120, 100)))
    usd_asset(d / "asset.usda", head, d / "skin.png")
    world = usd_world_points(d / "asset.usda")
    outs = [d / "out" / "asset.usda", d / "out" / "asset.usdz", d / "out" / "asset.glb"]
    return d, world, outs, rig_and_write(d / "asset.usda", reference, outs)


def test_a_usd_asset_keeps_its_binding_siblings_variants_and_positions(usd_case):
    from pxr import Usd, UsdGeom, UsdShade, UsdSkel

    d, world, (usda, usdz, _), report = usd_case
    assert report["changed"][0]["what"] == "/Asset is made a SkelRoot (UsdSkel needs one above a skinned mesh)"
    for path in (usda, usdz):
        stage = Usd.Stage.Open(str(path))
        head = stage.GetPrimAtPath("/Asset/Geo/Head")
        material = UsdShade.MaterialBindingAPI(head).ComputeBoundMaterial()[0]
        assert material.GetPath() == "/Asset/Looks/Skin"
        surface = UsdShade.Shader(stage.GetPrimAtPath("/Asset/Looks/Skin/Surface"))
        assert surface.GetInput("roughness").Get() == pytest.approx(0.4)
        albedo = UsdShade.Shader(stage.GetPrimAtPath("/Asset/Looks/Skin/Albedo")).GetInput("file").Get()
        assert _read_asset(albedo) == (d / "skin.png").read_bytes()  # a file beside, or in the .usdz
        assert stage.GetPrimAtPath("/Asset/Prop").IsA(UsdGeom.Cube)
        assert stage.GetDefaultPrim().GetPath() == "/Asset" and stage.GetDefaultPrim().IsA(UsdSkel.Root)
        vs = stage.GetDefaultPrim().GetVariantSets().GetVariantSet("look")
        assert vs.GetVariantNames() == ["day", "night"] and vs.GetVariantSelection() == "day"
        assert UsdGeom.GetStageMetersPerUnit(stage) == 0.01
        assert UsdSkel.BindingAPI(head).GetSkeletonRel().GetTargets()
        assert not UsdSkel.BindingAPI(stage.GetPrimAtPath("/Asset/Lamp")).GetSkeletonRel().GetTargets()
        diagonal = float(np.linalg.norm(np.ptp(np.concatenate(list(world.values())), axis=0)))
        assert_same_points(usd_world_points(path), world, diagonal)
        facerig_valid(path)
    assert "@../skin.png@" in usda.read_text()  # the input's texture, re-anchored to the output's folder


def test_a_usd_asset_in_glb(usd_case):
    d, world, (_, _, glb), report = usd_case
    doc = read_gltf(glb).document
    assert {"Asset", "Geo", "Head", "Lamp"} <= {n.name for n in doc.nodes}
    assert [m.name for m in doc.materials] == ["Skin"]
    assert _image_bytes(glb) == (d / "skin.png").read_bytes()
    got = gltf_world_points(glb)
    # glTF is in metres: the USD asset is in centimetres
    want = {k: v * 0.01 for k, v in world.items()}
    diagonal = float(np.linalg.norm(np.ptp(np.concatenate(list(want.values())), axis=0)))
    assert_same_point_sets(got, want, diagonal, names=["Head", "Lamp"])
    khronos_clean(glb)
    facerig_valid(glb)
    assert any("variant" in n["what"] for n in report["not_carried"] if n["output"].endswith(".glb"))


def test_no_temporaries_are_left(glb_case, obj_case, ply_case, scene_case, usd_case):
    for case in (glb_case, obj_case, ply_case, scene_case, usd_case):
        assert not [p for p in case[0].rglob("*") if ".facerig-" in p.name]


def test_a_usdz_depends_on_its_content_only(usd_case):
    import zipfile

    _, _, (_, usdz, _), _ = usd_case
    infos = zipfile.ZipFile(usdz).infolist()
    assert len(infos) == 2 and {i.date_time for i in infos} == {(1980, 1, 1, 0, 0, 0)}  # no clock in the bytes
