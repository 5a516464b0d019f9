"""Signals as exceptions, so every ending runs the same clean-up.

SIGINT (Ctrl-C), SIGTERM and SIGHUP raise :class:`Interrupted` in the main thread the first time;
a second signal while the command cleans up is held back (ignored), so Ctrl-C twice still leaves
nothing behind and the exit status is that of the first signal (128 + its number).
"""

import signal
import threading
from contextlib import contextmanager

SIGNALS = tuple(getattr(signal, name) for name in ("SIGINT", "SIGTERM", "SIGHUP") if hasattr(signal, name))


class Interrupted(KeyboardInterrupt):
    """A signal asked the command to stop (a ``KeyboardInterrupt``, so code that stops on
    Ctrl-C stops on SIGTERM too)."""

    def __init__(self, signum):
        super().__init__(signal_name(signum))
        self.signum = signum


def signal_name(signum):
    return signal.Signals(signum).name


def signal_of(exc):
    """The signal number behind a ``KeyboardInterrupt`` (SIGINT unless it is :class:`Interrupted`)."""
    return getattr(exc, "signum", signal.SIGINT)


class _Caught:
    signum = None


class _Deferral:
    depth = 0  # how many signals_deferred() blocks the main thread is inside
    held = None  # the signal that came inside one (raised as the outermost ends)


_deferral = _Deferral()


@contextmanager
def interrupts():
    """Turn the first of SIGINT/SIGTERM/SIGHUP into :class:`Interrupted`, later ones into
    nothing, for the block; the old handlers are restored after it (unless a signal came: then
    the process is ending, and the signals stay ignored). Yields what was caught."""
    caught = _Caught()
    if threading.current_thread() is not threading.main_thread():
        yield caught
        return

    def handler(signum, frame):
        if caught.signum is None:
            caught.signum = signum
            if _deferral.depth:
                _deferral.held = signum
                return
            raise Interrupted(signum)

    previous = {s: signal.signal(s, handler) for s in SIGNALS}
    try:
        yield caught
    finally:
        for s, old in previous.items():
            # After a real signal the process is ending: later ones are ignored, not fatal.
            signal.signal(s, signal.SIG_IGN if caught.signum is not None else old)


@contextmanager
def signals_deferred():
    """Hold SIGINT, SIGTERM and SIGHUP for the block (main thread), so an interrupt cannot fall
    between two steps that must happen together (renaming outputs; making a temporary and naming
    it for its clean-up): one that comes meanwhile is raised as the block ends.

    Inside :func:`interrupts` the handler itself holds the signal. Blocking it in the main thread
    alone would not do: a signal sent to the process is delivered to any thread that does not
    block it (numpy's BLAS threads, a pool's helper thread), and CPython then runs the Python
    handler in the main thread at once. The thread's mask is set as well, for the default
    handlers outside :func:`interrupts` in a process of one thread.
    """
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    masked = hasattr(signal, "pthread_sigmask")
    previous = signal.pthread_sigmask(signal.SIG_BLOCK, SIGNALS) if masked else None
    _deferral.depth += 1
    try:
        yield
    finally:
        if masked:
            signal.pthread_sigmask(signal.SIG_SETMASK, previous)  # one blocked meanwhile runs here: held
        _deferral.depth -= 1
        if _deferral.depth == 0 and _deferral.held is not None:
            signum, _deferral.held = _deferral.held, None
            raise Interrupted(signum)
