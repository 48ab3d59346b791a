"""Nothing lost: one transaction per run, checks before the work, interrupts at every stage.

The command-line tests run the real ``facerig`` in a subprocess over a folder that already holds
the outputs of an earlier good run, and check that a failed, interrupted or killed rerun leaves
them exactly as they were (bytes and modification times) and leaves no file of its own behind
but, after ``kill -9``, hidden temporaries.
"""

import os
import select
import shutil
import signal
import stat
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest
import trimesh

import facerig
from facerig.errors import InputError
from facerig.io.atomic import TEMP_MARK, Transaction, atomic_write, atomic_write_text, check_writable
from facerig.io.resources import data_dir

OUTS = ("face.glb", "face.usda", "face.report.json", "face.preview.png")
RIG = ("--reference", "human", "--resolution", "160")


def _outputs_args(names=OUTS):
    glb, usda, report, preview = names
    return ["--out", glb, "--out", usda, "--report", report, "--preview", preview]


def _env(site=None):
    path = [str(site)] if site else []
    return {**os.environ, "PYTHONPATH": os.pathsep.join([*path, str(Path(facerig.__file__).resolve().parent.parent)])}


def run(*args, cwd, site=None, **kw):
    return subprocess.run(
        [sys.executable, "-m", "facerig", *map(str, args)],
        capture_output=True,
        text=True,
        cwd=cwd,
        env=_env(site),
        **kw,
    )


def snapshot(folder: Path) -> dict:
    """Every file of ``folder``: its bytes and modification time."""
    return {p.name: (p.read_bytes(), p.stat().st_mtime_ns) for p in sorted(folder.iterdir()) if p.is_file()}


@pytest.fixture(scope="module")
def good(tmp_path_factory):
    """A folder with a face and the outputs of a good run (timings left out: reproducible)."""
    d = tmp_path_factory.mktemp("good")
    shutil.copy(data_dir("samples") / "face.ply", d / "face.ply")
    r = run("rig", "face.ply", *RIG, *_outputs_args(), "--no-timings", cwd=d)
    assert r.returncode == 0, r.stderr
    return d


@pytest.fixture()
def rerun(good, tmp_path):
    """A copy of the good run's folder (modification times kept) to rerun in."""
    d = tmp_path / "asset"
    shutil.copytree(good, d)
    return d


# -- the transaction itself ---------------------------------------------------------------------
def test_a_transaction_puts_every_file_in_place_at_commit(tmp_path):
    (tmp_path / "old.txt").write_text("old")
    with Transaction() as tx:
        atomic_write_text(tmp_path / "old.txt", "new")
        tx.write_bytes(tmp_path / "sub" / "b.bin", b"\x00\x01")
        # nothing is in place before the commit
        assert (tmp_path / "old.txt").read_text() == "old" and not (tmp_path / "sub" / "b.bin").exists()
    assert (tmp_path / "old.txt").read_text() == "new" and (tmp_path / "sub" / "b.bin").read_bytes() == b"\x00\x01"
    assert tx.paths == [tmp_path / "old.txt", tmp_path / "sub" / "b.bin"]
    assert not [p for p in tmp_path.rglob("*") if TEMP_MARK in p.name]
    assert stat.S_IMODE((tmp_path / "old.txt").stat().st_mode) == 0o666 & ~_umask()


def _umask():
    mask = os.umask(0)
    os.umask(mask)
    return mask


@pytest.mark.parametrize("error", [RuntimeError("a bug"), KeyboardInterrupt()])
def test_an_exception_leaves_every_file_as_it_was_and_removes_only_its_temporaries(tmp_path, error):
    (tmp_path / "a.txt").write_text("a")
    (tmp_path / "keep.txt").write_text("not ours")
    before = snapshot(tmp_path)
    with pytest.raises(type(error)), Transaction():
        atomic_write_text(tmp_path / "a.txt", "new a")
        atomic_write(tmp_path / "made" / "deep" / "c.txt", lambda tmp: tmp.write_text("c"))
        raise error
    assert snapshot(tmp_path) == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.txt", "keep.txt"]  # the folders it made are gone


def test_a_failed_write_inside_a_transaction_rolls_back_everything(tmp_path):
    def broken(tmp):
        tmp.write_bytes(b"half")
        raise OSError("disk full")

    (tmp_path / "a.txt").write_text("a")
    before = snapshot(tmp_path)
    with pytest.raises(OSError, match="disk full"), Transaction():
        atomic_write_text(tmp_path / "a.txt", "new")
        atomic_write(tmp_path / "b.bin", broken)
    assert snapshot(tmp_path) == before


