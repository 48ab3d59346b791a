"""The pose is found from the geometry: any rotation, refined continuously, reported."""

import numpy as np
import pytest

from devkit.corpus import LabelledFace, posed, random_rotation
from devkit.procedural import procedural_head, procedural_reference
from facerig import rig_face
from facerig.conventions import FP_NAMES
from facerig.errors import InputError
from facerig.mesh import FaceMesh
from facerig.method.convention import authored_frame
from facerig.method.orient import frame_rotation, orientation, rotation_angle, rotation_orientation
from facerig.method.pose import (
    CHEAP_RESOLUTION,
    IN_PLANE_STEP_DEG,
    SymmetryPlane,
    plane_frames,
    plane_grid,
    similarity_rotation,
    snap_to_axes,
    surface_samples_normals,
    symmetry_plane,
)
from facerig.references.cache import reference_depth


@pytest.fixture(scope="module")
def reference():
    return procedural_reference(None, "human", subdivisions=5)


@pytest.fixture(scope="module")
def head():
    return procedural_head(4, "human", subdivisions=5)


def _turned(mesh: FaceMesh, truth: dict, r: np.ndarray, t):
    moved = FaceMesh(mesh.vertices @ r.T + t, mesh.triangles, mesh.part_of_triangle, mesh.part_names)
    return moved, {k: np.asarray(v) @ r.T + t for k, v in truth.items()}


def _mean_error(result, truth, diagonal):
    return float(np.mean([np.linalg.norm(result.feature_points[n] - truth[n]) for n in FP_NAMES]) / diagonal)


def test_symmetry_plane_of_a_turned_head_is_its_left_right_axis(head):
    mesh, _ = head
    r = random_rotation(np.random.default_rng(3))
    turned, _ = _turned(mesh, {}, r, [5.0, -2.0, 1.0])
    plane = symmetry_plane(turned)
    assert np.degrees(np.arccos(min(1.0, abs(float(plane.normal @ r[:, 0]))))) < 2.0
    assert plane.residual < 0.01


def test_the_global_plane_search_finds_a_turned_cartoons_plane_near_the_true_one():
    # mirror ICP from the principal and file axes alone ends 89 degrees off on this one
    mesh, truth = procedural_head(201, "cartoon", subdivisions=5)
    face = posed(LabelledFace("procedural_cartoon", "c", mesh, truth), 2501)
    true_normal = face.rotation[0]
    cloud, normals = surface_samples_normals(face.mesh, 4000)
    from scipy.spatial import cKDTree

    (grid_normal, _), *_ = plane_grid(cloud, normals, cKDTree(cloud))
    assert np.degrees(np.arccos(min(1.0, abs(float(grid_normal @ true_normal))))) < 6.0


def test_a_round_heads_plane_is_found_where_mirror_icp_runs_away_from_it():
    # a cartoon skull as wide as it is deep (principal spreads 1.008 apart): mirror ICP from
    # the principal axes ended 89.7 degrees off (its top-bottom plane), from 5 degrees off its
    # plane 8 degrees off; its round plane searched and descended directly, 1.2 degrees off
    from facerig.method.pose import ROUND_SPREAD, principal_axes, round_starts, surface_samples

    mesh, truth = procedural_head(3, "cartoon", subdivisions=5)
    face = posed(LabelledFace("procedural_cartoon", "c", mesh, truth), 503)
    cloud = surface_samples(face.mesh, 4000)
    assert len(round_starts(cloud, principal_axes(cloud))) == round(180.0 / 15.0) - 1
    plane = symmetry_plane(face.mesh)
    assert np.degrees(np.arccos(min(1.0, abs(float(plane.normal @ face.rotation[0]))))) < 3.0
    # a head of distinct spreads (the procedural human of the fixture) gets no further starts
    human, _ = procedural_head(4, "human", subdivisions=3)
    q = surface_samples(human, 4000)
    spread = np.sqrt(np.sum(((q - q.mean(axis=0)) @ principal_axes(q).T) ** 2, axis=0))
    assert spread[0] > ROUND_SPREAD * spread[1] and spread[1] > ROUND_SPREAD * spread[2]
    assert round_starts(q, principal_axes(q)) == []


