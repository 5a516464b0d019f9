"""The analytic OMCT's linear responses: closed form (rotorcue.cueing.linear) against the
python-control interconnection (the reference), and the whole analytic ten-test OMCT.

Both response methods run in this process on the same settings and frequency grid (the 253-point
grid run_omct uses); the ratio is printed. Then the analytic ten-test OMCT per setting: one
setting with rows (run_omct), vectorised over settings (analytic_batch, with and without the
stroke prediction), and a 10,000-setting sweep on the machine's cores (analytic_sweep), each as
a ratio to the interconnection path (the interconnection's three variants on the grid, which
the analytic OMCT of one setting needed before the closed form).
Run: python benchmarks/bench_analytic.py
"""

import time

import numpy as np

from rotorcue.cueing.hexapod import load_geometry
from rotorcue.cueing.parameters import load_washout
from rotorcue.omct.analytic import interconnection_responses, responses_at
from rotorcue.omct.definitions import load_signal_table
from rotorcue.omct.run import analytic_batch, run_omct
from rotorcue.omct.sweep import analytic_sweep


def timed(call, repeat):
    call()
    start = time.perf_counter()
    for _ in range(repeat):
        call()
    return (time.perf_counter() - start) / repeat


def main():
    washout = load_washout("srs_reference")
    table = load_signal_table()
    grid = np.union1d(
        np.logspace(np.log10(table.frequencies[0]), np.log10(table.frequencies[-1]), 241), table.frequencies
    )
    slow = timed(lambda: interconnection_responses(washout, grid), 3)
    fast = timed(lambda: responses_at(washout, grid), 50)
    omct = timed(lambda: run_omct(washout, method="analytic", table=table), 10)
    print(
        f"linear responses, 3 variants x {grid.size} frequencies: interconnection {slow * 1e3:.0f} ms, "
        f"closed form {fast * 1e3:.2f} ms, ratio {slow / fast:.0f}"
    )
    print(
        f"analytic ten-test OMCT (describing function, stroke prediction, phase guide): {omct * 1e3:.1f} ms "
        f"per setting with rows, ratio {slow / omct:.0f} to the interconnection path"
    )
    rng = np.random.default_rng(0)
    settings = [
        washout.with_overrides(
            {
                "surge.omega_n": rng.uniform(0.2, 2.0),
                "surge.omega_lp": rng.uniform(0.5, 4.0),
                "pitch.omega_n": rng.uniform(0.2, 2.0),
                "heave.omega_n": rng.uniform(0.2, 2.0),
            }
        )
        for _ in range(10_000)
    ]
    batch = timed(lambda: analytic_batch(settings[:1024], table=table), 2) / 1024
    stroke = timed(lambda: analytic_batch(settings[:256], table=table, geometry=load_geometry()), 2) / 256
    start = time.perf_counter()
    result = analytic_sweep(settings, table=table, progress=False)
    sweep = time.perf_counter() - start
    assert result["gain"].shape == (10_000, 10, 12)
    print(
        f"vectorised over settings (one process): {batch * 1e3:.2f} ms per setting (ratio {slow / batch:.0f}); "
        f"with the stroke prediction {stroke * 1e3:.2f} ms"
    )
    print(f"10,000 settings on {__import__('os').cpu_count()} cores (analytic_sweep): {sweep:.1f} s")


if __name__ == "__main__":
    main()