def test_a_rename_that_fails_at_commit_puts_back_what_it_had_replaced(tmp_path):
    (tmp_path / "a.txt").write_text("a")
    tx = Transaction()
    tx.write_text(tmp_path / "a.txt", "new a")
    tx.write_text(tmp_path / "new.txt", "new")
    tx.write_text(tmp_path / "b", "b")
    (tmp_path / "b").mkdir()  # a folder appears where the last file goes: its rename fails
    (tmp_path / "b" / "x").write_text("x")
    with pytest.raises(OSError):
        tx.commit()
    assert (tmp_path / "a.txt").read_text() == "a"  # put back
    assert not (tmp_path / "new.txt").exists()  # it was not there before
    assert (tmp_path / "b" / "x").read_text() == "x"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.txt", "b"]


def test_a_file_staged_twice_is_an_error(tmp_path):
    with pytest.raises(ValueError, match="twice"), Transaction() as tx:
        tx.write_text(tmp_path / "a.txt", "1")
        tx.write_text(tmp_path / "." / "a.txt", "2")
    assert list(tmp_path.iterdir()) == []


def test_atomic_write_outside_a_transaction_renames_at_once(tmp_path):
    atomic_write_text(tmp_path / "a.txt", "a")
    assert [p.name for p in tmp_path.iterdir()] == ["a.txt"]


def test_check_writable(tmp_path):
    check_writable(tmp_path / "new" / "deeper" / "a.glb")  # folders that would be made
    (tmp_path / "d").mkdir()
    with pytest.raises(InputError, match="is a directory"):
        check_writable(tmp_path / "d")
    (tmp_path / "f").write_text("")
    with pytest.raises(InputError, match="is a file"):
        check_writable(tmp_path / "f" / "a.glb")
    os.mkfifo(tmp_path / "fifo")
    with pytest.raises(InputError, match="not a regular file"):
        check_writable(tmp_path / "fifo")
    if os.geteuid() != 0:  # root may write anywhere
        (tmp_path / "ro").mkdir(mode=0o555)
        with pytest.raises(InputError, match="permission denied"):
            check_writable(tmp_path / "ro" / "a.glb")


# -- the command line ---------------------------------------------------------------------------
def test_a_rerun_with_one_bad_output_name_fails_at_once_and_keeps_the_earlier_outputs(rerun):
    before = snapshot(rerun)
    for bad in (["--out", "face.fbx"], ["--preview", "p.jpg"], ["--report", "r.txt"], ["--out", "face.ply"]):
        t0 = time.perf_counter()
        r = run("rig", "face.ply", *RIG, *_outputs_args(), *bad, "-v", cwd=rerun)
        seconds = time.perf_counter() - t0
        assert r.returncode == 2, r.stderr
        errors = [line for line in r.stderr.splitlines() if not line.startswith("facerig: info:")]
        assert len(errors) == 1 and bad[1] in errors[0], r.stderr
        assert "loading" not in r.stderr, "checked after the work started"
        assert snapshot(rerun) == before, bad
        print(f"{bad}: exit 2 after {seconds:.2f} s (the interpreter's start included)")


def test_the_same_inputs_give_the_same_bytes(good, tmp_path):
    d = tmp_path / "again"
    d.mkdir()
    shutil.copy(good / "face.ply", d / "face.ply")
    r = run("rig", "face.ply", *RIG, *_outputs_args(), "--no-timings", cwd=d)
    assert r.returncode == 0, r.stderr
    for name in OUTS:
        assert (d / name).read_bytes() == (good / name).read_bytes(), name


def test_a_bug_in_one_exporter_keeps_the_earlier_outputs(rerun, failing_site):
    before = snapshot(rerun)
    r = run("rig", "face.ply", *RIG, *_outputs_args(), "--out", "x.boom", cwd=rerun, site=failing_site)
    assert r.returncode == 2 and "of test-exporters failed: RuntimeError: the exporter has a bug" in r.stderr
    assert snapshot(rerun) == before


