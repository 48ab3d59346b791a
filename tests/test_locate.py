"""The head is found on a whole character and in a scene; the rest keeps the root joint."""

from dataclasses import replace

import numpy as np
import pytest

from devkit.clients import shared_file
from devkit.corpus import LabelledFace, creature_labelled, in_scene, on_body
from devkit.procedural import procedural_head, procedural_reference
from facerig import rig_face
from facerig.conventions import FP_NAMES
from facerig.mesh import FaceMesh
from facerig.method.depth import canonical_mesh, frame_candidates, is_tip
from facerig.method.load import load_mesh
from facerig.method.locate import locate_head, neck_row, shoulder_row
from facerig.method.orient import orientation
from facerig.outputs.preview import head_frame, thumbnail


@pytest.fixture(scope="module")
def reference():
    return procedural_reference(None, "human", subdivisions=5)


@pytest.fixture(scope="module")
def head():
    mesh, truth = procedural_head(2, "human", subdivisions=5)
    return LabelledFace("procedural_human", "head", mesh, truth)


def test_neck_is_the_narrow_row_between_skull_and_shoulders():
    skull = [6, 12, 16, 18, 19, 19, 18, 16, 13]
    assert neck_row(np.array(skull + [11, 10, 11, 20, 34, 40, 40], float)) == 10
    # a muscular neck as wide as the skull still has shoulders right under it
    assert neck_row(np.array([8, 14, 18, 20, 20, 20, 20, 21, 26, 35, 40, 42], float)) is not None
    # a head alone (no shoulders), or legs (the run through the axis breaks)
    assert neck_row(np.array(skull + [10, 8, 6], float)) is None
    assert neck_row(np.array([0, 0, 9, 9, 9, 9, 9, 9], float)) is None


def test_a_skull_that_stops_widening_within_a_cell_has_a_neck():
    """A head sunk between its shoulders (the ogre-like creature on the hunched body): the
    skull widens by a cell every few rows down to where the trapezius joins it, no row
    narrower than one above (main: no neck, the whole body rigged as the head)."""
    widths = [6, 8, 10, 11, 12, 13, 13, 14, 14, 14, 15, 19, 22, 24, 27, 31, 34, 79, 121, 157, 160, 161, 35]
    assert neck_row(np.array(widths, float)) == 8  # the middle of the skull's last rows, 14 wide
    # a surface that keeps widening a cell a row has no neck
    assert neck_row(np.array(list(range(6, 20)) + [40, 60, 80], float)) is None


def test_the_shoulders_are_the_first_row_twice_as_wide_as_the_skull():
    skull = [6, 12, 16, 18, 19, 19, 18, 16, 13]
    widths = np.array(skull + [11, 10, 11, 20, 34, 40, 40], float)
    assert shoulder_row(widths, neck_row(widths)) == 14
    assert shoulder_row(np.array(skull + [10, 9, 0, 40], float), 10) is None  # the run broke first


def test_a_ridge_is_no_nose_tip():
    dome = np.add.outer(np.arange(-8.0, 9.0) ** 2, np.arange(-8.0, 9.0) ** 2) / 200.0
    assert is_tip(dome, 8, 8, 2)
    assert not is_tip(np.tile(dome[8], (17, 1)), 8, 8, 2)  # level along a cylinder's front
    assert not is_tip(np.tile(dome[:, [8]], (1, 17)), 8, 8, 2)  # a horizontal one
    assert is_tip(np.zeros((17, 17)), 8, 8, 2)  # a plateau is left to the registration


@pytest.fixture(scope="module")
def ogre():
    """A creature with a long nose (it reaches out of the head's cylinder round its axis)."""
    return creature_labelled("creature_ogre", 0)


def test_the_head_on_an_upright_body_is_cut_at_the_shoulders_with_its_nose(ogre):
    body = on_body(ogre)
    region = locate_head(body.mesh)
    n = ogre.mesh.n_triangles
    assert region.triangles[:n].all()  # the nose tip too (main: 46 of its triangles left out)
    for name in ("arm_l", "arm_r", "torso"):  # main: the arms' roots and the chest's top
        part = body.mesh.part_of_triangle == body.mesh.part_names.index(name)
        assert not (part & region.triangles).any(), name


