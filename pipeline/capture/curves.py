"""Named curves over time: the :class:`Capture` type, a Live Link Face CSV, an ARKit-style JSON.

A Live Link Face CSV (the iPhone app's export) has a header row ``Timecode,BlendShapeCount,``
then the 52 ARKit curves in the app's spelling (``EyeBlinkLeft`` ... ``TongueOut``), then
``HeadYaw,HeadPitch,HeadRoll,LeftEyeYaw,LeftEyePitch,LeftEyeRoll,RightEyeYaw,RightEyePitch,
RightEyeRoll``; each row is one frame, its timecode ``HH:MM:SS:FF.mmm`` (frame ``FF`` of the
second plus the fraction ``.mmm`` of a frame). The frame rate is the one the timecodes count
in (found from a second's roll-over) unless given. Rotations are in radians.

The ARKit-style JSON (``schemas/arkit-capture.schema.json``) holds ``times`` (seconds) and
``curves``: a name -> one value per time, in ARKit's spelling (``jawOpen``) or the CSV's.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from facerig.errors import InputError

#: The 52 ARKit blendshape locations, in ARKit's spelling.
ARKIT_NAMES: tuple[str, ...] = (
    "eyeBlinkLeft", "eyeLookDownLeft", "eyeLookInLeft", "eyeLookOutLeft", "eyeLookUpLeft",
    "eyeSquintLeft", "eyeWideLeft", "eyeBlinkRight", "eyeLookDownRight", "eyeLookInRight",
    "eyeLookOutRight", "eyeLookUpRight", "eyeSquintRight", "eyeWideRight", "jawForward",
    "jawLeft", "jawRight", "jawOpen", "mouthClose", "mouthFunnel", "mouthPucker", "mouthLeft",
    "mouthRight", "mouthSmileLeft", "mouthSmileRight", "mouthFrownLeft", "mouthFrownRight",
    "mouthDimpleLeft", "mouthDimpleRight", "mouthStretchLeft", "mouthStretchRight",
    "mouthRollLower", "mouthRollUpper", "mouthShrugLower", "mouthShrugUpper", "mouthPressLeft",
    "mouthPressRight", "mouthLowerDownLeft", "mouthLowerDownRight", "mouthUpperUpLeft",
    "mouthUpperUpRight", "browDownLeft", "browDownRight", "browInnerUp", "browOuterUpLeft",
    "browOuterUpRight", "cheekPuff", "cheekSquintLeft", "cheekSquintRight", "noseSneerLeft",
    "noseSneerRight", "tongueOut",
)  # fmt: skip
#: Head and eye rotation curves (radians), in the JSON's spelling (the CSV's is capitalised).
ROTATION_NAMES: tuple[str, ...] = tuple(
    f"{part}{axis}" for part in ("head", "leftEye", "rightEye") for axis in ("Yaw", "Pitch", "Roll")
)
_CANONICAL = {n.lower(): n for n in (*ARKIT_NAMES, *ROTATION_NAMES)}
#: Frame rates a timecode may count in, the lowest first.
STANDARD_RATES = (24.0, 25.0, 30.0, 48.0, 50.0, 60.0, 100.0, 120.0)


def canonical_name(name: str) -> str:
    """ARKit's spelling of a curve name given in any case (``EyeBlinkLeft`` -> ``eyeBlinkLeft``);
    other names are returned as given."""
    return _CANONICAL.get(name.strip().lower(), name.strip())


@dataclass(frozen=True, eq=False)
class Capture:
    """Facial motion read from a file.

    Attributes
    ----------
    source : str
        The file.
    format : str
        ``"live-link-csv"``, ``"arkit-json"``, ``"points-json"`` or ``"points-csv"``.
    times : (F,) float64
        Seconds from the first sample (0), strictly increasing.
    curves : dict of str to (F,) float64
        Named curves (ARKit spelling where the name is an ARKit one; rotations in radians).
    points : dict of str to (F, 3) float64
        Feature-point tracks (empty for curve captures).
    point_mode : str
        ``"positions"`` or ``"offsets"`` (``""`` without points).
    neutral : dict of str to (3,) float64
        Rest positions of the tracked points, when known.
    fps : float or None
        The frame rate the file declared or that was found from its timecodes.
    """

    source: str
    format: str
    times: np.ndarray
    curves: dict = field(default_factory=dict)
    points: dict = field(default_factory=dict)
    point_mode: str = ""
    neutral: dict = field(default_factory=dict)
    fps: float | None = None

    @property
    def n_frames(self) -> int:
        return len(self.times)

    def window(self, start: float | None = None, end: float | None = None) -> Capture:
        """The samples with ``start <= t <= end`` (seconds from the first sample), shifted to
        start at 0.

        Raises
        ------
        InputError
            When no sample falls in the window.
        """
        from dataclasses import replace

        lo = -math.inf if start is None else float(start)
        hi = math.inf if end is None else float(end)
        keep = (self.times >= lo - 1e-9) & (self.times <= hi + 1e-9)
        if not keep.any():
            span = f"0 to {self.times[-1]:.3f} s"
            given = " and ".join(
                f"--{name} {value:g}" for name, value in (("start", start), ("end", end)) if value is not None
            )
            where = "between" if start is not None and end is not None else "after" if start is not None else "before"
            raise InputError(f"no sample {where} {given} (the capture runs {span})", self.source)
        times = self.times[keep]
        return replace(
            self,
            times=times - times[0],
            curves={k: v[keep] for k, v in self.curves.items()},
            points={k: v[keep] for k, v in self.points.items()},
        )


def check_times(times, path, what: str = "row", first: int = 1, labels=None) -> np.ndarray:
    """``times`` as float64 when finite and strictly increasing, else :class:`InputError`
    naming the first bad ``what`` (numbered from ``first``) and its time as the file spells it
    (``labels``, a Live Link timecode) or in seconds."""
    t = np.asarray(times, dtype=np.float64).ravel()

    def at(k: int) -> str:
        return str(labels[k]) if labels is not None else f"{t[k]:.6g} s"

    if len(t) == 0:
        raise InputError("capture has no samples", path)
    bad = np.flatnonzero(~np.isfinite(t))
    if len(bad):
        raise InputError(f"{what} {bad[0] + first}: the time is not a number", path)
    d = np.diff(t)
    if (d == 0).any():
        k = int(np.flatnonzero(d == 0)[0]) + 1
        raise InputError(f"{what} {k + first}: duplicate time {at(k)} (the same as the {what} before)", path)
    if (d < 0).any():
        k = int(np.flatnonzero(d < 0)[0]) + 1
        raise InputError(f"{what} {k + first}: time goes backwards ({at(k)} after {at(k - 1)})", path)
    return t


def check_values(name: str, values, path, what: str = "row", first: int = 1) -> np.ndarray:
    """A curve's values as float64 when every one is finite, else :class:`InputError`."""
    v = np.asarray(values, dtype=np.float64)
    bad = np.flatnonzero(~np.isfinite(v).reshape(len(v), -1).all(axis=1))
    if len(bad):
        raise InputError(f"{what} {bad[0] + first}: {name} is not a finite number", path)
    return v


