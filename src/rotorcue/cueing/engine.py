"""Fast time-domain engine for the nonlinear classical washout.

The washout is feed-forward (rotational channel -> attitude -> translational
channel, no loop back), so each linear block filters a whole record at once and
the static nonlinearities (asin, frame rotations) act on whole arrays; only the
tilt rate limiter needs a per-sample rule (see :mod:`.rate_limiter`).

Discretisation: first-order hold (triangle hold) of every linear block, exact for
inputs linear between samples, which is also how python-control's
``input_output_response`` interpolates sampled input; so the two agree up to
the solver tolerance and the rate limiter's discretisation.
"""
from functools import cached_property, lru_cache

import numpy as np
from scipy.signal import cont2discrete, lfilter

from ..errors import RotorcueError, out_of_range
from .filters import double_integrated, highpass, lowpass
from .parameters import ROTATIONAL_AXES, TRANSLATIONAL_AXES
from .rate_limiter import rate_limit
from .rotations import body_from_inertial, to_body, to_inertial
from .washout import ANGULAR_ACCELERATIONS, SPECIFIC_FORCES

MIN_SAMPLE_RATE = 100.0  # Hz
_XYZ = ("x", "y", "z")


def discretise(num, den, dt):
    """FOH discretisation of a continuous transfer function -> (b, a) for ``lfilter``."""
    return _discretise(tuple(np.asarray(num, float)), tuple(np.asarray(den, float)), float(dt))


@lru_cache(maxsize=512)
def _discretise(num, den, dt):
    # Sweeps rebuild engines with the same filters many times; the discretisation is pure.
    b, a, _ = cont2discrete((np.array(num), np.array(den)), dt, method="foh")
    return np.ravel(b), np.ravel(a)