def test_no_nose_is_looked_for_on_the_neck_under_a_head(ogre):
    """The neck's front is a ridge, level along the neck, and its open end (where the head was
    cut from the body) rises to the outline: neither is a nose tip, and a window round either
    registers with a low residual (it shows little but background)."""
    body = on_body(ogre)
    orient = orientation("+z", "+y", "Y")
    mesh_c = canonical_mesh(locate_head(body.mesh).mesh(body.mesh), orient)
    noses = [fr.nose_xy[1] for fr in frame_candidates(mesh_c, orient, 128, 3, ridges=False) if fr.method == "face"]
    chin = ogre.truth["chin"][1]
    assert noses and min(noses) > chin, noses  # main: two on the neck, 0.9 and 1.3 head heights down


@pytest.mark.parametrize("kind", ["cartoon", "creature_ogre"])
def test_a_stylized_head_on_an_upright_body_is_rigged_on_its_face(reference, kind):
    if kind == "cartoon":
        mesh, truth = procedural_head(0, "cartoon", subdivisions=5)
        face = LabelledFace(kind, kind, mesh, truth)
    else:
        face = creature_labelled(kind, 0)
    result = rig_face(on_body(face).mesh, reference, resolution=128, min_confidence=0.0, shapes="none")
    d = face.mesh.diagonal
    err = {n: np.linalg.norm(result.feature_points[n] - face.truth[n]) / d for n in FP_NAMES}
    # main: the face framed on the neck, every point 30 to 50 % of the diagonal off
    assert err["nose_tip"] < 0.04 and err["lip_upper"] < 0.04, err
    assert max(err[n] for n in ("eye_inner_r", "eye_inner_l", "eye_outer_r", "eye_outer_l")) < 0.1, err
    assert np.mean(list(err.values())) < 0.08, err


def test_a_head_on_an_upright_body_is_not_framed_bowed():
    """The monkey-like creature's face sits low on an egg-shaped skull: at 512 px a frame bowed
    52.5 degrees from the body's up scored best (main: 15 % of the diagonal off, its eyes on
    its brow, confidence 0.66); a head on a body is bowed at most ``MAX_UP_DEG``, 45 degrees."""
    from facerig import load_reference

    face = creature_labelled("creature_monkey", 0)
    human = load_reference("human")
    result = rig_face(on_body(face).mesh, human, resolution=512, min_confidence=0.0, shapes="none")
    d = face.mesh.diagonal
    err = [np.linalg.norm(result.feature_points[n] - face.truth[n]) / d for n in FP_NAMES]
    assert np.mean(err) < 0.06, np.mean(err)


@pytest.mark.parametrize("hunched", [False, True])
def test_a_character_facing_away_in_its_file_is_rigged_on_its_face(reference, head, hunched):
    """A whole character exported facing -z (turned 180 degrees about its up) has its symmetry
    plane on the file's x axis as an upright one does; its body (a hunched one leans its head
    forward) or its head's profile says which way it faces
    (:func:`facerig.method.convention.body_facing`): it was kept in the file's frame, seen from
    the back of its head."""
    from facerig.method.convention import BODY_FORWARD, body_forward

    body = on_body(head, hunched=hunched)
    turn = np.diag([-1.0, 1.0, -1.0])
    turned = replace(body.mesh, vertices=body.mesh.vertices @ turn.T, normals=None)
    region = locate_head(turned)
    lean = body_forward(turned, region.triangles, np.eye(3))
    assert lean == pytest.approx(-body_forward(body.mesh, locate_head(body.mesh).triangles, np.eye(3)), abs=1e-6)
    # leaning forward, the hunched body says it; the upright one leaves it to the head's profile
    assert lean <= -BODY_FORWARD if hunched else abs(lean) < BODY_FORWARD
    result = rig_face(turned, reference, resolution=256, min_confidence=0.0, shapes="none")
    d = head.mesh.diagonal
    err = [np.linalg.norm(result.feature_points[n] - head.truth[n] * [-1, 1, -1]) / d for n in FP_NAMES]
    assert np.mean(err) < 0.08, np.mean(err)


@pytest.mark.parametrize("hunched", [False, True])
def test_a_character_turned_about_its_up_is_given_the_side_its_body_or_head_says_is_its_face(head, hunched):
    """A whole character facing +x in its file has its plane along the file frame's view: of the
    two frames that see its face and its back (:func:`facerig.method.pose.turned_about_up`),
    the one its body or its head's profile says is the face
    (:func:`facerig.method.convention.body_facing`); the registration alone took the back of
    the head on the upright body (refused, "no face found")."""
    from facerig.method.convention import body_facing
    from facerig.method.orient import frame_rotation
    from facerig.method.pose import SymmetryPlane

    body = on_body(head, hunched=hunched)
    along_z = SymmetryPlane(np.array([0.0, 0.0, 1.0]), 0.0, 0.01)
    for facing in ("+x", "-x"):
        r = frame_rotation(facing, "+y")
        turned = replace(body.mesh, vertices=body.mesh.vertices @ r, normals=None)
        region = locate_head(turned)
        frame = body_facing(np.eye(3), along_z, turned, region.triangles, region.mesh(turned))
        assert np.allclose(frame, r), facing


