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

import math
from functools import lru_cache

import numpy as np

from ..errors import RotorcueError, out_of_range
from ..vocabulary import SPECIFIC_FORCES
from .filters import highpass, lowpass
from .rate_limiter import rate_limit
from .rotations import body_from_inertial, body_rates, rotate
from .signal_flow import ATTITUDE, INPUTS, OUTPUTS, TILT, signal_flow

MIN_SAMPLE_RATE = 100.0  # Hz
_XYZ = ("x", "y", "z")
INITIAL_STATES = ("steady", "rest")
DEFAULT_INITIAL = "steady"  # a simulator engaged in trim; the OMCT's own signals start at rest either way
# What a settled start holds: the first sample's specific forces. A trim has no angular acceleration
# (one held would spin the aircraft up), so the rotational channels start at rest: held, a first
# sample's gust-driven roll acceleration alpha_0 would leave the angle at -K alpha_0 / omega_n^2 once
# it passes (0.45 rad for the 6-DOF hover's turbulent first sample, -0.41 rad/s^2).
HELD_INPUTS = SPECIFIC_FORCES


_FILTER_KEYS = ("omega_n", "zeta", "omega_b", "omega_lp", "zeta_lp")  # every key a washout filter reads


@lru_cache(maxsize=1024)
def _polynomials(kind, values):
    """:func:`.filters.highpass` or :func:`.filters.lowpass` of an axis given as its
    :data:`_FILTER_KEYS` values (None where the axis has no such key; pure, so cached: every
    run of a setting builds the same filters)."""
    num, den = (highpass if kind == "highpass" else lowpass)(dict(zip(_FILTER_KEYS, values)))
    return tuple(map(float, num)), tuple(map(float, den))


def discretise(num, den, dt):
    """FOH discretisation of a continuous transfer function -> (b, a) for ``lfilter``."""
    return _discretise(tuple(np.asarray(num, float)), tuple(np.asarray(den, float)), float(dt))


@lru_cache(maxsize=512)
def _steady_state(b, a):
    """``scipy.signal.lfilter_zi``: the state of the filter b/a settled at a unit constant input."""
    from scipy.signal import lfilter_zi

    return lfilter_zi(np.array(b), np.array(a))


