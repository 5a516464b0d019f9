"""rotorcue as a library: one import, factory functions, result objects.

>>> import rotorcue as rc
>>> w = rc.load_washout("srs_reference", overrides={"surge.omega_n": 0.5})
>>> res = rc.omct(w, tests=[6], method="analytic")
>>> frd = res.frd(6)
>>> round(float(frd.magnitude[5]), 4)   # test 6 at 1 rad/s, tilt rate limit active
0.6617
>>> model = rc.helicopter("lynx")
>>> lin = rc.linearise(model, rc.trim(model, speed=20.0))
>>> lin.state_labels
['u', 'w', 'theta', 'q']

Names follow python-control: factory functions returning python-control objects where one
exists (``washout_system`` an interconnection, ``linearise`` a ``StateSpace``,
``OmctResult.frd`` a ``FrequencyResponseData``), plain rows for tables and files.
"""

from __future__ import annotations

import os
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np

if TYPE_CHECKING:  # annotations only: the command line imports none of these at start
    import control as ct

    from .cueing.parameters import WashoutParameters
    from .heli.helicopter import Helicopter, Trim
    from .mte.flight import Trace
    from .omct.run import OmctBatch

__all__ = [
    "load_washout",
    "washout_system",
    "omct",
    "omct_batch",
    "OmctBatch",
    "omct_signals",
    "omct_measured",
    "simulate_record",
    "OmctResult",
    "helicopter",
    "trim",
    "linearise",
    "fly",
    "Trace",
    "tailored_omct",
    "describing_function",
    "optimise",
]


def __getattr__(name: str) -> Any:
    """``Trace`` and ``OmctBatch``, loaded on first use (they bring the tasks, their courses and
    CasADi; the OMCT's core)."""
    if name == "Trace":
        from .mte.flight import Trace

        return Trace
    if name == "OmctBatch":
        from .omct.run import OmctBatch

        return OmctBatch
    raise AttributeError(f"module 'rotorcue.api' has no attribute {name!r}")


def load_washout(
    name: str | os.PathLike = "paper", overrides: Mapping[str, float] | None = None, structure: str | None = None
) -> WashoutParameters:
    """Washout settings from a packaged set or a file.

    Parameters
    ----------
    name : str or path-like
        ``"paper"`` (reference paper Table 2), ``"srs_reference"`` (Table 4-2) or a settings file.
    overrides : dict, optional
        ``{"surge.omega_n": 0.5, "tilt.rate_limit": 5}`` in the file's units (rad/s, deg/s).
    structure : {"reid-nahon", "uncompensated"}, optional
        Replace the file's washout wiring.

    Returns
    -------
    rotorcue.cueing.parameters.WashoutParameters

    Examples
    --------
    >>> load_washout("paper").axes["surge"]["omega_lp"]
    2.0
    """
    from .cueing.parameters import load_washout as _load

    return _load(name, overrides, structure=structure)


def washout_system(washout: WashoutParameters, linear: bool = False) -> ct.InterconnectedSystem:
    """The washout as a python-control interconnection of named blocks.

    Parameters
    ----------
    washout : WashoutParameters
    linear : bool
        The small-angle, rate-limiter-free interconnection (a ``LinearICSystem``; inputs are
        deviations from rest).

    Returns
    -------
    control.InterconnectedSystem

    Examples
    --------
    >>> sys = washout_system(load_washout(), linear=True)
    >>> sys.ninputs, sys.noutputs
    (6, 9)
    """
    from .cueing.washout import build_washout

    return build_washout(washout, linear=linear)


