"""Stylized heads: windows fitted to the face's own proportions, left/right twins repaired by
symmetry, a head on a body never searched upside down."""

import numpy as np
import pytest
import trimesh

from devkit.clients import shared_file
from facerig.confidence import Confidence
from facerig.mesh import FaceMesh
from facerig.method.depth import Framing, rescaled
from facerig.method.load import load_mesh
from facerig.method.pose import MAX_UP_DEG, SymmetryPlane, _up_agrees, given_pose
from facerig.method.rig_transfer import TransferredRig
from facerig.method.symmetry import SYMMETRY_TOLERANCE, symmetric_pins, symmetry_warnings
from facerig.options import RigOptions


def test_a_rescaled_window_keeps_the_nose_where_it_was():
    fr = Framing((1.0, 2.0), 3.0, 10.0, 64, nose_uv=(0.5, 0.4))
    nose = fr.uv_to_xy(np.array(fr.nose_uv))
    for scale, stretch in ((0.75, 1.0), (1.0, 1.4), (1.25, 0.85)):
        out = rescaled(fr, scale, stretch)
        assert out.half_size == pytest.approx(scale * fr.half_size)
        assert out.stretch == pytest.approx(stretch)
        np.testing.assert_allclose(out.uv_to_xy(np.array(out.nose_uv)), nose, atol=1e-12)
        uv = np.array([[0.1, 0.9], [0.7, 0.2]])
        np.testing.assert_allclose(out.xy_to_uv(out.uv_to_xy(uv)), uv, atol=1e-12)
    # a taller window shows more of the face below and above the nose, not more to the sides
    tall = rescaled(fr, 1.0, 1.4)
    lo, hi = tall.uv_to_xy(np.array([0.0, 0.0])), tall.uv_to_xy(np.array([1.0, 1.0]))
    assert hi[0] - lo[0] == pytest.approx(2 * fr.half_size)
    assert hi[1] - lo[1] == pytest.approx(1.4 * 2 * fr.half_size)


def test_a_frame_upside_down_on_a_body_is_not_searched():
    up = np.array([0.0, 1.0, 0.0])
    assert _up_agrees(np.eye(3), up)
    assert not _up_agrees(np.diag([1.0, -1.0, -1.0]), up)
    tilted = np.radians(MAX_UP_DEG - 5)
    r = np.array([[1, 0, 0], [0, np.cos(tilted), -np.sin(tilted)], [0, np.sin(tilted), np.cos(tilted)]])
    assert _up_agrees(r, up)


def _sphere() -> FaceMesh:
    s = trimesh.creation.icosphere(3)
    return FaceMesh(np.asarray(s.vertices), np.asarray(s.faces))


def test_the_less_sure_of_two_twins_that_do_not_mirror_is_pinned_at_the_others_mirror():
    mesh = _sphere()
    plane = SymmetryPlane(np.array([1.0, 0.0, 0.0]), 0.0, 0.001)
    pose = given_pose(np.eye(3), symmetry=plane)
    eye_l = np.array([0.4, 0.3, 0.866])
    eye_r = np.array([-0.4, 0.6, 0.7])  # on the brow: 0.3 above the mirror of the left eye
    rig = TransferredRig({"eye_outer_l": eye_l, "eye_outer_r": eye_r, "nose_tip": np.array([0, 0, 1.0])}, None)
    sure = Confidence(0.5, {"eye_outer_l": 0.9, "eye_outer_r": 0.2, "nose_tip": 0.9})

    class Image:  # the face window of the target's depth image: 2 units wide
        framing = Framing((0.0, 0.0), 1.0, 2.0, 64)

    pins = symmetric_pins(rig, sure, pose, mesh, Image, RigOptions())
    assert set(pins) == {"eye_outer_r"}
    np.testing.assert_allclose(pins["eye_outer_r"], [-0.4, 0.3, 0.866], atol=0.05)
    # within the tolerance nothing moves; a point the user pinned is never moved
    near = dict(rig.feature_points, eye_outer_r=np.array([-0.4, 0.3 + SYMMETRY_TOLERANCE, 0.866]))
    assert symmetric_pins(TransferredRig(near, None), sure, pose, mesh, Image, RigOptions()) == {}
    pinned = RigOptions(pin={"eye_outer_r": tuple(eye_r)})
    assert symmetric_pins(rig, sure, pose, mesh, Image, pinned) == {}
    # the rig says which points were placed so
    assert symmetry_warnings({}) == ()
    assert "eye_outer_r" in symmetry_warnings(pins)[0]


@pytest.mark.slow
def test_the_head_of_a_whole_character_is_rigged_the_right_way_up():
    from facerig import rig_face
    from facerig.references.registry import load_reference

    mesh = load_mesh(shared_file("data", "faces", "homer_body.obj"))
    result = rig_face(mesh, load_reference("cartoon"), resolution=128, shapes="none", min_confidence=0.0)
    assert result.head.method == "silhouette"
    assert result.pose.up == "+y"
    fp = result.feature_points
    eyes = np.mean([fp[n][1] for n in ("eye_inner_r", "eye_inner_l", "eye_outer_r", "eye_outer_l")])
    assert eyes > fp["nose_tip"][1] > fp["chin"][1]


