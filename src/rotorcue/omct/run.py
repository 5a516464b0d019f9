"""The OMCT, analytic and time-domain, in one result format.

Each row: ``test, method, omega_rad_s, gain, phase_deg`` (output minus input, degrees),
``gain_unit, rate_limited, actuator_min_m, actuator_max_m, in_stroke``; with both methods
also ``methods_disagree`` (gain apart by more than 1 % or phase by more than 1 deg).
"""

import math
from dataclasses import dataclass, replace
from typing import Optional

import numpy as np

from ..cueing.hexapod import load_geometry
from ..cueing.linear import WashoutBatch
from ..errors import out_of_range
from ..validation import Rule
from .analytic import axis_excitation, test_probe
from .core import (  # noqa: F401
    GAIN_TOLERANCE,
    METHODS,
    PHASE_TOLERANCE_DEG,
    analytic,
    analytic_many,
    analytic_phases,
    analytic_phases_many,
    distinct_settings,
    largest_tilts,
    measure,
    pose_rows,
    predicted_stroke,
    tilt_amplitudes,
)
from .definitions import load_signal_table, surge_sign

_METHOD_ORDER = {"analytic": 0, "time": 1}


#: The columns of an OMCT row, in table order (``methods_disagree`` only with both methods).
ROW_COLUMNS = (
    "test",
    "method",
    "omega_rad_s",
    "gain",
    "phase_deg",
    "gain_unit",
    "rate_limited",
    "actuator_min_m",
    "actuator_max_m",
    "in_stroke",
    "methods_disagree",
)


def omct_excitations(washout, table, tests, amplitude_scale=1.0, test1_surge="gravity", cross_output="angle"):
    """One :class:`~.core.Excitation` per driven input axis, its tests as probes, at the table's
    frequencies and amplitudes (times ``amplitude_scale``)."""
    by_axis = {}
    for number in tests:
        by_axis.setdefault(table.tests[number].input, []).append(test_probe(table.tests[number], cross_output))
    omega = table.frequencies
    return [
        axis_excitation(
            axis,
            omega,
            table.amplitudes(axis, amplitude_scale),
            probes,
            washout.gravity,
            test1_surge,
        )
        for axis, probes in by_axis.items()
    ]


def max_amplitude_scale(washout, table, axes, test1_surge="gravity"):
    """The largest amplitude scale whose tilt commands (small-angle: K LP f / g) stay within 1 g
    at every frequency of the table, for drives on ``axes`` (inf when no axis tilts)."""
    omega = table.frequencies
    worst = 0.0
    for axis in axes:
        excitation = axis_excitation(axis, omega, table.amplitudes(axis), [], washout.gravity, test1_surge)
        worst = max(worst, *(float(np.max(a)) for a in tilt_amplitudes([washout], excitation)))
    return math.inf if worst == 0 else 1.0 / worst


def _check_tilt(washout, table, axes, amplitude_scale, test1_surge):
    """Refuse, as the time domain does, amplitudes whose tilt would need asin of more than 1 g."""
    limit = max_amplitude_scale(washout, table, axes, test1_surge)
    if amplitude_scale > limit:
        raise out_of_range(
            "amplitude_scale",
            amplitude_scale,
            f"<= {math.floor(limit * 1e6) / 1e6:.6f} (above it the tilt's low-passed specific "
            "force exceeds 1 g, where asin is undefined)",
        )


def _check_batch_tilt(settings, excitations, offset):
    """:func:`_check_tilt` for a batch: the first setting whose tilt needs asin beyond 1 g is named
    (of the first excitation that has one); the excitations at one grid in one evaluation."""
    worst = largest_tilts(settings, excitations)  # (E, S)
    if (worst > 1).any():
        e = int(np.argmax((worst > 1).any(axis=1)))
        k = int(np.argmax(worst[e] > 1))
        raise out_of_range(
            f"settings[{offset + k}]",
            f"tilt of {worst[e, k]:.3g} g on the {excitations[e].name} drive",
            "<= 1 g (asin undefined above it; lower amplitude_scale)",
        )


