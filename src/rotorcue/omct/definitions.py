"""OMCT signal table and test definitions (``models/omct_icao.toml``) and the input signals.

Input axes (base signal u = A sin(omega t), A from the signal table):

* ``pitch``: pitch acceleration u; theta_ac = -(A / omega^2) sin(omega t) and, for the
  uncoordinated fixed-wing assumption, f_x = v g sin(theta_ac), f_z = -g cos(theta_ac) with
  v = +1 (``gravity``, default), 0 (``zero``) or -1 (``inverted``) (reference Fig. 5).
* ``roll``: roll acceleration u only (coordinated roll: f_y = 0, as ICAO assumes).
* ``yaw``: yaw acceleration u.  ``surge``/``sway``: f_x/f_y = u.  ``heave``: f_z = -g + u.
"""

import functools
from dataclasses import dataclass, replace

import numpy as np

from ..config import default_path, load_toml, table_values
from ..errors import RotorcueError, out_of_range
from ..signals import record_length
from ..vocabulary import AXES, AXIS_INPUTS, ROTATIONAL_AXES, TEST_AXES, TRANSLATIONAL_AXES

SURGE_VARIANTS = {"gravity": 1.0, "zero": 0.0, "inverted": -1.0}
OUTPUT_SIGNALS = (
    "pitch_acceleration",
    "roll_acceleration",
    "yaw_acceleration",
    "pitch_angle",
    "roll_angle",
    "surge_acceleration",
    "sway_acceleration",
    "specific_force_x",
    "specific_force_y",
    "specific_force_z",
)
_ANGULAR_INPUT = {axis: AXIS_INPUTS[axis] for axis in ROTATIONAL_AXES}
_FORCE_INPUT = {axis: AXIS_INPUTS[axis] for axis in TRANSLATIONAL_AXES}


@dataclass(frozen=True)
class OmctTest:
    """One OMCT test: ``number``, driven ``input`` axis, measured ``output``, ``gain_unit``, ``name``."""

    number: int
    input: str
    output: str
    gain_unit: str
    name: str


@dataclass(frozen=True)
class SignalTable:
    """The 12 frequencies (rad/s) and per-frequency amplitudes (SI: m/s^2, rad/s^2)."""

    frequencies: np.ndarray
    translational_amplitude: np.ndarray
    rotational_amplitude: np.ndarray
    settle_time: float
    analysed_periods: int
    sample_rate: float
    tests: dict

    def with_output(self, number, output, gain_unit):
        """This table with test ``number`` measuring ``output`` (one of :data:`OUTPUT_SIGNALS`)
        instead, e.g. test 4 as the specific force f_y (reference eq. D-8) rather than the
        acceleration without gravity."""
        if isinstance(number, bool) or number not in self.tests:
            raise out_of_range("number", number, f"one of the tests {sorted(self.tests)}")
        if output not in OUTPUT_SIGNALS:
            raise out_of_range("output", output, " | ".join(OUTPUT_SIGNALS))
        test = self.tests[number]
        changed = OmctTest(number, test.input, output, gain_unit, f"{test.name} ({output})")
        return replace(self, tests={**self.tests, number: changed})

    def amplitude(self, axis, index, scale=1.0):
        """Base amplitude of ``axis`` at frequency ``index`` (SI), times ``scale``."""
        table = self.rotational_amplitude if axis in ROTATIONAL_AXES else self.translational_amplitude
        return scale * float(table[index])

    def amplitudes(self, axis, scale=1.0):
        """Base amplitudes of ``axis`` at every frequency (SI), times ``scale``: :meth:`amplitude`
        at each index, the same numbers."""
        table = self.rotational_amplitude if axis in ROTATIONAL_AXES else self.translational_amplitude
        return scale * np.asarray(table, dtype=float)

    def amplitude_curve(self, axis, omega, scale=1.0):
        """Amplitudes between the tabulated frequencies (log-log interpolation, held at the ends)."""
        table = self.rotational_amplitude if axis in ROTATIONAL_AXES else self.translational_amplitude
        return scale * np.exp(np.interp(np.log(omega), np.log(self.frequencies), np.log(table)))


def load_signal_table(path=None):
    """Load the OMCT signal table and tests (default ``models/omct_icao.toml``).

    The default is read once per process and shared (every function's ``table=None``), its
    arrays read-only: a changed table is a file of its own, or :meth:`SignalTable.with_output`."""
    return _default_signal_table() if path is None else _read_signal_table(path)