def test_candidate_frames_are_rotations_about_the_plane_normal_and_include_the_file_axes():
    frames = plane_frames(np.array([1.0, 0.0, 0.0]))
    assert len(frames) == 2 * round(360 / IN_PLANE_STEP_DEG)
    for f in frames:
        assert np.allclose(f @ f.T, np.eye(3), atol=1e-9) and np.linalg.det(f) > 0
        assert abs(abs(f[0, 0]) - 1.0) < 1e-9
    assert min(rotation_angle(f, np.eye(3)) for f in frames) < 1e-6
    assert min(rotation_angle(f, frame_rotation("-y", "+z")) for f in frames) < 1e-6


def test_similarity_rotation_recovers_a_rotation_despite_outliers():
    rng = np.random.default_rng(0)
    a = rng.standard_normal((40, 3))
    r = random_rotation(rng)
    b = 2.5 * a @ r.T + [1.0, 2.0, 3.0]
    b[:4] += rng.standard_normal((4, 3)) * 3.0
    assert rotation_angle(similarity_rotation(a, b), r) < 0.5


def test_frames_near_an_axis_frame_snap_to_it_and_others_stay():
    near = frame_rotation("-y", "+z") @ random_rotation(np.random.default_rng(1)).T
    assert not snap_to_axes(near)[1] or rotation_angle(near, frame_rotation("-y", "+z")) < 8
    tilt = np.array([[1, 0, 0], [0, np.cos(0.05), -np.sin(0.05)], [0, np.sin(0.05), np.cos(0.05)]])
    frame, snapped = snap_to_axes(tilt)
    assert snapped and np.allclose(frame, np.eye(3))
    tilt = np.array([[1, 0, 0], [0, np.cos(0.4), -np.sin(0.4)], [0, np.sin(0.4), np.cos(0.4)]])
    assert not snap_to_axes(tilt)[1]


def test_rotation_orientation_names_the_nearest_axes_and_refuses_non_rotations():
    o = rotation_orientation(frame_rotation("-y", "+z"))
    assert (o.facing, o.up) == ("-y", "+z")
    with pytest.raises(InputError):
        rotation_orientation(np.diag([1.0, 1.0, -1.0]))


def test_a_randomly_turned_head_is_rigged_in_its_own_coordinates(reference, head):
    mesh, truth = head
    frontal = rig_face(mesh, reference, resolution=256)
    r = random_rotation(np.random.default_rng(13))
    turned, truth_t = _turned(mesh, truth, r, [40.0, -7.0, 3.0])
    result = rig_face(turned, reference, resolution=256)
    assert result.pose.method == "auto"
    assert rotation_angle(result.rotation, r.T) < 8.0
    assert _mean_error(result, truth_t, turned.diagonal) < _mean_error(frontal, truth, mesh.diagonal) + 0.01
    report = result.report()
    assert report["pose"]["method"] == "auto" and len(report["pose"]["rotation"]) == 3
    assert np.allclose(np.array(report["pose"]["rotation"]), result.rotation)


def test_a_z_up_head_is_found_exactly_and_named_by_its_axes(reference, head):
    mesh, truth = head
    r = frame_rotation("-y", "+z").T  # the frontal head as a Z-up file has it
    turned, truth_t = _turned(mesh, truth, r, [0.0, 0.0, 0.0])
    result = rig_face(turned, reference, resolution=256)
    assert result.pose.method == "auto-axis" and (result.facing, result.up) == ("-y", "+z")
    assert np.allclose(result.rotation, frame_rotation("-y", "+z"))
    assert _mean_error(result, truth_t, turned.diagonal) < 0.02


