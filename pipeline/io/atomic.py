"""All-or-nothing output files: a failure, Ctrl-C or a crash never leaves a partial output.

One rule: every file is written under its own name into a hidden staging folder beside its
destination (``.facerig-staging-<host>-<pid>-<random>``, on the same file system), and renamed
into place only once every file of the run is written.

* :func:`atomic_write` writes one file: it is renamed into place as soon as it is written.
* A :class:`Transaction` holds several: all are renamed into place together at
  :meth:`Transaction.commit`. Inside ``with Transaction():`` every :func:`atomic_write` (the
  exporters', the report's, the preview's) joins the transaction instead of renaming at once,
  and :meth:`Transaction.path` gives the staging path to write a file at directly::

      with Transaction() as tx:               # facerig rig / facerig batch, per asset
          export_rig(result, "head.glb")       # the exporters write through atomic_write
          tx.write_text("head.report.json", text)
      # here every file is in place; after an exception none of them is, and the files that
      # were there before are exactly as they were

  Files in a staging folder are written under their final names, so files that name each
  other (a ``.gltf`` and its ``.bin``) keep working once moved; a file a writer adds on its
  own beside one it was asked for (a ``.gltf``'s ``.bin``) is renamed with the others.

What is guaranteed:

* On an exception (``KeyboardInterrupt`` and ``SystemExit`` included; the command line turns
  SIGTERM into one) the transaction removes its staging folders and the folders it created,
  and nothing else: it never removes or changes a file it did not create.
* The renames of a commit run with SIGINT, SIGTERM and SIGHUP held (from the main thread), so
  an interrupt cannot split the set; a signal that arrives meanwhile is delivered after the
  commit. A rename that fails (a full disk, a permission) puts back every file replaced so
  far, from a hard link made before, and removes the ones that were not there.
* ``kill -9`` at any moment leaves at most a hidden staging folder (and, during the renames,
  a hidden backup link) beside the outputs, and the outputs either as they were or (during the
  renames) some new, some old, each complete. :func:`remove_stale_staging`, run by every new
  transaction on the folders it writes into, removes the staging folders of processes of this
  host that are gone.
"""

from __future__ import annotations

import contextlib
import contextvars
import os
import shutil
import socket
import tempfile
from collections.abc import Callable
from pathlib import Path

from facerig import interrupts

#: Every hidden file or folder a transaction makes beside the outputs has this in its name.
TEMP_MARK = ".facerig-"
#: A staging folder is ``.facerig-staging-<host>-<pid>-<random>``.
STAGING_PREFIX = ".facerig-staging-"

_CURRENT: contextvars.ContextVar[Transaction | None] = contextvars.ContextVar("facerig_transaction", default=None)


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def _make_dirs(folder: Path) -> list[Path]:
    """Create ``folder`` and its missing parents; the ones created, outermost first."""
    missing = []
    while not folder.exists():
        missing.append(folder)
        if folder.parent == folder:
            break
        folder = folder.parent
    made = []
    for d in reversed(missing):
        try:
            d.mkdir()
        except FileExistsError:
            continue
        made.append(d)
    return made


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


def current_transaction() -> Transaction | None:
    """The transaction the calling code runs in (``with Transaction():``), or None."""
    return _CURRENT.get()


@contextlib.contextmanager
def outside_transaction():
    """While inside, :func:`atomic_write` writes at once even within a transaction (for scratch
    files a step writes and reads back, such as the review page's temporary GLB)."""
    token = _CURRENT.set(None)
    try:
        yield
    finally:
        _CURRENT.reset(token)


