"""The one OMCT measurement core behind the original and the tailored OMCT.

A measurement drives the washout with an :class:`Excitation`: complex amplitudes of the six
washout inputs at each of its frequencies (small-angle, for the analytic method) and the
time-domain signals that realise them. Each :class:`Probe` reads one OMCT output signal over
one reference amplitude. The original OMCT is one excitation per input axis (the signal
table's amplitudes, one test per probe); the tailored OMCT one multi-axis excitation from a
task's spectra (one axis per probe).

Analytic (vectorised over frequencies and washout settings): the linear washout response
(:func:`rotorcue.cueing.linear.linear_responses`) with each tilt path scaled by the rate
limiter's describing function at that path's tilt amplitude,

    H = H_full + (N_pitch - 1) (H_full - H_no_pitch_tilt) + (N_roll - 1) (H_full - H_no_roll_tilt),

applied to the drive; the stroke predicted by inverse kinematics of the linear pose over a
period. Time domain: the nonlinear engine on the excitation's signals, single-bin DFTs over
the analysed periods, the stroke reached.

Phases follow :mod:`rotorcue.phase`: the analytic curve is continuous over frequency (on the
dense linear curve where the excitation offers one, else over its own points) and anchored
at its largest gain; time-domain phases take their analytic partner's branch. With both
methods each pair is flagged ``methods_disagree`` beyond 1 % in gain or 1 deg in phase.
"""

import functools
import math
from dataclasses import dataclass, field
from typing import Callable, Optional

import numpy as np

from ..cueing.hexapod import actuator_lengths
from ..cueing.linear import as_batch, drive_dependence, limited_responses, linear_responses, stacked_responses
from ..cueing.motion import simulate_motion
from ..cueing.signal_flow import INPUTS, OUTPUTS
from ..phase import anchored, branch_curve, nearest_branch, unwrap
from ..signals import analysis_window, single_bin_dft
from ..vocabulary import SIMULATOR_POSE
from .definitions import record
from .describing import rate_limiter_df
from .outputs import linear_combination, nonlinear_signal

METHODS = ("analytic", "time", "both")
GAIN_TOLERANCE, PHASE_TOLERANCE_DEG = 0.01, 1.0
POSE = SIMULATOR_POSE  # the pose amplitudes' order
_POSE_ROWS = [OUTPUTS.index(name) for name in POSE]  # their rows among the washout's outputs
STROKE_PHASES = 72  # 5 deg steps over a period for the predicted stroke extremes
GUIDE_POINTS = 241  # the dense linear curve the phase branches are read on (where the coarse one steps fast)
COARSE_STEPS = 4  # steps of the coarse guide between consecutive OMCT frequencies (divides the dense grid's 20)
COARSE_FROM = 32  # settings from which the coarse grid and a pass per excitation are cheaper (bench_analytic)
ANCHOR_TIE = 0.9  # coarse local maxima above this fraction of the largest gain are anchor candidates
COARSE_STEP_DEG = 45.0  # a coarse step above this (or an anchor this near +-180 deg) reads the dense curve
_PHASES = np.linspace(0, 2 * np.pi, STROKE_PHASES + 1)[:-1]


@dataclass(frozen=True)
class Probe:
    """One measured ratio: an OMCT output signal (:mod:`.outputs`) over a reference amplitude.

    Attributes
    ----------
    label : int or str
        What the row is: a test number (original OMCT) or an axis (tailored).
    output : str
        OMCT output signal, e.g. ``"specific_force_x"``, ``"pitch_angle"``.
    reference : str
        Key of :attr:`Excitation.references` the gain is referred to.
    unit : str, optional
        Gain unit for the rows (None: not reported).
    """

    label: object
    output: str
    reference: str
    unit: Optional[str] = None