def test_a_head_upside_down_in_its_file_is_written_as_the_file_has_it(reference, head, tmp_path):
    import pygltflib
    from pxr import Usd, UsdGeom

    from facerig.io.gltf import GltfAsset
    from facerig.outputs.export import export_rig

    mesh, _ = head
    turned, _ = _turned(mesh, {}, np.diag([-1.0, -1.0, 1.0]), [0.0, 0.0, 0.0])  # facing +z, up -y
    result = rig_face(turned, reference, resolution=128, min_confidence=0)
    assert result.up not in ("+y", "+z") and result.file_up == "+y"
    glb, usd = tmp_path / "head.glb", tmp_path / "head.usda"
    export_rig(result, glb)
    export_rig(result, usd)
    doc = pygltflib.GLTF2().load(str(glb))
    mpu = doc.asset.extras["meters_per_unit_source"]
    node = next(n for n in doc.nodes if n.skin is not None)
    points = GltfAsset(doc, tmp_path).accessor(doc.meshes[node.mesh].primitives[0].attributes.POSITION)
    assert np.allclose(points / mpu, turned.vertices, atol=1e-4 * turned.diagonal)
    stage = Usd.Stage.Open(str(usd))
    assert UsdGeom.GetStageUpAxis(stage) == UsdGeom.Tokens.y
    mesh_prim = next(p for p in stage.Traverse() if p.IsA(UsdGeom.Mesh))
    assert np.allclose(
        np.array(UsdGeom.Mesh(mesh_prim).GetPointsAttr().Get()), turned.vertices, atol=1e-4 * turned.diagonal
    )


@pytest.fixture(scope="module")
def human():
    from facerig.references.registry import load_reference

    return load_reference("human")


def _pose_of(mesh, reference):
    from facerig.method.headpose import target_pose
    from facerig.options import RigOptions
    from facerig.pluginmanager import get_registry

    return target_pose(mesh, reference, RigOptions(), get_registry().descriptors())


@pytest.mark.parametrize("seed", [42, 8])
def test_a_small_procedural_head_is_found_on_its_face_against_the_built_in_human(human, seed):
    """A 5.7k-triangle procedural head: the built-in human's feature points are mostly convex,
    so a bare skull (the top or back of the head) must not outscore the face."""
    mesh, _ = procedural_head(seed, "human", subdivisions=4)
    pose = _pose_of(mesh, human)
    assert (pose.facing, pose.up, pose.method) == ("+z", "+y", "auto-axis")


@pytest.mark.parametrize("seed", [1])
def test_a_head_alone_exported_z_up_in_a_file_without_an_up_axis_is_seen_from_the_front(human, seed):
    """PLY, OBJ and STL declare no up axis (read as Y up): a head written Z up is then looked at
    from its crown in the declared frame, which refused this one as "no face found". It frames
    and registers clearly better in the Z-up convention's frame
    (:func:`facerig.method.convention.authored_frame`), while the same head upright keeps its
    file's frame."""
    mesh, _ = procedural_head(seed, "human", subdivisions=4)
    r = frame_rotation("-y", "+z").T
    turned = FaceMesh(mesh.vertices @ r.T, mesh.triangles, mesh.part_of_triangle, mesh.part_names)
    pose = _pose_of(turned, human)
    assert (pose.facing, pose.up) == ("-y", "+z")
    upright = _pose_of(mesh, human)
    assert (upright.facing, upright.up) == ("+z", "+y")


def test_authored_frame_keeps_a_shape_mirrored_across_another_axis_to_its_files_frame(human):
    """A teapot frames from above nearly as a face does; its mirror plane (across the spout and
    handle) is not the file's side-to-side one, so the Z-up convention is not tried for it."""
    mesh, _ = procedural_head(1, "human", subdivisions=4)
    r = frame_rotation("-y", "+z").T
    turned = FaceMesh(mesh.vertices @ r.T, mesh.triangles, mesh.part_of_triangle, mesh.part_names)
    calls = []

    def score(frames):
        calls.append(frames)
        return [(0.0 if np.allclose(frames[0], orientation(None, None, "Y").rotation) else 1.0, None, 0.1)]

    coarse = reference_depth(human, CHEAP_RESOLUTION, "face")
    across_x = SymmetryPlane(np.array([1.0, 0.0, 0.0]), 0.0, 0.01)
    across_y = SymmetryPlane(np.array([0.0, 1.0, 0.0]), 0.0, 0.01)
    z_up, y_up = orientation(None, None, "Z").rotation, orientation(None, None, "Y").rotation
    assert np.allclose(authored_frame(turned, "Y", None, across_x, coarse, score), z_up) and calls
    calls.clear()
    assert np.allclose(authored_frame(turned, "Y", None, across_y, coarse, score), y_up) and not calls
    assert np.allclose(authored_frame(turned, "Y", (0.0, 1.0, 0.0), across_x, coarse, score), y_up) and not calls