def _check_tests(table, tests):
    """The test numbers, each an integer of the table, each once (before any numpy)."""
    if tests is None:
        return sorted(table.tests)
    if isinstance(tests, (str, bytes)) or not hasattr(tests, "__iter__"):
        raise out_of_range("tests", tests, f"a list of OMCT test numbers {sorted(table.tests)}")
    tests = list(tests)
    if not tests:
        raise out_of_range("tests", tests, f"one or more OMCT test numbers {sorted(table.tests)} (None: all)")
    for number in tests:
        if isinstance(number, bool) or number not in table.tests:
            raise out_of_range("tests", number, f"OMCT test numbers {sorted(table.tests)}")
        if tests.count(number) > 1:
            raise out_of_range("tests", number, "each test once (it is given twice)")
    return [int(n) for n in tests]


def check_washout(washout, name="washout"):
    """Refuse what is not a washout setting (a name, a dict) before any numpy."""
    from ..cueing.parameters import WashoutParameters

    if not isinstance(washout, WashoutParameters):
        raise out_of_range(name, washout, "a washout setting: rc.load_washout(NAME or FILE)")
    return washout


def check_amplitude_scale(amplitude_scale):
    if not Rule(0.0, low_open=True).accepts(amplitude_scale):
        raise out_of_range("amplitude_scale", amplitude_scale, "a finite number > 0")


def run_omct(
    washout,
    tests=None,
    method="both",
    amplitude_scale=1.0,
    test1_surge="gravity",
    cross_output="angle",
    stroke_limit=False,
    table=None,
    geometry=None,
    progress=None,
    settle_time=None,
):
    """Run OMCT tests.

    Parameters
    ----------
    washout : WashoutParameters
    tests : list of int, optional
        Test numbers (default all ten).
    method : {"analytic", "time", "both"}
    amplitude_scale : float
        Multiplies every input amplitude (> 0).
    test1_surge : {"gravity", "zero", "inverted"}
        The surge input of tests 1/2: f_x = v g sin(theta_ac) with v = 1, 0, -1.
    cross_output : {"angle", "acceleration"}
        Output of tests 7/9.
    stroke_limit : bool
        Time domain through the stroke-limited hexapod.
    table : SignalTable, optional
    geometry : HexapodGeometry, optional
    progress : callable, optional
        Called with (done, total) after each frequency.
    settle_time : float, optional
        Time-domain transient t0 (s) before the analysed periods (default: the signal
        table's 10 s): n1 = ceil(t0 omega / 2 pi) periods are discarded.

    Returns
    -------
    list of dict
        Rows as described in the module docstring, ordered by test, method, frequency.
    """
    check_washout(washout)
    if method not in METHODS:
        raise out_of_range("method", method, " | ".join(METHODS))
    check_amplitude_scale(amplitude_scale)
    surge_sign(test1_surge)
    if not isinstance(stroke_limit, bool):
        raise out_of_range("stroke_limit", stroke_limit, "True | False")
    table = table or load_signal_table()
    if settle_time is not None:
        if not Rule(0.0).accepts(settle_time):
            raise out_of_range("settle_time", settle_time, "a finite number >= 0 s")
        table = replace(table, settle_time=float(settle_time))
    geometry = geometry or load_geometry()
    tests = _check_tests(table, tests)
    _check_tilt(washout, table, {table.tests[n].input for n in tests}, amplitude_scale, test1_surge)
    excitations = omct_excitations(washout, table, tests, amplitude_scale, test1_surge, cross_output)
    if method != "analytic":
        check_time_domain(table, len(excitations), "settle_time", table.settle_time)
    rows = measure(
        washout,
        excitations,
        method,
        table,
        geometry,
        stroke_limit,
        _per_frequency(progress, len(table.frequencies), len(excitations), method),
    )
    result = [{"test": row.pop("label"), **row} for row in rows]
    result.sort(key=lambda r: (r["test"], _METHOD_ORDER[r["method"]], r["omega_rad_s"]))
    return result


def time_domain_samples(table):
    """Samples of each frequency's time-domain record (reference eq. 4-1/4-2 at the table's rate)."""
    from ..signals import record_length

    return [
        record_length(o, table.settle_time, table.analysed_periods)[0] * table.sample_rate for o in table.frequencies
    ]


