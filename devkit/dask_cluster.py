"""A real Dask distributed cluster on this machine for the tests and the batch benchmark: a
``dask scheduler`` and ``dask worker`` processes (the command-line entry points of
``distributed``), listening on 127.0.0.1 only, on a port the system picks."""

from __future__ import annotations

import json
import signal
import subprocess
import sys
import time
from pathlib import Path

from devkit.assets import command_env

START_TIMEOUT = 90  # seconds for the scheduler and the workers to come up
STOP_TIMEOUT = 5


def _dask(*args) -> list[str]:
    return [sys.executable, "-m", "dask", *map(str, args)]


class LocalDaskCluster:
    """``with LocalDaskCluster(folder, workers=2) as cluster:`` ``cluster.address`` is
    ``tcp://127.0.0.1:PORT``; every process is stopped on exit (bounded waits)."""

    def __init__(self, folder: str | Path, workers: int = 2):
        self.folder = Path(folder)
        self.n_workers = int(workers)
        self.address: str | None = None
        self.scheduler: subprocess.Popen | None = None
        self.workers: dict[str, subprocess.Popen] = {}
        self._logs: list = []

    def _start(self, name: str, command: list[str]) -> subprocess.Popen:
        log = open(self.folder / f"{name}.log", "wb")  # noqa: SIM115 - closed in stop()
        self._logs.append(log)
        return subprocess.Popen(command, stdout=log, stderr=subprocess.STDOUT, cwd=self.folder, env=command_env())

    def log(self, name: str) -> str:
        """What process ``name`` (``scheduler``, ``w0``, ...) printed."""
        return (self.folder / f"{name}.log").read_text(errors="replace")

    def _wait_for_address(self, scheduler_file: Path) -> str:
        deadline = time.monotonic() + START_TIMEOUT
        while time.monotonic() < deadline:
            if self.scheduler.poll() is not None:
                raise RuntimeError(f"dask scheduler exited: {self.log('scheduler')}")
            try:
                return json.loads(scheduler_file.read_text())["address"]
            except (OSError, ValueError, KeyError):
                time.sleep(0.1)
        raise TimeoutError(f"no dask scheduler after {START_TIMEOUT} s: {self.log('scheduler')}")

    def start_worker(self, name: str) -> subprocess.Popen:
        """One more worker process (one thread, no nanny: killing it kills the worker)."""
        (self.folder / name).mkdir(exist_ok=True)
        options = ("--nthreads", 1, "--no-nanny", "--no-dashboard", "--host", "127.0.0.1", "--name", name)
        command = _dask("worker", self.address, *options, "--local-directory", self.folder / name)
        self.workers[name] = self._start(name, command)
        return self.workers[name]

    def client(self):
        from distributed import Client

        return Client(self.address, timeout=START_TIMEOUT, set_as_default=False)

    def __enter__(self) -> LocalDaskCluster:
        self.folder.mkdir(parents=True, exist_ok=True)
        scheduler_file = self.folder / "scheduler.json"
        command = _dask(
            "scheduler", "--host", "127.0.0.1", "--port", 0, "--no-dashboard", "--scheduler-file", scheduler_file
        )
        try:
            self.scheduler = self._start("scheduler", command)
            self.address = self._wait_for_address(scheduler_file)
            for i in range(self.n_workers):
                self.start_worker(f"w{i}")
            with self.client() as client:
                client.wait_for_workers(self.n_workers, timeout=START_TIMEOUT)
        except BaseException:
            self.stop()
            raise
        return self

    def __exit__(self, *exc) -> None:
        self.stop()

    def kill_worker(self, name: str) -> None:
        """Kill worker ``name`` outright (SIGKILL), as a machine that dies."""
        self.workers[name].send_signal(signal.SIGKILL)
        self.workers[name].wait(timeout=STOP_TIMEOUT)

    def stop(self) -> None:
        procs = [*self.workers.values(), *([self.scheduler] if self.scheduler else [])]
        for proc in procs:
            if proc.poll() is None:
                proc.terminate()
        for proc in procs:
            try:
                proc.wait(timeout=STOP_TIMEOUT)
            except subprocess.TimeoutExpired:
                proc.kill()
                proc.wait(timeout=STOP_TIMEOUT)
        for log in self._logs:
            log.close()
        self._logs.clear()
