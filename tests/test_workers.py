"""rotorcue.workers: the pools sweeps run in. A parallel analytic sweep is the serial one to the
bit; its workers are kept for the next call, and replaced when they break."""

import os
import signal
import time
from concurrent.futures.process import BrokenProcessPool

import numpy as np
import pytest

from rotorcue.cueing.parameters import load_washout
from rotorcue.omct.sweep import analytic_sweep
from rotorcue.workers import close_kept_pools, kept_pool


@pytest.fixture
def kept():
    close_kept_pools()
    yield
    close_kept_pools()


@pytest.mark.parametrize("chunk", [8, 40])
def test_a_parallel_analytic_sweep_is_the_serial_one_and_keeps_its_workers(kept, chunk):
    """80 settings in jobs of 8 (the few-settings path) or 40 (the many-settings one) on two
    workers: every array equal to the one-process sweep's in chunks of the same size (the same
    settings reach the same arithmetic); the second call runs on the same pool."""
    washout = load_washout("srs_reference")
    settings = [washout.with_overrides({"surge.omega_lp": x}) for x in np.linspace(0.5, 4.0, 80)]
    serial = analytic_sweep(settings, workers=1, chunk=chunk, tests=[1, 6], progress=False)
    parallel = analytic_sweep(settings, workers=2, chunk=chunk, tests=[1, 6], progress=False)
    assert parallel.tests == serial.tests == (1, 6)
    for key in ("omega_rad_s", "gain", "phase_deg", "rate_limited"):
        assert np.array_equal(getattr(parallel, key), getattr(serial, key)), key
    with kept_pool(2) as first:
        pids = {first.submit(os.getpid).result() for _ in range(4)}
    with kept_pool(2) as second:
        assert second is first
        assert os.getpid() not in pids


@pytest.fixture
def sigterm_ignored():
    """This process ignoring SIGTERM, as rotorcue.interrupts leaves it once a signal has come
    (forked workers inherit it)."""
    previous = signal.signal(signal.SIGTERM, signal.SIG_IGN)
    yield
    signal.signal(signal.SIGTERM, previous)


def test_a_broken_pool_is_replaced_and_a_jobs_error_keeps_it(kept, sigterm_ignored):
    """A job's own error (here a ZeroDivisionError) leaves the pool for the next call; a worker
    killed under it breaks the pool, which is then dropped (its other worker stopped, though its
    parent ignores SIGTERM and the killed worker may have held the queue's lock), and the next
    call starts another that works."""
    with pytest.raises(ZeroDivisionError), kept_pool(2) as pool:
        pool.submit(divmod, 1, 0).result()
    with kept_pool(2) as again:
        assert again is pool
        victim = again.submit(os.getpid).result()
    with pytest.raises(BrokenProcessPool), kept_pool(2) as broken:
        os.kill(victim, signal.SIGKILL)
        deadline = time.monotonic() + 30
        while time.monotonic() < deadline:  # until the pool notices its worker is gone
            broken.submit(os.getpid).result(timeout=30)
            time.sleep(0.05)
    with kept_pool(2) as fresh:
        assert fresh is not pool
        assert fresh.submit(divmod, 7, 2).result() == (3, 1)
