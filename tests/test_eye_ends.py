"""The eye's opening: the crease between the lids is followed from the inner corner's hollow to
the outer corner, and on a weak registration an outer corner carried up onto the fold above the
lid (the statue's right eye) slides to it, the upper lid with it."""

import numpy as np
import pytest

from facerig.mesh import FaceMesh
from facerig.method.depth import WINDOW_HALF_SIZE, Framing, render_depth
from facerig.method.orient import orientation
from facerig.method.register import EYE_LONGEST, eye_ends

N = 256
#: The synthetic face (units of the face width W, the nose tip at the origin): the eye pits
#: (the inner corners' hollows) and the outer corners the eye openings run to.
PIT = (0.15, 0.22)
OUTER = (0.4, 0.25)


def _depth(x, y, opening=True, reach: float = OUTER[0], run_on: float = 0.0):
    """Distance from the camera of a rounded face with two eye sockets by the nose and, with
    ``opening``, a narrow crease from each socket out to ``reach`` (the lids' meeting line, a
    little higher at its outer end, as a face's), and from there a crease a fifth as deep for
    ``run_on`` more (a fold of the skin beyond the outer corner)."""
    depth = 0.3 * (x**2 + y**2)
    for side in (-1.0, 1.0):
        depth = depth + 0.02 * np.exp(-((x - side * PIT[0]) ** 2 + (y - PIT[1]) ** 2) / 0.05**2)
        if opening:
            t = np.clip((np.abs(x) - PIT[0]) / (reach - PIT[0]), 0.0, 1.0)
            line = PIT[1] + t * (OUTER[1] - PIT[1])
            inside = (side * x > PIT[0]) & (side * x < reach)
            depth = depth + 0.004 * np.exp(-(((y - line) / 0.012) ** 2)) * inside
            beyond = (side * x >= reach) & (side * x < reach + run_on)
            depth = depth + 0.0008 * np.exp(-(((y - OUTER[1]) / 0.012) ** 2)) * beyond
    return depth


def _target(**kw):
    """The synthetic face as a height-field mesh facing +z, and its depth image (a window of W
    = 1 around the nose)."""
    t = np.linspace(-0.9, 0.9, 361)
    x, y = np.meshgrid(t, t)
    z = -_depth(x, y, **kw)
    vertices = np.column_stack([x.ravel(), y.ravel(), z.ravel()])
    k = np.arange(len(t) - 1)
    a = (k[:, None] * len(t) + k[None, :]).ravel()
    triangles = np.vstack(
        [np.column_stack([a, a + 1, a + len(t)]), np.column_stack([a + 1, a + len(t) + 1, a + len(t)])]
    )
    mesh = FaceMesh(vertices, triangles)
    image = render_depth(mesh, Framing((0.0, 0.0), WINDOW_HALF_SIZE, 1.0, N), orientation())
    return mesh, image


@pytest.fixture(scope="module")
def face():
    return _target()


def _pit(image, side: float):
    return image.framing.xy_to_uv(np.array([side * PIT[0], PIT[1]]))


def test_the_opening_runs_from_the_inner_corner_to_the_outer_one(face):
    _, image = face
    for side, outward in ((-1.0, -1), (1.0, 1)):
        ends = eye_ends(image, _pit(image, side), outward)
        assert ends is not None
        np.testing.assert_allclose(ends.outer, (side * OUTER[0], OUTER[1]), atol=0.02)
        np.testing.assert_allclose(ends.inner, (side * PIT[0], PIT[1]), atol=0.04)
        line = np.array(ends.line)
        np.testing.assert_array_equal(line[0], ends.inner)
        np.testing.assert_array_equal(line[-1], ends.outer)
        assert np.all(outward * np.diff(line[:, 0]) > 0)  # one point a column, outwards
        assert ends.strength >= 1.0


def test_a_shallow_crease_beyond_the_outer_corner_is_not_the_opening():
    _, image = _target(run_on=0.15)
    for side, outward in ((-1.0, -1), (1.0, 1)):
        ends = eye_ends(image, _pit(image, side), outward)
        np.testing.assert_allclose(ends.outer, (side * OUTER[0], OUTER[1]), atol=0.02)


def test_no_opening_no_ends():
    # a socket without a crease between lids (a creature's, a cartoon's eyeball): nothing to follow
    _, image = _target(opening=False)
    assert eye_ends(image, _pit(image, -1.0), -1) is None
    assert eye_ends(image, _pit(image, 1.0), 1) is None


def test_a_crease_running_on_past_an_eyes_length_is_not_an_opening():
    # a fold that runs on from the eye to the side of the head
    _, image = _target(reach=PIT[0] + EYE_LONGEST + 0.15)
    assert eye_ends(image, _pit(image, -1.0), -1) is None


