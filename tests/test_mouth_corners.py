"""The mouth corners sit on the two ends of the mouth line: the crease between the lips is
followed from its centre to each end, and corners carried out onto a cheek slide there."""

import numpy as np
import pytest

from devkit.rigs import check_points_moved
from facerig.method.depth import WINDOW_HALF_SIZE, DepthImage, Framing, frontal_depth
from facerig.method.orient import orientation
from facerig.method.register import CORNER_BALANCE, CORNER_SHORTEST, mouth_ends

N = 160
MOUTH = ("mouth_corner_r", "mouth_corner_l")


def _image(depth: np.ndarray, mask: np.ndarray | None = None) -> DepthImage:
    """A synthetic face window of face width W = 1 (canonical x, y in units of W)."""
    n = depth.shape[0]
    mask = np.ones(depth.shape, bool) if mask is None else mask
    framing = Framing((0.0, 0.0), WINDOW_HALF_SIZE, 1.0, n)
    return DepthImage(depth, mask, np.zeros(depth.shape, np.int64), np.zeros((*depth.shape, 3)), framing, orientation())


def _grid(n: int = N):
    """Canonical (x, y) of each pixel centre, y up."""
    t = (np.arange(n) + 0.5) / n * 2.0 * WINDOW_HALF_SIZE - WINDOW_HALF_SIZE
    return t[None, :].repeat(n, axis=0), t[::-1, None].repeat(n, axis=1)


def _face(groove, n: int = N) -> np.ndarray:
    """A rounded face (convex: deeper away from the centre) with two eye sockets and a groove
    ``groove(x, y)`` (its depth profile: 1 on the crease, 0 off it)."""
    x, y = _grid(n)
    depth = 0.3 * (x**2 + y**2)
    for ex in (-0.22, 0.22):
        depth = depth + 0.02 * np.exp(-((x - ex) ** 2 + (y - 0.35) ** 2) / 0.08**2)
    return depth + 0.01 * groove(x, y)


def _straight(half: float, y0: float = -0.25):
    return lambda x, y: np.exp(-(((y - y0) / 0.02) ** 2)) * (np.abs(x) < half)


def _ends(image, upper=(0.5, 0.36), lower=(0.5, 0.29)):
    return mouth_ends(image, upper, lower)


def test_the_ends_of_a_straight_mouth_line():
    ends = _ends(_image(_face(_straight(0.3))))
    assert ends is not None
    np.testing.assert_allclose(ends.right, (-0.3, -0.25), atol=0.03)
    np.testing.assert_allclose(ends.left, (0.3, -0.25), atol=0.03)
    assert ends.strength >= 0.99


def test_the_lip_points_need_only_bracket_the_crease():
    # the crease is found between the lips, wherever along the segment it lies
    image = _image(_face(_straight(0.3, y0=-0.2)))
    ends = _ends(image, upper=(0.48, 0.4), lower=(0.52, 0.25))
    np.testing.assert_allclose([ends.right[0], ends.left[0]], [-0.3, 0.3], atol=0.03)
    assert ends.right[1] == pytest.approx(-0.2, abs=0.02)


def test_a_crease_turning_down_into_a_fold_ends_at_the_turn():
    # the subject's left end turns down and out into a fold of the cheek, at 45 degrees (a
    # statue's crack): followed, it would end 0.25 W farther out and lower
    def groove(x, y):
        line = np.exp(-(((y + 0.25) / 0.02) ** 2)) * (np.abs(x) < 0.25)
        across = np.abs((x - 0.25) + (y + 0.25)) / np.sqrt(2.0)
        fold = np.exp(-((across / 0.02) ** 2)) * (x > 0.25) * (x < 0.5)
        return np.maximum(line, fold)

    ends = _ends(_image(_face(groove)))
    np.testing.assert_allclose(ends.left, (0.25, -0.25), atol=0.05)
    np.testing.assert_allclose(ends.right, (-0.25, -0.25), atol=0.03)


def test_a_slit_of_an_open_mouth_is_part_of_the_line():
    # the middle of the mouth is a hole in the face (the depth image sees through it)
    x, y = _grid()
    slit = (np.abs(y + 0.25) < 0.012) & (np.abs(x) < 0.15)
    ends = _ends(_image(_face(_straight(0.3)), mask=~slit))
    np.testing.assert_allclose([ends.right[0], ends.left[0]], [-0.3, 0.3], atol=0.03)


