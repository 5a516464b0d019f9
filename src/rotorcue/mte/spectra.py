"""Amplitude and phase spectra of trace signals (reference section 3-7).

One-sided FFT, no window by default (as the reference), optional window. Amplitude is
scaled so a sinusoid A cos(omega t + phi) on a bin reads A (and the mean reads as itself
at 0 rad/s); phase is phi in degrees (cosine reference).
"""

import numpy as np
from scipy.signal import get_window

from ..errors import RotorcueError, out_of_range
from ..signals import sample_interval
from ..vocabulary import WASHOUT_INPUTS

# The six washout inputs; a trace's spectra cover those it holds (the 3-DOF tasks: f_x, f_z, pitch).
SPECTRUM_SIGNALS = WASHOUT_INPUTS


def check_window(window):
    """``window`` if ``scipy.signal.get_window`` makes it (None: no window), else the refusal naming
    it: what takes a window checks it before any work (a trace flown, a file read)."""
    if window is None:
        return None
    named = isinstance(window, str) or (isinstance(window, tuple) and window and isinstance(window[0], str))
    try:
        if not named:  # scipy reads a bare number as a Kaiser beta, and True as 1: not a name
            raise ValueError
        get_window(window, 8, fftbins=True)
    except (ValueError, TypeError):
        raise out_of_range(
            "window", window, "a scipy.signal.get_window name, e.g. hann, or a tuple such as ('kaiser', 8.0)"
        ) from None
    return window


def amplitude_phase(time, signal, window=None):
    """One-sided amplitude and phase spectrum.

    Parameters
    ----------
    time : ndarray
        Evenly spaced sample times (s).
    signal : ndarray
    window : str, optional
        Any ``scipy.signal.get_window`` name (e.g. ``"hann"``); None for none.

    Returns
    -------
    omega : ndarray
        Bin frequencies (rad/s), 0 to Nyquist.
    amplitude : ndarray
    phase_deg : ndarray
    """
    time, signal = np.asarray(time, float), np.asarray(signal, float)
    if len(time) < 4 or len(signal) != len(time):
        raise RotorcueError(f"spectrum needs at least 4 samples of equal length (got {len(time)}, {len(signal)})")
    dt = sample_interval(time, min_samples=4)
    taper = np.ones(len(signal)) if check_window(window) is None else get_window(window, len(signal), fftbins=True)
    spectrum = np.fft.rfft(signal * taper)
    scale = np.full(spectrum.shape, 2.0 / taper.sum())
    scale[0] = 1.0 / taper.sum()
    if len(signal) % 2 == 0:
        scale[-1] = 1.0 / taper.sum()  # the Nyquist bin is not doubled either
    omega = 2 * np.pi * np.fft.rfftfreq(len(signal), dt)
    return omega, np.abs(spectrum) * scale, np.degrees(np.angle(spectrum))


def trace_spectra(trace, window=None, signals=SPECTRUM_SIGNALS):
    """Spectra of the standard signals the trace holds: ``{signal: (omega, amplitude, phase)}``
    (signals it lacks are left out; a trace with none of them is an error)."""
    check_window(window)
    present = [name for name in signals if name in trace]
    if not present:
        raise RotorcueError(f"trace has none of the columns {list(signals)}; valid: t and at least one of them")
    return {name: amplitude_phase(trace["t"], trace[name], window) for name in present}
