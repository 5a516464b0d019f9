"""Time-trace CSV files: a header row of column names, one row per sample."""
import numpy as np

from .errors import RotorcueError


def read_trace(path, allowed=None, required=("t",)):
    """Read a trace CSV into ``{column: ndarray}``.

    Parameters
    ----------
    path : str or pathlib.Path
    allowed : iterable of str, optional
        Column names accepted; any other column is an error.
    required : iterable of str
        Columns that must be present.
    """
    try:
        with open(path) as handle:
            header = [name.strip() for name in handle.readline().strip().split(",")]
        data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    except FileNotFoundError:
        raise RotorcueError(f"trace file {str(path)!r} not found") from None
    except ValueError as exc:
        raise RotorcueError(f"trace file {str(path)!r}: {exc}") from None
    if data.shape[1] != len(header):
        raise RotorcueError(f"trace file {str(path)!r}: {len(header)} header names but {data.shape[1]} columns")
    if allowed is not None:
        unknown = [name for name in header if name not in set(allowed)]
        if unknown:
            raise RotorcueError(f"trace file {str(path)!r}: unknown column(s) {unknown}; valid: {list(allowed)}")
    missing = [name for name in required if name not in header]
    if missing:
        raise RotorcueError(f"trace file {str(path)!r}: missing column(s) {missing}")
    if not np.all(np.isfinite(data)):
        raise RotorcueError(f"trace file {str(path)!r} contains non-finite values")
    return {name: data[:, i] for i, name in enumerate(header)}


def write_trace(path, columns):
    """Write ``{column: 1-D array}`` (same lengths) as CSV with a header row."""
    names = list(columns)
    table = np.column_stack([np.asarray(columns[n], dtype=float) for n in names])
    np.savetxt(path, table, delimiter=",", header=",".join(names), comments="", fmt="%.10g")
    return path
