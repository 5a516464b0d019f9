"""Time-trace files: CSV (a header row of column names, one row per sample) and, where pyarrow
is installed (``pip install "rotorcue[fast]"``), Parquet.

CSV is read by the best reader installed (:func:`_fast_pieces`): pyarrow's CSV parser on
blocks of the file (gzipped or not), on threads, straight into one array per column (the peak
is about the numbers, 1.1-1.2x, not the text); else pandas' C reader; else, and for
whitespace-delimited files, which neither splits, numpy's ``loadtxt`` in chunks. The numbers
are the same whichever reads (a test holds them equal); ``benchmarks/bench_traces.py``
measures each against pandas' own ``read_csv``. Files are written in chunks, with a progress
bar for large files, whole or not at all (:mod:`rotorcue.outputs`). Sample times may be
rounded (e.g. to 0.1 ms) or stored as float32: evenness is judged by
:func:`rotorcue.signals.sample_interval` against a fitted uniform grid.
"""

import collections
import itertools
import os
from concurrent.futures import ThreadPoolExecutor

import numpy as np

from .errors import RotorcueError, out_of_range
from .outputs import atomic_path
from .progress import ProgressBar
from .readers import open_text, reading

CHUNK_ROWS = 100_000
PROGRESS_BYTES = 20_000_000  # files larger than this show a progress bar on a terminal


#: The delimiters a trace file may use, by the name the command line gives them.
DELIMITERS = {"comma": ",", "semicolon": ";", "tab": "\t", "space": " "}


def arrow():
    """pyarrow with its CSV module loaded, or None where it is not installed (an optional extra:
    the package reads and writes CSV without it)."""
    try:
        import pyarrow
        import pyarrow.csv  # noqa: F401
    except ImportError:
        return None
    return pyarrow


def _needs_arrow(path, what):
    pa = arrow()
    if pa is None:
        raise RotorcueError(
            f'trace file {str(path)!r} is Parquet; {what} it needs pyarrow: pip install "rotorcue[fast]"'
        )
    return pa


def is_parquet(path):
    """Whether ``path`` names a Parquet trace (by its suffix)."""
    return str(path).lower().endswith(".parquet")


def _delimiter(line):
    """The header's delimiter: a comma, a semicolon or a tab, whichever it holds (in that
    order), else whitespace (None, as :func:`numpy.loadtxt` takes it)."""
    return next((d for d in (",", ";", "\t") if d in line), None)


#: The longest line read (characters): the header's reading is bounded before the trace's size is
#: checked, and a longer row is not carried from block to block by the blocked reader.
LINE_CHARS = 1_000_000


def _header(path, handle):
    line = handle.readline(LINE_CHARS)
    if len(line) == LINE_CHARS and not line.endswith("\n"):
        raise RotorcueError(
            f"trace file {str(path)!r}: the header row is longer than {LINE_CHARS:,} characters; "
            "valid: a header row of column names"
        )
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
    if is_parquet(path):
        return _read_parquet(path, allowed, required, gravity)
    handle = open_text(path, "trace file")  # gzip, a byte-order mark, CRLF; UTF-16 or binary refused
    size = text_size(path)
    with handle, reading(path, "trace file"):
        written, delimiter = _header(path, handle)
        header, factors = _si_header(path, written, gravity)
        _check_columns(path, header, allowed, required)
        numbers = _numbers_bytes(path, size, len(written))
        reader = _reader(delimiter)
        _check_memory(path, numbers, reader)
        show = (size > PROGRESS_BYTES) if progress is None else progress
        with ProgressBar(size, f"reading {os.path.basename(str(path))}", show=None if show else False, unit="B") as bar:
            pieces, finite = _fast_pieces(path, written, delimiter, reader, bar)
            if pieces is None:  # neither library, whitespace-delimited, or a file they will not parse
                if reader != "numpy":
                    _check_memory(path, numbers, "numpy")
                pieces = _numpy_pieces(path, handle, header, delimiter, bar)
    return _columns(path, header, factors, pieces, finite)


