"""Time-trace CSV files: a header row of column names, one row per sample.

Files are read and written in chunks (peak memory about the size of the numbers, not of the
text), with a progress bar for large files; a file is written whole or not at all
(:mod:`rotorcue.outputs`). Sample times may be rounded (e.g. to 0.1 ms) or stored as float32:
evenness is judged by :func:`rotorcue.signals.sample_interval` against a fitted uniform grid.
"""

import itertools
import os

import numpy as np

from .errors import RotorcueError, out_of_range
from .outputs import atomic_path
from .progress import ProgressBar
from .readers import open_text, reading

CHUNK_ROWS = 100_000
PROGRESS_BYTES = 20_000_000  # files larger than this show a progress bar on a terminal


#: The delimiters a trace file may use, by the name the command line gives them.
DELIMITERS = {"comma": ",", "semicolon": ";", "tab": "\t", "space": " "}


def _delimiter(line):
    """The header's delimiter: a comma, a semicolon or a tab, whichever it holds (in that
    order), else whitespace (None, as :func:`numpy.loadtxt` takes it)."""
    return next((d for d in (",", ";", "\t") if d in line), None)


def _header(path, handle):
    line = handle.readline()
    if not line.strip():
        raise RotorcueError(
            f"trace file {str(path)!r} is empty; valid: a header row of column names, then one "
            "row of numbers per sample"
        )
    delimiter = _delimiter(line)
    header = [name.strip() for name in line.strip().split(delimiter)]
    if any(not name for name in header):
        raise RotorcueError(f"trace file {str(path)!r}: empty column name in the header {line.strip()!r}")
    repeated = sorted({name for name in header if header.count(name) > 1})
    if repeated:
        raise RotorcueError(f"trace file {str(path)!r}: column(s) {repeated} appear more than once")
    return header, delimiter


def _si_header(path, header, gravity):
    """Bare names and SI factors of a header whose entries may carry ``[unit]`` (:mod:`rotorcue.units`)."""
    from . import units

    names, factors = [], []
    for entry in header:
        name, unit = units.split(entry)
        names.append(name)
        factors.append(1.0 if unit is None else units.factor(name, unit, gravity, f"trace file {str(path)!r}"))
    repeated = sorted({name for name in names if names.count(name) > 1})
    if repeated:
        raise RotorcueError(f"trace file {str(path)!r}: column(s) {repeated} appear more than once (with units)")
    return names, factors


def read_trace(path, allowed=None, required=("t",), progress=None, gravity=None):
    """Read a trace CSV into ``{column: ndarray}``, in SI.

    The delimiter is the header's (comma, semicolon, tab or whitespace); a header entry
    ``name[unit]`` is converted to SI and keyed by ``name`` (:mod:`rotorcue.units`).

    Parameters
    ----------
    path : str or pathlib.Path
    allowed : iterable of str, optional
        Column names accepted; any other column is an error.
    required : iterable of str
        Columns that must be present.
    progress : bool or None
        Progress bar on stderr (None: on a terminal, for files over 20 MB).
    gravity : float, optional
        m/s^2: what a column in ``[g]`` is multiplied by (without it, ``[g]`` is refused).
    """
    handle = open_text(path, "trace file")  # gzip, a byte-order mark, CRLF; UTF-16 or binary refused
    size = text_size(path)
    from . import budget

    budget.check(
        "trace file",
        str(path),
        memory=size * budget.TRACE_BYTES_PER_FILE_BYTE,
        how=f"{size:.3g} bytes of text x {budget.TRACE_BYTES_PER_FILE_BYTE:g} at the peak of reading",
        valid="a shorter record (split it, or decimate it first)",
    )
    with handle, reading(path, "trace file"):
        written, delimiter = _header(path, handle)
        header, factors = _si_header(path, written, gravity)
        if allowed is not None:
            unknown = [name for name in header if name not in set(allowed)]
            if unknown:
                raise RotorcueError(f"trace file {str(path)!r}: unknown column(s) {unknown}; valid: {list(allowed)}")
        missing = [name for name in required if name not in header]
        if missing:
            raise RotorcueError(f"trace file {str(path)!r}: missing column(s) {missing}")
        chunks, row = [], 1
        show = (size > PROGRESS_BYTES) if progress is None else progress
        with ProgressBar(size, f"reading {os.path.basename(str(path))}", show=None if show else False, unit="B") as bar:
            while True:
                lines = [line for line in itertools.islice(handle, CHUNK_ROWS) if line.strip()]
                if not lines:
                    break
                try:
                    chunk = np.loadtxt(lines, delimiter=delimiter, ndmin=2)
                except ValueError as exc:
                    raise RotorcueError(f"trace file {str(path)!r}, rows {row + 1}-{row + len(lines)}: {exc}") from None
                if chunk.shape[1] != len(header):
                    raise RotorcueError(
                        f"trace file {str(path)!r}: {len(header)} header names but "
                        f"{chunk.shape[1]} columns from row {row + 1}"
                    )
                chunks.append(chunk)
                row += len(lines)
                bar.update(sum(len(line) for line in lines))
    if not chunks:
        raise RotorcueError(f"trace file {str(path)!r} has a header but no samples")
    data = np.concatenate(chunks) if len(chunks) > 1 else chunks[0]
    bad = ~np.isfinite(data)
    if bad.any():
        r, c = np.argwhere(bad)[0]
        raise RotorcueError(
            f"trace file {str(path)!r} contains non-finite values (first: column {header[c]!r}, data row {r + 1})"
        )
    return {name: data[:, i] * f if f != 1.0 else data[:, i] for i, (name, f) in enumerate(zip(header, factors))}


