"""The original OMCT's drives for the measurement core (:mod:`.core`), its analytic curves,
and the python-control interconnection's responses, the reference the closed form is tested
against.

The tilt paths enter the outputs linearly, so with the tilt's describing function N
H = H_full + (N_pitch - 1) (H_full - H_no_pitch_tilt) + (N_roll - 1) (H_full - H_no_roll_tilt),
where H_no_*_tilt is the same interconnection with that tilt angle set to zero.
"""

import functools

import numpy as np

from ..cueing.linear import linear_responses
from ..cueing.signal_flow import INPUTS, OUTPUTS
from .core import Excitation, Probe, analytic
from .definitions import linear_input_coefficients, output_signal, time_inputs


def _tilt_block(params, pitch=True, roll=True):
    from ..cueing.washout import static_gain  # python-control: only for the reference path

    g = params.gravity
    return static_gain(
        [[1 / g if pitch else 0.0, 0.0], [0.0, -1 / g if roll else 0.0]],
        ["lowpass_specific_force_x", "lowpass_specific_force_y"],
        ["tilt_pitch_command", "tilt_roll_command"],
        "tilt_angle",
    )


def responses_at(params, omega, describing_function=True):
    """Linear responses ``{variant: array[output, input, frequency]}`` for the full washout and,
    for the describing-function split, the two with one tilt angle removed, from the block
    transfer functions in closed form (:func:`rotorcue.cueing.linear.linear_responses`; equal to
    the interconnection's, :func:`interconnection_responses`, to 1e-9).

    Parameters
    ----------
    params : WashoutParameters
    omega : array_like
        Frequencies (rad/s).
    describing_function : bool
        False computes the full washout only (enough for the purely linear response).

    Returns
    -------
    dict
        ``{"full"[, "no_pitch_tilt", "no_roll_tilt"]: ndarray of complex, shape (9, 6, n)}``.
    """
    result = {"full": linear_responses(params, omega)}
    if describing_function:
        result["no_pitch_tilt"] = linear_responses(params, omega, pitch_tilt=False)
        result["no_roll_tilt"] = linear_responses(params, omega, roll_tilt=False)
    return result


def interconnection_responses(params, omega, describing_function=True):
    """:func:`responses_at` from the python-control interconnection (the reference; ~100x slower).

    Parameters
    ----------
    params : WashoutParameters
    omega : array_like
        Frequencies (rad/s).
    describing_function : bool
        Also the two variants with one tilt angle removed.

    Returns
    -------
    dict
        As :func:`responses_at`.
    """
    from ..cueing.washout import build_washout  # python-control: only for the reference path

    variants = {"full": None}
    if describing_function:
        variants.update(no_pitch_tilt=_tilt_block(params, pitch=False), no_roll_tilt=_tilt_block(params, roll=False))
    result = {}
    for name, block in variants.items():
        system = build_washout(params, linear=True, blocks={"tilt_angle": block} if block else None)
        result[name] = np.asarray(system.frequency_response(omega).complex).reshape(len(OUTPUTS), len(INPUTS), -1)
    return result


def unit_drive(axis, omega, gravity, variant="gravity"):
    """Washout input amplitudes ``(6, F)`` per unit base signal of an OMCT input axis (small
    angles); read-only, built once per axis, grid, gravity and variant (every OMCT of a
    process asks for the same few)."""
    omega = np.atleast_1d(np.asarray(omega, dtype=float))
    if omega.ndim > 1:  # a grid per setting, (S, F): (6, S, F), not kept
        return _drive(axis, omega, float(gravity), variant)
    return _unit_drive(axis, omega.tobytes(), float(gravity), variant)


def _drive(axis, omega, gravity, variant):
    drive = np.zeros((len(INPUTS),) + omega.shape, dtype=complex)
    for name, coefficient in linear_input_coefficients(axis, omega, gravity, variant).items():
        drive[INPUTS.index(name)] = coefficient
    return drive


@functools.lru_cache(maxsize=256)
def _unit_drive(axis, omega_bytes, gravity, variant):
    drive = _drive(axis, np.frombuffer(omega_bytes, dtype=float), gravity, variant)
    drive.setflags(write=False)
    return drive


def axis_excitation(axis, omega, amplitude, probes, gravity, variant="gravity"):
    """The original OMCT's drive of one input axis: base A sin(omega t) at each frequency.

    Parameters
    ----------
    axis : str
        Input axis (``pitch``, ``roll``, ``yaw``, ``surge``, ``sway``, ``heave``).
    omega, amplitude : array_like, shape (F,)
        Frequencies (rad/s) and base amplitudes (SI).
    probes : sequence of Probe
        Referred to ``"base"``.
    gravity : float
        m/s^2.
    variant : {"gravity", "zero", "inverted"}
        The surge input of a pitch drive (:func:`.definitions.linear_input_coefficients`).

    Returns
    -------
    Excitation
    """
    omega = np.atleast_1d(np.asarray(omega, dtype=float))
    amplitude = np.broadcast_to(np.asarray(amplitude, dtype=float), omega.shape)

    def time_signals(k, time):
        inputs, base = time_inputs(axis, amplitude[k], omega[k], time, gravity, variant)
        return inputs, {"base": base}

    return Excitation(
        omega,
        unit_drive(axis, omega, gravity, variant) * amplitude,
        {"base": amplitude + 0j},
        tuple(probes),
        time_signals,
        lambda grid: unit_drive(axis, grid, gravity, variant),
        axis,
    )


def test_probe(test, cross_output="angle"):
    """The :class:`Probe` of an OMCT test (its output signal and gain unit)."""
    output, unit = output_signal(test, cross_output)
    return Probe(test.number, output, "base", unit)


def analytic_curve(params, test, omega, amplitude=None, cross_output="angle", variant="gravity"):
    """Analytic frequency response of a test on any frequency grid (a smooth curve).

    Parameters
    ----------
    params : WashoutParameters
    test : OmctTest
    omega : array_like
        Frequencies (rad/s).
    amplitude : array_like, optional
        Base input amplitude at each frequency (SI); with it the tilt rate limiter's
        describing function is applied, without it the response is purely linear.
    cross_output : {"angle", "acceleration"}
    variant : {"gravity", "zero", "inverted"}

    Returns
    -------
    ndarray of complex
    """
    omega = np.atleast_1d(np.asarray(omega, dtype=float))
    amplitudes = np.ones_like(omega) if amplitude is None else np.broadcast_to(amplitude, omega.shape)
    probe = test_probe(test, cross_output)
    excitation = axis_excitation(test.input, omega, amplitudes, [probe], params.gravity, variant)
    return analytic([params], excitation, describing_function=amplitude is not None).values[probe.label][0]