def _numbers_bytes(path, size, columns):
    """About how many bytes of float64 numbers the ``size`` bytes of text of a trace of
    ``columns`` columns hold: its first 64 kB of rows' lines per byte, times the size (exact
    where the file is that short)."""
    with open_text(path, "trace file") as sample, reading(path, "trace file"):
        sample.readline(LINE_CHARS)
        text = sample.read(65536)
    rows = max(sum(1 for line in text.splitlines() if line.strip()), 1 if text.strip() else 0)
    return size * rows * columns * 8 / max(len(text), 1) if len(text) == 65536 else rows * columns * 8


def _reader(delimiter):
    """Which reader reads a trace (:func:`_fast_pieces`): "pyarrow", "pandas" or "numpy", the
    first installed; numpy for a whitespace-delimited file (``delimiter`` None)."""
    if delimiter is None:
        return "numpy"
    if arrow() is not None:
        return "pyarrow"
    try:
        import pandas  # noqa: F401
    except ImportError:
        return "numpy"
    return "pandas"


def _check_memory(path, numbers, reader):
    """Refuse a trace whose reading by ``reader`` would need more memory than the machine has."""
    from . import budget

    factor = budget.TRACE_PEAK_PER_NUMBER_BYTE[reader]
    budget.check(
        "trace file",
        str(path),
        memory=numbers * factor,
        how=f"about {numbers:.3g} bytes of numbers (from its first rows) x {factor:g} at the peak of {reader} reading",
        valid="a shorter record (split it, or decimate it first)",
    )


def _columns(path, header, factors, pieces, finite=False):
    """The trace from per-column lists of pieces, gathered one column at a time (the pieces of a
    column are dropped as it is gathered), checked finite, in SI. ``finite``: the reader has
    checked every value it read finite, so only a column a unit factor scaled is scanned again
    (the factor can overflow a finite value)."""
    if not pieces[0] or sum(piece.size for piece in pieces[0]) == 0:
        raise RotorcueError(f"trace file {str(path)!r} has a header but no samples")
    columns = {}
    for i, name in enumerate(header):
        only = pieces[i][0] if len(pieces[i]) == 1 else None
        # One writeable piece is the column itself; else a new array (a reader's may be read-only).
        column = only if only is not None and only.flags.writeable else np.concatenate(pieces[i])
        pieces[i] = None
        with np.errstate(over="ignore"):  # an overflow to inf is refused below, naming the row
            columns[name] = column * factors[i] if factors[i] != 1.0 else column
    first = None  # the first non-finite value in row order: (data row, column index)
    for i, column in enumerate(columns.values()):
        if finite and factors[i] == 1.0:
            continue
        bad = np.flatnonzero(~np.isfinite(column))
        if bad.size and (first is None or bad[0] < first[0]):
            first = (int(bad[0]), i)
    if first is not None:
        raise RotorcueError(
            f"trace file {str(path)!r} contains non-finite values (first: column {header[first[1]]!r}, "
            f"data row {first[0] + 1})"
        )
    return columns


def _numpy_pieces(path, handle, header, delimiter, bar):
    """The rows after the header by numpy's ``loadtxt`` in chunks of :data:`CHUNK_ROWS`, as
    per-column pieces."""
    pieces, row = [[] for _ in header], 1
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
                f"trace file {str(path)!r}: {len(header)} header names but {chunk.shape[1]} columns from row {row + 1}"
            )
        for i in range(len(header)):
            pieces[i].append(np.ascontiguousarray(chunk[:, i]))
        row += len(lines)
        bar.update(sum(len(line) for line in lines))
    return pieces


def _compression(path):
    """ "gzip" for a gzip file (by its magic bytes, as :func:`rotorcue.readers.open_text` tells), else None."""
    from .readers import GZIP_MAGIC

    with open(path, "rb") as raw:
        return "gzip" if raw.read(2) == GZIP_MAGIC else None