@dataclass
class Excitation:
    """One drive of the washout at a set of frequencies.

    Attributes
    ----------
    omega : ndarray, shape (F,)
        Frequencies (rad/s).
    drive : ndarray of complex, shape (6, F)
        Small-angle washout input amplitudes (:data:`INPUTS` order; specific forces as
        deviations from rest), output phase referred to sin(omega t).
    references : dict
        ``{name: ndarray of complex, shape (F,)}``: the amplitudes the probes' gains refer to.
    probes : tuple of Probe
    time_signals : callable
        ``time_signals(k, time) -> (inputs, references)``: the nonlinear washout input records
        at frequency index k and the reference records (same keys as :attr:`references`).
    unit_drive : callable, optional
        ``unit_drive(grid) -> ndarray (6, G)``: the drive per unit reference on a dense grid,
        for the phase guide (linear); None reads the branches on the points themselves.
    """

    omega: np.ndarray
    drive: np.ndarray
    references: dict
    probes: tuple
    time_signals: Callable
    unit_drive: Optional[Callable] = None
    name: str = field(default="")


def tilt_amplitudes(settings, excitation):
    """Pitch and roll tilt-command amplitudes (rad) of an excitation, each shape (S, F):
    abs(K LP f / g) for f_x and f_y (small angles)."""
    batch = as_batch(settings)
    return _tilt_amplitudes(batch, np.asarray(excitation.omega, dtype=float), excitation.drive)


def largest_tilts(settings, excitations):
    """Each excitation's largest tilt command over its frequencies (rad, small angles: the larger
    of :func:`tilt_amplitudes`' two), shape (E, S); those at one grid in one evaluation."""
    batch = as_batch(settings)
    result = np.empty((len(excitations), len(batch)))
    for group in _grids(excitations):
        drives = np.stack([np.asarray(excitations[k].drive) for k in group])  # (E, 6, F)
        pitch, roll = _tilt_amplitudes(batch, np.asarray(excitations[group[0]].omega, dtype=float), drives)
        result[group] = np.maximum(pitch, roll).max(axis=-1)
    return result


def _tilt_amplitudes(batch, omega, drive):
    """:func:`tilt_amplitudes` for drives of shape (..., 6, F): each (..., S, F)."""
    drive = np.asarray(drive)[..., None, :]  # (..., 6, 1, F): a settings axis
    axes, g = batch.axes, batch.gravity
    fx, fy = INPUTS.index("specific_force_x"), INPUTS.index("specific_force_y")
    pitch = np.abs(axes["surge"]["gain"] * batch.filter_response("lowpass", "surge", omega) * drive[..., fx, :, :] / g)
    roll = np.abs(axes["sway"]["gain"] * batch.filter_response("lowpass", "sway", omega) * drive[..., fy, :, :] / g)
    return pitch, roll


def _grids(excitations):
    """Indices of the excitations grouped by frequency grid, in order (one pass per group)."""
    groups = {}
    for k, excitation in enumerate(excitations):
        groups.setdefault(np.asarray(excitation.omega, dtype=float).tobytes(), []).append(k)
    return list(groups.values())


def _combine(per_output, output, omega, gravity, names=OUTPUTS):
    """An OMCT output signal from the linear washout outputs (``[output, ..., F]``, the rows
    ``names``)."""
    return sum(
        np.asarray(c) * per_output[names.index(name)] for name, c in linear_combination(output, omega, gravity).items()
    )


@dataclass
class AnalyticResult:
    """Analytic values of one excitation for S settings.

    Attributes
    ----------
    values : dict
        ``{probe label: ndarray of complex, shape (S, F)}``, output over reference.
    rate_limited : ndarray of bool, shape (S, F)
    pose : ndarray of complex, shape (S, 6, F)
        Pose amplitudes (m, rad), :data:`POSE` order.
    """

    values: dict
    rate_limited: np.ndarray
    pose: np.ndarray

    def taken(self, settings):
        """The result of the settings at the indices ``settings`` (each an index of this one's)."""
        values = {label: value[settings] for label, value in self.values.items()}
        return AnalyticResult(values, self.rate_limited[settings], pose_rows(self.pose, settings))


