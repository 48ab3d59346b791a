"""Performance capture: reading facial motion recorded elsewhere, and retargeting it to a rig.

- :mod:`~facerig.capture.curves` -- the :class:`Capture` type, ARKit curve names, and the two
  named-curve formats: a Live Link Face CSV and an ARKit-style JSON
  (``schemas/arkit-capture.schema.json``);
- :mod:`~facerig.capture.points` -- feature-point tracks (JSON or CSV, positions or offsets);
- :mod:`~facerig.capture.retarget` -- what drives what on a rig: shape weights, head and eye
  rotations on their joints, feature-point motion on the FP joints (scaled to the rig's face).

:func:`read_capture` chooses the reader by the file's suffix and content.
"""

from __future__ import annotations

import os
from pathlib import Path

from facerig.errors import InputError


def read_capture(path: str | os.PathLike, fps: float | None = None):
    """The :class:`~facerig.capture.curves.Capture` in ``path``.

    ``.csv``: a Live Link Face export when its header starts with ``Timecode``, else
    feature-point tracks; ``.json``: feature-point tracks when it has ``points``, else ARKit
    curves. ``fps`` gives the frame rate of timecodes (a Live Link CSV) or of frame-numbered
    files.

    Raises
    ------
    InputError
        The file is missing, empty, of another kind or malformed (one line naming the problem).
    """
    from facerig.capture import curves, points
    from facerig.io.files import check_input_file

    path = check_input_file(path, "capture file")
    suffix = path.suffix.lower()
    if suffix == ".csv":
        text = _text(path)
        first = text.lstrip("\ufeff").split("\n", 1)[0]
        if first.split(",", 1)[0].strip().lower() == "timecode":
            return curves.read_live_link_csv(path, fps=fps, text=text)
        return points.read_points_csv(path, fps=fps, text=text)
    if suffix == ".json":
        from facerig.io.schemas import read_json

        doc = read_json(path, "capture")
        if isinstance(doc, dict) and "points" in doc:
            return points.points_from_document(doc, path, fps=fps)
        return curves.curves_from_document(doc, path, fps=fps)
    raise InputError(f"unknown capture format '{suffix or '(no suffix)'}' (known: .csv, .json)", path)


def csv_rows(path: Path, text: str | None = None) -> list[list[str]]:
    """The non-blank rows of the CSV capture ``path`` (or of ``text``, its content when read
    already)."""
    import csv

    if text is None:
        text = _text(path)
    return [r for r in csv.reader(text.lstrip("\ufeff").split("\n")) if any(c.strip() for c in r)]


def _text(path: Path) -> str:
    try:
        text = path.read_text(encoding="utf-8-sig")
    except UnicodeDecodeError:
        raise InputError("capture file is not UTF-8 text", path) from None
    if not text.strip():
        raise InputError("capture file is empty", path)
    return text.replace("\r\n", "\n").replace("\r", "\n")