def _fast_pieces(path, written, delimiter, reader, bar):
    """The rows after the header by ``reader`` (:func:`_reader`: the best installed, by
    measurement; design record §10; ``benchmarks/bench_traces.py``: 100 MB, 1.15 M rows x 7
    columns, 65 MB of numbers, 2 cores):

    - pyarrow installed: blocks of the text parsed on threads straight into the columns
      (:func:`_blocked_pieces`: 0.13-0.16 s, peak 1.11-1.13x the arrays, 1.2x on a process's
      first read, which pages in pyarrow's code; gzipped at level 1 (48 MB), 0.33-0.37 s, 0.77x
      ``pandas.read_csv``'s time, peak 1.18x);
    - pandas alone: its C reader (:func:`_pandas_pieces`: 0.10-0.11 s, but a peak of 3.7x the
      arrays: it maps the whole text and holds every chunk's numbers until it joins them;
      gzipped 0.54 s, 2.1x);
    - neither: (None, False), and numpy's reader reads the file (0.55 s, peak 2.0x; gzipped
      0.96 s, 2.0x).

    The blocked reader is chosen for its peak: on an uncompressed file pandas is 1.3-1.6x
    faster (30-60 ms per 100 MB), while the memory it needs past the numbers is 2.7x theirs.

    (None, False) as well where the reader will not parse the file or finds a value missing:
    numpy's reader then reads it or names the row.

    Returns
    -------
    pieces : list of list of ndarray, or None
    finite : bool
        Every value was checked finite (a column's sum is finite only if each value is).
    """
    compression = _compression(path)
    if reader == "pyarrow":
        return _blocked_pieces(path, written, delimiter, compression, bar)
    if reader == "pandas":
        import pandas

        return _pandas_pieces(pandas, path, written, delimiter, compression, bar)
    return None, False


def _all_finite(columns):
    """Whether every value of the 1-D float arrays is finite, by their sums: a nan or an inf makes
    a sum nan or inf. (A finite column whose sum overflows is reported as not finite: the blocked
    reader's columns are then scanned value by value, pandas' file read again by numpy's reader.)"""
    with np.errstate(over="ignore", invalid="ignore"):
        return all(np.isfinite(np.add.reduce(column)) for column in columns)


def _pandas_pieces(pandas, path, written, delimiter, compression, bar):
    """The rows after the header by pandas' C reader (:func:`_fast_pieces`'s contract)."""
    # pandas 3 parses floats correctly rounded; pandas 2's default parser can be an ulp off,
    # its "round_trip" parser is correctly rounded (the readers' numbers must be the same).
    exact = {} if int(pandas.__version__.split(".")[0]) >= 3 else {"float_precision": "round_trip"}
    try:
        frame = pandas.read_csv(
            path,
            sep=delimiter,
            header=None,
            skiprows=1,
            names=list(written),
            dtype=float,
            engine="c",
            na_filter=False,
            compression=compression,
            encoding="utf-8",
            **exact,
        )
    except (ValueError, UnicodeError, pandas.errors.ParserError, pandas.errors.EmptyDataError):
        return None, False
    bar.update(text_size(path))
    pieces = []
    for name in written:
        column = frame[name].to_numpy(dtype=float)
        # A read-only view of the frame (pandas' copy-on-write); the frame is this function's
        # and dropped on return, so nothing else sees its data: the view is made writeable
        # rather than copied (17 MB for 300,000 rows of 7 columns). Where numpy refuses,
        # _columns copies it.
        try:
            column.setflags(write=True)
        except ValueError:
            pass
        pieces.append([column])
        if not _all_finite([column]):  # a nan or an inf, or a short row filled with NaN
            return None, False
    return pieces, True


#: Bytes of text a block of the blocked reader holds (to its last line end). Measured on 100 MB
#: (2 threads, pyarrow's default pool): 256 kB 0.15 s, 512 kB 0.13-0.14 s, 1 MB 0.13 s, the peak
#: 1.06x, 1.13x, 1.24x the arrays after a first read (library code paged in).
BLOCK_BYTES = 1 << 19


def _parse_pool(pa):
    """The memory pool the blocks are parsed in: jemalloc, where pyarrow is built with it, else
    the system's. pyarrow's default, mimalloc, keeps the freed memory of each block on its thread:
    the peak of reading 100 MB was 1.23-1.28x the numbers with it, 1.11x with jemalloc, 1.17-1.22x
    with the system's, at the same speed (0.13 s)."""
    try:
        return pa.jemalloc_memory_pool()
    except NotImplementedError:
        return pa.system_memory_pool()


def _parse_block(data, options):
    """One block's rows (whole lines of text, bytes) as its float64 columns and whether they are all finite.
    Runs on a worker thread: pyarrow parses with the GIL released."""
    pa = arrow()
    table = pa.csv.read_csv(pa.py_buffer(data), **options)
    columns = []
    for column in table.columns:
        parts = [chunk.to_numpy(zero_copy_only=True) for chunk in column.chunks]
        columns.append(parts[0] if len(parts) == 1 else np.concatenate(parts))
    return columns, _all_finite(columns)