def test_a_head_alone_is_rigged_whole(head):
    region = locate_head(head.mesh)
    assert region.method == "whole" and region.is_whole


def test_the_head_on_a_body_is_found_and_rigged_the_rest_keeps_the_root(reference, head):
    body = on_body(head)
    region = locate_head(body.mesh)
    assert region.method == "silhouette"
    n_head = head.mesh.n_triangles
    found = region.triangles
    assert found[:n_head].mean() > 0.9  # the head's own triangles (they come first)
    assert found[n_head:].mean() < 0.2  # hardly any of the body (the neck under the jaw)


def test_the_head_on_a_body_is_rigged_on_its_face_and_the_rest_keeps_the_root(reference, head):
    body = on_body(head)
    result = rig_face(body.mesh, reference, resolution=256, min_confidence=0.0)
    lo, hi = head.mesh.bounds
    neck = hi[1] - 1.5 * (hi[1] - lo[1])
    # every feature point on the head (or the top of its neck), none on the body
    assert all(neck < result.feature_points[n][1] < hi[1] + 1e-6 for n in FP_NAMES)
    weights = result.weights.tocsr()
    feet = np.argsort(body.mesh.vertices[:, 1])[:50]
    assert np.allclose(weights[feet].toarray()[:, 0], 1.0)
    assert result.report()["head"]["method"] == "silhouette"
    # the preview shows the head, not a matchstick body: most of the picture is the head
    assert len(head_frame(result)) == region_vertices(result)
    # (0.39 against 0.16 whole: the head's frame ends at the shoulders, the chest's top that
    # filled the bottom of the picture is no longer in it)
    lit = [coverage(thumbnail(r, size=96)) for r in (result, replace(result, head=None))]
    assert lit[0] > max(0.3, 2.2 * lit[1]), lit


def region_vertices(result) -> int:
    return int(result.head.vertices(result.mesh).sum())


def coverage(picture) -> float:
    """The share of a picture's pixels that show the mesh (not the flat background)."""
    px = np.asarray(picture, dtype=np.int16).reshape(-1, 3)
    return float((np.abs(px - px[0]).sum(axis=1) > 6).mean())


def test_a_head_sunk_between_its_shoulders_is_found_down_to_its_chin(head):
    """A creature's trapezius rises to behind its cheeks and its jaw hangs in front of the chest
    (the Beast): seen from the front the silhouette is narrowest at the eyes, far above the chin;
    the head's midline profile finds the chin."""
    body = on_body(head, hunched=True)
    region = locate_head(body.mesh)
    assert region.method == "silhouette"
    n = head.mesh.n_triangles
    assert region.triangles[:n].mean() > 0.9  # the lower face too (the neck's row alone: 0.72)
    assert region.triangles[n:].mean() < 0.3
    lower = [n for n in FP_NAMES if n.startswith(("mouth", "lip", "chin", "jaw"))]
    _, nearest = head.mesh.centroid_tree.query(np.array([head.truth[n] for n in lower]))
    assert region.triangles[nearest].all()  # the true surface of the mouth, the chin and the jaw
    # hardly anything of the arms or the torso (by area: the torso's top lies under the chin)
    area = body.mesh.trimesh.area_faces
    for name in ("arm_l", "arm_r", "torso"):
        part = body.mesh.part_of_triangle == body.mesh.part_names.index(name)
        assert area[part & region.triangles].sum() < 0.1 * area[part].sum(), name


def test_a_creature_head_sunk_between_its_shoulders_is_found(ogre):
    """The ogre-like creature's skull widens down to its trapezius without narrowing."""
    body = on_body(ogre, hunched=True)
    region = locate_head(body.mesh)
    assert region.method == "silhouette"  # main: "whole", the rig refused at confidence 0.00
    n = ogre.mesh.n_triangles
    _, nearest = ogre.mesh.centroid_tree.query(np.array([ogre.truth[k] for k in FP_NAMES]))
    # the eyes, brows and mouth; the long nose's tip and the heavy jaw's chin reach out of the
    # head's cylinder below the neck's row and are left out
    assert region.triangles[nearest].sum() >= 18
    assert region.triangles[n:].mean() < 0.3


