"""Expression shapes: deformation transfer and delta copy, packages that carry shapes, the rig's
shapes and their report."""

from __future__ import annotations

import numpy as np
import pytest
import trimesh

from facerig import load_reference
from facerig.errors import InputError
from facerig.method.shapes import ExpressionShapes, parse_shape_choice, transfer_shapes
from facerig.method.transfer import closest_points
from facerig.options import RigOptions
from facerig.references.package import read_reference_package, save_reference

ARKIT_52 = 52


@pytest.fixture(scope="module")
def human():
    return load_reference("human")


def _relative_error(out, truth):
    motion = np.linalg.norm(truth, axis=2).mean(axis=1)
    err = np.linalg.norm(out - truth, axis=2).mean(axis=1)
    keep = motion > 0
    return err[keep] / motion[keep]


def test_built_in_references_carry_the_52_arkit_shapes(human):
    cartoon = load_reference("cartoon")
    for ref, method in ((human, "faceunits01"), (cartoon, "faceunits01 through the cartoon construction")):
        assert len(ref.shapes) == ARKIT_52 and ref.shapes.method == method
        assert {"jawOpen", "eyeBlinkLeft", "mouthSmileLeft", "tongueOut"} <= set(ref.shapes.names)
        assert ref.shapes.deltas.shape == (ARKIT_52, ref.mesh.n_vertices, 3)
        assert (ref.path / ref.manifest["shapes"]["licence"]).read_text().startswith("Anny, Copyright")
        assert "Apache" in (ref.path / ref.manifest["shapes"]["notice"]).read_text()
    jaw = human.shapes.deltas[human.shapes.names.index("jawOpen")]
    chin = human.feature_points["chin"]
    near_chin = np.linalg.norm(human.mesh.vertices - chin, axis=1).argmin()
    assert jaw[near_chin, 1] < -0.05  # the chin goes down (decimetres)


def test_deformation_transfer_follows_a_remeshed_scaled_rotated_widened_target(human):
    skin, _ = human.mesh.submesh(human.mesh.part_mask(("skin",)))
    keep = np.unique(human.mesh.triangles[human.mesh.part_mask(("skin",))])
    shapes = ExpressionShapes(human.shapes.names, human.shapes.deltas[:, keep])
    v2, t2 = trimesh.remesh.subdivide(skin.vertices, skin.triangles)
    rot = trimesh.transformations.rotation_matrix(0.4, [0, 1, 0])[:3, :3]
    frame = rot @ np.diag([1.3, 1.0, 1.0]) * 2.0  # a wider face, in other units, turned
    target = v2 @ frame.T + 5.0
    hits = closest_points(skin, v2)
    centres = closest_points(skin, v2[t2].mean(axis=1))
    corners = skin.triangles[hits.triangles]
    truth = np.einsum("snkc,nk->snc", shapes.deltas[:, corners].astype(np.float64), hits.barycentric) @ frame.T
    deformed, timings = transfer_shapes(shapes, skin.vertices, skin.triangles, target, t2, hits, "deformation", centres)
    copied, _ = transfer_shapes(shapes, skin.vertices, skin.triangles, target, t2, hits, "copy")
    assert deformed.deltas.shape == (ARKIT_52, len(v2), 3) and deformed.deltas.dtype == np.float32
    assert _relative_error(deformed.deltas, truth).mean() < 0.01
    assert _relative_error(copied.deltas, truth).mean() < 1e-4  # exact correspondence: copy is exact
    assert timings["factorise"] > 0 and timings["solve"] > 0


def test_deformation_transfer_keeps_detail_a_noisy_correspondence_blurs(human):
    """Hits jittered along the surface: copying deltas carries the jitter's error, gradients
    carried from the same hits integrate to a smoother, closer shape."""
    skin, _ = human.mesh.submesh(human.mesh.part_mask(("skin",)))
    keep = np.unique(human.mesh.triangles[human.mesh.part_mask(("skin",))])
    shapes = ExpressionShapes(human.shapes.names, human.shapes.deltas[:, keep])
    rng = np.random.default_rng(0)
    edge = np.linalg.norm(np.diff(skin.vertices[skin.triangles[:, :2]], axis=1), axis=2).mean()
    noisy = skin.vertices + rng.normal(scale=0.5 * edge, size=skin.vertices.shape)
    hits = closest_points(skin, noisy)
    centres = closest_points(skin, noisy[skin.triangles].mean(axis=1))
    truth = shapes.deltas.astype(np.float64)
    dt, _ = transfer_shapes(
        shapes, skin.vertices, skin.triangles, skin.vertices, skin.triangles, hits, "deformation", centres
    )
    copy, _ = transfer_shapes(shapes, skin.vertices, skin.triangles, skin.vertices, skin.triangles, hits, "copy")
    assert _relative_error(dt.deltas, truth).mean() < _relative_error(copy.deltas, truth).mean()


