"""Argument types and checks for the command line: every bad value is refused at parse time
with one line naming the option, the value and the valid range, and exit status 2."""

import argparse
import sys

from .outputs import check_output_path, figure_formats
from .validation import Rule


class Parser(argparse.ArgumentParser):
    """``ArgumentParser`` whose errors are one line, ``rotorcue CMD: error: ...``, exit status 2;
    a single-valued option given twice is refused (argparse lets the last one win), and every
    option given is recorded in ``args.given`` (for :func:`check_applies`)."""

    def error(self, message):
        self.exit(2, f"{self.prog}: error: {message}\n")

    def _add_action(self, action):
        if action.option_strings and not isinstance(action, _REPEATABLE):
            action.__class__ = _once(type(action))
        elif action.option_strings and isinstance(action, (argparse._AppendAction, argparse._ExtendAction)):
            action.__class__ = _recorded(type(action))
        return super()._add_action(action)


_REPEATABLE = (
    argparse._HelpAction,
    argparse._VersionAction,
    argparse._SubParsersAction,
    argparse._AppendAction,
    argparse._ExtendAction,
    argparse._CountAction,
)


def _given(namespace):
    if not isinstance(getattr(namespace, "given", None), set):
        namespace.given = set()
    return namespace.given


def _recorded(base):
    """``base`` that records its ``dest`` in ``namespace.given``."""

    class Recorded(base):
        def __call__(self, parser, namespace, values, option_string=None):
            _given(namespace).add(self.dest)
            super().__call__(parser, namespace, values, option_string)

    Recorded.__name__ = f"Recorded{base.__name__}"
    return Recorded


def _once(base):
    """``base`` refusing a second use of the same option (or of another spelling of its dest)."""

    class Once(base):
        def __call__(self, parser, namespace, values, option_string=None):
            given = _given(namespace)
            if self.dest in given:
                parser.error(
                    f"argument {option_string or self.option_strings[0]}: given twice; valid: once "
                    "(a single-valued option)"
                )
            given.add(self.dest)
            super().__call__(parser, namespace, values, option_string)

    Once.__name__ = f"Once{base.__name__}"
    return Once


def applies(parser, **conditions):
    """Declare options that only some paths of a command use: ``dest=(test(args), "valid: ...")``.
    :func:`check_applies` refuses such an option, when given, on a path where ``test`` is false."""
    known = dict(parser.get_default("conditions") or {})
    known.update(conditions)
    parser.set_defaults(conditions=known)


def check_applies(parser, args):
    """Refuse every option given (``args.given``) that the path the arguments take ignores."""
    for dest, (test, valid) in (getattr(args, "conditions", None) or {}).items():
        if dest in getattr(args, "given", ()) and not test(args):
            parser.error(f"argument --{dest.replace('_', '-')}: ignored on this path; valid: {valid}")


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


def trace_formats():
    """The trace formats this machine writes: CSV, and Parquet where pyarrow is installed."""
    from .traces import arrow

    return ["csv", "parquet"] if arrow() is not None else ["csv"]


csv_file = output_file(trace_formats)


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


def check_not_destroyed(parser, args, names, inputs):
    """Refuse, before any work, an output that is an input, another output, a folder, a device, a
    broken link, or (without ``--force``) a file rotorcue did not make."""
    import os

    from .errors import RotorcueError
    from .outputs import check_replaceable

    seen = {}
    for name in names:
        value = getattr(args, name, None)
        if not value:
            continue
        option = f"--{name.replace('_', '-')}"
        try:
            written = check_replaceable(value, option, force=getattr(args, "force", False), inputs=inputs)
        except RotorcueError as exc:
            parser.error(str(exc))
        key = os.path.abspath(written)
        if key in seen:
            parser.error(f"argument {option}: {value!r} is also {seen[key]}; valid: distinct output files")
        seen[key] = option


def version_line():
    from . import __version__

    return f"rotorcue {__version__} (Python {sys.version.split()[0]})"
