"""Where the points of a sweep are computed: in this process, local processes, or Dask.

Every executor has one job: run ``function`` on each of a set of keyed tasks and yield
``(key, result)`` as each result arrives, in any order. The bookkeeping (checkpoints,
progress, the Dataset) stays in :func:`cablebody.sweep.sweep`; an executor only fills
:meth:`Executor._results`, as scipy's ``OdeSolver`` subclasses fill one step method.

* :class:`SerialExecutor`: in this process, in order (debugging, tiny sweeps).
* :class:`ProcessExecutor`: ``concurrent.futures.ProcessPoolExecutor`` on this machine
  (the default, all cores). A lost worker breaks the whole pool; the tasks whose results
  had not arrived are resubmitted to a new pool, so nothing already recorded runs again.
* :class:`DaskExecutor`: ``dask.distributed``, a ``LocalCluster`` it starts or an
  existing scheduler (``"tcp://host:8786"``); the scheduler reruns the tasks of a lost
  worker on the others.

:data:`EXECUTORS` maps the names ``"serial"``, ``"processes"`` and ``"dask"`` to them.

Worker processes started by ``spawn`` or ``forkserver`` (Dask's LocalCluster always; local
processes on macOS, Windows and Python >= 3.14) re-import the script that started the sweep.
A script without an ``if __name__ == "__main__":`` guard would then run the sweep again in
every worker (Dask: ``RuntimeError: Nanny failed to start`` and a page of tracebacks). The
executors check for it before starting a process, and say how to fix it in one line.
"""

from __future__ import annotations

import multiprocessing
import os
import re
import sys
from collections.abc import Callable, Hashable, Iterator, Mapping
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from pathlib import Path
from typing import Any

from ..case import CaseError

__all__ = [
    "EXECUTORS",
    "DaskExecutor",
    "Executor",
    "ProcessExecutor",
    "SerialExecutor",
    "check_main_module",
    "make_executor",
]


class Executor:
    """The interface: :meth:`map` yields ``(key, function(task))`` as results arrive.

    Parameters
    ----------
    workers : int, optional
        Parallel workers (default: every core of this machine).
    """

    name = "base"

    def __init__(self, workers: int | None = None):
        if workers is not None and int(workers) < 1:
            raise CaseError(f"workers: expected a positive number, got {workers!r}")
        self.workers = int(workers) if workers else (os.cpu_count() or 1)

    def map(
        self, function: Callable[[Any], Any], tasks: Mapping[Hashable, Any]
    ) -> Iterator[tuple[Hashable, Any]]:
        """``(key, function(task))`` for every task, in the order the results arrive.

        Closing the iterator (or an interrupt while iterating) cancels what has not run.
        """
        if not tasks:
            return iter(())
        return self._results(function, dict(tasks))

    def _results(self, function, tasks: dict) -> Iterator[tuple[Hashable, Any]]:
        raise NotImplementedError

    def __repr__(self) -> str:
        return f"{type(self).__name__}(workers={self.workers})"


class SerialExecutor(Executor):
    """In this process, one task after the other (``workers`` is 1)."""

    name = "serial"

    def __init__(self, workers: int | None = None):
        super().__init__(1)

    def _results(self, function, tasks):
        for key, task in tasks.items():
            yield key, function(task)


class ProcessExecutor(Executor):
    """Local processes (``ProcessPoolExecutor``), at most two tasks in flight per worker.

    Parameters
    ----------
    workers : int, optional
        Processes (default: every core).
    restarts : int
        How many times a broken pool (a worker killed) is replaced before giving up.
    """

    name = "processes"

    def __init__(self, workers: int | None = None, restarts: int = 10):
        super().__init__(workers)
        self.restarts = int(restarts)

    def _results(self, function, tasks):
        check_main_module(self.name, multiprocessing.get_start_method())
        waiting = dict(tasks)
        broken = fruitless = 0
        while waiting:
            before = len(waiting)
            try:
                yield from self._pool_results(function, waiting)
            except BrokenProcessPool:
                broken += 1
                fruitless = fruitless + 1 if len(waiting) == before else 0
                if fruitless >= 2:  # the workers die before any answer: not a lost worker
                    raise CaseError(
                        "processes: the worker processes died twice before returning any "
                        "point (killed at start, e.g. out of memory, or a script that starts "
                        f'the sweep outside its `if __name__ == "__main__":` block); '
                        f"{_GUARD_ADVICE}"
                    ) from None
                if broken > self.restarts:
                    raise
                continue

    def _pool_results(self, function, waiting: dict):
        """Run ``waiting`` on one pool, deleting each key as its result is yielded."""
        queue = iter(list(waiting))
        running = {}
        with ProcessPoolExecutor(max_workers=self.workers) as pool:
            try:
                for key in queue:
                    running[pool.submit(function, waiting[key])] = key
                    if len(running) >= 2 * self.workers:
                        break
                while running:
                    done, _ = wait(running, return_when=FIRST_COMPLETED)
                    for future in done:
                        key = running.pop(future)
                        result = future.result()  # BrokenProcessPool if a worker died
                        del waiting[key]
                        yield key, result
                        next_key = next(queue, None)
                        if next_key is not None:
                            running[pool.submit(function, waiting[next_key])] = next_key
            finally:
                for future in running:
                    future.cancel()


