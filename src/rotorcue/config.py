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


def default_path(name):
    """Path-like handle to a default model file, e.g. ``"lynx.toml"``."""
    return resources.files("rotorcue.models").joinpath(name)


def _read_text(path):
    try:
        return (path if hasattr(path, "read_text") else Path(path)).read_text()
    except (FileNotFoundError, IsADirectoryError) as exc:
        raise RotorcueError(f"model file {str(path)!r} not found") from exc


def load_toml(path):
    """Read a TOML file (path or package resource) into a dict."""
    try:
        return tomllib.loads(_read_text(path))
    except tomllib.TOMLDecodeError as exc:
        raise RotorcueError(f"model file {str(path)!r} is not valid TOML: {exc}") from exc


def load_json(path):
    """Read a JSON file (path or package resource) into a dict."""
    return json.loads(_read_text(path))


def table_values(table, path="model file"):
    """Reduce ``{name: {value, unit, source}}`` entries to ``{name: value}``.

    Nested tables without a ``value`` key are recursed into, giving nested dicts.
    Every leaf must carry ``unit`` and ``source``: a number without a source is an error.
    """
    values = {}
    for key, entry in table.items():
        if not isinstance(entry, dict):
            continue  # top-level scalars are file metadata (title, notes)
        if "value" not in entry:
            values[key] = table_values(entry, path)
            continue
        for required in ("unit", "source"):
            if required not in entry:
                raise RotorcueError(f"{path}: entry {key!r} has no {required!r}")
        value = entry["value"]
        if isinstance(value, float) and not math.isfinite(value):
            raise RotorcueError(f"{path}: {key} = {value!r} is not a finite number")
        values[key] = value
    return values