def test_a_part_named_head_in_a_scene_is_the_head(head):
    scene = in_scene(head)
    region = locate_head(scene.mesh)
    assert region.method == "name"
    assert region.triangles[: head.mesh.n_triangles].all() and region.triangles[head.mesh.n_triangles :].mean() < 0.15


def test_the_heads_of_the_shared_whole_characters_are_found_above_their_necks():
    # the head and the neck under it, nothing of the chest (the shoulders start at y 24.3 on
    # the ogre, 0.66 on Homer)
    for name, head_bottom in (("ogre_body", 24.0), ("homer_body", 0.65)):
        mesh = load_mesh(shared_file("data", "faces", f"{name}.obj"))
        region = locate_head(mesh)
        assert region.method == "silhouette"
        centroids = mesh.vertices[mesh.triangles[region.triangles]].mean(axis=1)
        assert np.percentile(centroids[:, 1], 5) > head_bottom  # nothing of the chest
        assert region.up[1] > 0.95


def test_the_head_of_a_whole_character_is_rigged_the_right_way_up():
    """A head alone is as plausible upside down as not to the pose search's cheap score; on a
    body the head sits on the neck, so frames turned far from the body's up are not searched."""
    from facerig.references.registry import load_reference

    mesh = load_mesh(shared_file("data", "faces", "homer_body.obj"))
    result = rig_face(mesh, load_reference("cartoon"), resolution=128, shapes="none", min_confidence=0.0)
    assert result.head.method == "silhouette" and result.pose.up == "+y"
    fp = result.feature_points
    eyes = np.mean([fp[n][1] for n in ("eye_inner_r", "eye_inner_l", "eye_outer_r", "eye_outer_l")])
    assert eyes > fp["nose_tip"][1] > fp["chin"][1]


def test_a_body_standing_along_z_is_taken_as_authored_z_up():
    from facerig.method.convention import BODY_UP_DEG, authored_up_axis

    assert authored_up_axis("Y") == "Y" and authored_up_axis("Z") == "Z"  # a head alone: the file's
    assert authored_up_axis("Y", (0.0, 0.1, 1.0)) == "Z"
    assert authored_up_axis("Z", (0.0, 1.0, -0.05)) == "Y"
    assert authored_up_axis("Y", (0.0, 1.0, 0.3)) == "Y"
    tilted = np.radians(BODY_UP_DEG + 5.0)
    assert authored_up_axis("Y", (0.0, np.sin(tilted), np.cos(tilted))) == "Y"  # neither: the file's
    assert authored_up_axis("Y", (0.0, 0.0, -1.0)) == "Y"  # upside down


def test_a_whole_character_exported_z_up_is_rigged_as_in_its_own_axes():
    """OBJ declares no up axis: the ogre's body turned Z up (facing -y) is read as Y up. Its
    body stands along +z, so the frame preferred is -y / +z, and the rig is the Y-up file's
    turned (without it the search kept a frame 2 % of the diagonal off, and the CLI on the
    same body written as PLY kept the back of the head)."""
    from facerig.references.registry import load_reference

    mesh = load_mesh(shared_file("data", "faces", "ogre_body.obj"))
    turn = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])
    turned = replace(mesh, vertices=mesh.vertices @ turn.T, normals=None)
    human = load_reference("human")
    upright, lying = (rig_face(m, human, resolution=128, min_confidence=0.0, shapes="none") for m in (mesh, turned))
    assert (lying.pose.facing, lying.pose.up, lying.pose.method) == ("-y", "+z", "auto-axis")
    moved = max(np.linalg.norm(turn.T @ lying.feature_points[n] - upright.feature_points[n]) for n in FP_NAMES)
    assert moved < 1e-6 * mesh.diagonal


def test_a_head_alone_exported_z_up_is_judged_against_the_human_whatever_rigs_it():
    """The shared ogre head turned Z up, posed for the cartoon (the reference ``auto`` picks for
    it): against the cartoon its Z-up frame registers 0.02 better than the crown's, too little
    to prefer it, and the crown was kept (then refused, "no face found"); the convention is
    judged against the built-in human (0.19 better), as the reference choice poses it."""
    from facerig.references.registry import load_reference

    mesh = load_mesh(shared_file("data", "faces", "ogre_head.obj"))
    turn = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])
    turned = FaceMesh(mesh.vertices @ turn.T, mesh.triangles)  # as written to a PLY: one part
    cartoon = load_reference("cartoon")
    result = rig_face(turned, cartoon, resolution=128, min_confidence=0.0, require_face=False, shapes="none")
    assert (result.pose.facing, result.pose.up) == ("-y", "+z")
