"""Joint animation tracks as JSON (``schemas/animation.schema.json``).

The in-memory type is :class:`facerig.skinning.skeleton.JointAnimation`; this module reads and writes
it as an ``animation.json`` document so that tracks made elsewhere (or by facerig from feature
point motion) can be handed to the exporters. :class:`ShapeAnimation` holds the weights of a
rig's expression shapes over time (what ``facerig animate`` writes beside the joint tracks).
"""

from __future__ import annotations

import json
import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from facerig.errors import InputError
from facerig.io.atomic import atomic_write_text
from facerig.io.schemas import validate
from facerig.skinning.skeleton import JointAnimation

FORMAT_VERSION = 1


def animation_document(anim: JointAnimation, name: str | None = None) -> dict:
    """The JSON-ready document of an animation (schema ``animation``)."""
    doc = {
        "format_version": FORMAT_VERSION,
        "time_unit": "s",
        "joints": list(anim.joint_names),
        "times": [float(t) for t in anim.times],
        "translations": np.round(anim.translations, 9).tolist(),
    }
    if name:
        doc["name"] = name
    if not np.allclose(anim.rotations, [0, 0, 0, 1], atol=0):
        doc["rotations"] = np.round(anim.rotations, 9).tolist()
    if not np.allclose(anim.scales, 1, atol=0):
        doc["scales"] = np.round(anim.scales, 9).tolist()
    return doc


def animation_from_document(doc: dict, path=None) -> JointAnimation:
    """A :class:`JointAnimation` from a document; :class:`InputError` when it is malformed."""
    validate(doc, "animation", path)
    f, a = len(doc["times"]), len(doc["joints"])
    arrays = {}
    for key, width in (("translations", 3), ("rotations", 4), ("scales", 3)):
        if key not in doc:
            continue
        values = doc[key]
        if len(values) != f or any(len(frame) != a for frame in values):
            raise InputError(f"'{key}' must have {f} frames of {a} joints", path)
        arrays[key] = np.asarray(values, dtype=np.float64).reshape(f, a, width)
    if "rotations" in arrays:
        norms = np.linalg.norm(arrays["rotations"], axis=-1)
        if not np.all(norms > 1e-6):
            raise InputError("'rotations' holds a zero quaternion", path)
    try:
        return JointAnimation(tuple(doc["joints"]), np.asarray(doc["times"], dtype=np.float64), **arrays)
    except ValueError as exc:
        raise InputError(str(exc), path) from None


def load_animation(path: str | os.PathLike) -> JointAnimation:
    """Read an ``animation.json`` file."""
    from facerig.io.schemas import read_json

    path = Path(path)
    return animation_from_document(read_json(path, "animation file"), path)


def save_animation(anim: JointAnimation, path: str | os.PathLike, name: str | None = None) -> Path:
    """Write an ``animation.json`` file (atomically, reproducible bytes)."""
    doc = animation_document(anim, name)
    validate(doc, "animation", path)
    return atomic_write_text(path, json.dumps(doc, indent=1) + "\n")


@dataclass(frozen=True, eq=False)
class ShapeAnimation:
    """Sampled weights of a rig's expression shapes over time (glTF ``weights`` channel, USD
    ``SkelAnimation.blendShapeWeights``).

    Parameters
    ----------
    names : tuple of str
        The rig's shape names, in the rig's order (every shape, driven or not).
    times : (F,) float64
        Sample times in seconds, strictly increasing.
    weights : (F, S) float64
        The weight of each shape at each time.
    """

    names: tuple
    times: np.ndarray
    weights: np.ndarray

    def __post_init__(self):
        names = tuple(str(n) for n in self.names)
        times = np.asarray(self.times, dtype=np.float64).ravel()
        w = np.asarray(self.weights, dtype=np.float64).reshape(len(times), len(names))
        if len(times) == 0 or len(names) == 0:
            raise ValueError("a shape animation needs at least one time sample and one shape")
        if len(set(names)) != len(names):
            raise ValueError("a shape animation names a shape twice")
        if len(times) > 1 and not np.all(np.diff(times) > 0):
            raise ValueError("animation times must be strictly increasing")
        if not (np.isfinite(times).all() and np.isfinite(w).all()):
            raise ValueError("animation values must be finite")
        for k, v in (("names", names), ("times", times), ("weights", w)):
            object.__setattr__(self, k, v)

    def check(self, shapes) -> None:
        """Raise ``ValueError`` unless ``shapes`` (the rig's ExpressionShapes) has exactly these
        names in this order."""
        have = tuple(shapes.names) if shapes is not None else ()
        if have != self.names:
            raise ValueError(f"the shape animation's shapes {list(self.names)} are not the rig's {list(have)}")
