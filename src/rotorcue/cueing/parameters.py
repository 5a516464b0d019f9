"""Washout settings from ``models/washout/*.toml``, overridable by ``axis.key=value``.

Angles inside are rad; the file gives the tilt rate limit in deg/s (as the field quotes it).
"""

import copy
import math
from dataclasses import dataclass

from ..config import default_path, load_toml, load_values, table_values
from ..errors import RotorcueError, out_of_range
from ..validation import ANY, rule_of
from ..vocabulary import AXES, ROTATIONAL_AXES, TRANSLATIONAL_AXES  # noqa: F401 (the washout's channels)

TILT_AXES = ("surge", "sway")  # axes with a tilt-coordination low-pass
_AXIS_KEYS = {"gain": ">= 0", "omega_n": "> 0", "zeta": "> 0", "omega_b": ">= 0 (0: no first-order term)"}
_TILT_KEYS = {"omega_lp": "> 0", "zeta_lp": "> 0"}
_GLOBAL_KEYS = {"rate_limit": "> 0 deg/s", "gravity": "> 0 m/s^2"}
# Which attitude rotates the scaled specific force into the inertial frame (see washout.py):
# "reid-nahon" the whole simulator attitude (rotational channel + tilt), "uncompensated" the
# rotational-channel attitude only (the tilt is added to the output attitude alone).
STRUCTURES = ("reid-nahon", "uncompensated")
DEFAULT_STRUCTURE = "reid-nahon"


@dataclass(frozen=True)
class WashoutParameters:
    """Validated washout settings.

    Attributes
    ----------
    axes : dict
        ``{axis: {"gain", "omega_n", "zeta", "omega_b"[, "omega_lp", "zeta_lp"]}}`` for
        roll, pitch, yaw, surge, sway, heave (rad/s, dimensionless).
    rate_limit : float
        Tilt-coordination rate limit (rad/s).
    gravity : float
        g (m/s^2).
    structure : {"reid-nahon", "uncompensated"}
        Washout wiring (:data:`STRUCTURES`).
    """

    axes: dict
    rate_limit: float
    gravity: float
    structure: str = DEFAULT_STRUCTURE

    def value(self, key):
        """Look up ``"surge.omega_n"`` or ``"tilt.rate_limit"`` (rate limit in deg/s, as files)."""
        axis, _, name = key.partition(".")
        if axis == "tilt":
            return math.degrees(self.rate_limit) if name == "rate_limit" else self.gravity
        return self.axes[axis][name]

    def with_overrides(self, overrides):
        """Return a copy with ``{"surge.omega_n": 0.5, "tilt.rate_limit": 5}`` applied and validated
        (``{"structure": "uncompensated"}`` changes the wiring)."""
        table = self.as_table()
        for key, value in overrides.items():
            if key == "structure":
                table["structure"] = value
                continue
            axis, _, name = key.partition(".")
            known = (axis in AXES and name in table[axis]) or (axis == "tilt" and name in _GLOBAL_KEYS)
            if not known:
                raise RotorcueError(f"unknown washout parameter {key!r}; valid: {sorted(valid_keys(self))}")
            table[axis][name] = ANY.check(key, value)  # a number, never a bool (rotorcue.validation)
        return from_table(table)

    def as_table(self):
        """Nested dict in file units (rate limit deg/s)."""
        table = copy.deepcopy(self.axes)
        table["tilt"] = {"rate_limit": math.degrees(self.rate_limit), "gravity": self.gravity}
        table["structure"] = self.structure
        return table


def valid_keys(params):
    """All ``axis.key`` names that may be overridden."""
    keys = [f"{axis}.{name}" for axis, entries in params.axes.items() for name in entries]
    return keys + [f"tilt.{name}" for name in _GLOBAL_KEYS]


def _check(key, value, rule):
    rule_of(rule).check(key, value)  # the one rule for numbers (rotorcue.validation)


def _section(name, entries, allowed):
    """Validate one section: no unknown keys, none missing, each value in range."""
    entries = dict(entries)
    for key in entries:
        if key not in allowed:
            raise RotorcueError(f"unknown washout parameter '{name}.{key}'; valid: {sorted(allowed)}")
    for key, rule in allowed.items():
        if key not in entries:
            raise RotorcueError(f"washout parameter '{name}.{key}' is missing")
        _check(f"{name}.{key}", entries[key], rule)
    return {k: float(v) for k, v in entries.items()}


