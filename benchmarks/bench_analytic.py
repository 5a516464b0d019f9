"""The analytic OMCT's linear responses: closed form (rotorcue.cueing.linear) against the
python-control interconnection (the reference), and the whole analytic ten-test OMCT.

Both response methods run in this process on the same settings and frequency grid (the 253-point
grid run_omct uses); the ratio is printed. Run: python benchmarks/bench_analytic.py
"""
import time

import numpy as np

from rotorcue.cueing.parameters import load_washout
from rotorcue.omct.analytic import interconnection_responses, responses_at
from rotorcue.omct.definitions import load_signal_table
from rotorcue.omct.run import run_omct


def timed(call, repeat):
    call()
    start = time.perf_counter()
    for _ in range(repeat):
        call()
    return (time.perf_counter() - start) / repeat


def main():
    washout = load_washout("srs_reference")
    table = load_signal_table()
    grid = np.union1d(np.logspace(np.log10(table.frequencies[0]), np.log10(table.frequencies[-1]), 241),
                      table.frequencies)
    slow = timed(lambda: interconnection_responses(washout, grid), 3)
    fast = timed(lambda: responses_at(washout, grid), 50)
    omct = timed(lambda: run_omct(washout, method="analytic", table=table), 10)
    print(f"linear responses, 3 variants x {grid.size} frequencies: interconnection {slow * 1e3:.0f} ms, "
          f"closed form {fast * 1e3:.2f} ms, ratio {slow / fast:.0f}")
    print(f"analytic ten-test OMCT (describing function, stroke prediction, phase guide): {omct * 1e3:.0f} ms "
          "per setting")


if __name__ == "__main__":
    main()
