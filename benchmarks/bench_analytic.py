"""The analytic OMCT's linear responses: closed form (rotorcue.cueing.linear) against the
python-control interconnection (the reference), and the whole analytic ten-test OMCT.

Both response methods run in this process on the same settings and frequency grid (the 253-point
grid run_omct uses); the ratio is printed. Then the analytic ten-test OMCT per setting: one
setting with rows (run_omct), vectorised over settings (analytic_batch, with and without the
stroke prediction), and a 10,000-setting sweep on the machine's cores (analytic_sweep), each as
a ratio to the interconnection path (the interconnection's three variants on the grid, which
the analytic OMCT of one setting needed before the closed form). Last, the batch against its
arithmetic floor (:func:`floor`: the block transfer functions at the 12 frequencies, the ten
tests' products and sums, the describing function, in bare numpy; :func:`guide_floor` with the
branch rule's coarse curve), both timed by CPU time (``time.process_time``, best of several:
this machine's wall clock varies by 2x between runs), for the sweep above (four settings varied:
the batch evaluates the drives they do not reach once) and for settings drawn on every axis
(:func:`every_axis_settings`: every drive of every setting evaluated).
Run: python benchmarks/bench_analytic.py
"""

import time

import numpy as np

from rotorcue.cueing.hexapod import load_geometry
from rotorcue.cueing.parameters import TILT_AXES, load_washout
from rotorcue.omct.analytic import interconnection_responses, responses_at
from rotorcue.omct.definitions import load_signal_table
from rotorcue.omct.run import analytic_batch, run_omct
from rotorcue.omct.sweep import analytic_sweep
from rotorcue.vocabulary import AXES


def floor(batch, omega, gravity=9.81):
    """What the arithmetic of the analytic OMCT needs, in bare numpy: the six high-passes and two
    tilt low-passes at the 12 frequencies, the ten tests' products and sums, the rate limiter's
    describing function (its partly limited branch's closed form aside), gains and phases."""
    w = omega[None, :]
    tests, k, lp = _tests(batch, w, gravity)
    tilt = np.abs(k["surge"] * lp["surge"]) / gravity
    rho = np.minimum(batch.rate_limit / (w * tilt + 1e-12), 1.0)
    df = 4 * rho / np.pi * np.exp(-1j * (np.pi / 2 - np.arcsin(np.minimum(rho * np.pi / 2, 1.0))))
    return [np.abs(t * df) for t in tests], [np.degrees(np.angle(t)) for t in tests]


def guide_floor(batch, omega, gravity=9.81):
    """:func:`floor` and the least the branch rule adds to it on the coarse curve the batch reads
    its branches on (the 12 frequencies and four steps between each two, rotorcue.phase rule 1 and
    2): the ten tests' linear responses there, their angles unwrapped (``rotorcue.phase.unwrap``:
    numpy's unwrap to the bit, half its time), each curve anchored at its largest gain and each
    phase put on its branch (no refinement, no check of the anchor)."""
    from rotorcue.omct.core import _coarse_grid
    from rotorcue.phase import unwrap

    gains, phases = floor(batch, omega, gravity)
    coarse = _coarse_grid(omega.tobytes())[1]
    at = np.searchsorted(coarse, omega)
    curves, _, _ = _tests(batch, coarse[None, :], gravity)
    for t, curve in enumerate(curves):
        continuous = np.degrees(unwrap(np.angle(curve)))
        anchor = np.take_along_axis(continuous, np.argmax(np.abs(curve), axis=-1)[:, None], axis=-1)
        guide = (continuous - 360.0 * np.ceil((anchor - 180.0) / 360.0))[:, at]
        phases[t] += 360.0 * np.round((guide - phases[t]) / 360.0)
    return gains, phases


