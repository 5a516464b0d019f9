"""The trace readers: pyarrow's CSV reader (in blocks on threads), pandas' C reader and numpy's
loadtxt give the same numbers for the same file (numpy's is the reference: Python's correctly
rounded float parsing), and a file the fast readers will not parse gets numpy's message naming
the rows; Parquet traces round-trip where pyarrow is installed and are refused with the extra
named where it is not."""

import builtins
import gzip
import tracemalloc

import numpy as np
import pytest

from rotorcue import traces
from rotorcue.errors import RotorcueError
from rotorcue.outputs import made_by_rotorcue
from rotorcue.traces import read_trace, write_trace

READERS = ["pandas", "pyarrow", "numpy"]


@pytest.fixture
def reader(request, monkeypatch):
    """Hide the libraries a reader does not use: 'pyarrow' hides pandas, 'pandas' hides pyarrow,
    'numpy' hides both."""
    hidden = {"pandas": ("pyarrow",), "pyarrow": ("pandas",), "numpy": ("pandas", "pyarrow")}[request.param]
    real_import = builtins.__import__

    def without(name, *args, **kwargs):
        if name.split(".")[0] in hidden:
            raise ImportError(f"{name} hidden by the test")
        return real_import(name, *args, **kwargs)

    if request.param in ("pandas", "pyarrow"):
        pytest.importorskip(request.param)
    monkeypatch.setattr(builtins, "__import__", without)
    return request.param


def _columns(rows=2500, seed=0):
    rng = np.random.default_rng(seed)
    return {
        "t": np.arange(rows) / 100.0,
        "specific_force_x": rng.normal(size=rows) * 10.0 ** rng.integers(-12, 12, size=rows),
        "specific_force_z": -9.81 + rng.normal(size=rows),
        "pitch_acceleration": rng.normal(size=rows) * 1e-300,
    }


@pytest.mark.parametrize("reader", READERS, indirect=True)
@pytest.mark.parametrize("delimiter", [",", ";", "\t"])
def test_every_reader_gives_numpys_numbers(tmp_path, reader, delimiter):
    """The text of %.10g values (exponents from 1e-312 to 1e12, negatives) read by each reader
    equals numpy's loadtxt of the same text, bit for bit; gzip and a byte-order mark as well."""
    path = tmp_path / "trace.csv"
    write_trace(path, _columns(), delimiter=delimiter)
    reference = np.loadtxt(path, delimiter=delimiter, skiprows=1)
    for variant in ("plain", "gzip", "bom"):
        target = tmp_path / f"{variant}.csv"
        data = path.read_bytes()
        target.write_bytes(gzip.compress(data) if variant == "gzip" else b"\xef\xbb\xbf" * (variant == "bom") + data)
        trace = read_trace(target)
        assert list(trace) == list(_columns())
        for i, values in enumerate(trace.values()):
            np.testing.assert_array_equal(values, reference[:, i])
            assert values.flags.writeable and values.flags.c_contiguous


@pytest.mark.parametrize("reader", READERS, indirect=True)
@pytest.mark.parametrize(
    "body, message",
    [
        ("0,1\n0.01,2,3\n", "columns"),  # a row too wide
        ("0,1\n0.01\n", "columns|rows"),  # a row too short
        ("0,1\n0.01,abc\n", "rows 2-3"),  # a word
        ("0,1\n0.01,\n", "rows"),  # an empty field
        ("0,1\n0.01,nan\n", "non-finite"),
    ],
)
def test_a_file_the_fast_readers_refuse_gets_numpys_message(tmp_path, reader, body, message):
    path = tmp_path / "bad.csv"
    path.write_text("t,specific_force_x\n" + body)
    with pytest.raises(RotorcueError, match=message):
        read_trace(path)


@pytest.mark.parametrize("reader", READERS, indirect=True)
def test_finite_values_a_unit_or_a_sum_overflows(tmp_path, reader):
    """1e308 is finite, but in g it is 9.81e308 m/s^2, past the largest float (1.8e308): refused
    as non-finite after the conversion, though the reader saw only finite text. Two of them in a
    column in SI are finite values whose sum overflows: read as they are (pandas' finiteness
    check by the sum hands the file to numpy, which reads the same numbers)."""
    path = tmp_path / "g.csv"
    path.write_text("t,specific_force_x[g]\n0,1e308\n0.01,0\n")
    with pytest.raises(RotorcueError, match="non-finite values .*specific_force_x"):
        read_trace(path, gravity=9.81)
    path.write_text("t,specific_force_x\n0,1e308\n0.01,1e308\n")
    np.testing.assert_array_equal(read_trace(path)["specific_force_x"], [1e308, 1e308])


