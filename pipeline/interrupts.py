"""Ctrl-C and SIGTERM that are never lost.

Python turns Ctrl-C into a :class:`KeyboardInterrupt` raised wherever the program is. Some
libraries catch it by accident: trimesh wraps its optional imports (scipy's KD-tree, embreex)
in ``try: ... except BaseException:``, and the memoryview code Cython compiles into scikit-image
and scipy ignores any exception while it registers its types, so a Ctrl-C landing while such a
module is first imported (the first seconds of a run) would be dropped and the run would go on.

The command line therefore raises through :func:`raising_on_signals`, which also records each
signal, and the pipeline calls :func:`check` between its stages and before any file is put in
place: a signal that was recorded but swallowed is raised again there.
:func:`signals_held` defers the signals round a step that must not be cut in half.
"""

from __future__ import annotations

import contextlib
import signal
import threading

#: The signals held round a step that must not be cut in half (those this platform has).
SIGNALS = tuple(s for s in (getattr(signal, n, None) for n in ("SIGINT", "SIGTERM", "SIGHUP")) if s is not None)
#: The signals the command line unwinds on: Ctrl-C (exit 130) and SIGTERM (exit 143).
RAISED = (signal.SIGINT, signal.SIGTERM)

_received: list[int] = []


class Terminated(KeyboardInterrupt):
    """SIGTERM, raised where the program is, so that it unwinds as Ctrl-C does (the
    run's transaction removes its temporaries); the command line exits 143."""


def _main_thread() -> bool:
    return threading.current_thread() is threading.main_thread()


def _exception(signum: int) -> KeyboardInterrupt:
    return KeyboardInterrupt() if signum == signal.SIGINT else Terminated()


@contextlib.contextmanager
def raising_on_signals():
    """While inside, each of :data:`RAISED` is recorded and raised (Ctrl-C as
    :class:`KeyboardInterrupt`, SIGTERM as :class:`Terminated`). Main thread only."""
    if not _main_thread():
        yield
        return

    def handler(signum, frame):
        _received.append(signum)
        raise _exception(signum)

    _received.clear()
    old = {s: signal.signal(s, handler) for s in RAISED}
    try:
        yield
    finally:
        for s, h in old.items():
            signal.signal(s, h)
        _received.clear()


def check() -> None:
    """Raise again a signal received inside :func:`raising_on_signals` (one a library swallowed:
    had it not been, the program would not be here)."""
    if _received:
        raise _exception(_received[0])


def forget_unhandled() -> None:
    """Tell CPython that the last interrupt was handled, before a ``python -m`` run exits.

    CPython marks a :class:`KeyboardInterrupt` that ends code it runs from a string (``exec``
    and ``eval`` of source text; dataclasses and namedtuples build their methods so, while the
    modules that declare them are first imported) as unhandled, even when it is caught; a
    ``python -m`` run so marked kills itself with SIGINT at exit, and its parent sees the
    signal instead of the exit code (130) the command returned. Every run of a string starts by
    clearing the mark, so an empty one clears it. (The ``facerig`` executable exits with its
    code either way.)
    """
    exec("")


@contextlib.contextmanager
def signals_held():
    """Hold :data:`SIGNALS` while inside (main thread); they are delivered on leaving, in the
    order they came.

    The main thread's signal mask holds a signal sent to it; one the system hands to another
    thread (a process gets Ctrl-C once, on any thread that does not block it, and numpy's BLAS
    and OpenUSD start threads of their own) reaches Python's handler all the same, so the
    handlers are swapped meanwhile for one that only notes the signal.
    """
    if not _main_thread():
        yield
        return
    pending: list[int] = []

    def note(signum, frame):
        if signum not in pending:
            pending.append(signum)

    handlers = {s: h for s in SIGNALS if (h := signal.getsignal(s)) is not None}  # None: set in C
    for s in handlers:
        signal.signal(s, note)
    mask = signal.pthread_sigmask(signal.SIG_BLOCK, SIGNALS) if hasattr(signal, "pthread_sigmask") else None
    try:
        yield
    finally:
        if mask is not None:
            signal.pthread_sigmask(signal.SIG_SETMASK, mask)  # what the mask held is noted now
        for s, h in handlers.items():
            signal.signal(s, h)
        for s in pending:
            signal.raise_signal(s)
