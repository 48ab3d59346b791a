"""The options of :func:`facerig.rig_face`: one frozen dataclass that checks itself.

>>> from facerig import RigOptions                                   # doctest: +SKIP
>>> opts = RigOptions(resolution=384, sequence="gaussian:0.1,laplacian_gaussian:0.03")  # doctest: +SKIP
>>> opts.sequence                                                    # doctest: +SKIP
(Step(descriptor='gaussian', radius=0.1), Step(descriptor='laplacian_gaussian', radius=0.03))
>>> dataclasses.replace(opts, max_influences=4)                      # doctest: +SKIP

Every option is checked when the options are made (a bad value raises
:class:`~facerig.errors.InputError`), so a rig never fails half-way on one.
"""

from __future__ import annotations

import math
import operator
from collections.abc import Mapping
from dataclasses import dataclass, field
from types import MappingProxyType

import numpy as np

from facerig.confidence import MIN_CONFIDENCE, WARN_CONFIDENCE
from facerig.errors import InputError
from facerig.method.descriptors import DEFAULT_SEQUENCE, Step, as_sequence
from facerig.method.register import RegisterOptions
from facerig.method.shapes import SHAPE_METHODS, parse_shape_choice

#: The value of ``facing`` and ``up`` that asks for the pose to be found.
AUTO = "auto"
FRAMINGS = ("face", "bbox")
PROJECTIONS = ("closest", "spherical")
FP_TRANSFERS = ("rbf3d", "rbf2d")
#: The smallest depth image the method works on (pixels a side).
MIN_RESOLUTION = 32
_NON_NEGATIVE = ("rbf_smoothing", "max_shift", "shift_per_radius", "min_separation", "min_distance", "warp_smoothing")