def from_table(table):
    """Validate a nested settings table (file units) into :class:`WashoutParameters`.

    ``table["structure"]`` (optional, default :data:`DEFAULT_STRUCTURE`) names the wiring."""
    unknown_sections = set(table) - set(AXES) - {"tilt", "structure"}
    if unknown_sections:
        raise RotorcueError(
            f"unknown washout section(s) {sorted(unknown_sections)}; valid: {list(AXES) + ['tilt', 'structure']}"
        )
    structure = table.get("structure", DEFAULT_STRUCTURE)
    if structure not in STRUCTURES:
        raise out_of_range("structure", structure, " | ".join(STRUCTURES))
    axes = {
        axis: _section(axis, table.get(axis, {}), dict(_AXIS_KEYS, **(_TILT_KEYS if axis in TILT_AXES else {})))
        for axis in AXES
    }
    tilt = _section("tilt", table.get("tilt", {}), _GLOBAL_KEYS)
    return WashoutParameters(
        axes=axes, rate_limit=math.radians(tilt["rate_limit"]), gravity=tilt["gravity"], structure=structure
    )


def load_washout(path=None, overrides=None, structure=None):
    """Load washout settings (default ``models/washout/paper.toml``) and apply overrides.

    Parameters
    ----------
    path : str or pathlib.Path, optional
        A settings file, or the name of a packaged set (``"paper"``, ``"srs_reference"``).
    overrides : dict, optional
        ``{"surge.omega_n": 0.5}``; unknown keys and invalid values raise :class:`RotorcueError`.
    structure : {"reid-nahon", "uncompensated"}, optional
        Replace the file's washout structure.
    """
    if path is None or path in ("paper", "srs_reference"):
        source = default_path(f"washout/{path or 'paper'}.toml")
        values = table_values(load_toml(source), str(source))
    else:  # keys and units checked against the packaged set (structure optional)
        values = load_values(path, "washout/paper.toml", optional=("structure",))
    params = from_table(values)
    overrides = dict(overrides or {})
    if structure is not None:
        overrides["structure"] = structure
    return params.with_overrides(overrides) if overrides else params


def parse_overrides(items):
    """Parse CLI ``KEY=VALUE`` strings into a dict (values as floats)."""
    overrides = {}
    for item in items or []:
        key, sep, value = item.partition("=")
        if not sep:
            raise RotorcueError(f"--set {item!r}: expected KEY=VALUE, e.g. surge.omega_n=0.5")
        if key.strip() in overrides:
            raise RotorcueError(f"--set {item!r}: {key.strip()} is set twice; valid: each key once")
        try:
            overrides[key.strip()] = float(value)
        except ValueError:
            raise out_of_range(key.strip(), value, "a number") from None
    return overrides


_UNITS = {"gain": "-", "omega_n": "rad/s", "zeta": "-", "omega_b": "rad/s", "omega_lp": "rad/s", "zeta_lp": "-"}


def washout_toml(params, sources, default_source, header=""):
    """A washout settings file (TOML) of ``params``, every value with its unit and source line.

    Parameters
    ----------
    params : WashoutParameters
    sources : dict
        ``{"surge.omega_n": "source line", ...}`` for the values that need their own source.
    default_source : str
        The source line of every other value.
    header : str
        Comment lines at the top (without ``#``).

    Returns
    -------
    str
        Loads back with :func:`load_washout` to the same settings.
    """
    import tomli_w

    def entry(key, value, unit):
        return {"value": value, "unit": unit, "source": sources.get(key, default_source)}

    document = {"structure": entry("structure", params.structure, "-")}
    for axis in AXES:
        document[axis] = {
            key: entry(f"{axis}.{key}", float(value), _UNITS[key]) for key, value in params.axes[axis].items()
        }
    document["tilt"] = {
        "rate_limit": entry("tilt.rate_limit", math.degrees(params.rate_limit), "deg/s"),
        "gravity": entry("tilt.gravity", params.gravity, "m/s^2"),
    }
    comments = "".join(f"# {line}\n" for line in header.splitlines())
    return comments + ("\n" if comments else "") + tomli_w.dumps(document)