class _LongLine(Exception):
    """A line longer than :data:`LINE_CHARS` bytes: not a row of numbers the blocks can carry."""


def _line_blocks(handle):
    """The bytes of ``handle`` in blocks of about :data:`BLOCK_BYTES` that end at a line end
    (the last may not), as memoryviews of their own buffers (nothing copied but a partial line).
    A line longer than :data:`LINE_CHARS` raises :class:`_LongLine` (carried on, it would be
    copied again with every block)."""
    tail = b""
    while True:
        if len(tail) > LINE_CHARS:
            raise _LongLine
        buffer = bytearray(len(tail) + BLOCK_BYTES)
        buffer[: len(tail)] = tail
        count = handle.readinto(memoryview(buffer)[len(tail) :])
        end = len(tail) + count
        if not count:
            if tail:
                yield memoryview(tail)
            return
        cut = buffer.rfind(b"\n", 0, end) + 1
        if cut == 0:  # no line end yet: a line longer than a block
            tail = bytes(buffer[:end])
            continue
        tail = bytes(buffer[cut:end])
        yield memoryview(buffer)[:cut]


def _blocked_pieces(path, written, delimiter, compression, bar):
    """The rows after the header, read (gunzipped where ``compression`` is "gzip") in blocks of
    :data:`BLOCK_BYTES` that end at a line end, which pyarrow parses on threads, each copied in
    file order into one preallocated array per column (:func:`_fast_pieces`'s contract).

    The peak is the arrays plus a few blocks in flight, not the text nor a second copy of the
    numbers. The arrays are sized from the first block's lines per byte (2 % over; pages past
    the rows written are never touched, so never resident), grown by a quarter with
    ``ndarray.resize`` if the rest has more rows (``realloc``: one column at a time moves, if
    any), and the columns are views of the rows read (the arrays cut by ``realloc`` first
    where more than 5 % of them is spare). A gzip file is inflated by pyarrow's stream (0.33 s
    for 100 MB of text, Python's gzip 0.58 s), which refuses a damaged or truncated one; the
    other readers then read it and name the damage. A file with bare carriage returns as line
    ends goes to the other readers too: its blocks would not end at a line.
    """
    pa = arrow()
    csv = pa.csv
    options = {  # every column float64; no text taken as missing (an empty field is an error, nan not finite)
        "read_options": csv.ReadOptions(column_names=list(written), use_threads=False, block_size=1 << 30),
        "parse_options": csv.ParseOptions(delimiter=delimiter),
        "convert_options": csv.ConvertOptions(
            column_types=dict.fromkeys(written, pa.float64()), null_values=[], strings_can_be_null=False
        ),
    }
    options["memory_pool"] = _parse_pool(pa)
    threads = max(1, min(4, os.cpu_count() or 1))
    size = text_size(path)
    out, rows, capacity, finite = None, 0, 0, True

    def place(result, length):
        nonlocal rows, capacity, finite
        columns, all_finite = result
        finite &= all_finite
        count = len(columns[0])
        if rows + count > capacity:
            capacity = max(rows + count, int(capacity * 1.25))
            for array in out:
                array.resize(capacity, refcheck=False)
        for array, column in zip(out, columns):
            array[rows : rows + count] = column
        rows += count
        bar.update(length)

    pending = collections.deque()
    try:
        with (
            pa.input_stream(str(path), compression="gzip") if compression == "gzip" else open(path, "rb") as handle,
            ThreadPoolExecutor(threads) as pool,
        ):
            try:
                for block in _line_blocks(handle):
                    if out is None:  # the first block: the header (the text reader has checked it), then rows
                        first = bytes(block)
                        start = first.find(b"\n") + 1
                        lines = first[start:-1] if first.endswith(b"\r") else first[start:]
                        if start == 0 or lines.count(b"\r") != lines.count(b"\r\n"):
                            return None, False
                        bar.update(start)
                        per_byte = lines.count(b"\n") / max(len(block) - start, 1)  # rows (0: none whole yet)
                        capacity = int((size - start) * per_byte * 1.02)
                        out = [np.empty(capacity + 16) for _ in written]
                        capacity += 16
                        block = block[start:]
                        if not len(block):  # the header alone: the rows (one, without a line end) follow
                            continue
                    pending.append((pool.submit(_parse_block, block, options), len(block)))
                    while len(pending) > threads:  # the blocks in flight: the threads' and one more
                        future, length = pending.popleft()
                        place(future.result(), length)
                while pending:
                    future, length = pending.popleft()
                    place(future.result(), length)
            finally:
                for future, _ in pending:
                    future.cancel()
    except (pa.ArrowInvalid, pa.ArrowTypeError, OSError, _LongLine):
        return None, False
    if out is None:
        return None, False
    if rows < 0.95 * capacity:  # a large overestimate given back; a few % stay as pages never touched
        for array in out:
            array.resize(rows, refcheck=False)
    return [[array[:rows]] for array in out], finite