def pose_rows(pose, settings):
    """Poses (S, 6, F) of the settings at ``settings``, laid out as the flow's outputs are, pose
    by pose (memory (6, S, F)): the predicted stroke reads them a fifth faster so than row by row."""
    return pose.swapaxes(0, 1)[:, settings].swapaxes(0, 1)


def distinct_settings(settings, excitation):
    """``(first, inverse)`` of :func:`_distinct` (None, None where it does not cut, or where
    :func:`analytic_many` does not, below :data:`COARSE_FROM` settings): what a consumer of many
    settings' results may compute once per distinct setting."""
    settings = as_batch(settings)
    if len(settings) < COARSE_FROM:
        return None, None
    _, first, inverse = _distinct(settings, excitation)
    return first, inverse


def analytic(settings, excitation, describing_function=True):
    """Analytic responses of an excitation, vectorised over settings and frequencies.

    Parameters
    ----------
    settings : sequence of WashoutParameters
        S settings (all with the same gravity as their outputs' combination assumes).
    excitation : Excitation
    describing_function : bool
        Scale the tilt paths by the rate limiter's describing function.

    Returns
    -------
    AnalyticResult
    """
    return analytic_many(settings, [excitation], describing_function)[0]


def analytic_many(settings, excitations, describing_function=True):
    """:func:`analytic` of several excitations; for fewer than :data:`COARSE_FROM` settings
    those at the same frequencies in one pass over the flow
    (:func:`rotorcue.cueing.linear.stacked_responses`) and one describing function (the same
    values, one walk instead of one per excitation). From :data:`COARSE_FROM` settings (a batch's
    arithmetic, not its Python, is the cost) one pass per excitation, a rate-limited one with its
    tilts scaled by the describing function (:func:`rotorcue.cueing.linear.limited_responses`, one
    pass instead of the split's three) whose rejoin is found by Newton's method: the few-settings
    values to rounding (``tests/test_linear_fast.py``: 1e-12), which keeps every row a report
    writes (one setting, or a handful) the bits it had.

    Returns
    -------
    list of AnalyticResult
        In the excitations' order.
    """
    settings = as_batch(settings)
    results = [None] * len(excitations)
    if len(settings) >= COARSE_FROM:
        for k, excitation in enumerate(excitations):
            part, _, inverse = _distinct(settings, excitation)
            result = _analytic_group(part, [excitation], describing_function, many=True)[0]
            results[k] = result if inverse is None else result.taken(inverse)
        return results
    for group in _grids(excitations):
        members = [excitations[k] for k in group]
        for k, result in zip(group, _analytic_group(settings, members, describing_function, many=False)):
            results[k] = result
    return results


def _analytic_group(settings, members, describing_function, many):
    """:func:`analytic_many` of excitations at one grid in one pass (few settings: ``many`` False)
    or of one excitation (``many``: its tilts scaled in one pass, Newton's rejoin)."""
    # Few settings: a pass's cost is its Python overhead, paid once for the stack. Many: its
    # arithmetic, which stacking adds to (the inputs a drive leaves at rest carried as zeros).
    gravity = settings.settings[0].gravity
    omega = np.asarray(members[0].omega, dtype=float)
    drives = np.stack([np.asarray(e.drive) for e in members])  # (E, 6, F)
    limited = np.zeros((len(members), len(settings), omega.size), dtype=bool)
    linear = np.ones(len(members), dtype=bool)
    if describing_function:
        pitch_amp, roll_amp = _tilt_amplitudes(settings, omega, drives)  # (E, S, F)
        rejoin = "newton" if many else "bisection"
        n_pitch, n_roll = rate_limiter_df(np.stack([pitch_amp, roll_amp]), omega, settings.rate_limit, rejoin)
        limited = np.maximum(pitch_amp, roll_amp) * omega > settings.rate_limit
        linear = np.all((n_pitch == 1) & (n_roll == 1), axis=(1, 2))
    if np.all(linear):
        per_output = stacked_responses(settings, omega, drives)  # (E, 9, S, F)
    elif many:  # one excitation: its tilts scaled in one pass, not three
        per_output = [limited_responses(settings, omega, drives[0], n_pitch[0], n_roll[0])]
    else:
        variants = stacked_responses(settings, omega, drives, tilt_variants=True)  # (E, 3, 9, S, F)
        per_output = []
        for e, (full, no_pitch, no_roll) in enumerate(variants):
            if linear[e]:
                per_output.append(full)
            else:
                per_output.append(full + (n_pitch[e] - 1) * (full - no_pitch) + (n_roll[e] - 1) * (full - no_roll))
    results = []
    for excitation, outputs, limits in zip(members, per_output, limited):
        values = {
            p.label: _combine(outputs, p.output, omega, gravity) / excitation.references[p.reference]
            for p in excitation.probes
        }
        results.append(AnalyticResult(values, limits, outputs[_POSE_ROWS].swapaxes(0, 1)))  # (S, 6, F)
    return results


