"""Load parameter files (TOML with value/unit/source per entry).

Defaults ship inside the package as ``rotorcue.models`` (the top-level ``models/``
folder), so they load from any working directory; a user's file is given by path.
"""

import json
import math
from importlib import resources
from pathlib import Path

try:
    import tomllib
except ModuleNotFoundError:  # Python < 3.11
    import tomli as tomllib

from .errors import RotorcueError

# Units exact by definition (SI; the international inch 0.0254 m, the nautical mile 1852 m), written
# as scipy.constants computes them so that every conversion is bit for bit the same (a test holds
# them equal). Not imported from scipy: scipy.constants costs a third of a second at start.
DEGREE = math.pi / 180  # rad
FOOT = 12 * 0.0254  # m
KNOT = 1852 / 3600  # m/s

# Exact unit conversions a user's file may use in place of the packaged file's unit
# (value_in_expected = value * factor); anything else is refused.
CONVERSIONS = {
    ("deg", "rad"): DEGREE,
    ("rad", "deg"): 1 / DEGREE,
    ("deg/s", "rad/s"): DEGREE,
    ("rad/s", "deg/s"): 1 / DEGREE,
    ("ft", "m"): FOOT,
    ("m", "ft"): 1 / FOOT,
    ("kt", "m/s"): KNOT,
    ("m/s", "kt"): 1 / KNOT,
    ("mm", "m"): 1e-3,
    ("km", "m"): 1e3,
    ("t", "kg"): 1000.0,
    ("g", "kg"): 1e-3,
}


def default_path(name):
    """Path-like handle to a default model file, e.g. ``"lynx.toml"``."""
    return resources.files("rotorcue.models").joinpath(name)


def _read_text(path):
    """A packaged resource's text, or a user's file by :func:`rotorcue.readers.read_text` (gzip,
    a byte-order mark and CRLF accepted; UTF-16 and binary refused in one line)."""
    from .readers import read_text

    if hasattr(path, "read_text") and not isinstance(path, Path):
        return path.read_text()
    if Path(path).is_dir():
        raise RotorcueError(f"model file {str(path)!r} not found (a folder)")
    return read_text(path, "model file")


def load_toml(path):
    """Read a TOML file (path or package resource) into a dict."""
    try:
        return tomllib.loads(_read_text(path))
    except tomllib.TOMLDecodeError as exc:
        raise RotorcueError(f"model file {str(path)!r} is not valid TOML: {exc}") from exc


def load_json(path):
    """Read a JSON file (path or package resource) into a dict."""
    return json.loads(_read_text(path))


def table_values(table, path="model file", prefix=""):
    """Reduce ``{name: {value, unit, source}}`` entries to ``{name: value}``.

    Nested tables without a ``value`` key are recursed into, giving nested dicts.
    Every leaf must carry ``unit`` and ``source``: a number without a source is an error.
    """
    values = {}
    for key, entry in table.items():
        if not isinstance(entry, dict):
            continue  # top-level scalars are file metadata (title, notes)
        if "value" not in entry:
            values[key] = table_values(entry, path, f"{prefix}{key}.")
            continue
        for required in ("unit", "source"):
            if required not in entry:
                raise RotorcueError(f"{path}: entry {key!r} has no {required!r}")
        value = entry["value"]
        if isinstance(value, bool):  # TOML's true is not 1.0 (no packaged value is a bool)
            raise RotorcueError(
                f"{path}: {prefix}{key} = {value!r} is out of range; valid: a finite number, not a boolean"
            )
        if isinstance(value, float) and not math.isfinite(value):
            raise RotorcueError(f"{path}: {key} = {value!r} is not a finite number")
        values[key] = value
    return values


def unit_table(table):
    """``{name: unit}`` (nested like :func:`table_values`) of a parameter table."""
    units = {}
    for key, entry in table.items():
        if isinstance(entry, dict):
            units[key] = entry.get("unit") if "value" in entry else unit_table(entry)
    return units


