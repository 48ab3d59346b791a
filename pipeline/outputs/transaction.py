"""All-or-nothing output: files are written under temporary names and renamed into place together.

>>> with StagedOutputs() as stage:                      # doctest: +SKIP
...     export_rig(result, stage.path("out/head.glb"))
...     atomic_write_text(stage.path("out/head.report.json"), text)
...     stage.commit()                                   # every file renamed into place

Each destination folder gets one hidden staging folder (``.facerig-staging-<host>-<pid>-<random>``)
on the same file system, and the writers write there under the final names, so that files that
name each other (a ``.gltf`` and its ``.bin``) keep working once moved. Nothing outside the
staging folders changes until :meth:`StagedOutputs.commit`; leaving the ``with`` block without
committing (an error, Ctrl-C) removes the staging folders and leaves every existing file as it
was. A process killed outright leaves at most its hidden staging folder, which
:func:`remove_stale_staging` (run by every new transaction on its folders) clears once that
process is gone.
"""

from __future__ import annotations

import os
import shutil
import socket
import tempfile
from pathlib import Path

STAGING_PREFIX = ".facerig-staging-"


def _owner_tag() -> str:
    host = socket.gethostname().replace("-", "_") or "host"
    return f"{host}-{os.getpid()}-"


def _process_alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:  # alive, owned by someone else
        return True
    return True


def remove_stale_staging(folder: str | os.PathLike) -> list[Path]:
    """Remove the staging folders in ``folder`` left by processes of this host that are gone.

    Returns the folders removed. A staging folder of another host, or of a live process, is
    kept.
    """
    folder = Path(folder)
    host = _owner_tag().split("-", 1)[0]
    removed = []
    try:
        entries = list(folder.iterdir())
    except OSError:
        return removed
    for entry in entries:
        if not (entry.name.startswith(STAGING_PREFIX) and entry.is_dir()):
            continue
        parts = entry.name[len(STAGING_PREFIX) :].split("-")
        if len(parts) < 3 or parts[0] != host or not parts[1].isdigit() or _process_alive(int(parts[1])):
            continue
        shutil.rmtree(entry, ignore_errors=True)
        removed.append(entry)
    return removed


class StagedOutputs:
    """A set of output files that appear together, or not at all.

    :meth:`path` gives the temporary path to write a final file at; :meth:`commit` renames
    every file written in the staging folders into its destination folder: first the files the
    writers added on their own (a ``.gltf``'s ``.bin``), then the files asked for with
    :meth:`path`, in the order asked (so the last one asked for appears last: a record that
    the others are complete). Used as a context manager, the staging folders are removed on
    exit whether or not :meth:`commit` ran.
    """

    def __init__(self):
        self._staging: dict[Path, Path] = {}  # destination folder -> its staging folder
        self._finals: list[Path] = []
        self.committed: list[Path] = []

    def __enter__(self) -> StagedOutputs:
        return self

    def __exit__(self, *exc) -> None:
        self.discard()

    def path(self, final: str | os.PathLike) -> Path:
        """The temporary path to write ``final`` at (its folder is made if needed)."""
        final = Path(final)
        if final in self._finals:
            raise ValueError(f"{final} is staged twice")
        folder = final.parent
        if folder not in self._staging:
            folder.mkdir(parents=True, exist_ok=True)
            remove_stale_staging(folder)
            self._staging[folder] = Path(tempfile.mkdtemp(prefix=STAGING_PREFIX + _owner_tag(), dir=folder))
        self._finals.append(final)
        return self._staging[folder] / final.name

    def staged(self) -> list[tuple[Path, Path]]:
        """``(temporary, final)`` of every file written so far, in the order :meth:`commit` uses."""
        asked = [(self._staging[f.parent] / f.name, f) for f in self._finals]
        asked_tmp = {tmp for tmp, _ in asked}
        extra = []
        for folder, staging in self._staging.items():
            # a writer's own hidden temporary file is never an output
            found = (p for p in sorted(staging.iterdir()) if p.is_file() and not p.name.startswith("."))
            extra.extend((p, folder / p.name) for p in found if p not in asked_tmp)
        return extra + [(tmp, final) for tmp, final in asked if tmp.is_file()]

    def final_of(self, tmp: str | os.PathLike) -> Path:
        """The destination of a file written in a staging folder."""
        tmp = Path(tmp)
        for folder, staging in self._staging.items():
            if tmp.parent == staging:
                return folder / tmp.name
        raise ValueError(f"{tmp} is not in a staging folder")

    def commit(self) -> list[Path]:
        """Rename every staged file into place; returns the final paths, in that order."""
        for tmp, final in self.staged():
            os.replace(tmp, final)
            self.committed.append(final)
        return list(self.committed)

    def discard(self) -> None:
        """Remove the staging folders and what is left in them."""
        for staging in self._staging.values():
            shutil.rmtree(staging, ignore_errors=True)
        self._staging.clear()
