"""Washout tuning by optimisation: the settings that cue a task's own motion best while the
hexapod stays inside its stroke.

**Fidelity objective** (task, lower is better). The tailored OMCT (reference ch. 5) measures
each direct channel at the task's own input spectrum, with the other axes at their measured
amplitude ratio and phase. Taken at every FFT bin of the trace instead of at 12 smoothed
points, and weighted by each axis' own input power, its error from unity gain and zero phase is::

    J_a = sum_k |H_a(w_k) - 1|^2 |X_a(w_k)|^2 / sum_k |X_a(w_k)|^2
        = sum_k |Y_a(w_k) - X_a(w_k)|^2 / sum_k |X_a(w_k)|^2,

where X_a is the aircraft input and Y_a the simulator's cue on axis a (pitch, roll, yaw
acceleration; surge, sway, heave specific force) at bin w_k of the OMCT band (0.1-15.85 rad/s),
Y from the linear washout driven by all axes together (:func:`rotorcue.cueing.linear.linear_responses`).
H_a = Y_a / X_a is the tailored OMCT's FRF; the weight abs(X_a)^2 is why the form on the right
needs no division by a vanishing input. J_a = 1 is "no cue at all", 0 a perfect cue. The
direct axes are those the trace excites (three for the 3-DOF tasks).

False cues: the tilt coordination rotates the cab, a rotation the aircraft did not make. Its
rate through the semicircular canals (5.9 H_SCC, unit mid-band gain, :mod:`rotorcue.cueing.vestibular`)
above the canal threshold T = 0.5 deg/s (the high estimate there) is penalised as
P = mean_t max(0, abs(r_perceived(t)) - T)^2 / T^2, per tilt axis. The objective is
mean_a J_a + sum P.

**Constraints** (predicted analytically during the search, from the same linear responses):
the actuator stroke used (below) at most ``1 - stroke_margin``, and the tilt rate at most the
washout's tilt rate limit, so that the limiter stays idle and the linear prediction holds.
Stroke used is the largest actuator excursion from neutral as a fraction of the operational
excursion on its side: max((L - L0) / (L_max,op - L0), (L0 - L) / (L0 - L_min,op)); 1 is the
operational limit. The prediction is the linear pose (x, y, z, roll, pitch, yaw) from the
inverse FFT of its response to the trace (zero-padded to twice its length, so it is the
linear system's response from its start, not a periodic one), through the inverse kinematics.

**Start**: as the engine's (:data:`rotorcue.cueing.engine.INITIAL_STATES`). Settled (the
default, a simulator engaged in trim), the washout holds its steady state for the first sample
u_0 before the record (its specific forces; a trim has no angular acceleration,
:data:`rotorcue.cueing.engine.HELD_INPUTS`), so over the record the linear outputs are y = H (u - u_0) + y_s(u_0),
H from rest on the deviations from the first sample and y_s the settled outputs
(:func:`rotorcue.cueing.linear.settled_outputs`: the tilt K f_0 / g, positions at neutral).
The fidelity then compares the cue's and the aircraft's deviations from trim, Y = H X with X the
spectrum of u - u_0 (the trim itself is no motion to cue), the pose is the constant y_s plus the
inverse FFT, and the tilt rate and false cue come from the moving part alone (a constant tilt
has no rate). At rest, X is the spectrum of the deviation from rest and y_s = 0.

**Search**: scipy's ``differential_evolution`` with ``vectorized=True``, whose population is
evaluated in one vectorised call (settings along an array axis; this replaces worker
processes), constraints by Lampinen's rule. Then the best point is checked in the time
domain: the nonlinear engine (rate limiter, Euler rotations) and the inverse kinematics on the
whole trace. Where the time domain uses more stroke than ``1 - stroke_margin`` (the linear
prediction misses second-order terms such as the vertical acceleration f_x sin(theta) of a
large tilt), the predicted-stroke limit is scaled by the ratio seen at that optimum and the
search is repeated, at most :data:`MAX_ROUNDS` times; ``best["rounds"]`` records each.

**Second objective**, reported for comparison: the distance of the direct OMCT tests at 1 rad/s
from the Sinacori-Schroeder high-fidelity box (gain deficit or excess and phase distortion
beyond the box, summed in squares, phase in units of the box's limit).
"""

