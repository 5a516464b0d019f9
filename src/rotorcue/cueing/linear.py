"""The linear (small-angle) washout's frequency response in closed form, from the block
transfer functions of :func:`rotorcue.cueing.signal_flow.signal_flow`: microseconds per
frequency and setting instead of building and linearising the python-control
interconnection (:func:`rotorcue.cueing.washout.build_washout`, which stays the reference
this is tested against).

Each signal is held as its response to every washout input, an array
``[input, setting, frequency]``; each block multiplies its transfer function in (s = j omega):
scale K, high-pass HP, 1/s^2, tilt low-pass LP, tilt +-1/g, the attitude sum, and the frame
rotations at small angles, a_I = (f_x - g theta, f_y + g phi, f_z) and
f = (a_x + g theta, a_y - g phi, a_z). Specific forces are deviations from rest.

Settings are vectorised: pass one :class:`WashoutParameters` or a sequence of them.
The ``zero`` signals (e.g. ``{"tilt_pitch"}``) are held at zero, which gives the variants the
describing-function split needs (one tilt angle removed).
"""

import numpy as np

from .parameters import STRUCTURES
from .signal_flow import INPUTS, OUTPUTS, signal_flow

_SETTING_KEYS = ("gain", "omega_n", "zeta", "omega_b", "omega_lp", "zeta_lp")


class WashoutBatch:
    """Washout settings as arrays, one row per setting, for the vectorised evaluation.

    Attributes
    ----------
    settings : list of WashoutParameters
    axes : dict
        ``{axis: {key: ndarray (S, 1)}}`` (rad/s, dimensionless).
    gravity, rate_limit : ndarray, shape (S, 1)
        m/s^2, rad/s.
    """

    def __init__(self, settings):
        self.settings = [settings] if not isinstance(settings, (list, tuple)) else list(settings)
        first = self.settings[0]
        self.axes = {
            axis: {
                key: np.array([[p.axes[axis][key]] for p in self.settings], dtype=float)
                for key in _SETTING_KEYS
                if key in first.axes[axis]
            }
            for axis in first.axes
        }
        self.gravity = np.array([[p.gravity] for p in self.settings], dtype=float)
        self.rate_limit = np.array([[p.rate_limit] for p in self.settings], dtype=float)
        self.members = {
            structure: [k for k, p in enumerate(self.settings) if p.structure == structure] for structure in STRUCTURES
        }

    def __len__(self):
        return len(self.settings)

    def filter_response(self, kind, axis, omega):
        """HP or LP of ``axis`` at ``omega`` for every setting, shape (S, F), cached per frequency
        grid (the OMCT's passes share grids: the 12 points, the dense phase guide)."""
        cache = self.__dict__.setdefault("_filters", {})
        key = (kind, axis, omega.tobytes())
        if key not in cache:
            s = 1j * omega[None, :]
            cache[key] = (highpass_response if kind == "highpass" else lowpass_response)(self.axes[axis], s)
        return cache[key]

    def subset(self, members):
        """The arrays of the settings at indices ``members`` (no copy of the settings list's items);
        the same subset is built once (its filter cache then serves every pass)."""
        subsets = self.__dict__.setdefault("_subsets", {})
        key = tuple(members)
        if key not in subsets:
            subsets[key] = self._subset(members)
        return subsets[key]

    def _subset(self, members):
        part = WashoutBatch.__new__(WashoutBatch)
        part.settings = [self.settings[k] for k in members]
        part.axes = {a: {key: v[members] for key, v in entries.items()} for a, entries in self.axes.items()}
        part.gravity, part.rate_limit = self.gravity[members], self.rate_limit[members]
        part.members = {structure: [] for structure in STRUCTURES}
        part.members[self.settings[members[0]].structure] = list(range(len(members)))
        return part


def as_batch(params):
    """A :class:`WashoutBatch` from one setting, a sequence of settings or a batch."""
    return params if isinstance(params, WashoutBatch) else WashoutBatch(params)


