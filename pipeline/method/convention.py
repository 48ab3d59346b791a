"""Step 2c — convention: the up-axis and facing conventions a head's file was authored in.

:func:`authored_frame` is the frame the pose search prefers (the file's declared up axis, the
body's, or for a head alone the other convention's: a neck cut, a better framing), and
:func:`facing_back` its twin turned about the up when the head faces away in its file.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass, replace

import numpy as np

from facerig.errors import InputError
from facerig.mesh import FaceMesh
from facerig.method.facecheck import FACE_CONCAVE_AREA, FACE_THRESHOLDS
from facerig.method.orient import orientation
from facerig.method.pose import (
    ALIGNED_PLANE_DEG,
    Opening,
    cheap_score,
    largest_opening,
    outward_sign,
    plane_aligned,
    turned_about_up,
)

log = logging.getLogger(__name__)

#: A body whose up (:attr:`facerig.method.locate.HeadRegion.up`) lies within this many degrees
#: of +z (or +y) stands in that axis, whatever the file declares: see :func:`authored_up_axis`.
BODY_UP_DEG = 15.0


def authored_up_axis(file_up_axis: str, body_up=None) -> str:
    """The up axis the asset was authored in, for the frame the pose search prefers: the file's
    declared one (``"Y"`` or ``"Z"``), or the other when the character the head was cut from
    (``body_up``, its up direction in the mesh's coordinates, None for a head alone) stands
    within :data:`BODY_UP_DEG` of it. OBJ, PLY and STL declare no axis (read as Y up), and a
    Z-up export of a whole character faces -y with +z up: without this its declared frame is a
    view from above, and the search alone can keep the back of the head (the ogre's body
    turned Z up: facing +y, confidence 0.017, refused, where the Y-up file rigs at 0.47)."""
    declared = "Z" if str(file_up_axis).upper() == "Z" else "Y"
    if body_up is None:
        return declared
    u = np.asarray(body_up, dtype=np.float64)
    u = u / max(float(np.linalg.norm(u)), 1e-30)
    cos = np.cos(np.radians(BODY_UP_DEG))
    for axis, direction in (("Z", (0.0, 0.0, 1.0)), ("Y", (0.0, 1.0, 0.0))):
        if axis != declared and float(u @ np.array(direction)) >= cos:
            return axis
    return declared


#: A head alone (no body to say which way is up) is taken as authored in the other up-axis
#: convention than its file's when the other convention's frame frames the face this many times
#: better by the cheap score (:func:`facerig.method.pose.cheap_score`) ...
AUTHORED_CHEAP_RATIO = 1.2
#: ... and registers this much better (:func:`facerig.method.hypotheses.pose_score`, the pose search's own
#: scorer): see :func:`authored_frame`.
AUTHORED_GAIN = 0.15
#: Framed better, the other frame's window must also curve inwards at least this share as much
#: as the file frame's: an upright snouted creature seen from below its snout frames 1.33 times
#: better and registers 0.16 better, but its window there curves inwards 0.44 times as much
#: (the upright heads that register 0.15 better from below: 0.22-0.44), a head turned Z up seen
#: from the front 0.68 times as much or more (its crown's window curves inwards too: an ICT
#: head's open neck). Chosen between the two on the stylized and ICT heads of seeds 0, 2 and 3.
AUTHORED_CONCAVE_SHARE = 0.55


@dataclass(frozen=True)
class AuthoredEvidence:
    """What :func:`authored_frame` decides a head alone's up-axis convention from: the file's
    convention (``axis``, ``"Y"`` or ``"Z"``) against the other one's frame.

    Attributes
    ----------
    axis : str
        The file's declared convention.
    plane_alignment : float
        ``|cos|`` of the symmetry plane's normal with the file's x axis (side to side in both).
    own_cheap, other_cheap : float
        The cheap framing score of each frame (lower is better; NaN when not needed).
    own_score, other_score : float
        Each frame's :func:`facerig.method.hypotheses.pose_score` against the judge (NaN when not needed).
    own_concave, other_concave : float
        The share of each frame's window that curves inwards (NaN when not needed).
    opening_normal : tuple or None
        The outward normal of the surface's largest opening
        (:func:`facerig.method.pose.largest_opening`) in file coordinates; None when closed.
    opening_depth, opening_beyond, opening_length : float
        That opening's :class:`facerig.method.pose.Opening` measures (NaN when closed).
    opening_across : float
        ``|cos|`` of its normal with the symmetry plane's (0 for a cut across the plane).
    opening_centre : tuple or None
        That opening's centre (file coordinates); None when closed.
    opening_sought : bool
        Whether the largest opening was looked for (a closed head's ``opening_normal`` is None
        either way).
    file_facing : int
        The head's shape's facing cue on the file's frame (:func:`facing_cue`: -1 when it says
        the face lies behind it, on the frame's twin turned 180 degrees about the up); 0 when
        not needed.
    twin_score : float
        That twin's :func:`facerig.method.hypotheses.pose_score` against the judge (NaN when not needed).
    """

    axis: str
    plane_alignment: float
    own_cheap: float = float("nan")
    other_cheap: float = float("nan")
    own_score: float = float("nan")
    own_concave: float = float("nan")
    other_score: float = float("nan")
    other_concave: float = float("nan")
    opening_normal: tuple | None = None
    opening_depth: float = float("nan")
    opening_beyond: float = float("nan")
    opening_length: float = float("nan")
    opening_across: float = float("nan")
    opening_centre: tuple | None = None
    opening_sought: bool = False
    file_facing: int = 0
    twin_score: float = float("nan")


def _with_opening(evidence: AuthoredEvidence, mesh: FaceMesh, plane) -> AuthoredEvidence:
    opening = largest_opening(mesh)
    evidence = replace(evidence, opening_sought=True)
    if opening is None:
        return evidence
    return replace(
        evidence,
        opening_normal=tuple(float(x) for x in opening.normal),
        opening_depth=opening.depth,
        opening_beyond=opening.beyond,
        opening_length=opening.length,
        opening_across=abs(float(opening.normal @ plane.normal)),
        opening_centre=tuple(float(x) for x in opening.centre),
    )


def evidence_opening(e: AuthoredEvidence) -> Opening | None:
    """The largest opening the evidence ``e`` holds (:func:`facerig.method.pose.largest_opening`
    of the same mesh), None for a closed head."""
    if e.opening_normal is None or e.opening_centre is None:
        return None
    normal, centre = np.array(e.opening_normal), np.array(e.opening_centre)
    return Opening(normal, centre, e.opening_length, e.opening_depth, e.opening_beyond)


#: Down and back (the way the face looks away from) in each up-axis convention's file
#: coordinates: Y up looks along +z, Z up along -y.
CONVENTION_DOWN = {"Y": np.array([0.0, -1.0, 0.0]), "Z": np.array([0.0, 0.0, -1.0])}
CONVENTION_BACK = {"Y": np.array([0.0, 0.0, -1.0]), "Z": np.array([0.0, 1.0, 0.0])}
#: A head's largest opening is taken for the cut under its neck when it reaches at least this
#: deep (:attr:`facerig.method.pose.Opening.depth`; on ``benchmarks/upaxis.py``'s tuning seeds
#: 0, 2 and 3 the neck cuts of the ICT, MakeHuman and built-in cartoon heads reach 1.19 to 2.70,
#: the rims of the ICT face crops, open behind, 0.47 to 0.57) ...
NECK_DEPTH = 0.85
#: ... when at most this share of the surface's area stands out of its plane (those neck cuts
#: 0.021 or less; the largest openings of the procedural creatures, their mouths, 0.047 to
#: 0.22: the lips and snout stand out; chosen midway) ...
NECK_BEYOND = 0.034
#: ... and when its normal lies in the symmetry plane within this ``|cos|`` (those neck cuts
#: 0.145 or less; the eye holes of the procedural heads 0.45 or more).
NECK_ACROSS = 0.3
#: A neck cut's outward normal is expected down, tilted this many degrees towards the back:
#: the MakeHuman heads' cut (the ICT heads' 15 to 30 degrees, its caricatures' -47 to 52).
NECK_TILT_DEG = 25.0
#: A neck cut says a head alone is authored in the other convention when its normal lies this
#: much nearer that convention's expected neck direction than its file's (a difference of
#: cosines, :func:`neck_vote`); the other frame must then register no more than
#: :data:`AUTHORED_GAIN` worse than the file's. On the tuning seeds the upright heads' votes are
#: -0.41 or less, the turned heads' 0.52 or more (but for one ICT caricature whose cut tilts 47
#: degrees forward: -0.64, left to the rule without it), and those register -0.013 or more
#: better in the other frame: chosen midway.
NECK_VOTE = 0.05
#: ... and only a cut that points within 60 degrees of one convention's expected neck direction
#: votes (|cos| >= this): the neck cuts of ``benchmarks/upaxis.py`` point within 30 degrees of one
#: (cos 0.87 or more) but for an ICT caricature's, tilted 47 degrees forward (0.31 upright,
#: left to the rule without the cue as its vote was); the procedural round cartoon of seed 3,
#: whose largest opening points up and forward (cos -0.81 and -0.55), voted 0.27 for Z up and
#: was refused as "no face found" seen from below (tests/test_cli.py).
NECK_POINTING = 0.5


def neck_like(depth: float, beyond: float, across: float) -> bool:
    """Whether an opening (:class:`facerig.method.pose.Opening`: its ``depth`` and ``beyond``,
    and ``across``, its normal's cosine with the symmetry plane's) can be the cut under a neck:
    deep enough, with little of the surface beyond it, across the plane (:data:`NECK_DEPTH`,
    :data:`NECK_BEYOND`, :data:`NECK_ACROSS`)."""
    return not (depth < NECK_DEPTH or beyond > NECK_BEYOND or across > NECK_ACROSS)


def neck_vote(e: AuthoredEvidence) -> float:
    """How much nearer the other convention's expected neck direction the head's neck cut
    points than its file's (a difference of cosines, -1.41 to 1.41; see
    :data:`NECK_TILT_DEG`), or NaN when its largest opening is no neck cut (a closed head, a
    face crop's rim, a mouth or eye hole: :data:`NECK_DEPTH`, :data:`NECK_BEYOND`,
    :data:`NECK_ACROSS`; one that points down in neither convention: :data:`NECK_POINTING`)."""
    if e.opening_normal is None:
        return float("nan")
    if not neck_like(e.opening_depth, e.opening_beyond, e.opening_across):
        return float("nan")
    tilt = np.radians(NECK_TILT_DEG)
    other = "Y" if e.axis == "Z" else "Z"

    def expected(axis):
        return np.cos(tilt) * CONVENTION_DOWN[axis] + np.sin(tilt) * CONVENTION_BACK[axis]

    normal = np.asarray(e.opening_normal, dtype=np.float64)
    own, theirs = float(normal @ expected(e.axis)), float(normal @ expected(other))
    if max(own, theirs) < NECK_POINTING:
        return float("nan")  # points down in neither convention: no neck cut
    return theirs - own


def authored_evidence(mesh: FaceMesh, axis: str, plane, coarse, score, complete: bool = False) -> AuthoredEvidence:
    """The :class:`AuthoredEvidence` of a head alone whose file is in the ``axis`` convention:
    only what :func:`takes_other_convention` reads before it decides (the registrations are
    the cost), or all of it with ``complete`` (to measure the margins)."""
    frame = orientation(None, None, axis).rotation
    evidence = AuthoredEvidence(axis, abs(float(plane.normal[0])))
    if not complete and evidence.plane_alignment < np.cos(np.radians(ALIGNED_PLANE_DEG)):
        return evidence  # a plane off the side-to-side axis decides alone: no opening looked for
    evidence = _with_opening(evidence, mesh, plane)
    other = orientation(None, None, "Y" if axis == "Z" else "Z").rotation
    outward = outward_sign(mesh)
    ((own_score, _, own_concave),) = score([frame])
    evidence = replace(
        evidence,
        own_cheap=cheap_score(mesh, frame, coarse, outward),
        other_cheap=cheap_score(mesh, other, coarse, outward),
        own_score=own_score,
        own_concave=own_concave,
    )
    face_here = own_concave >= FACE_THRESHOLDS["min_concave_area"]
    if not complete and not _framed_better(evidence) and face_here and not neck_vote(evidence) >= NECK_VOTE:
        return evidence
    ((other_score, _, other_concave),) = score([other])
    evidence = replace(evidence, other_score=other_score, other_concave=other_concave)
    if not complete and not _other_fits(evidence):
        return evidence
    evidence = replace(evidence, file_facing=facing_cue(mesh, frame, plane, evidence))
    if not complete and evidence.file_facing >= 0:
        return evidence
    ((twin_score, _, _),) = score([_twin(frame)])
    return replace(evidence, twin_score=twin_score)


def _framed_better(e: AuthoredEvidence) -> bool:
    return bool(np.isfinite(e.other_cheap)) and e.other_cheap * AUTHORED_CHEAP_RATIO <= e.own_cheap


def takes_other_convention(e: AuthoredEvidence) -> bool:
    """Whether a head alone is taken as authored in the other up-axis convention than its
    file's (see :func:`authored_frame`): the other frame fits (:func:`_other_fits`), and the
    file's frame is not the back of a head whose face its twin shows (:func:`_faces_back`)."""
    return _other_fits(e) and not _faces_back(e)


