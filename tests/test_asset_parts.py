"""An asset whose face is not its first mesh, under a prim of no type: the face is skinned in
the USD output and is the mesh that review, animate and ``references add`` read back."""

import json
from pathlib import Path

import numpy as np
import pytest
import trimesh

from devkit.procedural import procedural_head
from facerig.method.load import load_target
from facerig.outputs.export import write_rig_files
from facerig.references.registry import load_reference
from facerig.references.rig_import import read_gltf_skin, read_usd_skin
from facerig.rig import rig_face


def parts_asset(path: Path, head) -> None:
    """``/Asset/Eye_L`` (a sphere before the head, bound rigidly) and ``/Asset/Head/face``,
    whose parent ``Head`` has no type, as ``UsdGeom.Mesh.Define`` leaves it."""
    from pxr import Gf, Usd, UsdGeom

    stage = Usd.Stage.CreateNew(str(path))
    UsdGeom.SetStageUpAxis(stage, UsdGeom.Tokens.y)
    UsdGeom.SetStageMetersPerUnit(stage, 0.01)
    stage.SetDefaultPrim(UsdGeom.Xform.Define(stage, "/Asset").GetPrim())
    lo, hi = head.bounds
    eye = trimesh.creation.icosphere(1, radius=0.04 * float(np.linalg.norm(hi - lo)))
    eye.apply_translation(lo + (hi - lo) * [0.65, 0.6, 0.7])
    for where, mesh in (("/Asset/Eye_L", eye), ("/Asset/Head/face", head)):
        m = UsdGeom.Mesh.Define(stage, where)
        m.CreatePointsAttr([Gf.Vec3f(*map(float, p)) for p in mesh.vertices])
        m.CreateFaceVertexCountsAttr([3] * len(mesh.faces if hasattr(mesh, "faces") else mesh.triangles))
        m.CreateFaceVertexIndicesAttr(
            np.asarray(mesh.faces if hasattr(mesh, "faces") else mesh.triangles).ravel().tolist()
        )
    assert not stage.GetPrimAtPath("/Asset/Head").GetTypeName()
    stage.GetRootLayer().Save()


@pytest.fixture(scope="module")
def parts_case(tmp_path_factory):
    mesh, _ = procedural_head(2, "human", subdivisions=4)
    head, _ = mesh.submesh(mesh.part_mask("skin"))
    d = tmp_path_factory.mktemp("parts")
    parts_asset(d / "asset.usda", head)
    target = load_target(d / "asset.usda")
    result = rig_face(target.mesh, load_reference("human"), resolution=128)
    outs = [d / "out" / "asset.usda", d / "out" / "asset.glb"]
    write_rig_files(result, outs, report=d / "report.json", asset=target.asset)
    return head, outs, json.loads((d / "report.json").read_text())


def test_the_face_under_a_prim_of_no_type_is_skinned_by_usdskel(parts_case):
    from pxr import Usd, UsdSkel

    _, (usda, _), report = parts_case
    stage = Usd.Stage.Open(str(usda))
    assert stage.GetPrimAtPath("/Asset/Head").GetTypeName() == "Scope"
    cache = UsdSkel.Cache()
    root = UsdSkel.Root(stage.GetPrimAtPath("/Asset"))
    cache.Populate(root, Usd.PrimDefaultPredicate)
    skinned = {
        str(t.GetPrim().GetPath())
        for b in cache.ComputeSkelBindings(root, Usd.PrimDefaultPredicate)
        for t in b.GetSkinningTargets()
    }
    assert skinned == {"/Asset/Head/face", "/Asset/Eye_L"}
    assert any("/Asset/Head (a prim of no type) is made a Scope" in c["what"] for c in report["changed"])


def test_the_face_is_read_back_not_the_first_skinned_mesh(parts_case):
    head, (usda, glb), _ = parts_case
    usd = read_usd_skin(usda)
    assert usd["prim_path"] == "/Asset/Head/face" and len(usd["vertices"]) == head.n_vertices
    assert len(usd["shape_names"]) > 0
    gltf = read_gltf_skin(glb)
    assert len(gltf["vertices"]) == head.n_vertices and len(gltf["shape_names"]) > 0


def test_review_and_read_back_open_a_rig_file_once_and_read_it_alike(parts_case, monkeypatch):
    """The review page reads a UsdSkel rig as ``facerig animate`` reads it back (one reader),
    and neither parses a file twice."""
    import pygltflib
    from pxr import Usd

    import facerig.io.gltf
    import facerig.references.rig_import
    from facerig.outputs.readback import read_rig
    from facerig.outputs.review import read_rig_file

    _, (usda, glb), _ = parts_case
    opened = []
    read_gltf, stage_open = facerig.io.gltf.read_gltf, Usd.Stage.Open

    def counted(real):
        return lambda path, *args, **kwargs: opened.append(Path(str(path)).name) or real(path, *args, **kwargs)

    for module in (facerig.io.gltf, facerig.references.rig_import):
        monkeypatch.setattr(module, "read_gltf", counted(read_gltf))
    monkeypatch.setattr(Usd.Stage, "Open", counted(stage_open))
    back = {path.suffix: read_rig(path) for path in (usda, glb)}
    page = read_rig_file(usda)
    assert opened == ["asset.usda", "asset.glb", "asset.usda"]
    monkeypatch.undo()
    usd = back[".usda"]
    assert page.mesh.n_vertices == usd.mesh.n_vertices and np.array_equal(page.mesh.vertices, usd.mesh.vertices)
    assert (page.up, page.meters_per_unit) == (usd.up, usd.mesh.meters_per_unit or 0.01)
    doc = pygltflib.GLTF2.load_from_bytes(page.glb)
    first = doc.meshes[doc.nodes[next(i for i, n in enumerate(doc.nodes) if n.skin is not None)].mesh]
    assert first.primitives[0].attributes.NORMAL is not None  # what read_rig reads, the page shows