def test_authored_frame_takes_the_other_convention_where_the_files_frame_shows_no_face(human):
    """Framed no better (a snout fills the window seen from the crown as from the front), the
    other frame is still taken when the file's frame curves inwards almost nowhere and the
    other's as a face does, and it registers better; not when the file's frame shows a face."""
    mesh, _ = procedural_head(1, "human", subdivisions=4)
    coarse = reference_depth(human, CHEAP_RESOLUTION, "face")
    across_x = SymmetryPlane(np.array([1.0, 0.0, 0.0]), 0.0, 0.01)
    z_up, y_up = orientation(None, None, "Z").rotation, orientation(None, None, "Y").rotation

    def scores(own_concave, other_concave, gain=1.0):
        return lambda frames: [
            (0.0, None, own_concave) if np.allclose(frames[0], y_up) else (gain, None, other_concave)
        ]

    # upright: its own frame frames the face better than the Z-up convention's
    assert np.allclose(authored_frame(mesh, "Y", None, across_x, coarse, scores(0.002, 0.06)), z_up)
    assert np.allclose(authored_frame(mesh, "Y", None, across_x, coarse, scores(0.05, 0.06)), y_up)
    assert np.allclose(authored_frame(mesh, "Y", None, across_x, coarse, scores(0.002, 0.02)), y_up)
    assert np.allclose(authored_frame(mesh, "Y", None, across_x, coarse, scores(0.002, 0.06, 0.1)), y_up)


def test_authored_frame_wants_the_other_frame_framed_better_to_curve_inwards_as_a_face(human):
    """Framed better and registering better from below is not enough: an upright snouted
    creature frames 1.33 times better seen from below its snout, where its window curves
    inwards less than half as much as its face's; a head turned Z up curves inwards from the
    front 0.68 times as much as its crown's window or more."""
    mesh, _ = procedural_head(1, "human", subdivisions=4)
    r = frame_rotation("-y", "+z").T
    turned = FaceMesh(mesh.vertices @ r.T, mesh.triangles, mesh.part_of_triangle, mesh.part_names)
    coarse = reference_depth(human, CHEAP_RESOLUTION, "face")
    across_x = SymmetryPlane(np.array([1.0, 0.0, 0.0]), 0.0, 0.01)
    z_up, y_up = orientation(None, None, "Z").rotation, orientation(None, None, "Y").rotation

    def scores(own_concave, other_concave):
        return lambda frames: [(0.0, None, own_concave) if np.allclose(frames[0], y_up) else (1.0, None, other_concave)]

    assert np.allclose(authored_frame(turned, "Y", None, across_x, coarse, scores(0.063, 0.028)), y_up)
    assert np.allclose(authored_frame(turned, "Y", None, across_x, coarse, scores(0.2, 0.15)), z_up)


def test_an_upright_snouted_creature_keeps_its_files_frame(human):
    """The creature of the stylized corpus (seed 3) was taken as a Z-up export, seen from below
    its snout, and rigged 40 % of its diagonal off at confidence 0.78 (passed silently)."""
    from devkit.corpus import creature_labelled

    face = creature_labelled("creature_snout", 300)
    pose = _pose_of(face.mesh, human)
    assert (pose.facing, pose.up) == ("+z", "+y")


def _z_up_ply(face: FaceMesh, path) -> FaceMesh:
    """``face`` turned Z up (facing -y) and written as PLY, read back as a user's file is."""
    import trimesh

    from facerig import load_mesh

    r = frame_rotation("-y", "+z").T
    trimesh.Trimesh(face.vertices @ r.T, face.triangles, process=False).export(path)
    return load_mesh(path)


def test_a_caricature_exported_z_up_as_ply_is_seen_from_the_front_by_its_neck_cut(model, human, tmp_path):
    """An ICT caricature (stylized seed 0) written Z up as PLY frames no better from the front
    than from its crown and registers only 0.07 better there: it was seen from its crown. The
    cut under its neck points down in the Z-up convention
    (:func:`facerig.method.convention.neck_vote`)."""
    from devkit.corpus import ict_labelled

    face = ict_labelled(model, 0, 0, caricature=True).mesh
    pose = _pose_of(_z_up_ply(face, tmp_path / "z_up.ply"), human)
    assert (pose.facing, pose.up) == ("-y", "+z")
    assert (_pose_of(face, human).facing, _pose_of(face, human).up) == ("+z", "+y")


