"""Courses of the tasks flown by the 6-DOF Lynx: the reference path the controller
(:mod:`.sixdof_control`) follows, with its rates and accelerations.

Earth axes: north and east (m) from the start point, height h up (m), heading psi (rad, 0 =
north, positive nose right). Every course starts from a hover at heading 0 over the start
point and moves along its path with the arc length s(tau) of :func:`speed_profile`
(tau = t - start)::

    s_dot = V sin^2(pi tau / (2 T_r))            0 <= tau < T_r      (accelerate)
          = V                                    T_r <= tau < T_r + T_c
          = V cos^2(pi (tau - T_r - T_c) / (2 T_r))  for the next T_r  (decelerate), then 0,

so the distance flown is V (T_r + T_c). With T_c = 0 and T_r = D / V it is the take-off &
abort's u_ref = V sin^2(pi tau / T), T = 2 D / V, as the reference flies it.

* hover: the start point held (V = 0).
* take-off & abort: s north (track 0), nose north.
* lateral reposition: s east (``direction`` +1, to the right of the nose) or west, nose north.
* pirouette: a circle of radius R about the centre R north of the start, the nose at the
  centre; with direction +1 the aircraft translates to its right, so the bearing of the
  aircraft from the centre a = pi - s / R decreases and so does psi = a - pi (r = -s_dot / R).
"""

import math
from dataclasses import dataclass

import numpy as np

from ..config import load_values
from ..errors import out_of_range
from ..validation import NON_NEGATIVE, POSITIVE
from . import TASKS
from .tasks import KNOT, load_mte_settings
from .turbulence import FOOT

__all__ = ["TASKS", "Course", "load_course", "speed_profile"]

#: The course's reference signals the 6-DOF controller follows, in this order (course.reference(t) rows).
REFERENCE = (
    "north",
    "east",
    "height",
    "psi",
    "north_rate",
    "east_rate",
    "height_rate",
    "psi_rate",
    "north_acceleration",
    "east_acceleration",
)


def speed_profile(tau, speed, ramp, cruise, arriving=False):
    """Arc length, speed and acceleration of the smooth profile (module docstring).

    Parameters
    ----------
    tau : array_like
        s since the start (negative: before it).
    speed : float
        Peak speed V, m/s.
    ramp, cruise : float
        T_r > 0 and T_c >= 0, s.
    arriving : bool
        The aircraft arrives at V (no acceleration ramp): s = V tau before the start and through
        the cruise, then the cos^2 deceleration (the 3-DOF hover's approach).

    Returns
    -------
    s, s_dot, s_ddot : ndarray
        m, m/s, m/s^2.
    """
    tau = np.asarray(tau, dtype=float)
    if arriving:  # the cruise from tau = -inf, then the deceleration ramp of the general profile
        s, s_dot, s_ddot = speed_profile(tau - cruise + ramp, speed, ramp, 0.0)
        before = tau < cruise
        return (
            np.where(before, speed * (tau - cruise), s - speed * ramp / 2) + speed * cruise,
            np.where(before, speed, s_dot),
            np.where(before, 0.0, s_ddot),
        )
    w = math.pi / (2 * ramp)
    a = np.clip(tau, 0.0, ramp)  # time in the acceleration
    c = np.clip(tau - ramp, 0.0, cruise)  # in the cruise
    d = np.clip(tau - ramp - cruise, 0.0, ramp)  # in the deceleration
    s = speed * (a / 2 - np.sin(2 * w * a) / (4 * w)) + speed * c + speed * (d / 2 + np.sin(2 * w * d) / (4 * w))
    accelerating, decelerating = (tau > 0) & (tau < ramp), (tau > ramp + cruise) & (tau < 2 * ramp + cruise)
    s_dot = np.where(
        tau <= 0,
        0.0,
        np.where(
            accelerating, speed * np.sin(w * a) ** 2, np.where(tau < ramp + cruise, speed, speed * np.cos(w * d) ** 2)
        ),
    )
    s_dot = np.where(tau >= 2 * ramp + cruise, 0.0, s_dot)
    s_ddot = np.where(
        accelerating, speed * w * np.sin(2 * w * a), np.where(decelerating, -speed * w * np.sin(2 * w * d), 0.0)
    )
    return s, s_dot, s_ddot


@dataclass(frozen=True)
class Course:
    """A task's reference path (module docstring for the geometry).

    Attributes
    ----------
    task : str
        One of :data:`TASKS`.
    duration, start : float
        s: the record, and the start of the motion.
    height : float
        m above ground, held.
    speed, ramp, cruise : float
        :func:`speed_profile`'s V (m/s), T_r and T_c (s).
    track : float
        rad: the direction of a straight course (0 north, pi/2 east).
    radius : float
        m: a circle's radius (0: a straight course).
    direction : float
        +1 or -1: a circle flown translating to the right or the left.
    arriving : bool
        The course starts in cruise at ``speed`` over the start point and decelerates from
        ``start`` (:func:`speed_profile`), the 3-DOF hover's approach.
    """

    task: str
    duration: float
    start: float
    height: float
    speed: float
    ramp: float
    cruise: float
    track: float = 0.0
    radius: float = 0.0
    direction: float = 1.0
    arriving: bool = False

    @property
    def distance(self):
        """m along the path."""
        return self.speed * (self.ramp + self.cruise)

    @property
    def centre(self):
        """(north, east) of a circle's centre, m."""
        return self.radius, 0.0

    def reference(self, t):
        """The reference at times ``t`` (s): array (10, len(t)) of :data:`REFERENCE`."""
        t = np.atleast_1d(np.asarray(t, dtype=float))
        s, s_dot, s_ddot = speed_profile(t - self.start, self.speed, self.ramp, self.cruise, self.arriving)
        if self.arriving:
            s = s + self.speed * self.start  # over the start point at t = 0
        values = np.zeros((len(REFERENCE), t.size))
        values[2] = self.height
        if self.radius == 0.0:
            c, d = math.cos(self.track), math.sin(self.track)
            values[[0, 1, 4, 5, 8, 9]] = c * s, d * s, c * s_dot, d * s_dot, c * s_ddot, d * s_ddot
            return values
        r = self.radius
        a = math.pi - self.direction * s / r  # bearing of the aircraft from the centre
        a_dot, a_ddot = -self.direction * s_dot / r, -self.direction * s_ddot / r
        values[0], values[1] = r + r * np.cos(a), r * np.sin(a)
        values[4], values[5] = -r * a_dot * np.sin(a), r * a_dot * np.cos(a)
        values[8] = -r * a_ddot * np.sin(a) - r * a_dot**2 * np.cos(a)
        values[9] = r * a_ddot * np.cos(a) - r * a_dot**2 * np.sin(a)
        values[3], values[7] = a - math.pi, a_dot  # nose at the centre
        return values


