"""The OMCT, analytic and time-domain, in one result format.

Each row: ``test, method, omega_rad_s, gain, phase_deg`` (output minus input, degrees),
``gain_unit, rate_limited, actuator_min_m, actuator_max_m, in_stroke``; with both methods
also ``methods_disagree`` (gain apart by more than 1 % or phase by more than 1 deg).
"""
import math
from dataclasses import replace

import numpy as np

from ..cueing.hexapod import load_geometry
from ..cueing.motion import simulate_motion
from ..errors import out_of_range
from ..phase import nearest_branch, response_phase
from ..signals import single_bin_dft
from .analytic import analytic_point, drive_for, linear_test_curve, predicted_lengths, responses_at, tilt_amplitudes
from .definitions import load_signal_table, output_signal, record, surge_sign, time_inputs
from .outputs import nonlinear_signal

METHODS = ("analytic", "time", "both")
GAIN_TOLERANCE, PHASE_TOLERANCE_DEG = 0.01, 1.0


def _phase_guide(washout, test, grid, responses, test1_surge, cross_output):
    """Linear phase (deg) of a test on a dense grid by the branch rule of :mod:`rotorcue.phase`.

    Twelve points alone cannot tell which way the phase turned through a deep dip (test 6
    near 1.4 rad/s); the dense curve can.
    """
    output, _ = output_signal(test, cross_output)
    return response_phase(linear_test_curve(responses["full"], washout, test.input, output, grid, test1_surge))


def max_amplitude_scale(washout, table, axes, test1_surge="gravity"):
    """The largest amplitude scale whose tilt commands (small-angle: K LP f / g) stay within 1 g
    at every frequency of the table, for drives on ``axes`` (inf when no axis tilts)."""
    worst = max((max(tilt_amplitudes(washout, drive_for(axis, w, table.amplitude(axis, k), washout.gravity,
                                                        test1_surge), w))
                 for axis in axes for k, w in enumerate(table.frequencies)), default=0.0)
    return math.inf if worst == 0 else 1.0 / worst


def _check_tilt(washout, table, axes, amplitude_scale, test1_surge):
    """Refuse, as the time domain does, amplitudes whose tilt would need asin of more than 1 g."""
    limit = max_amplitude_scale(washout, table, axes, test1_surge)
    if amplitude_scale > limit:
        raise out_of_range("amplitude_scale", amplitude_scale,
                           f"<= {math.floor(limit * 1e6) / 1e6:.6f} (above it the tilt's low-passed specific "
                           "force exceeds 1 g, where asin is undefined)")


def _row(test, unit, method, omega, value, limited, lengths, geometry):
    low, high = lengths
    return {"test": test, "method": method, "omega_rad_s": float(omega), "gain": float(abs(value)),
            "phase_deg": float(np.degrees(np.angle(value))), "gain_unit": unit, "rate_limited": bool(limited),
            "actuator_min_m": low, "actuator_max_m": high,
            "in_stroke": bool(geometry.min_operational_length <= low and high <= geometry.max_operational_length)}


def _check_tests(table, tests):
    tests = sorted(table.tests) if tests is None else list(tests)
    for number in tests:
        if number not in table.tests:
            raise out_of_range("tests", number, f"OMCT test numbers {sorted(table.tests)}")
    return tests


