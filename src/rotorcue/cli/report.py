"""The report command."""

from ..cliargs import positive_int
from .common import output_options, wrote


def _report(args):
    from ..reports import build_reports

    written = build_reports(args.names, args.out, quick=args.quick, force=args.force, workers=args.workers)
    return wrote(args, written)


def add_commands(command):
    """Declare this group's commands (``command(name, help, run[, parent])`` makes one)."""
    p = command("report", "regenerate the analyses of the reference as markdown/HTML reports", _report)
    p.add_argument("names", nargs="*", default=["all"], help="report names or 'all' (default: all)")
    p.add_argument("--out", default="reports", metavar="FOLDER", help="output folder (default: reports)")
    p.add_argument(
        "--quick",
        action="store_true",
        help="fewer points: a smoke run (refuses to replace a full build unless --force)",
    )
    p.add_argument(
        "--force", action="store_true", help="let --quick replace a full build, and replace what rotorcue did not make"
    )
    p.add_argument(
        "--workers",
        type=positive_int,
        metavar="N",
        help="build the reports side by side in N processes, the same files (default: one per CPU)",
    )
    output_options(p, plot=False)
