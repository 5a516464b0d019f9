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

from functools import lru_cache

import numpy as np

from ..errors import out_of_range
from .parameters import STRUCTURES
from .signal_flow import INPUTS, OUTPUTS, TILT, signal_flow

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
        columns = [(axis, key) for axis in first.axes for key in _SETTING_KEYS if key in first.axes[axis]]
        # Every setting's numbers in one table (one array from one list: a fifth of the time of
        # an array per key), each key then its column as (S, 1).
        table = np.array(
            [[p.axes[axis][key] for axis, key in columns] + [p.gravity, p.rate_limit] for p in self.settings],
            dtype=float,
        ).reshape(len(self.settings), len(columns) + 2)
        self.axes = {axis: {} for axis in first.axes}
        for j, (axis, key) in enumerate(columns):
            self.axes[axis][key] = table[:, j : j + 1].copy()
        self.gravity, self.rate_limit = table[:, -2:-1].copy(), table[:, -1:].copy()
        self.members = {
            structure: [k for k, p in enumerate(self.settings) if p.structure == structure] for structure in STRUCTURES
        }

    def __len__(self):
        return len(self.settings)

    def filter_response(self, kind, axis, omega):
        """HP or LP of ``axis`` at ``omega`` for every setting, shape (S, F), cached per frequency
        grid (the OMCT's passes share grids: the 12 points, the dense phase guide); ``omega`` of
        shape (S, F) is a grid per setting."""
        cache = self.__dict__.setdefault("_filters", {})
        key = (kind, axis, omega.tobytes())
        if key not in cache:
            if omega.ndim == 1:
                self._fill_filters(kind, omega, cache)
            else:  # a grid per setting serves one pass: the axes that pass reads, one at a time
                response = highpass_response if kind == "highpass" else lowpass_response
                cache[key] = response(self.axes[axis], 1j * omega)
        return cache[key]

    def _fill_filters(self, kind, omega, cache):
        """Every axis's HP (or every tilt LP) at ``omega`` in one evaluation over a stacked axis
        dimension: the same operations on each element as one axis at a time (the first-order
        term multiplied in only on the axes that have one), six calls' overhead paid once."""
        names, stacked = self._stacked(kind)
        s = 1j * (omega[None, :] if omega.ndim == 1 else omega)  # a grid per setting: (S, F)
        values = (highpass_response if kind == "highpass" else lowpass_response)(stacked, s)
        for name, value in zip(names, values):
            cache[(kind, name, omega.tobytes())] = value

    def _stacked(self, kind):
        """The axes a filter kind has and their parameters stacked, ``{key: (A, S, 1)}``, built once."""
        every = self.__dict__.setdefault("_stacked_parameters", {})
        if kind not in every:
            needed = ("omega_n", "zeta", "omega_b") if kind == "highpass" else ("omega_lp", "zeta_lp")
            names = [a for a, entries in self.axes.items() if all(k in entries for k in needed)]
            every[kind] = names, {k: np.stack([self.axes[a][k] for a in names]) for k in needed}
        return every[kind]

    def distinct(self, axes, rate_limit=True):
        """Indices of one setting of each distinct combination of the given axes' settings (with
        gravity, the wiring and, if ``rate_limit``, the tilt's rate limit), and for every setting the
        position of its combination among them: ``first[inverse]`` indexes a setting alike in those.

        Returns
        -------
        first, inverse : ndarray of int
        """
        key = (frozenset(axes), bool(rate_limit))
        every = self.__dict__.setdefault("_distinct", {})
        if key not in every:
            columns = [self.axes[a][k] for a in sorted(axes) for k in sorted(self.axes[a])] + [self.gravity]
            if rate_limit:
                columns.append(self.rate_limit)
            codes = np.zeros((len(self), 1))
            for code, members in enumerate(self.members.values()):
                codes[members] = code
            # Rows compared by their bits (a -0.0 is not a 0.0: the sign of a zero can reach a
            # phase), each row one opaque item, which numpy sorts four times faster than rows.
            table = np.ascontiguousarray(np.hstack(columns + [codes]))
            rows = table.view(np.dtype((np.void, table.itemsize * table.shape[1]))).reshape(-1)
            _, first, inverse = np.unique(rows, return_index=True, return_inverse=True)
            every[key] = first, inverse.reshape(-1)
        return every[key]

    def subset(self, members):
        """The arrays of the settings at indices ``members`` (no copy of the settings list's items;
        the same numbers as a batch built from those settings); the same subset is built once (its
        filter cache then serves every pass)."""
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
        part.members = {
            structure: [j for j, p in enumerate(part.settings) if p.structure == structure] for structure in STRUCTURES
        }
        return part


