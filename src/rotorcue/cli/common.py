"""What the commands share: the washout, model and task of the options, trace reading, and the
options declared once for every command that has them."""

import json

from ..cliargs import (
    _number,
    applies,
    figure_file,
    finite_float,
    nonnegative_float,
    nonnegative_int,
    positive_float,
    positive_int,
)
from ..cueing.parameters import STRUCTURES
from ..errors import RotorcueError
from ..mte import TASKS


def washout_of(args, default=None):
    """The washout of ``--mca``, ``--set`` and ``--structure``."""
    from ..cueing.parameters import load_washout, parse_overrides

    if args.mca is not None and not args.mca.strip():
        raise RotorcueError("--mca = '' is empty; valid: 'paper', 'srs_reference' or a settings file")
    return load_washout(
        args.mca if args.mca is not None else default, parse_overrides(args.set), structure=args.structure
    )


def rest_of(washout):
    """Values of the 3-DOF task's signals at rest: a trace column left out is these."""
    return {"specific_force_x": 0.0, "specific_force_z": -washout.gravity, "pitch_acceleration": 0.0}


def model_of(args):
    """The model of ``--model`` (and ``--hub-stiffness`` where the command has it)."""
    from ..heli.helicopter import helicopter

    return helicopter(args.model, hub_stiffness=getattr(args, "hub_stiffness", False))


def wrote(args, paths):
    """What a figure- or file-only command prints: the files, as a table or JSON."""
    if args.json:
        return json.dumps({"wrote": [str(p) for p in paths]}, indent=1)
    return "\n".join(f"wrote {p}" for p in paths)


def save_figure(args, draw, *data):
    """``rotorcue.plots``' ``draw`` (its name) of ``data`` written to ``--plot``, where one is asked
    for: matplotlib is imported only then (0.7 s a command that draws nothing)."""
    if not args.plot:
        return
    from .. import plots

    plots.save(getattr(plots, draw)(*data), args.plot)


def read_trace(args, path, defaults=None, **options):
    """A trace file, resampled to ``--resample`` Hz when given (stated in ``args.notes``); missing
    columns of ``defaults`` take their constant rest value."""
    from ..traces import read_trace, resample_trace, with_defaults

    trace = read_trace(path, **options)
    if defaults:
        trace = with_defaults(trace, defaults)
    if getattr(args, "resample", None):
        trace = resample_trace(trace, args.resample)
        args.notes.append(f"{path}: resampled to {args.resample:g} Hz ({len(trace['t'])} samples, cubic spline)")
    return trace


def fly_task_of(args, task, argument="--mte", seed=None):
    """The task of ``--mte`` (or ``argument``) flown by the model of ``--model``, not cued."""
    from ..mte.flight import check_task, fly

    model = model_of(args)
    check_task(model, task, argument)
    return fly(
        model,
        task,
        seed=args.seed if seed is None else seed,
        turbulence=None if getattr(args, "turbulence", None) is None else args.turbulence == "on",
    )


INPUT_OPTIONS = (
    "trace",
    "input",
    "mca",
    "model",
    "geometry",
    "manifest",
    "responses",
    "compare_mca",
)  # options naming files a command reads


def input_paths(args):
    """The existing files the command reads (a --trace folder: its CSV files)."""
    from pathlib import Path

    paths = []
    for name in INPUT_OPTIONS:
        values = getattr(args, name, None)
        for value in values if isinstance(values, list) else [values]:
            if isinstance(value, str) and value.strip():
                path = Path(value)
                paths += sorted(path.glob("*.csv")) if path.is_dir() else [path] if path.is_file() else []
    return paths


def force_option(p):
    """``--force``: replace an existing output that rotorcue did not make."""
    p.add_argument(
        "--force",
        action="store_true",
        help="replace an existing output file that rotorcue did not make (never an input)",
    )
    applies(
        p,
        force=(lambda args: any(getattr(args, n, None) for n in OUTPUT_OPTIONS), "with an output (--plot, --out, ...)"),
    )


# Conditions of cliargs.applies that several commands share: (test(args), what makes it apply).
FLOWN = (lambda args: bool(args.mte), "with --mte TASK (a --trace was recorded by its own aircraft)")
TIME_DOMAIN = (lambda args: args.method != "analytic", "--method time or both (the time domain)")

LIST_OPTIONS = ("speed", "tests", "values", "seed", "amplitudes", "trace", "names", "set")

OUTPUT_OPTIONS = ("out", "plot", "pareto", "save")


def washout_options(p, default="paper"):
    p.add_argument(
        "--mca",
        metavar="NAME_OR_FILE",
        help=f"washout settings: a packaged set, 'paper' or 'srs_reference', or a file (default: {default})",
    )
    p.add_argument(
        "--set",
        nargs="+",
        action="extend",
        metavar="KEY=VALUE",
        help="override settings in the file's units, e.g. surge.omega_n=0.5 (rad/s) or "
        "tilt.rate_limit=5 (deg/s); repeatable, each key once",
    )
    p.add_argument(
        "--structure",
        choices=STRUCTURES,
        help="washout wiring: reid-nahon rotates the specific force with the whole simulator "
        "attitude, uncompensated with the rotational channel's only (default: the file's)",
    )


def output_options(p, plot=True, force=None):
    """``--json``, and ``--plot FILE`` (with ``plot``); ``--force`` where the command writes a file
    (default: with ``plot``)."""
    p.add_argument("--json", action="store_true", help="machine-readable output (default: a readable table)")
    if plot:
        p.add_argument("--plot", type=figure_file, metavar="FILE", help="also draw a figure (.png, .pdf, .svg, ...)")
    if plot if force is None else force:
        force_option(p)


