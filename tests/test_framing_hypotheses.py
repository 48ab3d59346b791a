"""Which nose-tip hypothesis frames the target: lips that protrude more than the nose."""

import numpy as np
import pytest

from devkit.clients import shared_file
from devkit.helpers import anny_wheel
from devkit.procedural import procedural_reference
from facerig.method.depth import WINDOW_HALF_SIZE, Framing, frontal_depth
from facerig.method.hypotheses import (
    OUTLINE_ON,
    choose_hypothesis,
    framing_agreement,
    outline_distance,
    reference_feature_uv,
    voting_feature_uv,
)
from facerig.method.register import feature_point_agreement, register
from facerig.pluginmanager import get_registry
from facerig.references.cache import reference_depth
from facerig.references.registry import resolve_reference
from facerig.rig import rig_face


def test_feature_points_agree_on_the_right_framing_not_on_one_around_the_mouth():
    ref = procedural_reference(None, "human", subdivisions=5)
    src = reference_depth(ref, 160, "face")
    uv = reference_feature_uv(ref, src)
    desc = get_registry().descriptors()
    pairs, _ = register(src, src, desc)
    assert feature_point_agreement(src, src, pairs, uv) == 1.0
    # the same face framed around its mouth: the frame corresponds, the features do not
    fr = src.framing
    width = fr.half_size / WINDOW_HALF_SIZE
    mouth = (fr.center[0], ref.feature_points["lip_upper"][1] + (fr.center[1] - ref.feature_points["nose_tip"][1]))
    low = frontal_depth(ref.mesh, 160, framing=Framing(mouth, fr.half_size, fr.z_top, 160, fr.nose_uv))
    pairs, _ = register(src, low, desc)
    assert abs(mouth[1] - fr.center[1]) > 0.2 * width
    assert feature_point_agreement(src, low, pairs, uv) <= 0.8


def test_the_framing_vote_leaves_out_the_feature_points_on_the_outline():
    ref, _ = resolve_reference("human")
    src = reference_depth(ref, 160, "face")
    uv = reference_feature_uv(ref, src)
    names = list(ref.feature_points)
    on = src.sample(outline_distance(src), uv) < OUTLINE_ON
    # the jaw points lie on the frontal outline (where any window puts them), every other clear
    assert [n for n, x in zip(names, on) if x] == ["jaw_r", "jaw_l"]
    assert np.array_equal(voting_feature_uv(src, uv), uv[~on])
    # the face in a window 1.5 times as large, shifted down: its outline and the background
    # lie where the jaw points land, and the vote is that of the other 18 points alone
    fr = src.framing
    window = Framing((fr.center[0], fr.center[1] - 0.1), 1.5 * fr.half_size, fr.z_top, 160, fr.nose_uv)
    low = frontal_depth(ref.mesh, 160, framing=window)
    pairs, _ = register(src, low, get_registry().descriptors())
    vote = framing_agreement(src, low, pairs, uv, 1e-4)
    assert vote == feature_point_agreement(src, low, pairs, uv[~on], 1e-4)
    assert vote * 18 == pytest.approx(round(vote * 18))


def test_choose_hypothesis_weighs_agreement_against_residual():
    # the ogre from the cartoon reference: the lips register better, the nose agrees far better
    assert choose_hypothesis([0.6, 0.95, 0.65], [0.063, 0.095, 0.126]) == 1
    # one feature point more outweighs a residual a tenth worse, not one five times worse
    assert choose_hypothesis([0.65, 0.7], [0.010, 0.058]) == 0
    assert choose_hypothesis([0.65, 0.7], [0.010, 0.011]) == 1
    # a full tie goes to the first (the most protruding candidate)
    assert choose_hypothesis([0.8, 0.8], [0.03, 0.03]) == 0


