"""Washout filter polynomials (numerator, denominator in descending powers of s).

One source for the python-control blocks and the fast engine's discretisation.
"""

import numpy as np


def highpass(axis):
    """HP(s) = s^2 / (s^2 + 2 zeta omega_n s + omega_n^2), times s / (s + omega_b) if omega_b > 0.

    Parameters
    ----------
    axis : dict
        ``omega_n``, ``zeta``, ``omega_b`` (rad/s, -).
    """
    num = np.array([1.0, 0.0, 0.0])
    den = np.array([1.0, 2 * axis["zeta"] * axis["omega_n"], axis["omega_n"] ** 2])
    if axis["omega_b"] > 0:
        num = np.polymul(num, [1.0, 0.0])
        den = np.polymul(den, [1.0, axis["omega_b"]])
    return num, den


def lowpass(axis):
    """Tilt low-pass LP(s) = omega_lp^2 / (s^2 + 2 zeta_lp omega_lp s + omega_lp^2)."""
    w = axis["omega_lp"]
    return np.array([w**2]), np.array([1.0, 2 * axis["zeta_lp"] * w, w**2])


def double_integrated(num, den):
    """F(s) / s^2 with the s^2 of a high-pass numerator cancelled exactly.

    The washout high-passes have at least two zeros at s = 0, so position (from
    acceleration) and angle (from angular acceleration) stay proper and bounded.
    """
    num = np.trim_zeros(np.asarray(num, dtype=float), "f")
    if len(num) < 3 or num[-1] != 0 or num[-2] != 0:
        raise ValueError("double_integrated needs a numerator with a double zero at s = 0")
    return num[:-2], np.asarray(den, dtype=float)


def frequency_response(num, den, omega):
    """Complex F(j omega) of a polynomial transfer function."""
    s = 1j * np.asarray(omega, dtype=float)
    return np.polyval(num, s) / np.polyval(den, s)
