"""Lynx parameters from ``models/lynx.toml`` (or a user file), validated."""

import math
from dataclasses import dataclass, fields, replace

from ..config import default_path, load_values
from ..errors import RotorcueError
from ..validation import ANY, NON_NEGATIVE, POSITIVE, Rule


@dataclass(frozen=True)
class HelicopterParameters:
    """Parameters of the 3-DOF longitudinal model (SI units).

    Attributes mirror the keys of ``models/lynx.toml``; ``drag_area`` is the
    equivalent flat-plate area S in D = C_D 1/2 rho V^2 S (m^2).
    """

    mass: float
    pitch_inertia: float
    rotor_radius: float
    rotor_speed: float
    blade_chord: float
    blade_count: int
    lift_curve_slope: float
    lock_number: float
    hub_height: float
    hub_stiffness: float
    drag_coefficient: float
    drag_area: float
    air_density: float
    gravity: float

    @property
    def disk_area(self):
        """Rotor disk area pi R^2 (m^2)."""
        return math.pi * self.rotor_radius**2

    @property
    def solidity(self):
        """Rotor solidity sigma = N_b c / (pi R)."""
        return self.blade_count * self.blade_chord / (math.pi * self.rotor_radius)

    @property
    def tip_speed(self):
        """Blade tip speed Omega R (m/s)."""
        return self.rotor_speed * self.rotor_radius

    def with_values(self, **changes):
        """Return a copy with some parameters replaced (validated)."""
        return validate(replace(self, **changes))


# Physical ranges; zero is allowed only where the model stays meaningful.
_POSITIVE = {
    "mass",
    "pitch_inertia",
    "rotor_radius",
    "rotor_speed",
    "blade_chord",
    "lift_curve_slope",
    "lock_number",
    "air_density",
    "gravity",
}
_NON_NEGATIVE = {"hub_height", "hub_stiffness", "drag_coefficient", "drag_area"}


def validate(params):
    """Check every parameter by the one rule for numbers (:mod:`rotorcue.validation`: finite, not
    a bool, in range); return ``params``."""
    for field in fields(params):
        rule = POSITIVE if field.name in _POSITIVE else NON_NEGATIVE if field.name in _NON_NEGATIVE else ANY
        rule.check(field.name, getattr(params, field.name))
    Rule(1, integer=True).check("blade_count", params.blade_count)
    return params


def load_parameters(path=None):
    """Load helicopter parameters from a TOML file (default: the packaged Lynx).

    Parameters
    ----------
    path : str or pathlib.Path, optional
        A user file with the same keys as ``models/lynx.toml``.

    Returns
    -------
    HelicopterParameters
    """
    source = default_path("lynx.toml") if path is None else path
    values = load_values(path, "lynx.toml")
    names = {f.name for f in fields(HelicopterParameters)}
    unknown = set(values) - names
    missing = names - set(values)
    if unknown:
        raise RotorcueError(f"{source}: unknown parameter(s) {sorted(unknown)}; valid: {sorted(names)}")
    if missing:
        raise RotorcueError(f"{source}: missing parameter(s) {sorted(missing)}")
    if values["drag_area"] == "disk":
        values["drag_area"] = math.pi * values["rotor_radius"] ** 2
    return validate(HelicopterParameters(**values))