import math
import time as clock
from dataclasses import dataclass

import numpy as np
from scipy.optimize import NonlinearConstraint, differential_evolution

from ..cueing.engine import DEFAULT_INITIAL, HELD_INPUTS, INITIAL_STATES
from ..cueing.hexapod import actuator_lengths, load_geometry
from ..cueing.linear import WashoutBatch, linear_responses, lowpass_response, settled_outputs
from ..cueing.motion import simulate_motion
from ..cueing.parameters import valid_keys
from ..cueing.signal_flow import INPUTS, OUTPUTS
from ..errors import RotorcueError, out_of_range
from ..validation import Rule
from ..vocabulary import ACTUATOR_LENGTHS, AXES, AXIS_CUES, AXIS_INPUTS, ROTATIONAL_AXES, SIMULATOR_POSE
from .criteria import CRITERION_FREQUENCY, DIRECT_TESTS, load_regions
from .definitions import load_signal_table
from .run import analytic_batch

MAX_ROUNDS = 3  # searches, each with the predicted-stroke limit recalibrated by the time domain
CANAL_THRESHOLD = math.radians(0.5)  # rad/s, the high estimate of rotorcue.cueing.vestibular
POSE = SIMULATOR_POSE
POSE_BAND = 30.0  # rad/s: the pose (position ~ 1/omega^2) above it is below 0.1 mm for these tasks
POSE_INTERVAL = 0.05  # s between inverse-kinematics samples of the predicted pose
# The zero-frequency bin is evaluated here: the responses the pose needs have finite limits at
# zero frequency (a position after a second-order high-pass in the uncompensated wiring,
# K / omega_n^2 per m/s^2; a tilt, K / g), which 1 / s^2 cannot be evaluated at exactly.
DC_OMEGA = 1e-6  # rad/s
# The pose samples are synthesised from the kept bins by one matrix product where the matrix
# (bins x samples, complex) stays within this many entries (16 MB at the bound); beyond it by the
# full inverse FFT. The padded lengths of task traces (2 x samples) often have a large prime factor
# (9002 = 2 x 7 x 643), so the FFT goes through Bluestein's algorithm: on the tuning report's
# take-off (430 bins, 901 samples, 48 settings) the product takes 2.2 ms against the FFT's 11.9 ms.
SYNTHESIS_ENTRIES = 1 << 20
# Direct axes: (aircraft input, simulator output, frequency factor of the output).
# The simulator's attitude is an angle: its acceleration is -w^2 times it.
DIRECT = {axis: (AXIS_INPUTS[axis], AXIS_CUES[axis], "-w2" if axis in ROTATIONAL_AXES else "1") for axis in AXES}


@dataclass
class TaskSpectrum:
    """A trace's washout inputs as a spectrum (zero-padded rfft), for the linear predictions.

    Attributes
    ----------
    omega : ndarray, shape (K,)
        Bin frequencies in [0, POSE_BAND] rad/s, the zero-frequency bin at :data:`DC_OMEGA`.
    drive : ndarray of complex, shape (6, K)
        Input deviations per bin (:data:`INPUTS` order), from the first sample (``start``
        ``steady``) or from rest, scaled so that the inverse rfft of a response times ``drive``
        is the response's time history.
    band : ndarray of bool, shape (K,)
        Bins inside the OMCT band (the fidelity objective's bins).
    axes : tuple of str
        The direct axes the trace excites.
    n, dt, samples : int, float, ndarray
        Padded length, sample interval (s), indices of the pose samples inside the record.
    bins : ndarray of int
        The rfft bins ``omega`` are.
    trace : dict
        The trace (for the time-domain check).
    start : str
        :data:`rotorcue.cueing.engine.INITIAL_STATES`: the washout settled for the first sample
        (``steady``) or at rest.
    held : ndarray, shape (6,)
        What the settled washout holds: the first sample's deviations from rest of
        :data:`rotorcue.cueing.engine.HELD_INPUTS` (zero at rest and for the angular accelerations).
    synthesis : ndarray or None
        (bins, samples) complex: the inverse real DFT restricted to the kept bins and the pose
        samples, ``history = Re(values @ synthesis)``; None beyond :data:`SYNTHESIS_ENTRIES`.
    """

    omega: np.ndarray
    drive: np.ndarray
    band: np.ndarray
    axes: tuple
    n: int
    dt: float
    samples: np.ndarray
    bins: np.ndarray
    trace: dict
    start: str
    held: np.ndarray
    synthesis: np.ndarray | None = None


