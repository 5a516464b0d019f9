"""What the OMCT explorer shows and recomputes, without a browser (``rotorcue explore``).

:class:`Explorer` holds one washout setting, the OMCT input amplitude, the tests shown, an
optional task trace and an optional pinned setting to compare against. Every change goes through
:meth:`Explorer.set`, which refuses a value outside its valid range with the range named (the page
shows the message beside the field and keeps the old value), and :meth:`Explorer.views`
recomputes everything the page draws, analytically, as one :class:`Views`:

* ``bode``: the chosen tests on a 100-point grid and at the 12 OMCT frequencies (linear washout
  with the tilt rate limiter's describing function at the table's amplitudes), one
  :class:`BodeCurve` per test, the line on the branch of its own points;
* ``criteria``: the direct tests at 1 rad/s on the Sinacori-Schroeder plane (:class:`CriterionPoint`);
* ``stroke``: the predicted actuator stroke used (fraction of the SIMONA operational stroke,
  :func:`rotorcue.omct.optimise.stroke_fraction`) by the OMCT and by the task (:class:`StrokeUse`);
* ``trace``: the task through the nonlinear washout, aircraft against simulator on every axis the
  task moves, with the vestibular threshold (:class:`TaskTrace`);
* ``tailored``: the task's tailored OMCT (three- or six-axis) beside the original direct tests of
  the same axes (:class:`TailoredView`).

:meth:`Explorer.pin` keeps the current setting and its views; :meth:`Explorer.comparison` states
the fidelity measures of both (:class:`Measure`). :meth:`Explorer.time_markers` runs the time
domain on request; :meth:`Explorer.save` writes the setting as a washout file (every value with a
source line) under a name it makes safe, inside the save folder only.

Settings are grouped by washout channel (:data:`CHANNELS`); each has a valid range, a scale
(logarithmic for break frequencies and the rate limit, linear where 0 is valid) and the
reference's value (the SRS settings of ``models/washout/srs_reference.toml``) to mark.
"""

from __future__ import annotations

import datetime
import math
import re
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from scipy.integrate import cumulative_trapezoid

from ..cueing.engine import WashoutEngine
from ..cueing.hexapod import load_geometry
from ..cueing.parameters import STRUCTURES, load_washout, washout_toml
from ..cueing.vestibular import ANGULAR_RATE_THRESHOLD, SPECIFIC_FORCE_THRESHOLD
from ..errors import RotorcueError, out_of_range
from ..omct.analytic import analytic_curve
from ..omct.criteria import CRITERION_FREQUENCY, DIRECT_TESTS, classify, load_regions
from ..omct.definitions import load_signal_table
from ..omct.optimise import predict, stroke_fraction, task_spectrum
from ..omct.run import analytic_batch, max_amplitude_scale, run_omct
from ..omct.sweep import TAILORED_KINDS, tailored_options
from ..omct.tailored_inputs import present_axes
from ..outputs import atomic_path, transaction
from ..phase import nearest_branch
from ..pipeline import DEFAULT_MCA
from ..validation import ANY, Rule
from ..vocabulary import AXES, AXIS_CUES, AXIS_INPUTS, AXIS_SYMBOLS, DIRECT_TEST, ROTATIONAL_AXES, WASHOUT_INPUTS

CURVE_POINTS = 100
#: The washout's channels in the order the page groups its settings (the six axes, then the tilt
#: coordination with its rate limit).
CHANNELS = (*AXES, "tilt")
#: The tests shown at the start: the reference's longitudinal direct tests.
START_TESTS = (1, 6, 10)
# Setting ranges (file units): every value inside is valid for the washout (gains >= 0, break
# frequencies and damping > 0); the fields refuse anything outside with this range named.
# name -> (low, high, unit, logarithmic slider). omega_b is linear: 0 (no first-order break) is
# its usual value and has no place on a log scale.
RANGES = {
    "gain": (0.0, 1.5, "-", False),
    "omega_n": (0.01, 10.0, "rad/s", True),
    "zeta": (0.1, 3.0, "-", False),
    "omega_b": (0.0, 5.0, "rad/s", False),
    "omega_lp": (0.05, 10.0, "rad/s", True),
    "zeta_lp": (0.1, 3.0, "-", False),
    "rate_limit": (0.1, 30.0, "deg/s", True),
}
AMPLITUDE_RANGE = (0.05, 3.0)  # the OMCT input amplitude scale (upper end further bounded by the tilt's 1 g)
_SAFE = re.compile(r"[^A-Za-z0-9_-]+")