# -- Live Link Face CSV ---------------------------------------------------------------------
_TIMECODE = re.compile(r"^(\d+):(\d{1,2}):(\d{1,2})[:;.](\d+)(?:\.(\d+))?$")


def parse_timecode(text: str) -> tuple[int, float]:
    """``(whole seconds, frame)`` of ``HH:MM:SS:FF.mmm`` (the frame with its fraction).

    >>> parse_timecode("01:02:03:04.500")
    (3723, 4.5)
    """
    m = _TIMECODE.match(text.strip())
    if not m:
        raise ValueError(f"timecode {text.strip()!r} is not HH:MM:SS:FF.mmm")
    h, mi, s, f, frac = m.groups()
    return int(h) * 3600 + int(mi) * 60 + int(s), int(f) + (float(f"0.{frac}") if frac else 0.0)


def timecode_rate(seconds: np.ndarray, frames: np.ndarray) -> float | None:
    """The frame rate timecodes count in, found where the seconds roll over (the lowest standard
    rate above every frame number seen); None when the capture never crosses a second."""
    if not (np.diff(seconds) > 0).any():
        return None
    top = float(np.floor(frames).max())
    return next((r for r in STANDARD_RATES if r > top), top + 1.0)


def read_live_link_csv(path, fps: float | None = None, text: str | None = None) -> Capture:
    """A Live Link Face CSV export as a :class:`Capture` (see the module notes)."""

    path = Path(path)
    from facerig.capture import csv_rows

    rows = csv_rows(path, text)
    header = [c.strip() for c in rows[0]]
    if len(header) < 3 or header[0].lower() != "timecode" or header[1].lower() != "blendshapecount":
        raise InputError("not a Live Link Face CSV: the header must start with Timecode,BlendShapeCount", path)
    names = [canonical_name(n) for n in header[2:]]
    dup = sorted({n for n in names if names.count(n) > 1})
    if dup:
        raise InputError(f"the header names {', '.join(dup)} twice", path)
    if len(rows) < 2:
        raise InputError("capture has a header but no frames", path)
    seconds, frames, values = [], [], []
    for k, row in enumerate(rows[1:], start=2):
        if len(row) != len(header):
            raise InputError(f"row {k} has {len(row)} columns, the header {len(header)}", path)
        try:
            s, f = parse_timecode(row[0])
        except ValueError as exc:
            raise InputError(f"row {k}: {exc}", path) from None
        seconds.append(s)
        frames.append(f)
        try:
            values.append([float(c) for c in row[2:]])
        except ValueError:
            bad = next(c for c in row[2:] if not _is_float(c))
            raise InputError(f"row {k}: {bad.strip()!r} is not a number", path) from None
    table = np.asarray(values, dtype=np.float64)
    # the values before the rate: a short take with a NaN is told of the NaN, not asked for --fps
    curves = {n: check_values(n, table[:, c], path, first=2) for c, n in enumerate(names)}
    seconds, frames = np.asarray(seconds, dtype=np.float64), np.asarray(frames, dtype=np.float64)
    rate = float(fps) if fps else timecode_rate(seconds, frames)
    if rate is None:
        raise InputError("the timecodes never cross a second, so their frame rate is unknown: give --fps", path)
    if fps is None and frames.max() >= rate:
        raise InputError(f"a frame number ({frames.max():.0f}) is beyond the frame rate {rate:g}", path)
    absolute = check_times(seconds + frames / rate, path, first=2, labels=[r[0].strip() for r in rows[1:]])
    return Capture(str(path), "live-link-csv", absolute - absolute[0], curves, fps=rate)


