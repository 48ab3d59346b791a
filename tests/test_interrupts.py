"""Signals held round a step that must not be cut in half, whichever thread the system gives them to."""

import subprocess
import sys
import textwrap

import pytest

HELD = textwrap.dedent(
    """
    import os, signal, sys, threading, time
    from facerig.interrupts import signals_held

    signal.signal(signal.SIGINT, signal.default_int_handler)  # a background job starts with it ignored
    waiting = threading.Event()
    if sys.argv[1] == "other-thread":
        # a thread started before the hold does not block the signal: the system gives it the
        # signal the main thread blocks (as with numpy's BLAS threads)
        threading.Thread(target=waiting.wait, daemon=True).start()
    steps = []
    try:
        with signals_held():
            os.kill(os.getpid(), signal.SIGINT)
            time.sleep(0.2)
            steps.append("finished inside")
        steps.append("after")
    except KeyboardInterrupt:
        steps.append("interrupted on leaving")
    waiting.set()
    print(steps, signal.getsignal(signal.SIGINT) is signal.default_int_handler)
    """
)


@pytest.mark.parametrize("where", ["main-thread", "other-thread"])
def test_a_held_ctrl_c_comes_on_leaving(where):
    run = subprocess.run([sys.executable, "-c", HELD, where], capture_output=True, text=True, timeout=60)
    assert run.returncode == 0, run.stderr
    assert run.stdout.strip() == "['finished inside', 'interrupted on leaving'] True"