def _faces_back(e: AuthoredEvidence) -> bool:
    """Whether the file's frame looks at the back of the head: its shape says the face lies on
    the frame's twin (:attr:`AuthoredEvidence.file_facing`) and the twin registers at least as
    well as the other convention's frame. A Y-up head facing -z in its file shows the file's
    frame the smooth back of its skull (curving inwards nowhere), and the other convention's a
    view from below that curves inwards more: the procedural ogre of ``benchmarks/turned.py``
    seed 2 turned 180 degrees (its back -0.72, from below -0.02, its face 0.13; its profile 13
    times as prominent from the twin) was taken for a Z-up export and seen from below."""
    return e.file_facing < 0 and bool(np.isfinite(e.twin_score)) and e.twin_score >= e.other_score


def _other_fits(e: AuthoredEvidence) -> bool:
    """Whether the other convention's frame fits a head alone better than its file's, by its
    symmetry plane, neck cut, framing and registration (see :func:`authored_frame`)."""
    if e.plane_alignment < np.cos(np.radians(ALIGNED_PLANE_DEG)):
        return False
    if neck_vote(e) >= NECK_VOTE and np.isfinite(e.other_score) and e.other_score >= e.own_score - AUTHORED_GAIN:
        return True  # the neck cut says so, and the other frame registers no clearly worse
    framed_better = _framed_better(e)
    if not framed_better and e.own_concave >= FACE_THRESHOLDS["min_concave_area"]:
        return False  # a face seen in the file's frame, no better framed in the other
    if not (np.isfinite(e.other_score) and e.other_score >= e.own_score + AUTHORED_GAIN):
        return False
    no_face_here = e.own_concave < FACE_THRESHOLDS["min_concave_area"] and e.other_concave >= FACE_CONCAVE_AREA
    framed_face = framed_better and e.other_concave >= AUTHORED_CONCAVE_SHARE * e.own_concave
    return framed_face or no_face_here


