"""Tailored OMCT input signals from a recorded trace (reference Part I "A better OMCT?", §5-1, 5-2).

From the FFT of f_x, f_z and pitch acceleration: amplitudes (scaled so a sinusoid of amplitude
A reads A) and phases relative to pitch, Delta phi = angle(f) - angle(q_dot) (DESIGN section 11:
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

from ..errors import out_of_range
from ..phase import branch_curve
from ..vocabulary import SPLINE_SECTIONS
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
    for sections in range(requested, 0, -1):
        edges = np.linspace(low, high, sections + 1)
        counts = np.histogram(omega, bins=edges)[0]
        if counts.min() >= MIN_POINTS_PER_SECTION:
            return sections
    return 0


def estimate_inputs(trace, fit="spline", sections=SPLINE_SECTIONS, window=None, table=None):
    """Tailored amplitudes and relative phases at the OMCT frequencies.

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
    if not (isinstance(sections, int) and sections >= 1):
        raise out_of_range("sections", sections, "an integer >= 1")
    table = table or load_signal_table()
    omega, spectra = trace_fft(trace, window)
    duration = trace["t"][-1] - trace["t"][0] + (trace["t"][1] - trace["t"][0])
    resolved = MIN_PERIODS * 2 * math.pi / duration
    pitch = spectra["pitch_acceleration"]
    magnitude = np.abs(pitch)
    pitch_phase = np.divide(pitch, magnitude, out=np.ones_like(pitch), where=magnitude > 0)  # 1 where pitch is 0
    relative = {name: spectra[name] / pitch_phase
                for name in ("specific_force_x", "specific_force_z")}
    notes = []
    low, high = max(table.frequencies[0], resolved), table.frequencies[-1]
    estimators = {}
    if fit == "spline":
        usable = omega[(omega >= low) & (omega <= high)]
        count = _sections_for(usable, low, high, sections)
        if count < sections:
            notes.append(f"spline: the {duration:.1f} s record resolves {omega[1]:.3f} rad/s; {sections} sections "
                         f"would hold fewer than {MIN_POINTS_PER_SECTION} FFT points each, so {count} were used")
        if count == 0:
            notes.append("spline: too few FFT points for any spline; falling back to nearest points")
            fit = "nearest"
        else:
            def fitted(values):
                return _spline(omega, values, low, high, count)
            amp = {"pitch_acceleration": fitted(np.abs(pitch))}
            for name, rel in relative.items():
                amp[name] = fitted(np.abs(rel))
                estimators[name] = (fitted(np.cos(np.angle(rel))), fitted(np.sin(np.angle(rel))))
            estimators["amplitude"] = amp
    rows = []
    for w in table.frequencies:
        row = {"omega_rad_s": float(w), "pitch_acceleration_amp": None, "surge_amp": None, "surge_phase_deg": None,
               "heave_amp": None, "heave_phase_deg": None, "missing_reason": None}
        if w < resolved:
            row["missing_reason"] = (f"the {duration:.1f} s record holds fewer than {MIN_PERIODS} periods of "
                                     f"{w:g} rad/s (needs {MIN_PERIODS * 2 * math.pi / w:.0f} s)")
            rows.append(row)
            continue
        if fit == "spline":
            amp = {name: float(f(w)) for name, f in estimators["amplitude"].items()}
            phase = {name: math.degrees(math.atan2(float(s_(w)), float(c(w))))
                     for name, (c, s_) in ((n, estimators[n]) for n in relative)}
        else:
            k = int(np.argmin(np.abs(omega - w)))
            amp = {"pitch_acceleration": float(abs(pitch[k])),
                   **{name: float(abs(rel[k])) for name, rel in relative.items()}}
            phase = {name: math.degrees(np.angle(rel[k])) for name, rel in relative.items()}
        if min(amp.values()) <= 0:
            row["missing_reason"] = f"the {fit} fit gives a non-positive amplitude at {w:g} rad/s"
        else:
            row.update(pitch_acceleration_amp=amp["pitch_acceleration"], surge_amp=amp["specific_force_x"],
                       surge_phase_deg=phase["specific_force_x"], heave_amp=amp["specific_force_z"],
                       heave_phase_deg=phase["specific_force_z"])
        rows.append(row)
    for phase_key, amp_key in (("surge_phase_deg", "surge_amp"), ("heave_phase_deg", "heave_amp")):
        present = [r for r in rows if r[phase_key] is not None]  # the branch rule of rotorcue.phase
        for r, p in zip(present, branch_curve([r[phase_key] for r in present], [r[amp_key] for r in present])):
            r[phase_key] = float(p)
    return rows, notes
