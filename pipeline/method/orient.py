"""Step 2 — orient: bring a mesh into the canonical frame of the method.

Canonical frame: the face looks along +z (towards the viewer of the frontal depth image), +y is
up and +x is the subject's left (right-handed). A mesh is described by the axis its face looks
along (``facing``) and its up axis (``up``); :func:`frame_rotation` gives the rotation from its
coordinates to the canonical ones. Only rotations are applied: units and scale are untouched.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from facerig.errors import InputError

AXES = {
    "+x": (1.0, 0.0, 0.0),
    "-x": (-1.0, 0.0, 0.0),
    "+y": (0.0, 1.0, 0.0),
    "-y": (0.0, -1.0, 0.0),
    "+z": (0.0, 0.0, 1.0),
    "-z": (0.0, 0.0, -1.0),
}


def parse_axis(axis: str, what: str = "axis") -> np.ndarray:
    """``"+z"``, ``"-y"``, ``"x"`` ... as a unit vector."""
    key = axis.strip().lower()
    if key in ("x", "y", "z"):
        key = "+" + key
    if key not in AXES:
        raise InputError(f"bad {what} '{axis}' (expected one of {', '.join(AXES)})")
    return np.array(AXES[key])


def default_up(facing: str, file_up_axis: str = "Y") -> str:
    """The up axis to assume: the file's declared up axis unless the face looks along it."""
    f = parse_axis(facing, "facing axis")
    up = "+z" if str(file_up_axis).upper() == "Z" else "+y"
    if abs(float(f @ parse_axis(up))) > 0.5:
        up = "+z" if up == "+y" else "+y"
    return up


def default_facing(file_up_axis: str = "Y") -> str:
    """The facing axis to assume: +z for Y-up files, -y for Z-up files (the DCC front view)."""
    return "-y" if str(file_up_axis).upper() == "Z" else "+z"


def frame_rotation(facing: str = "+z", up: str = "+y") -> np.ndarray:
    """Rotation matrix ``R`` with ``canonical = R @ p`` for a mesh facing ``facing``, up ``up``."""
    f = parse_axis(facing, "facing axis")
    u = parse_axis(up, "up axis")
    if abs(float(f @ u)) > 1e-9:
        raise InputError(f"facing axis {facing} and up axis {up} must be perpendicular")
    left = np.cross(u, f)  # canonical x: y × z = x
    return np.stack([left, u, f])  # rows: where each canonical axis points in mesh coords


#: Rows per block of :func:`rows_times`.
ROW_BLOCK = 4096


def rows_times(points, matrix: np.ndarray) -> np.ndarray:
    """``points @ matrix`` for many rows of a few coordinates (points turned by a 3x3), in
    blocks of :data:`ROW_BLOCK` rows.

    Each row's result is the same as the product in one call (the products of a row do not
    depend on the others), but a block is too small for BLAS to start its threads: for three
    columns those cost far more than they save (a scan's 134k vertices turned 20 times faster
    on two busy cores), and the pose search turns the target dozens of times.
    """
    points = np.asarray(points, dtype=np.float64)
    matrix = np.asarray(matrix, dtype=np.float64)
    if points.ndim != 2 or len(points) <= ROW_BLOCK:
        return points @ matrix
    out = np.empty((len(points), matrix.shape[1]), dtype=np.float64)
    for start in range(0, len(points), ROW_BLOCK):
        np.matmul(points[start : start + ROW_BLOCK], matrix, out=out[start : start + ROW_BLOCK])
    return out


@dataclass(frozen=True)
class Orientation:
    """How a mesh's coordinates map to the canonical frame: ``canonical = R @ p``."""

    facing: str
    up: str
    rotation: np.ndarray

    def to_canonical(self, points: np.ndarray) -> np.ndarray:
        return rows_times(points, self.rotation.T)

    def from_canonical(self, points: np.ndarray) -> np.ndarray:
        return rows_times(points, self.rotation)


def orientation(facing: str | None = None, up: str | None = None, file_up_axis: str = "Y") -> Orientation:
    """The :class:`Orientation` for the given axes (defaults follow the file's up axis)."""
    facing = facing or default_facing(file_up_axis)
    up = up or default_up(facing, file_up_axis)
    return Orientation(facing, up, frame_rotation(facing, up))


def nearest_axis(vector) -> str:
    """The name of the axis of :data:`AXES` nearest a direction."""
    v = np.asarray(vector, dtype=np.float64)
    return max(AXES, key=lambda name: float(np.dot(AXES[name], v)))


def rotation_orientation(rotation) -> Orientation:
    """The :class:`Orientation` of any rotation ``canonical = R @ p`` (not only the 24 of the
    axes): ``facing`` and ``up`` name the axes nearest the face's view and up directions (for
    the report), the rotation is used as given."""
    r = np.asarray(rotation, dtype=np.float64).reshape(3, 3)
    if not np.allclose(r @ r.T, np.eye(3), atol=1e-6) or np.linalg.det(r) < 0:
        raise InputError("the pose must be a rotation (orthonormal, determinant +1)")
    facing = nearest_axis(r[2])
    up = max(
        (a for a in AXES if abs(float(np.dot(AXES[a], AXES[facing]))) < 0.5), key=lambda a: float(np.dot(AXES[a], r[1]))
    )
    return Orientation(facing, up, r)


def rotation_angle(a, b) -> float:
    """The angle (degrees) of the rotation between two rotation matrices."""
    m = np.asarray(a, dtype=np.float64) @ np.asarray(b, dtype=np.float64).T
    return float(np.degrees(np.arccos(np.clip((np.trace(m) - 1.0) / 2.0, -1.0, 1.0))))


def axis_frames() -> list[tuple[str, str, np.ndarray]]:
    """The 24 axis-aligned frames: ``(facing, up, rotation)`` for every perpendicular pair."""
    return [(f, u, frame_rotation(f, u)) for f in AXES for u in AXES if abs(float(np.dot(AXES[f], AXES[u]))) < 0.5]