class Transaction:
    """A set of output files that are put in place together, or not at all.

    Use it as a context manager (commit on a normal exit, roll back on an exception), or call
    :meth:`commit` / :meth:`rollback` yourself. While it is the current transaction (inside
    ``with``), :func:`atomic_write` and :func:`atomic_write_text` stage into it.

    Methods
    -------
    write(path, write)
        Stage ``path``: ``write(tmp)`` writes its content to the staging path ``tmp``.
    write_text(path, text), write_bytes(path, data)
        The same for text (UTF-8) and bytes.
    path(path)
        The staging path to write ``path`` at directly (its writer may add files beside it).
    commit()
        Rename every staged file into place: first the files writers added on their own, then
        the files staged, in the order staged (the last one appears last: a record that the
        others are complete); returns their final paths in that order.
    rollback()
        Remove this transaction's staging folders and the folders it made; touch nothing else.
    """

    def __init__(self) -> None:
        self._staging: dict[Path, Path] = {}  # destination folder (absolute) -> its staging folder
        self._finals: dict[Path, Path] = {}  # final path (absolute) -> as the caller named it
        self._made_dirs: list[Path] = []
        self._token = None
        self.committed: list[Path] = []
        self.done = False

    # -- staging ---------------------------------------------------------------------------
    @property
    def paths(self) -> list[Path]:
        """The final paths: those put in place once committed, else those staged so far (as
        the callers named them)."""
        return list(self.committed) if self.committed else list(self._finals.values())

    def _final(self, path: Path) -> Path:
        """``path``, or the destination of a path inside one of this transaction's staging folders."""
        key = Path(os.path.abspath(path))
        for folder, staging in self._staging.items():
            if key.parent == staging:
                return folder / key.name
        return key

    def path(self, path: str | os.PathLike) -> Path:
        """The staging path to write ``path`` at (its folder is made if needed).

        Raises
        ------
        ValueError
            When ``path`` is staged twice, or the transaction is finished.
        """
        if self.done:
            raise ValueError("the transaction is already finished")
        given = Path(path)
        key = self._final(given)
        if key in self._finals:
            raise ValueError(f"{given} is written twice in one transaction")
        folder = key.parent
        if folder not in self._staging:
            self._made_dirs.extend(_make_dirs(folder))
            remove_stale_staging(folder)
            self._staging[folder] = Path(tempfile.mkdtemp(prefix=STAGING_PREFIX + _owner_tag(), dir=folder))
        self._finals[key] = given if key == Path(os.path.abspath(given)) else key
        return self._staging[folder] / key.name

    def write(self, path: str | os.PathLike, write: Callable[[Path], None]) -> Path:
        """Stage ``path``, its content written by ``write(tmp)``; returns ``path``."""
        tmp = self.path(path)
        write(tmp)
        if tmp.is_file():
            os.chmod(tmp, 0o666 & ~_umask())  # a writer's mkstemp makes 0600; outputs get the usual mode
        return Path(path)

    def write_text(self, path: str | os.PathLike, text: str) -> Path:
        return self.write(path, lambda tmp: tmp.write_text(text, encoding="utf-8"))

    def write_bytes(self, path: str | os.PathLike, data: bytes) -> Path:
        return self.write(path, lambda tmp: tmp.write_bytes(data))

    def staged(self) -> list[tuple[Path, Path]]:
        """``(temporary, final)`` of every file written so far, in the order :meth:`commit` uses."""
        asked = [(self._staging[f.parent] / f.name, f, given) for f, given in self._finals.items()]
        asked_tmp = {tmp for tmp, _, _ in asked}
        extra = []
        for folder, staging in self._staging.items():
            # a writer's own hidden temporary file is never an output
            found = (p for p in sorted(staging.iterdir()) if p.is_file() and not p.name.startswith("."))
            extra.extend((p, folder / p.name) for p in found if p not in asked_tmp)
        return extra + [(tmp, given) for tmp, _, given in asked if tmp.is_file()]

    # -- finishing -------------------------------------------------------------------------
    def commit(self) -> list[Path]:
        """Rename every staged file into place (signals held meanwhile); on a failed rename,
        put back the files replaced so far and raise."""
        if self.done:
            raise ValueError("the transaction is already finished")
        interrupts.check()  # a Ctrl-C some library swallowed: nothing goes in place
        with interrupts.signals_held():
            backups: dict[Path, tuple[bool, Path | None]] = {}
            try:
                for tmp, final in self.staged():
                    key = Path(os.path.abspath(final))
                    backups[key] = (key.exists(), _backup(key))
                    os.replace(tmp, key)
                    self.committed.append(Path(final))
            except BaseException:
                _restore(backups)
                self.committed.clear()
                self.rollback()
                raise
            for _, link in backups.values():
                if link is not None:
                    link.unlink(missing_ok=True)
            self._discard()
            self.done = True
        return list(self.committed)

    def _discard(self) -> None:
        for staging in self._staging.values():
            shutil.rmtree(staging, ignore_errors=True)
        self._staging.clear()

    def rollback(self) -> None:
        """Remove the staging folders and the (empty) folders this transaction made."""
        self._discard()
        for d in reversed(self._made_dirs):
            with contextlib.suppress(OSError):
                d.rmdir()  # only when empty
        self.done = True

    discard = rollback

    def __enter__(self) -> Transaction:
        self._token = _CURRENT.set(self)
        return self

    def __exit__(self, kind, exc, tb) -> None:
        _CURRENT.reset(self._token)
        if self.done:
            return
        if kind is None:
            self.commit()
        else:
            self.rollback()