def authored_frame(mesh: FaceMesh, file_up_axis: str, body_up, plane, coarse, score) -> np.ndarray:
    """The frame the pose search prefers for ``mesh`` (assets are authored in it): the
    :func:`authored_up_axis` convention's (+z / +y for Y up, -y / +z for Z up), or for a head
    alone (``body_up`` None) the other convention's, when the head's symmetry ``plane`` (a
    :class:`facerig.method.pose.SymmetryPlane`) lies across the file's x axis, the side-to-side
    axis of both (within :data:`facerig.method.pose.ALIGNED_PLANE_DEG`), the other frame
    registers :data:`AUTHORED_GAIN` better by ``score`` (:func:`facerig.method.hypotheses.pose_scorer` with
    no declared frame, ``with_concave``), and either it frames the face
    :data:`AUTHORED_CHEAP_RATIO` times better by the cheap score against ``coarse`` (the
    reference's image at :data:`facerig.method.pose.CHEAP_RESOLUTION`), its window curving
    inwards at least :data:`AUTHORED_CONCAVE_SHARE` as much as the file frame's, or the file's
    frame curves inwards almost nowhere (below the face check's minimum: no face seen there)
    where the other's window curves inwards as a face's does
    (:data:`facerig.method.facecheck.FACE_CONCAVE_AREA`). A head cut at the neck says it more
    directly: when its largest opening is that cut (:func:`neck_vote`) and points down in the
    other convention (:data:`NECK_VOTE`), the other frame is taken unless it registers
    :data:`AUTHORED_GAIN` worse (ICT caricatures exported Z up frame no better from the front
    than from the crown, and registered 0.07 better there: they were seen from the crown). A
    closed head, a face crop and a head whose largest opening is its mouth have no neck vote.
    Neither is taken when the file's frame shows the back of a head whose face its twin shows
    (:func:`_faces_back`): the twin is then :func:`facing_back`'s to take.

    OBJ, PLY and STL declare no up axis and are read as Y up: a head scanned or exported Z up
    is then seen from its crown in the declared frame, and the search alone kept it there (the
    procedural human written Z up as PLY was refused as "no face found"). The plane keeps
    non-faces to their file's frame: a teapot, mirrored across its spout and handle, frames from
    above as well as a face does. The crown of a snouted creature frames as well as its face
    (its snout fills the window from either side), but curves inwards nowhere."""
    return _authored(mesh, file_up_axis, body_up, plane, coarse, score)[0]