def test_a_thin_slit_in_pieces_is_part_of_the_line():
    # a nearly closed mouth seen through in short pieces one pixel high (a coarse mesh's lips
    # parted here and there): the rim of each piece, where the Laplacian is not measured,
    # counts as the slit, so that the bridges between pieces do not break the crease
    x, y = _grid()
    row = np.argmin(np.abs(y[:, 0] + 0.25))
    slit = np.zeros(x.shape, bool)
    slit[row] = ((x[row] + 0.2) % 0.08 < 0.05) & (np.abs(x[row]) < 0.2)
    ends = _ends(_image(_face(_straight(0.3)), mask=~slit))
    assert ends is not None
    np.testing.assert_allclose([ends.right[0], ends.left[0]], [-0.3, 0.3], atol=0.03)


def test_shallow_breaks_in_the_crease_are_crossed():
    def groove(x, y):
        line = np.exp(-(((y + 0.25) / 0.02) ** 2)) * (np.abs(x) < 0.3)
        return line * (1.0 - 0.8 * (np.abs(np.abs(x) - 0.12) < 0.006))

    ends = _ends(_image(_face(groove)))
    np.testing.assert_allclose([ends.right[0], ends.left[0]], [-0.3, 0.3], atol=0.03)


def test_no_crease_no_ends():
    # a closed mouth without a crease between the lips (or a muzzle): nothing to follow
    assert _ends(_image(_face(lambda x, y: 0.0 * x))) is None
    # a faint dent between the lips, far shallower than the eye sockets: not clear enough
    assert _ends(_image(_face(lambda x, y: 0.05 * _straight(0.3)(x, y)))) is None


def test_a_crease_too_short_for_a_mouth_is_not_one():
    assert _ends(_image(_face(_straight(0.5 * CORNER_SHORTEST)))) is None
    assert _ends(_image(_face(_straight(2.0 * CORNER_SHORTEST)))) is not None


def _labelled(kind: str = "creature_ears"):
    from devkit.corpus import labelled

    face = labelled(kind, 0, 0)
    return face, frontal_depth(face.mesh, N, nose_tip=face.truth["nose_tip"])


def test_a_procedural_faces_mouth_ends_are_its_corners():
    face, image = _labelled()
    lips = [image.uv_of([face.truth[n]])[0] for n in ("lip_upper", "lip_lower")]
    ends = mouth_ends(image, *lips)
    truth = image.orientation.to_canonical(np.array([face.truth["mouth_corner_r"], face.truth["mouth_corner_l"]]))
    found = np.array([ends.right, ends.left])
    assert np.linalg.norm(found - truth[:, :2], axis=1).max() < 0.03 * image.framing.face_width


def test_corners_carried_onto_the_cheeks_slide_to_the_mouth_lines_ends():
    from facerig.method.rig_transfer import TransferredRig
    from facerig.method.rules import CORNER_REACH, corners_on_mouth_line
    from facerig.options import RigOptions
    from facerig.references.registry import load_reference

    face, image = _labelled()
    reference = load_reference("human")
    truth = {n: np.asarray(face.truth[n], dtype=np.float64) for n in reference.feature_points}
    width = image.framing.face_width
    # the warp left both corners out and up on the cheeks, a tenth of the face width off
    rotation = image.orientation.from_canonical
    off = {"mouth_corner_r": (-0.07, 0.07, 0.0), "mouth_corner_l": (0.07, 0.07, 0.0)}
    carried = dict(truth)
    for n, d in off.items():
        carried[n] = truth[n] + rotation(np.array([d]))[0] * width - rotation(np.zeros((1, 3)))[0] * width
    joints = np.array([carried.get(n, reference.joint_positions[j]) for j, n in enumerate(reference.joint_names)])
    rig = TransferredRig(carried, joints)

    out = corners_on_mouth_line(rig, image, face.mesh, reference, RigOptions())
    # the corners come back, their joints with them; every other point and joint stays
    check_points_moved(out, carried, truth, off, reference, width, before=0.09, after=0.04)
    assert np.array_equal(
        np.delete(out.joint_positions, [reference.joint_names.index(n) for n in off], axis=0),
        np.delete(joints, [reference.joint_names.index(n) for n in off], axis=0),
    )

    # a pinned corner stays where it was given; a corner farther than the reach stays too
    pinned = corners_on_mouth_line(
        rig, image, face.mesh, reference, RigOptions(pin={"mouth_corner_r": carried["mouth_corner_r"]})
    )
    np.testing.assert_array_equal(pinned.feature_points["mouth_corner_r"], carried["mouth_corner_r"])
    assert np.linalg.norm(pinned.feature_points["mouth_corner_l"] - truth["mouth_corner_l"]) < 0.04 * width
    far = dict(
        carried,
        mouth_corner_l=truth["mouth_corner_l"]
        + rotation(np.array([[2 * CORNER_REACH, 0, 0]]))[0] * width
        - rotation(np.zeros((1, 3)))[0] * width,
    )
    kept = corners_on_mouth_line(TransferredRig(far, joints), image, face.mesh, reference, RigOptions())
    np.testing.assert_array_equal(kept.feature_points["mouth_corner_l"], far["mouth_corner_l"])