@functools.cache
def _default_signal_table():
    table = _read_signal_table(default_path("omct_icao.toml"))
    for array in (table.frequencies, table.translational_amplitude, table.rotational_amplitude):
        array.setflags(write=False)
    return table


def _read_signal_table(source):
    raw = load_toml(source)
    values = table_values({k: v for k, v in raw.items() if k != "tests"}, str(source))
    freqs = np.asarray(values["frequencies"], dtype=float)
    rot = np.radians(np.asarray(values["rotational_amplitude"], dtype=float))
    trans = np.broadcast_to(float(values["translational_amplitude"]), freqs.shape).copy()
    if rot.shape != freqs.shape or np.any(freqs <= 0) or np.any(np.diff(freqs) <= 0):
        raise RotorcueError(f"{source}: frequencies must be positive, increasing, one amplitude each")
    tests = {}
    for key, entry in raw.get("tests", {}).items():
        test = OmctTest(int(key), entry["input"], entry["output"], entry["gain_unit"], entry["name"])
        if test.input not in AXES or test.output not in OUTPUT_SIGNALS:
            raise RotorcueError(
                f"{source}: test {key} has input {test.input!r} / output {test.output!r}; "
                f"valid inputs {AXES}, outputs {OUTPUT_SIGNALS}"
            )
        if TEST_AXES.get(test.number) != test.input:
            raise RotorcueError(
                f"{source}: test {key} is driven by {test.input!r}; ICAO 9625's test {key} is driven "
                f"by {TEST_AXES.get(test.number)!r} (rotorcue.vocabulary.TEST_AXES)"
            )
        tests[test.number] = test
    return SignalTable(
        freqs,
        trans,
        rot,
        float(values["settle_time"]),
        int(values["analysed_periods"]),
        float(values["sample_rate"]),
        tests,
    )


def output_signal(test, cross_output="angle"):
    """The measured signal and gain unit of a test; tests 7/9 may measure angular acceleration."""
    if cross_output not in ("angle", "acceleration"):
        raise out_of_range("cross_output", cross_output, "angle | acceleration")
    if cross_output == "acceleration" and test.output in ("pitch_angle", "roll_angle"):
        return test.output.replace("angle", "acceleration"), "(rad/s^2)/(m/s^2)"
    return test.output, test.gain_unit


def surge_sign(variant):
    """v for the test 1/2 surge input variant (gravity +1, zero 0, inverted -1)."""
    if variant not in SURGE_VARIANTS:
        raise out_of_range("test1_surge", variant, " | ".join(SURGE_VARIANTS))
    return SURGE_VARIANTS[variant]


def linear_input_coefficients(axis, omega, gravity, variant="gravity"):
    """Aircraft inputs per unit base signal, small-angle (for the analytic method).

    Returns
    -------
    dict
        ``{washout input name: complex coefficient}``; for ``pitch`` f_x = v g theta_ac
        with theta_ac = -u / omega^2 gives -v g / omega^2.
    """
    if axis in _ANGULAR_INPUT:
        coefficients = {_ANGULAR_INPUT[axis]: 1.0}
        if axis == "pitch":
            coefficients["specific_force_x"] = -surge_sign(variant) * gravity / omega**2
        return coefficients
    return {_FORCE_INPUT[axis]: 1.0}


def time_inputs(axis, amplitude, omega, time, gravity, variant="gravity"):
    """Nonlinear aircraft input signals for one axis.

    Returns
    -------
    inputs : dict of ndarray
        Washout inputs (missing ones are at rest).
    base : ndarray
        The base signal A sin(omega t) the gain is referred to.
    """
    wave = np.sin(omega * time)
    base = amplitude * wave
    if axis in _ANGULAR_INPUT:
        inputs = {_ANGULAR_INPUT[axis]: base}
        if axis == "pitch":
            theta = -amplitude / omega**2 * wave
            inputs["specific_force_x"] = surge_sign(variant) * gravity * np.sin(theta)
            inputs["specific_force_z"] = -gravity * np.cos(theta)
        return inputs, base
    offset = -gravity if axis == "heave" else 0.0
    return {_FORCE_INPUT[axis]: base + offset}, base


def record(omega, table):
    """Sample times and the discarded transient for one frequency (reference eq. 4-1, 4-2)."""
    duration, discard = record_length(omega, table.settle_time, table.analysed_periods)
    return np.arange(0.0, duration, 1.0 / table.sample_rate), discard
