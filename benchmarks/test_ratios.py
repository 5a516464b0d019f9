"""The speed goals of issue #26 as pytest-benchmark benchmarks with history: each times a
rotorcue path and, in the same process, its floor (what the arithmetic needs) or its peer (the
well-kept library's way), and records and prints the ratio. Not part of the test suite (not timed
tests): run them with

    pip install ".[bench]" && pytest benchmarks -o addopts="" -s --benchmark-autosave

Each run is saved under ``.benchmarks/`` (the machine's history; ``--benchmark-compare`` shows
the last run beside this one, ``pytest-benchmark compare`` lists them all); the ratio is in each
benchmark's ``extra_info``. The scripts ``benchmarks/bench_*.py`` print the longer stories.
"""

import subprocess
import sys
import time

import numpy as np
import pytest

from rotorcue.cueing.parameters import load_washout
from rotorcue.omct.definitions import load_signal_table


def best(call, repeat=5, clock=time.perf_counter):
    """The best time of ``repeat`` calls (s)."""
    times = []
    for _ in range(repeat):
        start = clock()
        call()
        times.append(clock() - start)
    return min(times)


def record(benchmark, name, floor_s, goal=None):
    """The benchmark's ratio to its floor or peer, kept in its history and printed."""
    ratio = benchmark.stats.stats.min / floor_s
    benchmark.extra_info.update({"floor": name, "floor_s": floor_s, "ratio": ratio, "goal": goal})
    print(f"\n{benchmark.name}: {ratio:.2f}x {name}" + (f" (goal {goal}x)" if goal else ""))


@pytest.fixture(scope="module")
def settings():
    washout = load_washout("srs_reference")
    rng = np.random.default_rng(0)
    keys = ("surge.omega_n", "surge.omega_lp", "pitch.omega_n", "heave.omega_n")
    low, high = np.array([0.2, 0.5, 0.2, 0.2]), np.array([2.0, 4.0, 2.0, 2.0])
    return [washout.with_overrides(dict(zip(keys, map(float, v)))) for v in rng.uniform(low, high, (2048, 4))]


def test_analytic_batch_against_its_numpy_floor(benchmark, settings):
    """Goal: within 5x the bare-numpy arithmetic (bench_analytic.floor) per setting."""
    sys.path.insert(0, str(__import__("pathlib").Path(__file__).parent))
    from bench_analytic import floor

    from rotorcue.cueing.linear import WashoutBatch
    from rotorcue.omct.run import analytic_batch

    table = load_signal_table()
    batch = WashoutBatch(settings)
    bare = best(lambda: floor(batch, table.frequencies), clock=time.process_time)
    benchmark.pedantic(analytic_batch, args=(settings,), kwargs={"table": table}, rounds=3, warmup_rounds=1)
    record(benchmark, "bare numpy", bare, goal=5)


def test_analytic_batch_against_its_floor_with_the_branch_rule(benchmark, settings):
    """The same batch against the bare-numpy arithmetic with the least the branch rule adds
    (bench_analytic.guide_floor: the coarse curve's responses, angles, unwrap and anchor), which
    alone is several of the plain floor's 5x: how close the batch is to what its rule needs."""
    sys.path.insert(0, str(__import__("pathlib").Path(__file__).parent))
    from bench_analytic import guide_floor

    from rotorcue.cueing.linear import WashoutBatch
    from rotorcue.omct.run import analytic_batch

    table = load_signal_table()
    batch = WashoutBatch(settings)
    bare = best(lambda: guide_floor(batch, table.frequencies), clock=time.process_time)
    benchmark.pedantic(analytic_batch, args=(settings,), kwargs={"table": table}, rounds=3, warmup_rounds=1)
    record(benchmark, "bare numpy with the branch rule's coarse curve", bare)


