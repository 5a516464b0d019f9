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
            raise Interrupted(signum)

    previous = {s: signal.signal(s, handler) for s in SIGNALS}
    try:
        yield caught
    finally:
        for s, old in previous.items():
            # After a real signal the process is ending: later ones are ignored, not fatal.
            signal.signal(s, signal.SIG_IGN if caught.signum is not None else old)