def test_the_neck_cut_votes_for_the_convention_it_points_down_in(human):
    """The neck vote reads the largest opening: a cut across the symmetry plane with the head
    above it; a face crop's rim (shallow), a mouth (the lips stand out of its plane), eye holes
    (off the plane) and a closed surface do not vote, and the rule is then the one before."""
    from dataclasses import replace

    from facerig.method.convention import NECK_VOTE, AuthoredEvidence, neck_vote, takes_other_convention
    from facerig.method.pose import largest_opening

    neck = AuthoredEvidence("Y", 1.0, opening_normal=(0.0, -0.9, -0.42), opening_depth=2.0, opening_beyond=0.0)
    neck = replace(neck, opening_across=0.0, own_score=0.5, other_score=0.45, own_concave=0.2, other_concave=0.2)
    turned = replace(neck, opening_normal=(0.0, 0.42, -0.9))
    assert neck_vote(neck) < -NECK_VOTE and neck_vote(turned) > NECK_VOTE
    assert not takes_other_convention(neck) and takes_other_convention(turned)
    assert not takes_other_convention(replace(turned, other_score=0.3))  # registers clearly worse
    for no_neck in (
        replace(turned, opening_depth=0.5),
        replace(turned, opening_beyond=0.2),
        replace(turned, opening_across=0.5),
        replace(turned, opening_normal=None),
        replace(turned, opening_normal=(0.2, 0.51, 0.84)),  # up and forward: down in neither convention
    ):
        assert np.isnan(neck_vote(no_neck)) and not takes_other_convention(no_neck)
    # the procedural heads are closed but for their eyes and mouth (seed 0's mouth, its largest
    # opening, points down under the lip)
    r = frame_rotation("-y", "+z").T
    for seed in (0, 1):
        mesh, _ = procedural_head(seed, "human", subdivisions=4)
        for m in (mesh, FaceMesh(mesh.vertices @ r.T, mesh.triangles)):
            o = largest_opening(m)
            e = replace(neck, opening_normal=tuple(o.normal), opening_depth=o.depth, opening_beyond=o.beyond)
            plane = symmetry_plane(m)
            assert np.isnan(neck_vote(replace(e, opening_across=abs(float(o.normal @ plane.normal)))))
    sphere = FaceMesh(*_icosphere())
    assert largest_opening(sphere) is None


def _icosphere():
    import trimesh

    s = trimesh.creation.icosphere(subdivisions=2)
    return np.asarray(s.vertices), np.asarray(s.faces)


def test_a_head_turned_40_degrees_from_its_file_axes_is_found_and_not_taken_as_them(reference, head):
    """The file's frame keeps its prior over the frames turned away from it, not over a frame
    looking at the same side of the head that registers much better."""
    mesh, _ = head
    t = np.radians(40.0)
    r = np.array([[np.cos(t), 0.0, np.sin(t)], [0.0, 1.0, 0.0], [-np.sin(t), 0.0, np.cos(t)]])
    pose = _pose_of(FaceMesh(mesh.vertices @ r.T, mesh.triangles), reference)
    assert pose.method == "auto"
    assert rotation_angle(pose.rotation, r.T) < 3.0


def test_a_turned_head_whose_file_axes_show_the_back_of_it_is_not_kept_in_them():
    """The file's frame loses its prior to a distinct frame that frames and registers the face
    far better (a procedural head turned at random, its file axes 151 degrees off the face's)."""
    from devkit.corpus import LabelledFace, posed

    mesh, truth = procedural_head(100, "human", subdivisions=5)
    turned = posed(LabelledFace("procedural_human", "p", mesh, truth), 1500)
    pose = _pose_of(turned.mesh, procedural_reference(None, "human"))
    assert pose.method == "auto"
    assert rotation_angle(pose.rotation, turned.rotation) < 5.0