def _is_float(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True


# -- ARKit-style JSON -----------------------------------------------------------------------
def curves_from_document(doc, path, fps: float | None = None) -> Capture:
    """An ARKit-style JSON document (``schemas/arkit-capture.schema.json``) as a
    :class:`Capture`; ``frames`` (frame numbers) count at ``fps`` or the document's own."""
    from facerig.io.schemas import validate

    validate(doc, "arkit-capture", path)
    t = _document_times(doc, path, fps)
    scale = math.pi / 180.0 if doc.get("rotation_unit") == "deg" else 1.0
    curves = {}
    for raw, values in doc["curves"].items():
        name = canonical_name(raw)
        if name in curves:
            raise InputError(f"curves name {name} twice", path)
        if len(values) != len(t):
            raise InputError(f"curve {raw} has {len(values)} values for {len(t)} times", path)
        v = check_values(raw, [math.nan if x is None else x for x in values], path, what="sample", first=0)
        curves[name] = v * scale if name in ROTATION_NAMES else v
    return Capture(str(path), "arkit-json", t - t[0], curves, fps=_fps(doc, fps))


def _fps(doc: dict, fps: float | None) -> float | None:
    return float(fps) if fps else (float(doc["fps"]) if "fps" in doc else None)


def _document_times(doc: dict, path, fps: float | None) -> np.ndarray:
    """Seconds of a document's samples: its ``times``, or its ``frames`` at the frame rate."""
    if "times" in doc:
        return check_times(doc["times"], path, what="sample", first=0)
    rate = _fps(doc, fps)
    if not rate:
        raise InputError("the capture counts in frames but gives no fps: give --fps", path)
    return check_times(np.asarray(doc["frames"], dtype=np.float64) / rate, path, what="sample", first=0)
