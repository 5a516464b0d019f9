"""Input-amplitude dependence of the OMCT through the tilt rate limiter (reference §4-4,
App. H, Fig. 7 / 4-8), and the tilt-rate limit that reproduces the reference's reading.

The reference reads test 6's gain at 1 rad/s falling from about 0.3 to about 0.05 as the
surge amplitude grows from 0.1 to 2 m/s^2, the dip deepening and moving left, but never
states its rate limit or its washout structure. :func:`amplitude_study` runs both
structures side by side: the ``uncompensated`` washout (K (HP + LP) in the linear limit)
reproduces the reading with the default 3 deg/s, the ``reid-nahon`` one cannot reach it.
"""

import math
from dataclasses import replace
from functools import lru_cache

import numpy as np
from scipy.optimize import brentq, minimize_scalar

from ..cueing.parameters import STRUCTURES
from ..errors import out_of_range
from .analytic import analytic_curve
from .definitions import load_signal_table
from .run import max_amplitude_scale, run_omct

REFERENCE_READING = {"omega_rad_s": 1.0, "amplitudes_m_s2": (0.1, 2.0), "gains": (0.3, 0.05)}


def amplitude_dependence(washout, amplitudes=(0.1, 0.25, 0.5, 1.0, 1.5, 2.0), omega_index=5, table=None):
    """Test 6 gain and phase at one OMCT frequency against input amplitude, both methods.

    Returns
    -------
    list of dict
        ``amplitude_m_s2, method, gain, phase_deg, rate_limited``.
    """
    table = table or load_signal_table()
    rows = []
    for amplitude in amplitudes:
        if not (isinstance(amplitude, (int, float)) and math.isfinite(amplitude) and amplitude > 0):
            raise out_of_range("amplitudes", amplitude, "> 0 m/s^2")
        scale = amplitude / table.translational_amplitude[omega_index]
        limit = max_amplitude_scale(washout, table, ["surge"]) * table.translational_amplitude[omega_index]
        if amplitude > limit:
            raise out_of_range(
                "amplitudes",
                float(amplitude),
                f"<= {math.floor(limit * 1e6) / 1e6:.6f} m/s^2 (the tilt's low-passed specific force stays below 1 g)",
            )
        for row in run_omct(washout, tests=[6], method="both", amplitude_scale=scale, table=table):
            if math.isclose(row["omega_rad_s"], table.frequencies[omega_index]):
                rows.append(
                    {
                        "amplitude_m_s2": float(amplitude),
                        "method": row["method"],
                        "gain": row["gain"],
                        "phase_deg": row["phase_deg"],
                        "rate_limited": row["rate_limited"],
                    }
                )
    return rows


def amplitude_study(washout, amplitudes=(0.1, 0.25, 0.5, 1.0, 1.5, 2.0), structures=STRUCTURES, table=None):
    """:func:`amplitude_dependence` and :func:`matching_rate_limit` for each washout structure.

    Returns
    -------
    rows : list of dict
        ``structure`` plus the :func:`amplitude_dependence` fields.
    matches : dict
        ``{structure: matching_rate_limit result}``.
    """
    from .. import budget

    budget.check(
        "amplitudes",
        f"{len(amplitudes)} amplitudes",
        seconds=len(amplitudes) * len(structures) / 2 * budget.AMPLITUDE_SECONDS,
        how=f"{len(amplitudes)} amplitudes x {budget.AMPLITUDE_SECONDS:g} s",
        valid="fewer amplitudes",
    )
    rows, matches = [], {}
    for structure in structures:
        setting = washout.with_overrides({"structure": structure})
        rows += [{"structure": structure, **r} for r in amplitude_dependence(setting, amplitudes, table=table)]
        matches[structure] = matching_rate_limit(setting)
    return rows, matches


def test6_gain(washout, amplitude, omega=1.0):
    """Analytic (describing-function) gain of test 6 at one frequency and amplitude."""
    return float(abs(analytic_curve(washout, _test6(), [omega], [amplitude])[0]))


@lru_cache(maxsize=1)
def _test6():
    return load_signal_table().tests[6]