@pytest.fixture(scope="module")
def failing_site(tmp_path_factory):
    """A third-party plugin (an entry point of group ``facerig``): ``.boom`` fails with a bug;
    ``.block`` waits on the FIFO ``$BLOCKING_FIFO`` before writing (so a test can interrupt
    the export stage at a moment it knows); with ``$BLOCKING_PREVIEW`` set the preview waits on
    it too."""
    site = tmp_path_factory.mktemp("site")
    (site / "test_exporters.py").write_text(
        textwrap.dedent("""
        import os
        from facerig.hookspecs import hookimpl
        from facerig.io.atomic import atomic_write

        class Failing:
            name, suffixes = "failing", (".boom",)

            def write(self, result, path, **options):
                raise RuntimeError("the exporter has a bug")

        class Blocking:
            name, suffixes = "blocking", (".block",)

            def write(self, result, path, **options):
                def wait(tmp):
                    tmp.write_bytes(b"started")
                    with open(os.environ["BLOCKING_FIFO"], "rb") as fifo:  # blocks until a writer opens it
                        tmp.write_bytes(fifo.read())
                atomic_write(path, wait)

        if os.environ.get("BLOCKING_PREVIEW"):
            # the preview waits on the FIFO too (so a test can interrupt it at a moment it knows)
            import facerig.outputs.preview as preview

            render = preview.preview_rig

            def blocked(*args, **kwargs):
                with open(os.environ["BLOCKING_FIFO"], "rb") as fifo:
                    fifo.read()
                return render(*args, **kwargs)

            preview.preview_rig = blocked

        @hookimpl
        def facerig_exporters():
            return [Failing(), Blocking()]
    """)
    )
    dist = site / "test_exporters-1.0.dist-info"
    dist.mkdir()
    (dist / "METADATA").write_text("Metadata-Version: 2.1\nName: test-exporters\nVersion: 1.0\n")
    (dist / "entry_points.txt").write_text("[facerig]\ntest_exporters = test_exporters\n")
    return site


def _start(args, cwd, site=None, env=None):
    return subprocess.Popen(
        [sys.executable, "-m", "facerig", *map(str, args)],
        cwd=cwd,
        env={**_env(site), **(env or {})},
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )


_UNREAD: dict[int, bytes] = {}  # per process: stderr read past the line waited for


def _wait_for(proc, text: str, timeout: float = 240.0) -> str:
    """The stderr read until a line containing ``text`` (the process keeps running).

    It reads the pipe itself (``os.read``), not through ``proc.stderr``'s buffer: lines written
    together arrive in one read, and a line left in the file object's buffer is one ``select``
    does not see, so the wait would last until the process wrote again (the end of the stage).
    """
    data = _UNREAD.pop(proc.pid, b"")
    deadline = time.monotonic() + timeout
    fd = proc.stderr.fileno()
    while True:
        lines = data.split(b"\n")
        for i, line in enumerate(lines[:-1]):
            if text.encode() in line:
                _UNREAD[proc.pid] = b"\n".join(lines[i + 1 :])
                return b"\n".join(lines[: i + 1]).decode() + "\n"
        if time.monotonic() > deadline:
            break
        ready, _, _ = select.select([fd], [], [], 1.0)
        if ready:
            chunk = os.read(fd, 65536)
            if not chunk:
                break
            data += chunk
    proc.kill()
    raise AssertionError(f"never saw {text!r}; stderr: {data.decode(errors='replace')}")


def _rest(proc, timeout: float = 240.0) -> str:
    """The rest of the stderr, from the line :func:`_wait_for` saw, once the process ends."""
    _, rest = proc.communicate(timeout=timeout)
    return _UNREAD.pop(proc.pid, b"").decode() + rest


@pytest.fixture(scope="module")
def big_target(tmp_path_factory):
    """A mesh that takes about a second to read (so an interrupt lands while it is read)."""
    sphere = trimesh.creation.icosphere(7)
    path = tmp_path_factory.mktemp("big") / "big.obj"
    sphere.export(path)
    return path


# (stage, what the run logs as the stage starts, the next stage's line: it must not be reached)
STAGES = [
    ("load", "loading", "rigging"),
    ("rig", "rigging", "writing"),
    ("export", "writing x.block", "rendering the preview"),
    ("preview", "rendering the preview", "putting"),
]


@pytest.mark.timeout(300)  # a rig in a subprocess: minutes on a loaded machine
@pytest.mark.parametrize("stage,starts,next_stage", STAGES, ids=[s[0] for s in STAGES])
def test_sigint_at_any_stage_keeps_the_earlier_outputs_and_leaves_nothing(
    rerun, failing_site, big_target, stage, starts, next_stage
):
    before = snapshot(rerun)
    target = big_target if stage == "load" else "face.ply"
    fifo = rerun.parent / "fifo"
    os.mkfifo(fifo)
    blocking = ["--out", "x.block"] if stage == "export" else []  # written after face.glb and face.usda
    args = ["rig", target, *RIG, *_outputs_args(), *blocking, "-v"]
    env = {"BLOCKING_FIFO": str(fifo), **({"BLOCKING_PREVIEW": "1"} if stage == "preview" else {})}
    proc = _start(args, rerun, failing_site, env=env)
    _wait_for(proc, starts)
    if stage not in ("export", "preview"):
        time.sleep(0.1)
    proc.send_signal(signal.SIGINT)
    rest = _rest(proc)
    assert proc.returncode == 130, rest
    assert next_stage not in rest and "Traceback" not in rest, rest
    assert snapshot(rerun) == before


