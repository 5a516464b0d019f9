"""Tailored OMCT input signals from a recorded trace (reference Part I "A better OMCT?", §5-1, 5-2).

From the FFT of f_x, f_z and pitch acceleration: amplitudes (scaled so a sinusoid of amplitude
A reads A) and phases relative to pitch, Delta phi = angle(f) - angle(q_dot) (docs/design.md §11:
the reference prints the difference the other way round), estimated at the 12 OMCT frequencies by

* ``spline``: least-squares quadratic B-splines with simple knots (C1), 100 equal sections on
  0.1-15.8 rad/s, as the reference. The phase is fitted as the unit phasor: cos and sin of
  Delta phi are fitted separately and the phase is atan2 of the fits, so a wrap from +180 to
  -180 deg is a smooth pass through (-1, 0), not a 360 deg jump the fit would average.
  Where the record resolves too few FFT points per section, the number of sections is
  reduced until each holds at least three, and the result says so.
* ``nearest``: the FFT bin nearest each frequency.

A frequency is missing, with the reason, where the record holds fewer than two of its periods.
"""

import math

import numpy as np
from scipy.interpolate import make_lsq_spline

from ..errors import RotorcueError, out_of_range
from ..mte.spectra import amplitude_phase
from ..phase import branch_curve
from ..vocabulary import AXES, AXIS_INPUTS, LONGITUDINAL_AXES, SPLINE_SECTIONS, rest_values
from .definitions import load_signal_table

FITS = ("spline", "nearest", "direct")
SIGNALS = ("pitch_acceleration", "specific_force_x", "specific_force_z")
MIN_PERIODS = 2
MIN_POINTS_PER_SECTION = 3


def trace_fft(trace, window=None):
    """Complex one-sided spectra of the three signals, amplitude-scaled, with bin frequencies."""
    from ..mte.spectra import amplitude_phase

    spectra = {}
    for name in SIGNALS:
        omega, amplitude, phase = amplitude_phase(trace["t"], trace[name], window)
        spectra[name] = amplitude * np.exp(1j * np.radians(phase))
    return omega, spectra


def _spline(omega, values, low, high, sections):
    """LSQ quadratic spline of ``values`` on [low, high] with ``sections`` equal sections."""
    inside = (omega >= low) & (omega <= high)
    interior = np.linspace(low, high, sections + 1)[1:-1]
    knots = np.concatenate([[low] * 3, interior, [high] * 3])
    return make_lsq_spline(omega[inside], values[inside], knots, k=2)


