"""Large trace files: time and peak memory to read a trace CSV with rotorcue.traces.read_trace
by each of its readers (pyarrow's CSV reader in blocks on threads, pandas' C reader, numpy's
loadtxt in chunks; the first installed is used), against the peer: pandas' own ``read_csv`` of
the same file.

Each reading runs in a fresh process (the readers the run must not use hidden from its imports),
so time is untraced wall time (best of three) and the peak is the process's resident peak minus
its resident size before the read, as a multiple of the float64 arrays read. The libraries are
imported before that, and, for the "warm" peak, a one-row file is read first, so that the code
a reader pages in on first use (about 12 MB of pyarrow's) is not counted as the read's memory;
the "first read" peak counts it. The same file gzipped (level 1) is read the same way. Writing
is timed against ``np.savetxt``.
Run: python benchmarks/bench_traces.py [MB]
"""

import gzip
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time

import numpy as np

from rotorcue.traces import write_trace

COLUMNS = (
    "t",
    "specific_force_x",
    "specific_force_y",
    "specific_force_z",
    "roll_acceleration",
    "pitch_acceleration",
    "yaw_acceleration",
)

PROBE = """
import builtins, json, sys, time
hidden = set(sys.argv[2].split(",")) - {""}
real = builtins.__import__
def without(name, *args, **kwargs):
    if name.split(".")[0] in hidden:
        raise ImportError(name)
    return real(name, *args, **kwargs)
builtins.__import__ = without
import numpy
from rotorcue.traces import arrow, read_trace
try:
    import pandas
except ImportError:
    pandas = None
arrow()  # the libraries loaded before the peak is measured: their import is not the read's memory
def read(path=sys.argv[1]):
    return pandas.read_csv(path) if sys.argv[3] == "peer" else read_trace(path, progress=False)
if sys.argv[4] == "warm":
    read(sys.argv[5])
with open("/proc/self/statm") as f:
    before = int(f.read().split()[1]) * 4096
result = read()  # the first read sets the peak
# VmHWM, the process's own resident high-water mark: ru_maxrss is kept across exec, so it would
# report the parent's peak wherever that is higher (this script's parent holds the written arrays).
with open("/proc/self/status") as f:
    hwm = next(int(line.split()[1]) * 1024 for line in f if line.startswith("VmHWM:"))
peak = hwm - before
del result
best = 1e9
for _ in range(3):
    start = time.perf_counter()
    result = read()
    best = min(best, time.perf_counter() - start)
    del result
print(json.dumps({"seconds": best, "peak": peak}))
"""


def probe(path, hidden, what="rotorcue"):
    """{"seconds", "peak" (warm), "first" (the peak of a first read)} of one reader."""
    small = os.path.join(os.path.dirname(path), "small.csv")
    with open(path.removesuffix(".gz")) as big, open(small, "w") as handle:
        handle.write(big.readline() + big.readline())
    result = {}
    for state in ("warm", "first"):
        out = subprocess.run(
            [sys.executable, "-c", PROBE, path, ",".join(hidden), what, state, small],
            capture_output=True,
            text=True,
            check=True,
        )
        reading = json.loads(out.stdout.strip().splitlines()[-1])
        result.setdefault("seconds", reading["seconds"])
        result["peak" if state == "warm" else "first"] = reading["peak"]
    return result


def main(megabytes=100.0):
    rows = int(megabytes * 1e6 / (len(COLUMNS) * 12.4))  # ~12.4 characters a value with %.10g
    rng = np.random.default_rng(0)
    columns = {"t": np.arange(rows) / 100.0, **{name: rng.normal(size=rows) for name in COLUMNS[1:]}}
    folder = tempfile.mkdtemp()
    path = os.path.join(folder, "big.csv")
    start = time.perf_counter()
    write_trace(path, columns, progress=False)
    write_s = time.perf_counter() - start
    start = time.perf_counter()
    table = np.column_stack(list(columns.values()))
    np.savetxt(os.path.join(folder, "baseline.csv"), table, delimiter=",", fmt="%.10g")
    base_write_s = time.perf_counter() - start
    arrays = rows * len(COLUMNS) * 8
    print(f"file {os.path.getsize(path) / 1e6:.0f} MB, {rows} rows x {len(COLUMNS)} columns ({arrays / 1e6:.0f} MB)")
    print(f"write: {write_s:.2f} s (np.savetxt {base_write_s:.2f} s, ratio {write_s / base_write_s:.2f})")
    zipped = path + ".gz"
    with open(path, "rb") as plain, gzip.open(zipped, "wb", compresslevel=1) as packed:
        shutil.copyfileobj(plain, packed)
    print(f"and gzipped at level 1: {os.path.getsize(zipped) / 1e6:.0f} MB")
    for label, target in (("", path), ("gzip ", zipped)):
        compare(label, target, arrays)


def compare(label, path, arrays):
    """Each reader of ``path`` against pandas' own read_csv of it."""
    try:
        peer = probe(path, (), "peer")
    except subprocess.CalledProcessError:
        peer = None
        print("pandas is not installed: no peer to compare with")
    for reader, hidden in (("pyarrow", ("pandas",)), ("pandas", ("pyarrow",)), ("numpy", ("pandas", "pyarrow"))):
        try:
            result = probe(path, hidden)
        except subprocess.CalledProcessError as exc:
            print(f"{label}read ({reader}): failed: {exc.stderr.strip().splitlines()[-1]}")
            continue
        ratio = f", {result['seconds'] / peer['seconds']:.2f}x pandas.read_csv" if peer else ""
        print(f"{label}read ({reader:7s}): {result['seconds']:.3f} s{ratio}; {peaks(result, arrays)}")
    if peer:
        print(f"{label}peer pandas.read_csv: {peer['seconds']:.3f} s; {peaks(peer, arrays)}")


def peaks(result, arrays):
    return f"peak {result['peak'] / arrays:.2f} x the arrays ({result['first'] / arrays:.2f} x on a first read)"


if __name__ == "__main__":
    main(float(sys.argv[1]) if len(sys.argv) > 1 else 100.0)