@pytest.mark.slow
@pytest.mark.parametrize("seed", [1, 4])
def test_cartoon_whose_lips_protrude_past_its_nose_is_rigged_on_its_face(seed):
    # MakeHuman cartoons (big lips, small nose): the most protruding point is the mouth, and
    # the lips register against the human reference better than the nose does, depth for depth
    from devkit.makehuman import synthetic_head

    target, truth = synthetic_head(anny_wheel(), seed, "cartoon")
    ref, _ = resolve_reference("human")
    result = rig_face(target, ref, resolution=256)
    hyp = result.quality.target_hypotheses
    assert len(hyp) > 1 and sum(h.chosen for h in hyp) == 1
    fp = result.feature_points
    face_width = np.ptp(target.vertices[:, 0])
    # (framed around the mouth, every point was off by 0.3 to 0.5 face widths)
    assert np.linalg.norm(fp["nose_tip"] - truth["nose_tip"]) < 0.05 * face_width
    # eyes above the nose above the mouth above the chin
    eyes = np.mean([fp[n][1] for n in ("eye_inner_r", "eye_inner_l", "eye_outer_r", "eye_outer_l")])
    mouth = np.mean([fp[n][1] for n in ("mouth_corner_r", "mouth_corner_l")])
    assert eyes > fp["nose_tip"][1] > mouth > fp["chin"][1]
    for name in ("eye_outer_r", "eye_outer_l", "mouth_corner_r", "mouth_corner_l"):
        assert np.linalg.norm(fp[name] - truth[name]) < 0.15 * face_width, name


@pytest.mark.slow
@pytest.mark.parametrize("reference", ["cartoon", "human"])
def test_ogre_head_is_rigged_on_its_face_not_around_its_lips(reference):
    # the ogre's lips protrude past its nose (z 4.09 against 3.98): its nose tip is at y = 28.2,
    # its lips at y = 26.3 (head about 8 units tall; checked by eye on the preview)
    path = shared_file("data", "faces", "ogre_head.obj")
    from facerig.method.load import load_mesh

    ref, _ = resolve_reference(reference)
    # the ogre's rig is kept whatever its confidence: this test is about where the face is framed
    fp = rig_face(load_mesh(path), ref, resolution=256, min_confidence=0.0).feature_points
    # (the ball nose's tip: 27.8 at 512 pixels, and at 256 once its lower face is registered in
    # a window reaching lower; the lips, 1.9 lower, are what a framing around them would give)
    assert abs(fp["nose_tip"][1] - 28.2) < 0.5
    assert min(fp[n][1] for n in ("eye_inner_r", "eye_inner_l", "eye_outer_r", "eye_outer_l")) > 28.6
    assert max(fp[n][1] for n in ("mouth_corner_r", "mouth_corner_l", "lip_upper")) < 28.0


def _deep_head():
    """A procedural head and the same head 1.5 times deeper: the same face width, but cheeks
    that lie steeply behind a long nose, which the framing's depth cap takes for hair."""
    from devkit.procedural import procedural_head

    mesh, _ = procedural_head(3, "human", subdivisions=4)
    c = mesh.vertices.mean(axis=0)
    return mesh, mesh.with_vertices((mesh.vertices - c) * [1.0, 1.0, 1.5] + c)


def test_a_face_whose_width_the_depth_cap_narrowed_also_gets_the_uncapped_window():
    from facerig.method.depth import canonical_mesh, frame_candidates
    from facerig.method.orient import orientation

    o = orientation("+z", "+y", "Y")
    flat, deep = (canonical_mesh(m, o) for m in _deep_head())
    # the cap does not bite on the head as made: one window with or without uncapped
    (normal,) = frame_candidates(flat, o, 128, 1, uncapped=True)
    capped = frame_candidates(deep, o, 128, 1)
    both = frame_candidates(deep, o, 128, 1, uncapped=True)
    assert len(capped) == 1 and len(both) == 2
    assert both[0].half_size == capped[0].half_size
    assert both[0].nose_uv is not None and both[1].center[0] == both[0].center[0]
    # the uncapped window is the wider one, nearer the head's true width
    assert capped[0].half_size < both[1].half_size < normal.half_size
    assert normal.half_size - both[1].half_size < 0.75 * (normal.half_size - capped[0].half_size)


def test_the_registration_chooses_the_uncapped_window_of_a_deep_face():
    from facerig.method.framing import target_depth
    from facerig.options import RigOptions

    ref = procedural_reference(3, "human", subdivisions=4)
    _, deep = _deep_head()
    image, hyp = target_depth(deep, ref, RigOptions(resolution=128), get_registry().descriptors())
    assert len(hyp) >= 2
    chosen = [h for h in hyp if h.chosen]
    assert chosen[0].half_size == max(h.half_size for h in hyp[:2])
    assert image.framing.half_size == pytest.approx(chosen[0].half_size)
