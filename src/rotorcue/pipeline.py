"""Fly, score, cue: the one function the library, the command line and the reports call.

Sits above ``mte`` and ``cueing`` (data flows heli -> mte -> cueing -> omct), which it joins.
"""

import numpy as np

from .cueing.hexapod import load_geometry
from .cueing.motion import simulate_motion
from .cueing.parameters import load_washout
from .mte.flight import fly
from .vocabulary import ACTUATOR_LENGTHS, AXES, AXIS_INPUTS, WASHOUT_INPUTS, rest_values

DEFAULT_MCA = "srs_reference"  # the reference fed both tasks through its Table 4-2 settings (section 3-5-3)
#: Axis -> the simulator's pose column of that axis (the cue of its input is ``simulator_<input>``).
POSE_COLUMNS = {
    "roll": "simulator_roll",
    "pitch": "simulator_pitch",
    "yaw": "simulator_yaw",
    "surge": "simulator_x",
    "sway": "simulator_y",
    "heave": "simulator_z",
}


def cue_trace(washout, trace, geometry=None):
    """Put a trace's washout inputs through the washout and the SRS hexapod; add the simulator's
    columns of the axes the trace moves (the cue of each moving input in
    :data:`~rotorcue.vocabulary.WASHOUT_INPUTS` order, the pose of each moving axis in
    :data:`~rotorcue.vocabulary.AXES` order, then ``actuator_1..6``) and return the stroke summary.

    Parameters
    ----------
    washout : WashoutParameters
    trace : dict of ndarray
        ``t`` and any of the six washout inputs (a missing one is at rest).
    geometry : HexapodGeometry, optional
        Default: the SRS (``models/hexapod_srs.toml``).

    Returns
    -------
    dict
        ``actuator_min_m, actuator_max_m, in_stroke, operational_range_m, rate_limited``.
    """
    rest = rest_values(washout.gravity)
    inputs = {name: trace[name] for name in WASHOUT_INPUTS if name in trace}
    motion, stroke = simulate_motion(washout, geometry or load_geometry(), trace["t"], inputs)
    moving = [name for name, values in inputs.items() if np.any(np.asarray(values) != rest[name])]
    names = [f"simulator_{name}" for name in moving] + [
        POSE_COLUMNS[axis] for axis in AXES if AXIS_INPUTS[axis] in moving
    ]
    for name in names + list(ACTUATOR_LENGTHS):
        trace[name] = motion[name]
    return {
        "actuator_min_m": stroke["actuator_min_m"],
        "actuator_max_m": stroke["actuator_max_m"],
        "in_stroke": stroke["in_stroke"],
        "operational_range_m": stroke["operational_range_m"],
        "rate_limited": bool(np.any(motion["rate_limited"])),
    }


def fly_and_cue(model, task, seed=0, turbulence=None, washout=None):
    """Fly and score a task with any model (:func:`rotorcue.mte.flight.fly`) and cue it on the SRS.

    Parameters
    ----------
    model : Helicopter
    task : str
        One of the model's tasks.
    seed : int
        Turbulence seed.
    turbulence : bool, optional
        Default: on for the hover only.
    washout : WashoutParameters, optional
        Default: the SRS reference settings (:data:`DEFAULT_MCA`).

    Returns
    -------
    Trace
        The flown columns plus the simulator's (:func:`cue_trace`); ``summary`` has
        :data:`rotorcue.mte.flight.SUMMARY_KEYS` and ``simulator``.
    """
    trace = fly(model, task, seed=seed, turbulence=turbulence)
    trace.summary["simulator"] = cue_trace(washout or load_washout(DEFAULT_MCA), trace)
    return trace
