"""Checks of the files a run reads, made before any work: one line in the user's terms each."""

from __future__ import annotations

import os
import stat
from pathlib import Path

from facerig.errors import InputError


def check_input_file(path: str | os.PathLike, what: str = "file", *, empty_ok: bool = False) -> Path:
    """``path`` as a Path, when it is a readable regular file.

    Parameters
    ----------
    path : path-like
    what : str
        What the file is, for the messages (``"mesh file"``, ``"pin file"``); a missing file
        is "file not found" whatever it is.
    empty_ok : bool
        Whether a zero-byte file is acceptable.

    Raises
    ------
    InputError
        When the file is missing, a directory, a FIFO, socket or device (reading one could
        block forever), unreadable, or empty.
    """
    path = Path(path)
    try:
        st = path.stat()
    except FileNotFoundError:
        raise InputError("file not found", path) from None
    except NotADirectoryError:
        raise InputError(f"{what} not found (a part of the path is a file, not a folder)", path) from None
    except OSError as exc:
        raise InputError(f"{what} cannot be read ({exc.strerror or exc})", path) from None
    if stat.S_ISDIR(st.st_mode):
        raise InputError(f"is a directory, expected a {what}", path)
    if not stat.S_ISREG(st.st_mode):
        kind = "a FIFO" if stat.S_ISFIFO(st.st_mode) else "a socket" if stat.S_ISSOCK(st.st_mode) else "a device"
        raise InputError(f"is {kind}, not a regular {what}", path)
    if not os.access(path, os.R_OK):
        raise InputError(f"{what} cannot be read (permission denied)", path)
    if st.st_size == 0 and not empty_ok:
        raise InputError(f"the {what} is empty (0 bytes)", path)
    return path


#: The suffixes the mesh loaders read (:data:`facerig.method.load.LOADERS`), known without
#: importing them.
MESH_SUFFIXES = (".obj", ".ply", ".stl", ".off", ".glb", ".gltf", ".usd", ".usda", ".usdc", ".usdz")


def check_mesh_file(path: str | os.PathLike) -> Path:
    """``path`` as a Path when it can be read as a mesh: a regular, readable, non-empty file of
    a known suffix (checked before any work; nothing is parsed, nothing heavy is imported).

    Raises
    ------
    InputError
        Missing, a directory, a FIFO or device, unreadable, empty, or an unknown suffix.
    """
    path = Path(path)
    if path.suffix.lower() not in MESH_SUFFIXES:
        if not path.exists():
            raise InputError("file not found", path)
        if path.is_dir():
            raise InputError("is a directory, expected a mesh file", path)
        raise InputError(f"unknown mesh format '{path.suffix}' (known: {', '.join(sorted(MESH_SUFFIXES))})", path)
    return check_input_file(path, "mesh file")