# Ctrl-C while trimesh first imports its optional parts (networkx, in trimesh.graph): trimesh
# catches BaseException there; the run must stop all the same (it went on and wrote its
# outputs). Not scipy's KD-tree, which trimesh imports the same way: the options' check imports
# it before the mesh is read
CTRL_C_IN_TRIMESH_IMPORT = textwrap.dedent(
    """
    import importlib.abc, os, signal, sys

    class CtrlC(importlib.abc.MetaPathFinder):
        def find_spec(self, name, path, target=None):
            if name == "networkx" and "trimesh" in sys.modules:
                sys.meta_path.remove(self)
                os.kill(os.getpid(), signal.SIGINT)
            return None

    sys.meta_path.insert(0, CtrlC())
    from facerig.cli import main

    sys.exit(main(sys.argv[1:]))
    """
)


def test_sigint_a_library_swallows_still_stops_the_run(rerun):
    before = snapshot(rerun)
    args = ["rig", "face.ply", *RIG, *_outputs_args(), "-v"]
    command = [sys.executable, "-c", CTRL_C_IN_TRIMESH_IMPORT, *args]
    r = subprocess.run(command, capture_output=True, text=True, cwd=rerun, env=_env())
    assert r.returncode == 130, r.stderr
    assert "loading" in r.stderr and "rigging" not in r.stderr and "Traceback" not in r.stderr, r.stderr
    assert snapshot(rerun) == before


# Ctrl-C inside code Python runs from a string (dataclasses and namedtuples build their methods
# so, while the modules that declare them are first imported: the first seconds of a run).
# CPython marks such an interrupt as unhandled even when it is caught, and a ``python -m`` run so
# marked killed itself with SIGINT at exit: its parent saw -2 instead of the 130 it returned.
CTRL_C_IN_EXEC = textwrap.dedent(
    """
    import sys

    import facerig.cli.main

    cli = sys.modules["facerig.cli.main"]  # the package's ``main`` is the function


    def _run(args, run=cli._run):
        def interrupted(args):
            exec("import os, signal\\nos.kill(os.getpid(), signal.SIGINT)\\nwhile True: pass")

        args.func = interrupted
        return run(args)

    cli._run = _run
    """
)


def test_python_m_exits_130_after_a_ctrl_c_in_code_run_from_a_string(rerun, tmp_path):
    (tmp_path / "sitecustomize.py").write_text(CTRL_C_IN_EXEC)
    r = run("rig", "face.ply", *RIG, *_outputs_args(), cwd=rerun, site=tmp_path)
    assert r.returncode == 130, r.stderr


def test_a_swallowed_signal_is_raised_again_at_the_next_check():
    from facerig import interrupts

    with interrupts.raising_on_signals():
        interrupts.check()  # nothing received: nothing raised
        try:
            signal.raise_signal(signal.SIGTERM)
        except BaseException:  # what trimesh does round its optional imports
            pass
        with pytest.raises(interrupts.Terminated):
            interrupts.check()
    interrupts.check()  # outside: forgotten


@pytest.mark.timeout(300)  # a rig in a subprocess: minutes on a loaded machine
def test_kill_9_leaves_at_most_hidden_temporaries(rerun):
    before = snapshot(rerun)
    proc = _start(["rig", "face.ply", *RIG, *_outputs_args(), "-v"], rerun)
    _wait_for(proc, "rendering the preview")  # the rig files are written to their temporaries by now
    proc.kill()
    proc.wait(timeout=60)
    after = snapshot(rerun)
    left = sorted({p.name for p in rerun.iterdir()} - set(before))
    assert left and all(n.startswith(".") and TEMP_MARK in n for n in left), left  # a hidden staging folder
    assert {n: after[n] for n in before} == before
    r = run("rig", "face.ply", *RIG, "--report", "again.json", "--no-timings", cwd=rerun)
    assert r.returncode == 0, r.stderr
    assert not [n for n in left if (rerun / n).exists()], "the next run in the folder removes the dead run's staging"


@pytest.mark.timeout(300)  # a rig in a subprocess: minutes on a loaded machine
def test_sigterm_unwinds_as_ctrl_c_does(rerun):
    before = snapshot(rerun)
    proc = _start(["rig", "face.ply", *RIG, *_outputs_args(), "-v"], rerun)
    _wait_for(proc, "rendering the preview")
    proc.send_signal(signal.SIGTERM)
    rest = _rest(proc)
    assert proc.returncode == 143 and "Traceback" not in rest, rest
    assert snapshot(rerun) == before
