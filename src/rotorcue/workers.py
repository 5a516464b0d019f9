"""Worker processes: the one way rotorcue starts them (:func:`process_pool`).

Each worker's math libraries (numpy's OpenBLAS, OpenMP) are held to their share of the CPUs,
``cpu_count // workers`` threads (at least one), by ``threadpoolctl`` as joblib holds its own
workers: left alone, OpenBLAS starts a thread per CPU in every process, and two report workers on
two cores kept four threads busy, spinning while they wait. Measured on the 2-core machine
(``rotorcue report all``, two workers): 219-241 s of CPU and 119-129 s before, 180-194 s and
104-114 s with one thread each (design record, §10).
"""

import os
from concurrent.futures import ProcessPoolExecutor
from contextlib import contextmanager


def threads_per_worker(workers):
    """The math-library threads each of ``workers`` processes may use: its share of the CPUs."""
    return max(1, (os.cpu_count() or 1) // max(1, workers))


def process_pool(workers, context=None, initializer=None, threads=None):
    """A ``ProcessPoolExecutor`` of ``workers`` processes whose math libraries use ``threads``
    threads each, then run ``initializer`` (a top-level function), if any.

    Parameters
    ----------
    workers : int
        Processes (already checked: :func:`rotorcue.budget.check_workers`).
    context : multiprocessing context, optional
        How they start (default: the platform's).
    initializer : callable, optional
    threads : int, optional
        Default :func:`threads_per_worker`.
    """
    threads = threads_per_worker(workers) if threads is None else threads
    return ProcessPoolExecutor(workers, mp_context=context, initializer=_start, initargs=(threads, initializer))


def single_threaded():
    """A block in which this process's math libraries use one thread (as before, after it).

    Where the bytes of a result must not depend on how many processes made it (the reports):
    OpenBLAS on two threads sums some products in another order than on one, and a figure drawn
    from them (the tuning search's Pareto cloud) differed in its last pixels."""
    from threadpoolctl import threadpool_limits

    return threadpool_limits(limits=1)


def _start(threads, initializer):
    """A worker's first step: its math libraries' threads limited, then the caller's initializer."""
    import signal

    from threadpoolctl import threadpool_limits

    # SIGTERM stops a worker, whatever its parent had made of it (a forked worker inherits the
    # parent's handlers: rotorcue.interrupts ignores a second signal once one has come).
    signal.signal(signal.SIGTERM, signal.SIG_DFL)
    threadpool_limits(limits=threads)  # kept for the worker's life (not a with block)
    if initializer is not None:
        initializer()


_KEPT = {}  # (process id, workers) -> the pool :func:`kept_pool` keeps for this process's later calls


@contextmanager
def kept_pool(workers):
    """:func:`process_pool` of ``workers`` processes, started on the first call and kept for the
    later ones in this process (as joblib's reusable executor): a notebook's or an optimiser's
    repeated sweeps pay the workers' start once (their first job's imports and caches, and under
    Python 3.14's forkserver a fresh import of rotorcue, about a second each). A failure of the
    pool itself or a signal (any error but a job's own) stops those workers; the next call starts
    new ones. Workers forked by the first call see this process as it was then, so what is to be
    seen by later jobs goes in the jobs' arguments. :func:`close_kept_pools` stops them (exit does
    too)."""
    from concurrent.futures.process import BrokenProcessPool

    key = (os.getpid(), workers)  # a forked child does not use its parent's pool
    pool = _KEPT.get(key)
    if pool is None:
        pool = _KEPT[key] = process_pool(workers)
    try:
        yield pool
    except Exception as exc:
        if isinstance(exc, BrokenProcessPool):
            _stop(key)
        raise
    except BaseException:  # an interrupt: the jobs still queued or running are not wanted
        _stop(key)
        raise


def close_kept_pools():
    """Stop the workers :func:`kept_pool` keeps (their memory returned)."""
    for key in [key for key in _KEPT if key[0] == os.getpid()]:
        _stop(key)


def _stop(key):
    pool = _KEPT.pop(key, None)
    if pool is not None:
        stop_workers(pool)
        pool.shutdown(wait=True, cancel_futures=True)


def stop_workers(pool, grace=5.0):
    """Stop a pool's workers now (a failure or a signal in their parent): SIGTERM, then SIGKILL to
    any still alive after ``grace`` seconds (a worker killed while it held the pool's queue lock
    leaves the others waiting on it for ever). The pool is then shut down by its owner."""
    processes = list((getattr(pool, "_processes", None) or {}).values())
    for process in processes:
        process.terminate()
    for process in processes:
        process.join(grace)
        if process.is_alive():
            process.kill()
