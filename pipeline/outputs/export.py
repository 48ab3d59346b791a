"""Step 8 -- export: write a rig through the exporter plugins, chosen by file suffix.

Built-in exporters: ``facerig.plugins.usd`` (``.usda``, ``.usdc``, ``.usdz``) and
``facerig.plugins.gltf`` (``.glb``, ``.gltf``). A third-party plugin adds a format, or takes over
a suffix, through its ``facerig_exporters`` hook: a list of :class:`facerig.hookspecs.Exporter`
(``name``, ``suffixes``, ``write(result, path, **options)``). Of two exporters claiming a suffix
the later plugin's wins (:mod:`facerig.pluginmanager`).

Units: a mesh whose file did not declare its unit is taken to be in centimetres
(:data:`DEFAULT_METERS_PER_UNIT`), the unit of the ICT Face Model and of most face scans and
USD's own fallback for an unauthored ``metersPerUnit``; pass ``meters_per_unit`` to say
otherwise.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from facerig.errors import InputError
from facerig.hookspecs import Exporter

#: Metres per mesh unit assumed when neither the mesh nor the caller says (centimetres).
DEFAULT_METERS_PER_UNIT = 0.01


def resolve_meters_per_unit(result, meters_per_unit: float | None = None) -> float:
    """The unit scale to write: the option, else the mesh's declared one, else centimetres."""
    for value in (meters_per_unit, getattr(result.mesh, "meters_per_unit", None)):
        if value is not None:
            value = float(value)
            if not value > 0 or value != value or value == float("inf"):
                raise InputError(f"meters_per_unit must be a positive number, not {value}")
            return value
    return DEFAULT_METERS_PER_UNIT


def known_suffixes() -> dict[str, Exporter]:
    """``{suffix: exporter}``: the exporter each lower-case suffix is written with."""
    from facerig.pluginmanager import get_registry

    return get_registry().exporters()


def export_rig(result, path: str | os.PathLike, **options) -> list[Path]:
    """Write ``result`` to ``path`` with the exporter registered for its suffix.

    Parameters
    ----------
    result : RigResult
    path : path-like
        ``.glb``/``.gltf``/``.usda``/``.usdc``/``.usdz``, or any suffix a plugin adds.
    **options
        Passed to the exporter: ``max_influences`` (int, or ``None`` for all stored),
        ``animation`` (:class:`facerig.skinning.skeleton.JointAnimation` or ``None``),
        ``shape_animation`` (:class:`facerig.skinning.animation.ShapeAnimation` or ``None``:
        weights of the rig's shapes over time), ``meters_per_unit`` (float or ``None``),
        ``name`` (name of the asset's root).

    Returns
    -------
    list of Path
        The files written (a ``.gltf`` also writes its ``.bin``).

    Raises
    ------
    InputError
        Unknown suffix, or an option out of range.
    """
    path = Path(path)
    table = known_suffixes()
    exp = table.get(path.suffix.lower())
    if exp is None:
        known = ", ".join(sorted(table)) or "none registered"
        raise InputError(f"unknown output format '{path.suffix or '(no suffix)'}' (known: {known})", path)
    mi = options.get("max_influences")
    if mi is not None and not (isinstance(mi, (int, np.integer)) and not isinstance(mi, bool) and mi >= 1):
        raise InputError(f"max_influences must be a positive integer, not {mi!r}", path)
    anim = options.get("animation")
    if anim is not None:
        try:
            anim.check(result)
        except ValueError as exc:
            raise InputError(str(exc), path) from None
    shape_anim = options.get("shape_animation")
    if shape_anim is not None:
        try:
            shape_anim.check(getattr(result, "shapes", None))
        except ValueError as exc:
            raise InputError(str(exc), path) from None
    written = exp.write(result, path, **options)
    return [Path(p) for p in (written or [path])]