def _distinct(settings, excitation):
    """Many settings cut to one of each that differs in what an excitation's responses depend on
    (the settings of the axes its drive reaches on the way to the probes' and the pose's outputs,
    :func:`rotorcue.cueing.linear.drive_dependence`; gravity, the wiring, and the rate limit where
    a tilt is reached): ``(part, first, inverse)`` with ``part`` the batch of the settings at
    ``first``, whose results at ``inverse`` are every setting's, bit for bit (the arithmetic is
    elementwise over settings). A sweep of the surge channel's settings thus evaluates the yaw drive
    once. ``(settings, None, None)`` where fewer than a fifth of the settings repeat another's."""
    driven = tuple(name for name, row in zip(INPUTS, np.asarray(excitation.drive)) if row.any())
    read = set(_probe_outputs(excitation.probes)) | set(POSE)
    outputs = tuple(name for name in OUTPUTS if name in read)
    axes, tilted = set(), False
    for structure, members in settings.members.items():
        if members:
            reached, tilts = drive_dependence(structure, driven, outputs)
            axes |= reached
            tilted |= tilts
    first, inverse = settings.distinct(axes, rate_limit=tilted)
    if first.size > 0.8 * len(settings):
        return settings, None, None
    return settings.subset(first.tolist()), first, inverse


def predicted_stroke(geometry, pose):
    """Actuator length range over one period of the linear pose Im(P exp(j phi)).

    Parameters
    ----------
    pose : ndarray of complex, shape (..., 6)

    Returns
    -------
    low, high : ndarray, shape (...)
    """
    pose = np.asarray(pose)
    poses = np.imag(pose[..., None, :] * np.exp(1j * _PHASES)[:, None])  # (..., phases, 6)
    lengths = actuator_lengths(geometry, poses)
    return lengths.min(axis=(-2, -1)), lengths.max(axis=(-2, -1))


def analytic_phases(settings, excitation, values):
    """Phases (deg, shape (S, F)) of each probe's analytic values by the branch rule, continuous
    along the linear curve where the excitation has a unit drive (else along its own points) and
    anchored at the largest gain among the excitation's frequencies.

    A few settings (fewer than :data:`COARSE_FROM`) are read on the dense grid in one pass. Many
    are unwrapped on a coarse grid (:data:`COARSE_STEPS` steps between OMCT frequencies,
    every fifth point of the :data:`GUIDE_POINTS`-point dense grid), and each setting on the
    dense grid only within the coarse intervals where its own phase steps by more than
    :data:`COARSE_STEP_DEG`, on a grid of its own (read on the intervals any setting needed, a
    batch of settings apart on every axis read nearly the whole dense grid). That is the dense
    grid's unwrapping wherever the phase's net change over a coarse interval is below 180 deg: a
    lightly damped zero pair that the coarse grid steps over shows as a step of about 180 deg and
    is refined. The anchor, the dense grid's largest gain, lies beside one of the coarse curve's
    local maxima near the largest (above :data:`ANCHOR_TIE` of it); where those disagree on the
    branch, or a steep interval lies between them, or one is within a step of +-180 deg, the
    intervals beside that setting's maxima are read densely too (``tests/test_linear_fast.py``
    checks the two grids against each other)."""
    return analytic_phases_many(settings, [excitation], [values])[0]


