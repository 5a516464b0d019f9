"""ADS-33 scoring of a flown task (``models/ads33.toml``).

Definitions where ADS-33 leaves room (rotorcue's, stated in the output):

* take-off & abort, *complete*: from the start of the acceleration until the aircraft is
  within 20 ft of the end point with ground speed below 1 kt, and stays so;
  *overshoot*: the farthest it passed the end point (ft).
* hover, *stabilised*: from the initiation of deceleration until the ground speed stays
  below 1 kt and the position within the adequate band (+/- 6 ft) for the rest of the
  record; *hold*: how long it then stays; position and altitude scores are the largest
  errors over the first 30 s of the hold.

The 6-DOF tasks (:func:`score_sixdof`; trace columns of :mod:`.sixdof_tasks`, x north, y east):

* hover (station keeping from a trimmed hover): the largest deviations from the hover point
  over the record.
* take-off & abort: as the 3-DOF task, the end point error and the settling on the horizontal
  distance; the lateral track is the largest |y|, the heading the largest |psi|.
* lateral reposition: the longitudinal track is the largest |x|, altitude and heading the
  largest errors, all over the record; *complete* when the aircraft is within
  ``stabilised_within_ft`` of the end point below 1 kt and stays so (from the start).
* pirouette: *complete* when the aircraft, its bearing from the centre having turned more
  than three quarters of the circle, is back within the circle's desired band of the start
  point (from the start: ADS-33's "arrive back over the starting point"); the circle error is
  the largest | |p - c| - R |, the heading error the largest |psi - bearing of the centre|
  (wrapped to +/- 180 deg), the altitude error the largest, all from the start to completion;
  *stabilised* after completion when within the circle's desired band of the start point below
  1 kt, staying so.

Every score carries ``verified``: false where ``models/ads33.toml`` marks its numbers unverified.
"""

import numpy as np

from ..config import load_checked
from .turbulence import FOOT

KNOT = 0.514444
SETTLED_SPEED = 1.0 * KNOT


def load_standards(path=None):
    """ADS-33 limits (``models/ads33.toml``)."""
    return load_checked(path, "ads33.toml")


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
        result[name] = {
            "value": float(value),
            "desired": criterion["desired"],
            "adequate": criterion["adequate"],
            "unit": criterion["unit"],
            "level": level,
        }
        if not criterion.get("verified", True):
            result[name]["verified"] = False
    order = ("desired", "adequate", "not adequate")
    result["level"] = max(levels, key=order.index)
    result["verified"] = bool(standards.get("verified", True))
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
    measured = {
        "max_altitude": float(np.max(trace["altitude"]) / FOOT),
        "time_to_complete": float(complete),
        "end_point_error": float(abs(error[-1]) / FOOT),
        "overshoot": float(max(np.max(error), 0.0) / FOOT),
    }
    return _score(measured, standards["takeoff_abort"])


def score_hover(trace, settings, standards=None):
    """Score a hover trace; see the module docstring for the definitions."""
    standards = standards or load_standards()["hover"]
    trajectory = settings["hover"]["trajectory"]
    start = trajectory["start_s"]
    position = (trace["x"] - trace["x_ref"][-1]) / FOOT
    height = (trace["altitude"] - trace["altitude_ref"]) / FOOT
    inside = (
        (np.abs(position) <= standards["longitudinal_position"]["adequate"])
        & (np.abs(trace["ground_speed"]) <= SETTLED_SPEED)
        & (trace["t"] >= start)
    )
    k = _stays_from(inside)
    t = trace["t"]
    if k >= len(t):
        measured = {"time_to_stabilise": np.inf, "hold": 0.0, "longitudinal_position": np.inf, "altitude": np.inf}
    else:
        window = (t >= t[k]) & (t <= t[k] + trajectory["hold_s"])
        measured = {
            "time_to_stabilise": float(t[k] - start),
            "hold": float(t[-1] - t[k]),
            "longitudinal_position": float(np.max(np.abs(position[window]))),
            "altitude": float(np.max(np.abs(height[window]))),
        }
    return _score(measured, standards)


