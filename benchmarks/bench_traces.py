"""Large trace files: peak memory and time to read and write a ~200 MB trace CSV, as ratios.

Peak memory is measured with tracemalloc (numpy reports its buffers to it) and given as a
multiple of the file size; time is given against numpy's own np.loadtxt / np.savetxt of the
same file in the same process (the baseline). Run: python benchmarks/bench_traces.py [MB]
"""

import os
import sys
import tempfile
import time
import tracemalloc

import numpy as np

from rotorcue.traces import read_trace, write_trace

COLUMNS = (
    "t",
    "specific_force_x",
    "specific_force_y",
    "specific_force_z",
    "roll_acceleration",
    "pitch_acceleration",
    "yaw_acceleration",
)


def measure(call):
    tracemalloc.start()
    start = time.perf_counter()
    result = call()
    seconds = time.perf_counter() - start
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    return result, seconds, peak


def main(megabytes=200.0):
    rows = int(megabytes * 1e6 / (len(COLUMNS) * 17.5))  # ~17.5 characters a value with %.10g
    rng = np.random.default_rng(0)
    columns = {name: rng.normal(size=rows) for name in COLUMNS[1:]}
    columns = {"t": np.arange(rows) / 100.0, **columns}
    folder = tempfile.mkdtemp()
    path = os.path.join(folder, "big.csv")
    _, write_s, write_peak = measure(lambda: write_trace(path, columns, progress=False))
    size = os.path.getsize(path)
    data_bytes = rows * len(COLUMNS) * 8
    baseline = os.path.join(folder, "baseline.csv")
    table = np.column_stack(list(columns.values()))
    _, base_write_s, _ = measure(lambda: np.savetxt(baseline, table, delimiter=",", fmt="%.10g"))
    trace, read_s, read_peak = measure(lambda: read_trace(path, progress=False))
    _, base_read_s, base_read_peak = measure(lambda: np.loadtxt(baseline, delimiter=","))
    print(f"file {size / 1e6:.0f} MB, {rows} rows x {len(COLUMNS)} columns ({data_bytes / 1e6:.0f} MB of float64)")
    print(
        f"write: {write_s:.1f} s (np.savetxt {base_write_s:.1f} s, ratio {write_s / base_write_s:.2f}); "
        f"peak {write_peak / 1e6:.0f} MB = {write_peak / size:.2f} x file (beyond the arrays written)"
    )
    print(
        f"read:  {read_s:.1f} s (np.loadtxt {base_read_s:.1f} s, ratio {read_s / base_read_s:.2f}); "
        f"peak {read_peak / 1e6:.0f} MB = {read_peak / size:.2f} x file (np.loadtxt {base_read_peak / size:.2f} x)"
    )
    assert len(trace["t"]) == rows


if __name__ == "__main__":
    main(float(sys.argv[1]) if len(sys.argv) > 1 else 200.0)
