"""Vestibular models and perception thresholds (reference section 2-2-1, eq. 2-1, 2-2).

* Otolith, specific force in, perceived specific force out:
  H_OTO = (1 + s) / ((1 + 0.5 s)(1 + 0.016 s)), unit gain at DC.
* Semicircular canals, angular velocity in: H_SCC = s (1 + 0.11 s) / ((1 + 5.9 s)(1 + 0.005 s)).
  Between 1/5.9 and 1/0.11 rad/s it is a rate sensor of gain 1/5.9; we report perceived
  rate as 5.9 H_SCC (unit mid-band gain) so it compares with rate thresholds.
* Thresholds quoted there: 0.05 m/s^2 specific force; 0.1 to 0.5 deg/s angular velocity.
* A sustained angular acceleration alpha is a ramp in rate, alpha / s^2; through 5.9 H_SCC the
  final value theorem gives a steady perceived rate 5.9 alpha (the canal's long time constant
  times alpha). So the rate thresholds correspond to sustained accelerations of threshold / 5.9 s:
  0.017 to 0.085 deg/s^2 (:data:`ANGULAR_ACCELERATION_THRESHOLD`).
"""

import math

import control as ct
import numpy as np

from ..errors import out_of_range

SPECIFIC_FORCE_THRESHOLD = 0.05  # m/s^2
ANGULAR_RATE_THRESHOLD = (math.radians(0.1), math.radians(0.5))  # rad/s, low and high estimates
CANAL_LONG_TIME_CONSTANT = 5.9  # s, eq. 2-2
# rad/s^2: the sustained angular accelerations perceived at the rate thresholds (module docstring)
ANGULAR_ACCELERATION_THRESHOLD = tuple(t / CANAL_LONG_TIME_CONSTANT for t in ANGULAR_RATE_THRESHOLD)


def otolith():
    """Otolith model, eq. 2-1 (specific force -> perceived specific force)."""
    return ct.tf(
        [1.0, 1.0],
        np.polymul([0.5, 1.0], [0.016, 1.0]),
        inputs="specific_force",
        outputs="perceived_specific_force",
        name="otolith",
    )


def semicircular_canal():
    """Canal model, eq. 2-2 scaled by 5.9 (angular velocity -> perceived angular velocity)."""
    tau = CANAL_LONG_TIME_CONSTANT
    return ct.tf(
        tau * np.polymul([1.0, 0.0], [0.11, 1.0]),
        np.polymul([tau, 1.0], [0.005, 1.0]),
        inputs="angular_velocity",
        outputs="perceived_angular_velocity",
        name="semicircular_canal",
    )


def exceeds_threshold(time, signal, organ, threshold=None):
    """Whether the perceived signal ever exceeds the perception threshold.

    Parameters
    ----------
    time : array_like
        Sample times (s).
    signal : array_like
        Specific-force deviation from rest (m/s^2) for ``"otolith"``; angular velocity
        (rad/s) for ``"semicircular_canal"``.
    organ : {"otolith", "semicircular_canal"}
    threshold : float, optional
        Default 0.05 m/s^2, or the low estimate 0.1 deg/s for the canals.

    Returns
    -------
    exceeded : bool
    peak : float
        Largest absolute perceived value.
    """
    models = {
        "otolith": (otolith, SPECIFIC_FORCE_THRESHOLD),
        "semicircular_canal": (semicircular_canal, ANGULAR_RATE_THRESHOLD[0]),
    }
    if organ not in models:
        raise out_of_range("organ", organ, " or ".join(models))
    factory, default = models[organ]
    perceived = ct.forced_response(factory(), T=np.asarray(time, float), U=np.asarray(signal, float)).outputs
    peak = float(np.max(np.abs(perceived)))
    return peak > (default if threshold is None else threshold), peak
