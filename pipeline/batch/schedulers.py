"""Where a batch's assets are rigged: in this process, in a pool of local processes, or as the
tasks of a Dask distributed cluster.

Each scheduler is a context manager (entering it checks that it can run: a Dask cluster is
reached then) whose :meth:`run` takes :class:`Job` s and yields ``(job, result)`` as each
finishes, in the order they finish. A job is :func:`facerig.ingest` of one asset, which never
raises for a bad asset; the schedulers add what only they can see: a worker process that died.

- ``local``: one asset after the other, here.
- ``processes``: a :class:`concurrent.futures.ProcessPoolExecutor` of N processes (started
  fresh, ``spawn``), handed N assets at a time. When a process dies (killed, out of memory), the
  pool breaks: the assets it held are rigged again, once, each in a process of its own (so the
  one that kills its process fails alone), and the rest go on in a new pool.
- ``tcp://HOST:PORT``: each asset a task of the Dask scheduler there (``pip install
  "facerig[dask]"``). The workers need facerig installed and must see the sources and the
  output folder at the same paths (a shared file system). A task whose worker dies is run
  again on another by Dask itself (the scheduler's ``distributed.scheduler.allowed-failures``,
  3 by default); once those are used up the asset fails.
"""

from __future__ import annotations

import logging
import multiprocessing
import os
import uuid
from collections import deque
from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass
from pathlib import Path

from facerig.errors import InputError

log = logging.getLogger(__name__)

#: Seconds to wait for a Dask scheduler to answer.
DASK_CONNECT_TIMEOUT = 20

#: The thread-count variables of the BLAS/OpenMP libraries numpy and scipy may be built with.
THREAD_VARIABLES = ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "BLIS_NUM_THREADS")


@dataclass(frozen=True)
class Job:
    """One asset to rig, as a worker needs it (plain, picklable values)."""

    index: int
    path: str
    out_dir: str
    reference: str
    formats: tuple
    options: tuple = ()  # (name, value), sorted
    review: bool = False
    meters_per_unit: float | None = None  # the unit of a file that declares none
    thumbnail: bool = True  # <stem>.thumbnail.png, the index page's picture of the rig


def run_job(job: Job):
    """Rig one asset (what every scheduler's workers run): :func:`facerig.ingest`."""
    from facerig.ingest import ingest

    try:
        return ingest(
            job.path,
            job.out_dir,
            job.reference,
            job.formats,
            review=job.review,
            thumbnail=job.thumbnail,
            meters_per_unit=job.meters_per_unit,
            **dict(job.options),
        )
    except Exception as exc:  # the worker sees other references or options than the batch checked
        return _died(job, " ".join(f"{exc.__class__.__name__}: {exc}".split()))


def _start_worker(threads: int) -> None:
    """Prepare a fresh pool process before its first asset: at most ``threads`` BLAS threads
    (N processes each running as many threads as there are cores only fight over them; a
    variable the user set is kept), then the rigging modules imported, so that a process's
    start-up overlaps the others' work instead of delaying its first asset."""
    for name in THREAD_VARIABLES:
        os.environ.setdefault(name, str(threads))
    import facerig.outputs.export  # noqa: F401
    import facerig.rig  # noqa: F401  (numpy, scipy, trimesh and the method with them)


def _died(job: Job, why: str):
    from facerig.ingest import IngestResult

    return IngestResult(Path(job.path), "failed", error=f"{job.path}: {why}")


class LocalScheduler:
    """Rig the assets one after the other, in this process."""

    name = "local"
    workers = 1

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        return None

    def run(self, jobs: Iterable[Job], started: Callable | None = None) -> Iterator:
        for job in jobs:
            if started is not None:
                started(job)
            yield job, run_job(job)