def task_spectrum(trace, gravity, table=None, start=DEFAULT_INITIAL):
    """The :class:`TaskSpectrum` of a trace (``t`` plus any washout inputs; missing ones at rest),
    the washout started as ``start`` (:data:`rotorcue.cueing.engine.INITIAL_STATES`)."""
    if start not in INITIAL_STATES:
        raise out_of_range("start", start, " | ".join(INITIAL_STATES))
    table = table or load_signal_table()
    t = np.asarray(trace["t"], dtype=float)
    dt = float(np.mean(np.diff(t)))
    n = 2 * t.size
    omega_all = 2 * np.pi * np.fft.rfftfreq(n, dt)
    keep = omega_all <= POSE_BAND  # the mean too: a response with a finite zero-frequency limit moves it
    rest = {"specific_force_z": -gravity}
    drive = np.zeros((len(INPUTS), int(keep.sum())), dtype=complex)
    held = np.zeros(len(INPUTS))
    axes = []
    for i, name in enumerate(INPUTS):
        if name not in trace:
            continue
        deviation = np.asarray(trace[name], dtype=float) - rest.get(name, 0.0)
        if np.any(deviation):
            if start == "steady" and name in HELD_INPUTS:
                held[i] = deviation[0]
            drive[i] = np.fft.rfft(deviation - held[i], n)[keep]
            axes += [axis for axis, (inp, _, _) in DIRECT.items() if inp == name]
    if not axes:
        raise RotorcueError("the trace has no washout input that moves; valid: any of " + ", ".join(INPUTS))
    omega = omega_all[keep]
    omega[0] = DC_OMEGA
    band = (omega >= table.frequencies[0]) & (omega <= table.frequencies[-1])
    samples = np.arange(0, t.size, max(1, int(round(POSE_INTERVAL / dt))))
    bins = np.flatnonzero(keep)
    synthesis = _synthesis(bins, samples, n) if bins.size * samples.size <= SYNTHESIS_ENTRIES else None
    return TaskSpectrum(omega, drive, band, tuple(axes), n, dt, samples, bins, dict(trace), start, held, synthesis)


def _synthesis(bins, samples, n):
    """The inverse real DFT of length ``n`` from ``bins`` to ``samples``:
    x[j] = (1/n) [X_0 + 2 Re sum_k X_k exp(2 pi i k j / n)] (+ X_{n/2} (-1)^j / n), as a matrix whose
    real part of ``values @ matrix`` is the history (numpy's irfft, which reads only the real part
    of the zero and Nyquist bins)."""
    weight = np.where((bins == 0) | (2 * bins == n), 1.0 / n, 2.0 / n)
    return weight[:, None] * np.exp(2j * np.pi * (np.outer(bins, samples) % n) / n)  # k j mod n: exact