class WashoutEngine:
    """The nonlinear washout on sampled records.

    Parameters
    ----------
    params : WashoutParameters
    dt : float
        Sample interval (s); at most 1/100 s.
    rate_limiter : bool
        Apply the tilt rate limiter (``False`` bypasses it).
    pilot_offset : array_like, shape (3,)
        Pilot eye from the upper-gimbal centroid, simulator body axes (m, z down). The
        specific force there adds alpha x r + omega x (omega x r), with the body rates of
        the simulator attitude (time domain only; the analytic model is at the centroid).
    """

    def __init__(self, params, dt, rate_limiter=True, pilot_offset=(0.0, 0.0, 0.0)):
        if not (np.isfinite(dt) and 0 < dt <= (1 + 1e-9) / MIN_SAMPLE_RATE):
            raise out_of_range("dt", dt, f"0 < dt <= {1 / MIN_SAMPLE_RATE} s (>= {MIN_SAMPLE_RATE:g} Hz)")
        offset = np.asarray(pilot_offset, dtype=float)
        if offset.shape != (3,) or not np.all(np.isfinite(offset)):
            raise out_of_range("pilot_offset", pilot_offset, "three finite numbers (m)")
        self.params, self.dt, self.rate_limiter, self.pilot_offset = params, float(dt), rate_limiter, offset

    @cached_property
    def _filters(self):
        f = {}
        for axis in ROTATIONAL_AXES + TRANSLATIONAL_AXES:
            num, den = highpass(self.params.axes[axis])
            f[f"highpass_{axis}"] = discretise(num, den, self.dt)
            f[f"integrated_{axis}"] = discretise(*double_integrated(num, den), self.dt)
        for axis in ("surge", "sway"):
            f[f"lowpass_{axis}"] = discretise(*lowpass(self.params.axes[axis]), self.dt)
        return f

    def _filter(self, name, signal):
        if not np.any(signal):
            return np.zeros(np.shape(signal))  # a channel at rest stays at rest (zero initial state)
        b, a = self._filters[name]
        return lfilter(b, a, signal, axis=-1)

    def _tilt(self, lowpass_force, sign, name):
        ratio = lowpass_force / self.params.gravity
        worst = np.max(np.abs(ratio))
        if worst > 1:
            raise RotorcueError(f"tilt coordination {name}: low-passed specific force reaches {worst:.3g} g; "
                                "valid: below 1 g (asin undefined)")
        command = sign * np.arcsin(ratio)
        if not self.rate_limiter:
            return command, np.zeros(command.shape[:-1], dtype=bool)
        flat = command.reshape(-1, command.shape[-1])
        results = [rate_limit(row, self.params.rate_limit * self.dt) for row in flat]
        limited = np.array([r[0] for r in results]).reshape(command.shape)
        active = np.array([r[1] for r in results]).reshape(command.shape[:-1])
        return limited, active

    def run(self, inputs):
        """Simulate the washout.

        Parameters
        ----------
        inputs : dict of ndarray
            Aircraft signals at the pilot reference point, each shape (..., n), sampled
            every ``dt`` from rest: ``specific_force_x/y/z`` (m/s^2; a missing
            ``specific_force_z`` is -g, others 0) and ``roll/pitch/yaw_acceleration``
            (rad/s^2). Leading dimensions are a batch.

        Returns
        -------
        dict of ndarray
            ``simulator_specific_force_x/y/z`` (m/s^2), ``simulator_roll/pitch/yaw`` (rad),
            ``simulator_roll/pitch/yaw_acceleration`` (rad/s^2), ``simulator_x/y/z`` (m,
            from neutral, z down), ``tilt_pitch``, ``tilt_roll`` (rad) and
            ``rate_limited`` (bool per batch entry).
        """
        unknown = set(inputs) - set(SPECIFIC_FORCES + ANGULAR_ACCELERATIONS)
        if unknown:
            raise RotorcueError(f"unknown washout input(s) {sorted(unknown)}; "
                                f"valid: {list(SPECIFIC_FORCES + ANGULAR_ACCELERATIONS)}")
        shape = np.shape(next(iter(inputs.values())))
        g, axes = self.params.gravity, self.params.axes
        rest = {"specific_force_x": 0.0, "specific_force_y": 0.0, "specific_force_z": -g}
        signals = {}
        for name in SPECIFIC_FORCES + ANGULAR_ACCELERATIONS:
            value = np.asarray(inputs.get(name, rest.get(name, 0.0)), dtype=float)
            signal = np.broadcast_to(value, shape)
            if not np.all(np.isfinite(signal)):
                raise RotorcueError(f"washout input {name} contains non-finite values")
            signals[name] = signal
        # Scaled specific-force deviation from rest, f_s - f_rest = K (f - f_rest).
        scaled_dev = np.stack([axes[a]["gain"] * (signals[f] - rest[f])
                               for a, f in zip(TRANSLATIONAL_AXES, SPECIFIC_FORCES)], axis=-1)
        out = {}
        angles = {}
        for axis, name in zip(ROTATIONAL_AXES, ANGULAR_ACCELERATIONS):
            scaled = axes[axis]["gain"] * signals[name]
            out[f"simulator_{axis}_acceleration"] = self._filter(f"highpass_{axis}", scaled)
            angles[axis] = self._filter(f"integrated_{axis}", scaled)
        tilt_pitch, pitch_limited = self._tilt(self._filter("lowpass_surge", scaled_dev[..., 0]), 1.0, "pitch")
        tilt_roll, roll_limited = self._tilt(self._filter("lowpass_sway", scaled_dev[..., 1]), -1.0, "roll")
        roll, pitch, yaw = angles["roll"] + tilt_roll, angles["pitch"] + tilt_pitch, angles["yaw"]
        # Tilt contributes its own angular acceleration (second difference of the limited angle).
        out["simulator_pitch_acceleration"] = out["simulator_pitch_acceleration"] + _second_derivative(tilt_pitch, self.dt)
        out["simulator_roll_acceleration"] = out["simulator_roll_acceleration"] + _second_derivative(tilt_roll, self.dt)
        gravity = np.array([0.0, 0.0, g])
        scaled_force = scaled_dev + np.array([0.0, 0.0, -g])
        attitude = body_from_inertial(roll, pitch, yaw)
        # a_I = L_IS(beta_T) f_s + g; beta_T per structure (washout.translational_attitude).
        rotating = attitude if self.params.structure == "reid-nahon" else body_from_inertial(
            angles["roll"], angles["pitch"], angles["yaw"])
        inertial = to_inertial(scaled_force, matrix=rotating) + gravity
        acceleration = np.empty_like(inertial)
        for i, (axis, c) in enumerate(zip(TRANSLATIONAL_AXES, _XYZ)):
            acceleration[..., i] = self._filter(f"highpass_{axis}", inertial[..., i])
            out[f"simulator_{c}"] = self._filter(f"integrated_{axis}", inertial[..., i])
        specific_force = to_body(acceleration - gravity, matrix=attitude)  # f_sim = L_SI (a_sim - g)
        if np.any(self.pilot_offset):
            specific_force = specific_force + self._offset_terms(roll, pitch, yaw)
        for i, c in enumerate(_XYZ):
            out[f"simulator_specific_force_{c}"] = specific_force[..., i]
        out.update(simulator_roll=roll, simulator_pitch=pitch, simulator_yaw=yaw, tilt_pitch=tilt_pitch,
                   tilt_roll=tilt_roll, rate_limited=pitch_limited | roll_limited)
        return out


    def _offset_terms(self, roll, pitch, yaw):
        """alpha x r + omega x (omega x r) at the pilot eye, body rates from the Euler angles:
        p = phi' - psi' sin(theta), q = theta' cos(phi) + psi' sin(phi) cos(theta),
        r = -theta' sin(phi) + psi' cos(phi) cos(theta)."""
        d = lambda x: np.gradient(x, self.dt, axis=-1)  # noqa: E731
        droll, dpitch, dyaw = d(roll), d(pitch), d(yaw)
        rates = np.stack([droll - dyaw * np.sin(pitch),
                          dpitch * np.cos(roll) + dyaw * np.sin(roll) * np.cos(pitch),
                          -dpitch * np.sin(roll) + dyaw * np.cos(roll) * np.cos(pitch)], axis=-1)
        accelerations = np.gradient(rates, self.dt, axis=-2)
        r = np.broadcast_to(self.pilot_offset, rates.shape)
        return np.cross(accelerations, r) + np.cross(rates, np.cross(rates, r))


def run_parameter_sets(parameter_sets, dt, inputs, rate_limiter=True):
    """The same (batch of) inputs through several washout settings: one output dict per set."""
    return [WashoutEngine(params, dt, rate_limiter).run(inputs) for params in parameter_sets]


def _second_derivative(signal, dt):
    """Central second difference along the last axis (one-sided at the ends)."""
    if signal.shape[-1] < 3:
        return np.zeros_like(signal)
    return np.gradient(np.gradient(signal, dt, axis=-1), dt, axis=-1)