def _authored(mesh: FaceMesh, file_up_axis: str, body_up, plane, coarse, score) -> tuple:
    """:func:`authored_frame`'s frame and the :class:`AuthoredEvidence` it was decided from
    (None for a head cut from a body)."""
    axis = authored_up_axis(file_up_axis, body_up)
    frame = orientation(None, None, axis).rotation
    if body_up is not None:
        return frame, None
    evidence = authored_evidence(mesh, axis, plane, coarse, score)
    log.debug("authored frames: %s; neck vote %.3f", evidence, neck_vote(evidence))
    if takes_other_convention(evidence):
        return orientation(None, None, "Y" if axis == "Z" else "Z").rotation, evidence
    return frame, evidence


def file_frame(mesh: FaceMesh, file_up_axis: str, plane, coarse, score) -> np.ndarray:
    """The frame the pose search prefers for a head alone: :func:`authored_frame`'s, or its twin
    or a frame turned about the up when the head faces away in its file (:func:`facing_back`,
    given what the up-axis judgement found: the head's largest opening is looked for once)."""
    frame, evidence = _authored(mesh, file_up_axis, None, plane, coarse, score)
    return facing_back(frame, plane, score, mesh, evidence)


#: The file's frame is taken as the back of the head, and its twin turned 180 degrees about
#: the up as the face's frame, when the twin registers this much better (:func:`facing_back`).
#: On the stylized corpus of seed 0 (one head a kind, ``benchmarks/turned.py``) a head's face
#: registers 0.005 (an ICT caricature) to 0.94 better than its back against the built-in human
#: (0.16 to 0.94 but for the caricature), and no back registered better than its face.
BACK_GAIN = 0.15