def run_omct(washout, tests=None, method="both", amplitude_scale=1.0, test1_surge="gravity",
             cross_output="angle", stroke_limit=False, table=None, geometry=None, progress=None,
             settle_time=None):
    """Run OMCT tests.

    Parameters
    ----------
    washout : WashoutParameters
    tests : list of int, optional
        Test numbers (default all ten).
    method : {"analytic", "time", "both"}
    amplitude_scale : float
        Multiplies every input amplitude (> 0).
    test1_surge : {"gravity", "zero", "inverted"}
        The surge input of tests 1/2: f_x = v g sin(theta_ac) with v = 1, 0, -1.
    cross_output : {"angle", "acceleration"}
        Output of tests 7/9.
    stroke_limit : bool
        Time domain through the stroke-limited hexapod.
    table : SignalTable, optional
    geometry : HexapodGeometry, optional
    progress : callable, optional
        Called with (done, total) after each frequency.
    settle_time : float, optional
        Time-domain transient t0 (s) before the analysed periods (default: the signal
        table's 10 s): n1 = ceil(t0 omega / 2 pi) periods are discarded.

    Returns
    -------
    list of dict
        Rows as described in the module docstring, ordered by test, method, frequency.
    """
    if method not in METHODS:
        raise out_of_range("method", method, " | ".join(METHODS))
    if not (isinstance(amplitude_scale, (int, float)) and math.isfinite(amplitude_scale) and amplitude_scale > 0):
        raise out_of_range("amplitude_scale", amplitude_scale, "> 0")
    surge_sign(test1_surge)
    table = table or load_signal_table()
    if settle_time is not None:
        if not (isinstance(settle_time, (int, float)) and math.isfinite(settle_time) and settle_time >= 0):
            raise out_of_range("settle_time", settle_time, ">= 0 s")
        table = replace(table, settle_time=float(settle_time))
    geometry = geometry or load_geometry()
    tests = _check_tests(table, tests)
    g = washout.gravity
    omegas = table.frequencies
    # One linear evaluation serves the 12 points and the dense phase guide; the time method
    # alone needs only the linear response (for phase branches), not the describing function.
    analytic_rows = method != "time"
    grid = np.union1d(np.logspace(np.log10(omegas[0]), np.log10(omegas[-1]), 241), omegas)
    dense = responses_at(washout, grid, describing_function=analytic_rows)
    at_table = np.searchsorted(grid, omegas)
    responses = {name: value[..., at_table] for name, value in dense.items()}
    by_axis = {}
    for number in tests:
        by_axis.setdefault(table.tests[number].input, []).append(number)
    _check_tilt(washout, table, by_axis, amplitude_scale, test1_surge)
    rows = {("analytic", n): [] for n in tests}
    rows.update({("time", n): [] for n in tests})
    for k, omega in enumerate(omegas):
        for axis, numbers in by_axis.items():
            amplitude = table.amplitude(axis, k, amplitude_scale)
            signals = {n: output_signal(table.tests[n], cross_output) for n in numbers}
            values, pose, limited = analytic_point(responses, washout, k, omega,
                                                   drive_for(axis, omega, amplitude, g, test1_surge),
                                                   [s for s, _ in signals.values()], analytic_rows)
            predicted = predicted_lengths(geometry, pose) if analytic_rows else (math.nan, math.nan)
            for n in numbers:
                rows[("analytic", n)].append(_row(n, signals[n][1], "analytic", omega,
                                                  values[signals[n][0]] / amplitude, limited, predicted, geometry))
            if method == "analytic":
                continue
            time, discard = record(omega, table)
            inputs, base = time_inputs(axis, amplitude, omega, time, g, test1_surge)
            # Stroke extremes of a smooth pose: >= 64 samples per period and >= 20 Hz suffice.
            outputs, stroke = simulate_motion(washout, geometry, time, inputs, stroke_limit=stroke_limit,
                                              stroke_check_interval=min(2 * math.pi / omega / 64, 0.05))
            reached = (stroke["actuator_min_m"], stroke["actuator_max_m"])
            measured = [nonlinear_signal(signals[n][0], outputs, omega, g) for n in numbers]
            bins = single_bin_dft(time, np.stack([base] + [signal for signal, _ in measured]), omega, discard)
            for n, (_, factor), value in zip(numbers, measured, bins[1:]):
                rows[("time", n)].append(_row(n, signals[n][1], "time", omega, factor * value / bins[0],
                                              outputs["rate_limited"], reached, geometry))
        if progress:
            progress(k + 1, len(omegas))
    result = []
    for n in tests:
        guide = np.interp(np.log(omegas), np.log(grid),
                          _phase_guide(washout, table.tests[n], grid, dense, test1_surge, cross_output))
        analytic = rows[("analytic", n)]
        for a, reference in zip(analytic, guide):
            a["phase_deg"] = float(nearest_branch(a["phase_deg"], reference))
        for a, t in zip(analytic, rows[("time", n)]):
            t["phase_deg"] = float(nearest_branch(t["phase_deg"], a["phase_deg"]))
            if method == "both":
                disagree = (abs(t["gain"] - a["gain"]) > GAIN_TOLERANCE * max(a["gain"], 1e-12)
                            or abs(t["phase_deg"] - a["phase_deg"]) > PHASE_TOLERANCE_DEG)
                a["methods_disagree"] = t["methods_disagree"] = bool(disagree)
        if method in ("analytic", "both"):
            result += analytic
        if method in ("time", "both"):
            result += rows[("time", n)]
    return result
