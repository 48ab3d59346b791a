"""Retargeting a capture to a rig: which curve drives which shape or joint, and how.

- **Shapes**: a curve named like one of the rig's shapes (any case: ``EyeBlinkLeft`` drives
  ``eyeBlinkLeft``) is that shape's weight, as given.
- **Head**: ``headYaw``, ``headPitch``, ``headRoll`` (radians) rotate the rig's ``head`` joint,
  else its ``neck`` joint, else its root -- the root about a pivot behind the jaw (half a face
  height behind the jaw corners' midpoint), where a neck would turn it. Yaw turns about the
  face's up axis (positive: towards the face's own left), pitch about its left axis (positive:
  the face looks down), roll about its facing axis (positive: the top of the head tilts to the
  face's own right); the rotation is yaw, then pitch, then roll, each about the face's own axes.
- **Eyes**: ``leftEyeYaw/Pitch/Roll`` and ``rightEye...`` rotate the joints named ``eye_l`` /
  ``eye_r`` (or ``eye.L`` as MakeHuman names them, ``eye_left``, ``left_eye``, ``lefteye``,
  ``eyeball_l``, any case) about
  themselves, with the same axes.
- **Feature points**: tracks of the standard feature points move the rig's joints of the same
  name. Positions (the capture's own frame and units) are first freed of the head's rigid
  motion (fitted on the eye corners and the nose, which an expression hardly moves; that motion
  drives the head joint as above), then taken as offsets from the capture's rest, rotated into
  the rig's frame (the rotation that best aligns the capture's rest points with the rig's) and
  scaled to the rig's face: across by the ratio of the inter-ocular distances (between the eye
  centres), up and down by the ratio of the face heights (brow line to chin), in depth by
  their mean. Offsets without a rest are taken in the rig's frame and units as they are.

Anything else has no target and is reported; a capture none of whose curves or points has a
target is an :class:`~facerig.errors.InputError`.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from scipy.spatial.transform import Rotation

from facerig.capture.curves import ARKIT_NAMES, ROTATION_NAMES, Capture
from facerig.conventions import FP_NAMES, ROOT_JOINT
from facerig.errors import InputError
from facerig.skinning.animation import ShapeAnimation
from facerig.skinning.skeleton import JointAnimation, Skeleton, rest_matrices

#: Joint names (lower case) a head rotation drives, the first found.
HEAD_JOINTS = ("head", "neck")
#: Joint names (lower case) each eye's rotation drives.
EYE_JOINTS = {
    "leftEye": ("eye_l", "eye.l", "eye_left", "left_eye", "lefteye", "eyeball_l"),
    "rightEye": ("eye_r", "eye.r", "eye_right", "right_eye", "righteye", "eyeball_r"),
}
#: Feature points the head's rigid motion is fitted on.
RIGID_POINTS = ("eye_inner_l", "eye_inner_r", "eye_outer_l", "eye_outer_r", "nose_tip", "nostril_l", "nostril_r")


@dataclass(frozen=True, eq=False)
class Drive:
    """What a capture does to a rig.

    Attributes
    ----------
    joints : JointAnimation or None
        Tracks of the driven joints.
    shapes : ShapeAnimation or None
        Weights of every shape of the rig (undriven ones stay 0).
    drove : dict of str to str
        Curve or point -> what it drove (``"shape jawOpen"``, ``"joint root rotation"``...).
    no_target : tuple of str
        Curves and points that drove nothing.
    unknown : tuple of str
        Those of ``no_target`` that are no ARKit curve, rotation or standard feature point.
    notes : tuple of str
        How the motion was retargeted (scales, pivot), for the report.
    """

    joints: JointAnimation | None
    shapes: ShapeAnimation | None
    drove: dict = field(default_factory=dict)
    no_target: tuple = ()
    unknown: tuple = ()
    notes: tuple = ()


@dataclass(frozen=True)
class FaceFrame:
    """The face's own axes in a rig's (or a capture's) coordinates and its size."""

    left: np.ndarray
    up: np.ndarray
    facing: np.ndarray
    inter_ocular: float
    height: float

    @property
    def axes(self) -> np.ndarray:
        """(3, 3): rows left, up, facing."""
        return np.stack([self.left, self.up, self.facing])


def face_frame(points: dict, fallback_up=(0.0, 1.0, 0.0), fallback_facing=(0.0, 0.0, 1.0)) -> FaceFrame:
    """The face's axes and size from its feature points: left from the right eye's centre to the
    left's, up from the chin to the brow line (made square to left), facing = left x up; the
    fallback axes where those points are missing."""
    p = {k: np.asarray(v, dtype=np.float64) for k, v in points.items()}

    def mean(names):
        got = [p[n] for n in names if n in p]
        return np.mean(got, axis=0) if len(got) == len(names) else None

    eye_l, eye_r = mean(("eye_inner_l", "eye_outer_l")), mean(("eye_inner_r", "eye_outer_r"))
    brow = mean(("brow_inner_l", "brow_inner_r", "brow_outer_l", "brow_outer_r"))
    chin = p.get("chin")
    up = np.asarray(fallback_up, dtype=np.float64)
    facing = np.asarray(fallback_facing, dtype=np.float64)
    left = np.cross(up, facing)
    iod = height = None
    if eye_l is not None and eye_r is not None and np.linalg.norm(eye_l - eye_r) > 0:
        left = (eye_l - eye_r) / np.linalg.norm(eye_l - eye_r)
        iod = float(np.linalg.norm(eye_l - eye_r))
    if brow is not None and chin is not None and np.linalg.norm(brow - chin) > 0:
        height = float(np.linalg.norm(brow - chin))
        u = brow - chin
        u = u - left * (u @ left)
        if np.linalg.norm(u) > 0:
            up = u / np.linalg.norm(u)
    facing = np.cross(left, up)
    facing /= np.linalg.norm(facing)
    up = np.cross(facing, left)
    spread = _spread(p)
    return FaceFrame(left, up, facing, iod or spread, height or spread)


def _spread(points: dict) -> float:
    if len(points) < 2:
        return 1.0
    a = np.stack(list(points.values()))
    return float(np.sqrt(((a - a.mean(axis=0)) ** 2).sum(axis=1).mean())) or 1.0


def rotation_matrices(yaw, pitch, roll, frame: FaceFrame) -> np.ndarray:
    """(F, 3, 3) rotations in the rig's coordinates: yaw about the face's up axis, then pitch
    about its left axis, then roll about its facing axis (intrinsic)."""
    yaw, pitch, roll = (np.asarray(a, dtype=np.float64) for a in (yaw, pitch, roll))
    local = Rotation.from_euler("YXZ", np.stack([yaw, pitch, roll], axis=1)).as_matrix()  # in (left, up, facing)
    basis = frame.axes.T  # columns: left, up, facing
    return basis[None] @ local @ basis.T[None]


def retarget(capture: Capture, rig) -> Drive:
    """The :class:`Drive` of ``capture`` on ``rig`` (a RigResult read back or made)."""
    sk = Skeleton.of(rig)
    shapes = getattr(rig, "shapes", None)
    shape_names = tuple(shapes.names) if shapes is not None else ()
    by_lower = {n.lower(): n for n in shape_names}
    joints_lower = {n.lower(): n for n in sk.names}
    rig_points = {n: sk.positions[sk.names.index(n)] for n in FP_NAMES if n in sk.names}
    frame = face_frame(rig_points, _axis(getattr(rig, "up", "+y")), _axis(getattr(rig, "facing", "+z")))
    drove, no_target, notes = {}, [], []
    n = capture.n_frames

    weights = np.zeros((n, len(shape_names)))
    for curve, values in capture.curves.items():
        target = by_lower.get(curve.lower())
        if target is not None:
            weights[:, shape_names.index(target)] = values
            drove[curve] = f"shape {target}"
    rotations: dict = {}  # joint -> (F, 3, 3) rotation about its pivot
    pivots: dict = {}
    head = next(
        (joints_lower[h] for h in HEAD_JOINTS if h in joints_lower), ROOT_JOINT if ROOT_JOINT in sk.names else None
    )
    angles = {k: capture.curves[k] for k in ROTATION_NAMES if k in capture.curves}
    for part, joint in (("head", head), *((e, _eye_joint(e, joints_lower)) for e in EYE_JOINTS)):
        names = [f"{part}{a}" for a in ("Yaw", "Pitch", "Roll")]
        given = [k for k in names if k in angles]
        if not given:
            continue
        if joint is None:
            no_target.extend(given)
            continue
        yaw, pitch, roll = (angles.get(k, np.zeros(n)) for k in names)
        rotations[joint] = rotation_matrices(yaw, pitch, roll, frame)
        drove.update({k: f"joint {joint} rotation" for k in given})
    if head == ROOT_JOINT and head in rotations:
        pivots[head] = _neck_pivot(rig_points, frame, sk)
        notes.append("head rotations turn the root about a pivot half a face height behind the jaw")

    offsets = {}
    if capture.points:
        offsets, head_rot, point_notes = _point_offsets(capture, rig_points, frame)
        notes.extend(point_notes)
        for name in capture.points:
            if name in offsets and name in sk.names:
                drove[name] = f"joint {name} translation"
            else:
                no_target.append(name)
        offsets = {k: v for k, v in offsets.items() if k in sk.names}
        if head_rot is not None and head is not None and head not in rotations:
            rotations[head] = head_rot
            if head == ROOT_JOINT:
                pivots[head] = _neck_pivot(rig_points, frame, sk)
            drove["(head motion of the points)"] = f"joint {head} rotation"
    no_target.extend(c for c in capture.curves if c not in drove and c not in no_target)
    if not drove:
        what = ", ".join(sorted(no_target)[:6]) + (" ..." if len(no_target) > 6 else "")
        raise InputError(f"nothing in the capture drives this rig (its names: {what})", capture.source)
    known = set(ARKIT_NAMES) | set(ROTATION_NAMES) | set(FP_NAMES)
    return Drive(
        joints=_joint_animation(sk, capture.times, rotations, pivots, offsets),
        shapes=ShapeAnimation(shape_names, capture.times, weights)
        if any(v.startswith("shape") for v in drove.values())
        else None,
        drove=drove,
        no_target=tuple(no_target),
        unknown=tuple(c for c in no_target if c not in known),
        notes=tuple(notes),
    )


def _axis(name: str) -> np.ndarray:
    v = np.zeros(3)
    if isinstance(name, str) and len(name) == 2 and name[1] in "xyz":
        v["xyz".index(name[1])] = -1.0 if name[0] == "-" else 1.0
    else:
        v[1] = 1.0
    return v


def _eye_joint(part: str, joints_lower: dict) -> str | None:
    return next((joints_lower[n] for n in EYE_JOINTS[part] if n in joints_lower), None)


def _neck_pivot(rig_points: dict, frame: FaceFrame, sk: Skeleton) -> np.ndarray:
    """Where a neck would turn the head: half a face height behind the jaw corners' midpoint
    (the root's own position when the rig lacks them)."""
    if "jaw_l" in rig_points and "jaw_r" in rig_points:
        return (rig_points["jaw_l"] + rig_points["jaw_r"]) / 2 - 0.5 * frame.height * frame.facing
    return sk.positions[sk.names.index(ROOT_JOINT)]


def _kabsch(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """The rotation R minimising ``|R a_i - b_i|`` over centred point sets (rows)."""
    h = (a - a.mean(axis=0)).T @ (b - b.mean(axis=0))
    u, _, vt = np.linalg.svd(h)
    d = np.sign(np.linalg.det(vt.T @ u.T)) or 1.0
    return vt.T @ np.diag([1.0, 1.0, d]) @ u.T


def _point_offsets(capture: Capture, rig_points: dict, frame: FaceFrame):
    """Offsets of the tracked points in the rig's frame and units, the head's rotation (F, 3, 3)
    in the rig's frame when the points carry one, and notes."""
    notes = []
    n = capture.n_frames
    tracks = capture.points
    if capture.point_mode == "offsets" and not capture.neutral:
        notes.append("point offsets taken in the rig's frame and units (the capture gives no rest)")
        return {k: v.copy() for k, v in tracks.items()}, None, notes
    rest = {k: np.asarray(capture.neutral[k], dtype=np.float64) for k in tracks if k in capture.neutral}
    if capture.point_mode == "offsets":
        positions = {k: rest[k] + v for k, v in tracks.items() if k in rest}
    else:
        positions = tracks
        rest.update({k: v[0] for k, v in tracks.items() if k not in rest})
    common = [k for k in positions if k in rig_points]
    if len(common) < 3:
        raise InputError(
            f"feature-point positions need at least 3 of the rig's feature points to be retargeted "
            f"(the capture has {sorted(tracks)})",
            capture.source,
        )
    cap_frame = face_frame({k: rest[k] for k in common})
    align = _kabsch(np.stack([rest[k] for k in common]), np.stack([rig_points[k] for k in common]))
    # the head's rigid motion, on the points an expression hardly moves
    stable = [k for k in RIGID_POINTS if k in positions]
    head_rot = None
    rigid = np.broadcast_to(np.eye(3), (n, 3, 3)).copy()
    shift = np.zeros((n, 3))
    if len(stable) >= 3:
        a = np.stack([rest[k] for k in stable])
        for f in range(n):
            b = np.stack([positions[k][f] for k in stable])
            r = _kabsch(a, b)
            rigid[f], shift[f] = r, b.mean(axis=0) - r @ a.mean(axis=0)
        angle = np.degrees(Rotation.from_matrix(rigid).magnitude()).max()
        if angle > 0.5:
            head_rot = align[None] @ rigid @ align.T[None]
            notes.append(f"the points' rigid head motion (up to {angle:.1f} degrees) drives the head joint")
    sx = frame.inter_ocular / cap_frame.inter_ocular
    sy = frame.height / cap_frame.height
    scale = frame.axes.T @ np.diag([sx, sy, (sx + sy) / 2]) @ frame.axes
    notes.append(f"point motion scaled by {sx:.4g} across (inter-ocular distance) and {sy:.4g} up (face height)")
    out = {}
    for k, p in positions.items():
        local = np.einsum("fji,fj->fi", rigid, p - shift) - rest[k]  # R^T (p - t) - rest
        out[k] = local @ align.T @ scale.T
    return out, head_rot, notes


def _joint_animation(sk: Skeleton, times, rotations: dict, pivots: dict, offsets: dict) -> JointAnimation | None:
    """Tracks of the rotated joints (about their pivots) and the translated ones."""
    names = [n for n in sk.names if n in rotations or n in offsets]
    if not names:
        return None
    rest = rest_matrices(sk)[:, :3, 3]
    f = len(times)
    t = np.zeros((f, len(names), 3))
    q = np.zeros((f, len(names), 4)) + [0, 0, 0, 1]
    for a, name in enumerate(names):
        j = sk.names.index(name)
        t[:, a] = rest[j] + offsets.get(name, np.zeros((f, 3)))
        if name in rotations:
            r = rotations[name]
            q[:, a] = Rotation.from_matrix(r).as_quat()
            if name in pivots:  # turn about the pivot: T(rest) T(p) R T(-p), p relative to the joint
                p = pivots[name] - sk.positions[j]
                t[:, a] += p - r @ p
    return JointAnimation(tuple(names), times, t, q)
