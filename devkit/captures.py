"""Capture files for tests and trials, written the way the apps write them.

:func:`write_live_link_csv` writes a Live Link Face CSV (the iPhone app's export: ``Timecode``
``HH:MM:SS:FF.mmm``, ``BlendShapeCount``, the 52 ARKit curves in the app's spelling, then the
head and eye rotations); :func:`performance` makes a short take (blink, jaw open, smile, head
turn) as named curves.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from facerig.capture.curves import ARKIT_NAMES, ROTATION_NAMES

#: The column names of a Live Link Face CSV after Timecode and BlendShapeCount.
LIVE_LINK_COLUMNS = tuple(n[0].upper() + n[1:] for n in (*ARKIT_NAMES, *ROTATION_NAMES))


def timecode(seconds: float, fps: float, start: float = 12 * 3600 + 34 * 60 + 56) -> str:
    """``HH:MM:SS:FF.mmm`` of ``seconds`` after ``start`` (seconds of the day), at ``fps``."""
    total = start + seconds
    whole = int(np.floor(total + 1e-9))
    frame = (total - whole) * fps
    ff = int(np.floor(frame + 1e-6))
    frac = max(frame - ff, 0.0)
    h, rem = divmod(whole, 3600)
    m, s = divmod(rem, 60)
    return f"{h:02d}:{m:02d}:{s:02d}:{ff:02d}.{int(round(frac * 1000)) % 1000:03d}"


def write_live_link_csv(path, times, curves: dict, fps: float = 60.0, columns=LIVE_LINK_COLUMNS) -> Path:
    """A Live Link Face CSV of ``curves`` (ARKit or rotation names -> one value a time; the
    columns not given are 0) sampled at ``times`` (seconds)."""
    path = Path(path)
    lower = {k.lower(): np.asarray(v, dtype=np.float64) for k, v in curves.items()}
    lines = [",".join(("Timecode", "BlendShapeCount", *columns))]
    for f, t in enumerate(times):
        values = [lower[c.lower()][f] if c.lower() in lower else 0.0 for c in columns]
        lines.append(",".join((timecode(t, fps), str(len(columns)), *(f"{v:.6f}" for v in values))))
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return path


def bump(t, start: float, end: float) -> np.ndarray:
    """0 outside ``[start, end]``, a smooth rise to 1 and fall back inside."""
    x = np.clip((np.asarray(t, dtype=np.float64) - start) / (end - start), 0.0, 1.0)
    return np.sin(np.pi * x) ** 2


def performance(duration: float = 2.0, fps: float = 60.0) -> tuple[np.ndarray, dict]:
    """``(times, curves)`` of a short take: a blink, the jaw opening, a smile, a head turn."""
    times = np.arange(int(round(duration * fps)) + 1) / fps
    blink = bump(times, 0.2, 0.5)
    curves = {
        "eyeBlinkLeft": blink,
        "eyeBlinkRight": blink,
        "jawOpen": 0.8 * bump(times, 0.5, 1.1),
        "mouthSmileLeft": 0.9 * bump(times, 1.0, 1.7),
        "mouthSmileRight": 0.9 * bump(times, 1.0, 1.7),
        "headYaw": 0.5 * bump(times, 1.2, 2.0),
        "headPitch": 0.1 * bump(times, 0.5, 1.1),
    }
    return times, curves