def test_parquet_round_trip_with_units_and_stamp(tmp_path):
    pytest.importorskip("pyarrow")
    path = tmp_path / "trace.parquet"
    columns = _columns(rows=300)
    write_trace(path, columns)
    assert made_by_rotorcue(path)
    back = read_trace(path)
    assert list(back) == list(columns)
    for name in columns:
        np.testing.assert_array_equal(back[name], columns[name])
    in_g = tmp_path / "g.parquet"
    write_trace(in_g, {"t": columns["t"], "specific_force_z[g]": columns["specific_force_z"] / 9.81})
    np.testing.assert_allclose(read_trace(in_g, gravity=9.81)["specific_force_z"], columns["specific_force_z"])


@pytest.mark.parametrize("reader", ["numpy"], indirect=True)
def test_parquet_without_pyarrow_names_the_extra(tmp_path, reader):
    with pytest.raises(RotorcueError, match=r"pyarrow: pip install \"rotorcue\[fast\]\""):
        read_trace(tmp_path / "missing.parquet")
    with pytest.raises(RotorcueError, match="pyarrow"):
        write_trace(tmp_path / "out.parquet", {"t": np.arange(5.0)})
    assert not (tmp_path / "out.parquet").exists()


@pytest.mark.parametrize("reader", READERS, indirect=True)
def test_the_reader_asked_for_is_the_one_used(tmp_path, reader, monkeypatch):
    """A guard on the fixture: each reader's path is the one taken, for a plain and a gzip file."""
    used = []
    for name in ("_numpy_pieces", "_blocked_pieces", "_pandas_pieces"):
        real = getattr(traces, name)
        monkeypatch.setattr(traces, name, lambda *a, real=real, name=name: used.append(name) or real(*a))
    path = tmp_path / "t.csv"
    write_trace(path, {"t": np.arange(5.0), "specific_force_x": np.ones(5)})
    zipped = tmp_path / "t.csv.gz"
    zipped.write_bytes(gzip.compress(path.read_bytes()))
    for target in (path, zipped):
        read_trace(target)
    assert (
        used
        == {
            "pandas": ["_pandas_pieces"] * 2,
            "pyarrow": ["_blocked_pieces"] * 2,
            "numpy": ["_numpy_pieces"] * 2,
        }[reader]
    )