@pytest.mark.slow
def test_a_creature_with_ears_wider_than_its_face_registers_in_a_narrower_window():
    # measured 4.2 % at this resolution with the narrower window (8.9 % at 256 pixels without it)
    from devkit.corpus import labelled
    from facerig import rig_face
    from facerig.conventions import FP_NAMES
    from facerig.references.registry import load_reference

    face = labelled("creature_ears", 0, 0)
    result = rig_face(face.mesh, load_reference("human"), resolution=192, shapes="none", min_confidence=0.0)
    chosen = [h for h in result.quality.target_hypotheses if h.chosen][0]
    widest = max(h.half_size for h in result.quality.target_hypotheses[:3])
    assert chosen.half_size < 0.8 * widest
    err = [np.linalg.norm(np.asarray(result.feature_points[n]) - face.truth[n]) for n in FP_NAMES]
    assert 100 * np.mean(err) / face.mesh.diagonal < 6.0


def test_only_a_window_the_silhouette_widened_is_varied_and_a_variant_must_be_clearly_better():
    from devkit.corpus import labelled
    from devkit.procedural import procedural_head
    from facerig.method.depth import canonical_mesh, frame_candidates
    from facerig.method.framing import VARIANT_GAIN, _proportions_unsure, choose_variant
    from facerig.method.orient import orientation

    o = orientation("+z", "+y", "Y")
    human, _ = procedural_head(21, "human", subdivisions=3)
    ears = labelled("creature_ears", 0, 0).mesh
    first = [frame_candidates(canonical_mesh(m, o, ()), o, 64)[0] for m in (human, ears)]
    assert [f.width_from for f in first] == ["front", "silhouette"]
    assert not _proportions_unsure(first[0]) and _proportions_unsure(first[1])
    # two measured windows (the first chosen), two variants: a point or two more is not enough
    residual = [0.03, 0.05, 0.03, 0.03]
    assert choose_variant(0, [0.6, 0.3, 0.7, 0.75], residual, 2) == 0
    assert choose_variant(0, [0.6, 0.3, 0.6 + VARIANT_GAIN, 0.7], residual, 2) == 2
    # ... nor more agreement with a much worse residual
    assert choose_variant(0, [0.6, 0.3, 0.9, 0.7], [0.03, 0.05, 0.3, 0.03], 2) == 0
    assert choose_variant(1, [0.6, 0.3], residual[:2], 2) == 1


def test_a_window_that_registers_at_chance_is_varied():
    # a wide round cartoon head (seed 3: 20 cm wide, 15 cm tall) with eyes, nose and mouth small
    # for it: its face front is as wide as the head and sets a window 1.4 times too large for
    # the features; every measured window agrees at chance, the one 0.75 times as wide clearly
    # better (at 512 pixels: 8.8 -> 1.5 % mean FP error)
    from devkit.procedural import procedural_head, procedural_reference
    from facerig.method.depth import Framing
    from facerig.method.framing import CHANCE_AGREEMENT, _window_unsure, target_depth
    from facerig.options import RigOptions
    from facerig.pluginmanager import get_registry

    front = Framing((0.0, 0.0), 1.0, 5.0, 64, width_from="front")
    assert _window_unsure(front, CHANCE_AGREEMENT - 0.05) and not _window_unsure(front, CHANCE_AGREEMENT)
    assert not _window_unsure(front, None)
    reference = procedural_reference(None, "cartoon", subdivisions=4)
    mesh, _ = procedural_head(3, "cartoon", subdivisions=4)
    options = RigOptions(facing="+z", up="+y", resolution=128)
    _, hypotheses = target_depth(mesh, reference, options, get_registry().descriptors())
    measured = [h for h in hypotheses if h.half_size == hypotheses[0].half_size]
    assert max(h.feature_point_agreement for h in measured) < CHANCE_AGREEMENT
    (chosen,) = [h for h in hypotheses if h.chosen]
    assert chosen.half_size < 0.8 * hypotheses[0].half_size
    assert chosen.feature_point_agreement >= CHANCE_AGREEMENT + 0.2


def test_a_ball_nose_cut_off_from_the_cheeks_is_framed_by_the_face_front(monkeypatch):
    # steep sides round the ball nose cut it off from the cheeks at the probe's usual
    # smoothing: the window fell back to half the silhouette (measured: half size 5.56, rigged
    # at 512 pixels 12.0 % mean FP error); the more smoothed front gives 7.70 (3.3 %)
    from devkit.corpus import labelled
    from facerig.method import depth
    from facerig.method.orient import orientation

    face = labelled("creature_ballnose", 0, 0)
    o = orientation("+z", "+y")
    mesh_c = depth.canonical_mesh(face.mesh, o)
    first = depth.frame_candidates(mesh_c, o, 512, 3, 192, uncapped=True)[0]
    assert first.width_from == "front"
    monkeypatch.setattr(depth, "WIDE_FRONT_SMOOTHING", 1.0)
    before = depth.frame_candidates(mesh_c, o, 512, 3, 192, uncapped=True)[0]
    assert before.width_from == "silhouette" and first.half_size > 1.25 * before.half_size