def _sections_for(omega, low, high, requested):
    """Largest section count <= requested with at least 3 FFT points in every section."""
    # More sections than FFT points / MIN_POINTS_PER_SECTION cannot hold: start there (bounded work).
    inside = int(np.count_nonzero((omega >= low) & (omega <= high)))
    for sections in range(min(requested, inside // MIN_POINTS_PER_SECTION), 0, -1):
        edges = np.linspace(low, high, sections + 1)
        counts = np.histogram(omega, bins=edges)[0]
        if counts.min() >= MIN_POINTS_PER_SECTION:
            return sections
    return 0


def present_axes(trace, gravity=9.81):
    """The axes whose input moves (a column present and not constant at its rest value), in
    :data:`~rotorcue.vocabulary.AXES` order."""
    rest = rest_values(gravity)
    axes = []
    for axis, name in AXIS_INPUTS.items():
        if name in trace:
            values = np.asarray(trace[name], dtype=float)
            if not np.all(np.isfinite(values)):
                raise RotorcueError(f"trace column {name} contains non-finite values")
            if np.any(values != rest[name]):
                axes.append(axis)
    return [axis for axis in AXES if axis in axes]


def estimate_axis_inputs(
    trace, fit="spline", sections=SPLINE_SECTIONS, table=None, gravity=9.81, window=None, axes=None, reference_axis=None
):
    """Tailored amplitudes and relative phases of any axes at the OMCT frequencies: the one
    estimator behind the three-axis (:func:`estimate_inputs`) and the six-axis
    (:func:`rotorcue.omct.tailored_six.estimate_inputs_six`) tailored OMCT.

    Parameters
    ----------
    trace : dict of ndarray
        ``t`` and washout inputs.
    fit : {"spline", "nearest"}
    sections : int
        Spline sections on the OMCT band (reference: 100).
    table : SignalTable, optional
    gravity : float
        m/s^2 (the rest value of ``specific_force_z``).
    window : str, optional
        A ``scipy.signal.get_window`` name applied before the FFT (None: none, as the reference).
    axes : sequence of str, optional
        The axes to estimate, each of whose column the trace must have (default: the axes the
        trace moves, :func:`present_axes`); the other axes are at rest (amplitude 0).
    reference_axis : str, optional
        The axis the phases are relative to (default: the axis of most input power in the band).

    Returns
    -------
    rows : list of dict
        Per frequency: ``omega_rad_s, reference_axis, <axis>_amp, <axis>_phase_deg`` for the six
        axes (0 and 0 for an axis at rest; None where the frequency is missing) and
        ``missing_reason``: too few periods in the record, or a fitted amplitude that is not
        positive on an estimated axis (an amplitude cannot be negative; the spline of one can).
    notes : list of str
        How the estimate degraded, if it did.
    """
    if fit not in FITS[:2]:
        raise out_of_range("fit", fit, " | ".join(FITS[:2]))
    if isinstance(sections, bool) or not (isinstance(sections, int) and sections >= 1):
        raise out_of_range("sections", sections, "an integer >= 1")
    table = table or load_signal_table()
    t = np.asarray(trace["t"], dtype=float)
    if t.size < 4:
        raise out_of_range("trace", f"{t.size} samples", "at least 4 samples")
    if axes is None:
        axes = present_axes(trace, gravity)
    else:
        missing = [AXIS_INPUTS[a] for a in axes if AXIS_INPUTS[a] not in trace]
        if missing:
            raise RotorcueError(
                f"trace has no column {', '.join(missing)}; valid: t and {', '.join(AXIS_INPUTS[a] for a in axes)}"
            )
    if not axes:
        raise RotorcueError("the trace moves no washout input; valid: any of " + ", ".join(AXIS_INPUTS.values()))
    spectra = {}
    for axis in axes:
        omega, amplitude, phase = amplitude_phase(t, np.asarray(trace[AXIS_INPUTS[axis]], dtype=float), window)
        spectra[axis] = amplitude * np.exp(1j * np.radians(phase))
    duration = t[-1] - t[0] + (t[1] - t[0])
    resolved = MIN_PERIODS * 2 * math.pi / duration
    low, high = max(table.frequencies[0], resolved), table.frequencies[-1]
    band = (omega >= low) & (omega <= high)
    if reference_axis is None:
        reference_axis = max(axes, key=lambda a: float(np.sum(np.abs(spectra[a][band]) ** 2)))
    elif reference_axis not in axes:
        raise out_of_range("reference_axis", reference_axis, " | ".join(axes))
    magnitude = np.abs(spectra[reference_axis])
    unit = np.divide(
        spectra[reference_axis], magnitude, out=np.ones_like(spectra[reference_axis]), where=magnitude > 0
    )  # 1 where the reference is 0
    relative = {axis: spectra[axis] / unit for axis in axes}
    notes = []
    if fit == "spline":
        count = _sections_for(omega[band], low, high, sections)
        if count < sections:
            notes.append(
                f"spline: the {duration:.1f} s record resolves {omega[1]:.3f} rad/s; {sections} sections "
                f"would hold fewer than {MIN_POINTS_PER_SECTION} FFT points each, so {count} were used"
            )
        if count == 0:
            notes.append("spline: too few FFT points for any spline; falling back to nearest points")
            fit = "nearest"
        else:
            fitted = {
                axis: (
                    _spline(omega, np.abs(rel), low, high, count),
                    _spline(omega, np.cos(np.angle(rel)), low, high, count),
                    _spline(omega, np.sin(np.angle(rel)), low, high, count),
                )
                for axis, rel in relative.items()
            }
    rows = []
    for w in table.frequencies:
        row = {"omega_rad_s": float(w), "reference_axis": reference_axis, "missing_reason": None}
        for axis in AXES:
            row[f"{axis}_amp"] = row[f"{axis}_phase_deg"] = None if w < resolved else 0.0
        if w < resolved:
            row["missing_reason"] = (
                f"the {duration:.1f} s record holds fewer than {MIN_PERIODS} periods of "
                f"{w:g} rad/s (needs {MIN_PERIODS * 2 * math.pi / w:.0f} s)"
            )
            rows.append(row)
            continue
        for axis, rel in relative.items():
            if fit == "spline":
                amp, c, s_ = (float(f(w)) for f in fitted[axis])
                phase = math.degrees(math.atan2(s_, c))
            else:
                k = int(np.argmin(np.abs(omega - w)))
                amp, phase = float(abs(rel[k])), math.degrees(np.angle(rel[k]))
            row[f"{axis}_amp"], row[f"{axis}_phase_deg"] = amp, phase
        if min(row[f"{axis}_amp"] for axis in axes) <= 0:
            row["missing_reason"] = f"the {fit} fit gives a non-positive amplitude at {w:g} rad/s"
            for axis in AXES:
                row[f"{axis}_amp"] = row[f"{axis}_phase_deg"] = None
        rows.append(row)
    present = [r for r in rows if r["missing_reason"] is None]
    for axis in axes:  # the branch rule of rotorcue.phase along frequency
        phases = branch_curve([r[f"{axis}_phase_deg"] for r in present], [r[f"{axis}_amp"] for r in present])
        for r, p in zip(present, phases):
            r[f"{axis}_phase_deg"] = float(p)
    return rows, notes


#: The three-axis rows' keys (the reference's pitch, surge and heave, phases relative to pitch).
THREE_AXIS_KEYS = {
    "pitch_acceleration_amp": "pitch_amp",
    "surge_amp": "surge_amp",
    "surge_phase_deg": "surge_phase_deg",
    "heave_amp": "heave_amp",
    "heave_phase_deg": "heave_phase_deg",
}


def estimate_inputs(trace, fit="spline", sections=SPLINE_SECTIONS, window=None, table=None):
    """The reference's tailored inputs: :func:`estimate_axis_inputs` restricted to pitch, surge
    and heave with phases relative to pitch.

    Parameters
    ----------
    trace : dict of ndarray
        ``t``, ``specific_force_x``, ``specific_force_z``, ``pitch_acceleration``.
    fit : {"spline", "nearest", "direct"}
        ``direct`` estimates the inputs as ``nearest`` (its FRF comes from the trace itself).
    sections : int
        Spline sections on 0.1-15.8 rad/s (reference: 100).

    Returns
    -------
    rows : list of dict
        Per frequency: ``omega_rad_s, pitch_acceleration_amp, surge_amp, surge_phase_deg,
        heave_amp, heave_phase_deg, missing_reason`` (amplitudes SI, None when missing).
    notes : list of str
        How the estimate degraded, if it did.
    """
    if fit not in FITS:
        raise out_of_range("fit", fit, " | ".join(FITS))
    rows, notes = estimate_axis_inputs(
        trace,
        "nearest" if fit == "direct" else fit,
        sections,
        table,
        window=window,
        axes=LONGITUDINAL_AXES,
        reference_axis="pitch",
    )
    return [
        {
            "omega_rad_s": r["omega_rad_s"],
            **{key: r[six] for key, six in THREE_AXIS_KEYS.items()},
            "missing_reason": r["missing_reason"],
        }
        for r in rows
    ], notes


def six_axis_rows(rows):
    """Three-axis input rows (:func:`estimate_inputs`) in the six-axis form (the others at rest)."""
    out = []
    for r in rows:
        six = {"omega_rad_s": r["omega_rad_s"], "reference_axis": "pitch", "missing_reason": r["missing_reason"]}
        for axis in AXES:
            six[f"{axis}_amp"] = six[f"{axis}_phase_deg"] = 0.0 if r["missing_reason"] is None else None
        for key, name in THREE_AXIS_KEYS.items():
            six[name] = r[key]
        out.append(six)
    return out