def load_course(task, path=None, settings=None):
    """The course of a 6-DOF task from ``models/mte_6dof.toml`` (and ``models/mte.toml`` for the
    take-off & abort).

    Parameters
    ----------
    task : str
        One of :data:`TASKS`.
    path : str or path-like, optional
        A 6-DOF task file with the packaged file's keys and units.
    settings : dict, optional
        ``models/mte.toml`` loaded already (the caller's).

    Returns
    -------
    Course
    """
    if task not in TASKS:
        raise out_of_range("task", task, " | ".join(TASKS))
    if task == "takeoff-abort":
        c = (settings or load_mte_settings())["takeoff_abort"]["trajectory"]
        speed = c["peak_speed_kt"] * KNOT
        return Course(
            task, c["duration_s"], c["start_s"], c["altitude_ft"] * FOOT, speed, c["distance_ft"] * FOOT / speed, 0.0
        )
    key = task.replace("-", "_")
    c = load_values(path, "mte_6dof.toml")["courses"][key]
    _check(c, key)
    if task == "hover":
        return Course(task, c["duration_s"], 0.0, c["height_ft"] * FOOT, 0.0, 1.0, 0.0)
    if task == "lateral-reposition":
        speed = c["peak_speed_kt"] * KNOT
        return Course(
            task,
            c["duration_s"],
            c["start_s"],
            c["height_ft"] * FOOT,
            speed,
            c["distance_ft"] * FOOT / speed,
            0.0,
            track=c["direction"] * math.pi / 2,
        )
    radius = c["radius_ft"] * FOOT
    speed = 2 * math.pi * radius / (c["lap_s"] - c["ramp_s"])  # V (T_r + T_c) = 2 pi R, 2 T_r + T_c = lap
    return Course(
        task,
        c["start_s"] + c["lap_s"] + c["hold_s"],
        c["start_s"],
        c["height_ft"] * FOOT,
        speed,
        c["ramp_s"],
        c["lap_s"] - 2 * c["ramp_s"],
        radius=radius,
        direction=c["direction"],
    )


def load_longitudinal_course(task, settings=None):
    """The course of a task the 3-DOF Lynx flies, from ``models/mte.toml`` (the reference's
    tasks): the take-off & abort as the 6-DOF model flies it; the hover an approach at
    ``start_speed_kt`` decelerating (cos^2 over ``deceleration_s``) into a hover held
    ``hold_s`` (and ``margin_s``), as the reference flies it.

    Parameters
    ----------
    task : {"hover", "takeoff-abort"}

    Returns
    -------
    Course
    """
    if task == "takeoff-abort":
        return load_course(task, settings=settings)
    if task != "hover":
        raise out_of_range("task", task, "hover | takeoff-abort")
    c = (settings or load_mte_settings())["hover"]["trajectory"]
    duration = c["start_s"] + c["deceleration_s"] + c["hold_s"] + c["margin_s"]
    return Course(
        task,
        duration,
        c["start_s"],
        c["altitude_ft"] * FOOT,
        c["start_speed_kt"] * KNOT,
        c["deceleration_s"],
        0.0,
        arriving=True,
    )


def _check(c, key):
    """Each course value in its range, named as the file names it."""
    for rule, names in (
        (POSITIVE, ("distance_ft", "peak_speed_kt", "radius_ft", "lap_s", "ramp_s", "duration_s", "height_ft")),
        (NON_NEGATIVE, ("start_s", "hold_s")),
    ):
        for name in names:
            if name in c:
                rule.check(f"courses.{key}.{name}", c[name])
    if "direction" in c and c["direction"] not in (1.0, -1.0):
        raise out_of_range(f"courses.{key}.direction", c["direction"], "1 | -1")
    if "lap_s" in c and c["lap_s"] <= 2 * c["ramp_s"]:
        raise out_of_range(f"courses.{key}.lap_s", c["lap_s"], f"> 2 ramp_s = {2 * c['ramp_s']:g} s")
    if "distance_ft" in c:
        motion = 2 * c["distance_ft"] * FOOT / (c["peak_speed_kt"] * KNOT)
        if c["duration_s"] < c["start_s"] + motion:
            raise out_of_range(
                f"courses.{key}.duration_s",
                c["duration_s"],
                f">= start_s + the motion's {motion:.1f} s = {c['start_s'] + motion:.1f} s",
            )