def test_a_crease_much_shorter_on_one_side_is_not_trusted():
    # the crease stopped short of one corner (the rim of a coarse mesh's open mouth)
    def lopsided(right, left):
        return lambda x, y: np.exp(-(((y + 0.25) / 0.02) ** 2)) * (x > -right) * (x < left)

    assert _ends(_image(_face(lopsided(0.3, 0.3 * CORNER_BALANCE - 0.05)))) is None
    ends = _ends(_image(_face(lopsided(0.3, 0.25))))
    np.testing.assert_allclose([ends.right[0], ends.left[0]], [-0.3, 0.25], atol=0.03)


def test_an_open_mouths_slit_wins_over_a_crease_above_it():
    # the upper lip point carried up onto the crease under the nose, as concave as the mouth
    x, y = _grid()
    under_nose = _straight(0.2, y0=-0.05)
    slit = (np.abs(y + 0.25) < 0.012) & (np.abs(x) < 0.25)
    image = _image(_face(lambda x, y: np.maximum(under_nose(x, y), _straight(0.3)(x, y))), mask=~slit)
    upper, lower = (image.framing.xy_to_uv(np.array(p)) for p in ((0.0, -0.03), (0.0, -0.3)))
    ends = mouth_ends(image, upper, lower)
    assert ends.right[1] == pytest.approx(-0.25, abs=0.02) and ends.left[1] == pytest.approx(-0.25, abs=0.02)


def test_the_mouth_line_runs_from_the_right_end_to_the_left():
    ends = _ends(_image(_face(_straight(0.3))))
    line = np.array(ends.line)
    np.testing.assert_array_equal(line[0], ends.right)
    np.testing.assert_array_equal(line[-1], ends.left)
    assert np.all(np.diff(line[:, 0]) > 0)  # one point a column, right to left
    assert ends.height_at(0.0) == pytest.approx(-0.25, abs=0.02)
    # beyond an end: the end's height
    assert ends.height_at(5.0) == ends.left[1] and ends.height_at(-5.0) == ends.right[1]


def _carried_rig(face, image, reference, off: dict):
    """The creature's true feature points as a rig, with the corners moved by ``off``
    (canonical offsets in units of the face width W)."""
    from facerig.method.rig_transfer import TransferredRig

    width = image.framing.face_width
    rotation = image.orientation.from_canonical
    carried = {n: np.asarray(face.truth[n], dtype=np.float64) for n in reference.feature_points}
    for n, d in off.items():
        carried[n] = carried[n] + (rotation(np.array([d]))[0] - rotation(np.zeros((1, 3)))[0]) * width
    joints = np.array([carried.get(n, reference.joint_positions[j]) for j, n in enumerate(reference.joint_names)])
    return TransferredRig(carried, joints)