def _backup(final: Path) -> Path | None:
    """A hard link to the file at ``final`` (None when there is none), to restore it from."""
    if not final.is_file():
        return None
    link = final.with_name(f".{final.name}{TEMP_MARK}backup-{os.getpid()}")
    link.unlink(missing_ok=True)
    try:
        os.link(final, link)
    except OSError:  # a file system without hard links: the old file cannot be put back
        return None
    return link


def _restore(backups: dict[Path, tuple[bool, Path | None]]) -> None:
    """Undo the renames of a failed commit: put back each replaced file from its hard link,
    remove each file that was not there before (the commit renamed it in)."""
    for final, (existed, link) in backups.items():
        with contextlib.suppress(OSError):
            if link is not None:
                os.replace(link, final)
            elif not existed and final.is_file():
                final.unlink()


def atomic_write(path: str | os.PathLike, write: Callable[[Path], None]) -> Path:
    """Write ``path`` through ``write(tmp)`` in a hidden staging folder beside it, then rename.

    Inside a :class:`Transaction` the file is staged and renamed at the transaction's commit
    (a ``path`` inside its staging folder, from :meth:`Transaction.path`, is written there);
    otherwise it is renamed at once. On any exception ``path`` is left as it was, the staging
    is removed and the exception propagates.
    """
    tx = current_transaction()
    if tx is not None:
        if tx._final(Path(path)) in tx._finals:  # a path the caller staged with tx.path()
            write(Path(path))
            return Path(path)
        return tx.write(path, write)
    single = Transaction()
    try:
        single.write(path, write)
        single.commit()
    except BaseException:
        single.rollback()
        raise
    return Path(path)


def atomic_write_text(path: str | os.PathLike, text: str) -> Path:
    """Write ``text`` (UTF-8) atomically (or into the current transaction)."""
    return atomic_write(path, lambda tmp: tmp.write_text(text, encoding="utf-8"))


def check_writable(path: str | os.PathLike) -> None:
    """Check, before any work, that ``path`` can be written as an output file.

    Raises
    ------
    InputError
        When ``path`` is a directory or not a regular file (a FIFO, a device), or when its
        folder (or the nearest existing folder above it, where the missing ones would be made)
        is not a writable directory.
    """
    from facerig.errors import InputError

    path = Path(path)
    if path.is_dir():
        raise InputError("is a directory: give a file name", path)
    if path.exists() and not path.is_file():
        raise InputError("exists and is not a regular file (a FIFO or a device?): give a file name", path)
    folder = Path(os.path.abspath(path)).parent
    while not folder.exists() and folder.parent != folder:
        folder = folder.parent
    if not folder.is_dir():
        raise InputError(f"cannot make its folder: {folder} is a file", path)
    if not os.access(folder, os.W_OK | os.X_OK):
        raise InputError(f"cannot write into the folder {folder} (permission denied)", path)