def test_the_declared_frame_yields_to_a_frame_that_frames_a_face_far_better_and_registers_better():
    """Measured cheap and registered scores: an ICT head turned at random (its declared frame 38
    degrees off the face's), the teapot-like non-face (no view of it frames like a face), a
    small procedural head whose right declared frame registers worse than a turned one."""
    from facerig.method.pose import declared_outdone

    declared, turned = np.eye(3), frame_rotation("+z", "+y") @ random_rotation(np.random.default_rng(5))
    assert declared_outdone([declared, turned], [0.054, 0.0251], [0.283, 0.701])
    assert not declared_outdone([declared, turned], [0.119, 0.0476], [0.040, 0.385])
    assert not declared_outdone([declared, turned], [0.030, 0.025], [0.30, 0.60])
    # a frontal cartoon: its back of the head and a frame 35 degrees off both frame like a face
    t = np.radians(35.0)
    off = np.array([[np.cos(t), 0.0, np.sin(t)], [0.0, 1.0, 0.0], [-np.sin(t), 0.0, np.cos(t)]])
    back = frame_rotation("-z", "+y")
    assert declared_outdone([declared, off], [0.0593, 0.0277], [0.293, 0.574])
    assert not declared_outdone([declared, back, off], [0.0593, 0.0267, 0.0277], [0.293, 0.531, 0.574])


def test_an_ict_head_turned_at_random_near_its_file_axes_is_found(model):
    """Its declared frame, 38 degrees off the face's, had kept its prior over a frame 1.5 degrees
    off that framed twice better and registered 0.42 better."""
    from devkit.corpus import ict_labelled, posed
    from devkit.datasets import ict_reference

    turned = posed(ict_labelled(model, 0, 4), 4)
    pose = _pose_of(turned.mesh, ict_reference(model, "face"))
    assert pose.method == "auto" and rotation_angle(pose.rotation, turned.rotation) < 5.0


def test_the_declared_frame_has_a_prior_only_when_the_symmetry_plane_is_one_of_the_files():
    from facerig.method.pose import ALIGNED_PLANE_DEG, SymmetryPlane, plane_aligned

    def plane(deg):
        t = np.radians(deg)
        return SymmetryPlane(np.array([np.cos(t), np.sin(t), 0.0]), 0.0, 0.01)

    assert plane_aligned(plane(0.0)) and plane_aligned(plane(ALIGNED_PLANE_DEG - 1.0))
    assert plane_aligned(SymmetryPlane(np.array([0.0, 0.0, -1.0]), 0.0, 0.01))
    assert not plane_aligned(plane(ALIGNED_PLANE_DEG + 1.0)) and not plane_aligned(plane(45.0))


def test_an_ict_head_turned_at_random_is_not_held_in_its_arbitrary_file_frame(model, human):
    """Stylized seed 2's ICT head turned at random: its declared frame (the symmetry plane far
    from every file axis) had been kept by its prior, 162.6 degrees off the face's."""
    from devkit.corpus import ict_labelled, posed

    turned = posed(ict_labelled(model, 2, 0), 2000)
    pose = _pose_of(turned.mesh, human)
    assert pose.method == "auto" and rotation_angle(pose.rotation, turned.rotation) < 10.0


@pytest.mark.parametrize(("facing", "seed"), [("+x", 1), ("-x", 1), ("-z", 1)])
def test_a_head_alone_turned_about_its_up_in_its_file_is_found_facing_that_way(human, facing, seed):
    """A head exported by a tool whose forward is not +z faces +x, -x or -z in a file that says
    nothing of it: its symmetry plane lies on a file axis as an upright head's does, and the
    file's frame, kept by its prior, looked at the side or the back of the head (igea.ply and
    ogre_head.obj turned so were refused). The face's own axis-aligned frame is found
    (:func:`facerig.method.pose.turned_about_up`, :func:`facerig.method.convention.facing_back`)."""
    mesh, _ = procedural_head(seed, "human", subdivisions=4)
    r = frame_rotation(facing, "+y").T
    turned = FaceMesh(mesh.vertices @ r.T, mesh.triangles, mesh.part_of_triangle, mesh.part_names)
    pose = _pose_of(turned, human)
    assert (pose.facing, pose.up, pose.method) == (facing, "+y", "auto-axis")