@dataclass(frozen=True)
class RigOptions:
    """How :func:`facerig.rig_face` rigs a face; every field has the method's default.

    Attributes
    ----------
    resolution : int
        Depth image size in pixels (default 512, as in the paper; at least 32).
    facing, up : str or None
        The target's facing and up axes (``"+z"``, ``"-y"``, ...). ``"auto"`` (the default for
        both): the pose is found from the geometry, any rotation
        (:mod:`facerig.method.pose`). ``None``: from the file's up axis (see
        :func:`facerig.method.orient.orientation`). One axis given and the other ``"auto"``:
        the other follows the file's up axis. Given axes are kept, and checked: a rig whose
        given pose the search finds clearly wrong gets a low confidence.
    depth_parts : tuple of str
        Target parts to image (default: all).
    framing : {"face", "bbox"}
        How both depth images are framed (see :func:`facerig.method.depth.frame_face`).
    sequence : tuple of Step
        The descriptor sequence of the registration (default
        :data:`facerig.method.descriptors.DEFAULT_SEQUENCE`). Given as steps, ``(name,
        radius)`` pairs or a string such as ``"gaussian:0.1,laplacian_gaussian:0.03"``; it is
        held as steps.
    max_influences : int
        At most this many joints influence a vertex (default 8).
    projection : {"closest", "spherical"}
        How a target vertex, sent through ``RBF_tar->src``, lands on the reference surface.
    weight_method : str
        A weight-transfer method of the plugin registry (``"barycentric"`` or ``"idw"`` built
        in).
    rbf_smoothing : float
        Smoothing of the 3D RBF (in the normalised frame).
    fp_transfer : {"rbf3d", "rbf2d"}
        Feature points go through the 3D RBF (the paper), or through the final 2D warp and are
        re-projected on the target's depth image.
    pin : mapping of str to (3,) tuple of float
        Feature points fixed by the user (target coordinates, read-only once made); they are
        kept where given and added as landmarks for the dense step.
    max_shift, shift_per_radius, min_separation, min_distance : float
        The registration's guards (see :class:`facerig.method.register.RegisterOptions`).
    warp_smoothing : float
        Smoothing of the registration's 2D warp (``RegisterOptions.smoothing``).
    locate : bool
        Find the head on a whole character or in a scene and rig that (default True;
        :mod:`facerig.method.locate`); the rest keeps the root joint.
    min_confidence, warn_confidence : float
        A rig whose overall confidence is below ``min_confidence`` is refused
        (:func:`facerig.confidence.check_confidence`); below ``warn_confidence`` it is kept with
        a warning (defaults :data:`facerig.confidence.MIN_CONFIDENCE`,
        :data:`facerig.confidence.WARN_CONFIDENCE`; 0 refuses nothing).
    shapes : "all", "none" or tuple of str
        The reference's expression shapes to transfer (a comma-separated string is split).
    shape_method : {"deformation", "copy"}
        Deformation transfer, or plain barycentric delta copy
        (:func:`facerig.method.shapes.transfer_shapes`).
    require_face : bool
        Refuse a target in which the registration finds no face (``"no face found: ..."``, see
        :func:`facerig.method.facecheck.check_face`); False rigs whatever it is given.
    refine : bool
        Refine the RBF registration densely (non-rigid ICP of the warped reference onto the
        target, :mod:`facerig.method.refine`) before the feature points and weights are taken
        from it (default ``True``; ``False`` is the registration alone).

    Raises
    ------
    InputError
        When a value is out of range or names something unknown (an axis, a descriptor, a
        weight method).
    """

    resolution: int = 512
    facing: str | None = AUTO
    up: str | None = AUTO
    depth_parts: tuple[str, ...] = ()
    framing: str = "face"
    sequence: tuple[Step, ...] = DEFAULT_SEQUENCE
    max_influences: int = 8
    projection: str = "closest"
    weight_method: str = "barycentric"
    rbf_smoothing: float = 0.3
    fp_transfer: str = "rbf3d"
    pin: Mapping[str, tuple[float, float, float]] = field(default_factory=dict, hash=False)
    max_shift: float = RegisterOptions.max_shift
    shift_per_radius: float = RegisterOptions.shift_per_radius
    min_separation: float = RegisterOptions.min_separation
    min_distance: float = RegisterOptions.min_distance
    warp_smoothing: float = RegisterOptions.smoothing
    locate: bool = True
    min_confidence: float = MIN_CONFIDENCE
    warn_confidence: float = WARN_CONFIDENCE
    shapes: str | tuple[str, ...] = "all"
    shape_method: str = "deformation"
    require_face: bool = True
    refine: bool = True

    def __post_init__(self):
        self._set("resolution", _whole("resolution", self.resolution, MIN_RESOLUTION))
        self._set("max_influences", _whole("max_influences", self.max_influences, 1))
        self._set("facing", _axis("facing axis", self.facing))
        self._set("up", _axis("up axis", self.up))
        _check_perpendicular(self.facing, self.up)
        self._set("depth_parts", _names(self.depth_parts))
        _check_choice("framing", self.framing, FRAMINGS)
        _check_choice("projection", self.projection, PROJECTIONS)
        _check_choice("fp_transfer", self.fp_transfer, FP_TRANSFERS)
        self._set("sequence", _checked_sequence(self.sequence))
        _check_weight_method(self.weight_method)
        for name in _NON_NEGATIVE:
            self._set(name, _non_negative(name, getattr(self, name)))
        self._set("pin", _pins(self.pin))
        self._set("locate", bool(self.locate))
        for name in ("min_confidence", "warn_confidence"):
            value = _non_negative(name, getattr(self, name))
            if value > 1:
                raise InputError(f"{name} must be between 0 and 1 (got {value!r})")
            self._set(name, value)
        if self.warn_confidence < self.min_confidence:
            self._set("warn_confidence", self.min_confidence)
        self._set("shapes", parse_shape_choice(self.shapes) if isinstance(self.shapes, str) else tuple(self.shapes))
        _check_choice("shape_method", self.shape_method, SHAPE_METHODS)
        if not isinstance(self.require_face, bool):
            raise InputError(f"require_face must be True or False (got {self.require_face!r})")
        if not isinstance(self.refine, bool):
            raise InputError(f"refine must be true or false (got {self.refine!r})")

    @property
    def auto_pose(self) -> bool:
        """Whether the pose is searched (both axes ``"auto"``)."""
        return self.facing == AUTO and self.up == AUTO

    @property
    def given_axes(self) -> tuple[str | None, str | None]:
        """The axes to use when the pose is not searched (``"auto"`` read as "from the file")."""
        return (None if self.facing == AUTO else self.facing, None if self.up == AUTO else self.up)

    def _set(self, name: str, value) -> None:
        # a frozen dataclass normalises its own fields this way while it is being made
        object.__setattr__(self, name, value)

    @property
    def register_options(self) -> RegisterOptions:
        """The options of the registration step (:func:`facerig.method.register.register`)."""
        return RegisterOptions(
            sequence=self.sequence,
            max_shift=self.max_shift,
            shift_per_radius=self.shift_per_radius,
            min_separation=self.min_separation,
            min_distance=self.min_distance,
            smoothing=self.warp_smoothing,
        )

    def as_dict(self) -> dict:
        """The options as JSON-ready values: the ``options`` of the rig report.

        ``sequence`` is the list of step labels (``"gaussian(0.1)"``) and ``pinned`` the sorted
        names of the pinned feature points (their positions are the target's feature points).
        """
        return {
            "resolution": self.resolution,
            "facing": self.facing,
            "up": self.up,
            "framing": self.framing,
            "sequence": [s.label for s in self.sequence],
            "max_influences": self.max_influences,
            "projection": self.projection,
            "weight_method": self.weight_method,
            "rbf_smoothing": self.rbf_smoothing,
            "fp_transfer": self.fp_transfer,
            "pinned": sorted(self.pin),
            "depth_parts": list(self.depth_parts),
            "max_shift": self.max_shift,
            "shift_per_radius": self.shift_per_radius,
            "min_separation": self.min_separation,
            "min_distance": self.min_distance,
            "warp_smoothing": self.warp_smoothing,
            "locate": self.locate,
            "min_confidence": self.min_confidence,
            "warn_confidence": self.warn_confidence,
            "shapes": self.shapes if isinstance(self.shapes, str) else list(self.shapes),
            "shape_method": self.shape_method,
            "require_face": self.require_face,
            "refine": self.refine,
        }


