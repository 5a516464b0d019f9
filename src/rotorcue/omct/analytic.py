"""Analytic OMCT: frequency response of the linear washout, with the tilt rate limiter as
its describing function and the actuator stroke predicted from the linear pose response.

The tilt paths enter the outputs linearly, so with the tilt's describing function N
H = H_full + (N_pitch - 1) (H_full - H_no_pitch_tilt) + (N_roll - 1) (H_full - H_no_roll_tilt),
where H_no_*_tilt is the same interconnection with that tilt angle set to zero.
"""

import numpy as np

from ..cueing.filters import frequency_response, lowpass
from ..cueing.hexapod import actuator_lengths
from ..cueing.linear import linear_responses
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


def responses_at(params, omega, describing_function=True):
    """Linear responses ``{variant: array[output, input, frequency]}`` for the full washout and,
    for the describing-function split, the two with one tilt angle removed, from the block
    transfer functions in closed form (:func:`rotorcue.cueing.linear.linear_responses`; equal to
    the interconnection's, :func:`interconnection_responses`, to 1e-9).

    Parameters
    ----------
    describing_function : bool
        False computes the full washout only (enough for the purely linear response).
    """
    result = {"full": linear_responses(params, omega)}
    if describing_function:
        result["no_pitch_tilt"] = linear_responses(params, omega, pitch_tilt=False)
        result["no_roll_tilt"] = linear_responses(params, omega, roll_tilt=False)
    return result


def interconnection_responses(params, omega, describing_function=True):
    """:func:`responses_at` from the python-control interconnection (the reference; ~100x slower)."""
    variants = {"full": None}
    if describing_function:
        variants.update(no_pitch_tilt=_tilt_block(params, pitch=False), no_roll_tilt=_tilt_block(params, roll=False))
    result = {}
    for name, block in variants.items():
        system = build_washout(params, linear=True, blocks={"tilt_angle": block} if block else None)
        result[name] = np.asarray(system.frequency_response(omega).complex).reshape(len(OUTPUTS), len(INPUTS), -1)
    return result


def tilt_amplitudes(params, drive, omega):
    """Amplitude (rad) of the pitch and roll tilt commands for a drive (small angles).

    Parameters
    ----------
    drive : dict
        ``{washout input: complex amplitude (SI)}``.
    """
    amplitudes = []
    for axis, name in (("surge", "specific_force_x"), ("sway", "specific_force_y")):
        lp = frequency_response(*lowpass(params.axes[axis]), omega)
        amplitudes.append(float(abs(lp * params.axes[axis]["gain"] * drive.get(name, 0.0) / params.gravity)))
    return tuple(amplitudes)


def drive_for(axis, omega, amplitude, gravity, variant="gravity"):
    """OMCT drive ``{washout input: complex amplitude}`` of one input axis (small angles)."""
    return {name: c * amplitude for name, c in linear_input_coefficients(axis, omega, gravity, variant).items()}


def analytic_point(responses, params, k, omega, drive, outputs, describing_function=True):
    """Complex output amplitudes for a (multi-input) sinusoidal drive at frequency index k.

    Parameters
    ----------
    responses : dict
        From :func:`responses_at`.
    drive : dict
        ``{washout input: complex amplitude (SI)}``, all inputs at ``omega`` (superposed).
    outputs : list of str
        OMCT output signals (:mod:`.outputs`).
    describing_function : bool
        Apply the tilt rate limiter's describing function at the drive's tilt amplitude.

    Returns
    -------
    values : dict
        ``{output signal: complex amplitude}``.
    pose : ndarray of complex, shape (6,)
        Pose amplitudes (m, rad) for the stroke prediction.
    rate_limited : bool
    """
    full = responses["full"][..., k]
    h = full
    limited = False
    if describing_function:
        pitch_amp, roll_amp = tilt_amplitudes(params, drive, omega)
        n_pitch = rate_limiter_df(pitch_amp, omega, params.rate_limit)
        n_roll = rate_limiter_df(roll_amp, omega, params.rate_limit)
        h = (full + (n_pitch - 1) * (full - responses["no_pitch_tilt"][..., k])
             + (n_roll - 1) * (full - responses["no_roll_tilt"][..., k]))
        limited = max(pitch_amp, roll_amp) * omega > params.rate_limit
    vector = np.zeros(len(INPUTS), dtype=complex)
    for name, value in drive.items():
        vector[INPUTS.index(name)] = value
    per_output = h @ vector
    values = {}
    for output in outputs:
        combo = linear_combination(output, omega, params.gravity)
        values[output] = sum(coef * per_output[OUTPUTS.index(name)] for name, coef in combo.items())
    pose = np.array([per_output[OUTPUTS.index(name)] for name in POSE])
    return values, pose, bool(limited)


def linear_test_curve(full, params, axis, output, omega, variant="gravity"):
    """Linear response of one OMCT output to a unit drive of ``axis`` on a frequency grid,
    vectorised (no describing function).

    Parameters
    ----------
    full : ndarray, shape (9, 6, n)
        ``responses_at(...)["full"]`` on ``omega``.
    """
    omega = np.asarray(omega, dtype=float)
    drive = np.zeros((len(INPUTS), omega.size), dtype=complex)
    for name, coefficient in linear_input_coefficients(axis, omega, params.gravity, variant).items():
        drive[INPUTS.index(name)] = coefficient
    per_output = np.einsum("oik,ik->ok", full, drive)
    return sum(np.asarray(coef) * per_output[OUTPUTS.index(name)]
               for name, coef in linear_combination(output, omega, params.gravity).items())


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
    amplitudes = np.ones_like(omega) if amplitude is None else np.broadcast_to(amplitude, omega.shape)
    responses = responses_at(params, omega, describing_function=amplitude is not None)
    output, _ = output_signal(test, cross_output)
    result = []
    for k, (w, a) in enumerate(zip(omega, amplitudes)):
        drive = drive_for(test.input, w, a, params.gravity, variant)
        values, _, _ = analytic_point(responses, params, k, w, drive, [output], amplitude is not None)
        result.append(values[output] / a)
    return np.array(result)
