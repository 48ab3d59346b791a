"""Repairs: a face with duplicate and unused vertices, triangles without area and triangles
wound the wrong way is repaired for the method, rigged, written back as it was read, and the
report says what was repaired."""

import json

import numpy as np
import pytest

from facerig.cli.main import main
from facerig.io.gltf import read_gltf
from facerig.io.resources import data_dir
from facerig.method.load import load_mesh
from facerig.method.repair import repair_mesh
from facerig.outputs.validate import validate_file


@pytest.fixture(scope="module")
def broken(tmp_path_factory):
    """The sample face written as an OBJ with every kind of defect the repair step mends."""
    face = load_mesh(data_dir("samples") / "face.ply")
    rng = np.random.default_rng(0)
    v, t = face.vertices, face.triangles.copy()
    n = len(v)
    dup = rng.choice(n, 40, replace=False)  # 40 vertices twice, half their triangles using the copy
    v = np.vstack([v, v[dup], v[:1] + 1e3 * face.diagonal])  # and one vertex no triangle uses, far away
    for k, i in enumerate(dup):
        rows = np.flatnonzero((t == i).any(1))[::2]
        t[rows] = np.where(t[rows] == i, n + k, t[rows])
    flipped = rng.choice(len(t), 25, replace=False)
    t[flipped] = t[flipped][:, ::-1]
    t = np.vstack([t, [[0, 0, 1], [2, 3, 2]]])  # two triangles without area
    path = tmp_path_factory.mktemp("broken") / "face.obj"
    path.write_text(
        "\n".join([*(f"v {a:.9g} {b:.9g} {c:.9g}" for a, b, c in v), *(f"f {a} {b} {c}" for a, b, c in t + 1)]) + "\n"
    )
    return path, len(v), len(t)


def test_a_broken_face_is_repaired_rigged_and_written_back_as_it_was(broken, capsys):
    path, n_vertices, _ = broken
    out, report = path.parent / "face.glb", path.parent / "face.report.json"
    code = main(
        ["rig", str(path), "--reference", "human", "--resolution", "160", "--out", str(out), "--report", str(report)]
    )
    err = capsys.readouterr().err
    assert code == 0, err
    doc = json.loads(report.read_text())
    kinds = {r["kind"]: r["count"] for r in doc["repairs"]}
    assert sorted(kinds) == ["degenerate_triangles", "duplicate_vertices", "inconsistent_winding"]
    assert kinds["duplicate_vertices"] == 40 and kinds["degenerate_triangles"] == 2
    assert kinds["inconsistent_winding"] >= 25
    assert sum(w.startswith("repaired: ") for w in doc["warnings"]) == 3
    assert err.count("repaired: ") == 3  # and on the terminal
    # an OBJ vertex no face uses is not part of any object: the report says it was left out
    assert doc["asset"]["notes"] == [
        "1 vertices of the OBJ that no face uses: not carried (an OBJ object is its faces)"
    ]
    asset = read_gltf(out)
    (node,) = [n for n in asset.document.nodes if n.mesh is not None]
    prim = asset.document.meshes[node.mesh].primitives[0]
    assert len(asset.accessor(prim.attributes.POSITION)) == n_vertices - 1  # every vertex a face uses, as read
    rep = validate_file(out)
    assert rep.ok, rep.summary()


def test_the_rig_of_the_repaired_mesh_goes_back_to_every_vertex():
    face = load_mesh(data_dir("samples") / "face.ply")
    v = np.vstack([face.vertices, face.vertices[:3]])  # three duplicates, unused
    from dataclasses import replace

    mesh = replace(face, vertices=v, normals=None)
    repaired = repair_mesh(mesh)
    assert [r.kind for r in repaired.repairs] == ["duplicate_vertices", "unreferenced_vertices"]
    assert repaired.mesh.n_vertices == face.n_vertices
    np.testing.assert_array_equal(
        repaired.vertex_map[-3:], repaired.vertex_map[:3]
    )  # the copies go with their originals
    assert repair_mesh(face).mesh is face and not repair_mesh(face).repairs  # nothing to repair: the mesh itself


def test_the_winding_check_is_trimesh_s():
    import trimesh

    from facerig.method.repair import winding_consistent

    rng = np.random.default_rng(3)
    sphere = trimesh.creation.icosphere(3)
    faces = np.asarray(sphere.faces)
    cases = [faces, faces[:-40], faces[:1], np.vstack([faces, faces[:5]])]  # closed, open, one, edges of 3+
    for k in (1, 7):  # some triangles turned
        turned = faces.copy()
        pick = rng.choice(len(faces), k, replace=False)
        turned[pick] = turned[pick][:, ::-1]
        cases.append(turned)
    for tris in cases:
        mesh = trimesh.Trimesh(sphere.vertices, tris, process=False, validate=False)
        assert winding_consistent(tris) == mesh.is_winding_consistent


@pytest.mark.parametrize("collide", [False, True])
def test_duplicates_are_found_as_np_unique_finds_them(monkeypatch, collide):
    import facerig.method.repair as repair
    from facerig.mesh import FaceMesh
    from facerig.method.repair import _duplicates

    if collide:  # every row hashed alike: the unequal neighbours send it to the lexsort
        monkeypatch.setattr(repair, "_row_hashes", lambda key: np.zeros(len(key), np.uint64))

    rng = np.random.default_rng(4)
    v = np.round(rng.random((400, 3)), 1)  # many equal positions
    uv = np.round(rng.random((400, 2)), 0)  # that not every equal position is a duplicate
    v[7] = -0.0 * v[7]  # -0.0 equals 0.0
    tris = rng.integers(0, 400, (300, 3))
    for mesh in (FaceMesh(v, tris), FaceMesh(v, tris, uv=uv)):
        key = np.hstack([mesh.vertices] + ([mesh.uv] if mesh.uv is not None else []))
        _, first, inverse = np.unique(key, axis=0, return_index=True, return_inverse=True)
        rep, n_dup = _duplicates(mesh)
        assert np.array_equal(rep, first[inverse.ravel()])
        assert n_dup == 400 - len(first) > 0


def test_doubled_areas_are_the_norms_of_the_corners_cross_products():
    from facerig.method.repair import doubled_areas

    rng = np.random.default_rng(5)
    v = rng.normal(size=(50, 3)) * 10.0 ** rng.integers(-6, 3, (50, 1))
    tris = rng.integers(0, 50, (200, 3))
    c = v[tris]
    expected = np.linalg.norm(np.cross(c[:, 1] - c[:, 0], c[:, 2] - c[:, 0]), axis=1)
    assert np.array_equal(doubled_areas(v, tris), expected)
    assert np.array_equal(doubled_areas(v, tris[:0]), np.zeros(0))