def _rig(mesh, image, reference, off_r=(0.0, 0.08), off_l=(0.0, 0.0), inner_r=(0.0, 0.0)):
    """A rig carried onto the synthetic face: the eyes' inner corners at the pits, the outer
    corners at the openings' ends moved by ``off_r`` / ``off_l`` (canonical, units of W), the
    lids above the eyes' middles and every other point where the reference's image has it."""
    from facerig.method.rig_transfer import TransferredRig

    uv = {}
    for s, side, off in (("r", -1.0, off_r), ("l", 1.0, off_l)):
        shift = inner_r if s == "r" else (0.0, 0.0)
        uv[f"eye_inner_{s}"] = (side * PIT[0] + shift[0], PIT[1] + shift[1])
        uv[f"eye_outer_{s}"] = (side * OUTER[0] + off[0], OUTER[1] + off[1])
        uv[f"eyelid_upper_{s}"] = (side * 0.5 * (PIT[0] + OUTER[0]), 0.3 + 0.5 * off[1])
    names = list(reference.feature_points)
    xy = np.array([uv.get(n, (0.0, -0.3)) for n in names])
    points = image.surface_points(image.framing.xy_to_uv(xy))
    carried = dict(zip(names, points, strict=True))
    joints = np.array([carried.get(n, reference.joint_positions[j]) for j, n in enumerate(reference.joint_names)])
    return TransferredRig(carried, joints)


def test_an_outer_corner_carried_onto_the_fold_slides_to_the_openings_end(face):
    from dataclasses import replace

    from facerig.method.rules import EYE_CORNER_OFF, EYE_FOLD_INNER, eyes_on_opening
    from facerig.options import RigOptions
    from facerig.references.cache import reference_depth
    from facerig.references.registry import load_reference

    mesh, image = face
    reference = load_reference("human")
    src = reference_depth(reference, 160, "face")
    rig = _rig(mesh, image, reference)
    out = eyes_on_opening(rig, src, image, mesh, reference, RigOptions())

    def xy(r, n):
        return r.feature_points[n][:2]

    # the right outer corner 0.08 W up on the fold comes down to the opening's end, the lid with it
    assert np.linalg.norm(xy(rig, "eye_outer_r") - (-OUTER[0], OUTER[1])) > 0.07
    assert np.linalg.norm(xy(out, "eye_outer_r") - (-OUTER[0], OUTER[1])) < 0.02
    assert out.feature_points["eyelid_upper_r"][1] < rig.feature_points["eyelid_upper_r"][1] - 0.02
    # the lid sits where the reference has its own, for its corners
    own = src.orientation.to_canonical(
        np.array([reference.feature_points[n] for n in ("eye_inner_r", "eye_outer_r", "eyelid_upper_r")])
    )[:, :2]
    a, b, c = (complex(*p) for p in own)
    ti, to = complex(*xy(out, "eye_inner_r")), complex(*xy(out, "eye_outer_r"))
    lid = ti + (c - a) * (to - ti) / (b - a)
    np.testing.assert_allclose(xy(out, "eyelid_upper_r"), (lid.real, lid.imag), atol=0.01)
    j = reference.joint_names.index("eye_outer_r")
    np.testing.assert_array_equal(out.joint_positions[j], out.feature_points["eye_outer_r"])
    # the left eye was carried onto its corner: it stays, and so does every other point
    for n in rig.feature_points:
        if n not in ("eye_outer_r", "eyelid_upper_r"):
            np.testing.assert_array_equal(out.feature_points[n], rig.feature_points[n])

    # a corner carried below the opening, its inner corner on it, comes up to the end too
    below = eyes_on_opening(_rig(mesh, image, reference, off_r=(0.0, -0.08)), src, image, mesh, reference, RigOptions())
    assert np.linalg.norm(xy(below, "eye_outer_r") - (-OUTER[0], OUTER[1])) < 0.02
    # an eye carried below the crease at both corners stays: the crease is a fold above its lid
    low = _rig(mesh, image, reference, off_r=(0.0, -0.08), inner_r=(0.0, -0.08))
    kept = eyes_on_opening(low, src, image, mesh, reference, RigOptions())
    np.testing.assert_array_equal(kept.feature_points["eye_outer_r"], low.feature_points["eye_outer_r"])
    # ... and so does one whose inner corner lies past EYE_FOLD_INNER below it, short of EYE_CORNER_OFF
    inner = -0.5 * (EYE_FOLD_INNER + EYE_CORNER_OFF)
    low = _rig(mesh, image, reference, off_r=(0.0, -0.08), inner_r=(0.0, inner))
    kept = eyes_on_opening(low, src, image, mesh, reference, RigOptions())
    np.testing.assert_array_equal(kept.feature_points["eye_outer_r"], low.feature_points["eye_outer_r"])
    # a corner carried nearer the crease than EYE_CORNER_OFF stays, and so does one carried onto
    # it short of the end (a trace can run on past the corner); so does a pinned one, its lid too
    for off in ((0.0, 0.8 * EYE_CORNER_OFF), (0.08, 0.0)):
        near = _rig(mesh, image, reference, off_r=off)
        kept = eyes_on_opening(near, src, image, mesh, reference, RigOptions())
        np.testing.assert_array_equal(kept.feature_points["eye_outer_r"], near.feature_points["eye_outer_r"])
    pinned = RigOptions(pin={"eye_outer_r": tuple(rig.feature_points["eye_outer_r"])})
    held = eyes_on_opening(rig, src, image, mesh, reference, pinned)
    for n in ("eye_outer_r", "eyelid_upper_r"):
        np.testing.assert_array_equal(held.feature_points[n], rig.feature_points[n])
    # a window placed by the eye pits (a creature's sockets): nothing moves
    eyes = replace(image, framing=replace(image.framing, width_from="eyes"))
    assert eyes_on_opening(rig, src, eyes, mesh, reference, RigOptions()) is rig
