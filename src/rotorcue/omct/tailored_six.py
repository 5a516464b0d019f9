"""The six-axis tailored OMCT from any trace: all six washout inputs at their own spectra.

Inputs (reference ch. 5 generalised from pitch, surge and heave to six axes): the one-sided
spectra of roll, pitch and yaw acceleration and of the three specific forces, amplitudes
scaled so a sinusoid of amplitude A reads A, estimated at the OMCT frequencies as the
longitudinal tailored OMCT does (:mod:`.tailored_inputs`: ``spline`` fits amplitude and the
unit phasor of the relative phase, ``nearest`` takes the nearest FFT bin). Phases are relative
to the *reference axis*, the axis with the most input power in the OMCT band (pitch for the
longitudinal tasks): Delta phi_a = angle(X_a) - angle(X_ref), on the branch rule of
:mod:`rotorcue.phase`. An axis whose column is missing or constant is at rest (amplitude 0).

Measurement: one multi-axis drive per frequency, X_a = A_a exp(j Delta phi_a), through the one
OMCT core (:mod:`.core`), analytic and time domain. Its probes are

* each present axis' direct response (simulator cue over aircraft input on that axis), the
  simultaneous six-axis excitation: rows with ``axis`` and ``test`` None;
* each OMCT test whose input axis is present: the test's output over its input axis' amplitude
  with the other five axes at their measured amplitude ratio and relative phase: rows with
  ``test`` (1-10) and ``axis`` its input axis.
"""

import numpy as np

from ..cueing.hexapod import load_geometry
from ..errors import out_of_range
from ..mte.spectra import check_window
from ..vocabulary import AXIS_INPUTS, INPUT_UNITS, LATERAL_AXES, SPLINE_SECTIONS, WASHOUT_INPUTS
from .core import METHODS, Excitation, Probe, measure
from .definitions import load_signal_table, output_signal
from .tailored import imu_check, statistics
from .tailored_inputs import estimate_axis_inputs, present_axes, six_axis_rows

LATERAL = LATERAL_AXES
FITS = ("spline", "nearest")


def is_six_axis(trace, gravity=9.81):
    """Whether a trace moves any lateral-directional axis (roll, yaw, sway)."""
    return any(axis in LATERAL for axis in present_axes(trace, gravity))


def estimate_inputs_six(trace, fit="spline", sections=SPLINE_SECTIONS, table=None, gravity=9.81, window=None):
    """Six-axis tailored amplitudes and relative phases at the OMCT frequencies: every axis the
    trace moves, phases relative to the axis of most input power
    (:func:`~.tailored_inputs.estimate_axis_inputs`, which documents the rows).

    Parameters
    ----------
    trace : dict of ndarray
        ``t`` and any washout inputs (missing ones at rest).
    fit : {"spline", "nearest"}
    sections : int
        Spline sections on the OMCT band (reference: 100).
    table : SignalTable, optional
    gravity : float
        m/s^2 (the rest value of ``specific_force_z``).
    window : str, optional
        A ``scipy.signal.get_window`` name (None: none).

    Returns
    -------
    rows : list of dict
    notes : list of str
    """
    if fit not in FITS:
        raise out_of_range("fit", fit, " | ".join(FITS))
    return estimate_axis_inputs(trace, fit, sections, table, gravity, window)


def six_axis_excitation(rows, gravity, table=None, cross_output="angle", tests=True):
    """The simultaneous six-axis drive of the resolved rows, with the direct probes and (``tests``)
    the per-test probes."""
    table = table or load_signal_table()
    omega = np.array([r["omega_rad_s"] for r in rows], dtype=float)
    drive = np.zeros((len(WASHOUT_INPUTS), omega.size), dtype=complex)
    for axis, name in AXIS_INPUTS.items():
        amplitude = np.array([r[f"{axis}_amp"] for r in rows], dtype=float)
        phase = np.radians([r[f"{axis}_phase_deg"] for r in rows])
        drive[WASHOUT_INPUTS.index(name)] = amplitude * np.exp(1j * phase)
    moving = [axis for axis, name in AXIS_INPUTS.items() if np.all(np.abs(drive[WASHOUT_INPUTS.index(name)]) > 0)]
    references = {AXIS_INPUTS[a]: drive[WASHOUT_INPUTS.index(AXIS_INPUTS[a])] for a in moving}
    probes = [Probe(axis, AXIS_INPUTS[axis], AXIS_INPUTS[axis]) for axis in moving]
    for number, test in sorted(table.tests.items()) if tests else ():
        if test.input in moving:
            output, unit = output_signal(test, cross_output)
            probes.append(Probe(number, output, AXIS_INPUTS[test.input], unit))

    def time_signals(k, time):
        signals = {
            name: np.imag(drive[i, k] * np.exp(1j * omega[k] * time))
            for i, name in enumerate(WASHOUT_INPUTS)
            if drive[i, k] != 0
        }
        references_k = dict(signals)
        if "specific_force_z" in signals:
            signals["specific_force_z"] = signals["specific_force_z"] - gravity
        return signals, references_k

    return Excitation(omega, drive, references, tuple(probes), time_signals, None, "six-axis tailored")