def check_time_domain(table, excitations, option, value, runs=1):
    """Refuse (:func:`rotorcue.budget.check`) a time-domain OMCT whose longest record does not
    fit in memory or whose records (``runs`` x ``excitations`` x frequencies) take too long."""
    from .. import budget

    samples = time_domain_samples(table)
    total = runs * excitations * sum(samples)
    budget.check(
        option,
        value,
        memory=max(samples) * budget.OMCT_BYTES_PER_SAMPLE,
        seconds=total * budget.OMCT_SECONDS_PER_SAMPLE,
        how=f"records of up to {max(samples):.3g} samples x {budget.OMCT_BYTES_PER_SAMPLE:g} B, {total:.3g} samples "
        f"in all x {budget.OMCT_SECONDS_PER_SAMPLE * 1e6:g} us",
        valid="a settle time of seconds to minutes (the signal table's is 10 s), fewer tests or values",
    )


def _per_frequency(progress, frequencies, excitations, method):
    """Report the core's (done, total) runs as (frequencies done, frequencies) to ``progress``."""
    if progress is None:
        return None
    runs = frequencies * excitations if method != "analytic" else excitations

    def report(done, total):
        progress(math.floor(done * frequencies / runs), frequencies)

    return report


@dataclass(frozen=True)
class OmctBatch:
    """The analytic OMCT of many washout settings (:func:`analytic_batch`): one array per
    quantity, shape (settings, tests, frequencies), labelled by :attr:`tests` and
    :attr:`omega_rad_s`.

    Attributes
    ----------
    tests : tuple of int
        The test numbers, in the order of the arrays' second axis.
    omega_rad_s : ndarray, shape (F,)
        The OMCT frequencies (rad/s), in the order of the third axis.
    gain : ndarray, shape (S, T, F)
        Output over input amplitude, in each test's gain unit.
    phase_deg : ndarray, shape (S, T, F)
        Output minus input (deg), by the branch rule (:mod:`rotorcue.phase`).
    rate_limited : ndarray of bool, shape (S, T, F)
        Where the tilt rate limiter's describing function is below one.
    actuator_min_m, actuator_max_m : ndarray, shape (S, T, F), or None
        The predicted actuator length range, where a geometry was given.
    """

    tests: tuple
    omega_rad_s: np.ndarray
    gain: np.ndarray
    phase_deg: np.ndarray
    rate_limited: np.ndarray
    actuator_min_m: Optional[np.ndarray] = None
    actuator_max_m: Optional[np.ndarray] = None

    #: The per-point arrays (shape (S, T, F)), in order; the stroke pair may be None.
    ARRAYS = ("gain", "phase_deg", "rate_limited", "actuator_min_m", "actuator_max_m")

    def __len__(self):
        """The number of settings."""
        return self.gain.shape[0]

    def column(self, test):
        """Where a test lies along the arrays' second axis.

        Parameters
        ----------
        test : int
            A test number of :attr:`tests`.

        Returns
        -------
        int
        """
        if isinstance(test, bool) or test not in self.tests:
            raise out_of_range("test", test, f"one of {list(self.tests)}")
        return self.tests.index(test)

    def frd(self, test, setting=0):
        """One setting's curve of one test as ``control.FrequencyResponseData``.

        Parameters
        ----------
        test : int
            A test number of :attr:`tests`.
        setting : int
            The setting's index in the batch.

        Returns
        -------
        control.FrequencyResponseData
            Gain times exp(j phase) at the OMCT frequencies (rad/s).
        """
        import control as ct

        if isinstance(setting, bool) or not isinstance(setting, (int, np.integer)) or not 0 <= setting < len(self):
            raise out_of_range("setting", setting, f"an index 0-{len(self) - 1}")
        j = self.column(test)
        response = self.gain[setting, j] * np.exp(1j * np.radians(self.phase_deg[setting, j]))
        return ct.frd(response, self.omega_rad_s, name=f"test {test} (setting {setting})")

    @classmethod
    def joined(cls, parts):
        """One batch of the batches of consecutive groups of settings.

        Parameters
        ----------
        parts : sequence of OmctBatch
            In the settings' order, of the same tests and frequencies.

        Returns
        -------
        OmctBatch
        """
        first = parts[0]
        arrays = {
            name: None if getattr(first, name) is None else np.concatenate([getattr(p, name) for p in parts])
            for name in cls.ARRAYS
        }
        return cls(first.tests, first.omega_rad_s, **arrays)


