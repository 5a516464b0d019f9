"""Freed memory kept for reuse: glibc's allocator set so that numpy's temporaries do not fault.

numpy takes every array of more than a few hundred bytes from ``malloc``. glibc gives the free
top of its heap back to the system once more than ``M_TRIM_THRESHOLD`` of it is free (128 kB by
default) and serves a block above ``M_MMAP_THRESHOLD`` by a fresh ``mmap``, so the next
temporary of the same size touches new pages: a page fault every 4 kB. rotorcue's time-domain
records (10^3 to 10^5 samples, 8 kB to 1 MB an array) meet this on nearly every operation.
Measured on a 2-core machine: :func:`rotorcue.cueing.hexapod.actuator_lengths` on 14,000
samples took 2.9 ms a call with 679 page faults, and 0.9 ms with 6 once freed memory was kept;
the ten-test time-domain OMCT took 298 ms, and 196 ms kept (``benchmarks/test_ratios.py``).

:func:`keep_freed_memory` raises the trim threshold to :data:`TRIM_THRESHOLD` and fixes the
mmap threshold at :data:`MMAP_THRESHOLD`, glibc's largest. The arithmetic and every result are
the same; the cost is that a process keeps up to :data:`TRIM_THRESHOLD` of freed heap for reuse
instead of returning it (its peak use is unchanged). ``import rotorcue`` calls it once. On a
system without glibc (macOS, Windows, musl) it does nothing.
"""

import sys

TRIM_THRESHOLD = 128 * 2**20  # bytes of free heap top kept before glibc returns any
MMAP_THRESHOLD = 32 * 2**20  # blocks above this are mmap'd (glibc's largest value on 64-bit)
_M_TRIM_THRESHOLD, _M_MMAP_THRESHOLD = -1, -3  # mallopt's parameter numbers (malloc.h)


def keep_freed_memory():
    """Set glibc's ``mallopt`` thresholds (:data:`TRIM_THRESHOLD`, :data:`MMAP_THRESHOLD`).

    Returns
    -------
    bool
        True where glibc took both settings; False elsewhere (nothing changed).
    """
    if not sys.platform.startswith("linux"):
        return False
    import ctypes

    try:
        libc = ctypes.CDLL(None)
    except OSError:
        return False
    if not (hasattr(libc, "gnu_get_libc_version") and hasattr(libc, "mallopt")):  # musl's mallopt is a stub
        return False
    mallopt = libc.mallopt
    mallopt.argtypes, mallopt.restype = [ctypes.c_int, ctypes.c_int], ctypes.c_int
    trimmed = mallopt(_M_TRIM_THRESHOLD, TRIM_THRESHOLD)  # 1 on success
    mapped = mallopt(_M_MMAP_THRESHOLD, MMAP_THRESHOLD)
    return bool(trimmed and mapped)