@dataclass
class OmctResult:
    """OMCT rows (original or tailored), with python-control and matplotlib views.

    Each row is labelled by a test (``test``, 1-10) or a tailored axis' direct response
    (``axis`` with no ``test``) and a series (``method``: analytic or time; ``run`` with
    several traces), so one label and series give one curve over frequency.

    Attributes
    ----------
    rows : list of dict
        As the command line prints and writes them (gain, ``phase_deg`` output minus input in
        degrees, ``omega_rad_s``, method, stroke range...).
    key : {"test", "axis"}
        What the rows are keyed by: ``test`` (the original OMCT) or ``axis`` (tailored: the
        direct rows by axis, and in the six-axis tailored OMCT per-test rows with ``test``).
    extra : dict
        The tailored OMCT's inputs, notes and IMU check; empty for the original OMCT.

    Examples
    --------
    >>> result = omct(load_washout("paper"), tests=[1, 6])
    >>> result.labels, result.frd(6).omega.shape  # a python-control FRD at the 12 frequencies
    ([1, 6], (12,))
    """

    rows: list[dict]
    key: str = "test"
    extra: dict[str, Any] = field(default_factory=dict)

    @staticmethod
    def _label(row: dict) -> int | str:
        return row["test"] if row.get("test") is not None else row["axis"]

    @property
    def labels(self) -> list[int | str]:
        """The curves' labels present, in order: test numbers and tailored axis names."""
        return list(dict.fromkeys(self._label(r) for r in self.rows))

    @property
    def tests(self) -> list[int | str]:
        """The tests (or tailored axes) present, in order (list of int or str); as :attr:`labels`."""
        return self.labels

    def to_rows(self) -> list[dict]:
        """The rows, as the command line prints and writes them.

        Returns
        -------
        list of dict
            Copies of :attr:`rows`.
        """
        return [dict(r) for r in self.rows]

    def curve(self, label: int | str, method: str = "analytic", run: int | None = None) -> list[dict]:
        """The rows of one curve (one label, method and run), sorted by frequency.

        Parameters
        ----------
        label : int or str
            A test number or a tailored axis (its direct response).
        method : {"analytic", "time"}
        run : int, optional
            The trace, where the rows come from several (required then).

        Returns
        -------
        list of dict
        """
        from .errors import out_of_range

        if isinstance(label, bool) or label not in self.labels:
            raise out_of_range(self.key, label, f"one of {self.labels}")
        rows = [r for r in self.rows if self._label(r) == label and r["method"] == method]
        if not rows:
            methods = sorted({r["method"] for r in self.rows if self._label(r) == label})
            raise out_of_range("method", method, " | ".join(methods) + f" for {self.key} {label!r}")
        runs = sorted({r["run"] for r in rows if r.get("run") is not None})
        if runs and run is None:
            raise out_of_range("run", run, f"one of {runs} (the rows come from {len(runs)} traces)")
        if run is not None:
            if run not in runs:
                raise out_of_range("run", run, f"one of {runs}" if runs else "None (the rows come from one trace)")
            rows = [r for r in rows if r.get("run") == run]
        return sorted(rows, key=lambda r: r["omega_rad_s"])

    def frd(self, label: int | str, method: str = "analytic", run: int | None = None) -> ct.FrequencyResponseData:
        """One curve as ``control.FrequencyResponseData`` (sorted, unique frequencies).

        Parameters
        ----------
        label : int or str
            Test number, or a tailored axis (its direct response).
        method : {"analytic", "time"}
        run : int, optional
            With rows from several traces, which one.

        Returns
        -------
        control.FrequencyResponseData
            Gain times exp(j phase) at the OMCT frequencies (rad/s).
        """
        import control as ct

        rows = self.curve(label, method, run)
        omega = np.array([r["omega_rad_s"] for r in rows])
        response = np.array([r["gain"] * np.exp(1j * np.radians(r["phase_deg"])) for r in rows])
        name = f"{'test' if isinstance(label, int) else 'axis'} {label} ({method})"
        return ct.frd(response, omega, name=name)

    def plot(self, ax: np.ndarray | None = None) -> np.ndarray:
        """Bode figure of every test (or axis): gain on log axes, phase in degrees.

        Parameters
        ----------
        ax : array of matplotlib Axes, shape (2, n), optional
            Axes to draw into (a new figure when omitted).

        Returns
        -------
        ndarray of matplotlib Axes
        """
        from .plots import draw_bode_rows

        first = min((r["run"] for r in self.rows if r.get("run") is not None), default=None)
        rows = [
            {**r, "curve": f"test {self._label(r)}" if r.get("test") is not None else f"axis {r['axis']}"}
            for r in sorted(self.rows, key=lambda r: r["omega_rad_s"])
            if r.get("run") == first
        ]
        return draw_bode_rows(rows, "curve", ax)


def omct(
    washout: WashoutParameters, tests: Sequence[int] | None = None, method: str = "analytic", **options: Any
) -> OmctResult:
    """The Objective Motion Cueing Test.

    Parameters
    ----------
    washout : WashoutParameters
    tests : list of int, optional
        1-10 (default all ten).
    method : {"analytic", "time", "both"}
        Linear with the tilt rate limiter's describing function, the nonlinear time domain, or both.
    **options
        ``amplitude_scale``, ``test1_surge``, ``cross_output``, ``stroke_limit``, ``settle_time``
        (see :func:`rotorcue.omct.run.run_omct`).

    Returns
    -------
    OmctResult

    Examples
    --------
    >>> result = omct(load_washout("paper"), tests=[6])
    >>> row = result.curve(6)[5]  # 1 rad/s, the describing function at the table's amplitude
    >>> row["omega_rad_s"], round(row["gain"], 3)
    (1.0, 0.341)
    """
    from .omct.run import run_omct

    return OmctResult(run_omct(washout, tests=tests, method=method, **options))