class DaskExecutor(Executor):
    """``dask.distributed``: a LocalCluster of processes, or an existing scheduler.

    Parameters
    ----------
    address : str, optional
        A running scheduler, ``"tcp://host:8786"``. Default: start a ``LocalCluster`` of
        ``workers`` single-threaded processes for the sweep and close it after.
    workers : int, optional
        Processes of the LocalCluster (default: every core); ignored with ``address``.
    """

    name = "dask"

    def __init__(self, address: str | None = None, workers: int | None = None):
        super().__init__(workers)
        self.address = address

    def _results(self, function, tasks):
        distributed = _import_distributed()
        cluster = None
        if self.address is None:
            import dask

            check_main_module(
                self.name, dask.config.get("distributed.worker.multiprocessing-method", "spawn")
            )
            try:
                cluster = distributed.LocalCluster(
                    n_workers=self.workers,
                    threads_per_worker=1,
                    processes=True,
                    dashboard_address=None,
                )
            except RuntimeError as error:  # "Nanny failed to start", a worker died at start
                raise CaseError(
                    f"dask: the LocalCluster's workers did not start ({error}); in a script, "
                    f"{_GUARD_ADVICE}"
                ) from None
        try:
            client_target = cluster if cluster is not None else self.address
            try:
                client = distributed.Client(client_target, timeout="20s")
            except OSError as error:
                raise CaseError(
                    f"dask: cannot reach the scheduler {self.address} ({error})"
                ) from None
            with client:
                futures = {
                    client.submit(function, task, pure=False, retries=2): key
                    for key, task in tasks.items()
                }
                try:
                    for future in distributed.as_completed(futures):
                        yield futures[future], future.result()
                finally:
                    client.cancel(list(futures))
        finally:
            if cluster is not None:
                cluster.close()

    def __repr__(self) -> str:
        where = self.address or f"LocalCluster of {self.workers} processes"
        return f"DaskExecutor({where})"


_GUARD = re.compile(r"""__name__\s*==\s*['"]__main__['"]|['"]__main__['"]\s*==\s*__name__""")
_GUARD_ADVICE = 'put the calls under `if __name__ == "__main__":`, or use executor="serial"'


def check_main_module(executor: str, start_method: str | None) -> None:
    """Refuse to start worker processes that would run the calling script again.

    With ``spawn`` or ``forkserver``, each worker imports the ``__main__`` module anew. Two
    ways that goes wrong are caught here, before any process starts:

    * in the parent: the main script (a file) has no ``if __name__ == "__main__":`` guard,
      so its top level, sweep included, would run in every worker: a :class:`CaseError`
      (an :class:`~cablebody.errors.InputError`) says so in one line;
    * in a worker that is still importing the main module (the sweep call was outside the
      guard): the worker ends at once with that one line on stderr instead of starting a
      pool of its own (the parent then reports that its workers did not start).

    Parameters
    ----------
    executor : str
        Its name, for the message.
    start_method : str or None
        The multiprocessing start method of the workers; ``"fork"`` re-imports nothing.
    """
    if start_method == "fork":
        return
    main = sys.modules.get("__main__")
    path = getattr(main, "__file__", None)
    if getattr(multiprocessing.current_process(), "_inheriting", False):
        # A spawned worker re-importing the script: it cannot start processes (Python
        # would raise "bootstrapping phase" RuntimeError); stop it with one line.
        raise SystemExit(
            f"error: {path or 'the script'} starts a sweep (executor {executor!r}) outside "
            'its `if __name__ == "__main__":` block, so each worker process, which '
            f"re-imports it, would start the sweep again; {_GUARD_ADVICE}"
        )
    if path is None or not str(path).endswith(".py"):
        return  # interactive, python -c, a notebook: nothing is re-imported
    try:
        source = Path(path).read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError):
        return
    if not _GUARD.search(source):
        raise CaseError(
            f'executor {executor!r}: {path} has no `if __name__ == "__main__":` block, so '
            "each worker process, which re-imports it, would run the sweep again; "
            f"{_GUARD_ADVICE}"
        )


def _import_distributed():
    try:
        import dask.distributed as distributed
    except ImportError:
        raise CaseError(
            "executor 'dask' needs dask.distributed: pip install 'cablebody[dask]'"
        ) from None
    return distributed


#: The executors by name.
EXECUTORS: dict[str, type[Executor]] = {
    "serial": SerialExecutor,
    "processes": ProcessExecutor,
    "dask": DaskExecutor,
}


def make_executor(
    executor: str | Executor | None = None, workers: int | None = None, address: str | None = None
) -> Executor:
    """An executor from its name (default ``"processes"``, or ``"dask"`` with an address)."""
    if isinstance(executor, Executor):
        return executor
    if executor is None:
        executor = "dask" if address else "processes"
    if executor not in EXECUTORS:
        raise CaseError(f"executor: {executor!r} is not one of {', '.join(EXECUTORS)}")
    if executor == "dask":
        return DaskExecutor(address=address, workers=workers)
    if address:
        raise CaseError(f"executor: a scheduler address is for 'dask', not {executor!r}")
    return EXECUTORS[executor](workers=workers)