def _blocked_text(rows=3000, seed=1):
    """A trace's text whose lines change length (long %.17g values, then short integers), with
    blank lines: the blocked reader's first block underestimates the rows and must grow."""
    rng = np.random.default_rng(seed)
    values = rng.normal(size=(rows, 3))
    lines = [",".join(f"{v:.17g}" for v in row) for row in values[: rows // 3]]
    lines += [f"{i},{i % 7},{-i}" for i in range(rows - rows // 3)]
    lines[100:100] = ["", ""]
    return "t,specific_force_x,specific_force_z\n" + "\n".join(lines)


@pytest.mark.parametrize("reader", ["pyarrow"], indirect=True)
@pytest.mark.parametrize("line_end, zipped", [("\n", False), ("\r\n", False), ("\n", True)])
def test_the_blocked_reader_joins_its_blocks_in_order(tmp_path, reader, monkeypatch, line_end, zipped):
    """Blocks of 1 kB (about 80 of them; each block's end is moved to a line end, and with CR LF a
    block can end between the two) read on threads give numpy's numbers in file order, bit for
    bit: lines that get shorter after the first block (the arrays grow), blank lines, no final
    line end, a byte-order mark, gzip; the columns are writeable and hold only the rows read."""
    monkeypatch.setattr(traces, "BLOCK_BYTES", 1024)
    text = _blocked_text().replace("\n", line_end)
    path = tmp_path / "blocks.csv"
    data = b"\xef\xbb\xbf" + text.encode()
    path.write_bytes(gzip.compress(data) if zipped else data)
    reference = np.loadtxt(text.splitlines(), delimiter=",", skiprows=1)
    used = []
    real = traces._blocked_pieces
    monkeypatch.setattr(traces, "_blocked_pieces", lambda *a: used.append(1) or real(*a))
    trace = read_trace(path)
    assert used == [1]
    for i, values in enumerate(trace.values()):
        np.testing.assert_array_equal(values, reference[:, i])
        assert values.flags.writeable and values.flags.c_contiguous and values.size == len(reference)


@pytest.mark.parametrize("reader", ["pyarrow"], indirect=True)
def test_the_blocked_reader_hands_a_bad_later_block_to_numpy(tmp_path, reader, monkeypatch):
    """A word in the last of many blocks: numpy's message names its rows (a later block's failure
    is not lost behind the blocks in flight). Bare CR line ends: read by the other readers."""
    monkeypatch.setattr(traces, "BLOCK_BYTES", 1024)
    text = _blocked_text()
    path = tmp_path / "bad.csv"
    path.write_text(text + "\n1e9,abc,0\n")
    with pytest.raises(RotorcueError, match="rows 2-.*'abc'"):
        read_trace(path)
    path.write_bytes(text.replace("\n", "\r").encode())
    reference = np.loadtxt(text.splitlines(), delimiter=",", skiprows=1)
    np.testing.assert_array_equal(read_trace(path)["specific_force_z"], reference[:, 2])


@pytest.mark.parametrize("reader", ["pyarrow"], indirect=True)
def test_the_blocked_reader_holds_the_numbers_once(tmp_path, reader, monkeypatch):
    """The peak is the arrays plus a few blocks, not two copies of the numbers. numpy and Python
    report their allocations to tracemalloc (pyarrow's parsed blocks are outside it): 40,000 rows
    x 4 columns are 1.28 MB of arrays, allocated once by the first block's estimate of the rows
    (2 % over for lines of one length); 16 kB blocks, four in flight, add about 0.1 MB of text. So the
    traced peak stays under 1.2x the arrays, where a join of per-block pieces would need 2x for
    each column it joins on top of the pieces."""
    monkeypatch.setattr(traces, "BLOCK_BYTES", 1 << 14)
    rows = 40_000
    path = tmp_path / "big.csv"
    t = 1e4 + np.arange(rows) / 100.0  # lines of about one length: the estimate of the rows is close
    write_trace(path, {"t": t, **{f"x{i}": np.sin(1 + np.arange(rows) * i) for i in range(3)}})
    small = tmp_path / "small.csv"
    write_trace(small, {"t": np.arange(3.0), **{f"x{i}": np.zeros(3) for i in range(3)}})
    read_trace(small)  # libraries imported and their first-use state set up before tracing
    tracemalloc.start()
    try:
        trace = read_trace(path)
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    arrays = sum(values.nbytes for values in trace.values())
    assert arrays == rows * 4 * 8
    assert peak < 1.2 * arrays, (peak, arrays)


@pytest.mark.parametrize("reader", ["pyarrow", "numpy"], indirect=True)
def test_a_trace_too_large_for_its_reader_is_refused_before_reading(tmp_path, reader, monkeypatch):
    """1,000 rows x 3 columns (under 64 kB: counted exactly) are 24,000 bytes of numbers. With
    80 kB available (half, 40 kB, to spare), pyarrow's blocks need 1.35 x 24 kB = 32.4 kB and read
    it; numpy's chunks need 2.1 x 24 kB = 50.4 kB: refused, naming the estimate and the reader.
    Where pyarrow refuses the text (a word in the last row), numpy's estimate is checked before
    numpy reads it."""
    from rotorcue import budget

    monkeypatch.setattr(budget, "available_memory", lambda: 80_000)
    path = tmp_path / "t.csv"
    write_trace(path, {"t": np.arange(1000.0), "specific_force_x": np.ones(1000), "specific_force_z": np.zeros(1000)})
    message = r"needs about 50.4 kB .*about 2.4e\+04 bytes of numbers .* x 2.1 at the peak of numpy reading"
    if reader == "pyarrow":
        assert read_trace(path)["t"].size == 1000
        path.write_text(path.read_text() + "1000,abc,0\n")  # 1001 rows: 24,024 bytes
        message = message.replace("50.4", "50.5")
    with pytest.raises(budget.TooLarge, match=message):
        read_trace(path)


def test_a_header_row_beyond_its_bound_is_refused(tmp_path, monkeypatch):
    """The header is read before the trace's size is checked, so its own length is bounded: a
    first line of 50 characters with the bound at 40 is refused by name; at 60 it is read."""
    path = tmp_path / "wide.csv"
    names = ["t"] + [f"c{i:02d}" for i in range(12)]  # 1 + 12 x 4 = 49 characters, then the line end
    path.write_text(",".join(names) + "\n" + ",".join("0" for _ in names) + "\n")
    monkeypatch.setattr(traces, "LINE_CHARS", 40)
    with pytest.raises(RotorcueError, match="header row is longer than 40 characters"):
        read_trace(path)
    monkeypatch.setattr(traces, "LINE_CHARS", 60)
    assert list(read_trace(path)) == names


@pytest.mark.parametrize("reader", ["pyarrow"], indirect=True)
def test_a_line_longer_than_the_bound_goes_to_numpy(tmp_path, reader, monkeypatch):
    """A row longer than LINE_CHARS is not carried from block to block (it would be copied again
    with each one): with the bound at 200 characters and 64-byte blocks, rows of 40 values of
    8 characters (359 with the commas) send the file to numpy's reader, which reads the same
    numbers."""
    monkeypatch.setattr(traces, "LINE_CHARS", 200)
    monkeypatch.setattr(traces, "BLOCK_BYTES", 64)
    names = ["t"] + [f"c{i}" for i in range(39)]  # 1 + 10 x 3 + 29 x 4 = 147 characters with commas
    rows = np.round(np.random.default_rng(2).uniform(1, 9, size=(5, 40)), 6)
    path = tmp_path / "long.csv"
    path.write_text(",".join(names) + "\n" + "\n".join(",".join(f"{v:.6f}" for v in row) for row in rows) + "\n")
    used = []
    real = traces._numpy_pieces
    monkeypatch.setattr(traces, "_numpy_pieces", lambda *a: used.append(1) or real(*a))
    trace = read_trace(path)
    assert used == [1]
    np.testing.assert_array_equal(np.column_stack(list(trace.values())), rows)