def test_shape_choice_and_checks(human):
    assert parse_shape_choice("all") == "all" and parse_shape_choice("none") == "none"
    assert parse_shape_choice("jawOpen, eyeBlinkLeft") == ("jawOpen", "eyeBlinkLeft")
    assert RigOptions(shapes="jawOpen,eyeBlinkLeft").shapes == ("jawOpen", "eyeBlinkLeft")
    with pytest.raises(InputError, match="shape_method"):
        RigOptions(shape_method="magic")
    with pytest.raises(InputError, match="unknown shapes"):
        human.shapes.select(["jawOpen", "noSuchShape"])
    with pytest.raises(ValueError, match="unique"):
        ExpressionShapes(("a", "a"), np.zeros((2, 3, 3)))


def test_a_package_round_trips_its_shapes_and_states_how_they_were_made(human, tmp_path):
    d = save_reference(human, tmp_path / "pkg", extra={"shapes": dict(human.manifest["shapes"])})
    back = read_reference_package(d)
    assert back.shapes.names == human.shapes.names
    np.testing.assert_array_equal(back.shapes.deltas, human.shapes.deltas)
    assert back.manifest["shapes"]["method"] == "faceunits01"
    np.savez(d / "rig.npz", **{k: v for k, v in np.load(d / "rig.npz").items() if k != "shape_deltas"})
    with pytest.raises(InputError, match="shape"):
        read_reference_package(d)


def test_references_list_json_states_how_shapes_were_made(capsys):
    from facerig.cli.main import main

    assert main(["references", "list", "--json"]) == 0
    import json

    doc = json.loads(capsys.readouterr().out)
    by_name = {e["name"]: e for e in doc["references"]}
    assert by_name["human"]["shapes"]["count"] == ARKIT_52
    assert by_name["human"]["shapes"]["method"] == "faceunits01"
    assert "cartoon" in by_name["cartoon"]["shapes"]["method"]


def test_a_rig_carries_the_chosen_shapes_and_reports_them(human):
    import json

    from devkit.procedural import procedural_head
    from facerig import rig_face
    from facerig.io.schemas import schema_errors

    target, truth = procedural_head(4, "human", subdivisions=4)
    r = rig_face(target, human, resolution=160, shapes="jawOpen,eyeBlinkLeft")
    assert r.shapes.names == ("jawOpen", "eyeBlinkLeft") and r.shapes.deltas.shape == (2, target.n_vertices, 3)
    jaw = r.shapes.deltas[0]
    near_chin = np.linalg.norm(target.vertices - truth["chin"], axis=1).argmin()
    assert jaw[near_chin] @ np.array([0.0, 1.0, 0.0]) < 0  # the jaw opens downward on the target too
    rep = json.loads(json.dumps(r.report()))
    assert schema_errors(rep, "rig-report") == []
    assert rep["shapes"]["names"] == ["jawOpen", "eyeBlinkLeft"] and rep["shapes"]["method"] == "deformation"
    assert rep["options"]["shapes"] == ["jawOpen", "eyeBlinkLeft"]
    none = rig_face(target, human, resolution=160, shapes="none")
    assert none.shapes is None and none.report()["shapes"]["names"] == []


def test_a_vertex_carried_with_another_part_takes_its_neighbours_motion_and_an_edge_between_parts_stays():
    from facerig.mesh import mesh_edges
    from facerig.method.shapes import despiked

    grid = trimesh.creation.box(extents=[1, 1, 1]).subdivide().subdivide().subdivide()
    v, t = np.asarray(grid.vertices), np.asarray(grid.faces)
    edges = mesh_edges(t)[0]
    # the lower half moves down (a jaw), the upper half stays: a step between two parts
    deltas = np.where(v[:, 1:2] < 0.0, [0.0, -0.2, 0.0], 0.0).astype(np.float32)
    step = deltas.copy()
    assert despiked(deltas, edges, 1.7) == 0 and np.array_equal(deltas, step)
    # one vertex of the still half carried with the moving one, far from the step
    spike = int(np.argmin(np.linalg.norm(v - [0.0, 0.5, 0.5], axis=1)))
    deltas[spike] = [0.0, -0.2, 0.0]
    assert despiked(deltas, edges, 1.7) == 1
    assert np.array_equal(deltas, step)