def _tests(batch, w, gravity):
    """The ten tests' linear responses at the frequencies ``w`` (shape (1, F)) written out by hand
    for the packaged wiring, with the gains and tilt low-passes they use."""
    hp = {}
    for axis in AXES:
        a = batch.axes[axis]
        hp[axis] = -(w**2) / ((a["omega_n"] ** 2 - w**2) + 1j * (2 * a["zeta"] * a["omega_n"]) * w)
    lp = {}
    for axis in TILT_AXES:
        a = batch.axes[axis]
        lp[axis] = a["omega_lp"] ** 2 / ((a["omega_lp"] ** 2 - w**2) + 1j * 2 * a["zeta_lp"] * a["omega_lp"] * w)
    k = {axis: batch.axes[axis]["gain"] for axis in hp}
    tests = [
        k["pitch"] * hp["pitch"],
        k["pitch"] * hp["pitch"] * gravity / w**2 + k["surge"] * lp["surge"],
        k["roll"] * hp["roll"],
        k["roll"] * hp["roll"] * gravity / w**2 + k["sway"] * lp["sway"],
        k["yaw"] * hp["yaw"],
        k["surge"] * (hp["surge"] + (1 - hp["surge"]) * lp["surge"]),
        k["surge"] * lp["surge"] / gravity,
        k["sway"] * (hp["sway"] + (1 - hp["sway"]) * lp["sway"]),
        k["sway"] * lp["sway"] / gravity,
        k["heave"] * hp["heave"],
    ]
    return tests, k, lp


def every_axis_settings(count, seed=0):
    """Settings drawn on every axis (gain, natural frequency, damping, a first-order break on half
    of them, the tilt low-passes), alternately in each wiring: no two share any drive's axes, so
    the batch evaluates every drive of every setting (its cut to distinct settings finds none)."""
    rng = np.random.default_rng(seed)
    settings = []
    for k in range(count):
        overrides = {"structure": ("reid-nahon", "uncompensated")[k % 2]}
        for axis in AXES:
            overrides.update(
                {
                    f"{axis}.gain": rng.uniform(0.1, 1.0),
                    f"{axis}.omega_n": rng.uniform(0.1, 4.0),
                    f"{axis}.zeta": rng.uniform(0.3, 1.5),
                    f"{axis}.omega_b": rng.choice([0.0, rng.uniform(0.05, 1.0)]),
                }
            )
        for axis in TILT_AXES:
            overrides.update({f"{axis}.omega_lp": rng.uniform(0.3, 5.0), f"{axis}.zeta_lp": rng.uniform(0.5, 1.5)})
        settings.append(load_washout("srs_reference").with_overrides(overrides))
    return settings


def cpu_timed(call, repeat):
    """Best CPU time of ``repeat`` calls (s)."""
    best = float("inf")
    for _ in range(repeat):
        start = time.process_time()
        call()
        best = min(best, time.process_time() - start)
    return best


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
    assert result.gain.shape == (10_000, 10, 12)
    print(
        f"vectorised over settings (one process): {batch * 1e3:.2f} ms per setting (ratio {slow / batch:.0f}); "
        f"with the stroke prediction {stroke * 1e3:.2f} ms"
    )
    print(f"10,000 settings on {__import__('os').cpu_count()} cores (analytic_sweep): {sweep:.1f} s")
    from rotorcue.cueing.linear import WashoutBatch

    big = WashoutBatch(settings)
    bare = cpu_timed(lambda: floor(big, table.frequencies), 5) / len(settings)
    guided = cpu_timed(lambda: guide_floor(big, table.frequencies), 5) / len(settings)
    many = cpu_timed(lambda: analytic_batch(settings, table=table), 3) / len(settings)
    one = cpu_timed(lambda: analytic_batch(settings[:1], table=table), 20)
    print(
        f"against the floor (CPU time): bare numpy {bare * 1e6:.1f} us per setting, {guided * 1e6:.1f} us with the "
        f"branch rule's coarse curve; analytic_batch of 10,000 {many * 1e6:.0f} us per setting, {many / bare:.0f}x "
        f"the floor, {many / guided:.1f}x the floor with the curve; one setting {one * 1e3:.2f} ms "
        f"({one / 1e-3:.1f}x the 1 ms goal)"
    )
    apart = every_axis_settings(10_000)
    wide = WashoutBatch(apart)
    bare = cpu_timed(lambda: floor(wide, table.frequencies), 5) / len(apart)
    guided = cpu_timed(lambda: guide_floor(wide, table.frequencies), 5) / len(apart)
    many = cpu_timed(lambda: analytic_batch(apart, table=table), 3) / len(apart)
    print(
        f"10,000 settings drawn on every axis, both wirings (none alike): bare numpy {bare * 1e6:.1f} us per setting, "
        f"{guided * 1e6:.1f} us with the curve; analytic_batch {many * 1e6:.0f} us, {many / bare:.0f}x the floor, "
        f"{many / guided:.1f}x the floor with the curve"
    )


if __name__ == "__main__":
    main()