def as_batch(params):
    """A :class:`WashoutBatch` from one setting, a sequence of settings or a batch."""
    return params if isinstance(params, WashoutBatch) else WashoutBatch(params)


def highpass_response(axis, s):
    """HP(j omega) per setting: s^2 / (s^2 + 2 zeta omega_n s + omega_n^2) [* s / (s + omega_b)].

    ``s`` = j omega, shape (1, F); ``axis`` entries shape (S, 1), or (A, S, 1) for several axes
    at once (:meth:`WashoutBatch.filter_response`). With s^2 = -omega^2 real
    the denominator is formed from its real and imaginary parts (the same value, fewer
    complex operations)."""
    w = s.imag
    w2 = w**2
    second = -w2 / ((axis["omega_n"] ** 2 - w2) + 1j * (2 * axis["zeta"] * axis["omega_n"]) * w)
    omega_b = axis["omega_b"]
    if omega_b.ndim == 3:  # axes stacked (A, S, 1): the first-order term on the axes that have one
        for k in np.flatnonzero((omega_b > 0).any(axis=(1, 2))):
            second[k] = second[k] * np.where(omega_b[k] > 0, s / (s + omega_b[k]), 1.0)
    elif (omega_b > 0).any():
        second = second * np.where(omega_b > 0, s / (s + omega_b), 1.0)
    return second


def lowpass_response(axis, s):
    """LP(j omega) = omega_lp^2 / (s^2 + 2 zeta_lp omega_lp s + omega_lp^2) per setting (shapes as
    :func:`highpass_response`)."""
    w = s.imag
    wl2 = axis["omega_lp"] ** 2
    return wl2 / ((wl2 - w**2) + 1j * (2 * axis["zeta_lp"] * axis["omega_lp"]) * w)


def _sum(terms):
    """sum of c * x over ``(c, x)`` pairs, None (a signal known to be zero) left out."""
    out = None
    for c, x in terms:
        if x is not None:
            out = c * x if out is None else out + c * x
    return out


def _evaluate(block, u, batch, omega, s):
    """Outputs (arrays [width, setting, frequency], or None where zero) of one block for inputs ``u``.

    The operations are those of the dense evaluation in the same order; a signal known to be
    zero is None and the operations on it are skipped (x + 0 = x exactly), so a drive's pass
    touches only the channels it reaches and the results are the dense ones to the last bit."""
    kind, axes, g = block.kind, batch.axes, batch.gravity
    if kind in ("scale", "scale_force"):
        return [None if x is None else axes[a]["gain"] * x for a, x in zip(block.axes, u)]
    if kind in ("highpass", "lowpass"):
        return [None if u[0] is None else batch.filter_response(kind, block.axes[0], omega) * u[0]]
    if kind == "double_integral":
        if u[0] is not None and not s.imag.any():
            # Settled (zero frequency): the integral follows a high-pass, whose settled output is
            # zero, and its free constant is the platform's neutral, as the engine's settled start.
            return [np.zeros_like(u[0])]
        return [None if u[0] is None else u[0] * (-1.0 / s.imag**2)]  # 1 / s^2 = -1 / omega^2
    if kind == "tilt":
        return [None if x is None else sign * x / g for sign, x in zip(block.signs, u)]
    if kind == "rate_limit":
        return list(u)
    if kind == "sum":
        return [_sum((c, x) for c, x in zip(row, u) if c) for row in block.matrix]
    if kind in ("to_inertial", "to_simulator"):
        sign = 1.0 if kind == "to_inertial" else -1.0
        return [_difference(u[0], sign * g, u[4]), _sum_scaled(u[1], sign * g, u[3]), u[2]]
    raise ValueError(f"block {block.name}: unknown kind {kind!r}")