def test_a_well_registered_rigs_corners_slide_only_from_off_the_mouth_line():
    from facerig.method.rules import CORNER_OFF_LINE, corners_on_mouth_line
    from facerig.options import RigOptions
    from facerig.references.registry import load_reference

    face, image = _labelled()
    reference = load_reference("human")
    width = image.framing.face_width
    truth = {n: np.asarray(face.truth[n], dtype=np.float64) for n in MOUTH}

    def error(rig, n):
        return np.linalg.norm(rig.feature_points[n] - truth[n]) / width

    # carried up onto the upper lip (the ogre's): off the line, they slide down to its ends
    up = {"mouth_corner_r": (0.0, 2 * CORNER_OFF_LINE, 0.0), "mouth_corner_l": (0.0, 2 * CORNER_OFF_LINE, 0.0)}
    rig = _carried_rig(face, image, reference, up)
    out = corners_on_mouth_line(rig, image, face.mesh, reference, RigOptions(), weak=False)
    for n in up:
        assert error(rig, n) > 0.045 and error(out, n) < 0.03, (n, error(rig, n), error(out, n))
    # carried onto the line, out beyond where its trace ends (the rim of a coarse head's open
    # mouth stops it short): they stay on a registration of many landmarks, and a weak one's
    # still slide
    along = {"mouth_corner_r": (-0.05, 0.0, 0.0), "mouth_corner_l": (0.05, 0.0, 0.0)}
    rig = _carried_rig(face, image, reference, along)
    kept = corners_on_mouth_line(rig, image, face.mesh, reference, RigOptions(), weak=False)
    slid = corners_on_mouth_line(rig, image, face.mesh, reference, RigOptions(), weak=True)
    for n in along:
        np.testing.assert_array_equal(kept.feature_points[n], rig.feature_points[n])
        assert not np.array_equal(slid.feature_points[n], rig.feature_points[n])


def _carried_inside(by: float):
    """The labelled face, its image, the built-in human and the face's rig with both mouth
    corners carried onto the mouth line ``by`` of W inside the mouth."""
    from facerig.references.registry import load_reference

    face, image = _labelled()
    reference = load_reference("human")
    inside = {"mouth_corner_r": (by, 0.0, 0.0), "mouth_corner_l": (-by, 0.0, 0.0)}
    return face, image, reference, _carried_rig(face, image, reference, inside)


def test_a_well_registered_rigs_corners_carried_inside_the_mouth_slide_out_to_its_ends():
    from facerig.method.rules import corners_on_mouth_line
    from facerig.options import RigOptions

    # carried onto the line but well inside the mouth (the ogre's wide mouth from the cartoon:
    # 0.14 W in): they slide out to the ends
    face, image, reference, rig = _carried_inside(0.1)
    width = image.framing.face_width
    out = corners_on_mouth_line(rig, image, face.mesh, reference, RigOptions(), weak=False)
    for n in MOUTH:
        before = np.linalg.norm(rig.feature_points[n] - face.truth[n]) / width
        after = np.linalg.norm(out.feature_points[n] - face.truth[n]) / width
        assert before > 0.09 and after < 0.03, (n, before, after)


def test_a_corner_slid_from_the_lips_front_sits_on_the_surface_at_the_end():
    # carried onto the mouth line 0.14 W inside the mouth, on the lips' front (0.07 W nearer the
    # camera than the corner's dimple, the ogre's): it slides onto the surface by the line's
    # end (0.014 W from it), not to the surface point nearest the end seen at the lips' depth
    # (0.027 to 0.031 W back along the lip)
    from facerig.method.rig_transfer import TransferredRig
    from facerig.method.rules import corners_on_mouth_line
    from facerig.options import RigOptions

    face, image, reference, rig = _carried_inside(0.14)
    width = image.framing.face_width
    on_lips = {n: image.surface_points(image.uv_of([rig.feature_points[n]]))[0] for n in MOUTH}
    rig = TransferredRig({**rig.feature_points, **on_lips}, rig.joint_positions)
    lips = [image.uv_of([face.truth[n]])[0] for n in ("lip_upper", "lip_lower")]
    ends = mouth_ends(image, *lips)
    out = corners_on_mouth_line(rig, image, face.mesh, reference, RigOptions(), weak=False)
    for n, end in zip(MOUTH, (ends.right, ends.left), strict=True):
        carried = image.orientation.to_canonical(on_lips[n][None])[0]
        found = image.orientation.to_canonical(np.asarray(out.feature_points[n])[None])[0]
        assert carried[2] > found[2] + 0.03 * width  # the lips' front is nearer the camera
        assert np.linalg.norm(found[:2] - end) < 0.02 * width, (n, found[:2] / width, np.asarray(end) / width)
        assert np.linalg.norm(out.feature_points[n] - face.truth[n]) < 0.045 * width