def omct_batch(
    washouts: Sequence[WashoutParameters],
    tests: Sequence[int] | None = None,
    stroke: bool = False,
    workers: int | None = 1,
    **options: Any,
) -> OmctBatch:
    """The analytic OMCT of many washout settings at once (the millisecond path).

    Vectorised over settings (about 0.03-0.07 ms per setting for the ten tests in one process,
    10,000 settings on the 2-core machine: the less settings differ, the less is evaluated) and
    spread over ``workers`` processes, which are kept for the next call
    (:func:`rotorcue.workers.kept_pool`); the same core, describing function and phase branch
    rule as :func:`omct` with ``method="analytic"``.

    Parameters
    ----------
    washouts : sequence of WashoutParameters
    tests : list of int, optional
        1-10 (default all ten).
    stroke : bool
        Also the predicted actuator length range of every point (about 0.2-0.4 ms per
        setting, six times the cost).
    workers : int, optional
        Local processes (None: one per CPU).
    **options
        ``amplitude_scale``, ``test1_surge``, ``cross_output``.

    Returns
    -------
    OmctBatch
        ``tests``, ``omega_rad_s`` (F,), and ``gain``, ``phase_deg`` (deg), ``rate_limited``,
        each shape (settings, tests, F); with ``stroke`` also ``actuator_min_m``,
        ``actuator_max_m``. ``frd(test, setting)`` gives one curve as a python-control FRD.

    Examples
    --------
    >>> w = load_washout("srs_reference")
    >>> many = [w.with_overrides({"surge.omega_lp": x}) for x in (0.5, 1.0, 2.0)]
    >>> batch = omct_batch(many, tests=[6])
    >>> batch.gain.shape, batch.frd(6, setting=2).omega.shape
    ((3, 1, 12), (12,))
    """
    from .cueing.hexapod import load_geometry
    from .omct.sweep import analytic_sweep

    return analytic_sweep(
        washouts, workers=workers, tests=tests, geometry=load_geometry() if stroke else None, **options
    )


def optimise(
    washout: WashoutParameters, trace: Mapping[str, np.ndarray], bounds: Mapping[str, Sequence[float]], **options: Any
) -> Any:
    """Washout settings that cue a task best inside the hexapod's stroke.

    Differential evolution (scipy) over the settings in ``bounds`` on the analytic prediction
    (the task's spectra through the linear washout: fidelity, stroke used, tilt rate), then the
    best checked in the time domain, the search repeated with a tighter predicted-stroke limit
    while the time domain uses more stroke than allowed.

    Parameters
    ----------
    washout : WashoutParameters
        The baseline; settings not in ``bounds`` keep its values.
    trace : dict of ndarray
        ``t`` and the task's washout inputs (a :class:`Trace` from :func:`fly`, or a read CSV).
    bounds : dict
        ``{"surge.omega_n": (0.3, 2.0), ...}`` in the settings file's units.
    **options
        ``stroke_margin`` (fraction of the stroke kept free, default 0.05), ``seed``, ``maxiter``,
        ``popsize``, ``tol`` (see :func:`rotorcue.omct.optimise.optimise`).

    Returns
    -------
    rotorcue.omct.optimise.OptimisationResult
        ``baseline`` and ``best`` (settings, objective, stroke used predicted and in the time
        domain), ``front`` (the Pareto front of fidelity against stroke), ``best_washout``.

    Examples
    --------
    >>> trace = fly("hover", seed=1)
    >>> result = optimise(load_washout("srs_reference"), trace, {"surge.omega_n": (0.3, 2.0)}, maxiter=3)
    >>> round(result.best["settings"]["surge.omega_n"], 2), result.best["in_stroke"]
    (0.36, True)
    >>> result.best["objective"] < result.baseline["objective"]
    True
    """
    from .errors import out_of_range
    from .omct.optimise import optimise as _optimise
    from .omct.optimise import parse_bounds
    from .omct.run import check_washout

    check_washout(washout)
    _check_trace(trace)
    if not isinstance(bounds, Mapping) or not bounds:
        raise out_of_range("bounds", bounds, "{setting: (low, high)}, at least one setting")
    specs = []
    for key, pair in bounds.items():
        try:
            if isinstance(pair, (str, bytes)) or np.shape(pair) != (2,) or any(isinstance(v, bool) for v in pair):
                raise TypeError
            low, high = float(pair[0]), float(pair[1])
        except (TypeError, ValueError):
            raise out_of_range(f"bounds[{key!r}]", pair, "(low, high), two numbers") from None
        specs.append(f"{key}={low!r}:{high!r}")
    return _optimise(washout, trace, parse_bounds(washout, specs), **options)