def test_analytic_batch_of_settings_apart_on_every_axis_against_its_numpy_floor(benchmark):
    """The first goal where no two settings share a drive's axes (bench_analytic.every_axis_settings,
    both wirings): every drive of every setting evaluated, against the same floor."""
    sys.path.insert(0, str(__import__("pathlib").Path(__file__).parent))
    from bench_analytic import every_axis_settings, floor

    from rotorcue.cueing.linear import WashoutBatch
    from rotorcue.omct.run import analytic_batch

    table = load_signal_table()
    apart = every_axis_settings(2048)
    batch = WashoutBatch(apart)
    bare = best(lambda: floor(batch, table.frequencies), clock=time.process_time)
    benchmark.pedantic(analytic_batch, args=(apart,), kwargs={"table": table}, rounds=3, warmup_rounds=1)
    record(benchmark, "bare numpy", bare, goal=5)


def test_analytic_one_setting_against_one_millisecond(benchmark, settings):
    """Goal: one setting's analytic ten-test OMCT within 1 ms."""
    from rotorcue.omct.run import analytic_batch

    table = load_signal_table()
    benchmark.pedantic(analytic_batch, args=(settings[:1],), kwargs={"table": table}, rounds=20, warmup_rounds=2)
    record(benchmark, "1 ms", 1e-3, goal=1)


def test_analytic_sweep_on_kept_workers_against_one_process(benchmark, settings):
    """Two workers kept between calls (the warm-up call starts them) against the same sweep in
    this process: below 1 the workers pay (ideal 0.5 on two idle cores)."""
    from rotorcue.omct.sweep import analytic_sweep
    from rotorcue.workers import close_kept_pools

    many = settings * 5  # 10,240 settings
    serial = best(lambda: analytic_sweep(many, workers=1, progress=False), repeat=3)
    try:
        benchmark.pedantic(
            analytic_sweep, args=(many,), kwargs={"workers": 2, "progress": False}, rounds=3, warmup_rounds=1
        )
    finally:
        close_kept_pools()
    record(benchmark, "one process", serial)


def test_time_domain_omct_against_its_lfilter_floor(benchmark):
    """Goal: the ten-test time-domain OMCT within 8x the same lfilter calls made bare (recorded
    from a run: every filter, every record, nothing else)."""
    import scipy.signal

    from rotorcue.omct.run import run_omct

    washout, table = load_washout(), load_signal_table()
    calls, real = [], scipy.signal.lfilter

    def recording(b, a, x, axis=-1, zi=None):
        calls.append((np.array(b), np.array(a), np.array(x), zi if zi is None else np.array(zi)))
        return real(b, a, x, axis=axis, zi=zi)

    scipy.signal.lfilter = recording
    try:
        run_omct(washout, method="time", table=table)
    finally:
        scipy.signal.lfilter = real

    def bare():
        for b, a, x, zi in calls:
            real(b, a, x, axis=-1) if zi is None else real(b, a, x, axis=-1, zi=zi)

    floor_s = best(bare, repeat=3)
    benchmark.pedantic(run_omct, args=(washout,), kwargs={"method": "time", "table": table}, rounds=3, warmup_rounds=1)
    record(benchmark, f"bare lfilter ({len(calls)} calls)", floor_s, goal=8)


def test_trace_reading_against_pandas(benchmark, tmp_path):
    """Goal: reading a trace CSV at least as fast as pandas' C reader of the same file (the
    goal's other half, the peak within 1.3x the arrays, needs a fresh process per reading:
    ``bench_traces.py``)."""
    pandas = pytest.importorskip("pandas")
    from rotorcue.traces import read_trace, write_trace

    rows = 300_000
    rng = np.random.default_rng(0)
    path = tmp_path / "trace.csv"
    write_trace(path, {"t": np.arange(rows) / 100.0, **{f"c{i}": rng.normal(size=rows) for i in range(6)}})
    peer = best(lambda: pandas.read_csv(path))
    benchmark.pedantic(read_trace, args=(path,), kwargs={"progress": False}, rounds=5, warmup_rounds=1)
    record(benchmark, "pandas.read_csv", peer, goal=1)


