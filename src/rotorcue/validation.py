"""The one rule for numbers, written once for parameter files, ``--set``, the command line's
options, the library and the explorer.

A number is a real, finite ``int`` or ``float`` (never a ``bool``: ``True`` is not 1 here), inside
its :class:`Rule`'s range. A refusal is the package's one error shape
(:func:`rotorcue.errors.out_of_range`): the name as the user wrote it, the value, the valid range.
The schema of a parameter file is its packaged file: the same keys, each value of the same type
and unit (:func:`rotorcue.config.load_values`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from .errors import out_of_range


@dataclass(frozen=True)
class Rule:
    """A number's valid range: ``low``/``high`` (None: unbounded), open or closed ends, an
    integer or not, and the unit the range is in (for the message)."""

    low: float | None = None
    high: float | None = None
    low_open: bool = False
    high_open: bool = False
    integer: bool = False
    unit: str = ""

    def describe(self) -> str:
        """The valid range in words: ``a finite number > 0`` or, bounded both ways,
        ``0.05 <= value <= 10 rad/s``."""
        kind = "an integer" if self.integer else "a finite number"
        unit = f" {self.unit}" if self.unit and self.unit != "-" else ""
        if self.low is not None and self.high is not None:
            low, high = ("<" if self.low_open else "<="), ("<" if self.high_open else "<=")
            return f"{kind}, {self.low:g} {low} value {high} {self.high:g}{unit}"
        bounds = []
        if self.low is not None:
            bounds.append(f"{'>' if self.low_open else '>='} {self.low:g}")
        if self.high is not None:
            bounds.append(f"{'<' if self.high_open else '<='} {self.high:g}")
        return kind + (" " + " and ".join(bounds) if bounds else "") + (f" ({self.unit})" if unit else "")

    def accepts(self, value: object) -> bool:
        """Whether ``value`` is a number of this rule (type, finiteness, range)."""
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            return False
        if self.integer and not float(value).is_integer():
            return False
        if not math.isfinite(value):
            return False
        if self.low is not None and (value < self.low or (self.low_open and value == self.low)):
            return False
        return not (self.high is not None and (value > self.high or (self.high_open and value == self.high)))

    def check(self, name: str, value: object) -> float:
        """``value`` as a float (an int for an integer rule), or the one error naming ``name``."""
        if not self.accepts(value):
            raise out_of_range(name, value, self.describe())
        return int(value) if self.integer else float(value)


ANY = Rule()
POSITIVE = Rule(0.0, low_open=True)
NON_NEGATIVE = Rule(0.0)
#: The rules the parameter files state as text (``"> 0"``, ``">= 0 ..."``).
BY_TEXT = {"> 0": POSITIVE, ">= 0": NON_NEGATIVE}


def rule_of(text: str) -> Rule:
    """The :class:`Rule` a parameter table states as ``"> 0"`` or ``">= 0 (comment)"``."""
    return next(rule for prefix, rule in BY_TEXT.items() if text.startswith(prefix))


def number(name: str, value: object, rule: Rule = ANY) -> float:
    """``rule.check(name, value)``: the one check every number of the package passes."""
    return rule.check(name, value)
