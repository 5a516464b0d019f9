"""The full ten-test time-domain OMCT (6 input runs x 12 frequencies) against python-control.

The engine runs every test; python-control's input_output_response of the same nonlinear
interconnection is stiffness-bound (1 ms limiter tracking) at a near-constant cost per
simulated second, so it runs the shortest records and the 72-run total is extrapolated by
simulated time (said so in the output). Also times the whole `rotorcue omct` CLI call.
Run: python benchmarks/bench_omct.py
"""

import subprocess
import sys
import time

import control as ct
import numpy as np

from rotorcue.cueing.parameters import load_washout
from rotorcue.cueing.washout import INPUTS, build_washout
from rotorcue.omct.definitions import load_signal_table, record, time_inputs
from rotorcue.omct.run import run_omct
from rotorcue.vocabulary import AXES


def main():
    washout, table = load_washout(), load_signal_table()
    run_omct(washout, method="time", table=table)  # warm caches (filter discretisations)
    start = time.perf_counter()
    run_omct(washout, method="time", table=table)
    fast = time.perf_counter() - start
    simulated = sum(record(w, table)[0][-1] for w in table.frequencies) * len(AXES)

    system = build_washout(washout)
    elapsed, covered = 0.0, 0.0
    for k in (10, 11):
        omega = table.frequencies[k]
        t, _ = record(omega, table)
        for axis in ("surge", "pitch"):
            inputs, _ = time_inputs(axis, table.amplitude(axis, k), omega, t, washout.gravity)
            u = np.array(
                [inputs.get(n, np.full_like(t, -washout.gravity if n == "specific_force_z" else 0.0)) for n in INPUTS]
            )
            begin = time.perf_counter()
            ct.input_output_response(
                system, t, u, solve_ivp_method="RK45", solve_ivp_kwargs={"rtol": 1e-6, "atol": 1e-9}
            )
            elapsed += time.perf_counter() - begin
            covered += t[-1]
    slow = elapsed * simulated / covered

    begin = time.perf_counter()
    subprocess.run(
        [sys.executable, "-m", "rotorcue.cli", "omct", "--method", "time", "--json"], check=True, capture_output=True
    )
    cli = time.perf_counter() - begin
    print(f"engine, ten-test time-domain OMCT (72 runs, {simulated:.0f} s simulated): {fast:.3f} s")
    print(f"python-control input_output_response: {slow:.0f} s (extrapolated from {covered:.0f} s simulated)")
    print(f"ratio {slow / fast:.0f}")
    print(f"whole CLI call `rotorcue omct --method time --json`: {cli:.2f} s")


if __name__ == "__main__":
    main()