def analytic_phases_many(settings, excitations, values):
    """:func:`analytic_phases` of several excitations (``values`` one dict per excitation); for
    few settings the dense curves of those at the same frequencies in one pass over the flow."""
    settings = as_batch(settings)
    phases = [None] * len(excitations)
    dense_pass = []
    for k, (excitation, value) in enumerate(zip(excitations, values)):
        omega = np.asarray(excitation.omega, dtype=float)
        if excitation.unit_drive is None or omega.size < 2:
            phases[k] = {
                p.label: branch_curve(_degrees(value[p.label]), np.abs(value[p.label])) for p in excitation.probes
            }
        elif len(settings) < COARSE_FROM:  # few settings: one dense pass
            dense_pass.append(k)
        else:
            part, first, inverse = _distinct(settings, excitation)
            if inverse is None:
                phases[k] = _coarse_phases(settings, excitation, value)
            else:
                some = _coarse_phases(part, excitation, {label: v[first] for label, v in value.items()})
                phases[k] = {label: phase[inverse] for label, phase in some.items()}
    for group in _grids([excitations[k] for k in dense_pass]):
        members = [dense_pass[k] for k in group]
        omega = np.asarray(excitations[members[0]].omega, dtype=float)
        grid, at = _guide_grid(omega.tobytes())
        per_output = stacked_responses(settings, grid, [excitations[k].unit_drive(grid) for k in members])
        rows, curves = [], []  # every probe of the group: its branch rule applied once to them all
        for k, outputs in zip(members, per_output):
            phases[k] = {}
            for label, response in _probe_values(outputs, excitations[k], grid, settings).items():
                rows.append((k, label))
                curves.append(response)
        curves = np.stack(curves)  # (probe, S, G)
        guides = anchored(_continuous(curves), np.abs(curves))[..., at]
        raw = _degrees(np.stack([values[k][label] for k, label in rows]))
        for (k, label), phase in zip(rows, nearest_branch(raw, guides)):
            phases[k][label] = phase
    return phases


def _degrees(value):
    return np.degrees(np.angle(value))


@functools.lru_cache(maxsize=64)
def _guide_grid(omega_bytes):
    """The few-settings guide's grid, the dense grid and the excitation's own frequencies, and
    where those lie on it (read-only; built once per frequency set)."""
    omega = np.frombuffer(omega_bytes, dtype=float)
    grid = np.union1d(_dense_grid(omega), omega)
    at = np.searchsorted(grid, omega)
    grid.setflags(write=False)
    at.setflags(write=False)
    return grid, at