def highpass_response(axis, s):
    """HP(j omega) per setting: s^2 / (s^2 + 2 zeta omega_n s + omega_n^2) [* s / (s + omega_b)].

    ``s`` = j omega, shape (1, F); ``axis`` entries shape (S, 1). With s^2 = -omega^2 real
    the denominator is formed from its real and imaginary parts (the same value, fewer
    complex operations)."""
    w = s.imag
    w2 = w**2
    second = -w2 / ((axis["omega_n"] ** 2 - w2) + 1j * (2 * axis["zeta"] * axis["omega_n"]) * w)
    if np.any(axis["omega_b"] > 0):
        second = second * np.where(axis["omega_b"] > 0, s / (s + axis["omega_b"]), 1.0)
    return second


def lowpass_response(axis, s):
    """LP(j omega) = omega_lp^2 / (s^2 + 2 zeta_lp omega_lp s + omega_lp^2) per setting (shapes as
    :func:`highpass_response`)."""
    w = s.imag
    wl2 = axis["omega_lp"] ** 2
    return wl2 / ((wl2 - w**2) + 1j * (2 * axis["zeta_lp"] * axis["omega_lp"]) * w)


def _scaled(signal, factor):
    return {i: factor * x for i, x in signal.items()}


def _combined(terms):
    """sum of c * signal over ``(c, signal)`` pairs, per input."""
    out = {}
    for c, signal in terms:
        if not np.isscalar(c) or c != 0:
            for i, x in signal.items():
                out[i] = out[i] + c * x if i in out else c * x
    return out


def _evaluate(block, u, batch, omega):
    """Outputs of one block (each a signal: ``{input index: response array}``) for inputs ``u``."""
    kind, axes, g = block.kind, batch.axes, batch.gravity
    if kind in ("scale", "scale_force"):
        return [_scaled(x, axes[a]["gain"]) for a, x in zip(block.axes, u)]
    if kind in ("highpass", "lowpass"):
        return [_scaled(u[0], batch.filter_response(kind, block.axes[0], omega))]
    if kind == "double_integral":
        return [_scaled(u[0], -1.0 / omega[None, :] ** 2)]  # 1 / s^2 = -1 / omega^2
    if kind == "tilt":
        return [_scaled(x, sign / g) for sign, x in zip(block.signs, u)]
    if kind == "rate_limit":
        return list(u)
    if kind == "sum":
        return [_combined(zip(row, u)) for row in block.matrix]
    if kind in ("to_inertial", "to_simulator"):
        sign = 1.0 if kind == "to_inertial" else -1.0
        return [_combined([(1.0, u[0]), (-sign * g, u[4])]), _combined([(1.0, u[1]), (sign * g, u[3])]), u[2]]
    raise ValueError(f"block {block.name}: unknown kind {kind!r}")


def input_responses(batch, omega, zero=(), inputs=None):
    """Every output's response to each washout input it depends on, for a batch of one structure.

    One pass over the flow with each signal held only for the inputs it depends on (the flow's
    structure is sparse: the roll channel never sees the surge input), so a pass for all six inputs
    costs about what one input's dense pass did. Cached on the batch per frequency grid and zeroed
    signals: the OMCT's excitations of one chunk share it.

    Parameters
    ----------
    batch : WashoutBatch
        Settings of one structure.
    omega : ndarray, shape (F,)
    zero : tuple of str
        Signals held at zero (e.g. ``("tilt_pitch",)``).
    inputs : tuple of int, optional
        Only these inputs' responses (indices into :data:`INPUTS`; default all six).

    Returns
    -------
    dict
        ``{output: {input index: ndarray of complex, shape (S, F)}}`` (:data:`OUTPUTS`, :data:`INPUTS`
        indices; an input missing from an output's dict does not reach it).
    """
    cache = batch.__dict__.setdefault("_responses", {})
    inputs = tuple(range(len(INPUTS))) if inputs is None else tuple(inputs)
    key = (omega.tobytes(), tuple(sorted(zero)), inputs)
    if key not in cache:
        shape = (len(batch), omega.size)
        signals = {name: ({i: 1.0} if i in inputs else {}) for i, name in enumerate(INPUTS)}
        for block in signal_flow(batch.settings[0].structure):
            for name, value in zip(block.outputs, _evaluate(block, [signals[n] for n in block.inputs], batch, omega)):
                signals[name] = {} if name in zero else value
        cache[key] = {
            name: {i: np.broadcast_to(np.asarray(x, dtype=complex), shape) for i, x in signals[name].items()}
            for name in OUTPUTS
        }
    return cache[key]