#: The midline profile (:func:`profile_prominence`) is read on a depth image of the head's
#: bounding box this many pixels wide ...
PROFILE_RESOLUTION = 96
#: ... along the nearest surface of the columns within this share of the head's width of its
#: middle (the symmetry plane: the nose, lips and chin) ...
PROFILE_BAND = 0.1
#: ... and a row's prominence is how far the profile recedes on both sides of it within this
#: share of the head's height (a nose tip: its bridge above, the lip below; a back of the skull
#: recedes slowly, a sphere's by 0.01 of its height).
PROFILE_REACH = 0.1
#: One side of a head is taken for its face by its shape when its profile is this many times as
#: prominent as the other side's (:func:`shape_facing`). On the stylized corpus of seeds 0 and 2
#: (``benchmarks/turned.py``, upright) and the shared heads (``igea``, ``ogre_head``,
#: ``homer_head``, and the heads found on ``ogre_body`` and ``homer_body``) the face's is 1.65 to
#: 16 times the back's but for ``igea`` (0.86: its hair) and seed 0's ICT caricature (0.96); no
#: back is more than 1.16 times its face's: chosen between the two (their geometric mean).
PROFILE_RATIO = 1.4


def _twin(frame: np.ndarray) -> np.ndarray:
    """``frame`` turned 180 degrees about its up (its +y row)."""
    return np.stack([-frame[0], frame[1], -frame[2]])


def profile_prominence(mesh: FaceMesh, frame: np.ndarray) -> float:
    """How sharply the midline profile of ``mesh`` seen along ``frame`` (a rotation, its +z the
    view) stands out: the largest, over the rows of its depth image, of how far the nearest
    surface of the middle columns (:data:`PROFILE_BAND`) recedes on both sides of the row
    within :data:`PROFILE_REACH` of the head's height, in head heights. A face's nose tip, lips
    and chin stand out of it; the back of a skull is a smooth arc (0.005 to 0.025 on the tuning
    heads, their faces 0.022 to 0.18)."""
    from numpy.lib.stride_tricks import sliding_window_view

    from facerig.method.depth import bbox_framing, render_depth, rotated_view
    from facerig.method.orient import rotation_orientation

    orient = rotation_orientation(frame)
    mesh_c = rotated_view(mesh, orient.rotation)
    try:
        image = render_depth(mesh_c, bbox_framing(mesh_c, PROFILE_RESOLUTION), orient)
    except InputError:
        return 0.0
    rows, cols = np.nonzero(image.mask.any(axis=1))[0], np.nonzero(image.mask.any(axis=0))[0]
    height, width = rows[-1] - rows[0] + 1, cols[-1] - cols[0] + 1
    middle = np.abs(np.arange(image.resolution) - 0.5 * (cols[0] + cols[-1])) <= PROFILE_BAND * width
    depth = np.where(image.mask, image.depth, np.inf)[rows[0] : rows[-1] + 1][:, middle].min(axis=1)
    profile = np.where(np.isfinite(depth), depth, np.nan) * (image.resolution / height)
    reach = max(1, int(round(PROFILE_REACH * height)))
    if len(profile) < 2 * reach + 1:
        return 0.0
    windows = sliding_window_view(profile, reach + 1)  # windows[i] = profile[i : i + reach + 1]
    # fmax ignores NaN (a row the middle columns miss) and gives NaN for a window of them alone,
    # as nanmax does but without its warning
    above = np.fmax.reduce(windows[: len(profile) - 2 * reach], axis=1)  # rows i - reach .. i
    below = np.fmax.reduce(windows[reach:], axis=1)  # rows i .. i + reach
    rise = np.minimum(above, below) - profile[reach : len(profile) - reach]
    rise = rise[np.isfinite(rise)]
    return float(rise.max()) if len(rise) else 0.0