def describing_function(amplitude: Any, omega: Any, rate_limit: Any) -> Any:
    """Describing function of the ideal rate limiter (the washout's tilt limiter): the output's
    fundamental over the input sine's, complex.

    Parameters
    ----------
    amplitude : float or array_like
        The input sine's amplitude a (rad for a tilt), >= 0.
    omega : float or array_like
        Its frequency, rad/s, > 0.
    rate_limit : float or array_like
        The limit R, amplitude units per second (rad/s: ``washout.rate_limit``), > 0.

    Returns
    -------
    complex or ndarray of complex
        1 where a omega <= R (the limiter never acts); fully limited, the output is a triangle
        wave of slope +-R and the gain 4 R / (pi a omega).

    Examples
    --------
    >>> round(abs(describing_function(1.0, 1.0, 0.1)), 6)  # 4 R / (pi a omega) = 0.4 / pi
    0.127324
    """
    from .errors import out_of_range
    from .omct.describing import rate_limiter_df

    for name, value, valid, low_open in (
        ("amplitude", amplitude, ">= 0", False),
        ("omega", omega, "> 0 rad/s", True),
        ("rate_limit", rate_limit, "> 0", True),
    ):
        array = np.asarray(value)
        if array.dtype == bool or not np.issubdtype(array.dtype, np.number) or array.size == 0:
            raise out_of_range(name, value, f"numbers {valid}")
        array = array.astype(float)
        if not np.all(np.isfinite(array)) or np.any(array <= 0 if low_open else array < 0):
            raise out_of_range(name, value, f"finite numbers {valid}")
    return rate_limiter_df(amplitude, omega, rate_limit)


def omct_signals(tests: Sequence[int] | None = None, rate: float = 100.0, **options: Any) -> Any:
    """The OMCT's test signals for a real simulator (one record per input axis and frequency).

    Parameters
    ----------
    tests : list of int, optional
        1-10 (default all ten).
    rate : float
        Sample rate, Hz (100-1000).
    **options
        ``amplitude_scale``, ``settle_time``, ``test1_surge``, ``cross_output``, ``gravity``;
        the files' form: ``layout`` ("files" or "sequence", with ``rest_time``), ``delimiter``,
        ``angle_unit`` ("rad"/"deg"), ``force_unit`` ("m/s^2"/"g")
        (see :func:`rotorcue.omct.recorded.omct_signals`).

    Returns
    -------
    rotorcue.omct.recorded.SignalSet
        ``runs`` (what each record is), ``record(run)`` (its columns in SI: ``t`` and the six
        washout inputs), ``files()`` and ``file_columns(name)`` (each file as written) and
        ``as_json()`` (the manifest).

    Examples
    --------
    >>> signals = omct_signals(tests=[6])
    >>> len(signals.runs), signals.runs[0].file, signals.runs[0].tests
    (12, 'surge_01.csv', (6,))
    """
    from .omct.recorded import omct_signals as build

    return build(tests=tests, rate=rate, **options)


def omct_measured(signals: Any, responses: Any, form: str = "pose", **options: Any) -> OmctResult:
    """The OMCT from a simulator's recorded responses to :func:`omct_signals`.

    Parameters
    ----------
    signals : SignalSet or path-like
        The signals, or their ``manifest.json``.
    responses : path-like or dict
        A folder with one recording per record (same file name), or ``{file name: {column: samples}}``.
    form : {"pose", "actuators", "imu"}
        What was recorded (:mod:`rotorcue.omct.recorded`).
    **options
        ``geometry``, ``imu_location``, ``time_offset``.

    Returns
    -------
    OmctResult
        Rows with ``method`` "measured" (gain, phase, ``snr_db``, ``harmonic_2/3``,
        ``gain_uncertainty``, ``phase_uncertainty_deg``, ``supported``); ``extra["notes"]`` says how
        each recording was aligned.

    Examples
    --------
    The package's simulator standing in for a real one (test 10, 12 records):

    >>> washout = load_washout("paper")
    >>> signals = omct_signals(tests=[10])
    >>> recordings = {r.file: simulate_record(washout, signals.record(r)).columns for r in signals.runs}
    >>> measured = omct_measured(signals, recordings)
    >>> round(measured.curve(10, "measured")[-1]["gain"], 3)  # 15.85 rad/s; analytic 0.488
    0.487
    """
    from .omct.recorded import SignalSet, read_signal_set
    from .omct.recorded import omct_measured as analyse

    if not isinstance(signals, SignalSet):
        signals = read_signal_set(signals)
    rows, notes = analyse(signals, responses, form=form, **options)
    return OmctResult(rows, extra={"notes": notes})


