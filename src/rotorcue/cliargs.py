"""Argument types and checks for the command line: every bad value is refused at parse time
with one line naming the option, the value and the valid range, and exit status 2."""

import argparse
import sys

from .outputs import check_output_path, figure_formats
from .validation import Rule


class Parser(argparse.ArgumentParser):
    """``ArgumentParser`` whose errors are one line, ``rotorcue CMD: error: ...``, exit status 2."""

    def error(self, message):
        self.exit(2, f"{self.prog}: error: {message}\n")


def _number(kind, low=None, high=None, strict_low=False, what=None, strict_high=False):
    """A type function: text read as ``kind`` (int or float) and checked by the one rule for
    numbers (:class:`rotorcue.validation.Rule`: finite, within [low, high], strict ends as asked)."""
    rule = Rule(low, high, low_open=strict_low, high_open=strict_high, integer=kind is int)
    what = what or rule.describe()

    def convert(text):
        try:
            value = kind(text)
        except ValueError:
            raise argparse.ArgumentTypeError(
                f"{text!r} is not {'an integer' if kind is int else 'a number'}; valid: {what}"
            ) from None
        if not rule.accepts(value):
            raise argparse.ArgumentTypeError(f"{text!r} is out of range; valid: {what}")
        return value

    convert.__name__ = what
    return convert


positive_float = _number(float, 0.0, strict_low=True)
fraction_below_one = _number(float, 0.0, 1.0, strict_high=True)
nonnegative_float = _number(float, 0.0)
finite_float = _number(float)
positive_int = _number(int, 1)
nonnegative_int = _number(int, 0)


def output_file(extensions=None):
    """A type function for an output file name with one of ``extensions`` (None: any)."""

    def convert(text):
        if not text.strip():
            raise argparse.ArgumentTypeError("'' is empty; valid: a file name")
        suffix = text.rsplit(".", 1)[-1].lower() if "." in text.rsplit("/", 1)[-1] else ""
        valid = extensions() if callable(extensions) else extensions
        if valid is not None and suffix not in valid:
            raise argparse.ArgumentTypeError(
                f"{text!r} has extension {('.' + suffix) if suffix else '(none)'}; "
                f"valid: {', '.join('.' + e for e in valid)}"
            )
        return text

    convert.__name__ = "file name"
    return convert


figure_file = output_file(figure_formats)
csv_file = output_file(["csv"])


def check_unique(parser, args, names):
    """Refuse a list option that names the same value twice (``--tests 6 6``)."""
    for name in names:
        values = getattr(args, name, None)
        if isinstance(values, (list, tuple)):
            seen = set()
            for value in values:
                if value in seen:
                    parser.error(
                        f"argument --{name.replace('_', '-')}: {value!r} is given twice; valid: distinct values"
                    )
                seen.add(value)


def check_outputs(parser, args, names):
    """Refuse an output file whose folder is missing or not writable, before any work."""
    from .errors import RotorcueError

    for name in names:
        value = getattr(args, name, None)
        if value:
            try:
                check_output_path(value, f"--{name.replace('_', '-')}")
            except RotorcueError as exc:
                parser.error(str(exc))


def version_line():
    from . import __version__

    return f"rotorcue {__version__} (Python {sys.version.split()[0]})"