def test_turned_about_up_gives_the_two_frames_across_the_plane_that_keep_the_files_up():
    from facerig.method.orient import rotation_angle
    from facerig.method.pose import SymmetryPlane, turned_about_up

    def plane(normal):
        return SymmetryPlane(np.asarray(normal, dtype=np.float64), 0.0, 0.01)

    file_frame = np.eye(3)
    frames = turned_about_up(file_frame, [plane([0.02, 0.0, 0.9998])])  # a head facing +x or -x
    assert len(frames) == 2
    for f in frames:
        assert np.allclose(f @ f.T, np.eye(3)) and np.isclose(np.linalg.det(f), 1.0)
        assert np.allclose(f[1], [0, 1, 0]) and np.allclose(abs(f[0] @ [0, 0, 1]), 1.0)
    assert sorted(tuple(np.round(f[2])) for f in frames) == [(-1.0, 0.0, 0.0), (1.0, 0.0, 0.0)]
    assert rotation_angle(frames[0], frames[1]) == pytest.approx(180.0)
    # the plane across the file frame's own side axis (upright, or facing -z), a plane on no
    # file axis (turned at random), a plane across the up (lying on its side): none
    assert turned_about_up(file_frame, [plane([1.0, 0.0, 0.0])]) == []
    assert turned_about_up(file_frame, [plane([0.7071, 0.0, 0.7071])]) == []
    assert turned_about_up(file_frame, [plane([0.0, 1.0, 0.0])]) == []


def test_facing_back_takes_the_twin_only_where_it_registers_clearly_better_across_the_plane():
    from facerig.method.convention import BACK_GAIN, facing_back
    from facerig.method.pose import SymmetryPlane

    across = SymmetryPlane(np.array([1.0, 0.0, 0.0]), 0.0, 0.01)
    elsewhere = SymmetryPlane(np.array([0.0, 0.0, 1.0]), 0.0, 0.01)
    twin = np.diag([-1.0, 1.0, -1.0])

    def scores(own, other):
        return lambda rotations: [(own if np.allclose(r, np.eye(3)) else other, None, 0.1) for r in rotations]

    assert np.allclose(facing_back(np.eye(3), across, scores(0.27, 0.27 + BACK_GAIN + 0.01)), twin)
    assert np.allclose(facing_back(np.eye(3), across, scores(0.29, 0.295)), np.eye(3))  # too close to call
    assert np.allclose(facing_back(np.eye(3), across, scores(-np.inf, 0.3)), twin)  # the back registers nothing
    assert np.allclose(facing_back(np.eye(3), across, scores(0.3, -np.inf)), np.eye(3))
    assert np.allclose(facing_back(np.eye(3), elsewhere, scores(0.0, 1.0)), np.eye(3))  # turned 90: not its case


@pytest.mark.parametrize("kind", ["human", "cartoon"])
def test_a_heads_profile_says_which_side_is_its_face(kind):
    """The midline profile of a face (nose, lips, chin) stands out more than the back of its
    skull (:func:`facerig.method.convention.shape_facing`): positive seen from the front,
    negative from the back, by :data:`PROFILE_RATIO` or more."""
    from facerig.method.convention import PROFILE_RATIO, shape_facing

    mesh, _ = procedural_head(3, kind, subdivisions=4)
    cue = shape_facing(mesh, np.eye(3))
    assert cue >= np.log(PROFILE_RATIO), cue
    assert shape_facing(mesh, np.diag([-1.0, 1.0, -1.0])) == pytest.approx(-cue)


def test_facing_back_with_the_shape_cue_needs_the_file_frame_to_register_clearly_better():
    """A head whose face is its twin's side by its profile is turned round unless the file's
    frame registers :data:`BACK_GAIN` better; whose face is the file frame's, as before."""
    from facerig.method.convention import BACK_GAIN, facing_back
    from facerig.method.pose import SymmetryPlane

    mesh, _ = procedural_head(3, "human", subdivisions=4)
    across = SymmetryPlane(np.array([1.0, 0.0, 0.0]), 0.0, 0.01)
    twin = np.diag([-1.0, 1.0, -1.0])
    back = FaceMesh(mesh.vertices @ twin.T, mesh.triangles)  # facing -z in its file

    def scores(own, other):
        return lambda rotations: [(own if np.allclose(r, np.eye(3)) else other, None, 0.1) for r in rotations]

    assert np.allclose(facing_back(np.eye(3), across, scores(0.30, 0.35), back), twin)  # under BACK_GAIN, shape says
    assert np.allclose(facing_back(np.eye(3), across, scores(0.30, 0.35), mesh), np.eye(3))
    assert np.allclose(facing_back(np.eye(3), across, scores(0.30 + BACK_GAIN + 0.01, 0.30), back), np.eye(3))


