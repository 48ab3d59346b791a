"""Feature-point tracks: the paper's drive, as JSON or CSV.

JSON (``schemas/feature-point-capture.schema.json``)::

    {"format_version": 1, "mode": "positions",          # or "offsets"
     "times": [0.0, 0.033, ...],                         # or "frames" + "fps"
     "points": {"nose_tip": [[x, y, z], ...], ...},      # one [x, y, z] a time
     "neutral": {"nose_tip": [x, y, z], ...}}            # optional rest positions

CSV: a header ``time`` (seconds; or ``frame`` with ``--fps``), then three columns a point,
``<name>.x,<name>.y,<name>.z`` for positions or ``<name>.dx,<name>.dy,<name>.dz`` for offsets.

Positions are in the capture's own frame and units; their rest is ``neutral`` or the first
sample. Offsets are displacements from the rest; with a ``neutral`` they are retargeted like
positions, without one they are taken to be in the rig's frame and units already
(:mod:`facerig.capture.retarget`).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from facerig.capture.curves import Capture, _document_times, _fps, _is_float, check_times, check_values
from facerig.errors import InputError


def points_from_document(doc, path, fps: float | None = None) -> Capture:
    """A feature-point JSON document as a :class:`Capture`."""
    from facerig.io.schemas import validate

    validate(doc, "feature-point-capture", path)
    t = _document_times(doc, path, fps)
    points = {}
    for name, track in doc["points"].items():
        if len(track) != len(t):
            raise InputError(f"point {name} has {len(track)} samples for {len(t)} times", path)
        points[name] = check_values(name, track, path, what="sample", first=0).reshape(len(t), 3)
    neutral = {n: check_values(n, [p], path, what="neutral", first=0)[0] for n, p in doc.get("neutral", {}).items()}
    mode = doc.get("mode", "positions")
    return Capture(
        str(path), "points-json", t - t[0], points=points, point_mode=mode, neutral=neutral, fps=_fps(doc, fps)
    )


def read_points_csv(path, fps: float | None = None, text: str | None = None) -> Capture:
    """A feature-point CSV (see the module notes) as a :class:`Capture`."""
    path = Path(path)
    from facerig.capture import csv_rows

    rows = csv_rows(path, text)
    header = [c.strip() for c in rows[0]]
    clock = header[0].lower()
    if clock not in ("time", "frame"):
        raise InputError("a feature-point CSV starts with a 'time' or 'frame' column (or is a Live Link CSV)", path)
    columns = _point_columns(header[1:], path)
    if len(rows) < 2:
        raise InputError("capture has a header but no frames", path)
    table = []
    for k, row in enumerate(rows[1:], start=2):
        if len(row) != len(header):
            raise InputError(f"row {k} has {len(row)} columns, the header {len(header)}", path)
        try:
            table.append([float(c) for c in row])
        except ValueError:
            bad = next(c for c in row if not _is_float(c))
            raise InputError(f"row {k}: {bad.strip()!r} is not a number", path) from None
    table = np.asarray(table, dtype=np.float64)
    if clock == "frame" and not fps:
        raise InputError("the capture counts in frames: give --fps", path)
    t = check_times(table[:, 0] / (float(fps) if clock == "frame" else 1.0), path, first=2)
    modes = {mode for mode, _ in columns.values()}
    if len(modes) > 1:
        raise InputError("a feature-point CSV holds positions (.x) or offsets (.dx), not both", path)
    points = {
        name: check_values(name, table[:, [1 + c for c in cols]], path, first=2) for name, (_, cols) in columns.items()
    }
    return Capture(str(path), "points-csv", t - t[0], points=points, point_mode=modes.pop(), fps=fps)


def _point_columns(header: list, path) -> dict:
    """``{point: (mode, [x column, y column, z column])}`` of a CSV header."""
    found: dict = {}
    for c, name in enumerate(header):
        point, dot, axis = name.rpartition(".")
        if not dot or axis.lower() not in ("x", "y", "z", "dx", "dy", "dz") or not point:
            raise InputError(f"column {name!r} is not <point>.x/.y/.z or <point>.dx/.dy/.dz", path)
        mode = "offsets" if axis.lower().startswith("d") else "positions"
        slot = found.setdefault(point, (mode, [None, None, None]))
        k = "xyz".index(axis.lower()[-1])
        if slot[1][k] is not None or slot[0] != mode:
            raise InputError(f"column {name!r} is given twice", path)
        slot[1][k] = c
    partial = [p for p, (_, cols) in found.items() if None in cols]
    if partial:
        raise InputError(f"points {partial} lack an x, y or z column", path)
    if not found:
        raise InputError("the CSV has no point columns", path)
    return found