def test_a_glb_rigged_as_read_gives_the_review_its_face(tmp_path):
    """A glTF input is written back as its own document (no ``up_axis_source`` in its extras):
    the review read no mesh from it, and left the registration pictures out without a word."""
    from facerig.ingest import rig_file
    from facerig.outputs.review import read_rig_file
    from facerig.outputs.review.registration import registration_pictures

    mesh, _ = procedural_head(2, "human", subdivisions=4)
    head, _ = mesh.submesh(mesh.part_mask("skin"))
    scene = trimesh.Scene()
    eye = trimesh.creation.icosphere(1, radius=1.0)
    eye.apply_translation(head.vertices.mean(0))
    scene.add_geometry(eye, node_name="Eye_L")
    scene.add_geometry(trimesh.Trimesh(head.vertices, head.triangles, process=False), node_name="Head")
    scene.export(tmp_path / "in.glb")
    rigged = rig_file(tmp_path / "in.glb", [tmp_path / "out.glb"], reference="human", resolution=128, shapes="none")
    rig = read_rig_file(tmp_path / "out.glb")
    assert rig.mesh is not None and rig.mesh.n_vertices == head.n_vertices
    assert np.allclose(rig.mesh.vertices, head.vertices, atol=1e-5 * head.diagonal)
    pictures = registration_pictures(rig.mesh, rigged.report, load_reference("human"))
    assert [p["title"] for p in pictures[:2]] == ["reference depth", "target depth"]


def test_a_report_of_another_rig_is_warned():
    from facerig.cli.review import report_of_another_rig

    report = {"target": {"path": "heads/a.obj"}, "outputs": ["out/a.glb", "out/a.usdc"]}
    assert report_of_another_rig(report, "elsewhere/a.usdc") is None
    assert report_of_another_rig({"outputs": []}, "b.glb") is None
    warning = report_of_another_rig(report, "out/b.glb")
    assert "is of heads/a.obj, rigged into a.glb, a.usdc, not b.glb" in warning


def test_validate_says_when_a_bound_mesh_is_skinned_by_nothing(parts_case, tmp_path):
    from pxr import Usd

    from facerig.outputs.validate import validate_file

    _, (usda, _), _ = parts_case
    assert validate_file(usda).ok
    stage = Usd.Stage.Open(str(usda))
    stage.GetPrimAtPath("/Asset/Head").SetTypeName("")  # as the face was written before
    stage.GetRootLayer().Export(str(tmp_path / "typeless.usda"))
    rep = validate_file(tmp_path / "typeless.usda")
    assert not rep.ok and rep.measures["skinned_meshes"] == 1
    assert any(
        e.startswith("/Asset/Head/face: has joint influences but UsdSkel does not skin it: /Asset/Head above it")
        for e in rep.errors
    ), rep.errors


def test_the_review_of_a_usd_rig_has_its_blendshape_sliders(parts_case):
    """The page's sliders are the embedded GLB's morph targets: a USD rig's were left out."""
    import pygltflib

    from facerig.outputs.review import read_rig_file

    _, (usda, _), _ = parts_case
    shapes = read_usd_skin(usda)["shape_names"]
    doc = pygltflib.GLTF2.load_from_bytes(read_rig_file(usda).glb)
    (mesh,) = [m for m in doc.meshes if m.primitives[0].targets]
    assert list(mesh.extras["targetNames"]) == list(shapes) and len(shapes) == 52


def test_animate_names_the_meshes_it_does_not_carry(parts_case, tmp_path):
    """``facerig animate`` writes the face alone: the eye of the asset is named, in the report
    (``not_carried``) and in a warning, not dropped without a word."""
    from facerig.animate import animate_file

    _, (usda, glb), _ = parts_case
    capture = tmp_path / "take.json"
    capture.write_text(json.dumps({"format_version": 1, "times": [0.0, 0.5, 1.0], "curves": {"jawOpen": [0, 1, 0]}}))
    usd_report = animate_file(usda, capture, tmp_path / "anim.usda")
    assert usd_report["not_carried"] == ["/Asset/Eye_L"]
    glb_report = animate_file(glb, capture, tmp_path / "anim.glb")
    assert len(glb_report["not_carried"]) == 1 and "Eye_L" in glb_report["not_carried"][0]
