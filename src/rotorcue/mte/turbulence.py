"""Dryden gusts on u, w and (lateral) v, MIL-HDBK-1797 low-altitude form (reference eq. 3-10,
Table 3-1; v: 2 L_v = L_u, sigma_v = sigma_u, the spectrum form of w).

Scale lengths from altitude h in feet (the handbook's formulas), converted to metres:
L_u = h / (0.177 + 0.000823 h)^1.2, L_w = h / 2. The 1797 spectra that belong with
L_w = h / 2 (docs/design.md §11; the reference prints the 8785C form with the 1797 length):

    H_u(s) = sigma_u sqrt(2 L_u / (pi V)) / (1 + (L_u / V) s)
    H_w(s) = sigma_w sqrt(2 L_w / (pi V)) (1 + 2 sqrt(3) (L_w / V) s) / (1 + 2 (L_w / V) s)^2

driven by unit white noise (one-sided PSD 1 per rad/s), so each gust's variance is sigma^2.
Dryden needs an airspeed; hover has none, so a fictive V (45 m/s) sets the time scales.

Discretisation: exact, by covariance. Each filter is a linear SDE; its state advances by
e^{A dt} plus a Gaussian increment with the exact covariance (Van Loan), and starts from
the stationary covariance, so the record is stationary from t = 0 and its variance is
sigma^2 at any dt.
"""

import math
from dataclasses import dataclass

import numpy as np
from scipy.linalg import cholesky, expm, solve_continuous_lyapunov

from ..errors import out_of_range

FOOT = 0.3048  # m
# White noise of one-sided PSD 1 per rad/s: the output variance is
# int_0^inf |H(jw)|^2 dw = pi * (1 / (2 pi)) int_-inf^inf |H|^2 dw, and for dx = A x dt + B dW
# with E[dW dW^T] = Q dt the stationary variance is C P C^T, A P + P A^T + B Q B^T = 0,
# which equals (1 / (2 pi)) int |H|^2 dw at Q = I. So Q = pi.
NOISE_INTENSITY = math.pi


@dataclass(frozen=True)
class DrydenSettings:
    """Dryden parameters (SI except altitude, in feet as the handbook's formulas)."""

    airspeed: float = 45.0
    altitude_ft: float = 500.0
    sigma_u: float = 2.5
    sigma_w: float = 1.0
    sigma_v: float = 2.5  # lateral: sigma_v = sigma_u at low altitude (MIL-HDBK-1797)

    @property
    def length_u(self):
        """L_u (m)."""
        h = self.altitude_ft
        return h / (0.177 + 0.000823 * h) ** 1.2 * FOOT

    @property
    def length_w(self):
        """L_w (m)."""
        return self.altitude_ft / 2 * FOOT

    @property
    def length_v(self):
        """L_v (m): 2 L_v = L_u at low altitude (MIL-HDBK-1797), with the spectrum form of w."""
        return self.length_u / 2


def _check(settings):
    for name in ("airspeed", "altitude_ft"):
        value = getattr(settings, name)
        if not (math.isfinite(value) and value > 0):
            raise out_of_range(name, value, "> 0")
    if not 10 <= settings.altitude_ft <= 1000:
        raise out_of_range("altitude_ft", settings.altitude_ft, "10 <= h <= 1000 ft (low-altitude Dryden)")
    for name in ("sigma_u", "sigma_w", "sigma_v"):
        value = getattr(settings, name)
        if not (math.isfinite(value) and value >= 0):
            raise out_of_range(name, value, ">= 0")


def _state_space(settings):
    """(A, B, C) of the u filter (1 state) and the w filter (2 states), block-diagonal."""
    v = settings.airspeed
    tu, tw = settings.length_u / v, 2 * settings.length_w / v
    gain_u = settings.sigma_u * math.sqrt(2 * settings.length_u / (math.pi * v))
    gain_w = settings.sigma_w * math.sqrt(2 * settings.length_w / (math.pi * v))
    # w filter: gain (1 + sqrt(3) tw s) / (1 + tw s)^2 in controllable canonical form.
    a = np.array([[-1 / tu, 0, 0], [0, 0, 1], [0, -1 / tw**2, -2 / tw]])
    b = np.array([[1.0, 0.0], [0.0, 0.0], [0.0, 1.0]])
    c = np.array([[gain_u / tu, 0, 0], [0, gain_w / tw**2, gain_w * math.sqrt(3) * tw / tw**2]])
    return a, b, c


