"""All-or-nothing output files: a failure, Ctrl-C or a crash never leaves a partial output.

Two levels, one rule (every file is written to a hidden temporary name in its own folder and
renamed into place):

* :func:`atomic_write` writes one file: it is renamed into place as soon as it is written.
* A :class:`Transaction` holds several: each is written to its temporary name, and all are
  renamed into place together at :meth:`Transaction.commit`, only once every one of them was
  written. Inside ``with Transaction():`` every :func:`atomic_write` (the exporters', the
  report's, the preview's) joins the transaction instead of renaming at once::

      with Transaction() as tx:               # facerig rig / facerig batch, per asset
          export_rig(result, "head.glb")       # the exporters write through atomic_write
          tx.write_text("head.report.json", text)
      # here every file is in place; after an exception none of them is, and the files that
      # were there before are exactly as they were

What is guaranteed:

* On an exception (``KeyboardInterrupt`` and ``SystemExit`` included) the transaction removes
  its own temporaries and the folders it created, and nothing else: it never removes or
  changes a file it did not create.
* The renames of a commit run with SIGINT, SIGTERM and SIGHUP held (from the main thread), so
  an interrupt cannot split the set; a signal that arrives meanwhile is delivered after the
  commit. A rename that fails (a full disk, a permission) puts back every file replaced so
  far, from a hard link made before.
* ``kill -9`` at any moment leaves at most hidden temporaries (``.<name>.facerig-*``) beside
  the outputs, and the outputs either as they were or (during the renames) some new, some old,
  each complete.
"""

from __future__ import annotations

import contextlib
import contextvars
import os
import signal
import tempfile
import threading
from collections.abc import Callable
from pathlib import Path

#: Temporaries are ``.<name>.facerig-<random><suffix>``: hidden, and named after the output.
TEMP_MARK = ".facerig-"

_CURRENT: contextvars.ContextVar[Transaction | None] = contextvars.ContextVar("facerig_transaction", default=None)
_HELD_SIGNALS = tuple(s for s in (getattr(signal, n, None) for n in ("SIGINT", "SIGTERM", "SIGHUP")) if s is not None)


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


def _temporary(path: Path) -> Path:
    """A new empty hidden file beside ``path`` that keeps its suffix (writers such as usd-core
    and trimesh choose the format from the name)."""
    fd, name = tempfile.mkstemp(prefix=f".{path.name}{TEMP_MARK}", suffix=path.suffix or ".tmp", dir=path.parent)
    os.close(fd)
    return Path(name)


def current_transaction() -> Transaction | None:
    """The transaction the calling code runs in (``with Transaction():``), or None."""
    return _CURRENT.get()


class Transaction:
    """A set of output files that are put in place together, or not at all.

    Use it as a context manager (commit on a normal exit, roll back on an exception), or call
    :meth:`commit` / :meth:`rollback` yourself. While it is the current transaction (inside
    ``with``), :func:`atomic_write` and :func:`atomic_write_text` stage into it.

    Methods
    -------
    write(path, write)
        Stage ``path``: ``write(tmp)`` writes its content to the temporary file ``tmp``.
    write_text(path, text), write_bytes(path, data)
        The same for text (UTF-8) and bytes.
    commit()
        Rename every staged file into place; returns their final paths, in staging order.
    rollback()
        Remove this transaction's temporaries and the folders it made; touch nothing else.
    """

    def __init__(self) -> None:
        self._staged: dict[Path, Path] = {}  # final path (absolute) -> temporary
        self._given: dict[Path, Path] = {}  # final path (absolute) -> as the caller named it
        self._made_dirs: list[Path] = []
        self._token = None
        self.done = False

    # -- staging ---------------------------------------------------------------------------
    @property
    def paths(self) -> list[Path]:
        """The final paths staged so far, as the callers named them."""
        return list(self._given.values())

    def write(self, path: str | os.PathLike, write: Callable[[Path], None]) -> Path:
        """Stage ``path``, its content written by ``write(tmp)``; returns ``path``.

        Raises
        ------
        ValueError
            When ``path`` is staged twice, or the transaction is finished.
        """
        path = Path(path)
        key = Path(os.path.abspath(path))
        if self.done:
            raise ValueError("the transaction is already finished")
        if key in self._staged:
            raise ValueError(f"{path} is written twice in one transaction")
        self._made_dirs.extend(_make_dirs(key.parent))
        tmp = _temporary(key)
        self._staged[key] = tmp
        self._given[key] = path
        write(tmp)
        os.chmod(tmp, 0o666 & ~_umask())  # mkstemp makes 0600; outputs get the usual mode
        return path

    def write_text(self, path: str | os.PathLike, text: str) -> Path:
        return self.write(path, lambda tmp: tmp.write_text(text, encoding="utf-8"))

    def write_bytes(self, path: str | os.PathLike, data: bytes) -> Path:
        return self.write(path, lambda tmp: tmp.write_bytes(data))

    # -- finishing -------------------------------------------------------------------------
    def commit(self) -> list[Path]:
        """Rename every staged file into place (signals held meanwhile); on a failed rename,
        put back the files replaced so far and raise."""
        if self.done:
            raise ValueError("the transaction is already finished")
        with _signals_held():
            backups: dict[Path, tuple[bool, Path | None]] = {}
            try:
                for final, tmp in self._staged.items():
                    backups[final] = (final.exists(), _backup(final))
                    os.replace(tmp, final)
            except BaseException:
                _restore(backups)
                self.rollback()
                raise
            for _, link in backups.values():
                if link is not None:
                    link.unlink(missing_ok=True)
            self.done = True
        return self.paths

    def rollback(self) -> None:
        """Remove the temporaries still there and the (empty) folders this transaction made."""
        for tmp in self._staged.values():
            with contextlib.suppress(OSError):
                tmp.unlink(missing_ok=True)
        for d in reversed(self._made_dirs):
            with contextlib.suppress(OSError):
                d.rmdir()  # only when empty
        self.done = True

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


@contextlib.contextmanager
def _signals_held():
    """Hold SIGINT, SIGTERM and SIGHUP while inside (main thread, POSIX); they are delivered
    on leaving."""
    if not hasattr(signal, "pthread_sigmask") or threading.current_thread() is not threading.main_thread():
        yield
        return
    old = signal.pthread_sigmask(signal.SIG_BLOCK, _HELD_SIGNALS)
    try:
        yield
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, old)


def atomic_write(path: str | os.PathLike, write: Callable[[Path], None]) -> Path:
    """Write ``path`` through ``write(tmp)`` on a hidden temporary beside it, then rename.

    Inside a :class:`Transaction` the file is staged and renamed at the transaction's commit;
    otherwise it is renamed at once. On any exception the temporary is removed, ``path`` is
    left as it was and the exception propagates.
    """
    tx = current_transaction()
    if tx is not None:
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
