"""One call per task: fly it, score it, put it through the simulator.

Sits above ``mte`` and ``cueing`` (data flows heli -> mte -> cueing -> omct), which it joins.
"""
import numpy as np

from .cueing.hexapod import load_geometry
from .cueing.motion import simulate_motion
from .cueing.parameters import load_washout
from .mte.scoring import score_hover, score_takeoff_abort
from .mte.tasks import fly_task, load_mte_settings

DEFAULT_MCA = "srs_reference"  # the reference fed both tasks through its Table 4-2 settings (section 3-5-3)


SIX_INPUTS = ("specific_force_x", "specific_force_y", "specific_force_z", "roll_acceleration", "pitch_acceleration",
              "yaw_acceleration")


def cue_trace(washout, trace):
    """Put a trace's washout inputs through the washout and the SRS hexapod; add the simulator's
    columns to the trace and return the stroke summary.

    Parameters
    ----------
    washout : WashoutParameters
    trace : dict of ndarray
        ``t`` and any of the six washout inputs.

    Returns
    -------
    dict
        ``actuator_min_m, actuator_max_m, in_stroke, operational_range_m, rate_limited``.
    """
    inputs = {name: trace[name] for name in SIX_INPUTS if name in trace}
    motion, stroke = simulate_motion(washout, load_geometry(), trace["t"], inputs)
    for name in list(motion):
        if name.startswith("simulator_") or name.startswith("actuator_"):
            trace[name] = motion[name]
    return {"actuator_min_m": stroke["actuator_min_m"], "actuator_max_m": stroke["actuator_max_m"],
            "in_stroke": stroke["in_stroke"], "operational_range_m": stroke["operational_range_m"],
            "rate_limited": bool(np.any(motion["rate_limited"]))}


def run_mte(model, task, seed=0, turbulence=None, washout=None, settings=None):
    """Fly, score and cue one mission task element.

    Returns
    -------
    summary : dict
        ``task, duration_s, max_speed_m_s, turbulence, seed, ads33, simulator``.
    trace : dict of ndarray
        The flown trace plus ``simulator_specific_force_x/z``, ``simulator_pitch_acceleration``
        and ``actuator_1..6``.
    """
    settings = settings or load_mte_settings()
    washout = washout or load_washout(DEFAULT_MCA)
    trace = fly_task(model, task, seed=seed, turbulence=turbulence, settings=settings)
    score = score_takeoff_abort(trace, settings) if task == "takeoff-abort" else score_hover(trace, settings)
    inputs = {name: trace[name] for name in ("specific_force_x", "specific_force_z", "pitch_acceleration")}
    motion, stroke = simulate_motion(washout, load_geometry(), trace["t"], inputs)
    for name in ("simulator_specific_force_x", "simulator_specific_force_z", "simulator_pitch_acceleration",
                 "simulator_pitch", "simulator_x", "simulator_z"):
        trace[name] = motion[name]
    for i in range(1, 7):
        trace[f"actuator_{i}"] = motion[f"actuator_{i}"]
    used_turbulence = bool(np.any(trace["gust_u"]) or np.any(trace["gust_w"]))
    summary = {"task": task, "duration_s": float(trace["t"][-1]), "max_speed_m_s": float(np.max(trace["ground_speed"])),
               "turbulence": used_turbulence, "seed": seed if used_turbulence else None,
               "controls_saturated_fraction": float(np.mean(trace["saturated"])), "ads33": score,
               "simulator": {"actuator_min_m": stroke["actuator_min_m"], "actuator_max_m": stroke["actuator_max_m"],
                             "in_stroke": stroke["in_stroke"], "operational_range_m": stroke["operational_range_m"],
                             "rate_limited": bool(motion["rate_limited"])}}
    return summary, trace