def test_the_sparse_delta_copy_is_the_barycentric_interpolation(human):
    from facerig.method.shapes import delta_copy, delta_copy_f32, interpolate_at_hits

    rng = np.random.default_rng(3)
    mesh = human.mesh
    points = mesh.vertices[rng.choice(mesh.n_vertices, 500, replace=False)] + rng.normal(0, 1e-3, (500, 3))
    hits = closest_points(mesh, points)
    deltas = human.shapes.deltas[:4]
    frame = np.diag([1.1, 0.9, 1.0])
    direct = interpolate_at_hits(deltas.astype(np.float64), mesh.triangles, hits) @ frame.T
    assert np.allclose(delta_copy(deltas, mesh.triangles, hits, frame), direct, rtol=0, atol=1e-12)
    assert np.allclose(delta_copy_f32(deltas, mesh.triangles, hits, frame), direct, rtol=0, atol=1e-6)


def _skin(human):
    skin, _ = human.mesh.submesh(human.mesh.part_mask(("skin",)))
    keep = np.unique(human.mesh.triangles[human.mesh.part_mask(("skin",))])
    return skin, ExpressionShapes(human.shapes.names, human.shapes.deltas[:, keep])


@pytest.mark.parametrize("centred", [True, False])
def test_the_right_hand_sides_as_one_product_are_the_per_triangle_gradients(human, centred):
    """The gradient term made for every shape by one sparse product with the reference
    triangles' Jacobians equals the per-target-triangle construction (each triangle's carried
    Jacobian, projected onto its plane, through ``G^T M_T``)."""
    from facerig.method.shapes import PoissonSolver, deformation_gradients, delta_copy, transferred_deltas

    skin, shapes = _skin(human)
    shapes = shapes.select(shapes.names[:6])
    v2, t2 = trimesh.remesh.subdivide(skin.vertices, skin.triangles)
    frame = np.diag([1.3, 1.0, 0.9]) * 2.0
    target = v2 @ frame.T
    hits = closest_points(skin, v2)
    centres = closest_points(skin, v2[t2].mean(axis=1)) if centred else None
    found, _ = transferred_deltas(shapes, skin.vertices, skin.triangles, target, t2, hits, "deformation", centres)
    q = deformation_gradients(skin.vertices.astype(np.float64), skin.triangles, shapes.deltas.astype(np.float64))
    jac = frame[None, None] @ (q - np.eye(3)) @ np.linalg.inv(frame)[None, None]
    jac = jac[:, centres.triangles] if centred else jac[:, hits.triangles[t2]].mean(axis=2)
    copy = delta_copy(shapes.deltas, skin.triangles, hits, frame)
    solver = PoissonSolver.build(target, t2)
    # per target triangle: (G d)_t is the transpose of d's Jacobian in the triangle's plane
    p = target[t2]
    n = np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0])
    n /= np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-30)
    proj = np.eye(3)[None] - n[:, :, None] * n[:, None, :]
    n_shapes, n_tri = jac.shape[:2]
    b = proj @ np.swapaxes(jac, 2, 3).transpose(1, 2, 0, 3).reshape(n_tri, 3, 3 * n_shapes)
    b *= solver.areas[:, None, None]
    rhs = solver.grad.T @ b.reshape(3 * n_tri, 3 * n_shapes)
    rhs += (solver.pull[:, None, None] * np.moveaxis(copy, 0, 1)).reshape(-1, 3 * n_shapes)
    expected = np.moveaxis(solver.solve_columns(rhs).reshape(-1, n_shapes, 3), 1, 0)
    assert np.abs(found - expected).max() <= 1e-10 * np.abs(expected).max()


def test_the_shapes_cholesky_solves_every_column_as_a_direct_solve_does():
    """The supernodal factorisation's blocks of right-hand sides (more columns than one block,
    and a last block shorter than the rest) give the sparse direct solve's answers."""
    import scipy.sparse as sp
    import scipy.sparse.linalg as spla

    from facerig.method.shapes import SOLVE_COLUMNS, PoissonSolver, cholesky_columns

    mesh = trimesh.creation.icosphere(subdivisions=3)
    solver = PoissonSolver.build(mesh.vertices, mesh.faces)
    lap = solver.grad.T @ sp.diags(np.repeat(solver.areas, 3)) @ solver.grad
    matrix = (lap + sp.diags(solver.pull)).tocsc()
    rhs = np.random.default_rng(3).standard_normal((len(mesh.vertices), 2 * SOLVE_COLUMNS + 5))
    expected = spla.spsolve(matrix, rhs)
    for solve in (cholesky_columns(matrix), solver.solve_columns):
        found = solve(rhs)
        assert found.shape == rhs.shape
        assert np.abs(found - expected).max() <= 1e-9 * np.abs(expected).max()