def _difference(a, c, b):
    """a - c b with None as zero."""
    if b is None:
        return a
    return -(c * b) if a is None else a - c * b


def _sum_scaled(a, c, b):
    """a + c b with None as zero."""
    if b is None:
        return a
    return c * b if a is None else a + c * b


@lru_cache(maxsize=None)
def _needed(structure, outputs):
    """The blocks of the flow that some of ``outputs`` depends on, in the flow's order, found by
    walking back from those outputs; every other block's signals are left unevaluated."""
    wanted, needed = set(outputs), []
    for block in reversed(signal_flow(structure)):
        if wanted.intersection(block.outputs):
            needed.append(block)
            wanted.update(block.inputs)
    return tuple(reversed(needed))


def _reached(block, live):
    """Which outputs of a block a drive reaches, given which of its inputs it reaches (``live``),
    and the axes whose settings those outputs use: :func:`_evaluate`'s zero signals (None) walked
    without numbers, channel by channel as it walks them."""
    kind = block.kind
    if kind in ("scale", "scale_force"):
        return list(live), {axis for axis, reached in zip(block.axes, live) if reached}
    if kind in ("highpass", "lowpass"):
        return [live[0]], {block.axes[0]} if live[0] else set()
    if kind in ("double_integral", "tilt", "rate_limit"):
        return list(live), set()
    if kind == "sum":
        return [any(reached for c, reached in zip(row, live) if c) for row in block.matrix], set()
    if kind in ("to_inertial", "to_simulator"):
        return [live[0] or live[4], live[1] or live[3], live[2]], set()
    raise ValueError(f"block {block.name}: unknown kind {kind!r}")


def _names(option, names, valid):
    """``names`` as a tuple: one or more of ``valid``, each once (a name the flow does not have
    would otherwise read as a signal at rest)."""
    names = (names,) if isinstance(names, str) else tuple(names)
    if not names:
        raise out_of_range(option, names, f"one or more of {list(valid)}")
    for name in names:
        if name not in valid or names.count(name) > 1:
            raise out_of_range(option, name, f"each once, of {list(valid)}")
    return names


def drive_dependence(structure, driven, outputs):
    """The axes whose settings the responses of ``outputs`` to a drive of the inputs ``driven``
    depend on, and whether the drive reaches a tilt (whose rate limit the describing function
    then uses); gravity aside, which the rotations and the tilt use wherever they are reached.

    Parameters
    ----------
    structure : {"reid-nahon", "uncompensated"}
    driven : tuple of str
        The driven washout inputs (of :data:`INPUTS`).
    outputs : tuple of str
        Washout outputs (of :data:`OUTPUTS`).

    Returns
    -------
    axes : frozenset of str
    tilted : bool
    """
    return _dependence(structure, _names("driven", driven, INPUTS), _names("outputs", outputs, OUTPUTS))


@lru_cache(maxsize=None)
def _dependence(structure, driven, outputs):
    live, axes = dict.fromkeys(INPUTS, False), set()
    live.update(dict.fromkeys(driven, True))
    for block in _needed(structure, outputs):
        reached, used = _reached(block, [live[name] for name in block.inputs])
        live.update(zip(block.outputs, reached))
        axes |= used
    return frozenset(axes), any(live[name] for name in TILT)