def simulate_record(washout: WashoutParameters, record: Mapping[str, Any], **options: Any) -> Any:
    """The package's simulator (the washout on the SRS hexapod) driven by one record, standing in
    for a real one: what ``rotorcue mca simulate`` writes.

    Parameters
    ----------
    washout : WashoutParameters
    record : mapping
        ``t`` and any of the six washout inputs (e.g. ``omct_signals(...).record(run)``).
    **options
        ``stroke_limit``, ``pilot_offset``, ``start`` ("trim", the default, or "rest"), ``imu`` (a location),
        ``imu_noise``, ``seed``, ``delay`` (see :func:`rotorcue.omct.recorded.simulate_record`).

    Returns
    -------
    rotorcue.omct.recorded.SimulatedRun
        ``columns`` (the recorded outputs), ``stroke``, ``rate_limited``, ``notes``.

    Examples
    --------
    >>> signals = omct_signals(tests=[10])
    >>> run = simulate_record(load_washout("paper"), signals.record(signals.runs[0]))
    >>> run.rate_limited, "simulator_specific_force_z" in run.columns
    (False, True)
    """
    from .omct.recorded import simulate_record as run

    return run(washout, dict(record), **options)


def helicopter(name: str | os.PathLike = "lynx", hub_stiffness: bool = False) -> Helicopter:
    """A helicopter model: the one factory (:func:`rotorcue.heli.helicopter.helicopter`).

    Parameters
    ----------
    name : str or path-like
        ``"lynx"`` (the reference's 3-DOF longitudinal Lynx), ``"lynx-6dof"`` (six degrees of
        freedom, Helisim level) or a model file of either kind.
    hub_stiffness : bool
        The 3-DOF model's hingeless-hub moment (the 6-DOF model always has it).

    Returns
    -------
    rotorcue.heli.helicopter.Helicopter
        Named ``states``, ``controls`` and ``axes``; ``trim``, ``linearise``, ``dynamics``.

    Examples
    --------
    >>> helicopter("lynx-6dof").controls
    ('theta0', 'theta1s', 'theta1c', 'theta0T')
    """
    from .heli.helicopter import helicopter as _helicopter

    return _helicopter(name, hub_stiffness=hub_stiffness)


def trim(model: Helicopter, speed: float = 0.0, **options: Any) -> Trim:
    """Straight flight trim at ``speed`` (m/s): ``model.trim(speed, **options)``.

    Parameters
    ----------
    model : Helicopter
    speed : float
        m/s.
    **options
        ``climb_rate`` (m/s), ``sideslip`` (rad) (non-zero for the 6-DOF model only); ``method``
        ("numeric", or the 3-DOF model's "analytic").

    Returns
    -------
    rotorcue.heli.helicopter.Trim

    Examples
    --------
    >>> point = trim(helicopter("lynx"), speed=20.0)
    >>> round(float(point.pitch_rad), 4)  # nose down to fly forward
    -0.0595
    """
    return _model(model).trim(speed, **options)


def linearise(model: Helicopter, point: Trim) -> ct.StateSpace:
    """Exact linearisation at a trim point: ``model.linearise(point)``.

    Parameters
    ----------
    model : Helicopter
    point : Trim
        From :func:`trim` on the same model (a trim of another model is refused).

    Returns
    -------
    control.StateSpace
        Named states and inputs: (u, w, theta, q; theta0, theta1c) for the 3-DOF model,
        Padfield's (u, w, q, theta, v, p, phi, r; theta0, theta1s, theta1c, theta0T) for the 6-DOF.

    Examples
    --------
    >>> model = helicopter("lynx")
    >>> linear = linearise(model, trim(model, speed=20.0))
    >>> linear.state_labels, linear.input_labels
    (['u', 'w', 'theta', 'q'], ['theta0', 'theta1s'])
    """
    return _model(model).linearise(point)