def safe_name(text, default="explorer"):
    """A file stem from anything typed: letters, digits, ``_`` and ``-`` only, at most 64 characters
    (so no separator, no ``..``, no absolute path can reach the file system)."""
    stem = _SAFE.sub("_", str(text)).strip("_-")[:64]
    return stem or default


# ----------------------------------------------------------------- what the page draws
@dataclass(frozen=True)
class Setting:
    """One washout setting as the page shows it (file units: rate limit in deg/s)."""

    key: str  #: ``surge.omega_lp``
    channel: str  #: ``surge``
    name: str  #: ``omega_lp``
    value: float
    low: float
    high: float
    unit: str
    log: bool  #: a logarithmic slider
    reference: float  #: the reference's (SRS) value, marked on the page


@dataclass(frozen=True)
class BodeCurve:
    """One OMCT test: the analytic line (100 points) on the branch of its 12 tabulated points (deg)."""

    test: int
    name: str
    omega: np.ndarray
    gain: np.ndarray
    phase_deg: np.ndarray
    points_omega: np.ndarray
    points_gain: np.ndarray
    points_phase_deg: np.ndarray


@dataclass(frozen=True)
class CriterionPoint:
    """A direct test at 1 rad/s on the Sinacori-Schroeder plane."""

    test: int
    kind: str  #: ``rotational`` or ``translational`` (the regions differ)
    gain: float
    phase_deg: float
    distortion_deg: float  #: the phase's magnitude, wrapped to 0-180 deg
    fidelity: str  #: ``high``, ``medium`` or ``low``


@dataclass(frozen=True)
class StrokeUse:
    """Predicted stroke used, as a fraction of SIMONA's operational stroke (1 = at its end)."""

    omct: float
    task: float | None

    @property
    def exceeded(self):
        return bool(self.omct > 1 or (self.task is not None and self.task > 1))


@dataclass(frozen=True)
class AxisTrace:
    """One axis of the task through the washout: the aircraft's and the simulator's cue.

    Translational axes carry specific force (m/s^2, body axes, z down so the heave sits at -g);
    rotational axes the angular rate (deg/s) integrated from the angular acceleration the washout
    receives (aircraft) and produces (simulator), both from rest.
    """

    axis: str
    cue: str  #: ``f_x`` ... ``r``
    unit: str
    aircraft: np.ndarray
    simulator: np.ndarray
    threshold: float  #: the vestibular threshold in the same unit (drawn as a band about the start value)


@dataclass(frozen=True)
class TaskTrace:
    """The task through the washout: time (s) and every axis the task moves."""

    t: np.ndarray
    axes: tuple[AxisTrace, ...]


@dataclass(frozen=True)
class TailoredView:
    """The task's tailored OMCT (each moving axis' direct response, analytic rows with ``axis``)
    and the original direct tests of those axes (:func:`rotorcue.omct.run.run_omct` rows)."""

    tailored: tuple[dict, ...]
    original: tuple[dict, ...]


@dataclass(frozen=True)
class Views:
    """Everything the page draws for one setting."""

    bode: Mapping[int, BodeCurve]
    criteria: tuple[CriterionPoint, ...]
    stroke: StrokeUse
    trace: TaskTrace | None
    tailored: TailoredView | None


@dataclass(frozen=True)
class Pin:
    """A setting kept to compare against, with its views."""

    washout: object
    amplitude_scale: float
    views: Views