def shape_facing(mesh: FaceMesh, frame: np.ndarray) -> float:
    """The log of how many times as prominent the midline profile of ``mesh`` is seen along
    ``frame`` as seen from the other side (:func:`profile_prominence`): positive when the face
    looks along the frame's +z, negative when away from it; 0 when neither profile stands out."""
    own, other = profile_prominence(mesh, frame), profile_prominence(mesh, _twin(frame))
    if max(own, other) <= 0.0:
        return 0.0
    return float(np.log(max(own, 1e-9) / max(other, 1e-9)))


#: A neck cut (:func:`neck_vote`'s tests) whose centre lies this share of the head's diagonal or
#: more behind the middle of its bounding box along a frame's view says which side the face is
#: (:func:`neck_behind`): on the stylized corpus of seeds 0 and 2 the cuts of the ICT, MakeHuman
#: and cartoon heads lie 0.067 to 0.129 behind it, the shared ``ogre_head``'s 0.084; ``homer_head``'s
#: 0.023 in front of it (his neck under his chin; his profile says it): chosen between.
NECK_BEHIND = 0.045


def _opening(mesh: FaceMesh, evidence: AuthoredEvidence | None) -> Opening | None:
    """The largest opening of ``mesh``: the one ``evidence`` (of the same mesh) holds when it
    was looked for there, else found."""
    if evidence is not None and evidence.opening_sought:
        return evidence_opening(evidence)
    return largest_opening(mesh)


def neck_behind(mesh: FaceMesh, frame: np.ndarray, plane, evidence: AuthoredEvidence | None = None) -> float:
    """How far behind the middle of ``mesh``'s bounding box, along ``frame``'s view (its +z,
    in diagonals), the centre of its neck cut lies: the largest opening when it passes the
    tests of :func:`neck_vote` (deep, flat, across the symmetry ``plane``); NaN otherwise.
    ``evidence``: the up-axis judgement's of ``mesh``, whose opening is not looked for again."""
    opening = _opening(mesh, evidence)
    if opening is None or not neck_like(opening.depth, opening.beyond, abs(float(opening.normal @ plane.normal))):
        return float("nan")
    lo, hi = mesh.bounds
    return float((0.5 * (lo + hi) - opening.centre) @ frame[2]) / max(mesh.diagonal, 1e-30)


def facing_cue(mesh: FaceMesh, frame: np.ndarray, plane, evidence: AuthoredEvidence | None = None) -> int:
    """Which side of a head alone its own shape says is the face: +1 the side ``frame`` looks
    at (its +z towards the viewer), -1 its twin's, 0 neither. The midline profile says it first
    (:func:`shape_facing`, :data:`PROFILE_RATIO`), else a neck cut behind the head's middle
    (:func:`neck_behind`, :data:`NECK_BEHIND`; the opening ``evidence`` holds, when given)."""
    cue = shape_facing(mesh, frame)
    if abs(cue) >= np.log(PROFILE_RATIO):
        return 1 if cue > 0 else -1
    behind = neck_behind(mesh, frame, plane, evidence)
    if np.isfinite(behind) and abs(behind) >= NECK_BEHIND:
        return 1 if behind > 0 else -1
    return 0