def _check_trace(trace: object) -> None:
    """A trace is a mapping of 1-D arrays of one length with an increasing time ``t``."""
    from .errors import out_of_range

    if not isinstance(trace, Mapping) or "t" not in trace:
        raise out_of_range(
            "trace", type(trace).__name__, "a mapping with 't' and washout input columns (rc.fly or a read CSV)"
        )
    time = np.asarray(trace["t"])
    if time.ndim != 1 or time.size < 4 or not np.issubdtype(time.dtype, np.number) or np.any(np.diff(time) <= 0):
        raise out_of_range("trace", f"t of shape {time.shape}", "an increasing 1-D time of at least 4 samples")
    for name, values in trace.items():
        if np.ndim(values) == 1 and np.shape(values) != time.shape:
            raise out_of_range("trace", f"{name} of shape {np.shape(values)}", f"columns as long as t {time.shape}")


def _model(model: object) -> Helicopter:
    from .errors import out_of_range
    from .heli.helicopter import Helicopter

    if not isinstance(model, Helicopter):
        raise out_of_range("model", type(model).__name__, "a model from rc.helicopter(NAME or FILE)")
    return model


def fly(
    task: str,
    seed: int = 0,
    model: Helicopter | None = None,
    turbulence: bool | None = None,
    washout: WashoutParameters | None = None,
) -> Trace:
    """Fly and score a mission task element with any model and cue it on the SRS.

    Parameters
    ----------
    task : {"hover", "takeoff-abort", "lateral-reposition", "pirouette"}
        One the model flies (the last two: the 6-DOF model).
    seed : int
        Turbulence seed.
    model : Helicopter, optional
        Default: the 3-DOF Lynx.
    turbulence : bool, optional
        Default: on for the hover, off for the other tasks.
    washout : WashoutParameters, optional
        Default: the SRS reference settings.

    Returns
    -------
    Trace
        Its ``summary`` has the same keys for every model
        (:data:`rotorcue.mte.flight.SUMMARY_KEYS` and ``simulator``).

    Examples
    --------
    >>> trace = fly("hover", seed=1)
    >>> float(trace["t"][-1]), "pitch_acceleration" in trace, "duration_s" in trace.summary
    (40.0, True, True)
    """
    from .pipeline import fly_and_cue

    return fly_and_cue(
        _model(model) if model is not None else helicopter("lynx"),
        task,
        seed=seed,
        turbulence=turbulence,
        washout=washout,
    )


def tailored_omct(
    trace: Mapping[str, np.ndarray],
    washout: WashoutParameters,
    method: str = "analytic",
    fit: str = "spline",
    **options: Any,
) -> OmctResult:
    """The tailored OMCT of one flown or recorded trace.

    Parameters
    ----------
    trace : dict of ndarray
        ``t, specific_force_x, specific_force_z, pitch_acceleration`` (a :class:`Trace` or a
        read CSV).
    washout : WashoutParameters
    method : {"analytic", "time", "both"}
    fit : {"spline", "nearest", "direct"}
    **options
        ``sections``, ``window`` (longitudinal only), ``stroke_limit``.

    Returns
    -------
    OmctResult
        Rows keyed by ``axis`` (pitch, surge, heave); ``extra`` holds the inputs, notes, IMU check
        and the original tests 1, 6, 10. A trace that moves roll, yaw or sway gets the six-axis
        tailored OMCT (:func:`rotorcue.omct.tailored_six.tailored_six_omct`): rows of all six
        axes, with ``test`` (1-10) on the per-test rows.

    Examples
    --------
    >>> trace = fly("hover", seed=1)
    >>> result = tailored_omct(trace, load_washout("paper"))
    >>> result.labels, round(result.curve("pitch")[0]["gain"], 3)
    (['pitch', 'surge', 'heave'], 0.113)
    """
    from .omct.run import check_washout
    from .omct.tailored_six import is_six_axis, tailored_six_omct

    check_washout(washout)
    _check_trace(trace)
    if is_six_axis(trace, washout.gravity):
        rows_and_more = tailored_six_omct(washout, [trace], fit=fit, method=method, **options)
        return OmctResult(rows_and_more.pop("frf"), key="axis", extra=rows_and_more)
    from .omct.tailored_analysis import tailored_omct as _tailored

    result = _tailored(washout, [trace], fit=fit, method=method, **options)
    result.pop("direct_curves", None)
    rows = result.pop("frf")
    return OmctResult(rows, key="axis", extra=result)