#: The settings a batch evaluates together by default, without and with the stroke prediction:
#: about 36 MB of working memory either way (35 kB and 270 kB a setting, measured with
#: tracemalloc), and the fastest per setting of the sizes tried (CPU time, 2-core machine: 10,000
#: settings 49 us a setting in chunks of 256, 41 us in 1,024; with the stroke 315-323 us in 64-128,
#: 474 us in 1,024, where the inverse kinematics' arrays leave the cache).
CHUNK, STROKE_CHUNK = 1024, 128


def batch_chunk(chunk, geometry=None):
    """The chunk a batch runs in: ``chunk`` checked (an integer >= 1), or :data:`CHUNK`
    (:data:`STROKE_CHUNK` with a geometry) for None."""
    if chunk is None:
        return CHUNK if geometry is None else STROKE_CHUNK
    if isinstance(chunk, bool) or not isinstance(chunk, (int, np.integer)) or chunk < 1:
        raise out_of_range("chunk", chunk, "an integer >= 1 (None: 1024, or 128 with a geometry)")
    return int(chunk)


def analytic_batch(
    settings,
    tests=None,
    table=None,
    amplitude_scale=1.0,
    test1_surge="gravity",
    cross_output="angle",
    geometry=None,
    chunk=None,
):
    """The analytic OMCT of many washout settings at once (vectorised over settings).

    The same core and branch rule as :func:`run_omct` with ``method="analytic"``, without
    building a row per point: what a sweep or an optimiser needs.

    Parameters
    ----------
    settings : sequence of WashoutParameters
    tests : list of int, optional
        Test numbers (default all ten).
    table : SignalTable, optional
    amplitude_scale : float
        Multiplies every input amplitude (> 0).
    test1_surge : {"gravity", "zero", "inverted"}
    cross_output : {"angle", "acceleration"}
    geometry : HexapodGeometry, optional
        With it, the predicted actuator length range of every point (the cost sixfold: about
        0.2-0.4 against 0.03-0.07 ms a setting).
    chunk : int, optional
        Settings evaluated together, which bounds the memory: about 35 kB a setting, 270 kB with
        a geometry (default :func:`batch_chunk`'s: 1,024, or 128 with a geometry, about 36 MB).

    Returns
    -------
    OmctBatch
        Gain, phase and rate-limit flag (and, with a geometry, the actuator length range) of
        every setting, test and frequency.
    """
    settings = list(settings)
    if not settings:
        raise out_of_range("settings", settings, "at least one washout setting")
    for setting in settings:
        check_washout(setting, "settings")
    chunk = batch_chunk(chunk, geometry)
    check_amplitude_scale(amplitude_scale)
    surge_sign(test1_surge)
    table = table or load_signal_table()
    tests = _check_tests(table, tests)
    shape = (len(settings), len(tests), table.frequencies.size)
    result = {"gain": np.empty(shape), "phase_deg": np.empty(shape), "rate_limited": np.empty(shape, dtype=bool)}
    if geometry is not None:
        result.update(actuator_min_m=np.empty(shape), actuator_max_m=np.empty(shape))
    column = {n: j for j, n in enumerate(tests)}
    for start in range(0, len(settings), chunk):
        part = WashoutBatch(settings[start : start + chunk])
        rows = slice(start, start + len(part))
        excitations = omct_excitations(part.settings[0], table, tests, amplitude_scale, test1_surge, cross_output)
        _check_batch_tilt(part, excitations, start)
        every_value = analytic_many(part, excitations)
        every_phase = analytic_phases_many(part, excitations, [values.values for values in every_value])
        for excitation, values, phases in zip(excitations, every_value, every_phase):
            if geometry is not None:  # once per distinct setting, as the values were
                first, inverse = distinct_settings(part, excitation)
                pose = values.pose if first is None else pose_rows(values.pose, first)
                low, high = predicted_stroke(geometry, np.moveaxis(pose, 1, -1))
                if first is not None:
                    low, high = low[inverse], high[inverse]
            for probe in excitation.probes:
                j = column[probe.label]
                result["gain"][rows, j] = np.abs(values.values[probe.label])
                result["phase_deg"][rows, j] = phases[probe.label]
                result["rate_limited"][rows, j] = values.rate_limited
                if geometry is not None:
                    result["actuator_min_m"][rows, j], result["actuator_max_m"][rows, j] = low, high
    return OmctBatch(tuple(tests), table.frequencies, **result)