class ProcessScheduler(LocalScheduler):
    """Rig the assets in a pool of ``workers`` local processes."""

    name = "processes"

    def __init__(self, workers: int):
        self.workers = int(workers)

    def _pool(self, workers: int):
        from concurrent.futures import ProcessPoolExecutor

        threads = max(1, (os.cpu_count() or 1) // self.workers)
        return ProcessPoolExecutor(
            max_workers=workers,
            mp_context=multiprocessing.get_context("spawn"),
            initializer=_start_worker,
            initargs=(threads,),
        )

    def _shared(self, pending: deque, broken: list) -> Iterator:
        """Rig ``pending`` in one pool, at most ``workers`` assets handed out at a time, until
        they are done or a process dies; then the assets the pool held go to ``broken``."""
        from concurrent.futures import FIRST_COMPLETED, wait
        from concurrent.futures.process import BrokenProcessPool

        pool = self._pool(min(self.workers, len(pending)))
        in_flight: dict = {}
        try:
            while pending or in_flight:
                while pending and len(in_flight) < self.workers:
                    job = pending.popleft()
                    in_flight[pool.submit(run_job, job)] = job
                done, _ = wait(in_flight, return_when=FIRST_COMPLETED)
                if any(isinstance(f.exception(), BrokenProcessPool) for f in done):
                    done, _ = wait(in_flight)  # the others end with the pool
                for future in done:
                    job = in_flight.pop(future)
                    if isinstance(future.exception(), BrokenProcessPool):
                        broken.append(job)
                    else:
                        yield job, future.result()
                if broken:
                    return
        finally:
            pool.shutdown(wait=False, cancel_futures=True)

    def _isolated(self, jobs: list[Job]) -> Iterator:
        """Rig each of ``jobs`` in a process of its own (``workers`` at a time): one that dies
        again fails alone."""
        from concurrent.futures import FIRST_COMPLETED, wait
        from concurrent.futures.process import BrokenProcessPool

        pending, running = deque(jobs), {}
        try:
            while pending or running:
                while pending and len(running) < self.workers:
                    job = pending.popleft()
                    pool = self._pool(1)
                    running[pool.submit(run_job, job)] = (job, pool)
                done, _ = wait(running, return_when=FIRST_COMPLETED)
                for future in done:
                    job, pool = running.pop(future)
                    pool.shutdown(wait=False)
                    if isinstance(future.exception(), BrokenProcessPool):
                        yield job, _died(job, "the worker process died while rigging it (out of memory?)")
                    else:
                        yield job, future.result()
        finally:
            for _, pool in running.values():
                pool.shutdown(wait=False, cancel_futures=True)

    def run(self, jobs: Iterable[Job], started: Callable | None = None) -> Iterator:
        pending = deque(jobs)
        while pending:
            broken: list[Job] = []
            yield from self._shared(pending, broken)
            if broken:
                names = ", ".join(Path(j.path).name for j in broken)
                log.warning("a worker process died: %s rigged again, each in a process of its own", names)
                yield from self._isolated(sorted(broken, key=lambda j: j.index))


class DaskScheduler(LocalScheduler):
    """Rig each asset as a task of the Dask distributed scheduler at ``address``."""

    def __init__(self, address: str):
        self.name = self.address = address
        self.workers = None
        self._client = None

    def __enter__(self):
        try:
            from distributed import Client
        except ImportError:
            raise InputError(f"{self.address}: a Dask scheduler needs Dask: pip install 'facerig[dask]'") from None
        try:
            self._client = Client(self.address, timeout=DASK_CONNECT_TIMEOUT, set_as_default=False)
        except (OSError, TimeoutError) as exc:
            raise InputError(f"{self.address}: cannot reach the Dask scheduler ({exc})") from None
        self.workers = len(self._client.scheduler_info().get("workers", {}))
        log.info("Dask scheduler %s: %d workers", self.address, self.workers)
        return self

    def __exit__(self, *exc):
        if self._client is not None:
            self._client.close()
            self._client = None

    def run(self, jobs: Iterable[Job], started: Callable | None = None) -> Iterator:
        from distributed import as_completed

        run_id = uuid.uuid4().hex[:12]
        futures = {}
        for job in jobs:
            key = f"facerig-ingest-{run_id}-{job.index}"
            futures[self._client.submit(run_job, job, key=key, pure=False)] = job
        try:
            for future in as_completed(futures, loop=self._client.loop):
                job = futures[future]
                try:
                    yield job, future.result()
                except Exception as exc:  # the task could not run: KilledWorker, facerig missing on a worker
                    why = " ".join(f"{exc.__class__.__name__}: {exc}".split())
                    yield job, _died(job, f"the Dask task failed ({why})")
        finally:
            self._client.cancel(list(futures))


SCHEDULERS = ("local", "processes", "tcp://HOST:PORT")


def make_scheduler(spec: str | None, workers: int = 1):
    """The scheduler for ``--scheduler spec --workers N`` (not entered yet).

    ``spec`` None picks ``local`` for one worker and ``processes`` for more.

    Raises
    ------
    InputError
        An unknown scheduler, fewer than one worker, or several workers for ``local``.
    """
    workers = int(workers)
    if workers < 1:
        raise InputError(f"--workers must be at least 1, not {workers}")
    spec = spec or ("local" if workers == 1 else "processes")
    if spec == "local":
        if workers > 1:
            raise InputError("the local scheduler rigs one asset at a time: use --scheduler processes for --workers N")
        return LocalScheduler()
    if spec == "processes":
        return ProcessScheduler(workers)
    if spec.startswith("tcp://") and len(spec) > len("tcp://"):
        return DaskScheduler(spec)
    raise InputError(f"unknown scheduler '{spec}' (known: {', '.join(SCHEDULERS)})")
