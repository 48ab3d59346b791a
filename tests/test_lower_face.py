"""A lower face long for its upper face (an ogre's jaw, a heavy protruding lower lip): the
mouth line tells, and the target is registered in a window reaching lower."""

import numpy as np
import pytest

from facerig.method.depth import Framing, frontal_depth
from facerig.method.register import (
    LOWER_FACE_RATIO,
    RegisterOptions,
    lower_face_window,
    mouth_line,
    reaching_lower,
    register,
    warp_2d,
)

RESOLUTION = 160


def _image(kind: str):
    from devkit.corpus import labelled

    face = labelled(kind, 0, 0)
    return face, frontal_depth(face.mesh, RESOLUTION, nose_tip=face.truth["nose_tip"])


def _lips_v(image, truth) -> float:
    return float(image.uv_of([0.5 * (truth["lip_upper"] + truth["lip_lower"])])[0, 1])


@pytest.mark.parametrize("kind", ["creature_ears", "creature_ogre"])
def test_the_mouth_line_lies_between_the_lips(kind):
    face, image = _image(kind)
    found = mouth_line(image)
    assert found is not None
    assert found == pytest.approx(_lips_v(image, face.truth), abs=0.03)


def test_a_window_reaching_lower_keeps_its_top_width_and_nose():
    fr = Framing((1.0, 2.0), 3.0, 10.0, 64, nose_uv=(0.5, 0.4), stretch=1.2)
    out = reaching_lower(fr, 1.5)
    nose = fr.uv_to_xy(np.array(fr.nose_uv))
    np.testing.assert_allclose(out.uv_to_xy(np.array(out.nose_uv)), nose, atol=1e-12)
    np.testing.assert_allclose(out.uv_to_xy(np.array([0.0, 1.0])), fr.uv_to_xy(np.array([0.0, 1.0])), atol=1e-12)
    bottom = out.uv_to_xy(np.array([1.0, 0.0]))
    assert nose[1] - bottom[1] == pytest.approx(1.5 * (nose[1] - fr.uv_to_xy(np.array([1.0, 0.0]))[1]))
    assert bottom[0] == pytest.approx(fr.uv_to_xy(np.array([1.0, 0.0]))[0])


def test_an_ogres_lower_face_is_registered_in_a_window_reaching_lower():
    from facerig.pluginmanager import get_registry
    from facerig.references.cache import reference_depth
    from facerig.references.registry import load_reference

    reference = load_reference("human")
    src = reference_depth(reference, RESOLUTION, "face")
    face, tgt = _image("creature_ogre")
    shown = lower_face_window(src, tgt)
    assert shown is not None
    image, _, target_mouth = shown
    assert image.framing.stretch > LOWER_FACE_RATIO * tgt.framing.stretch - 0.3
    assert target_mouth[1] == pytest.approx(
        float(image.framing.xy_to_uv(tgt.framing.uv_to_xy(np.array([0.5, mouth_line(tgt)])))[1])
    )
    # a face of human proportions is registered in its own window
    _, human = _image("creature_ears")
    assert lower_face_window(src, human) is None

    # the reference's mouth and chin land nearer their places on the ogre
    names = ["mouth_corner_r", "mouth_corner_l", "lip_upper", "lip_lower", "chin"]
    ref_uv = src.uv_of([reference.feature_points[n] for n in names])
    true_uv = tgt.uv_of([face.truth[n] for n in names])
    descriptors = get_registry().descriptors()
    miss = {}
    for lower in (False, True):
        pairs, _ = register(src, tgt, descriptors, RegisterOptions(lower_face=lower))
        moved = warp_2d(pairs.source_2d, pairs.target_2d)(ref_uv)
        miss[lower] = np.linalg.norm(moved - true_uv, axis=1)
    assert miss[True].mean() < 0.4 * miss[False].mean()
    # (0.18 to 0.21 of the window in its own window, 0.004 to 0.08 in the lower one) ...
    assert miss[True][:4].max() < 0.1
    # ... and the chin 0.21 and 0.14: the reference's is the gnathion, where the chin turns from
    # facing forward to facing down, and the procedural ogre's is authored on its chin's front,
    # 0.1 of this window higher (``devkit.procedural``)
    assert miss[True][4] < 0.15