def dryden_spectrum(settings, omega):
    """One-sided Dryden PSDs (m^2/s^2 per rad/s) of gust_u and gust_w at ``omega``."""
    v = settings.airspeed
    lu, lw = settings.length_u, settings.length_w
    x_u, x_w = (lu * omega / v) ** 2, (2 * lw * omega / v) ** 2
    phi_u = settings.sigma_u**2 * 2 * lu / (math.pi * v) / (1 + x_u)
    phi_w = settings.sigma_w**2 * 2 * lw / (math.pi * v) * (1 + 3 * x_w) / (1 + x_w) ** 2
    return phi_u, phi_w


def dryden_gusts(time, settings=DrydenSettings(), seed=0):
    """Gust velocities gust_u, gust_w (m/s) on the evenly spaced ``time`` grid.

    Parameters
    ----------
    time : ndarray
    settings : DrydenSettings
    seed : int
        Random seed; the same seed gives the same record.

    Returns
    -------
    ndarray, shape (len(time), 2)
    """
    _check(settings)
    if not (isinstance(seed, (int, np.integer)) and seed >= 0):
        raise out_of_range("seed", seed, "an integer >= 0")
    dt = float(time[1] - time[0])
    a, b, c = _state_space(settings)
    n = a.shape[0]
    q = b @ b.T * NOISE_INTENSITY
    block = np.zeros((2 * n, 2 * n))
    block[:n, :n], block[:n, n:], block[n:, n:] = -a, q, a.T
    van_loan = expm(block * dt)
    phi = van_loan[n:, n:].T
    covariance = phi @ van_loan[:n, n:]
    stationary = solve_continuous_lyapunov(a, -q)
    rng = np.random.default_rng(seed)
    root = cholesky(covariance + 1e-300 * np.eye(n), lower=True)
    state = cholesky(stationary, lower=True) @ rng.standard_normal(n)
    gusts = np.empty((len(time), 2))
    for k in range(len(time)):
        gusts[k] = c @ state
        state = phi @ state + root @ rng.standard_normal(n)
    return gusts


def dryden_lateral_spectrum(settings, omega):
    """One-sided Dryden PSD (m^2/s^2 per rad/s) of gust_v: the w form with L_v and sigma_v,
    sigma_v^2 (2 L_v / (pi V)) (1 + 3 x) / (1 + x)^2, x = (2 L_v omega / V)^2."""
    v, lv = settings.airspeed, settings.length_v
    x = (2 * lv * np.asarray(omega, dtype=float) / v) ** 2
    return settings.sigma_v**2 * 2 * lv / (math.pi * v) * (1 + 3 * x) / (1 + x) ** 2


def dryden_lateral_gusts(time, settings=DrydenSettings(), seed=0):
    """The lateral gust velocity gust_v (m/s) on the evenly spaced ``time`` grid, discretised
    exactly as :func:`dryden_gusts` (Van Loan covariance, stationary start), from its own seed
    stream (``numpy.random.SeedSequence([seed, 1])``) so that adding it leaves u and w unchanged.

    Parameters
    ----------
    time : ndarray
    settings : DrydenSettings
    seed : int

    Returns
    -------
    ndarray, shape (len(time),)
    """
    _check(settings)
    if not (isinstance(seed, (int, np.integer)) and seed >= 0):
        raise out_of_range("seed", seed, "an integer >= 0")
    v = settings.airspeed
    tv = 2 * settings.length_v / v
    gain = settings.sigma_v * math.sqrt(2 * settings.length_v / (math.pi * v))
    a = np.array([[0.0, 1.0], [-1 / tv**2, -2 / tv]])
    b = np.array([[0.0], [1.0]])
    c = np.array([gain / tv**2, gain * math.sqrt(3) * tv / tv**2])
    dt = float(time[1] - time[0])
    q = b @ b.T * NOISE_INTENSITY
    block = np.zeros((4, 4))
    block[:2, :2], block[:2, 2:], block[2:, 2:] = -a, q, a.T
    van_loan = expm(block * dt)
    phi = van_loan[2:, 2:].T
    root = cholesky(phi @ van_loan[:2, 2:] + 1e-300 * np.eye(2), lower=True)
    rng = np.random.default_rng(np.random.SeedSequence([seed, 1]))
    state = cholesky(solve_continuous_lyapunov(a, -q), lower=True) @ rng.standard_normal(2)
    noise = rng.standard_normal((len(time), 2))
    gust = np.empty(len(time))
    for k in range(len(time)):
        gust[k] = c @ state
        state = phi @ state + root @ noise[k]
    return gust