def _responses(batch, omega, zero, drive, width, gains=None, outputs=OUTPUTS):
    """One pass over the flow for a batch of one structure; leading axis ``width``; a signal of
    ``gains`` multiplied by its array (broadcast to (width, setting, frequency)) where written;
    only the blocks ``outputs`` depend on (the same operations on those, so the same bits)."""
    structure = batch.settings[0].structure
    s = 1j * (omega[None, :] if omega.ndim == 1 else omega)  # a grid per setting: (S, F)
    shape = (width, len(batch), omega.shape[-1])
    if drive is None:  # every input's response: leading axis = input
        signals = {}
        for i, name in enumerate(INPUTS):
            signals[name] = np.zeros(shape, dtype=complex)
            signals[name][i] = 1.0
    else:  # one drive applied, repeated along the leading axis; an undriven input is zero
        signals = {name: np.broadcast_to(d, shape) if d.any() else None for name, d in zip(INPUTS, drive)}
    for block in _needed(structure, outputs):
        for name, value in zip(block.outputs, _evaluate(block, [signals[n] for n in block.inputs], batch, omega, s)):
            if value is not None:
                if value.shape != shape:  # most already are: broadcast_to costs microseconds a call
                    value = np.broadcast_to(value, shape)
                if name in zero:
                    value = value.copy()
                    value[zero[name]] = 0.0
                if gains and name in gains:
                    value = value * gains[name]
            signals[name] = value
    return np.stack([np.zeros(shape, dtype=complex) if signals.get(n) is None else signals[n] for n in outputs])


def _evaluate_batch(params, omega, zero, drive, width, gains=None, outputs=OUTPUTS):
    batch = as_batch(params)
    omega = np.atleast_1d(np.asarray(omega, dtype=float))
    if drive is not None:  # (6, [width,] setting or 1, frequency): a width axis drives each width apart
        drive = np.asarray(drive, dtype=complex)
        drive = drive[:, None] if drive.ndim == 2 else drive
    result = np.empty((len(outputs), width, len(batch), omega.shape[-1]), dtype=complex)
    for members in batch.members.values():
        if not members:
            continue
        part = batch if len(members) == len(batch) else batch.subset(members)
        w = omega if part is batch or omega.ndim == 1 else omega[members]
        d, g = None, gains
        if drive is not None:
            d = drive[..., members, :] if drive.shape[-2] > 1 else drive
        if gains and part is not batch:
            g = {name: gain[..., members, :] for name, gain in gains.items()}
        result[:, :, members] = _responses(part, w, zero, d, width, g, outputs)
    return result


def linear_responses(params, omega, pitch_tilt=True, roll_tilt=True, drive=None, outputs=None):
    """Complex responses ``[output, input, frequency]`` (:data:`OUTPUTS` x :data:`INPUTS`).

    Parameters
    ----------
    params : WashoutParameters, sequence of WashoutParameters or WashoutBatch
        A sequence or batch adds a settings axis: ``[output, input, setting, frequency]``.
    omega : array_like
        Frequencies (rad/s), all > 0; with a drive also shape (S, n), a grid per setting.
    pitch_tilt, roll_tilt : bool
        Keep the pitch (roll) tilt-coordination angle; False sets it to zero.
    drive : array_like of complex, optional
        Input amplitudes, shape (6, n) or (6, S, n) (:data:`INPUTS` order): the outputs for that
        drive, ``[output, frequency]`` or ``[output, setting, frequency]`` (six times cheaper
        than every input's response when only one drive is wanted).
    outputs : tuple of str, optional
        With a drive: only these of :data:`OUTPUTS`, in this order (the blocks none of them
        depends on are not evaluated; each the same bits as in the whole evaluation).

    Returns
    -------
    ndarray of complex, shape (9, 6, n) or (9, 6, S, n); without the input axis given a drive,
    and with ``outputs`` one row per output named
    """
    single = not isinstance(params, (list, tuple, WashoutBatch))
    zero = {name: slice(None) for name, keep in (("tilt_pitch", pitch_tilt), ("tilt_roll", roll_tilt)) if not keep}
    if drive is None:
        result = _evaluate_batch(params, omega, zero, None, len(INPUTS))
        return result[:, :, 0] if single else result
    outputs = OUTPUTS if outputs is None else _names("outputs", outputs, OUTPUTS)
    result = _evaluate_batch(params, omega, zero, drive, 1, outputs=outputs)[:, 0]
    return result[:, 0] if single else result


