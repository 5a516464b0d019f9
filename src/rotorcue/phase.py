"""Phase: the one branch rule for every table, file and figure, and circular statistics.

Phases are degrees, output minus input. A phase is only defined modulo 360 deg, so every
phase rotorcue shows follows one rule (:func:`branch_curve`):

1. Along frequency a curve is continuous: successive points differ by less than 180 deg
   (``numpy.unwrap``, :func:`unwrap`), on the densest curve available (the OMCT unwraps a 241-point analytic
   curve so that a deep notch cannot flip the branch between two of the 12 frequencies).
2. The whole curve is shifted by a multiple of 360 deg so that its phase at the point of
   largest gain lies in (-180, 180]: the branch is fixed where the response matters most.
3. A second estimate of the same curve (time domain, another run, a statistic) is put on the
   branch nearest its analytic or mean partner (:func:`nearest_branch`).

Statistics over runs treat phases as angles (:func:`circular_mean`, :func:`circular_std`,
scipy's ``circmean``/``circstd``): the mean of 179 deg and -179 deg is 180 deg, not 0.
"""

import numpy as np


def wrap(phase_deg):
    """Phase(s) on the principal branch (-180, 180] deg."""
    wrapped = np.mod(np.asarray(phase_deg, dtype=float) + 180.0, 360.0) - 180.0
    wrapped = np.where(wrapped == -180.0, 180.0, wrapped)
    return float(wrapped) if np.ndim(wrapped) == 0 else wrapped


def nearest_branch(phase_deg, reference_deg):
    """``phase_deg`` shifted by a multiple of 360 deg to lie within 180 deg of ``reference_deg``."""
    phase = np.asarray(phase_deg, dtype=float)
    shifted = phase + 360.0 * np.round((np.asarray(reference_deg, dtype=float) - phase) / 360.0)
    return float(shifted) if np.ndim(shifted) == 0 else shifted


def branch_curve(phase_deg, gain):
    """Rule 1 and 2: unwrap a phase curve over frequency and anchor it at its largest gain.

    Parameters
    ----------
    phase_deg : array_like
        Phases (deg) in frequency order along the last axis, on any branches; leading axes
        hold independent curves.
    gain : array_like
        Gains at the same points (only their argmax along the last axis is used).

    Returns
    -------
    ndarray
        The continuous curve(s) whose phase at ``argmax(gain)`` lies in (-180, 180].
    """
    return anchored(np.degrees(unwrap(np.radians(np.asarray(phase_deg, dtype=float)))), gain)


def unwrap(phase_rad):
    """``numpy.unwrap(phase_rad, axis=-1)`` to the last bit, faster where few steps wrap.

    numpy takes the modulo of every step and then keeps it only where the step is at least pi;
    here it is taken only for those steps (rarely more than a few in a response curve), with
    numpy's own operations on them (its boundary rule included: a step of exactly -pi that came
    from a positive one is +pi), so every correction, their running sum and the result are
    numpy's (a test holds the bits to numpy's). 2.5x faster on smooth curves of 256 x 45 points.
    """
    p = np.asarray(phase_rad, dtype=float)
    step = np.diff(p, axis=-1)
    correction = np.zeros_like(step)
    wraps = ~(np.abs(step) < np.pi)  # numpy corrects every step not below pi (nan included)
    if wraps.any():
        d = step[wraps]
        wrapped = np.mod(d - (-np.pi), 2 * np.pi) + (-np.pi)
        np.copyto(wrapped, np.pi, where=(wrapped == -np.pi) & (d > 0))
        correction[wraps] = wrapped - d
    result = p.copy()
    result[..., 1:] = p[..., 1:] + correction.cumsum(axis=-1)
    return result


def anchored(continuous_deg, gain):
    """Rule 2 alone: continuous curve(s) shifted by a multiple of 360 deg so that the phase at
    ``argmax(gain)`` (along the last axis) lies in (-180, 180]."""
    phase = np.asarray(continuous_deg, dtype=float)
    if phase.size == 0:
        return phase
    at = np.argmax(np.broadcast_to(np.asarray(gain, dtype=float), phase.shape), axis=-1)[..., None]
    anchor = np.take_along_axis(phase, at, axis=-1)
    return phase - 360.0 * np.ceil((anchor - 180.0) / 360.0)


def response_phase(response):
    """The branch rule applied to complex frequency response(s) on a frequency grid (last axis), deg."""
    response = np.asarray(response, dtype=complex)
    return branch_curve(np.degrees(np.angle(response)), np.abs(response))


def circular_mean(phases_deg):
    """Circular mean (deg, in (-180, 180]) of phases on any branches."""
    from scipy.stats import circmean  # scipy.stats costs ~0.3 s to import: loaded when used

    return wrap(np.degrees(circmean(np.radians(np.asarray(phases_deg, dtype=float)), high=np.pi, low=-np.pi)))


def circular_std(phases_deg):
    """Circular standard deviation (deg), sqrt(-2 ln R) with R the mean resultant length.

    For phases spread little it equals the ordinary standard deviation to first order
    (ddof 0); it does not depend on the branch any phase is given on.
    """
    from scipy.stats import circstd

    return float(np.degrees(circstd(np.radians(np.asarray(phases_deg, dtype=float)), high=np.pi, low=-np.pi)))