def _evaluate_batch(params, omega, zero, drive, reuse=True):
    """``[output, input, setting, frequency]`` (drive None) or ``[output, setting, frequency]`` for
    the drive (6, n) or (6, S, n), every structure's settings by their own flow."""
    batch = as_batch(params)
    omega = np.atleast_1d(np.asarray(omega, dtype=float))
    if drive is None:
        result = np.zeros((len(OUTPUTS), len(INPUTS), len(batch), omega.size), dtype=complex)
    else:
        drive = np.asarray(drive, dtype=complex)
        drive = drive[:, None] if drive.ndim == 2 else drive
        result = np.zeros((len(OUTPUTS), len(batch), omega.size), dtype=complex)
    for members in batch.members.values():
        if not members:
            continue
        part = batch if len(members) == len(batch) else batch.subset(members)
        d = None if drive is None else drive[:, members if drive.shape[1] > 1 else slice(None)]
        active = None if d is None or reuse else tuple(i for i in range(len(INPUTS)) if np.any(d[i]))
        responses = input_responses(part, omega, zero, active)
        for o, name in enumerate(OUTPUTS):
            for i, x in responses[name].items():
                if d is None:
                    result[o, i, members] = x
                else:
                    result[o, members] += x * d[i]
    return result


def linear_responses(params, omega, pitch_tilt=True, roll_tilt=True, drive=None, reuse=True):
    """Complex responses ``[output, input, frequency]`` (:data:`OUTPUTS` x :data:`INPUTS`).

    Parameters
    ----------
    params : WashoutParameters, sequence of WashoutParameters or WashoutBatch
        A sequence or batch adds a settings axis: ``[output, input, setting, frequency]``.
    omega : array_like
        Frequencies (rad/s), all > 0.
    pitch_tilt, roll_tilt : bool
        Keep the pitch (roll) tilt-coordination angle; False sets it to zero.
    drive : array_like of complex, optional
        Input amplitudes, shape (6, n) or (6, S, n) (:data:`INPUTS` order): the outputs for that
        drive, ``[output, frequency]`` or ``[output, setting, frequency]`` (six times cheaper
        than every input's response when only one drive is wanted).
    reuse : bool
        Compute every input's response once per grid and keep it on the batch for the next drive
        on that grid (the OMCT's excitations share their grids); False computes only the driven
        inputs' (a grid used once).

    Returns
    -------
    ndarray of complex, shape (9, 6, n) or (9, 6, S, n); without the input axis given a drive
    """
    single = not isinstance(params, (list, tuple, WashoutBatch))
    zero = tuple(name for name, keep in (("tilt_pitch", pitch_tilt), ("tilt_roll", roll_tilt)) if not keep)
    result = _evaluate_batch(params, omega, zero, drive, reuse)
    if drive is None:
        return result[:, :, 0] if single else result
    return result[:, 0] if single else result


def tilt_variants(params, omega, drive):
    """The outputs for a drive with both tilts, without the pitch tilt and without the roll
    tilt, in one pass: shape (3, 9, S, n) (what the describing-function split needs).

    Parameters
    ----------
    params : sequence of WashoutParameters or WashoutBatch
    omega : array_like
        Frequencies (rad/s).
    drive : array_like of complex, shape (6, n) or (6, S, n)

    Returns
    -------
    ndarray of complex
    """
    return np.stack([_evaluate_batch(params, omega, zero, drive) for zero in ((), ("tilt_pitch",), ("tilt_roll",))])