def _convert(values, units, expected, path, prefix=""):
    """Check every leaf's unit against ``expected`` (converting exact alternatives in place)."""
    for key, value in values.items():
        want = expected.get(key)
        name = f"{prefix}{key}"
        if isinstance(value, dict):
            if isinstance(want, dict):
                _convert(value, units[key], want, path, f"{name}.")
            continue
        have = units.get(key)
        if want is None or have == want:
            continue
        factor = CONVERSIONS.get((have, want))
        if factor is None or not isinstance(value, (int, float, list)) or isinstance(value, bool):
            alternatives = sorted(a for a, b in CONVERSIONS if b == want)
            raise RotorcueError(
                f"{path}: {name} has unit {have!r}; valid: {want!r}"
                + (f" or {', '.join(map(repr, alternatives))}" if alternatives else "")
            )
        values[key] = [v * factor for v in value] if isinstance(value, list) else value * factor


def load_values(path, default_name, optional=()):
    """Values of a parameter file checked against the packaged file of the same kind.

    The keys must be the packaged file's (a missing or unknown key, e.g. a washout file given
    as a helicopter, is named), and each unit the packaged file's or an exact conversion of it
    (:data:`CONVERSIONS`), converted to it.

    Parameters
    ----------
    path : str, pathlib.Path or None
        The user's file (None: the packaged one).
    default_name : str
        The packaged file, e.g. ``"lynx.toml"``.
    optional : tuple of str
        Top-level keys a user's file may leave out.
    """
    default = default_path(default_name)
    source = default if path is None else path
    table = load_toml(source)
    values = table_values(table, str(source))
    if path is not None:
        reference = load_toml(default)
        expected = unit_table(reference)
        known = {k: v for k, v in table_values(reference).items() if k in values or k not in optional}
        _check_keys(values, known, str(source), default_name)
        _check_types(values, known, str(source))
        _convert(values, unit_table(table), expected, str(source))
    return values


def _is_number(value):
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def _check_types(values, reference, path, prefix=""):
    """The packaged file is the schema: where it has a number (or a list of numbers) the user's
    file must too. A bool is not a number (TOML's ``true`` is not 1.0), nor is a string."""
    for key, value in values.items():
        want, name = reference.get(key), f"{prefix}{key}"
        if isinstance(value, dict) and isinstance(want, dict):
            _check_types(value, want, path, f"{name}.")
        elif _is_number(want) and not _is_number(value):
            raise RotorcueError(f"{path}: {name} = {value!r} is out of range; valid: a finite number")
        elif isinstance(want, list) and all(map(_is_number, want)):
            if not (isinstance(value, list) and value and all(map(_is_number, value))):
                raise RotorcueError(f"{path}: {name} = {value!r} is out of range; valid: a list of numbers")


def load_checked(path, default_name):
    """A raw TOML file (no value/unit/source entries) whose numbers are checked against the
    packaged file ``default_name``: where that has a number the user's file must too (not a bool,
    not a string). The packaged file itself when ``path`` is None."""
    packaged = load_toml(default_path(default_name))
    if path is None:
        return packaged
    data = load_toml(path)
    _check_types(data, packaged, str(path))
    return data


def _check_keys(values, reference, path, default_name, prefix=""):
    unknown = sorted(f"{prefix}{k}" for k in set(values) - set(reference))
    missing = sorted(f"{prefix}{k}" for k in set(reference) - set(values))
    if unknown:
        raise RotorcueError(
            f"{path}: unknown parameter(s) {unknown}; valid: the keys of models/{default_name} "
            f"({', '.join(sorted(map(str, reference)))}): is this the right kind of file?"
        )
    if missing:
        raise RotorcueError(f"{path}: missing parameter(s) {missing} (see models/{default_name})")
    for key, value in values.items():
        if isinstance(value, dict) and isinstance(reference[key], dict):
            _check_keys(value, reference[key], path, default_name, f"{prefix}{key}.")
