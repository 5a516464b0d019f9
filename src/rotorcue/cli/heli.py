"""Helicopter commands: trim, derivatives, plot."""

import json

import numpy as np

from ..cliargs import (
    applies,
    figure_file,
    finite_float,
)
from .common import model_of, model_option, output_options, wrote


def _trim(args):
    from ..tables import format_table

    model = model_of(args)
    points = [
        model.trim(s, climb_rate=args.climb_rate, sideslip=np.radians(args.sideslip), method=args.method).as_dict()
        for s in args.speed
    ]
    if args.json:
        return json.dumps(points, indent=1)
    return format_table(points, list(points[0]))


def _derivatives(args):
    model = model_of(args)
    reports = [model.derivative_report(s, args.compare == "padfield", method=args.method) for s in args.speed]
    if args.json:
        return json.dumps(reports, indent=1)
    return "\n\n".join(model.format_derivatives(r) for r in reports)


def _fit(args):
    from ..tables import format_table

    rows = model_of(args).refit(args.at_kt)
    if args.json:
        return json.dumps(rows, indent=1)
    return format_table(rows, ["parameter", "file", "fitted", "derivative", "target", "speed_kt"])


def _plot(args):
    from .. import plots

    if args.figure == "motion-space":
        return _plot_motion_space(args)
    model = model_of(args)
    model.check_figure(args.figure)
    plots.save(getattr(plots, model.figures[args.figure])(*model.figure_reports(args.figure)), args.out)
    return wrote(args, [args.out])


def _plot_motion_space(args):
    from ..cueing.hexapod import load_geometry
    from ..plots import draw_motion_space, save

    save(draw_motion_space(load_geometry(args.geometry)), args.out)
    return wrote(args, [args.out])


def _speeds(p):
    model_option(p)
    p.add_argument(
        "--speed",
        type=finite_float,
        nargs="+",
        default=[0.0],
        metavar="M_S",
        help="airspeed(s), m/s, 0 to mu = 0.3 (68.4 m/s for the Lynx) (default: 0)",
    )
    p.add_argument(
        "--method",
        choices=("numeric", "analytic"),
        default="numeric",
        help="trim: exact Newton (numeric) or the reference's eq. 3-11..3-17 (default: numeric)",
    )
    output_options(p, plot=False)


def add_commands(command):
    """Declare this group's commands (``command(name, help, run[, parent])`` makes one)."""
    p = command("trim", "level-flight trim: controls, attitude, flapping, inflow, thrust", _trim)
    _speeds(p)
    p.add_argument(
        "--climb-rate",
        type=finite_float,
        default=0.0,
        metavar="M_S",
        help="6-DOF: climb rate, m/s, up positive, at most the speed (default: 0, level)",
    )
    p.add_argument(
        "--sideslip",
        type=finite_float,
        default=0.0,
        metavar="DEG",
        help="6-DOF: velocity to the right of the heading, deg, within +/-90 (default: 0)",
    )

    p = command(
        "derivatives",
        "stability and control derivatives (Padfield's normalisation), eigenvalues, named modes",
        _derivatives,
    )
    _speeds(p)
    p.add_argument(
        "--hub-stiffness",
        action="store_true",
        help="add the hingeless-hub moment (default: off, the reference's spring-less hinge)",
    )
    p.add_argument(
        "--compare",
        choices=("padfield",),
        help="side by side with Padfield's Helisim matrices of the model's aircraft (its file's reference_data)",
    )

    p = command(
        "fit",
        "rerun the fit of the values a 6-DOF model file says are fitted, each to the one derivative of "
        "its comparison data it governs",
        _fit,
    )
    model_option(p)
    p.add_argument(
        "--at-kt",
        type=finite_float,
        metavar="KT",
        help="the speed to fit at, kt, one the comparison data tabulate (default: 100, the file's)",
    )
    output_options(p, plot=False)

    p = command("plot", "helicopter and hexapod figures", _plot)
    model_option(p)
    p.add_argument(
        "figure",
        choices=("trim", "eigenvalues", "phugoid", "motion-space", "padfield"),
        help="trim vs mu (Fig. 3-7), eigenvalues (3-DOF 0-60 m/s; 6-DOF 0-140 kt with Padfield's), "
        "phugoid block response, hexapod motion space, padfield (6-DOF principal derivatives "
        "against Padfield's, 0-140 kt)",
    )
    p.add_argument("--out", required=True, type=figure_file, metavar="FILE", help="figure file (.png, .pdf, .svg, ...)")
    p.add_argument(
        "--geometry",
        metavar="FILE",
        help="hexapod geometry file for motion-space (default: the SRS, models/srs_geometry.toml)",
    )
    output_options(p, plot=False, force=True)
    applies(
        p,
        geometry=(lambda args: args.figure == "motion-space", "with the motion-space figure"),
        model=(lambda args: args.figure != "motion-space", "with a helicopter figure (motion-space is the hexapod's)"),
    )