def text_size(path):
    """Bytes of text in ``path``: the file's size, or a gzip file's uncompressed size (its
    trailer holds it modulo 4 GiB; a larger one is taken as at least the compressed size x 4)."""
    from .readers import GZIP_MAGIC

    size = os.path.getsize(path)
    with open(path, "rb") as handle:
        if handle.read(2) != GZIP_MAGIC or size < 18:
            return size
        handle.seek(-4, os.SEEK_END)
        stated = int.from_bytes(handle.read(4), "little")
    return max(stated, 4 * size) if stated < size else stated


def with_defaults(trace, defaults):
    """The trace with each missing column of ``defaults`` filled by its constant value
    (``{"specific_force_z": -9.81, "pitch_acceleration": 0.0}``: a missing signal is at rest)."""
    filled = dict(trace)
    for name, value in defaults.items():
        if name not in filled:
            filled[name] = np.full(np.shape(trace["t"]), float(value))
    return filled


def write_trace(path, columns, progress=None, delimiter=","):
    """Write ``{column: 1-D array}`` (same lengths) as CSV with a header row, whole or absent.
    The names are written as given (``name[unit]`` for a column not in SI, :func:`rotorcue.units.label`)."""
    names = list(columns)
    arrays = [np.asarray(columns[n], dtype=float) for n in names]
    rows = len(arrays[0]) if arrays else 0
    show = (rows * len(names) * 12 > PROGRESS_BYTES) if progress is None else progress
    with atomic_path(path) as temporary, open(temporary, "w") as handle:
        handle.write(delimiter.join(names) + "\n")
        with ProgressBar(rows, f"writing {os.path.basename(str(path))}", show=None if show else False) as bar:
            for start in range(0, rows, CHUNK_ROWS):
                block = np.column_stack([a[start : start + CHUNK_ROWS] for a in arrays])
                np.savetxt(handle, block, delimiter=delimiter, fmt="%.10g")
                bar.update(len(block))
    return path


def resample_trace(trace, rate):
    """The trace on a uniform grid at ``rate`` Hz from its first to its last time (cubic spline
    through each column, scipy's ``CubicSpline``), for records with uneven sample times.

    Returns
    -------
    dict
        The same columns, ``t`` uniform.
    """
    from scipy.interpolate import CubicSpline

    if not (isinstance(rate, (int, float)) and np.isfinite(rate) and rate > 0):
        raise out_of_range("--resample", rate, "a sample rate > 0 Hz")
    time = np.asarray(trace["t"], dtype=float)
    from . import budget

    samples = np.ptp(time) * rate + 1
    budget.check(
        "--resample",
        rate,
        memory=samples * len(trace) * budget.RESAMPLE_BYTES_PER_VALUE,
        how=f"{samples:.3g} samples over the {np.ptp(time):.3g} s record x {len(trace)} columns x "
        f"{budget.RESAMPLE_BYTES_PER_VALUE:g} B",
        valid="a rate near the record's own (its median is "
        f"{1 / np.median(np.diff(np.sort(time))) if len(time) > 1 else 0:.4g} Hz)",
    )
    order = np.argsort(time, kind="stable")
    if np.any(np.diff(time[order]) <= 0):
        raise RotorcueError("--resample: the trace repeats a sample time; valid: distinct times")
    grid = time[order][0] + np.arange(int(np.floor((time[order][-1] - time[order][0]) * rate + 1e-9)) + 1) / rate
    if grid.size < 4:
        raise out_of_range("--resample", rate, f"a rate giving at least 4 samples over the {np.ptp(time):.3g} s record")
    return {
        "t": grid,
        **{
            name: CubicSpline(time[order], np.asarray(values)[order])(grid)
            for name, values in trace.items()
            if name != "t"
        },
    }
