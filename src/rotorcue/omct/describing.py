"""Describing function of the ideal rate limiter (amplitude- and frequency-dependent).

Input a sin(phi), phi = omega t; output slope limited to R, i.e. dy/dphi = +/- rho a with
rho = R / (a omega). Steady state, in units of a:

* rho >= 1: the limit never acts, N = 1.
* 2 / sqrt(4 + pi^2) < rho < 1 (partly limited): the output leaves the input where the
  input slope reaches the limit, phi_d = -arccos(rho), ramps at +rho, rejoins the input at
  phi_m (sin phi_m = sin phi_d + rho (phi_m - phi_d)), follows it to phi_d + pi; mirrored
  for the second half period.
* rho <= 2 / sqrt(4 + pi^2) (fully limited): a triangle wave of slope +/- rho whose peaks,
  rho pi / 2, lie on the input at phi_p = pi - asin(rho pi / 2):
  N = (4 rho / pi) exp(-j (phi_p - pi / 2)).

N is the first Fourier coefficient of the output over the input, b1 + j a1, integrated
exactly over the piecewise sine/ramp waveform.
"""

import math

import numpy as np

from ..errors import out_of_range

FULLY_LIMITED_RHO = 2 / math.sqrt(4 + math.pi**2)
_BISECTIONS = 64  # halves the rejoin bracket (< pi) to below 1e-16 rad


def _sine_segment(a, b):
    """(int sin*sin, int sin*cos) of y = sin(phi) over [a, b]."""
    return ((b - a) / 2 - (np.sin(2 * b) - np.sin(2 * a)) / 4, (np.sin(b) ** 2 - np.sin(a) ** 2) / 2)


def _ramp_segment(a, b, value_at_a, slope):
    """(int y sin, int y cos) of y = value_at_a + slope (phi - a) over [a, b]."""

    def primitive(phi):
        y = value_at_a + slope * (phi - a)
        return -y * np.cos(phi) + slope * np.sin(phi), y * np.sin(phi) + slope * np.cos(phi)

    (s1, c1), (s0, c0) = primitive(b), primitive(a)
    return s1 - s0, c1 - c0


def _rejoin(rho, depart):
    """phi_m in (0, pi + phi_d) with sin phi_m = sin phi_d + rho (phi_m - phi_d), by bisection
    (vectorised; the function is positive at 0 and negative at pi + phi_d). In place, sin phi_d
    once, and f > 0 tested as sin phi - sin phi_d > rho (phi - phi_d) (the same test: a difference
    of two doubles is zero only where they are equal): the same bracket to the bit, a third faster."""
    low, high = np.zeros_like(rho), np.pi + depart
    sin_depart = np.sin(depart)
    middle, left, right = np.empty_like(rho), np.empty_like(rho), np.empty_like(rho)
    positive = np.empty(rho.shape, dtype=bool)
    for _ in range(_BISECTIONS):
        np.add(low, high, out=middle)
        np.multiply(middle, 0.5, out=middle)
        np.subtract(np.sin(middle, out=left), sin_depart, out=left)
        np.multiply(rho, np.subtract(middle, depart, out=right), out=right)
        np.greater(left, right, out=positive)
        np.copyto(low, middle, where=positive)
        np.logical_not(positive, out=positive)
        np.copyto(high, middle, where=positive)
    return 0.5 * (low + high)


def _rejoin_newton(rho, depart):
    """:func:`_rejoin` by Newton's method from pi + phi_d, about six times faster. On [0, pi]
    f(phi) = sin phi - sin phi_d - rho (phi - phi_d) is concave (f'' = -sin phi <= 0), and
    f(pi + phi_d) = 2 sqrt(1 - rho^2) - rho pi < 0 for every partly limited rho, so from there each
    step lands between the root and the last iterate: the iterates fall monotonically onto the
    root, and an element stops once its step is below 1e-12 rad (at most 46 steps over 200,000
    values of rho, the most near rho = 1, where the root is a near-double one). A step that rounding
    would carry out of the bracket (-phi_d, pi + phi_d], where f' = cos phi - rho nears zero with
    phi, or that is not a number, hands that element to the bisection. The describing function does
    not move to first order with phi_m (the ramp meets the sine there), so it is the bisection's to
    rounding (6e-16 relative at most over those 200,000; ``tests/test_omct.py`` holds 2e-15); the
    bisection stays the one-call path's, whose bits the reports hold."""
    rejoin = np.pi + depart
    sin_depart = np.sin(depart)
    active = np.arange(rho.size)
    astray = []
    while active.size:
        x, r, d = rejoin[active], rho[active], depart[active]
        step = (np.sin(x) - sin_depart[active] - r * (x - d)) / (np.cos(x) - r)
        after = x - step
        inside = (after > -d) & (after <= np.pi + d)  # False for nan too
        astray.append(active[~inside])
        rejoin[active[inside]] = after[inside]
        active = active[inside & (step > 1e-12)]  # a step below the bound: that element is done
    astray = np.concatenate(astray)
    if astray.size:
        rejoin[astray] = _rejoin(rho[astray], depart[astray])
    return rejoin


def _partly_limited(rho, rejoin="bisection"):
    depart = -np.arccos(rho)
    rejoin = (_rejoin if rejoin == "bisection" else _rejoin_newton)(rho, depart)
    parts = [
        _ramp_segment(depart, rejoin, np.sin(depart), rho),
        _sine_segment(rejoin, np.pi + depart),
        _ramp_segment(np.pi + depart, np.pi + rejoin, -np.sin(depart), -rho),
        _sine_segment(np.pi + rejoin, 2 * np.pi + depart),
    ]
    return (sum(p[0] for p in parts) + 1j * sum(p[1] for p in parts)) / np.pi


REJOINS = ("bisection", "newton")


def rate_limiter_df(amplitude, omega, rate_limit, rejoin="bisection"):
    """Describing function N of the ideal rate limiter, vectorised.

    Parameters
    ----------
    amplitude : float or array_like
        Input sine amplitude a (rad for a tilt angle), >= 0.
    omega : float or array_like
        Frequency (rad/s), > 0.
    rate_limit : float or array_like
        R, in amplitude units per second, > 0.
    rejoin : {"bisection", "newton"}
        How the partly limited branch finds where the output rejoins the input: 64 bisections
        (the one-call OMCT's) or Newton's method (:func:`_rejoin_newton`; the batch's), equal to
        rounding.

    Returns
    -------
    complex or ndarray of complex
        Output fundamental over input (1 where a omega <= R), broadcast over the arguments.
    """
    if rejoin not in REJOINS:
        raise out_of_range("rejoin", rejoin, " | ".join(REJOINS))
    a, w, r = np.broadcast_arrays(*(np.asarray(x, dtype=float) for x in (amplitude, omega, rate_limit)))
    with np.errstate(divide="ignore", invalid="ignore"):
        rho = np.where(a * w > r, r / (a * w), 1.0)
    result = np.ones(rho.shape, dtype=complex)
    full = rho <= FULLY_LIMITED_RHO
    if full.any():
        # Triangle wave: N = (4 rho / pi) exp(-j (phi_p - pi / 2)), phi_p = pi - asin(rho pi / 2).
        lag = np.pi / 2 - np.arcsin(rho[full] * np.pi / 2)
        result[full] = 4 * rho[full] / np.pi * np.exp(-1j * lag)
    partly = (rho < 1.0) & ~full
    if partly.any():
        result[partly] = _partly_limited(rho[partly], rejoin)
    return complex(result) if result.ndim == 0 else result
