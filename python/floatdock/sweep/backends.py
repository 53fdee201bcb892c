"""Where a sweep's cases run: local worker processes (the default) or a Dask cluster.

Both call :func:`floatdock.sweep.execute.run_case` once per case and hand each
:class:`~floatdock.sweep.execute.CaseOutcome` to a callback as it arrives; both retry a case
whose worker died, so that no case is lost:

- :func:`run_local`: a ``concurrent.futures.ProcessPoolExecutor`` of N processes (the
  ``forkserver`` start method where there is one, with floatdock preloaded, else ``spawn``).
  When a worker dies the pool breaks (``BrokenProcessPool``) and every unfinished case fails
  with it; a new pool is started and the unfinished cases are submitted again. A case is given
  up (status ``worker_died``) after ``max_attempts`` broken pools while it was unfinished.
- :func:`run_dask`: ``distributed.Client(address).submit(run_case, job, retries=...)``; when a
  worker dies the scheduler reschedules its tasks on the others (its nanny restarts it), up to
  the cluster's ``distributed.scheduler.allowed-failures``; a task that still fails is
  reported ``worker_died``.
"""

from __future__ import annotations

import multiprocessing
import os
from collections.abc import Callable, Sequence
from concurrent.futures import ProcessPoolExecutor, as_completed
from concurrent.futures.process import BrokenProcessPool
from typing import Any

from floatdock.errors import InputError
from floatdock.sweep.execute import WORKER_DIED, CaseJob, CaseOutcome, run_case

#: How often a case may be started before it is given up, by default.
MAX_ATTEMPTS = 3

#: Modules the forkserver imports once, so that each worker starts without importing them.
PRELOAD = ["floatdock.sweep.preload"]

Callback = Callable[[CaseOutcome], None]


def default_workers() -> int:
    """The number of CPU cores this process may use (at least 1)."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # pragma: no cover - not Linux
        return max(1, os.cpu_count() or 1)


def _context() -> Any:
    methods = multiprocessing.get_all_start_methods()
    if "forkserver" in methods:
        context = multiprocessing.get_context("forkserver")
        context.set_forkserver_preload(PRELOAD)
        return context
    return multiprocessing.get_context("spawn")  # pragma: no cover - Windows


def start_local_server() -> None:
    """Start the fork server now (where there is one), so it imports floatdock meanwhile.

    Called before the cases' files are written and checked; the workers are forked from it
    when the cases are submitted.
    """
    if _context().get_start_method() == "forkserver":
        from multiprocessing import forkserver

        forkserver.ensure_running()


def _died(job: CaseJob, attempts: int, why: str) -> CaseOutcome:
    return CaseOutcome(
        job.index,
        job.key,
        WORKER_DIED,
        f"the worker died {attempts} time(s) while running this case ({why})",
        float("nan"),
        "",
        None,
    )


def run_local(
    jobs: Sequence[CaseJob],
    workers: int,
    callback: Callback,
    *,
    max_attempts: int = MAX_ATTEMPTS,
    on_retry: Callable[[CaseJob], None] | None = None,
) -> None:
    """Run the jobs on ``workers`` local processes; ``callback`` gets each outcome.

    Parameters
    ----------
    jobs
        The cases to run.
    workers
        The number of worker processes (≥ 1).
    callback
        Called in this process with each case's outcome, in completion order.
    max_attempts
        A case is given up (``worker_died``) after this many broken pools while unfinished.
    on_retry
        Called with each job submitted again after a broken pool.
    """
    if workers < 1:
        raise InputError(f"workers = {workers}: expected at least 1 worker process")
    pending = {job.index: job for job in jobs}
    attempts = dict.fromkeys(pending, 0)
    context = _context()
    while pending:
        size = min(workers, len(pending))
        with ProcessPoolExecutor(max_workers=size, mp_context=context) as pool:
            futures = {pool.submit(run_case, job): job for job in pending.values()}
            broken: list[CaseJob] = []
            for future in as_completed(futures):
                job = futures[future]
                try:
                    outcome = future.result()
                except BrokenProcessPool as error:
                    broken.append(job)
                    attempts[job.index] += 1
                    if attempts[job.index] >= max_attempts:
                        del pending[job.index]
                        callback(_died(job, attempts[job.index], str(error)))
                    continue
                del pending[job.index]
                callback(outcome)
        for job in broken:
            if job.index in pending and on_retry is not None:
                on_retry(job)


def run_dask(
    jobs: Sequence[CaseJob],
    address: Any,
    callback: Callback,
    *,
    max_attempts: int = MAX_ATTEMPTS,
) -> None:
    """Run the jobs on a Dask cluster; ``callback`` gets each outcome.

    Parameters
    ----------
    jobs
        The cases to run.
    address
        The scheduler's address (``"tcp://127.0.0.1:8786"``), or a ``distributed`` cluster
        object (``LocalCluster``) or ``Client``.
    callback
        Called in this process with each case's outcome, in completion order.
    max_attempts
        ``retries = max_attempts - 1`` for a task that raises (run_case catches the case's
        own errors, so these are the worker's); deaths of workers are retried by the
        scheduler (its ``allowed-failures``).

    Raises
    ------
    ImportError
        If ``distributed`` is not installed (``pip install floatdock[dask]``).
    """
    try:
        from distributed import Client
        from distributed import as_completed as dask_completed
    except ImportError as error:  # pragma: no cover - the test extra installs it
        raise ImportError(
            "--dask needs the distributed package: pip install 'floatdock[dask]'"
        ) from error
    from uuid import uuid4

    own = not isinstance(address, Client)
    client = Client(address) if own else address
    try:
        token = uuid4().hex[:8]
        futures = {
            client.submit(
                run_case,
                job,
                key=f"floatdock-sweep-{job.key}-{token}",
                pure=False,
                retries=max_attempts - 1,
            ): job
            for job in jobs
        }
        for future in dask_completed(list(futures)):
            job = futures[future]
            try:
                outcome = future.result()
            except Exception as error:  # KilledWorker, or a worker-side failure
                outcome = _died(job, max_attempts, f"{type(error).__name__}: {error}")
            callback(outcome)
    finally:
        if own:
            client.close()


__all__ = [
    "MAX_ATTEMPTS",
    "PRELOAD",
    "default_workers",
    "run_dask",
    "run_local",
    "start_local_server",
]