def facing_back(
    frame: np.ndarray, plane, score, mesh: FaceMesh | None = None, evidence: AuthoredEvidence | None = None
) -> np.ndarray:
    """``frame`` (the file's, a rotation), or its twin turned 180 degrees about its up when the
    head faces the other way in its file: the head's symmetry ``plane`` lies across the frame's
    side-to-side axis (within :data:`facerig.method.pose.ALIGNED_PLANE_DEG`; so it does for the
    back of the head) and the twin registers :data:`BACK_GAIN` better by ``score``
    (:func:`facerig.method.hypotheses.pose_scorer` with no declared frame, ``with_concave``: the back of a
    head curves inwards on little of its window and loses up to
    :data:`facerig.method.hypotheses.NO_FACE_PENALTY`). When the head's own shape (``mesh``) says the twin is
    the face (:func:`facing_cue`: its profile :data:`PROFILE_RATIO` times as prominent, or its
    neck cut in front of its middle), the twin is taken unless the file's frame registers
    :data:`BACK_GAIN` better: a procedural creature seen from its smooth back registers about as
    well as from its face, an ICT caricature from its back 0.10 better. When the shape says the
    file's frame is the face, the file's frame stays whatever the registration says: an ICT whole
    head (8k triangles), upright and its profile 6.9 times its back's, registered 0.039 from its
    face against 0.269 from its back at the pose search's resolution and was rigged from its back
    (its feature points 35 % of the diagonal off); no back of a tuning head is more than 1.16
    times as prominent as its face (:data:`PROFILE_RATIO`).

    Tools differ in the way a model faces (glTF: +z; others -z, or +y or -y when Z is up): a head
    exported facing -z was seen from its back, the file frame's prior keeping it there (an ICT
    head: its back registers 0.27 against its face's 0.49, less than the prior's 0.5).

    For a head alone only (:func:`facerig.method.headpose.target_pose`): the head cut from a body has the
    body's shoulders and neck in its back view, and the procedural monkey-like creature upright
    on a body registers 0.15 better from its back than from its face (see :func:`body_facing`).

    A head turned 90 degrees about its up in its file (its plane along the frame's view: the
    file's frame sees its side, :func:`facerig.method.pose.turned_about_up`) is judged the same
    way between the two frames that see its face and its back (:func:`facing_sideways`).
    ``evidence``: the up-axis judgement's (:func:`authored_evidence`), whose opening is reused."""
    if not plane_aligned(plane, frame[0]):
        return facing_sideways(frame, plane, score, mesh, evidence)
    twin = _twin(frame)
    cue = facing_cue(mesh, frame, plane, evidence) if mesh is not None else 0
    if cue > 0:  # the head's shape and the file agree
        log.debug("facing: the head's shape says the file's frame is its face")
        return frame
    (own, _, own_concave), (other, _, other_concave) = score([frame, twin])
    log.debug(
        "facing: the file's frame registers %.3f, curves inwards on %.3f; its back twin %.3f, %.3f; shape %d",
        own,
        own_concave,
        other,
        other_concave,
        cue,
    )
    own = own if np.isfinite(own) else -np.inf
    other = other if np.isfinite(other) else -np.inf
    if cue < 0:  # the shape says the twin is the face: the file's frame must win clearly
        return frame if own >= other + BACK_GAIN else twin
    return twin if np.isfinite(other) and other >= own + BACK_GAIN else frame


#: A whole character faces the way its feet point and its head leans: :func:`body_forward`
#: over the head's height. On the shared ``ogre_body``, ``beast_body`` and ``homer_body`` it is
#: 0.40, 0.64 and 0.08 (Homer's belly reaches as far forward as his head), on the procedural
#: hunched bodies of ``benchmarks/locate.py`` (seeds 0 and 2) 0.24 to 0.35, on the upright ones
#: (no feet, the head above the torso) 0.01 to 0.06: a body votes from this on, and below it the
#: head's own profile does (:func:`shape_facing`: Homer's face 5.1 times as prominent as his
#: back, the upright procedural bodies' 3.3 to 13), else the body's frame stays.
BODY_FORWARD = 0.1
#: The feet are the lowest this share of the character's height, the shins the band above them.
FEET_BAND = 0.04
SHIN_BAND = (0.08, 0.2)


def body_forward(mesh: FaceMesh, head: np.ndarray, frame: np.ndarray) -> float:
    """How far forward (along ``frame``'s +z, its up the +y) the character ``mesh`` leans and
    points, over its head's height: the feet's centre (the lowest :data:`FEET_BAND` of its height,
    by area) ahead of the shins' (:data:`SHIN_BAND`), plus the head's (``head``, its triangles)
    ahead of the rest of the body's. Positive when the character faces +z."""
    centres = mesh.vertices[mesh.triangles].mean(axis=1)
    area = mesh.triangle_areas
    height, ahead = centres @ frame[1], centres @ frame[2]
    head = np.asarray(head, dtype=bool)
    head_height = float(np.ptp(height[head])) if head.any() else 0.0
    if head.all() or not head.any() or head_height <= 0 or not area[head].sum() or not area[~head].sum():
        return 0.0
    lifted = (height - height.min()) / max(float(np.ptp(height)), 1e-30)

    def centre(sel):
        return float(np.average(ahead[sel], weights=area[sel])) if area[sel].sum() > 0 else float("nan")

    feet = centre(lifted <= FEET_BAND) - centre((lifted >= SHIN_BAND[0]) & (lifted <= SHIN_BAND[1]))
    lean = centre(head) - centre(~head)
    return (float(np.nan_to_num(feet)) + lean) / head_height


