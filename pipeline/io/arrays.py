"""Deterministic array archives: the same arrays always give the same bytes.

``numpy.savez`` stamps each member with the current time, so rebuilding a reference package
would change its bytes. These helpers write a zip of ``.npy`` members with a fixed date.
"""

from __future__ import annotations

import io
import os
import zipfile
from pathlib import Path

import numpy as np

from facerig.errors import InputError
from facerig.io.atomic import atomic_write

_FIXED_DATE = (1980, 1, 1, 0, 0, 0)


def save_arrays(path: str | os.PathLike, arrays: dict[str, np.ndarray]) -> None:
    """Write ``arrays`` to ``path`` as a compressed ``.npz`` with reproducible bytes."""

    def write(tmp: Path) -> None:
        with zipfile.ZipFile(tmp, "w", compression=zipfile.ZIP_DEFLATED) as zf:
            for name in sorted(arrays):
                buf = io.BytesIO()
                np.lib.format.write_array(buf, np.ascontiguousarray(arrays[name]), allow_pickle=False)
                info = zipfile.ZipInfo(f"{name}.npy", date_time=_FIXED_DATE)
                info.compress_type = zipfile.ZIP_DEFLATED
                info.external_attr = 0o644 << 16
                zf.writestr(info, buf.getvalue(), compresslevel=6)

    atomic_write(path, write)


def load_arrays(path: str | os.PathLike) -> dict[str, np.ndarray]:
    """Read every array of an ``.npz`` file (no pickles)."""
    try:
        with np.load(path, allow_pickle=False) as data:
            return {k: data[k] for k in data.files}
    except FileNotFoundError:
        raise InputError("file not found", path) from None
    except Exception as exc:
        raise InputError(f"not a readable array archive ({exc.__class__.__name__}: {exc})", path) from None
