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
    from threadpoolctl import threadpool_limits

    threadpool_limits(limits=threads)  # kept for the worker's life (not a with block)
    if initializer is not None:
        initializer()