@dataclass(frozen=True)
class Measure:
    """One fidelity measure of the pinned and the current setting."""

    name: str
    unit: str
    pinned: float | str
    current: float | str

    @property
    def difference(self):
        """current - pinned for numbers; ``same`` or ``pinned -> current`` for a class."""
        if isinstance(self.current, str):
            return "same" if self.current == self.pinned else f"{self.pinned} -> {self.current}"
        return self.current - self.pinned


class Explorer:
    """One washout setting, its analytic views and an optional pinned setting to compare.

    Parameters
    ----------
    washout : WashoutParameters
        The starting setting (``reset`` returns to it).
    trace : dict of ndarray, optional
        A task trace (``t`` and washout inputs).
    task : str, optional
        The task's name, for the saved file's provenance and the page's title.
    save_dir : str or path-like
        Where :meth:`save` and the page's export write.
    source : str
        Where the starting setting came from (the saved file's source lines).
    reference : WashoutParameters, optional
        The setting whose values the page marks (default: the reference's SRS settings).
    """

    def __init__(self, washout, trace=None, task=None, save_dir=".", source="the packaged washout", reference=None):
        self.initial, self.washout = washout, washout
        self.trace, self.task, self.source = trace, task, source
        self.save_dir = Path(save_dir)
        self.reference = reference if reference is not None else load_washout(DEFAULT_MCA)
        self.table, self.geometry, self.regions = load_signal_table(), load_geometry(), load_regions()
        self.amplitude_scale, self.tests = 1.0, list(START_TESTS)
        self.pinned: Pin | None = None
        self.axes = tuple(present_axes(trace, washout.gravity)) if trace is not None else ()
        self._spectrum = task_spectrum(trace, washout.gravity) if trace is not None else None
        self._tailored = tailored_options(trace, washout.gravity, "spline", "analytic") if trace is not None else None
        self._direct_tests = [DIRECT_TEST[a] for a in self.axes]

    # ----------------------------------------------------------------- settings
    def settings(self):
        """Every setting the page shows, channel by channel (:data:`CHANNELS`).

        Returns
        -------
        tuple of Setting
        """
        table, reference = self.washout.as_table(), self.reference.as_table()
        rows = []
        for channel in CHANNELS:
            for name, value in table[channel].items():
                if name in RANGES:
                    low, high, unit, log = RANGES[name]
                    rows.append(
                        Setting(
                            f"{channel}.{name}",
                            channel,
                            name,
                            float(value),
                            low,
                            high,
                            unit,
                            log,
                            float(reference[channel][name]),
                        )
                    )
        return tuple(rows)

    def channels(self):
        """``{channel: settings}`` in :data:`CHANNELS` order."""
        settings = self.settings()
        return {c: tuple(s for s in settings if s.channel == c) for c in CHANNELS}

    def set(self, key, value):
        """Change one setting, the structure (``"structure"``), the amplitude scale
        (``"amplitude_scale"``) or the tests shown (``"tests"``, a list of 1-10).

        Parameters
        ----------
        key : str
        value : float, str or list

        Returns
        -------
        Explorer
            Itself.

        Raises
        ------
        RotorcueError
            The value is of the wrong type or outside its range (named in the message).
        """
        if key == "structure":
            if not isinstance(value, str) or value not in STRUCTURES:
                raise out_of_range("structure", value, " | ".join(STRUCTURES))
            self.washout = self.washout.with_overrides({"structure": value})
        elif key == "tests":
            tests = list(value) if isinstance(value, (list, tuple)) else None
            if (
                not tests
                or any(isinstance(t, bool) or t not in self.table.tests for t in tests)
                or len(set(tests)) != len(tests)
            ):
                raise out_of_range("tests", value, "distinct OMCT test numbers 1-10, at least one")
            self.tests = sorted(tests)
        elif key == "amplitude_scale":
            number = _number(key, value)
            limit = self.amplitude_limit()
            if not AMPLITUDE_RANGE[0] <= number <= limit:
                raise out_of_range(key, value, f"{AMPLITUDE_RANGE[0]:g} <= scale <= {limit:.3g}")
            self.amplitude_scale = number
        else:
            spec = next((s for s in self.settings() if s.key == key), None)
            if spec is None:
                raise out_of_range("setting", key, ", ".join(s.key for s in self.settings()))
            number = Rule(spec.low, spec.high, unit=spec.unit).check(key, _number(key, value))
            self.washout = self.washout.with_overrides({key: number})
        return self

    def amplitude_limit(self):
        """The largest OMCT amplitude scale the tilt's small-angle 1 g allows (at most 3)."""
        inputs = {t.input for t in self.table.tests.values()}
        return min(max_amplitude_scale(self.washout, self.table, inputs), AMPLITUDE_RANGE[1])

    def reset(self, channel=None):
        """Return to the starting setting, amplitude and tests; or, given a channel, that
        channel's settings only.

        Parameters
        ----------
        channel : str, optional
            One of :data:`CHANNELS`.

        Returns
        -------
        Explorer
        """
        if channel is None:
            self.washout, self.amplitude_scale, self.tests = self.initial, 1.0, list(START_TESTS)
            return self
        if not isinstance(channel, str) or channel not in CHANNELS:
            raise out_of_range("channel", channel, " | ".join(CHANNELS))
        keys = [s.key for s in self.settings() if s.channel == channel]
        self.washout = self.washout.with_overrides({k: self.initial.value(k) for k in keys})
        return self

    # ----------------------------------------------------------------- compare
    def pin(self):
        """Keep the current setting and its views to compare against (replacing any pinned one).

        Returns
        -------
        Pin
        """
        self.pinned = Pin(self.washout, self.amplitude_scale, self.views())
        return self.pinned

    def unpin(self):
        """Forget the pinned setting."""
        self.pinned = None
        return self

    def comparison(self, views=None):
        """The settings that differ and the fidelity measures of the pinned and the current
        setting: the gain, phase distortion and fidelity at 1 rad/s of each direct test the
        change moved, the stroke used
        by the OMCT and by the task, and the tailored gain at 1 rad/s of each axis the task moves.

        Parameters
        ----------
        views : Views, optional
            The current views (recomputed when not given).

        Returns
        -------
        tuple of Measure
            Empty when nothing is pinned.
        """
        if self.pinned is None:
            return ()
        views = views or self.views()
        pinned = self.pinned.views
        rows = [
            Measure(s.key, s.unit, self.pinned.washout.value(s.key), s.value)
            for s in self.settings()
            if not math.isclose(self.pinned.washout.value(s.key), s.value)
        ]
        if self.pinned.washout.structure != self.washout.structure:
            rows.append(Measure("structure", "", self.pinned.washout.structure, self.washout.structure))
        if self.pinned.amplitude_scale != self.amplitude_scale:
            rows.append(Measure("amplitude_scale", "-", self.pinned.amplitude_scale, self.amplitude_scale))
        before = {p.test: p for p in pinned.criteria}
        for point in views.criteria:  # the tests the change moved
            old = before[point.test]
            if math.isclose(old.gain, point.gain, abs_tol=1e-12) and math.isclose(
                old.distortion_deg, point.distortion_deg, abs_tol=1e-9
            ):
                continue
            rows += [
                Measure(f"test {point.test} gain at 1 rad/s", "-", old.gain, point.gain),
                Measure(
                    f"test {point.test} phase distortion at 1 rad/s", "deg", old.distortion_deg, point.distortion_deg
                ),
                Measure(f"test {point.test} fidelity", "", old.fidelity, point.fidelity),
            ]
        rows.append(Measure("OMCT stroke used", "-", pinned.stroke.omct, views.stroke.omct))
        if views.stroke.task is not None:
            rows.append(Measure("task stroke used", "-", pinned.stroke.task, views.stroke.task))
        if views.tailored is not None:
            old = _at_criterion(pinned.tailored.tailored)
            for axis, gain in _at_criterion(views.tailored.tailored).items():
                rows.append(Measure(f"tailored {axis} gain at 1 rad/s", "-", old[axis], gain))
        return tuple(rows)

    # ----------------------------------------------------------------- views
    def _batch(self):
        """One analytic OMCT of the tests shown and the direct tests, with the actuator lengths
        (what the Bode, criteria and stroke views share: one call per setting)."""
        return analytic_batch(
            [self.washout],
            tests=sorted(set(self.tests) | set(DIRECT_TESTS)),
            table=self.table,
            amplitude_scale=self.amplitude_scale,
            geometry=self.geometry,
        )

    def bode(self, batch=None):
        """The tests shown, ``{test: BodeCurve}``."""
        table = self.table
        batch = self._batch() if batch is None else batch
        grid = np.logspace(np.log10(table.frequencies[0]), np.log10(table.frequencies[-1]), CURVE_POINTS)
        result = {}
        for j, number in enumerate(batch.tests):
            if number not in self.tests:
                continue
            test = table.tests[number]
            curve = analytic_curve(
                self.washout, test, grid, table.amplitude_curve(test.input, grid, self.amplitude_scale)
            )
            points_phase = batch.phase_deg[0, j]
            # The line on the branch of its own 12 points at every frequency (rotorcue.phase, rule
            # 3: nearest its partner, the points' phase interpolated in log frequency). The points
            # are continuous along the linear curve; the rate-limited line can wrap the other way
            # through test 6's dip, which drew it 360 deg from its points after the dip when it
            # was unwrapped on its own and matched at the lowest frequency only.
            partner = np.interp(np.log(grid), np.log(table.frequencies), points_phase)
            result[number] = BodeCurve(
                number,
                test.name,
                grid,
                np.abs(curve),
                nearest_branch(np.degrees(np.angle(curve)), partner),
                np.asarray(table.frequencies, dtype=float),
                batch.gain[0, j],
                points_phase,
            )
        return result

    def criteria(self, batch=None):
        """The direct tests at 1 rad/s, tuple of :class:`CriterionPoint`."""
        batch = self._batch() if batch is None else batch
        k = int(np.argmin(np.abs(batch.omega_rad_s - CRITERION_FREQUENCY)))
        points = []
        for j, number in enumerate(batch.tests):
            if number not in DIRECT_TESTS:
                continue
            kind = "rotational" if self.table.tests[number].input in ROTATIONAL_AXES else "translational"
            gain, phase = float(batch.gain[0, j, k]), float(batch.phase_deg[0, j, k])
            distortion = abs((phase + 180.0) % 360.0 - 180.0)
            points.append(
                CriterionPoint(number, kind, gain, phase, distortion, classify(gain, phase, self.regions[kind]))
            )
        return tuple(points)

    def stroke(self, batch=None):
        """Predicted stroke used by the OMCT tests shown and by the task (:class:`StrokeUse`)."""
        batch = self._batch() if batch is None else batch
        shown = [j for j, number in enumerate(batch.tests) if number in self.tests]
        used = stroke_fraction(self.geometry, batch.actuator_min_m[:, shown], batch.actuator_max_m[:, shown])
        omct = float(np.max(used))
        task = None
        if self._spectrum is not None:
            task = float(predict([self.washout], self._spectrum, self.geometry).stroke_used[0])
        return StrokeUse(omct, task)

    def through_washout(self):
        """The task through the washout (nonlinear engine) on every axis it moves
        (:class:`TaskTrace`); None without a task."""
        if self.trace is None:
            return None
        t = np.asarray(self.trace["t"], dtype=float)
        inputs = {k: np.asarray(v, dtype=float) for k, v in self.trace.items() if k in WASHOUT_INPUTS}
        out = WashoutEngine(self.washout, float(t[1] - t[0])).run(inputs)
        axes = []
        for axis in self.axes:
            aircraft = inputs[AXIS_INPUTS[axis]]
            if axis in ROTATIONAL_AXES:  # rates from rest, aircraft and simulator alike (deg/s)
                aircraft = np.degrees(cumulative_trapezoid(aircraft, t, initial=0.0))
                simulator = np.degrees(cumulative_trapezoid(out[f"simulator_{axis}_acceleration"], t, initial=0.0))
                unit, threshold = "deg/s", math.degrees(ANGULAR_RATE_THRESHOLD[1])
            else:
                simulator, unit, threshold = out[AXIS_CUES[axis]], "m/s^2", SPECIFIC_FORCE_THRESHOLD
            axes.append(AxisTrace(axis, AXIS_SYMBOLS[axis], unit, aircraft, simulator, threshold))
        return TaskTrace(t, tuple(axes))

    def tailored(self):
        """The task's tailored OMCT (analytic) and the original direct tests of its axes
        (:class:`TailoredView`); None without a task."""
        if self._tailored is None:
            return None
        options = dict(self._tailored)
        rows = TAILORED_KINDS[options.pop("kind")](self.washout, table=self.table, geometry=self.geometry, **options)
        original = run_omct(
            self.washout, tests=self._direct_tests, method="analytic", table=self.table, geometry=self.geometry
        )
        return TailoredView(tuple(r for r in rows if r.get("test") is None), tuple(original))

    def views(self):
        """Everything the page draws, recomputed for the current setting (:class:`Views`)."""
        batch = self._batch()
        return Views(
            self.bode(batch), self.criteria(batch), self.stroke(batch), self.through_washout(), self.tailored()
        )

    def time_markers(self, progress=None):
        """The chosen tests in the time domain (slow: seconds per test).

        Parameters
        ----------
        progress : callable, optional
            Called with (done, total) frequencies.

        Returns
        -------
        list of dict
            :func:`rotorcue.omct.run.run_omct` rows (method ``time``).
        """
        return run_omct(
            self.washout,
            tests=self.tests,
            method="time",
            amplitude_scale=self.amplitude_scale,
            table=self.table,
            geometry=self.geometry,
            progress=progress,
        )

    def free_path(self, name, suffix):
        """``save_dir/<safe name><suffix>``, never an existing file (``-2``, ``-3``... appended)."""
        stem = safe_name(name)
        path = self.save_dir / f"{stem}{suffix}"
        count = 2
        while path.exists():
            path, count = self.save_dir / f"{stem}-{count}{suffix}", count + 1
        return path

    def save(self, name):
        """Write the setting as a washout file in the save folder.

        Parameters
        ----------
        name : str
            Anything typed; made safe by :func:`safe_name`, ``.toml`` added, never overwriting
            (``-2``, ``-3``... appended).

        Returns
        -------
        pathlib.Path
        """
        path = self.free_path(name, ".toml")
        date = datetime.date.today().isoformat()
        changed = {s.key for s in self.settings() if not math.isclose(s.value, self.initial.value(s.key))}
        line = f"rotorcue explore {date}: set in the OMCT explorer" + (f" for the {self.task}" if self.task else "")
        text = washout_toml(
            self.washout,
            {k: line for k in changed | ({"structure"} if self.washout.structure != self.initial.structure else set())},
            f"unchanged from {self.source}",
            f"Washout settings saved from the rotorcue OMCT explorer on {date}.",
        )
        with transaction(join=False), atomic_path(path) as temporary:  # in place now, not when the server stops
            temporary.write_text(text)
        return path


def _at_criterion(rows):
    """``{axis: gain}`` of tailored rows at 1 rad/s (axes whose task has no 1 rad/s content left out)."""
    return {r["axis"]: r["gain"] for r in rows if math.isclose(r["omega_rad_s"], CRITERION_FREQUENCY)}


def _number(key, value):
    """A typed field's text (or a number) as a number, checked by the one rule (finite, not a bool)."""
    if isinstance(value, str):
        try:
            value = float(value)
        except ValueError:
            raise out_of_range(key, value, "a number") from None
    return ANY.check(key, value)


__all__ = [
    "CHANNELS",
    "RANGES",
    "AxisTrace",
    "BodeCurve",
    "CriterionPoint",
    "Explorer",
    "Measure",
    "Pin",
    "RotorcueError",
    "Setting",
    "StrokeUse",
    "TailoredView",
    "TaskTrace",
    "Views",
    "safe_name",
]