def test_a_file_frame_on_the_back_of_a_face_is_not_taken_for_a_z_up_export(human):
    """A head facing -z in its file shows its file's frame the smooth back of its skull (curving
    inwards nowhere) and the Z-up convention's frame a view from below that curves inwards
    more: it was taken for a Z-up export, and the facing test then read a view from below (the
    procedural ogre of ``benchmarks/turned.py`` seed 2 turned 180 degrees). When its shape says
    the face lies on the twin of the file's frame, and the twin registers at least as well as
    the other convention's frame, the file's convention stays and the twin is taken."""
    from dataclasses import replace

    from facerig.method.convention import AuthoredEvidence, file_frame, takes_other_convention

    seen = AuthoredEvidence("Y", 1.0, 0.095, 0.061, -0.72, 0.0, -0.02, 0.025)
    assert takes_other_convention(seen)
    assert not takes_other_convention(replace(seen, file_facing=-1, twin_score=0.13))
    assert takes_other_convention(replace(seen, file_facing=-1, twin_score=-0.1))  # below registers better
    assert takes_other_convention(replace(seen, file_facing=1, twin_score=0.13))  # the shape says its file's

    mesh, _ = procedural_head(3, "human", subdivisions=4)
    twin = np.diag([-1.0, 1.0, -1.0])
    back = FaceMesh(mesh.vertices @ twin.T, mesh.triangles)  # facing -z in its file
    coarse = reference_depth(human, CHEAP_RESOLUTION, "face")
    across_x = SymmetryPlane(np.array([1.0, 0.0, 0.0]), 0.0, 0.01)
    z_up, y_up = orientation(None, None, "Z").rotation, orientation(None, None, "Y").rotation

    def scores(twin_score):
        table = [(y_up, (-0.7, None, 0.0)), (z_up, (0.0, None, 0.05)), (twin, (twin_score, None, 0.15))]
        return lambda frames: [next(v for r, v in table if np.allclose(r, f)) for f in frames]

    assert np.allclose(authored_frame(back, "Y", None, across_x, coarse, scores(0.13)), y_up)
    assert np.allclose(file_frame(back, "Y", across_x, coarse, scores(0.13)), twin)
    assert np.allclose(authored_frame(back, "Y", None, across_x, coarse, scores(-0.1)), z_up)


def test_a_head_alone_turned_about_its_up_takes_the_side_its_shape_says_is_its_face():
    """A head facing +x in its file: of the two frames that see its face and its back, the one
    its profile says is the face is taken unless the other registers :data:`BACK_GAIN` better
    (seed 2's ICT caricature turned 90 degrees: its back registers 0.10 better)."""
    from facerig.method.convention import BACK_GAIN, facing_back

    mesh, _ = procedural_head(3, "human", subdivisions=4)
    r = frame_rotation("+x", "+y").T
    turned = FaceMesh(mesh.vertices @ r.T, mesh.triangles)
    along_z = SymmetryPlane(np.array([0.0, 0.0, 1.0]), 0.0, 0.01)
    face = frame_rotation("+x", "+y")

    def scores(face_score, back_score):
        return lambda frames: [(face_score if np.allclose(f, face) else back_score, None, 0.1) for f in frames]

    assert np.allclose(facing_back(np.eye(3), along_z, scores(0.15, 0.25), turned), face)
    back = np.diag([-1.0, 1.0, -1.0]) @ face
    assert np.allclose(facing_back(np.eye(3), along_z, scores(0.15, 0.16 + BACK_GAIN), turned), back)
    assert np.allclose(facing_back(np.eye(3), along_z, scores(0.15, 0.25)), np.eye(3))  # no shape: the search decides
