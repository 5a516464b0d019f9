"""Units in trace-file headers: a column may state its unit in brackets, ``name[unit]``.

The package computes in SI (s, m, rad, m/s^2, rad/s, rad/s^2). A simulator may take or record
degrees or g, so a header ``simulator_roll[deg]`` or ``specific_force_z[g]`` says so and the
column is converted on reading (and written so on export); a bare name is SI. ``g`` is the
gravity the file was made with (the OMCT signal manifest's, the washout's), passed by the caller:
at rest ``specific_force_z[g]`` reads -1.

The SI unit of a column comes from its name (:func:`si_unit`): the washout inputs, the
simulator's pose, actuator lengths and IMU columns of :mod:`rotorcue.vocabulary`. A bracketed
unit on any other column, an unknown unit or one of the wrong kind is refused, naming the column
and the units valid for it.
"""

import math
import re

from .errors import RotorcueError
from .vocabulary import ACTUATOR_LENGTHS, ANGULAR_ACCELERATIONS, IMU_COLUMNS, SIMULATOR_POSE, SPECIFIC_FORCES

#: unit: (its SI unit, the factor to SI); ``g``'s factor is the caller's gravity.
UNITS = {
    "s": ("s", 1.0),
    "ms": ("s", 1e-3),
    "m": ("m", 1.0),
    "mm": ("m", 1e-3),
    "rad": ("rad", 1.0),
    "deg": ("rad", math.pi / 180.0),
    "rad/s": ("rad/s", 1.0),
    "deg/s": ("rad/s", math.pi / 180.0),
    "rad/s^2": ("rad/s^2", 1.0),
    "deg/s^2": ("rad/s^2", math.pi / 180.0),
    "m/s^2": ("m/s^2", 1.0),
    "g": ("m/s^2", None),
}

_BRACKETED = re.compile(r"^(?P<name>[^\[\]]+?)\s*\[(?P<unit>[^\[\]]*)\]$")


def si_unit(name):
    """The SI unit of a known column, or None for a column whose unit the package does not know."""
    if name == "t":
        return "s"
    if name in SPECIFIC_FORCES or name in IMU_COLUMNS[:3] or name.startswith("simulator_specific_force"):
        return "m/s^2"
    if name in ANGULAR_ACCELERATIONS or name.startswith("simulator_") and name.endswith("_acceleration"):
        return "rad/s^2"
    if name in IMU_COLUMNS[3:]:
        return "rad/s"
    if name in SIMULATOR_POSE:
        return "m" if name[-1] in "xyz" else "rad"
    if name in ACTUATOR_LENGTHS:
        return "m"
    return None


def units_of(si):
    """The units a column in ``si`` may be written in."""
    return [unit for unit, (base, _) in UNITS.items() if base == si]


def split(header):
    """``(name, unit)`` of a header entry (``unit`` None for a bare name)."""
    match = _BRACKETED.match(header)
    if match is None:
        return header, None
    return match["name"], match["unit"].strip()


def factor(name, unit, gravity=None, source="trace file"):
    """The factor that turns ``name`` in ``unit`` into SI; an error naming the column otherwise."""
    si = si_unit(name)
    if si is None:
        raise RotorcueError(f"{source}: column {name!r} has no known unit, so [{unit}] cannot be converted")
    if unit not in UNITS or UNITS[unit][0] != si:
        raise RotorcueError(f"{source}: column {name}[{unit}]: unit {unit!r} is not valid here; valid: {units_of(si)}")
    value = UNITS[unit][1]
    if value is None:
        if gravity is None:
            raise RotorcueError(f"{source}: column {name}[g] needs the gravity it was written with; valid: m/s^2")
        value = float(gravity)
    return value


def label(name, unit):
    """The header entry of ``name`` written in ``unit`` (the bare name for its SI unit)."""
    return name if unit == si_unit(name) else f"{name}[{unit}]"
