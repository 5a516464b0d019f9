"""rotorcue: how faithfully does a flight simulator's motion system cue helicopter motion?

Model the Lynx helicopter (trim, derivatives against Padfield), fly ADS-33 tasks, cue them
through a classical washout on the SIMONA hexapod, and measure the cueing with the Objective
Motion Cueing Test (ICAO 9625), analytic and time-domain, original and tailored to the
helicopter's own spectra. Every command prints a readable table; --json gives the same numbers
for machines. Bad input: one line naming the option, its value and the valid range, exit 2.
"""

import argparse
import os
import sys

from ..cliargs import Parser, check_applies, check_not_destroyed, check_outputs, check_unique, version_line
from ..errors import RotorcueError
from ..interrupts import Interrupted, interrupts, signal_name, signal_of
from ..outputs import command_outputs
from . import heli, mca, omct, report, tasks
from .common import LIST_OPTIONS, OUTPUT_OPTIONS, input_paths


def build_parser():
    """The ``rotorcue`` argument parser."""
    parser = Parser(prog="rotorcue", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--version", action="version", version=version_line())
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND", parser_class=Parser)

    def command(name, helptext, run, parent=sub):
        p = parent.add_parser(
            name, help=helptext, description=helptext, formatter_class=argparse.RawDescriptionHelpFormatter
        )
        p.set_defaults(run=run, parser=p)
        return p

    for group in (heli, omct, tasks, mca, report):
        group.add_commands(command)
    return parser


def main(argv=None):
    """Entry point; returns the exit status: 0; 2 for bad input or an output that cannot be
    written (one message line, no traceback); 128 + the signal when interrupted (130 for
    Ctrl-C, 143 for SIGTERM, 129 for SIGHUP). A command that fails or is interrupted leaves
    every earlier output as it was and nothing of its own (:mod:`rotorcue.outputs`)."""
    if "matplotlib" not in sys.modules:  # the command line only writes figures: Agg, for this process
        os.environ["MPLBACKEND"] = "Agg"
    name = "rotorcue"
    with interrupts() as caught:
        try:
            parser = build_parser()
            args = parser.parse_args(argv)
            sub = getattr(args, "mca_command", None) or getattr(args, "omct_command", None)
            name = f"rotorcue {args.command}" + (f" {sub}" if sub else "")
            check_arguments(args)
            with command_outputs():
                text = args.run(args)
            print(text)
        except RotorcueError as exc:
            print(f"{name}: error: {exc}", file=sys.stderr)
            return 2
        except KeyboardInterrupt as exc:  # Ctrl-C, SIGTERM, SIGHUP (interrupts.Interrupted)
            signum = signal_of(exc)
            if isinstance(exc, Interrupted):  # a real signal: the process ends, later ones are ignored
                caught.signum = caught.signum or signum
            return _interrupted(signum)
        except BrokenPipeError:  # output piped into e.g. `head`: stop quietly
            sys.stderr.close()
            return 0
        except OSError as exc:  # an output file or folder that cannot be written
            if caught.signum is not None:  # a signal inside a system call: the signal is the cause
                return _interrupted(caught.signum)
            print(f"{name}: error: {exc.strerror or exc}: {exc.filename!r}", file=sys.stderr)
            return 2
        except Exception:
            # The signal's exception can come back as another: raised inside a C extension's
            # module initialisation it is an ImportError ("initialization failed"). After a
            # signal, the signal is the cause.
            if caught.signum is None:
                raise
            return _interrupted(caught.signum)
    if caught.signum is not None:  # a server that stopped on the signal instead of raising
        print(f"rotorcue: interrupted ({signal_name(caught.signum)})", file=sys.stderr)
        return 128 + caught.signum
    return 0


def _interrupted(signum):
    """The one line and the exit status (128 + the signal) of an interrupted command."""
    print(f"rotorcue: interrupted ({signal_name(signum)}); no partial output left", file=sys.stderr)
    return 128 + signum


def check_arguments(args):
    """The checks every command's arguments pass before any work (exit 2 on the first failure):
    list options without repeats, no option the path ignores, outputs that destroy nothing."""
    args.notes = []
    check_unique(args.parser, args, LIST_OPTIONS)
    check_applies(args.parser, args)
    if getattr(args, "resample", None) and getattr(args, "mte", None):
        args.parser.error("argument --resample: resamples a --trace file; a flown --mte task is evenly sampled")
    if args.command == "report" and not args.out.strip():
        args.parser.error("argument --out: '' is empty; valid: a folder name")
    names = OUTPUT_OPTIONS if args.command != "report" else ("plot",)
    check_outputs(args.parser, args, names)
    check_not_destroyed(args.parser, args, names, input_paths(args))
