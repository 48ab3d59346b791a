"""Stylized heads framed by their eye pits: a snout or a muzzle protrudes more than the nose
and sets the measured window, but the eyes stay where they are."""

import numpy as np
import pytest

from devkit.clients import shared_file
from facerig.method.depth import EYE_STRETCH, Framing, eye_window
from facerig.method.framing import choose_by_eyes
from facerig.method.orient import orientation
from facerig.method.register import EYE_MISS_MAX


def test_an_eye_window_puts_the_pits_and_the_nose_where_the_reference_has_them():
    fr = Framing((0.3, -1.0), 2.0, 5.0, 64, nose_uv=(0.5, 0.45))
    nose = fr.uv_to_xy(np.array(fr.nose_uv))
    pits = [(-0.9, nose[1] + 1.8), (1.5, nose[1] + 1.8)]
    ref_pits, ref_nose = [(0.4, 0.6), (0.6, 0.6)], (0.5, 0.42)
    w = eye_window(fr, pits, ref_pits, ref_nose)
    assert w.width_from == "eyes" and EYE_STRETCH[0] <= w.stretch <= EYE_STRETCH[1]
    np.testing.assert_allclose(w.xy_to_uv(np.array(pits)), ref_pits, atol=1e-9)
    np.testing.assert_allclose(w.uv_to_xy(np.array(w.nose_uv)), nose, atol=1e-9)
    assert w.nose_uv[1] == pytest.approx(ref_nose[1])


def test_a_window_that_misses_the_eyes_gives_way_to_the_best_that_does_not():
    agreement, residual = [0.75, 0.5, 0.6, 0.65], [0.08, 0.12, 0.09, 0.09]
    far = EYE_MISS_MAX + 0.2
    assert choose_by_eyes(0, agreement, residual, [far, 0.1, 0.08, 0.05]) == 3
    # the eyes agree, or are not known: the choice stands
    assert choose_by_eyes(0, agreement, residual, [0.05, 0.1, 0.02, 0.01]) == 0
    assert choose_by_eyes(0, agreement, residual, [None, 0.1, 0.02, 0.01]) == 0
    assert choose_by_eyes(0, agreement, residual, [far, far, None, far]) == 0


def test_the_eye_pits_of_a_snouted_creature_are_its_eye_sockets():
    from devkit.corpus import labelled
    from facerig.method.depth import canonical_mesh, frame_candidates
    from facerig.method.register import pits_around

    face = labelled("creature_snout", 0, 0)
    o = orientation("+z", "+y")
    mesh_c = canonical_mesh(face.mesh, o)
    t = face.truth
    nose = t["nose_tip"][:2]
    candidates = frame_candidates(mesh_c, o, 96, 3, 96, uncapped=True)
    at_nose = min(candidates, key=lambda f: np.linalg.norm(f.uv_to_xy(np.array(f.nose_uv)) - nose))
    pits = pits_around(mesh_c, o, at_nose, 96)
    assert pits is not None
    for pit, inner, outer in ((pits.right, "eye_inner_r", "eye_outer_r"), (pits.left, "eye_inner_l", "eye_outer_l")):
        lo, hi = sorted((abs(t[inner][0]), abs(t[outer][0])))
        assert lo - 0.3 <= abs(pit[0]) <= hi
        assert abs(pit[1] - t[inner][1]) < 0.5
    # a window around the snout's end finds no pits that high above its "nose", or others
    assert pits.right[1] > nose[1] + 2.0


