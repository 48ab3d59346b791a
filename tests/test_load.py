import numpy as np
import pytest
import trimesh

from devkit.procedural import procedural_head
from facerig.errors import InputError
from facerig.method.load import load_mesh


@pytest.fixture(scope="module")
def head():
    mesh, _ = procedural_head(1, "human", subdivisions=3)
    return mesh


@pytest.mark.parametrize("suffix", [".obj", ".ply", ".stl", ".off", ".glb"])
def test_trimesh_formats_round_trip(tmp_path, head, suffix):
    path = tmp_path / f"face{suffix}"
    trimesh.Trimesh(head.vertices, head.triangles, process=False).export(path)
    m = load_mesh(path)
    assert m.n_triangles == head.n_triangles
    # STL stores triangle soup: compare the surfaces, not the vertex lists
    assert np.allclose(m.bounds, head.bounds, atol=1e-5)
    assert abs(m.trimesh.area - head.trimesh.area) < 1e-4 * head.trimesh.area


def test_usd_round_trip_keeps_parts_units_and_up_axis(tmp_path, head):
    from pxr import Gf, Usd, UsdGeom

    path = tmp_path / "face.usda"
    stage = Usd.Stage.CreateNew(str(path))
    UsdGeom.SetStageUpAxis(stage, UsdGeom.Tokens.z)
    UsdGeom.SetStageMetersPerUnit(stage, 0.01)
    UsdGeom.Xform.Define(stage, "/Head").AddTranslateOp().Set(Gf.Vec3d(1, 2, 3))
    for i, name in enumerate(head.part_names):
        sel = head.part_of_triangle == i
        sub, _ = head.submesh(sel)
        prim = UsdGeom.Mesh.Define(stage, f"/Head/{name}")
        prim.GetPointsAttr().Set([Gf.Vec3f(*p) for p in sub.vertices])
        prim.GetFaceVertexCountsAttr().Set([3] * sub.n_triangles)
        prim.GetFaceVertexIndicesAttr().Set(sub.triangles.ravel().tolist())
    stage.Save()
    m = load_mesh(path)
    assert m.part_names == head.part_names
    assert m.up_axis == "Z" and m.meters_per_unit == pytest.approx(0.01)
    assert np.allclose(m.bounds, head.bounds + [1, 2, 3], atol=1e-4)


def test_usd_quads_are_triangulated(tmp_path):
    from pxr import Usd, UsdGeom

    path = tmp_path / "quad.usda"
    stage = Usd.Stage.CreateNew(str(path))
    prim = UsdGeom.Mesh.Define(stage, "/Q")
    prim.GetPointsAttr().Set([(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (2, 0.5, 0)])
    prim.GetFaceVertexCountsAttr().Set([4, 3])
    prim.GetFaceVertexIndicesAttr().Set([0, 1, 2, 3, 1, 4, 2])
    stage.Save()
    m = load_mesh(path)
    assert m.n_triangles == 3
    assert m.trimesh.area == pytest.approx(1.5)


def test_multi_part_obj_stays_multi_part(tmp_path, head):
    scene = trimesh.Scene()
    for i, name in enumerate(head.part_names):
        sub, _ = head.submesh(head.part_of_triangle == i)
        scene.add_geometry(trimesh.Trimesh(sub.vertices, sub.triangles, process=False), node_name=name, geom_name=name)
    path = tmp_path / "parts.glb"
    scene.export(path)
    m = load_mesh(path)
    assert sorted(m.part_names) == sorted(head.part_names)
    assert m.n_triangles == head.n_triangles


@pytest.mark.parametrize(
    "name,content,problem",
    [
        ("missing.obj", None, "file not found"),
        ("empty.obj", b"", "empty"),
        ("garbage.ply", b"this is not a mesh\x00\x01", "not a PLY file"),
        ("novertex.obj", b"# nothing here\n", "empty"),
        ("face.xyz", b"1 2 3\n", "unknown mesh format"),
    ],
)
def test_bad_files_raise_one_line_input_errors(tmp_path, name, content, problem):
    path = tmp_path / name
    if content is not None:
        path.write_bytes(content)
    with pytest.raises(InputError) as err:
        load_mesh(path)
    msg = str(err.value)
    assert str(path) in msg and problem in msg and "\n" not in msg