def body_facing(frame: np.ndarray, plane, mesh: FaceMesh, head: np.ndarray, head_mesh: FaceMesh) -> np.ndarray:
    """The frame of a head cut from a whole character (``mesh``, the head its ``head``
    triangles, ``head_mesh`` their mesh): ``frame`` (the body's), or its twin turned 180 degrees
    about its up when the character faces away in its file: its symmetry ``plane`` across the
    frame's side-to-side axis, and the body (:func:`body_forward`, when :data:`BODY_FORWARD` or
    more either way) or else the head's profile (:func:`shape_facing`, :data:`PROFILE_RATIO`)
    says so. The registration does not decide: the back of a head on a body shows its neck and
    shoulders, and the procedural monkey-like creature upright on a body registers 0.15 better
    from its back than from its face.

    A character turned 90 degrees about its up in its file (its plane along the frame's view,
    :func:`facerig.method.pose.turned_about_up`) gets the one of the two frames that see its face
    and its back that the same cues say is the face; ``frame`` when they do not say (the pose
    search then registers both). By the registration alone, the procedural human on an upright
    body of ``benchmarks/turned.py --bodies`` seed 0 was seen from its back and refused ("no face
    found") turned 90 and 270 degrees, as it is not turned 0 or 180."""
    if plane_aligned(plane, frame[0]):
        return frame if _body_cue(frame, mesh, head, head_mesh) >= 0 else _twin(frame)
    turned = turned_about_up(frame, [plane])
    cue = _body_cue(turned[0], mesh, head, head_mesh) if turned else 0
    return frame if cue == 0 else turned[0] if cue > 0 else turned[1]


def _body_cue(frame: np.ndarray, mesh: FaceMesh, head: np.ndarray, head_mesh: FaceMesh) -> int:
    """Which way the character faces by :func:`body_forward` (from :data:`BODY_FORWARD` on,
    either way), else by its head's profile (:func:`shape_facing`, :data:`PROFILE_RATIO`): +1
    along ``frame``'s view, -1 away from it, 0 neither."""
    forward = body_forward(mesh, head, frame)
    cue = shape_facing(head_mesh, frame) if abs(forward) < BODY_FORWARD else 0.0
    log.debug("body facing: forward %.3f, head profile %.3f", forward, cue)
    if forward <= -BODY_FORWARD or cue <= -np.log(PROFILE_RATIO):
        return -1
    return 1 if forward >= BODY_FORWARD or cue >= np.log(PROFILE_RATIO) else 0


def facing_sideways(
    frame: np.ndarray, plane, score, mesh: FaceMesh | None = None, evidence: AuthoredEvidence | None = None
) -> np.ndarray:
    """For a head alone turned 90 degrees about its up in its file: of the two axis-aligned
    frames that keep ``frame``'s up and see the head's face or its back
    (:func:`facerig.method.pose.turned_about_up` of ``plane``), the one its shape says is the
    face (:func:`facing_cue`), unless the other registers :data:`BACK_GAIN` better by ``score``;
    ``frame`` itself when the shape does not say (the pose search then registers both, as
    before) or the head is not turned so. The registration alone took the back of seed 2's ICT
    caricature (``benchmarks/turned.py``, turned 90 and 270 degrees: its back registers 0.10
    better than its face, whose profile is 1.6 times as prominent)."""
    turned = turned_about_up(frame, [plane])
    if not turned or mesh is None:
        return frame
    cue = facing_cue(mesh, turned[0], plane, evidence)
    if cue == 0:
        return frame
    face, back = turned if cue > 0 else turned[::-1]
    (own, _, _), (other, _, _) = score([face, back])
    log.debug("facing sideways: the shape's face registers %.3f, its back %.3f", own, other)
    own = own if np.isfinite(own) else -np.inf
    return back if np.isfinite(other) and other >= own + BACK_GAIN else face


def remembered_scores(score):
    """``score`` (:func:`facerig.method.hypotheses.pose_scorer`) remembering each rotation's score: the
    file's frame is scored by :func:`authored_frame` and again by :func:`facing_back`."""
    seen: dict = {}

    def remembered(rotations):
        keys = [np.asarray(r, dtype=np.float64).round(12).tobytes() for r in rotations]
        todo = [(k, r) for k, r in zip(keys, rotations) if k not in seen]
        for (k, _), value in zip(todo, score([r for _, r in todo]) if todo else []):
            seen[k] = value
        return [seen[k] for k in keys]

    return remembered