@lru_cache(maxsize=512)
def _discretise(num, den, dt):
    # Sweeps rebuild engines with the same filters many times; the discretisation is pure.
    from scipy.signal import cont2discrete  # scipy.signal costs ~0.5 s to import: the time domain's only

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
    initial : {"steady", "rest"}
        Where the washout starts: settled for the first sample's inputs held (``steady``, the
        default, as a simulator engaged in trim: a trace that starts in steady flight starts
        without a transient; positions and the rotational channels' angles at neutral), or at
        rest (every filter state zero). Settled holds the specific forces (:data:`HELD_INPUTS`);
        the rotational channels start at rest, as a trim has no angular acceleration. The two
        are the same for inputs that start at rest, as the OMCT's signals do (its time domain
        asks for ``rest``). The optimiser's analytic predictions follow the same choice
        (:func:`rotorcue.omct.optimise.task_spectrum`). The tilt rate limiter starts settled
        either way.
    """

    def __init__(self, params, dt, rate_limiter=True, pilot_offset=(0.0, 0.0, 0.0), initial=DEFAULT_INITIAL):
        if not (np.isfinite(dt) and 0 < dt <= (1 + 1e-9) / MIN_SAMPLE_RATE):
            raise out_of_range("dt", dt, f"0 < dt <= {1 / MIN_SAMPLE_RATE} s (>= {MIN_SAMPLE_RATE:g} Hz)")
        offset = np.asarray(pilot_offset, dtype=float)
        if offset.shape != (3,) or not np.all(np.isfinite(offset)):
            raise out_of_range("pilot_offset", pilot_offset, "three finite numbers (m)")
        if initial not in INITIAL_STATES:
            raise out_of_range("initial", initial, " | ".join(INITIAL_STATES))
        self.params, self.dt, self.rate_limiter, self.pilot_offset = params, float(dt), rate_limiter, offset
        self.initial = initial

    def _filter(self, num, den, signal, integrated=False, held=True):
        if isinstance(signal, float):  # a record held constant (see :meth:`_record`)
            signal = self._record(signal)
        if not np.any(signal):
            return np.zeros(np.shape(signal))  # a channel at rest stays at rest (zero initial state)
        b, a = discretise(num, den, self.dt)
        from scipy.signal import lfilter

        first = signal[..., :1]
        if self.initial == "steady" and held and np.any(first) and den[-1] != 0:
            # Start settled for the first sample's input held (a simulator engaged in trim): the
            # filter state whose output is constant for a constant input (its DC gain finite).
            out = lfilter(b, a, signal, axis=-1, zi=_steady_state(tuple(b), tuple(a)) * first)[0]
            if integrated:
                # A high-pass then 1/s^2: settled, the high-pass passes nothing, so the double
                # integral's constant is free; the platform starts at neutral (as an MCA resets).
                out = out - np.sum(b) / np.sum(a) * first
            return out
        return lfilter(b, a, signal, axis=-1)

    def _record(self, value):
        """A signal held as a float (an input left out, at rest, and what the flow makes of it
        alone: the same value at every sample, computed once) as its samples."""
        return (
            np.zeros(self._shape) if value == 0.0 and not math.copysign(1.0, value) < 0 else np.full(self._shape, value)
        )

    def _value(self, signal):
        """The samples of a signal, filtering a pending linear chain once (a float: a record held
        constant, :meth:`_record`)."""
        if isinstance(signal, _Chain):
            if signal.value is None:
                signal.value = self._filter(signal.num, signal.den, signal.source, signal.integrated, signal.held)
            return signal.value
        return signal

    def _tilt(self, block, u):
        commands = []
        for sign, force in zip(block.signs, u):
            ratio = self._value(force) / self.params.gravity
            held = isinstance(ratio, float)  # a channel at rest (:meth:`_record`) stays a float
            worst = abs(ratio) if held else max(np.max(ratio), -np.min(ratio))  # abs without its array
            if worst > 1:
                raise RotorcueError(
                    f"{block.name}: low-passed specific force reaches {worst:.3g} g; valid: below 1 g (asin undefined)"
                )
            angle = float(np.arcsin(ratio)) if held else np.arcsin(ratio)
            commands.append(angle if sign == 1 else sign * angle)  # 1 x = x
        return commands

    def _rate_limit(self, u):
        """Each channel through the per-sample limiter; also whether any channel limited."""
        limited_any = np.zeros(self._shape[:-1], dtype=bool)
        outputs = []
        for command in u:
            command = self._value(command)
            if not self.rate_limiter or isinstance(command, float):  # a held command moves at no rate
                outputs.append(command)
                continue
            flat = command.reshape(-1, command.shape[-1])
            results = [rate_limit(row, self.params.rate_limit * self.dt) for row in flat]
            outputs.append(np.array([r[0] for r in results]).reshape(command.shape))
            limited_any |= np.array([r[1] for r in results]).reshape(command.shape[:-1])
        return outputs, limited_any

    def _evaluate(self, block, u, held=True):
        """Outputs of one flow block (:mod:`.signal_flow`); linear SISO blocks stay pending chains
        (``held``: a chain a settled start settles, see :data:`HELD_INPUTS`)."""
        kind, axes, g = block.kind, self.params.axes, self.params.gravity
        if kind == "scale_force":
            rest = (0.0, 0.0, -g)
            return [r + axes[a]["gain"] * (self._value(x) - r) for a, x, r in zip(block.axes, u, rest)]
        if kind == "scale":
            return [axes[a]["gain"] * self._value(x) for a, x in zip(block.axes, u)]  # a float stays one
        if kind in ("highpass", "lowpass", "double_integral"):
            if kind == "double_integral":
                num, den = [1.0], [1.0, 0.0, 0.0]
            else:
                num, den = _polynomials(kind, tuple(axes[block.axes[0]].get(k) for k in _FILTER_KEYS))
            if _at_rest(u[0]):  # a linear block at rest with no input stays there
                return [0.0]
            return [_Chain.after(u[0], num, den, integrating=kind == "double_integral", held=held)]
        if kind == "tilt":
            return self._tilt(block, u)
        if kind == "rate_limit":
            outputs, self._limited = self._rate_limit(u)
            return outputs
        if kind == "sum":
            return [self._combination(row, u) for row in block.matrix]
        values = [self._value(x) for x in u]
        matrix = self._rotation(values[3:])
        gravity = (0.0, 0.0, g)
        if kind == "to_inertial":  # a_I = L_IS f + g (the zero components of g add nothing)
            return [c + w if w else c for c, w in zip(rotate(matrix, values[:3], transpose=True), gravity)]
        if kind == "to_simulator":  # f = L_SI (a - g)
            return rotate(matrix, [c - w if w else c for c, w in zip(values[:3], gravity)])
        raise ValueError(f"block {block.name}: unknown kind {kind!r}")

    def _combination(self, row, u):
        """sum of c x over a ``sum`` block's row: a coefficient 1 multiplies nothing, a 0 skips its
        signal (the same values: 1 x = x and x + 0 = x)."""
        total = None
        for c, x in zip(row, u):
            if c:
                term = self._value(x) if c == 1 else c * self._value(x)
                total = term if total is None else total + term
        return total

    def _rotation(self, angles):
        """L_SI of (roll, pitch, yaw) records, computed once per run for the same records (the
        Reid-Nahon structure rotates by the whole attitude both ways)."""
        cache = self.__dict__.setdefault("_rotations", {})
        key = tuple(id(a) for a in angles)
        if key not in cache:
            cache[key] = (angles, body_from_inertial(*angles))  # the records kept, so their ids stay theirs
        return cache[key][1]

    def run(self, inputs, angular_accelerations=True):
        """Simulate the washout.

        Parameters
        ----------
        inputs : dict of ndarray
            Aircraft signals at the pilot reference point, each shape (..., n), sampled
            every ``dt`` (from the start the engine's ``initial`` sets): ``specific_force_x/y/z`` (m/s^2; a missing
            ``specific_force_z`` is -g, others 0) and ``roll/pitch/yaw_acceleration``
            (rad/s^2). Leading dimensions are a batch.
        angular_accelerations : bool
            Also return the simulator's angular accelerations (False leaves them out, for a
            caller that measures the rotational outputs through the angles, as the OMCT does).

        Returns
        -------
        dict of ndarray
            ``simulator_specific_force_x/y/z`` (m/s^2), ``simulator_roll/pitch/yaw`` (rad),
            ``simulator_roll/pitch/yaw_acceleration`` (rad/s^2), ``simulator_x/y/z`` (m,
            from neutral, z down), ``tilt_pitch``, ``tilt_roll`` (rad) and
            ``rate_limited`` (bool per batch entry); the accelerations only with
            ``angular_accelerations``.
        """
        if not isinstance(angular_accelerations, bool):
            raise out_of_range("angular_accelerations", angular_accelerations, "True or False")
        unknown = set(inputs) - set(INPUTS)
        if unknown:
            raise RotorcueError(f"unknown washout input(s) {sorted(unknown)}; valid: {list(INPUTS)}")
        shape = np.shape(next(iter(inputs.values())))
        rest = {"specific_force_z": -self.params.gravity}
        self._rotations = {}  # this run's rotation matrices (:meth:`_rotation`)
        self._shape = shape
        signals = {}
        for name in INPUTS:
            if name not in inputs:  # at rest: held as a float through the flow (:meth:`_record`)
                signals[name] = rest.get(name, 0.0)
                continue
            given = np.asarray(inputs[name], dtype=float)
            if not np.all(np.isfinite(given)):
                raise RotorcueError(f"washout input {name} contains non-finite values")
            signals[name] = np.broadcast_to(given, shape)
        self._limited = np.zeros(shape[:-1], dtype=bool)
        unheld = {name for name in INPUTS if name not in HELD_INPUTS}  # and every signal made of them alone
        for block in signal_flow(self.params.structure):
            held = not all(n in unheld for n in block.inputs)
            signals.update(zip(block.outputs, self._evaluate(block, [signals[n] for n in block.inputs], held)))
            if not held:
                unheld.update(block.outputs)
        out = {name: self._samples(signals[name]) for name in OUTPUTS + TILT}
        # Angular accelerations: the attitude sum applied to its inputs' second derivatives, the
        # rotational channel's exactly (the chain times s^2), the rate-limited tilt's by differences.
        if not angular_accelerations:
            return self._finish(out)
        attitude = next(b for b in signal_flow(self.params.structure) if b.outputs == ATTITUDE)
        second = [
            self._value(_Chain.after(signals[n], [1.0, 0.0, 0.0], [1.0]))
            if isinstance(signals[n], _Chain)
            else 0.0
            if _at_rest(signals[n])
            else _second_derivative(self._samples(signals[n]), self.dt)
            for n in attitude.inputs
        ]
        for row, name in zip(attitude.matrix, ATTITUDE):
            out[f"{name}_acceleration"] = self._samples(sum(c * x for c, x in zip(row, second) if c))
        return self._finish(out)

    def _samples(self, signal):
        """A signal's samples as an array of the record's shape (a float held constant made one)."""
        value = self._value(signal)
        return self._record(value) if isinstance(value, float) else value

    def _finish(self, out):
        """The pilot offset's specific force added (it needs only the angles) and the limiter's flag."""
        if np.any(self.pilot_offset):
            offset = self._offset_terms(out["simulator_roll"], out["simulator_pitch"], out["simulator_yaw"])
            for i, c in enumerate(_XYZ):
                out[f"simulator_specific_force_{c}"] = out[f"simulator_specific_force_{c}"] + offset[..., i]
        out["rate_limited"] = self._limited
        return out

    def _offset_terms(self, roll, pitch, yaw):
        """alpha x r + omega x (omega x r) at the pilot eye, body rates from the Euler angles:
        p = phi' - psi' sin(theta), q = theta' cos(phi) + psi' sin(phi) cos(theta),
        r = -theta' sin(phi) + psi' cos(phi) cos(theta)."""
        d = lambda x: np.gradient(x, self.dt, axis=-1)  # noqa: E731
        rates = np.moveaxis(body_rates(roll, pitch, d(roll), d(pitch), d(yaw)), 0, -1)
        accelerations = np.gradient(rates, self.dt, axis=-2)
        r = np.broadcast_to(self.pilot_offset, rates.shape)
        return np.cross(accelerations, r) + np.cross(rates, np.cross(rates, r))


def _at_rest(signal):
    """A signal held at exactly zero (the float 0.0, :meth:`WashoutEngine._record`)."""
    return isinstance(signal, float) and signal == 0.0


class _Chain:
    """A signal pending as a linear filter chain num(s)/den(s) applied to ``source`` samples.

    Consecutive linear SISO blocks multiply into one transfer function and are filtered once;
    a high-pass followed by 1/s^2 cancels the high-pass's double zero at s = 0 exactly
    (:func:`.filters.double_integrated` is the closed form), so angles and positions come from
    a proper, bounded filter rather than a discretised double integrator.
    """

    def __init__(self, num, den, source, integrated=False, held=True):
        self.num, self.den, self.source, self.value = num, den, source, None
        self.integrated = integrated  # passed a double integral (a position or an angle)
        self.held = held  # a settled start settles it (its source is made of held inputs)

    @classmethod
    def after(cls, signal, num, den, integrating=False, held=True):
        """``signal`` followed by num/den, common factors s^k cancelled."""
        if isinstance(signal, _Chain):
            first, source, integrated = (tuple(signal.num), tuple(signal.den)), signal.source, signal.integrated
            held = signal.held
        else:
            first, source, integrated = None, signal, False
        num, den = _composed(first, tuple(map(float, num)), tuple(map(float, den)))
        return cls(np.array(num), np.array(den), source, integrated or integrating, held)


@lru_cache(maxsize=1024)
def _composed(first, num, den):
    """(num, den) of ``first`` (a (num, den) pair or None) followed by num/den, leading zeros
    trimmed and common factors s^k cancelled; pure, so cached (every run of a setting builds the
    same chains)."""
    if first is not None:
        num, den = np.polymul(first[0], num), np.polymul(first[1], den)
    num, den = np.trim_zeros(np.asarray(num, float), "f"), np.trim_zeros(np.asarray(den, float), "f")
    while len(num) > 1 and len(den) > 1 and num[-1] == 0 and den[-1] == 0:
        num, den = num[:-1], den[:-1]
    return tuple(num.tolist()), tuple(den.tolist())


def run_parameter_sets(parameter_sets, dt, inputs, rate_limiter=True):
    """The same (batch of) inputs through several washout settings: one output dict per set."""
    return [WashoutEngine(params, dt, rate_limiter).run(inputs) for params in parameter_sets]


def _second_derivative(signal, dt):
    """Central second difference along the last axis (one-sided at the ends)."""
    if signal.shape[-1] < 3:
        return np.zeros_like(signal)
    return np.gradient(np.gradient(signal, dt, axis=-1), dt, axis=-1)