def test_trace_reading_peak_against_the_numbers(benchmark, tmp_path):
    """Goal: a peak within 1.3x the numbers read (a fresh process per reading: bench_traces'
    probe; the resident high-water mark after a one-row read, minus the size before). Its time
    is the probe's, the process start included; the ratio kept is the peak's."""
    sys.path.insert(0, str(__import__("pathlib").Path(__file__).parent))
    from bench_traces import probe

    from rotorcue.traces import write_trace

    rows = 300_000
    rng = np.random.default_rng(0)
    path = tmp_path / "trace.csv"
    write_trace(path, {"t": np.arange(rows) / 100.0, **{f"c{i}": rng.normal(size=rows) for i in range(6)}})
    reading = benchmark.pedantic(probe, args=(str(path), ()), rounds=1)
    ratio = reading["peak"] / (rows * 7 * 8)
    benchmark.extra_info.update({"floor": "the numbers' bytes", "ratio": ratio, "goal": 1.3})
    print(f"\n{benchmark.name}: {ratio:.2f}x the numbers ({reading['first'] / (rows * 7 * 8):.2f}x on a first read)")


def test_command_line_start_against_the_import_floor(benchmark):
    """Goal: ``rotorcue omct --tests 6 --method analytic`` within 0.5x the import of numpy,
    scipy, python-control and CasADi (fresh processes)."""
    floor_argv = [sys.executable, "-c", "import numpy, scipy.signal, scipy.optimize, scipy.linalg, control, casadi"]
    cli = [sys.executable, "-c", "import sys; from rotorcue.cli import main; sys.exit(main())"]
    argv = [*cli, "omct", "--tests", "6", "--method", "analytic"]
    floor_s = best(lambda: subprocess.run(floor_argv, check=True, capture_output=True), repeat=3)
    benchmark.pedantic(lambda: subprocess.run(argv, check=True, capture_output=True), rounds=3, warmup_rounds=1)
    record(benchmark, "the library import floor", floor_s, goal=0.5)


def test_explorer_slider_move_against_its_budget(benchmark):
    """Goal (#28): one slider move of the explorer (set, every analytic view, the comparison with
    a pinned setting, the figures filled) within the 100 ms budget, on the 6-DOF pirouette."""
    pytest.importorskip("bokeh")
    sys.path.insert(0, str(__import__("pathlib").Path(__file__).parent))
    from bench_explore import BUDGET_S, prepared, slider_moves

    from rotorcue.explore.state import Explorer
    from rotorcue.heli.helicopter import helicopter
    from rotorcue.mte.flight import fly

    explorer = Explorer(load_washout("srs_reference"), fly(helicopter("lynx-6dof"), "pirouette", seed=1), "pirouette")
    values = [0.6 + 0.05 * k for k in range(5)]
    figures = prepared(explorer)
    benchmark.pedantic(slider_moves, args=(explorer, figures, values), rounds=3, warmup_rounds=1)  # five moves
    record(benchmark, "the 100 ms budget (five moves)", BUDGET_S * len(values), goal=1)


def test_figure_file_against_matplotlibs_own(benchmark, tmp_path):
    """A ten-test Bode figure written by ``plots.save`` against matplotlib's own steps on the same
    figure (``tight_layout``, ``savefig``; its log locators giving a decade beyond each end):
    the same pixels (tests/test_figure_files.py), below 1x by the ticks never made."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from rotorcue import plots
    from rotorcue.omct.run import run_omct

    rows = run_omct(load_washout("srs_reference"), method="analytic")

    def theirs():
        fig = plots.draw_bode_rows(rows)[0, 0].figure
        fig.tight_layout()
        fig.set_layout_engine(None)
        fig.savefig(tmp_path / "theirs.png", dpi=120)
        plt.close(fig)

    peer = best(theirs, repeat=3)
    benchmark.pedantic(lambda: plots.save(plots.draw_bode_rows(rows), tmp_path / "ours.png"), rounds=3, warmup_rounds=1)
    record(benchmark, "matplotlib's own tight_layout and savefig", peer)
