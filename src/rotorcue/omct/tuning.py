"""Tuning view (reference §4-3-1, App. G): a test's frequency response for several settings,
the task's dominant frequencies over it, and which settings keep the task inside the stroke.

Dominant frequencies: the trace's amplitude spectrum of the test's input signal, normalised
and scaled by the channel gain (reference eq. 4-10): |X|_adj = K (|X| - min) / (max - min),
over the OMCT band. A setting is drawn dotted when the *task's* trace through the MCA with
that setting leaves the operational stroke.
"""

from ..cueing.hexapod import load_geometry
from ..cueing.motion import simulate_motion
from ..cueing.parameters import from_table
from ..errors import out_of_range
from ..mte.spectra import amplitude_phase
from ..vocabulary import AXIS_INPUTS, WASHOUT_INPUTS
from .curves import omct_curves
from .definitions import load_signal_table
from .sweep import sweep_payloads
from .tailored_inputs import present_axes


def dominant_frequencies(trace, axis, gain, low, high):
    """Eq. 4-10 normalised amplitude spectrum of the axis' input signal on [low, high] rad/s."""
    omega, amplitude, _ = amplitude_phase(trace["t"], trace[AXIS_INPUTS[axis]])
    band = (omega >= low) & (omega <= high)
    values = amplitude[band]
    span = values.max() - values.min()
    return omega[band], gain * (values - values.min()) / (span if span > 0 else 1.0)


def tuning_view(washout, param, values, test_number, trace, table=None):
    """Curves, stroke verdicts and dominant frequencies for one test and one setting sweep.

    Returns
    -------
    dict
        ``test, gain_unit, param, values, curves ({value: (omega, complex)}), in_stroke ({value: bool}),
        actuator_range ({value: (min, max)}), spectrum ((omega, adjusted amplitude))``.
    """
    table = table or load_signal_table()
    moved = present_axes(trace, washout.gravity)
    if test_number not in table.tests or table.tests[test_number].input not in moved:
        valid = sorted(n for n, t in table.tests.items() if t.input in moved)
        raise out_of_range(
            "test", test_number, f"a test driven by an axis the task moves ({', '.join(moved)}): {valid}"
        )
    test = table.tests[test_number]
    inputs = {name: trace[name] for name in WASHOUT_INPUTS if name in trace}
    geometry = load_geometry()
    curves, in_stroke, ranges = {}, {}, {}
    for payload in sweep_payloads(washout, param, values, {}):
        setting = from_table(payload["table"])
        curves[payload["value"]] = omct_curves(setting, table, [test_number])[test_number]
        _, stroke = simulate_motion(setting, geometry, trace["t"], inputs, stroke_check_interval=0.05)
        in_stroke[payload["value"]] = stroke["in_stroke"]
        ranges[payload["value"]] = (stroke["actuator_min_m"], stroke["actuator_max_m"])
    spectrum = dominant_frequencies(
        trace, test.input, washout.axes[test.input]["gain"], table.frequencies[0], table.frequencies[-1]
    )
    return {
        "test": test_number,
        "gain_unit": test.gain_unit,
        "param": param,
        "values": list(curves),
        "curves": curves,
        "in_stroke": in_stroke,
        "actuator_range": ranges,
        "spectrum": spectrum,
    }