def _history(spectrum, values):
    """Time histories (..., samples) of responses ``values`` (..., K) to the task's drive."""
    if spectrum.synthesis is not None:
        return (values @ spectrum.synthesis).real
    full = np.zeros(values.shape[:-1] + (spectrum.n // 2 + 1,), dtype=complex)
    full[..., spectrum.bins] = values
    return np.fft.irfft(full, spectrum.n)[..., spectrum.samples]


def stroke_fraction(geometry, low, high):
    """Stroke used from actuator length extremes: the larger excursion from neutral as a
    fraction of the operational excursion on its side,
    max((high - L0) / (L_max,op - L0), (L0 - low) / (L0 - L_min,op)); 1 is the operational limit.

    Parameters
    ----------
    geometry : HexapodGeometry
    low, high : float or ndarray
        Shortest and longest actuator lengths (m).

    Returns
    -------
    float or ndarray
    """
    neutral = float(actuator_lengths(geometry, np.zeros(6))[0])
    extension = (np.asarray(high) - neutral) / (geometry.max_operational_length - neutral)
    retraction = (neutral - np.asarray(low)) / (neutral - geometry.min_operational_length)
    return np.maximum(extension, retraction)


def stroke_used(geometry, lengths):
    """:func:`stroke_fraction` of actuator length histories.

    Parameters
    ----------
    geometry : HexapodGeometry
    lengths : array_like, shape (..., n, 6)

    Returns
    -------
    ndarray or float, shape (...)
    """
    lengths = np.asarray(lengths, dtype=float)
    return stroke_fraction(geometry, lengths.min(axis=(-2, -1)), lengths.max(axis=(-2, -1)))


def _canal(omega):
    """5.9 H_SCC(j omega) (unit mid-band gain), rotorcue.cueing.vestibular's canal model."""
    s = 1j * omega
    return 5.9 * s * (1 + 0.11 * s) / ((1 + 5.9 * s) * (1 + 0.005 * s))


@dataclass
class Prediction:
    """Analytic predictions for S settings: ``fidelity`` (objective), ``axis_errors`` {axis: J_a},
    ``false_cue`` (penalty), ``stroke_used``, ``tilt_rate`` (peak, rad/s) and ``rate_limit``
    (rad/s), each shape (S,)."""

    fidelity: np.ndarray
    axis_errors: dict
    false_cue: np.ndarray
    stroke_used: np.ndarray
    tilt_rate: np.ndarray
    rate_limit: np.ndarray


def predict(settings, spectrum, geometry):
    """The fidelity objective and the constraints of each setting for one task, analytically.

    Parameters
    ----------
    settings : sequence of WashoutParameters or WashoutBatch
    spectrum : TaskSpectrum
    geometry : HexapodGeometry

    Returns
    -------
    Prediction
    """
    batch = settings if isinstance(settings, WashoutBatch) else WashoutBatch(settings)
    w = spectrum.omega
    out = linear_responses(batch, w, drive=spectrum.drive)  # (9, S, K)
    errors = {}
    for axis in spectrum.axes:
        inp, output, factor = DIRECT[axis]
        x = spectrum.drive[INPUTS.index(inp)][spectrum.band]
        y = out[OUTPUTS.index(output)][:, spectrum.band] * (-(w[spectrum.band] ** 2) if factor == "-w2" else 1.0)
        errors[axis] = np.sum(np.abs(y - x) ** 2, axis=-1) / np.sum(np.abs(x) ** 2)
    fidelity = np.mean(list(errors.values()), axis=0)
    s = 1j * w[None, :]
    tilts = [
        batch.axes["surge"]["gain"]
        * lowpass_response(batch.axes["surge"], s)
        * spectrum.drive[INPUTS.index("specific_force_x")]
        / batch.gravity,
        -batch.axes["sway"]["gain"]
        * lowpass_response(batch.axes["sway"], s)
        * spectrum.drive[INPUTS.index("specific_force_y")]
        / batch.gravity,
    ]
    false_cue = np.zeros(len(batch))
    tilt_rate = np.zeros(len(batch))
    for tilt in tilts:
        if not np.any(tilt):
            continue
        rate = _history(spectrum, s * tilt)
        perceived = _history(spectrum, _canal(w)[None, :] * s * tilt)
        tilt_rate = np.maximum(tilt_rate, np.max(np.abs(rate), axis=-1))
        false_cue += np.mean(np.maximum(0.0, np.abs(perceived) - CANAL_THRESHOLD) ** 2, axis=-1) / CANAL_THRESHOLD**2
    pose = predicted_pose(batch, spectrum, out)  # (S, n, 6)
    used = stroke_used(geometry, actuator_lengths(geometry, pose))
    return Prediction(fidelity + false_cue, errors, false_cue, used, tilt_rate, batch.rate_limit[:, 0])


def predicted_pose(settings, spectrum, responses=None):
    """The linear pose (:data:`POSE`: x, y, z in m, roll, pitch, yaw in rad) at the spectrum's
    pose samples: the inverse FFT of the responses to the drive, plus the settled outputs for the
    held first sample where the washout starts settled (the module's **Start**).

    Parameters
    ----------
    settings : sequence of WashoutParameters or WashoutBatch
    spectrum : TaskSpectrum
    responses : ndarray, optional
        ``linear_responses(settings, spectrum.omega, drive=spectrum.drive)``, if already computed.

    Returns
    -------
    ndarray, shape (S, samples, 6)
    """
    batch = settings if isinstance(settings, WashoutBatch) else WashoutBatch(settings)
    out = linear_responses(batch, spectrum.omega, drive=spectrum.drive) if responses is None else responses
    held = settled_outputs(batch, spectrum.held) if np.any(spectrum.held) else np.zeros((len(OUTPUTS), len(batch)))
    return np.stack(
        [_history(spectrum, out[OUTPUTS.index(name)]) + held[OUTPUTS.index(name)][:, None] for name in POSE], axis=-1
    )


def time_domain_check(washout, spectrum, geometry):
    """The nonlinear engine and inverse kinematics on the whole trace: stroke used and whether
    the rate limiter acted.

    Returns
    -------
    dict
        ``stroke_used`` (fraction), ``in_stroke`` (stroke used <= 1), ``rate_limited``.
    """
    trace = spectrum.trace
    inputs = {name: np.asarray(trace[name], dtype=float) for name in INPUTS if name in trace}
    outputs, _ = simulate_motion(washout, geometry, np.asarray(trace["t"], dtype=float), inputs, initial=spectrum.start)
    lengths = np.column_stack([outputs[n] for n in ACTUATOR_LENGTHS])
    used = float(stroke_used(geometry, lengths))
    return {"stroke_used": used, "in_stroke": used <= 1.0, "rate_limited": bool(np.any(outputs["rate_limited"]))}


def criteria_distance(settings, regions=None, table=None):
    """Distance of the direct OMCT tests at 1 rad/s from the Sinacori-Schroeder high box.

    Per test: (gain below gain_min or above gain_max, in gain units)^2 + (phase distortion
    beyond phase_max, over phase_max)^2; summed over :data:`DIRECT_TESTS`. 0 is inside the
    box for every test.

    Returns
    -------
    ndarray, shape (S,)
    """
    regions = regions or load_regions()
    table = table or load_signal_table()
    result = analytic_batch(list(settings), tests=list(DIRECT_TESTS), table=table)
    k = int(np.argmin(np.abs(result.omega_rad_s - CRITERION_FREQUENCY)))
    total = np.zeros(len(settings))
    for j, number in enumerate(result.tests):
        box = regions["rotational" if table.tests[number].input in ROTATIONAL_AXES else "translational"]["high"]
        gain, phase = result.gain[:, j, k], result.phase_deg[:, j, k]
        distortion = np.abs((phase + 180.0) % 360.0 - 180.0)
        gain_gap = np.maximum(box["gain_min"] - gain, 0) + np.maximum(gain - box["gain_max"], 0)
        phase_gap = np.maximum(distortion - box["phase_max_deg"], 0) / box["phase_max_deg"]
        total += gain_gap**2 + phase_gap**2
    return total


def parse_bounds(washout, specs):
    """``["surge.omega_n=0.1:3", ...]`` -> ``{key: (low, high)}``, every bound validated.

    Raises
    ------
    RotorcueError
        An unknown or repeated parameter, a malformed, empty, reversed or non-finite range, or
        a bound outside the parameter's valid range; the message names the parameter.
    """
    if not specs:
        raise out_of_range("param", specs, "at least one KEY=LOW:HIGH, e.g. surge.omega_n=0.1:3")
    bounds = {}
    for spec in specs:
        key, sep, rest = str(spec).partition("=")
        low_text, colon, high_text = rest.partition(":")
        if not sep or not colon or not key:
            raise out_of_range("param", spec, "KEY=LOW:HIGH, e.g. surge.omega_n=0.1:3")
        if key not in valid_keys(washout) or key == "tilt.gravity":
            raise out_of_range("param", spec, f"a washout setting: {', '.join(sorted(valid_keys(washout)))}")
        if key in bounds:
            raise out_of_range("param", spec, f"each setting once ({key} is given twice)")
        try:
            low, high = float(low_text), float(high_text)
        except ValueError:
            raise out_of_range(key, rest, "LOW:HIGH, two numbers") from None
        if not (math.isfinite(low) and math.isfinite(high)):
            raise out_of_range(key, rest, "finite bounds")
        if not low < high:
            raise out_of_range(key, rest, "LOW < HIGH (a non-empty range)")
        for value in (low, high):
            washout.with_overrides({key: value})  # the parameter's own valid range
        bounds[key] = (low, high)
    return bounds


def _settings(washout, keys, population):
    """WashoutParameters for each column of a (len(keys), S) array."""
    return [washout.with_overrides(dict(zip(keys, column))) for column in np.asarray(population).T]


@dataclass
class OptimisationResult:
    """Baseline and best settings with their objectives and stroke use.

    Attributes
    ----------
    baseline, best : dict
        ``settings`` ({key: value}), ``objective``, ``axis_errors``, ``false_cue``,
        ``criteria_distance``, ``predicted_stroke_used``, ``stroke_used`` and ``in_stroke``
        (time domain), ``rate_limited`` (time domain); ``best`` also ``rounds`` (the
        searches, with the predicted-stroke limit each used).
    evaluations : int
    seconds : float
    front : list of dict
        Pareto front over every evaluated setting whose tilt rate stays within the limit:
        ``objective``, ``stroke_used`` (predicted), ``settings``; each better in one and no
        worse in the other than any other point.
    best_washout : WashoutParameters
    stroke_margin : float
    """

    baseline: dict
    best: dict
    evaluations: int
    seconds: float
    front: list
    best_washout: object
    stroke_margin: float = 0.0


def _summary(washout, keys, spectrum, geometry, regions, table):
    prediction = predict([washout], spectrum, geometry)
    check = time_domain_check(washout, spectrum, geometry)
    return {
        "settings": {k: float(washout.value(k)) for k in keys},
        "objective": float(prediction.fidelity[0]),
        "axis_errors": {a: float(v[0]) for a, v in prediction.axis_errors.items()},
        "false_cue": float(prediction.false_cue[0]),
        "criteria_distance": float(criteria_distance([washout], regions, table)[0]),
        "predicted_stroke_used": float(prediction.stroke_used[0]),
        **check,
    }


def pareto_front(objective, used):
    """Indices of the non-dominated points (lower objective and lower stroke use), by stroke use."""
    order = np.lexsort((objective, used))
    front, best = [], math.inf
    for k in order:
        if objective[k] < best:
            front.append(int(k))
            best = objective[k]
    return front


def check_search(bounds, maxiter, popsize):
    """Refuse, before any work, a search whose generations and population are not positive
    integers or whose evaluations would take longer than the limit (:mod:`rotorcue.budget`)."""
    from .. import budget

    for name, value in (("maxiter", maxiter), ("popsize", popsize)):
        if not Rule(1, integer=True).accepts(value):
            raise out_of_range(name, value, "an integer >= 1")
    evaluations = MAX_ROUNDS * (maxiter + 1) * popsize * len(bounds)
    budget.check(
        "maxiter",
        maxiter,
        seconds=evaluations * budget.OPTIMISE_SECONDS_PER_EVALUATION,
        how=f"up to {evaluations:.3g} evaluations: {MAX_ROUNDS} rounds x (maxiter + 1) x popsize {popsize} x "
        f"{len(bounds)} settings, {budget.OPTIMISE_SECONDS_PER_EVALUATION * 1e3:g} ms each",
        valid="fewer generations or a smaller population (the defaults, 60 x 12, take about 20 s)",
    )


def optimise(
    washout, trace, bounds, stroke_margin=0.05, seed=0, maxiter=60, popsize=12, tol=1e-6, geometry=None, progress=None
):
    """Search the washout settings in ``bounds`` for the best fidelity inside the stroke.

    Parameters
    ----------
    washout : WashoutParameters
        The baseline; settings not in ``bounds`` keep its values.
    trace : dict of ndarray
        ``t`` and the task's washout inputs.
    bounds : dict
        ``{key: (low, high)}`` (:func:`parse_bounds`).
    stroke_margin : float
        Fraction of the stroke kept free during the search, in [0, 1).
    seed : int
        Seed of the search.
    maxiter, popsize, tol : int, int, float
        ``differential_evolution`` settings.
    geometry : HexapodGeometry, optional
    progress : callable, optional
        Called with (generation, maxiter).

    Returns
    -------
    OptimisationResult
    """
    if not Rule(0.0, 1.0, high_open=True).accepts(stroke_margin):
        raise out_of_range("stroke_margin", stroke_margin, "0 <= margin < 1")
    check_search(bounds, maxiter, popsize)
    geometry = geometry or load_geometry()  # the defaults, once, passed down
    table, regions = load_signal_table(), load_regions()
    spectrum = task_spectrum(trace, washout.gravity, table)
    keys = list(bounds)
    seen = {"objective": [], "used": [], "x": [], "tilt_ok": []}

    def evaluate(population):
        population = np.atleast_2d(np.asarray(population, dtype=float).T).T
        prediction = predict(_settings(washout, keys, population), spectrum, geometry)
        seen["objective"] += prediction.fidelity.tolist()
        seen["used"] += prediction.stroke_used.tolist()
        seen["x"] += population.T.tolist()
        seen["tilt_ok"] += (prediction.tilt_rate <= prediction.rate_limit).tolist()
        return prediction

    cache = {}

    def predicted(population):
        key = np.asarray(population).tobytes()
        if key not in cache:
            cache.clear()
            cache[key] = evaluate(population)
        return cache[key]

    def objective(population):
        if np.size(population) == 0:  # scipy evaluates only the feasible members: maybe none
            return np.empty(0)
        return predicted(population).fidelity

    def constraints(population):
        if np.size(population) == 0:
            return np.empty((2, 0))
        p = predicted(population)
        return np.vstack([p.stroke_used, p.tilt_rate / p.rate_limit])

    generation = [0]

    def callback(*_args, **_kwargs):
        generation[0] += 1
        if progress:
            progress(generation[0], maxiter)

    start = clock.perf_counter()
    allowed = 1.0 - stroke_margin
    rounds = []
    for _ in range(MAX_ROUNDS):
        result = differential_evolution(
            objective,
            [bounds[k] for k in keys],
            vectorized=True,
            updating="deferred",
            seed=seed,
            maxiter=maxiter,
            popsize=popsize,
            tol=tol,
            polish=False,
            callback=callback,
            constraints=NonlinearConstraint(constraints, -np.inf, [allowed, 1.0]),
        )
        best = washout.with_overrides(dict(zip(keys, result.x)))
        best_summary = _summary(best, keys, spectrum, geometry, regions, table)
        rounds.append(
            {
                "allowed_predicted_stroke": allowed,
                "predicted_stroke_used": best_summary["predicted_stroke_used"],
                "stroke_used": best_summary["stroke_used"],
            }
        )
        if best_summary["stroke_used"] <= 1.0 - stroke_margin:
            break
        # The nonlinear washout (e.g. the heave of large tilts) used more stroke than the linear
        # prediction: scale the predicted limit by the ratio seen at this optimum and search again.
        allowed *= (1.0 - stroke_margin) / best_summary["stroke_used"]
    best_summary["rounds"] = rounds
    baseline_summary = _summary(washout, keys, spectrum, geometry, regions, table)
    seconds = clock.perf_counter() - start
    # The front: settings whose tilt stays within the rate limit (where the prediction holds).
    valid = np.flatnonzero(seen["tilt_ok"])
    objective_values, used = np.array(seen["objective"])[valid], np.array(seen["used"])[valid]
    front = [
        {
            "objective": float(objective_values[k]),
            "stroke_used": float(used[k]),
            "settings": dict(zip(keys, map(float, seen["x"][valid[k]]))),
        }
        for k in pareto_front(objective_values, used)
    ]
    return OptimisationResult(
        baseline_summary, best_summary, len(seen["objective"]), seconds, front, best, stroke_margin
    )