@functools.lru_cache(maxsize=64)
def _coarse_grid(omega_bytes):
    """The many-settings guide's grids: the dense grid and the coarse one (every
    :data:`COARSE_STEPS`-th step's point of it and the excitation's own frequencies), read-only,
    built once per frequency set."""
    omega = np.frombuffer(omega_bytes, dtype=float)
    dense = _dense_grid(omega)
    coarse = np.union1d(dense[:: (GUIDE_POINTS - 1) // (COARSE_STEPS * (omega.size - 1))], omega)
    dense.setflags(write=False)
    coarse.setflags(write=False)
    return dense, coarse


@functools.lru_cache(maxsize=64)
def _owners(omega_bytes):
    """For each of the dense grid's points, the coarse interval it lies in and whether inside it
    (not on the coarse grid itself), read-only: a setting's intervals at those give its points."""
    dense, coarse = _coarse_grid(omega_bytes)
    interval = np.clip(np.searchsorted(coarse, dense, side="right") - 1, 0, coarse.size - 2)
    interior = (dense > coarse[interval]) & (dense < coarse[interval + 1])
    interval.setflags(write=False)
    interior.setflags(write=False)
    return interval, interior


def _dense_grid(omega):
    """The dense phase guide's :data:`GUIDE_POINTS` log-spaced frequencies over an excitation's span."""
    return np.logspace(np.log10(omega[0]), np.log10(omega[-1]), GUIDE_POINTS)


def _coarse_phases(settings, excitation, values):
    """Many settings' phases: the coarse grid, refined where it steps fast (:func:`analytic_phases`)."""
    omega = np.asarray(excitation.omega, dtype=float)
    raw = {p.label: _degrees(values[p.label]) for p in excitation.probes}
    dense, coarse = _coarse_grid(omega.tobytes())
    responses = _probe_responses(settings, excitation, coarse)
    refine = np.zeros((len(settings), coarse.size - 1), dtype=bool)  # each setting's intervals read densely
    curves = {label: _continuous(r) for label, r in responses.items()}
    gains = {label: np.abs(r) for label, r in responses.items()}
    for label in responses:
        continuous = curves[label]
        steep = np.abs(np.diff(continuous, axis=-1)) > COARSE_STEP_DEG
        refine |= steep
        # The anchor: the dense grid's largest gain lies beside one of the coarse curve's local
        # maxima that come near the largest. Where those sit on different branches, or one lies
        # within a step of +-180 deg, read the intervals beside each of them densely.
        gain = gains[label]
        peaks = _local_maxima(gain) & (gain >= ANCHOR_TIE * gain.max(-1, keepdims=True))
        first = np.argmax(peaks, axis=-1)
        last = peaks.shape[-1] - 1 - np.argmax(peaks[:, ::-1], axis=-1)
        between = np.arange(steep.shape[-1]) >= first[:, None]
        between &= np.arange(steep.shape[-1]) < last[:, None]
        uncertain = np.any(steep & between, axis=-1)  # the coarse curve's continuity between them is not known
        # Each peak's branch (the anchor's shift) and nearness to +-180 deg, at the peaks only.
        rows, columns = np.nonzero(peaks)
        at_peaks = continuous[rows, columns]
        shift = np.ceil((at_peaks - 180.0) / 360.0)
        edge = np.abs(np.mod(at_peaks + 180.0, 360.0) - 180.0) > 180.0 - COARSE_STEP_DEG
        on_first = np.ceil((continuous[np.arange(len(first)), first] - 180.0) / 360.0)
        near = uncertain.copy()
        near[rows[edge | (shift != on_first[rows])]] = True
        beside = peaks[near]  # the intervals on either side of each of those settings' peaks
        refine[near] |= beside[:, :-1] | beside[:, 1:]
    at = np.searchsorted(coarse, omega)
    guides = {label: anchored(curves[label], gains[label])[:, at] for label in responses}
    # Each setting that needs it again, on the coarse grid and the dense grid's points inside its
    # own intervals (a grid of its own, as many points for each: the last repeated, which a
    # continuous curve and a largest gain do not notice).
    interval, interior = _owners(omega.tobytes())
    points = refine[:, interval] & interior  # (S, dense points): those inside its intervals
    counts = points.sum(axis=-1)
    members = np.flatnonzero(counts)
    if members.size:
        count = counts[members]
        chosen = np.argsort(~points[members], axis=-1, kind="stable")[:, : count.max()]  # its points first, in order
        last = chosen[np.arange(members.size), count - 1][:, None]
        chosen = np.where(np.arange(chosen.shape[1]) < count[:, None], chosen, last)
        extra = dense[chosen]  # (M, K)
        part = settings if members.size == len(settings) else settings.subset(members.tolist())
        more = _probe_responses(part, excitation, extra)
        grid = np.concatenate([np.broadcast_to(coarse, (members.size, coarse.size)), extra], axis=-1)
        order = np.argsort(grid, axis=-1, kind="stable")
        position = np.empty_like(order)
        np.put_along_axis(position, order, np.arange(order.shape[1])[None, :], axis=-1)
        at = position[:, at]  # where the OMCT frequencies lie on each setting's grid
        for label, response in more.items():
            merged = np.take_along_axis(np.concatenate([responses[label][members], response], axis=-1), order, axis=-1)
            guides[label][members] = np.take_along_axis(anchored(_continuous(merged), np.abs(merged)), at, axis=-1)
    return {p.label: nearest_branch(raw[p.label], guides[p.label]) for p in excitation.probes}


def _local_maxima(gain):
    """Points not below either neighbour along the last axis (an end against -1, below any gain)."""
    peaks = np.empty(gain.shape, dtype=bool)
    peaks[..., 1:] = gain[..., 1:] >= gain[..., :-1]
    peaks[..., :1] = gain[..., :1] >= -1.0
    peaks[..., :-1] &= gain[..., :-1] >= gain[..., 1:]
    peaks[..., -1:] &= gain[..., -1:] >= -1.0
    return peaks


def _continuous(response):
    """Phase (deg) of responses along their last axis, unwrapped (no anchor)."""
    return np.degrees(unwrap(np.angle(response)))


def _probe_responses(settings, excitation, grid):
    """``{probe label: linear response on grid, shape (S, G)}`` for the excitation's unit drive
    (only the washout outputs the probes read: :func:`_probe_outputs`)."""
    names = _probe_outputs(excitation.probes)
    per_output = linear_responses(settings, grid, drive=excitation.unit_drive(grid), outputs=names)
    gravity = settings.settings[0].gravity
    return {p.label: _combine(per_output, p.output, grid, gravity, names) for p in excitation.probes}


def _probe_outputs(probes):
    """The washout outputs (:data:`OUTPUTS` order) the probes' signals are formed from."""
    read = {name for p in probes for name in linear_combination(p.output, np.ones(1), 1.0)}
    return tuple(name for name in OUTPUTS if name in read)


def _probe_values(per_output, excitation, grid, settings):
    """``{probe label: response}`` from the linear outputs ``per_output`` (9, S, G) on grid."""
    gravity = settings.settings[0].gravity
    return {p.label: _combine(per_output, p.output, grid, gravity) for p in excitation.probes}


def _row(probe, method, omega, gain, phase, limited, low, high, geometry):
    row = {
        "label": probe.label,
        "method": method,
        "omega_rad_s": float(omega),
        "gain": float(gain),
        "phase_deg": float(phase),
    }
    if probe.unit is not None:
        row["gain_unit"] = probe.unit
    row.update(
        rate_limited=bool(limited),
        actuator_min_m=float(low),
        actuator_max_m=float(high),
        in_stroke=bool(geometry.min_operational_length <= low and high <= geometry.max_operational_length),
    )
    return row


def _analysed_record(omega, table, records):
    """Sample times, the discarded transient and the DFT's window of one frequency, built once
    per measurement in ``records`` (every excitation at that frequency shares them)."""
    key = float(omega)
    if key not in records:
        time, discard = record(omega, table)
        records[key] = (time, discard, analysis_window(time, omega, discard))
    return records[key]


def time_domain(washout, excitation, k, table, geometry, stroke_limit=False, records=None):
    """One time-domain run of an excitation at frequency index k (``records``: a dict the
    runs of one measurement share, :func:`_analysed_record`).

    Returns
    -------
    values : dict
        ``{probe label: complex}`` output over reference fundamentals.
    rate_limited : bool
    stroke : (float, float)
        Actuator length range reached (m).
    """
    omega = float(excitation.omega[k])
    time, discard, window = _analysed_record(omega, table, {} if records is None else records)
    inputs, references = excitation.time_signals(k, time)
    # Stroke extremes of a smooth pose: >= 64 samples per period and >= 20 Hz suffice.
    outputs, stroke = simulate_motion(
        washout,
        geometry,
        time,
        inputs,
        stroke_limit=stroke_limit,
        stroke_check_interval=min(2 * math.pi / omega / 64, 0.05),
        evenly_sampled=True,  # record() builds the times
        initial="rest",  # the excitations start from rest; the analytic steady state is measured after discard
        angular_accelerations=False,  # rotational outputs are measured through the angles (.outputs)
    )
    names = sorted({p.reference for p in excitation.probes})
    measured = [nonlinear_signal(p.output, outputs, omega, washout.gravity) for p in excitation.probes]
    signals = np.stack([references[n] for n in names] + [m[0] for m in measured])
    bins = single_bin_dft(time, signals, omega, discard, window)
    reference = dict(zip(names, bins[: len(names)]))
    values = {
        p.label: factor * value / reference[p.reference]
        for p, (_, factor), value in zip(excitation.probes, measured, bins[len(names) :])
    }
    return values, bool(outputs["rate_limited"]), (stroke["actuator_min_m"], stroke["actuator_max_m"])


def measure(washout, excitations, method, table, geometry, stroke_limit=False, progress=None):
    """Measure excitations with one washout setting: analytic, time domain or both.

    Parameters
    ----------
    washout : WashoutParameters
    excitations : list of Excitation
    method : {"analytic", "time", "both"}
    table : SignalTable
        Record lengths and sample rate of the time domain.
    geometry : HexapodGeometry
    stroke_limit : bool
        Time domain through the stroke-limited hexapod.
    progress : callable, optional
        Called with (done, total) after each time-domain run (or each excitation).

    Returns
    -------
    list of dict
        ``label, method, omega_rad_s, gain, phase_deg[, gain_unit], rate_limited,
        actuator_min_m, actuator_max_m, in_stroke`` and, with both methods,
        ``methods_disagree``; per probe: analytic rows then time rows, by frequency.
    """
    settings = as_batch([washout])  # one batch: the excitations share its filter responses
    total = sum(len(e.omega) for e in excitations) if method != "analytic" else len(excitations)
    done, rows = 0, []
    records = {}  # each frequency's record and DFT window, shared by the excitations
    results = analytic_many(settings, excitations, describing_function=method != "time")
    every_phase = analytic_phases_many(settings, excitations, [result.values for result in results])
    for excitation, result, phases in zip(excitations, results, every_phase):
        analytic_rows = {p.label: [] for p in excitation.probes}
        time_rows = {p.label: [] for p in excitation.probes}
        if method != "time":
            low, high = predicted_stroke(geometry, np.moveaxis(result.pose[0], 0, -1))
        for k, omega in enumerate(excitation.omega):
            for p in excitation.probes:
                a = result.values[p.label][0, k]
                analytic_rows[p.label].append(
                    _row(
                        p,
                        "analytic",
                        omega,
                        abs(a),
                        phases[p.label][0, k],
                        result.rate_limited[0, k],
                        *((low[k], high[k]) if method != "time" else (math.nan, math.nan)),
                        geometry,
                    )
                )
            if method == "analytic":
                continue
            values, limited, (reached_low, reached_high) = time_domain(
                washout, excitation, k, table, geometry, stroke_limit, records
            )
            for p in excitation.probes:
                v = values[p.label]
                phase = nearest_branch(np.degrees(np.angle(v)), phases[p.label][0, k])
                time_rows[p.label].append(
                    _row(p, "time", omega, abs(v), phase, limited, reached_low, reached_high, geometry)
                )
            done += 1
            if progress:
                progress(done, total)
        if method == "analytic":
            done += 1
            if progress:
                progress(done, total)
        for p in excitation.probes:
            if method == "both":
                for a, t in zip(analytic_rows[p.label], time_rows[p.label]):
                    disagree = (
                        abs(t["gain"] - a["gain"]) > GAIN_TOLERANCE * max(a["gain"], 1e-12)
                        or abs(t["phase_deg"] - a["phase_deg"]) > PHASE_TOLERANCE_DEG
                    )
                    a["methods_disagree"] = t["methods_disagree"] = bool(disagree)
            if method != "time":
                rows += analytic_rows[p.label]
            if method != "analytic":
                rows += time_rows[p.label]
    return rows
