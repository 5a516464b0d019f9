"""Analytic OMCT: frequency response of the linear washout, with the tilt rate limiter as
its describing function and the actuator stroke predicted from the linear pose response.

The tilt paths enter the outputs linearly, so with the tilt's describing function N
H = H_full + (N_pitch - 1) (H_full - H_no_pitch_tilt) + (N_roll - 1) (H_full - H_no_roll_tilt),
where H_no_*_tilt is the same interconnection with that tilt angle set to zero.
"""
from functools import lru_cache

import numpy as np

from ..cueing.filters import frequency_response, lowpass
from ..cueing.hexapod import actuator_lengths
from ..cueing.washout import INPUTS, OUTPUTS, build_washout, static_gain
from .definitions import linear_input_coefficients, output_signal
from .describing import rate_limiter_df
from .outputs import linear_combination

POSE = ("simulator_x", "simulator_y", "simulator_z", "simulator_roll", "simulator_pitch", "simulator_yaw")
_PHASES = np.linspace(0, 2 * np.pi, 73)[:-1]  # 5 deg steps over a period for the stroke extremes


def _tilt_block(params, pitch=True, roll=True):
    g = params.gravity
    return static_gain([[1 / g if pitch else 0.0, 0.0], [0.0, -1 / g if roll else 0.0]],
                   ["lowpass_specific_force_x", "lowpass_specific_force_y"], ["tilt_pitch", "tilt_roll"],
                   "tilt_angle")


def responses_at(params, omega):
    """Linear responses ``{variant: array[output, input, frequency]}`` for the full interconnection
    and the two with one tilt angle removed (for the describing-function split)."""
    variants = {"full": None, "no_pitch_tilt": _tilt_block(params, pitch=False),
                "no_roll_tilt": _tilt_block(params, roll=False)}
    result = {}
    for name, block in variants.items():
        system = build_washout(params, linear=True, blocks={"tilt_angle": block} if block else None)
        result[name] = np.asarray(system.frequency_response(omega).complex).reshape(len(OUTPUTS), len(INPUTS), -1)
    return result


def tilt_amplitudes(params, axis, omega, amplitude, variant="gravity"):
    """Amplitude (rad) of the pitch and roll tilt commands for a test input (small angles)."""
    coefficients = linear_input_coefficients(axis, omega, params.gravity, variant)
    pitch = roll = 0.0
    for name, c in coefficients.items():
        if name == "specific_force_x":
            lp = frequency_response(*lowpass(params.axes["surge"]), omega)
            pitch = abs(lp * params.axes["surge"]["gain"] * c * amplitude / params.gravity)
        if name == "specific_force_y":
            lp = frequency_response(*lowpass(params.axes["sway"]), omega)
            roll = abs(lp * params.axes["sway"]["gain"] * c * amplitude / params.gravity)
    return float(pitch), float(roll)


def analytic_point(responses, params, k, omega, axis, amplitude, outputs, variant="gravity"):
    """Complex responses of several output signals to one test input at frequency index k.

    Parameters
    ----------
    responses : dict
        From :func:`responses_at`.
    amplitude : float or None
        Base input amplitude (SI); ``None`` gives the purely linear response (no
        describing function, no pose).

    Returns
    -------
    values : dict
        ``{output signal: complex gain}`` per unit base input, describing function applied.
    pose : ndarray of complex, shape (6,)
        Pose amplitudes (m, rad) for the stroke prediction.
    rate_limited : bool
    """
    full = responses["full"][..., k]
    h = full
    limited = False
    if amplitude is not None:
        pitch_amp, roll_amp = tilt_amplitudes(params, axis, omega, amplitude, variant)
        n_pitch = rate_limiter_df(pitch_amp, omega, params.rate_limit)
        n_roll = rate_limiter_df(roll_amp, omega, params.rate_limit)
        h = (full + (n_pitch - 1) * (full - responses["no_pitch_tilt"][..., k])
             + (n_roll - 1) * (full - responses["no_roll_tilt"][..., k]))
        limited = max(pitch_amp, roll_amp) * omega > params.rate_limit
    drive = np.zeros(len(INPUTS), dtype=complex)
    for name, c in linear_input_coefficients(axis, omega, params.gravity, variant).items():
        drive[INPUTS.index(name)] = c
    per_output = h @ drive
    values = {}
    for output in outputs:
        combo = linear_combination(output, omega, params.gravity)
        values[output] = sum(coef * per_output[OUTPUTS.index(name)] for name, coef in combo.items())
    pose = np.array([per_output[OUTPUTS.index(name)] for name in POSE]) * (amplitude or 0.0)
    return values, pose, bool(limited)


def predicted_lengths(geometry, pose_amplitude):
    """Actuator length range over one period of the linear pose Im(P exp(j phi))."""
    poses = np.imag(pose_amplitude[None, :] * np.exp(1j * _PHASES)[:, None])
    lengths = actuator_lengths(geometry, poses)
    return float(lengths.min()), float(lengths.max())


def analytic_curve(params, test, omega, amplitude=None, cross_output="angle", variant="gravity"):
    """Analytic frequency response of a test on any frequency grid (a smooth curve).

    Parameters
    ----------
    amplitude : array_like, optional
        Base input amplitude at each frequency (SI); with it the tilt rate limiter's
        describing function is applied, without it the response is purely linear.

    Returns
    -------
    ndarray of complex
    """
    omega = np.atleast_1d(np.asarray(omega, dtype=float))
    amplitudes = [None] * len(omega) if amplitude is None else np.broadcast_to(amplitude, omega.shape)
    responses = responses_at(params, omega)
    output, _ = output_signal(test, cross_output)
    return np.array([analytic_point(responses, params, k, w, test.input, a, [output], variant)[0][output]
                     for k, (w, a) in enumerate(zip(omega, amplitudes))])