def test_a_brow_taken_for_a_nose_has_the_eyes_below_it_and_misses_them():
    # the monkey-muzzled creature of seed 0: its heavy brow protrudes most, and the window
    # around it registers better than the one around its nose
    from devkit.corpus import labelled
    from facerig.method.depth import canonical_mesh, frame_candidates
    from facerig.method.register import EYE_BELOW_MISS, EyePits, pits_around, same_eyes

    face = labelled("creature_monkey", 0, 0)
    o = orientation("+z", "+y")
    mesh_c = canonical_mesh(face.mesh, o)
    t = face.truth
    brow = 0.5 * (t["brow_inner_r"][:2] + t["brow_inner_l"][:2])
    candidates = frame_candidates(mesh_c, o, 96, 3, 96, uncapped=True)
    at_brow = min(candidates, key=lambda f: np.linalg.norm(f.uv_to_xy(np.array(f.nose_uv)) - brow))
    nose_y = at_brow.uv_to_xy(np.array(at_brow.nose_uv))[1]
    assert nose_y > t["eye_inner_r"][1]
    assert pits_around(mesh_c, o, at_brow, 96) is None  # nothing above a brow
    pits = pits_around(mesh_c, o, at_brow, 96, below=True)
    assert pits is not None and pits.below
    for pit, inner in ((pits.right, "eye_inner_r"), (pits.left, "eye_inner_l")):
        assert abs(pit[1] - t[inner][1]) < 1.0 and np.sign(pit[0]) == np.sign(t[inner][0])
    # the nose's own window finds the eyes above it, as before
    nose = t["nose_tip"][:2]
    at_nose = min(candidates, key=lambda f: np.linalg.norm(f.uv_to_xy(np.array(f.nose_uv)) - nose))
    above = pits_around(mesh_c, o, at_nose, 96, below=True)
    assert above is not None and not above.below
    # eyes below the "nose" miss them by definition: the brow's window, which scores better
    # (agreement 0.6 against 0.4 at 512 pixels), gives way to the nose's
    # when they are the same eyes as the nose's window has above it
    assert EYE_BELOW_MISS > EYE_MISS_MAX and same_eyes(above, pits)
    agreement, residual, misses = [0.6, 0.4], [0.124, 0.078], [EYE_BELOW_MISS, 0.14]
    assert choose_by_eyes(0, agreement, residual, misses, [pits, above]) == 1
    # a nose whose window shows a pair below it (a mouth) and none above keeps its window
    # unless the other window's eyes are that pair
    mouth = EyePits(pits.right, pits.left, pits.strength, below=True)
    elsewhere = EyePits((above.right[0], above.right[1] + 3.0), (above.left[0], above.left[1] + 3.0), 1.0)
    assert choose_by_eyes(0, agreement, residual, misses, [mouth, elsewhere]) == 0


def _creature_errors(kind: str) -> tuple[float, float]:
    """Mean FP error (% of the diagonal) of the eyes and brows, and of all 20, of a creature of
    ``kind`` (seed 0) rigged from the built-in human at 192 pixels."""
    from devkit.corpus import labelled
    from facerig import rig_face
    from facerig.conventions import FP_NAMES
    from facerig.references.registry import load_reference

    face = labelled(kind, 0, 0)
    result = rig_face(face.mesh, load_reference("human"), resolution=192, shapes="none", min_confidence=0.0)
    eyes = [n for n in FP_NAMES if n.startswith(("eye_", "brow_", "eyelid_"))]
    diag = face.mesh.diagonal
    err = {n: np.linalg.norm(np.asarray(result.feature_points[n]) - face.truth[n]) / diag for n in FP_NAMES}
    return 100 * np.mean([err[n] for n in eyes]), 100 * np.mean(list(err.values()))


@pytest.mark.slow
@pytest.mark.parametrize(
    "kind,overall",
    [
        # measured at 512 pixels: 15.4 % mean FP error framed around the snout's end, 4.5 % by
        # the eye pits
        ("creature_snout", 8.0),
        # the window around its brow registered best and was "no face found"; at 192 pixels
        # 3.5 % mean FP error, the eyes and brows 3.5 %
        ("creature_monkey", 6.0),
    ],
)
def test_a_creature_is_framed_by_its_eyes(kind, overall):
    eyes, every = _creature_errors(kind)
    assert eyes < 6.0
    assert every < overall


