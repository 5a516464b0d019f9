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

from scipy.optimize import brentq

FULLY_LIMITED_RHO = 2 / math.sqrt(4 + math.pi**2)


def _sine_segment(a, b):
    """(int sin*sin, int sin*cos) of y = sin(phi) over [a, b]."""
    return ((b - a) / 2 - (math.sin(2 * b) - math.sin(2 * a)) / 4,
            (math.sin(b) ** 2 - math.sin(a) ** 2) / 2)


def _ramp_segment(a, b, value_at_a, slope):
    """(int y sin, int y cos) of y = value_at_a + slope (phi - a) over [a, b]."""
    def primitive(phi):
        y = value_at_a + slope * (phi - a)
        return -y * math.cos(phi) + slope * math.sin(phi), y * math.sin(phi) + slope * math.cos(phi)
    (s1, c1), (s0, c0) = primitive(b), primitive(a)
    return s1 - s0, c1 - c0


def rate_limiter_df(amplitude, omega, rate_limit):
    """Describing function N of the ideal rate limiter.

    Parameters
    ----------
    amplitude : float
        Input sine amplitude a (rad for a tilt angle).
    omega : float
        Frequency (rad/s).
    rate_limit : float
        R, in amplitude units per second.

    Returns
    -------
    complex
        Output fundamental over input (1 when a omega <= R).
    """
    if amplitude * omega <= rate_limit:
        return complex(1.0)
    rho = rate_limit / (amplitude * omega)
    if rho <= FULLY_LIMITED_RHO:
        peak = math.pi - math.asin(rho * math.pi / 2)
        return 4 * rho / math.pi * complex(math.cos(peak - math.pi / 2), -math.sin(peak - math.pi / 2))
    depart = -math.acos(rho)
    rejoin = brentq(lambda p: math.sin(p) - math.sin(depart) - rho * (p - depart), 0.0, math.pi + depart,
                    xtol=1e-15)
    parts = [_ramp_segment(depart, rejoin, math.sin(depart), rho),
             _sine_segment(rejoin, math.pi + depart),
             _ramp_segment(math.pi + depart, math.pi + rejoin, -math.sin(depart), -rho),
             _sine_segment(math.pi + rejoin, 2 * math.pi + depart)]
    b1 = sum(p[0] for p in parts) / math.pi
    a1 = sum(p[1] for p in parts) / math.pi
    return complex(b1, a1)
