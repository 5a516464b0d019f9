"""OMCT commands: omct, sweep, criteria, amplitude."""

import json

from ..cliargs import (
    applies,
    nonnegative_int,
    positive_float,
    positive_int,
)
from ..cueing.parameters import STRUCTURES
from ..mte import TASKS
from . import recorded
from .common import (
    fly_task_of,
    model_option,
    omct_options,
    omct_run_options,
    output_options,
    runs_any,
    save_figure,
    values_option,
    washout_of,
    washout_options,
)


def _omct_table(rows, extra=()):
    from ..omct.run import ROW_COLUMNS
    from ..tables import format_table

    columns = list(extra) + [c for c in ROW_COLUMNS if c != "methods_disagree" or (rows and c in rows[0])]
    return format_table(rows, columns)


def _omct(args):
    from ..omct.curves import omct_curves
    from ..omct.definitions import load_signal_table
    from ..omct.run import run_omct

    washout = washout_of(args)
    table = load_signal_table()
    rows = run_omct(washout, table=table, **omct_run_options(args))
    if args.plot:
        from ..plots import draw_omct, save  # matplotlib only when a figure is asked for

        tests = sorted({r["test"] for r in rows})
        save(
            draw_omct(
                rows,
                omct_curves(washout, table, tests, args.amplitude_scale, args.test1_surge, args.cross_output),
                table.frequencies,
            ),
            args.plot,
        )
    if args.json:
        return json.dumps(rows, indent=1)
    text = _omct_table(rows)
    flagged = [r for r in rows if r.get("methods_disagree") and r["method"] == "time"]
    if flagged:
        text += "\n\nmethods disagree (> 1 % or > 1 deg) at: " + ", ".join(
            f"test {r['test']} {r['omega_rad_s']:g} rad/s" for r in flagged
        )
    return text


def _sweep(args):
    from ..omct.sweep import run_sweep

    washout = washout_of(args)
    options = omct_run_options(args)
    if args.tailored:
        from ..omct.sweep import tailored_options

        options = tailored_options(
            fly_task_of(args, args.tailored, "--tailored"), washout.gravity, args.fit, args.method
        )
    rows = run_sweep(washout, args.param, args.values, dask=args.dask, workers=args.workers, **options)
    save_figure(args, "draw_sweep", rows, args.param)
    if args.json:
        return json.dumps(rows, indent=1)
    if args.tailored:
        from ..tables import format_table

        return format_table(
            rows,
            [
                k
                for k in ("value", "axis", "test", "method", "omega_rad_s", "gain", "phase_deg", "in_stroke")
                if k in rows[0]
            ],
        )
    return _omct_table(rows, extra=["value"])


def _criteria(args):
    from ..omct.criteria import criteria, load_regions
    from ..tables import format_table

    regions = load_regions()
    points = criteria(washout_of(args), method=args.method, regions=regions)
    save_figure(args, "draw_criteria", points, regions)
    if args.json:
        return json.dumps(points, indent=1)
    note = (
        "\n(region boundaries are approximate: see models/sinacori_schroeder.toml)"
        if regions.get("approximate")
        else ""
    )
    return format_table(points, ["test", "method", "axis_kind", "gain", "phase_deg", "fidelity"]) + note


def _amplitude(args):
    from ..omct.amplitude import REFERENCE_READING, amplitude_study
    from ..tables import format_amplitude_report

    washout = washout_of(args)
    structures = [args.structure] if args.structure else STRUCTURES  # both side by side unless one is named
    rows, matches = amplitude_study(washout, args.amplitudes, structures)
    if args.json:
        return json.dumps(
            {"test6_at_1_rad_s": rows, "reference_reading": REFERENCE_READING, "matching_rate_limit": matches}, indent=1
        )
    return format_amplitude_report(rows, matches, REFERENCE_READING)


def add_commands(command):
    """Declare this group's commands (``command(name, help, run[, parent])`` makes one)."""
    p = command("omct", "Objective Motion Cueing Test, analytic and time-domain", _omct)
    omct_options(p)
    recorded.add_subcommands(command, p)

    p = command("sweep", "OMCT sensitivity to one washout setting or the input amplitude", _sweep)
    omct_options(p)
    p.add_argument(
        "--param",
        required=True,
        help="setting to sweep, e.g. surge.omega_n (rad/s), tilt.rate_limit "
        "(deg/s), or 'amplitude' (the amplitude scale)",
    )
    values_option(p)
    p.add_argument(
        "--dask", metavar="ADDRESS", help="Dask scheduler, e.g. tcp://127.0.0.1:8786 (default: local processes)"
    )
    p.add_argument(
        "--workers", type=positive_int, metavar="N", help="local worker processes, >= 1 (default: the CPU count)"
    )
    p.add_argument(
        "--tailored", choices=TASKS, help="sweep the tailored OMCT of this task instead (inputs from its spectra)"
    )
    p.add_argument("--seed", type=nonnegative_int, default=0, help="turbulence seed for --tailored (default: 0)")
    p.add_argument(
        "--fit", choices=("spline", "nearest"), default="spline", help="input fit for --tailored (default: spline)"
    )
    model_option(p, " for --tailored")
    tailored = (lambda args: bool(args.tailored), "with --tailored TASK")
    local = (lambda args: not args.dask, "without --dask (the cluster has its own workers)")
    original = (lambda args: not args.tailored, "without --tailored (its inputs come from the task's spectra)")
    time_domain = (lambda args: not args.tailored and args.method != "analytic", "--method time or both, no --tailored")
    applies(
        p,
        seed=tailored,
        fit=tailored,
        model=tailored,
        tests=original,
        amplitude_scale=original,
        test1_surge=(
            lambda args: not args.tailored and runs_any(args, (1, 2)),
            "test 1 or 2 among --tests, no --tailored",
        ),
        cross_output=(
            lambda args: not args.tailored and runs_any(args, (7, 9)),
            "test 7 or 9 among --tests, no --tailored",
        ),
        workers=local,
        settle_time=time_domain,
        stroke_limit=time_domain,
    )

    p = command("criteria", "Sinacori-Schroeder placement of the direct tests at 1 rad/s", _criteria)
    washout_options(p)
    p.add_argument(
        "--method", choices=("analytic", "time", "both"), default="analytic", help="OMCT method (default: analytic)"
    )
    output_options(p)

    p = command(
        "amplitude",
        "test 6 against input amplitude (tilt rate limiter) in both washout structures, and "
        "the rate limit matching the reference",
        _amplitude,
    )
    washout_options(p)
    p.add_argument(
        "--amplitudes",
        type=positive_float,
        nargs="+",
        default=[0.1, 0.25, 0.5, 1.0, 1.5, 2.0],
        metavar="M_S2",
        help="surge input amplitudes, m/s^2 (default: 0.1 0.25 0.5 1 1.5 2)",
    )
    output_options(p, plot=False)
