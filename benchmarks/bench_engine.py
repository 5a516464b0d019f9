"""Engine vs python-control: the 12-frequency OMCT surge run (test 6 input, eq. 4-1/4-2 lengths).

Both simulate the same nonlinear washout (rate limiter active), 100 Hz input. python-control's
input_output_response is stiffness-bound by the limiter's 1 ms tracking constant, so its cost
per simulated second is nearly constant: it runs the shortest records in full and the total is
extrapolated by simulated time (printed as such). Run: python benchmarks/bench_engine.py [--full]
"""

import sys
import time

import control as ct
import numpy as np

from rotorcue.cueing.engine import WashoutEngine
from rotorcue.cueing.parameters import load_washout
from rotorcue.cueing.washout import INPUTS, build_washout
from rotorcue.signals import record_length

OMEGA = [0.1, 0.158, 0.251, 0.398, 0.631, 1.0, 1.585, 2.512, 3.981, 6.31, 10.0, 15.849]
DT = 0.01


def surge_input(omega):
    duration, _ = record_length(omega)
    t = np.arange(0, duration, DT)
    return t, np.sin(omega * t)


def _slow_run(system, records, sampled, gravity, **kwargs):
    """python-control time over the sampled records and the simulated seconds they cover."""
    elapsed, covered = 0.0, 0.0
    for omega in sampled:
        t, f_x = records[OMEGA.index(omega)]
        u = np.zeros((len(INPUTS), len(t)))
        u[INPUTS.index("specific_force_x")] = f_x
        u[INPUTS.index("specific_force_z")] = -gravity
        start = time.perf_counter()
        ct.input_output_response(system, t, u, **kwargs)
        elapsed += time.perf_counter() - start
        covered += t[-1]
    return elapsed, covered


def main(full=False):
    params = load_washout()
    engine = WashoutEngine(params, DT)
    records = [surge_input(w) for w in OMEGA]
    simulated = sum(t[-1] for t, _f in records)
    start = time.perf_counter()
    for _t, f_x in records:
        engine.run({"specific_force_x": f_x})
    fast = time.perf_counter() - start

    sampled = OMEGA if full else OMEGA[-3:]
    how = "measured" if full else "extrapolated by simulated time from the 3 shortest records"
    print(f"engine, 12 frequencies ({simulated:.0f} s simulated at {1 / DT:.0f} Hz): {fast:.4f} s")
    # Same nonlinear interconnection, tight tolerances (the reference the tests use).
    elapsed, covered = _slow_run(
        build_washout(params),
        records,
        sampled,
        params.gravity,
        solve_ivp_method="RK45",
        solve_ivp_kwargs={"rtol": 1e-6, "atol": 1e-9},
    )
    slow = elapsed * simulated / covered
    print(f"python-control input_output_response, tight tolerances: {slow:.1f} s ({how})")
    print(f"ratio {slow / fast:.0f}")
    # A conservative baseline: the limiter replaced by a pass-through (no stiffness) and
    # python-control's default solver tolerances; this is the cheapest python-control can be.
    passthrough = ct.nlsys(
        None,
        lambda t, x, u, p: u,
        inputs=["tilt_pitch_command", "tilt_roll_command"],
        outputs=["tilt_pitch", "tilt_roll"],
        name="tilt_rate_limiter",
    )
    cheap, _ = _slow_run(
        build_washout(params, blocks={"tilt_rate_limiter": passthrough}), records, OMEGA, params.gravity
    )
    print(f"python-control, limiter bypassed, default tolerances: {cheap:.1f} s (measured, all 12)")
    print(f"conservative ratio {cheap / fast:.0f}")


if __name__ == "__main__":
    main(full="--full" in sys.argv)