def _read_parquet(path, allowed, required, gravity):
    """A Parquet trace: the same columns, units and checks as a CSV one."""
    pa = _needs_arrow(path, "reading")
    import pyarrow.parquet as pq

    from . import budget

    try:
        handle = pq.ParquetFile(str(path))
    except (OSError, pa.ArrowInvalid) as exc:
        raise RotorcueError(f"trace file {str(path)!r} is not a readable Parquet file: {exc}") from None
    written = list(handle.schema_arrow.names)
    values = handle.metadata.num_rows * max(1, len(written))
    budget.check(
        "trace file",
        str(path),
        memory=values * 8 * 2,
        how=f"{values:.3g} values x 8 B, read and converted",
        valid="a shorter record (split it, or decimate it first)",
    )
    header, factors = _si_header(path, written, gravity)
    _check_columns(path, header, allowed, required)
    table = handle.read()
    pieces = []
    for i, name in enumerate(written):
        column = table.column(i)
        if not (pa.types.is_floating(column.type) or pa.types.is_integer(column.type)) or column.null_count:
            raise RotorcueError(
                f"trace file {str(path)!r}: column {name!r} is {column.type}"
                + (" with missing values" if column.null_count else "")
                + "; valid: numbers in every row"
            )
        pieces.append([column.to_numpy().astype(float)])
    del table
    return _columns(path, header, factors, pieces)


def _check_columns(path, header, allowed, required):
    if allowed is not None:
        unknown = [name for name in header if name not in set(allowed)]
        if unknown:
            raise RotorcueError(f"trace file {str(path)!r}: unknown column(s) {unknown}; valid: {list(allowed)}")
    missing = [name for name in required if name not in header]
    if missing:
        raise RotorcueError(f"trace file {str(path)!r}: missing column(s) {missing}")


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
    """Write ``{column: 1-D array}`` (same lengths) as CSV with a header row, or as Parquet for a
    ``.parquet`` path (pyarrow needed), whole or absent.
    The names are written as given (``name[unit]`` for a column not in SI, :func:`rotorcue.units.label`)."""
    names = list(columns)
    arrays = [np.asarray(columns[n], dtype=float) for n in names]
    rows = len(arrays[0]) if arrays else 0
    if is_parquet(path):
        return _write_parquet(path, names, arrays)
    show = (rows * len(names) * 12 > PROGRESS_BYTES) if progress is None else progress
    with atomic_path(path) as temporary, open(temporary, "w") as handle:
        handle.write(delimiter.join(names) + "\n")
        with ProgressBar(rows, f"writing {os.path.basename(str(path))}", show=None if show else False) as bar:
            for start in range(0, rows, CHUNK_ROWS):
                block = np.column_stack([a[start : start + CHUNK_ROWS] for a in arrays])
                np.savetxt(handle, block, delimiter=delimiter, fmt="%.10g")
                bar.update(len(block))
    return path


def _write_parquet(path, names, arrays):
    """A Parquet trace (float64 columns named as given), stamped as rotorcue's in its metadata."""
    pa = _needs_arrow(path, "writing")
    import pyarrow.parquet as pq

    from .outputs import STAMP

    table = pa.table(dict(zip(names, arrays)), metadata={b"writer": STAMP.encode()})
    with atomic_path(path) as temporary:
        pq.write_table(table, str(temporary))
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
