"""Expression shapes in references: kept when a rig is added (glTF morph targets, UsdSkel
BlendShapes with their inbetweens), given to an authored reference (meshes of its topology or a
glTF's morph targets), and carried again when a rig facerig wrote rigs another face."""

from __future__ import annotations

import json

import numpy as np
import pytest

from devkit.rigs import SHAPES, shaped_rig
from facerig.cli.main import main
from facerig.io.gltf import conversion_matrix
from facerig.outputs.export import export_rig
from facerig.references.package import read_reference_package, save_reference
from facerig.references.rig_import import import_rig


def test_glb_morph_targets_become_the_reference_shapes(tmp_path):
    rig = shaped_rig()
    (glb,) = export_rig(rig, tmp_path / "face.glb")
    ref = import_rig(glb, "morphs")
    lin = conversion_matrix(rig.up, 0.01)[:3, :3]  # the reference keeps the file's frame
    assert ref.shapes.names == SHAPES and ref.shapes.method == "imported"
    np.testing.assert_allclose(ref.shapes.deltas, rig.shapes.deltas.astype(np.float64) @ lin.T, atol=1e-6)


def test_usd_blend_shapes_and_inbetweens_survive_the_package(tmp_path):
    rig = shaped_rig(inbetween=True)
    (usd,) = export_rig(rig, tmp_path / "face.usdc")
    ref = import_rig(usd, "blend")
    assert ref.shapes.names == SHAPES and ref.shapes.inbetweens == (("jawOpen", 0.5),)
    np.testing.assert_allclose(ref.shapes.deltas, rig.shapes.deltas, atol=1e-6)
    np.testing.assert_allclose(ref.shapes.inbetween_deltas, rig.shapes.inbetween_deltas, atol=1e-6)
    save_reference(ref, tmp_path / "pkg")
    back = read_reference_package(tmp_path / "pkg")
    assert back.shapes.inbetweens == ref.shapes.inbetweens
    np.testing.assert_allclose(back.shapes.inbetween_deltas, ref.shapes.inbetween_deltas, atol=1e-7)
    w = np.array([0.25, 0.0, 0.0])  # half way to the inbetween
    np.testing.assert_allclose(back.shapes.evaluate(w), 0.5 * rig.shapes.inbetween_deltas[0], atol=1e-6)


def _author(tmp_path, mesh_file, fps: dict, expressions) -> int:
    fp_file = tmp_path / "fp.json"
    fp_file.write_text(json.dumps({"feature_points": {k: list(map(float, v)) for k, v in fps.items()}}))
    argv = ["references", "author", str(mesh_file), "--feature-points", str(fp_file), "--name", "x"]
    return main([*argv, "--out", str(tmp_path / "pkg"), "--expressions", str(expressions), "-q"])


def test_author_takes_expression_meshes_named_by_file(tmp_path):
    from facerig import load_reference
    from facerig.method.load import load_mesh

    src = load_reference("cartoon")
    skin, _ = src.mesh.submesh(src.mesh.part_mask("skin"))
    obj = tmp_path / "toon.obj"
    skin.trimesh.export(obj)
    mesh = load_mesh(obj)
    folder = tmp_path / "expressions"
    folder.mkdir()
    rng = np.random.default_rng(0)
    deltas = {"jawOpen": rng.normal(scale=0.01, size=mesh.vertices.shape), "cheekPuff": np.zeros(mesh.vertices.shape)}
    deltas["cheekPuff"][:50] = 0.02
    for name, d in deltas.items():
        moved = mesh.trimesh.copy()
        moved.vertices = mesh.vertices + d
        moved.export(folder / f"{name}.obj")
    assert _author(tmp_path, obj, src.feature_points, folder) == 0
    ref = read_reference_package(tmp_path / "pkg")
    assert ref.shapes.names == ("cheekPuff", "jawOpen") and ref.shapes.method == "authored"
    np.testing.assert_allclose(ref.shapes.deltas[1], deltas["jawOpen"], atol=1e-5)
    # a mesh of another topology is refused, naming it
    other = mesh.trimesh.copy()
    other.faces = other.faces[:-1]
    other.export(folder / "smile.obj")
    (tmp_path / "again").mkdir()
    assert _author(tmp_path / "again", obj, src.feature_points, folder) == 2
    assert not (tmp_path / "again" / "pkg").exists()


def test_author_takes_a_gltf_with_morph_targets(tmp_path):
    rig = shaped_rig()
    (glb,) = export_rig(rig, tmp_path / "face.glb")
    lin = conversion_matrix(rig.up, 0.01)[:3, :3]
    fps = {n: lin @ p for n, p in rig.feature_points.items()}
    assert _author(tmp_path, glb, fps, glb) == 0
    ref = read_reference_package(tmp_path / "pkg")
    assert ref.shapes.names == SHAPES
    np.testing.assert_allclose(ref.shapes.deltas, rig.shapes.deltas.astype(np.float64) @ lin.T, atol=1e-6)


@pytest.mark.slow
def test_a_rig_facerig_wrote_rigs_another_face_with_its_shapes(tmp_path, real_rig):
    from devkit.helpers import anny_wheel
    from devkit.makehuman import synthetic_head
    from facerig import load_reference, rig_face

    (glb,) = export_rig(real_rig, tmp_path / "rigged.glb", max_influences=4)
    assert main(["references", "add", str(glb), "--name", "again", "--out", str(tmp_path / "again"), "-q"]) == 0
    ref = load_reference(str(tmp_path / "again"))
    assert ref.shapes.names == real_rig.shapes.names and len(ref.shapes) == 52
    target, _ = synthetic_head(anny_wheel(), 7, "human")
    result = rig_face(target, ref, resolution=128)
    assert result.shapes.names == real_rig.shapes.names
    jaw = result.shapes.deltas[result.shapes.names.index("jawOpen")]
    assert np.abs(jaw).max() > 0.01 * np.linalg.norm(np.ptp(target.vertices, axis=0))  # it opens the jaw