def settled_outputs(params, deviation):
    """The linear washout's outputs settled for inputs held at ``deviation`` from rest, what the
    engine's ``initial="steady"`` starts from (small angles): each block at zero frequency, so a
    high-pass passes nothing, a low-pass passes its input, and a position or a rotational channel's
    angle (a double integral after a high-pass) is at neutral. E.g. a held surge f_0 in the
    uncompensated wiring: pitch tilt K f_0 / g, simulator f_x = g (K f_0 / g) = K f_0, x = 0.

    Parameters
    ----------
    params : WashoutParameters, sequence of WashoutParameters or WashoutBatch
    deviation : array_like, shape (6,)
        Held inputs' deviations from rest (:data:`INPUTS` order; specific forces from (0, 0, -g)).

    Returns
    -------
    ndarray, shape (9,) or (9, S)
        :data:`OUTPUTS` (specific forces as deviations from rest).
    """
    single = not isinstance(params, (list, tuple, WashoutBatch))
    drive = np.asarray(deviation, dtype=complex).reshape(len(INPUTS), 1)
    result = _evaluate_batch(params, np.zeros(1), {}, drive, 1)[:, 0, :, 0].real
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
    return stacked_responses(params, omega, [drive], tilt_variants=True)[0]


def limited_responses(params, omega, drive, pitch_gain, roll_gain):
    """The outputs for a drive with the tilt angles scaled by complex gains (the rate limiter's
    describing functions), in one pass.

    The flow is linear and each tilt angle enters it only downstream of its own low-pass (no
    path joins the two), so the outputs are affine in each tilt's gain without a cross term:
    with H(a, b) the outputs for the pitch tilt scaled by a and the roll tilt by b,
    H(N_p, N_r) = H(1, 1) + (N_p - 1) (H(1, 1) - H(0, 1)) + (N_r - 1) (H(1, 1) - H(1, 0)), the
    split of :func:`tilt_variants` evaluated as one pass instead of three (the same values to
    rounding: ``tests/test_linear_fast.py``).

    Parameters
    ----------
    params : sequence of WashoutParameters or WashoutBatch
    omega : array_like
        Frequencies (rad/s).
    drive : array_like of complex, shape (6, n) or (6, S, n)
    pitch_gain, roll_gain : array_like of complex, shape (S, n)
        The factors on ``tilt_pitch`` and ``tilt_roll``.

    Returns
    -------
    ndarray of complex, shape (9, S, n)
    """
    drive = np.asarray(drive, dtype=complex)
    gains = {name: np.asarray(gain, dtype=complex) for name, gain in zip(TILT, (pitch_gain, roll_gain))}
    return _evaluate_batch(params, omega, {}, drive, 1, gains)[:, 0]


def stacked_responses(params, omega, drives, tilt_variants=False):
    """The outputs for several drives at the same frequencies in one pass over the flow (each
    drive one slice of the signals' leading axis), optionally each with its tilt variants.

    Every element sees the arithmetic of its own drive's pass; an input that one drive leaves
    at zero and another drives is carried as zeros rather than skipped, which changes at most
    the sign of an exactly zero response (x + 0 = x for every nonzero x).

    Parameters
    ----------
    params : sequence of WashoutParameters or WashoutBatch
    omega : array_like
        Frequencies (rad/s).
    drives : sequence of array_like of complex, each shape (6, n) or (6, S, n)
    tilt_variants : bool
        Each drive with both tilts, without the pitch tilt and without the roll tilt
        (:func:`tilt_variants`).

    Returns
    -------
    ndarray of complex, shape (E, 9, S, n), or (E, 3, 9, S, n) with the variants
    """
    drives = [np.asarray(d, dtype=complex) for d in drives]
    drives = np.stack(np.broadcast_arrays(*(d[:, None] if d.ndim == 2 else d for d in drives)), axis=1)
    count, stacked = drives.shape[1], 3 if tilt_variants else 1
    zero = {}
    if tilt_variants:
        zero = {"tilt_pitch": list(range(1, 3 * count, 3)), "tilt_roll": list(range(2, 3 * count, 3))}
    result = _evaluate_batch(params, omega, zero, np.repeat(drives, stacked, axis=1), count * stacked)
    result = result.reshape(result.shape[0], count, stacked, *result.shape[2:])
    result = np.moveaxis(result, 0, 2)  # (E, variant, output, S, n)
    return result if tilt_variants else result[:, 0]
