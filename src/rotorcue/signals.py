"""Sinusoid records and single-bin Fourier analysis for frequency-response extraction."""

import math
from dataclasses import dataclass

import numpy as np

from .errors import RotorcueError, out_of_range


def record_length(omega, settle_time=10.0, periods=10):
    """Reference eq. 4-1/4-2: discard n1 = ceil(t0 omega / 2 pi) periods, keep n2 = ``periods``.

    Returns
    -------
    duration : float
        (n1 + n2) 2 pi / omega (s).
    discard : float
        n1 2 pi / omega (s), the transient left out of the analysis.
    """
    period = 2 * math.pi / omega
    n1 = math.ceil(settle_time * omega / (2 * math.pi))
    return (n1 + periods) * period, n1 * period


def single_bin_dft(time, signal, omega, start=0.0, window=None):
    """Complex amplitude of ``signal`` at ``omega`` over the whole periods after ``start``.

    For x(t) = A sin(omega t + phi) over an integer number of periods the result is
    A exp(j (phi - pi/2)) exactly (a sine has phase -90 deg against the cosine
    reference), so ratios of two such values are gain and phase. The window mean is
    removed first: a constant (e.g. -g on a specific force) is orthogonal to the bin over
    whole periods, but the sample grid rarely spans exactly whole periods, and its
    leakage would swamp small gains.

    ``window`` (from :func:`analysis_window` of the same ``time``, ``omega`` and ``start``)
    saves recomputing the kernel for records analysed alike.

    Raises
    ------
    RotorcueError
        If fewer than one full period lies after ``start``, or ``window`` is another record's.
    """
    if window is None:
        window = analysis_window(time, omega, start)
    elif (window.omega, window.start, window.samples) != (float(omega), float(start), np.shape(time)[-1]):
        raise out_of_range(
            "window",
            f"omega {window.omega:g}, start {window.start:g}, {window.samples} samples",
            f"the window of this record (omega {float(omega):g}, start {float(start):g}, {np.shape(time)[-1]} samples)",
        )
    x = np.asarray(signal, dtype=float)[..., window.first : window.first + window.count]
    x = x - x.mean(axis=-1, keepdims=True)
    # x times the kernel, the real x taken as x + 0j: its parts are x cos and x sin (a product by
    # the zero imaginary part adds nothing), formed without the complex copy of x.
    product = np.empty(x.shape, dtype=complex)
    np.multiply(x, window.kernel.real, out=product.real)
    np.multiply(x, window.kernel.imag, out=product.imag)
    return 2.0 / window.count * np.sum(product, axis=-1)


@dataclass(frozen=True)
class AnalysisWindow:
    """The whole periods of a record that a single-bin DFT analyses and its kernel.

    Attributes
    ----------
    first, count : int
        The window's first sample and its length.
    kernel : ndarray of complex, shape (count,)
        exp(-j omega t) over the window.
    omega, start : float
        The frequency (rad/s) and the start of the analysis (s) it was made for.
    samples : int
        The length of the record it was made for.
    """

    first: int
    count: int
    kernel: np.ndarray
    omega: float
    start: float
    samples: int


def analysis_window(time, omega, start=0.0):
    """The :class:`AnalysisWindow` of :func:`single_bin_dft` (an error if no whole period lies after ``start``)."""
    time = np.asarray(time, dtype=float)
    period = 2 * math.pi / omega
    dt = time[1] - time[0]
    periods = math.floor((time[-1] - start + dt / 2) / period + 1e-9)
    if periods < 1:
        raise RotorcueError(
            f"record too short for omega = {omega:g} rad/s: needs one period of {period:.3g} s after t = {start:g} s"
        )
    count = int(round(periods * period / dt))
    first = int(round(start / dt))
    t = time[first : first + count]
    return AnalysisWindow(first, count, np.exp(-1j * omega * t), float(omega), float(start), time.size)


EVENNESS_TOLERANCE = 0.05  # largest offset from the fitted uniform grid, as a fraction of the interval


def sample_interval(time, name="t", min_samples=3, max_interval=None, tolerance=EVENNESS_TOLERANCE):
    """The sample interval of ``time`` (s), or an error naming ``name``.

    Evenness is judged by each time's distance from the least-squares uniform grid
    t0 + k dt, as a fraction of dt (default 5 %): recorded times rounded to 0.1 ms (1.5 % at
    300 Hz) or stored as float32 pass, a dropped or doubled sample does not.

    Parameters
    ----------
    min_samples : int
        Fewest samples accepted.
    max_interval : float, optional
        Largest interval accepted (e.g. 0.01 s for the 100 Hz motion system).
    tolerance : float
        Largest offset from the uniform grid, as a fraction of the interval.
    """
    time = np.asarray(time, dtype=float)
    if time.ndim != 1 or len(time) < min_samples or not np.all(np.isfinite(time)):
        raise out_of_range(name, f"{time.size} samples", f"at least {min_samples} finite, evenly spaced times")
    steps = np.diff(time)
    if np.any(steps <= 0):
        k = int(np.argmax(steps <= 0)) + 1
        raise RotorcueError(
            f"{name} does not increase: {time[k]:.10g} s at sample {k} after {time[k - 1]:.10g} s; "
            "valid: strictly increasing times"
        )
    index = np.arange(time.size)
    slope, start = np.polyfit(index, time, 1)
    offset = time - (start + slope * index)
    dt = steps.mean()  # (t[-1] - t[0]) / (n - 1): the interval the record spans, as the FFT grid uses
    k = int(np.argmax(np.abs(offset)))
    if abs(offset[k]) > tolerance * dt:
        raise RotorcueError(
            f"{name} is not evenly spaced: sample {k} at {time[k]:.10g} s lies "
            f"{abs(offset[k]) / dt:.1%} of the {dt:.6g} s interval off the uniform grid; valid: every "
            f"time within {tolerance:.0%} of it (resample an uneven record with --resample HZ)"
        )
    if max_interval is not None and dt > max_interval * (1 + 1e-9):
        raise out_of_range(name, f"sample interval {dt:.6g} s", f"<= {max_interval:g} s (>= {1 / max_interval:g} Hz)")
    return float(dt)


_FIVE_POINT = {
    1: np.array([1.0, -8.0, 0.0, 8.0, -1.0]) / 12.0,
    2: np.array([-1.0, 16.0, -30.0, 16.0, -1.0]) / 12.0,
}


def five_point_derivative(values, dt, order=1):
    """First or second derivative along the last axis by five-point central differences.

    For sin(omega t) the relative error is (omega dt)^4 / 30 (first) and (omega dt)^4 / 90
    (second): 1e-6 and 4e-7 at 15.85 rad/s sampled at 100 Hz. The two samples at each end,
    where the stencil does not fit, are NaN.
    """
    values = np.asarray(values, dtype=float)
    stencil = _FIVE_POINT[order]
    out = np.full(values.shape, np.nan)
    n = values.shape[-1]
    if n >= 5:
        out[..., 2:-2] = sum(c * values[..., k : n - 4 + k] for k, c in enumerate(stencil)) / dt**order
    return out