def score_sixdof(task, trace, course, standards=None):
    """ADS-33 score of a task flown by the 6-DOF Lynx (definitions in the module docstring).

    Parameters
    ----------
    task : str
        One of :data:`~rotorcue.mte.TASKS`.
    trace : dict of ndarray
        :func:`~rotorcue.mte.sixdof_tasks.fly_sixdof`'s trace.
    course : Course
        The course flown (its start time, end point, circle).
    standards : dict, optional
        ``models/ads33.toml``.

    Returns
    -------
    dict
        Per criterion ``value, desired, adequate, unit, level``; the overall ``level`` and
        ``verified``.
    """
    standards = standards or load_standards()
    section = {"hover": "hover_6dof", "takeoff-abort": "takeoff_abort_6dof"}.get(task, task.replace("-", "_"))
    measure = {
        "hover": _hover_6dof,
        "takeoff-abort": _takeoff_abort_6dof,
        "lateral-reposition": _lateral_reposition,
        "pirouette": _pirouette,
    }[task]
    return _score(measure(trace, course, standards[section]), standards[section])


def _largest(values, window=slice(None)):
    return float(np.max(np.abs(values[window])))


def _settles(trace, north, east, radius):
    """Index from which the aircraft stays within ``radius`` (m) of (north, east) below 1 kt."""
    distance = np.hypot(trace["x"] - north, trace["y"] - east)
    return _stays_from((distance <= radius) & (trace["ground_speed"] <= SETTLED_SPEED))


def _hover_6dof(trace, course, standards):
    x0, y0, h0 = trace["x_ref"][0], trace["y_ref"][0], trace["altitude_ref"][0]
    return {
        "longitudinal_position": _largest(trace["x"] - x0) / FOOT,
        "lateral_position": _largest(trace["y"] - y0) / FOOT,
        "altitude": _largest(trace["altitude"] - h0) / FOOT,
        "heading": float(np.degrees(_largest(trace["psi"]))),
    }


def _complete_after_start(trace, k, start):
    return float(trace["t"][k] - start) if k < len(trace["t"]) else np.inf


def _takeoff_abort_6dof(trace, course, standards):
    north, east = trace["x_ref"][-1], trace["y_ref"][-1]
    k = _settles(trace, north, east, 20 * FOOT)
    return {
        "max_altitude": float(np.max(trace["altitude"]) / FOOT),
        "time_to_complete": _complete_after_start(trace, k, course.start),
        "end_point_error": float(np.hypot(trace["x"][-1] - north, trace["y"][-1] - east) / FOOT),
        "overshoot": float(max(np.max(trace["x"] - north), 0.0) / FOOT),
        "lateral_track": _largest(trace["y"]) / FOOT,
        "heading": float(np.degrees(_largest(trace["psi"]))),
    }


def _lateral_reposition(trace, course, standards):
    k = _settles(trace, trace["x_ref"][-1], trace["y_ref"][-1], standards["stabilised_within_ft"] * FOOT)
    return {
        "longitudinal_track": _largest(trace["x"]) / FOOT,
        "altitude": _largest(trace["altitude"] - trace["altitude_ref"]) / FOOT,
        "heading": float(np.degrees(_largest(trace["psi"] - trace["psi_ref"]))),
        "time_to_complete": _complete_after_start(trace, k, course.start),
    }


def _pirouette(trace, course, standards):
    cn, ce = course.centre
    bearing = np.unwrap(np.arctan2(trace["y"] - ce, trace["x"] - cn))  # of the aircraft from the centre
    band = standards["circle"]["desired"] * FOOT
    back = np.hypot(trace["x"] - trace["x_ref"][0], trace["y"] - trace["y_ref"][0]) <= band
    done = np.flatnonzero((np.abs(bearing - bearing[0]) >= 1.5 * np.pi) & back)
    k = int(done[0]) if done.size else len(bearing)
    window = slice(0, max(k, 1))
    nose = np.angle(np.exp(1j * (trace["psi"] - (bearing + np.pi))))  # heading error to the centre, wrapped
    settled = (
        _settles(
            {n: v[k:] for n, v in trace.items() if n in ("x", "y", "ground_speed")},
            trace["x_ref"][0],
            trace["y_ref"][0],
            band,
        )
        if k < len(bearing)
        else 0
    )
    stabilise = (
        float(trace["t"][k + settled] - trace["t"][k]) if k < len(bearing) and k + settled < len(bearing) else np.inf
    )
    return {
        "circle": _largest(np.hypot(trace["x"] - cn, trace["y"] - ce) - course.radius, window) / FOOT,
        "altitude": _largest(trace["altitude"] - trace["altitude_ref"], window) / FOOT,
        "heading": float(np.degrees(_largest(nose, window))),
        "time_to_complete": _complete_after_start(trace, k, course.start),
        "time_to_stabilise": stabilise,
    }
