"""Sizes bounded before any work: each option that sets a length, rate, count or duration is
turned into an estimate of the memory and the time the work needs, and refused (naming the
option, its value, the estimate and the limit) when the estimate exceeds what the machine has.

How the estimates are made:

- **memory**: samples (or values) times the bytes each needs at the peak, measured on the
  package's own paths (constants below, with where they were measured), against half of the
  memory the machine has available now (Linux ``MemAvailable``; elsewhere the free physical
  pages). Half, because the estimate is of the largest arrays, not of every temporary.
- **time**: work units times the measured seconds per unit on this project's 2-core reference
  machine, against :data:`TIME_LIMIT_S` (one hour): a command that would run longer is almost
  always a typo (``--settle-time 1e6``), and a long batch is better split into runs.
"""

import os

from .errors import RotorcueError

TIME_LIMIT_S = 3600.0
MEMORY_FRACTION = 0.5

# Measured peaks and costs (2-core machine, numpy 2, December 2026):
OMCT_BYTES_PER_SAMPLE = 400.0  # time-domain OMCT record: inputs, washout states, actuator lengths (310 measured)
OMCT_SECONDS_PER_SAMPLE = 0.9e-6  # the engine, per sample of one record (0.86 us measured)
TRACE_WRITE_SECONDS_PER_VALUE = 0.6e-6  # write_trace, per value ("%.10g": 0.59 us measured)
TRACE_WRITE_BYTES_PER_VALUE = 17.0  # write_trace, per value at most ("%.10g" and a delimiter; 12.3 typical)
# Reading a trace CSV: the resident peak per byte of the float64 numbers read, by reader (first
# read in a process, 100 MB; bench_traces.py): pyarrow's blocks 1.21 (gzip 1.31), pandas 3.81
# (it maps the text; gzip 2.18), numpy's chunks 2.06.
TRACE_PEAK_PER_NUMBER_BYTE = {"pyarrow": 1.35, "pandas": 3.9, "numpy": 2.1}
RESAMPLE_BYTES_PER_VALUE = 8.0 * 6  # cubic spline: the grid, the result and the spline's coefficients
ANALYTIC_SECONDS_PER_SETTING = 0.5e-3  # the analytic OMCT of one setting, ten tests
FLIGHT_SECONDS = 2.5  # one task flown and cued (the 6-DOF hover, the longest: 2.3 s measured)
FLIGHT_BYTES = 2.5e6  # one flown trace held in memory (the 6-DOF hover's columns: 2.35 MB measured)
OPTIMISE_SECONDS_PER_EVALUATION = 4e-3  # one setting predicted (fidelity, stroke, tilt rate): 264 in 1.1 s
AMPLITUDE_SECONDS = 0.7  # one amplitude of the amplitude study, both structures (0.6 s measured)


MAX_WORKERS = 8 * (os.cpu_count() or 1)  # worker processes beyond this only queue for the CPUs


def check_workers(workers, option="workers"):
    """A worker-process count: None (one per CPU) or an integer 1 to :data:`MAX_WORKERS`
    (booleans refused). Returns the count to use (None made the CPU count)."""
    from .errors import out_of_range

    if workers is None:
        return os.cpu_count() or 1
    if not isinstance(workers, int) or isinstance(workers, bool) or not 1 <= workers <= MAX_WORKERS:
        raise out_of_range(option, workers, f"an integer 1-{MAX_WORKERS} (8 per CPU), or None (one per CPU)")
    return workers


def available_memory():
    """Bytes of memory available now (Linux ``MemAvailable``; elsewhere free physical pages;
    8 GiB when neither can be read)."""
    try:
        with open("/proc/meminfo") as handle:
            for line in handle:
                if line.startswith("MemAvailable:"):
                    return int(line.split()[1]) * 1024
    except OSError:
        pass
    try:
        return os.sysconf("SC_AVPHYS_PAGES") * os.sysconf("SC_PAGE_SIZE")
    except (ValueError, OSError, AttributeError):
        return 8 * 1024**3


def _size(number):
    for unit in ("B", "kB", "MB", "GB", "TB", "PB"):
        if abs(number) < 1000 or unit == "PB":
            return f"{number:.3g} {unit}"
        number /= 1000
    return f"{number:.3g}"


def _duration(seconds):
    if seconds < 120:
        return f"{seconds:.3g} s"
    if seconds < 7200:
        return f"{seconds / 60:.3g} min"
    return f"{seconds / 3600:.3g} h"


class TooLarge(RotorcueError):
    """The work an option asks for exceeds the machine's memory or the time limit."""


def check(option, value, memory=0.0, seconds=0.0, how="", valid=""):
    """Refuse ``option = value`` when ``memory`` (bytes) exceeds half the available memory or
    ``seconds`` exceeds :data:`TIME_LIMIT_S`.

    Parameters
    ----------
    how : str
        How the estimate was made (``"2.4e9 samples x 400 B"``), quoted in the message.
    valid : str
        What to do instead, quoted after "valid:".
    """
    limit = MEMORY_FRACTION * available_memory()
    if memory > limit:
        raise TooLarge(
            f"{option} = {value!r} needs about {_size(memory)} of memory ({how}); this machine has "
            f"{_size(limit)} to spare (half of what is available); valid: {valid or 'a smaller value'}"
        )
    if seconds > TIME_LIMIT_S:
        raise TooLarge(
            f"{option} = {value!r} would take about {_duration(seconds)} ({how}); the limit is "
            f"{_duration(TIME_LIMIT_S)}; valid: {valid or 'a smaller value'}"
        )


def check_disk(option, value, nbytes, folder, how="", valid=""):
    """Refuse ``option = value`` when ``nbytes`` to be written exceed the free space where
    ``folder`` (or its nearest existing parent) lies."""
    import shutil
    from pathlib import Path

    place = Path(folder).absolute()
    while not place.exists() and place != place.parent:
        place = place.parent
    free = shutil.disk_usage(place).free
    if nbytes > free:
        raise TooLarge(
            f"{option} = {value!r} writes about {_size(nbytes)} ({how}); {str(place)!r} has {_size(free)} free; "
            f"valid: {valid or 'a smaller value'}"
        )
