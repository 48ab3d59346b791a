"""Pin files: feature points the user fixes where they are (``facerig rig --pin FILE``)."""

from __future__ import annotations

from facerig.errors import InputError


def read_feature_points(path) -> dict:
    """``{"feature_points": {name: [x, y, z]}}`` (or the inner dict alone) as numpy points."""
    import numpy as np

    from facerig.io.schemas import read_json

    doc = read_json(path, "feature point file")
    fps = doc.get("feature_points", doc) if isinstance(doc, dict) else None
    if not isinstance(fps, dict) or not fps:
        raise InputError('expected {"feature_points": {"nose_tip": [x, y, z], ...}}', path)
    out = {}
    for name, p in fps.items():
        a = (
            np.asarray(p, dtype=np.float64)
            if isinstance(p, list) and all(isinstance(x, (int, float)) for x in p)
            else None
        )
        if a is None or a.shape != (3,) or not np.all(np.isfinite(a)):
            raise InputError(f"feature point '{name}' is not three finite numbers", path)
        out[name] = a
    return out
