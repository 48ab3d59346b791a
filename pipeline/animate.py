"""``facerig animate``: a rig facerig wrote, driven by a performance capture, written animated.

:func:`animate_file` reads the rig back (:mod:`facerig.outputs.readback`), reads the capture
(:mod:`facerig.capture`), retargets it (:func:`facerig.capture.retarget.retarget`) and writes
the rig with its animation (glTF ``weights`` and joint channels; UsdSkel ``SkelAnimation``) and
a report of what drove what, all or nothing (:class:`~facerig.outputs.transaction.StagedOutputs`).
"""

from __future__ import annotations

import json
import logging
import math
import os
import time
from pathlib import Path

from facerig import __version__
from facerig.errors import InputError

log = logging.getLogger(__name__)

#: Suffix of the report written beside the output when no ``report`` path is given.
REPORT_SUFFIX = ".report.json"


def default_report_path(out: str | os.PathLike) -> Path:
    """``ANIM.report.json`` beside ``ANIM.glb``."""
    out = Path(out)
    return out.with_name(out.name[: -len(out.suffix)] + REPORT_SUFFIX if out.suffix else out.name + REPORT_SUFFIX)


def check_arguments(rig, capture, out, fps=None, start=None, end=None, report=None) -> Path:
    """Raise :class:`InputError` on arguments that cannot work, before anything is read;
    returns the report path."""
    from facerig.outputs.export import known_suffixes

    out = Path(out)
    table = known_suffixes()
    if out.suffix.lower() not in table:
        known = ", ".join(sorted(table))
        raise InputError(f"unknown output format '{out.suffix or '(no suffix)'}' (known: {known})", out)
    for name, value in (("--fps", fps), ("--start", start), ("--end", end)):
        if value is not None and not math.isfinite(float(value)):
            raise InputError(f"{name} must be a finite number, not {value}")
    if fps is not None and not float(fps) > 0:
        raise InputError(f"--fps must be positive, not {fps}")
    if start is not None and end is not None and float(end) < float(start):
        raise InputError(f"--end ({end}) is before --start ({start})")
    report_path = Path(report) if report else default_report_path(out)
    if report_path.suffix.lower() != ".json":
        raise InputError("the report is a JSON file: give a .json file name", report_path)
    inputs = {Path(rig).resolve(), Path(capture).resolve()}
    for p in (out, report_path):
        if p.resolve() in inputs:
            raise InputError("an output would overwrite an input", p)
    if out.resolve() == report_path.resolve():
        raise InputError("the report and the output are the same file", out)
    return report_path


def animate_file(rig, capture, out, *, fps=None, start=None, end=None, report=None) -> dict:
    """Animate the rig file ``rig`` with the capture file ``capture`` into ``out``.

    Parameters
    ----------
    rig : path-like
        A rig facerig wrote (``.glb``, ``.gltf``, ``.usda``, ``.usdc``, ``.usdz``, ``.usd``).
    capture : path-like
        A Live Link Face CSV, an ARKit-style JSON or feature-point tracks (JSON or CSV).
    out : path-like
        The animated rig (``.glb``/``.gltf``/``.usda``/``.usdc``/``.usdz``).
    fps : float, optional
        The frame rate of a capture's timecodes or frame numbers (found from the timecodes of a
        Live Link CSV when not given).
    start, end : float, optional
        Seconds from the capture's first sample: only the samples between are written, the
        clip starting at 0 at ``start``.
    report : path-like, optional
        Where the report goes (default ``<out stem>.report.json``).

    Returns
    -------
    dict
        The report (``schemas/animate-report.schema.json``).

    Raises
    ------
    InputError
        Bad arguments, an unreadable rig, a bad capture, or a capture that drives nothing;
        nothing is written then.
    """
    from facerig.capture import read_capture
    from facerig.capture.retarget import retarget
    from facerig.io.atomic import atomic_write_text
    from facerig.io.schemas import validate
    from facerig.outputs.export import export_rig
    from facerig.outputs.readback import read_rig_and_others
    from facerig.outputs.transaction import StagedOutputs

    t0 = time.perf_counter()
    report_path = check_arguments(rig, capture, out, fps, start, end, report)
    result, left = read_rig_and_others(rig)
    take = read_capture(capture, fps=fps).window(start, end)
    drive = retarget(take, result)
    if left:
        log.warning(
            "%s: the animated file holds the face alone: %d other mesh%s not carried (%s)",
            rig,
            len(left),
            "" if len(left) == 1 else "es",
            ", ".join(left[:5]) + (", ..." if len(left) > 5 else ""),
        )
    for name in drive.unknown:
        log.warning("%s: %s is no ARKit curve, head or eye rotation or feature point: ignored", capture, name)
    doc = {
        "format_version": 1,
        "facerig_version": __version__,
        "rig": str(rig),
        "capture": str(capture),
        "capture_format": take.format,
        "output": str(out),
        "frames": int(take.n_frames),
        "fps": take.fps,
        "duration_s": float(take.times[-1]),
        "start_s": None if start is None else float(start),
        "end_s": None if end is None else float(end),
        "drove": dict(sorted(drive.drove.items())),
        "no_target": sorted(drive.no_target),
        "unknown": sorted(drive.unknown),
        "notes": list(drive.notes),
        "shapes": 0 if drive.shapes is None else sum(1 for v in drive.drove.values() if v.startswith("shape")),
        "joints": [] if drive.joints is None else list(drive.joints.joint_names),
        "not_carried": left,
    }
    with StagedOutputs() as stage:
        export_rig(result, stage.path(out), animation=drive.joints, shape_animation=drive.shapes)
        doc["seconds"] = round(time.perf_counter() - t0, 3)
        validate(doc, "animate-report", report_path)
        atomic_write_text(stage.path(report_path), json.dumps(doc, indent=1) + "\n")
        stage.commit()
    return doc