def matching_rate_limit(
    washout, target_gain=REFERENCE_READING["gains"][1], amplitude=REFERENCE_READING["amplitudes_m_s2"][1], omega=1.0
):
    """The tilt rate limit that brings test 6 closest to ``target_gain`` at ``amplitude``.

    The limit only changes the describing function, a function of rho = R / (a omega)
    alone, so the gain at one frequency has a floor over all limits; the search reports
    whether the target is reachable at all.

    Returns
    -------
    dict
        ``rate_limit_deg_s`` (best), ``crossings_deg_s`` (every limit at which the gain equals
        the target: the gain is not monotone in the limit), ``gain`` (reached at the best),
        ``target_gain``, ``reachable``.
    """

    def gain(log_limit):
        limited = replace(washout, rate_limit=math.radians(10.0**log_limit))
        return test6_gain(limited, amplitude, omega)

    # The gap is flat (no limiting) above ~a omega and oscillates below: grid, then refine.
    grid = np.linspace(-1.0, 1.5, 251)
    gaps = np.array([gain(x) - target_gain for x in grid])
    start = grid[int(np.argmin(np.abs(gaps)))]
    best = minimize_scalar(
        lambda x: abs(gain(x) - target_gain),
        bounds=(start - 0.01, start + 0.01),
        method="bounded",
        options={"xatol": 1e-7},
    )
    reached = gain(best.x)
    # Every limit where the gain crosses the target (the curve is not monotone in the limit).
    crossings = [
        float(10.0 ** brentq(lambda x: gain(x) - target_gain, grid[k], grid[k + 1], xtol=1e-9))
        for k in np.flatnonzero(np.sign(gaps[:-1]) * np.sign(gaps[1:]) < 0)
    ]
    return {
        "rate_limit_deg_s": float(10.0**best.x),
        "crossings_deg_s": crossings,
        "gain": float(reached),
        "target_gain": target_gain,
        "amplitude_m_s2": amplitude,
        "omega_rad_s": omega,
        "reachable": bool(abs(reached - target_gain) < 1e-3),
    }


def constant_spectrum_sweep(washout, tests, amplitudes, method="both", table=None):
    """The OMCT driven at one constant input amplitude at every frequency (reference §4-4-1 and
    App. H: "the input spectrum was varied from 0.1 to 2.0 m/s^2 on the heave and surge input
    channels and from 0.5 to 10 deg/s^2 on the pitch input channel"), for tests whose inputs are
    all translational (amplitudes in m/s^2) or all rotational (deg/s^2).

    A constant pitch acceleration A tilts the cab by A / omega^2 (1000 deg at 10 deg/s^2 and
    0.1 rad/s), so the rotational amplitudes are bounded by the tilt channel's 1 g, as every
    OMCT amplitude is: a larger one is refused with the bound named.

    Returns
    -------
    rows : list of dict
        :func:`rotorcue.omct.run.run_omct` rows with ``value``, the amplitude in its unit
        (m/s^2 or deg/s^2), ready for :func:`rotorcue.plots.draw_sweep`.
    limit : float
        The largest amplitude the tilt channel allows for these tests (same unit).
    """
    from ..vocabulary import ROTATIONAL_AXES

    table = table or load_signal_table()
    unknown = [n for n in tests if isinstance(n, bool) or n not in table.tests]
    if unknown or not tests:
        raise out_of_range("tests", list(tests), f"one or more of the tests {sorted(table.tests)}")
    inputs = {table.tests[n].input for n in tests}
    kinds = {axis in ROTATIONAL_AXES for axis in inputs}
    if len(kinds) != 1:
        raise out_of_range("tests", list(tests), "tests whose inputs are all rotational or all translational")
    rotational = kinds.pop()
    unit = "deg/s^2" if rotational else "m/s^2"
    ones = np.ones_like(table.frequencies, dtype=float)
    unit_table = replace(table, rotational_amplitude=np.radians(ones), translational_amplitude=ones)
    limit = max_amplitude_scale(washout, unit_table, inputs)
    rows = []
    for amplitude in amplitudes:
        if isinstance(amplitude, bool) or not (
            isinstance(amplitude, (int, float)) and math.isfinite(amplitude) and amplitude > 0
        ):
            raise out_of_range("amplitudes", amplitude, f"a finite number > 0 {unit}")
        if amplitude > limit:
            raise out_of_range(
                "amplitudes",
                float(amplitude),
                f"<= {math.floor(limit * 1e6) / 1e6:.6f} {unit} (the tilt's low-passed specific force stays below 1 g)",
            )
        run = run_omct(washout, tests=list(tests), method=method, amplitude_scale=float(amplitude), table=unit_table)
        rows += [{"value": float(amplitude), **row} for row in run]
    return rows, limit