def _whole(name: str, value, least: int) -> int:
    try:
        number = operator.index(value)
    except TypeError:
        raise InputError(f"{name} must be a whole number (got {value!r})") from None
    if number < least:
        raise InputError(f"{name} must be at least {least} (got {number})")
    return int(number)


def _non_negative(name: str, value) -> float:
    try:
        number = float(value)
    except (TypeError, ValueError):
        raise InputError(f"{name} must be a number (got {value!r})") from None
    if not math.isfinite(number) or number < 0:
        raise InputError(f"{name} must be a finite number, zero or more (got {value!r})")
    return number


def _check_choice(name: str, value, choices: tuple) -> None:
    if value not in choices:
        raise InputError(f"unknown {name} {value!r} (expected {' or '.join(repr(c) for c in choices)})")


def _axis(what: str, axis) -> str | None:
    """``axis`` as one of :data:`facerig.method.orient.AXES` (``"z"`` and ``"+Z"`` are ``"+z"``)."""
    from facerig.method.orient import AXES, parse_axis

    if axis is None:
        return None
    if isinstance(axis, str) and axis.strip().lower() == AUTO:
        return AUTO
    if not isinstance(axis, str):
        raise InputError(f"bad {what} {axis!r} (expected one of {', '.join(AXES)})")
    vector = tuple(parse_axis(axis, what))
    return next(name for name, v in AXES.items() if v == vector)


def _check_perpendicular(facing, up) -> None:
    from facerig.method.orient import frame_rotation

    if facing not in (None, AUTO) and up not in (None, AUTO):
        frame_rotation(facing, up)


def _names(parts) -> tuple[str, ...]:
    parts = (parts,) if isinstance(parts, str) else tuple(parts)
    if not all(isinstance(p, str) for p in parts):
        raise InputError(f"depth_parts must be part names (got {list(parts)!r})")
    return parts


def _checked_sequence(value) -> tuple[Step, ...]:
    from facerig.pluginmanager import get_registry

    steps = as_sequence(value)
    known = get_registry().descriptors()
    for step in steps:
        if step.descriptor not in known:
            raise InputError(f"unknown descriptor '{step.descriptor}' (known: {', '.join(sorted(known))})")
        if not (math.isfinite(step.radius) and step.radius > 0):
            raise InputError(f"the radius of step {step.label} must be a positive number")
    return steps


def _check_weight_method(name: str) -> None:
    from facerig.pluginmanager import get_registry

    methods = get_registry().weight_methods()
    if name not in methods:
        raise InputError(f"unknown weight method '{name}' (known: {', '.join(sorted(methods))})")


def _pins(pin) -> Mapping[str, tuple[float, float, float]]:
    if pin is None:
        return MappingProxyType({})
    if not isinstance(pin, Mapping):
        raise InputError("pin must map feature-point names to positions")
    out = {}
    for name, xyz in pin.items():
        out[str(name)] = _point(name, xyz)
    return MappingProxyType(out)


def _point(name, xyz) -> tuple[float, float, float]:
    try:
        a = np.asarray(xyz, dtype=np.float64).reshape(-1)
    except (TypeError, ValueError):
        a = np.zeros(0)
    if a.shape != (3,) or not np.all(np.isfinite(a)):
        raise InputError(f"pinned feature point '{name}' must be three finite numbers")
    return (float(a[0]), float(a[1]), float(a[2]))