def run_tailored_six(
    washout, inputs, method="both", table=None, geometry=None, stroke_limit=False, cross_output="angle", tests=True
):
    """Six-axis tailored OMCT at the frequencies the inputs resolve.

    Parameters
    ----------
    washout : WashoutParameters
    inputs : list of dict
        From :func:`estimate_inputs_six`; missing rows are skipped.
    method : {"analytic", "time", "both"}
    table : SignalTable, optional
    geometry : HexapodGeometry, optional
    stroke_limit : bool
        Time domain through the stroke-limited hexapod.
    cross_output : {"angle", "acceleration"}
        Output of tests 7/9.
    tests : bool
        Also the per-test rows (False: the direct rows only).

    Returns
    -------
    list of dict
        ``axis, test, method, omega_rad_s, gain, phase_deg[, gain_unit], rate_limited,
        actuator_min_m, actuator_max_m, in_stroke`` (``methods_disagree`` with both methods):
        direct rows (``test`` None) by axis, then the per-test rows by test.
    """
    if method not in METHODS:
        raise out_of_range("method", method, " | ".join(METHODS))
    table = table or load_signal_table()
    rows = [r for r in inputs if r["missing_reason"] is None]
    if not rows:
        return []
    excitation = six_axis_excitation(rows, washout.gravity, table, cross_output, tests)
    result = []
    for row in measure(washout, [excitation], method, table, geometry or load_geometry(), stroke_limit):
        label = row.pop("label")
        if isinstance(label, str):
            result.append({"axis": label, "test": None, **row})
        else:
            result.append({"axis": table.tests[label].input, "test": label, **row})
    order = list(AXIS_INPUTS)
    result.sort(
        key=lambda r: (
            r["test"] is not None,
            r["test"] or 0,
            order.index(r["axis"]),
            r["method"] != "analytic",
            r["omega_rad_s"],
        )
    )
    return result


def run_tailored(washout, inputs, method="both", table=None, geometry=None, stroke_limit=False):
    """The reference's (three-axis) tailored OMCT: :func:`run_tailored_six` of pitch, surge and
    heave with phases relative to pitch, direct rows only.

    Parameters
    ----------
    washout : WashoutParameters
    inputs : list of dict
        From :func:`rotorcue.omct.tailored_inputs.estimate_inputs`; missing rows are skipped.
    method : {"analytic", "time", "both"}
    table : SignalTable, optional
        Record lengths and sample rate of the time domain.
    geometry : HexapodGeometry, optional
    stroke_limit : bool
        Time domain through the stroke-limited hexapod (the "cliff" of reference Fig. 5-11a).

    Returns
    -------
    list of dict
        ``axis, method, omega_rad_s, gain, phase_deg, rate_limited, actuator_min_m,
        actuator_max_m, in_stroke`` (and ``methods_disagree`` with both methods), by axis,
        method, frequency.
    """
    rows = run_tailored_six(washout, six_axis_rows(inputs), method, table, geometry, stroke_limit, tests=False)
    return [{k: v for k, v in r.items() if k != "test"} for r in rows]


def tailored_six_omct(
    washout, traces, fit="spline", method="both", sections=SPLINE_SECTIONS, table=None, stroke_limit=False, window=None
):
    """Six-axis tailored inputs, FRFs and IMU check for each trace, with statistics over several.

    Parameters
    ----------
    washout : WashoutParameters
    traces : list of dict
        Each with ``t`` and any of the six washout inputs (a missing axis is at rest).
    fit : {"spline", "nearest"}
    method : {"analytic", "time", "both"}
    sections : int
        Spline sections (``fit="spline"``).
    table : SignalTable, optional
    stroke_limit : bool
        Time domain through the stroke-limited hexapod.
    window : str, optional
        A ``scipy.signal.get_window`` name applied before the FFT (None: none, as the reference).

    Returns
    -------
    dict
        ``inputs``, ``frf`` and ``imu`` (rows carry ``run`` with several traces; ``imu`` the
        input points below the IMU's noise, :func:`rotorcue.omct.tailored.imu_check` on all six
        axes), ``notes`` and, with several traces, ``mean`` and ``std`` (each
        ``{"inputs": [...], "frf": [...]}``; phases circular).
    """
    if fit not in FITS:
        raise out_of_range("fit", fit, " | ".join(FITS) + " (a six-axis trace)")
    check_window(window)  # before any trace's work
    table = table or load_signal_table()
    all_inputs, all_frf, imu, notes = [], [], [], []
    for run, trace in enumerate(traces):
        inputs, run_notes = estimate_inputs_six(
            trace, fit=fit, sections=sections, table=table, gravity=washout.gravity, window=window
        )
        frf = run_tailored_six(washout, inputs, method=method, table=table, stroke_limit=stroke_limit)
        keys = {axis: (f"{axis}_amp", INPUT_UNITS[axis]) for axis in present_axes(trace, washout.gravity)}
        flagged = imu_check(inputs, table=table, keys=keys)  # an axis at rest is not measured
        tag = {"run": run} if len(traces) > 1 else {}
        all_inputs.append([{**tag, **r} for r in inputs])
        all_frf.append([{**tag, **r} for r in frf])
        imu += [{**tag, **r} for r in flagged]
        notes += [n for n in run_notes if n not in notes]
    result = {
        "inputs": [r for rows in all_inputs for r in rows],
        "frf": [r for rows in all_frf for r in rows],
        "imu": imu,
        "notes": notes,
    }
    if len(traces) > 1:
        input_keys = [f"{a}_{k}" for a in AXIS_INPUTS for k in ("amp", "phase_deg")]
        mean_in, std_in = statistics(
            all_inputs, input_keys, ("omega_rad_s",), phases={f"{a}_phase_deg": f"{a}_amp" for a in AXIS_INPUTS}
        )
        mean, std = statistics(
            all_frf, ["gain", "phase_deg"], ("axis", "test", "method", "omega_rad_s"), phases={"phase_deg": "gain"}
        )
        result["mean"], result["std"] = {"inputs": mean_in, "frf": mean}, {"inputs": std_in, "frf": std}
    return result