def _height_field(depth: np.ndarray):
    """The surface of a synthetic depth image (``_image``'s window, W = 1) as a mesh, and the
    image with its hit points on it (canonical z = -depth: larger nearer the camera)."""
    from facerig.mesh import FaceMesh

    n = depth.shape[0]
    x, y = _grid(n)
    points = np.stack([x, y, -depth], axis=-1)
    idx = np.arange(n * n).reshape(n, n)
    a, b, c, d = idx[:-1, :-1].ravel(), idx[:-1, 1:].ravel(), idx[1:, :-1].ravel(), idx[1:, 1:].ravel()
    triangles = np.concatenate([np.stack([a, c, b], 1), np.stack([b, c, d], 1)])
    mesh = FaceMesh(points.reshape(-1, 3), triangles)
    image = _image(depth)
    return mesh, DepthImage(depth, image.mask, image.triangle, points, image.framing, image.orientation)


def test_the_depth_at_a_slid_corner_closes_over_an_open_mouths_slit():
    # a whole head's open mouth: the depth image sees through the slit (0.016 W high) onto the
    # mouth's inside 0.1 W behind the lips; a corner slid to a point of the slit takes the lips'
    # depth beside it (the crease 0.01 W deep along the lips closed over too), and a corner on
    # the skin its own surface's
    from facerig.method.rules import CORNER_SLIT, closed_depth

    x, y = _grid()
    slit = (np.abs(y + 0.25) < 0.008) & (np.abs(x) < 0.3)
    skin = _face(_straight(0.3))
    _, image = _height_field(skin + 0.1 * slit)
    rows, cols = np.nonzero(slit)
    for r, c in zip(rows[::7], cols[::7], strict=True):
        seen = closed_depth(image, (x[r, c], y[r, c]), 0.0)  # the pixel's own hit
        closed = closed_depth(image, (x[r, c], y[r, c]), CORNER_SLIT)
        assert seen == pytest.approx(-skin[r, c] - 0.1)
        assert closed == pytest.approx(-skin[r, c], abs=0.012), (r, c)
    # off the slit and its crease, on the cheek and the chin: the surface itself
    for xy in ((0.36, -0.25), (-0.36, -0.25), (0.3, -0.1), (0.0, -0.4)):
        r, c = np.rint(image.framing.uv_to_pixel(image.framing.xy_to_uv(np.array(xy)))).astype(int)
        assert closed_depth(image, xy, CORNER_SLIT) == pytest.approx(-skin[r, c], abs=0.002), xy


def test_a_well_registered_rigs_corners_slide_without_a_jump():
    # carried higher and higher above the mouth line, 0.004 W at a time: the corners move
    # further to the line's ends by degrees (a hard threshold moved them 0.03 W at once, and a
    # re-meshing that moved the evidence across it moved the corner so)
    from facerig.method.rules import corners_on_mouth_line
    from facerig.options import RigOptions
    from facerig.references.registry import load_reference

    face, image = _labelled()
    reference = load_reference("human")
    width = image.framing.face_width
    found = []
    for dy in np.arange(0.0, 0.061, 0.004):
        rig = _carried_rig(face, image, reference, {n: (0.0, dy, 0.0) for n in MOUTH})
        out = corners_on_mouth_line(rig, image, face.mesh, reference, RigOptions(), weak=False)
        found.append([out.feature_points[n] for n in MOUTH])
    steps = np.linalg.norm(np.diff(np.array(found), axis=0), axis=2) / width
    assert steps.max() < 0.015, steps.max()
    # on the line they stay; far off it they are at the ends
    truth = np.array([face.truth[n] for n in MOUTH])
    np.testing.assert_array_equal(found[0], truth)
    assert np.linalg.norm(np.array(found[-1]) - truth, axis=1).max() < 0.025 * width