def test_the_ends_of_a_mouth_line_are_one_crease_and_eye_pits_are_not():
    from facerig.method.depth import DepthImage, Framing
    from facerig.method.register import crease_between

    fr = Framing((0.0, 0.0), 1.0, 5.0, 64, nose_uv=(0.5, 0.5))
    mask = np.ones((64, 64), bool)
    image = DepthImage(np.zeros((64, 64)), mask, np.zeros((64, 64), int), np.zeros((64, 64, 3)), fr, orientation())
    y, x = np.mgrid[0:64, 0:64]
    # a crease along row 40 (a mouth line), deepest at two points of it; two pits on row 20
    # with a ridge between them (eyes on either side of the bridge of the nose)
    lap = np.where(abs(y - 40) <= 1, 1.0, -0.2)
    lap = lap + 0.2 * (np.exp(-((x - 20) ** 2 + (y - 40) ** 2) / 8.0) + np.exp(-((x - 44) ** 2 + (y - 40) ** 2) / 8.0))
    for cx in (20, 44):
        lap = lap + 1.2 * np.exp(-((x - cx) ** 2 + (y - 20) ** 2) / 8.0)
    row = fr.pixel_to_uv(np.array([[40.0, 20.0], [40.0, 44.0], [20.0, 20.0], [20.0, 44.0]]))
    mouth_r, mouth_l, eye_r, eye_l = fr.uv_to_xy(row)
    assert crease_between(image, lap, mouth_r, mouth_l) == pytest.approx(1.0)
    assert crease_between(image, lap, eye_r, eye_l) < 0
    # off the surface: no crease
    image_cut = DepthImage(image.depth, mask & (x != 32), image.triangle, image.points, fr, image.orientation)
    assert crease_between(image_cut, lap, mouth_r, mouth_l) == float("-inf")


def test_lips_taken_for_a_nose_are_told_by_the_mouth_line_both_windows_see():
    from facerig.method.depth import Framing
    from facerig.method.framing import MOUTH_RISE, lips_taken_for_a_nose
    from facerig.method.register import MOUTH_CREASE, EyePits

    # W = 1: the nose's window (nose at y 0) and the lips' (y -0.85): the mouth corners at
    # y -0.8 lie below the nose and 0.05 W above the lips
    nose = Framing((0.0, 0.12), 0.78, 5.0, 64, nose_uv=(0.5, 0.5 - 0.12 / 1.56))
    lips = Framing((0.0, -0.73), 0.78, 5.0, 64, nose_uv=(0.5, 0.5 - 0.12 / 1.56))
    creased = MOUTH_CREASE + 0.3
    below = EyePits((-0.3, -0.8), (0.3, -0.8), 1.0, below=True, crease=creased)
    beside = EyePits((-0.3, -0.8), (0.3, -0.8), 1.0, crease=creased)
    assert lips_taken_for_a_nose([nose, lips], [below, beside]) == {1: 0}
    # two eye pits parted by the bridge of the nose are eyes under a brow, as before
    parted = [replace_crease(below, -0.5), replace_crease(beside, -0.5)]
    assert lips_taken_for_a_nose([nose, lips], parted) == {}
    # pits well above the lower window's nose tip are its eyes, whatever joins them
    high = Framing((0.0, -1.3), 0.78, 5.0, 64, nose_uv=(0.5, 0.5 - 0.12 / 1.56))
    assert (-0.8 - (-1.42)) > MOUTH_RISE
    assert lips_taken_for_a_nose([nose, high], [below, beside]) == {}
    # nothing below the upper window: nothing to tell
    assert lips_taken_for_a_nose([nose, lips], [None, beside]) == {}


def replace_crease(pits, crease):
    from dataclasses import replace

    return replace(pits, crease=crease)


def test_a_cartoon_whose_eyes_bulge_is_framed_on_its_nose_not_on_the_lips_of_its_muzzle():
    # Homer: no eye pits above his ball nose (the eyeballs bulge), and his muzzle's lower lip
    # protrudes most and registers best; the corners of his mouth are the "eyes" beside it and
    # the pits below the nose. Framed on the muzzle the rig had every point on it (confidence
    # 0.07); on the nose the eyes, brows and nose are in place
    from facerig.method.framing import target_depth
    from facerig.method.headpose import target_head
    from facerig.method.load import load_mesh
    from facerig.options import RigOptions
    from facerig.pluginmanager import get_registry
    from facerig.references.registry import load_reference

    mesh = load_mesh(shared_file("data", "faces", "homer_body.obj"))
    options = RigOptions(facing="+z", up="+y")
    face = target_head(mesh, options).mesh(mesh)
    o = orientation("+z", "+y")
    tgt, hypotheses = target_depth(face, load_reference("cartoon"), options, get_registry().descriptors(), orient=o)
    nose = tgt.framing.uv_to_xy(np.array(tgt.framing.nose_uv))
    # the ball nose's tip at y 0.84, the muzzle's lower lip at 0.74, the mouth line at 0.75
    assert nose[1] > 0.8
    assert sum(h.chosen for h in hypotheses) == 1
