"""ADS-33 scoring of a flown task (``models/ads33.toml``).

Definitions where ADS-33 leaves room (rotorcue's, stated in the output):

* take-off & abort, *complete*: from the start of the acceleration until the aircraft is
  within 20 ft of the end point with ground speed below 1 kt, and stays so;
  *overshoot*: the farthest it passed the end point (ft).
* hover, *stabilised*: from the initiation of deceleration until the ground speed stays
  below 1 kt and the position within the adequate band (+/- 6 ft) for the rest of the
  record; *hold*: how long it then stays; position and altitude scores are the largest
  errors over the first 30 s of the hold.
"""
import numpy as np

from ..config import default_path, load_toml
from .turbulence import FOOT

KNOT = 0.514444
SETTLED_SPEED = 1.0 * KNOT


def load_standards(path=None):
    """ADS-33 limits (``models/ads33.toml``)."""
    return load_toml(default_path("ads33.toml") if path is None else path)


def _stays_from(condition):
    """First index from which ``condition`` holds to the end (len if never)."""
    bad = np.flatnonzero(~condition)
    return 0 if bad.size == 0 else int(bad[-1]) + 1


def _level(value, criterion):
    if criterion["sense"] == "min":
        ok = lambda limit: value >= limit  # noqa: E731
    else:
        ok = lambda limit: value <= limit  # noqa: E731
    return "desired" if ok(criterion["desired"]) else "adequate" if ok(criterion["adequate"]) else "not adequate"


def _score(measured, standards):
    result = {"column": standards["column"]}
    levels = []
    for name, value in measured.items():
        criterion = standards[name]
        level = _level(value, criterion) if np.isfinite(value) else "not adequate"
        levels.append(level)
        result[name] = {"value": float(value), "desired": criterion["desired"], "adequate": criterion["adequate"],
                        "unit": criterion["unit"], "level": level}
    order = ("desired", "adequate", "not adequate")
    result["level"] = max(levels, key=order.index)
    return result


def score_takeoff_abort(trace, settings, standards=None):
    """Score a take-off & abort trace; see the module docstring for the definitions."""
    standards = standards or load_standards()
    start = settings["takeoff_abort"]["trajectory"]["start_s"]
    end_point = trace["x_ref"][-1]
    error = trace["x"] - end_point
    settled = (np.abs(error) <= 20 * FOOT) & (np.abs(trace["ground_speed"]) <= SETTLED_SPEED)
    k = _stays_from(settled)
    complete = trace["t"][k] - start if k < len(settled) else np.inf
    measured = {"max_altitude": float(np.max(trace["altitude"]) / FOOT), "time_to_complete": float(complete),
                "end_point_error": float(abs(error[-1]) / FOOT), "overshoot": float(max(np.max(error), 0.0) / FOOT)}
    return _score(measured, standards["takeoff_abort"])


def score_hover(trace, settings, standards=None):
    """Score a hover trace; see the module docstring for the definitions."""
    standards = standards or load_standards()["hover"]
    trajectory = settings["hover"]["trajectory"]
    start = trajectory["start_s"]
    position = (trace["x"] - trace["x_ref"][-1]) / FOOT
    height = (trace["altitude"] - trace["altitude_ref"]) / FOOT
    inside = ((np.abs(position) <= standards["longitudinal_position"]["adequate"])
              & (np.abs(trace["ground_speed"]) <= SETTLED_SPEED) & (trace["t"] >= start))
    k = _stays_from(inside)
    t = trace["t"]
    if k >= len(t):
        measured = {"time_to_stabilise": np.inf, "hold": 0.0, "longitudinal_position": np.inf, "altitude": np.inf}
    else:
        window = (t >= t[k]) & (t <= t[k] + trajectory["hold_s"])
        measured = {"time_to_stabilise": float(t[k] - start), "hold": float(t[-1] - t[k]),
                    "longitudinal_position": float(np.max(np.abs(position[window]))),
                    "altitude": float(np.max(np.abs(height[window])))}
    return _score(measured, standards)


def score_hover_sixdof(deviations, standards=None):
    """ADS-33 hover (station-keeping) of the 6-DOF hover.

    Parameters
    ----------
    deviations : dict
        Largest ``longitudinal_position``, ``lateral_position``, ``altitude`` (ft) and
        ``heading`` (deg) deviations from the hover point.
    standards : dict, optional
        ``models/ads33.toml``.

    Returns
    -------
    dict
        Per criterion ``value, desired, adequate, unit, level``; the overall ``level``.
    """
    standards = standards or load_standards()
    return _score(deviations, standards["hover_6dof"])