def model_option(p, purpose=""):
    p.add_argument(
        "--model",
        metavar="NAME_OR_FILE",
        help=f"helicopter{purpose}: 'lynx' (the reference's 3-DOF longitudinal Lynx), 'lynx-6dof' or 'bo105' (six "
        "degrees of freedom) or a model file of either (default: lynx)",
    )


def task_source(p, required=True, purpose=""):
    """``--mte TASK`` or ``--trace CSV`` (one of them; ``required``), with ``--resample``, ``--seed``
    and ``--model``: the options of every command that analyses a task."""
    source = p.add_mutually_exclusive_group(required=required)
    source.add_argument(
        "--mte", choices=TASKS, help=f"fly this task{purpose} (lateral-reposition, pirouette: --model lynx-6dof)"
    )
    source.add_argument("--trace", metavar="CSV", help=f"trace CSV, missing signal columns at rest{purpose}")
    resample_option(p)
    p.add_argument("--seed", type=nonnegative_int, default=0, help="turbulence seed for --mte (default: 0)")
    model_option(p)
    applies(p, seed=FLOWN, model=FLOWN)


def turbulence_options(p, purpose=""):
    """``--turbulence`` / ``--no-turbulence`` (default None: on for the hover, off for the other tasks)."""
    air = p.add_mutually_exclusive_group()  # both at once is refused, not the last one winning
    air.add_argument(
        "--no-turbulence",
        dest="turbulence",
        action="store_const",
        const="off",
        help=f"still air {purpose}(default for every task but the hover)",
    )
    air.add_argument(
        "--turbulence",
        dest="turbulence",
        action="store_const",
        const="on",
        help=f"Dryden gusts {purpose}(default for the hover)",
    )
    p.set_defaults(turbulence=None)


def resample_option(p):
    p.add_argument(
        "--resample",
        type=positive_float,
        metavar="HZ",
        help="first resample the trace to this rate, Hz (cubic spline), for uneven sample times "
        "(default: the trace's own times, which must be even within 5 %% of the interval)",
    )


def values_option(p):
    """``--values``: the values a sweep or tuning view takes ``--param`` through."""
    p.add_argument(
        "--values",
        type=finite_float,
        nargs="+",
        required=True,
        metavar="VALUE",
        help="values of --param, in the settings file's units",
    )


def test_signal_options(p):
    """``--tests``, ``--amplitude-scale``, ``--test1-surge``, ``--cross-output``: what the OMCT's
    test signals are (the ``omct`` command and ``omct signals``)."""
    p.add_argument(
        "--tests", type=positive_int, nargs="+", metavar="N", help="OMCT test numbers 1-10 (default: all ten)"
    )
    p.add_argument(
        "--amplitude-scale",
        type=positive_float,
        default=1.0,
        metavar="FACTOR",
        help="multiply every input amplitude of the signal table (default: 1)",
    )
    p.add_argument(
        "--test1-surge",
        choices=("gravity", "zero", "inverted"),
        default="gravity",
        help="surge input of tests 1/2: f_x = g sin(theta), 0, -g sin(theta) (default: gravity)",
    )
    p.add_argument(
        "--cross-output",
        choices=("angle", "acceleration"),
        default="angle",
        help="output of tests 7/9: simulator angle (rad per m/s^2) or angular acceleration (default: angle)",
    )
    applies(
        p,
        test1_surge=(lambda args: runs_any(args, (1, 2)), "with test 1 or 2 among --tests (their surge input)"),
        cross_output=(lambda args: runs_any(args, (7, 9)), "with test 7 or 9 among --tests (their output)"),
    )


def point_option(p, flag, rule, what, default=(0.0, 0.0, 0.0)):
    """A point in body axes, ``flag X Y Z`` in m (z down), each coordinate within ``rule``."""
    shown = f" (default: {' '.join(f'{v:g}' for v in default)})" if default is not None else ""
    p.add_argument(
        flag,
        type=_number(float, rule.low, rule.high),
        nargs=3,
        default=default,
        metavar=("X", "Y", "Z"),
        help=f"{what}, body axes, m, z down, each within {rule.low:g} to {rule.high:g} m{shown}",
    )


def omct_options(p):
    washout_options(p)
    test_signal_options(p)
    p.add_argument(
        "--method",
        choices=("analytic", "time", "both"),
        default="both",
        help="analytic (linear + rate-limiter describing function), time (nonlinear MCA), or both (default: both)",
    )
    p.add_argument("--stroke-limit", action="store_true", help="time domain through the stroke-limited hexapod")
    p.add_argument(
        "--settle-time",
        type=nonnegative_float,
        metavar="SECONDS",
        help="time domain: transient discarded before the 10 analysed periods, s (default: 10)",
    )
    output_options(p)
    applies(p, settle_time=TIME_DOMAIN, stroke_limit=TIME_DOMAIN)


def runs_any(args, tests):
    """Whether the OMCT of ``args`` runs any of ``tests`` (no --tests: all ten)."""
    return args.tests is None or any(t in args.tests for t in tests)


def omct_run_options(args):
    return {
        "tests": args.tests,
        "method": args.method,
        "amplitude_scale": args.amplitude_scale,
        "test1_surge": args.test1_surge,
        "cross_output": args.cross_output,
        "stroke_limit": args.stroke_limit,
        "settle_time": args.settle_time,
    }
