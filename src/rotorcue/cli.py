"""Command line: parses arguments and calls the library; nothing else lives here."""
import argparse
import json
import sys

import numpy as np

from .errors import RotorcueError


def _trim(args):
    from .heli.analysis import build_model
    from .heli.trim import trim
    from .tables import format_table
    model = build_model(args.model)
    points = [trim(model, s, args.method).as_dict() for s in args.speed]
    if args.json:
        return json.dumps(points, indent=1)
    return format_table(points, list(points[0]))


def _derivatives(args):
    from .heli.analysis import build_model, derivative_report
    from .tables import format_derivative_report
    model = build_model(args.model, hub_stiffness=args.hub_stiffness)
    reports = [derivative_report(model, s, args.method, args.compare == "padfield") for s in args.speed]
    if args.json:
        return json.dumps(reports, indent=1)
    return "\n\n".join(format_derivative_report(r) for r in reports)


def _plot(args):
    from . import plots
    from .heli.analysis import build_model, derivative_report
    from .heli.linearise import linearise
    from .heli.simulate import cyclic_block_response
    from .heli.trim import analytic_trim, numeric_trim
    if args.figure == "motion-space":
        return _plot_motion_space(args)
    model = build_model(args.model)
    if args.figure == "trim":
        speeds = np.linspace(0, 0.3 * model.params.tip_speed, 16)
        plots.plot_trim([analytic_trim(model, s) for s in speeds], [numeric_trim(model, s) for s in speeds],
                        args.out)
    elif args.figure == "eigenvalues":
        plots.plot_eigenvalues([derivative_report(model, s) for s in np.linspace(0, 60, 13)], args.out)
    elif args.figure == "phugoid":
        point = numeric_trim(model, 0.0)
        plots.plot_cyclic_block(cyclic_block_response(model, point, linearise(model, point)), args.out)
    return f"wrote {args.out}"


def _mca_show(args):
    from .cueing.parameters import load_washout, parse_overrides
    from .cueing.washout import describe_washout
    return describe_washout(load_washout(args.mca, parse_overrides(args.set)))


def _mca_simulate(args):
    from .cueing.hexapod import load_geometry
    from .cueing.motion import TRACE_INPUTS, simulate_motion
    from .cueing.parameters import load_washout, parse_overrides
    from .traces import read_trace, write_trace
    trace = read_trace(args.input, allowed=("t",) + TRACE_INPUTS)
    time = trace.pop("t")
    outputs, stroke = simulate_motion(load_washout(args.mca, parse_overrides(args.set)), load_geometry(),
                                      time, trace, stroke_limit=args.stroke_limit)
    columns = {"t": time, **{k: v for k, v in outputs.items() if np.shape(v) == np.shape(time)}}
    write_trace(args.out, columns)
    return json.dumps({"out": args.out, "rate_limited": bool(outputs["rate_limited"]), "stroke": stroke}, indent=1)


def _plot_motion_space(args):
    from .cueing.hexapod import load_geometry
    from .plots import plot_motion_space
    plot_motion_space(load_geometry(args.geometry), args.out)
    return f"wrote {args.out}"


def build_parser():
    """The ``rotorcue`` argument parser."""
    parser = argparse.ArgumentParser(prog="rotorcue", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)

    def common(p, speeds=True):
        p.add_argument("--model", help="helicopter parameter file (default: packaged Lynx)")
        if speeds:
            p.add_argument("--speed", type=float, nargs="+", default=[0.0], help="airspeed(s) in m/s")
            p.add_argument("--method", choices=("numeric", "analytic"), default="numeric", help="trim method")
            p.add_argument("--json", action="store_true", help="machine-readable output")

    p = sub.add_parser("trim", help="level-flight trim")
    common(p)
    p.set_defaults(run=_trim)

    p = sub.add_parser("derivatives", help="stability and control derivatives, eigenvalues")
    common(p)
    p.add_argument("--hub-stiffness", action="store_true", help="add the hingeless-hub moment")
    p.add_argument("--compare", choices=("padfield",), help="side-by-side with Padfield's Helisim Lynx")
    p.set_defaults(run=_derivatives)

    p = sub.add_parser("plot", help="figures")
    common(p, speeds=False)
    p.add_argument("figure", choices=("trim", "eigenvalues", "phugoid", "motion-space"))
    p.add_argument("--out", required=True, help="PNG file to write")
    p.add_argument("--geometry", help="hexapod geometry file (motion-space; default: SRS)")
    p.set_defaults(run=_plot)

    mca = sub.add_parser("mca", help="the classical washout motion cueing algorithm").add_subparsers(
        dest="mca_command", required=True)
    for name, helptext, run in (("show", "print the interconnection", _mca_show),
                                ("simulate", "run recorded aircraft motion", _mca_simulate)):
        p = mca.add_parser(name, help=helptext)
        p.add_argument("--mca", help="washout settings file, or 'paper' / 'srs_reference' (default: paper)")
        p.add_argument("--set", nargs="*", metavar="KEY=VALUE", help="override settings, e.g. surge.omega_n=0.5")
        p.set_defaults(run=run)
        if name == "simulate":
            p.add_argument("--input", required=True, help="CSV: t, specific_force_x/y/z, roll/pitch/yaw_acceleration")
            p.add_argument("--out", required=True, help="CSV of simulator motion and actuator lengths")
            p.add_argument("--stroke-limit", action="store_true", help="clip actuators to the operational stroke")
    return parser


def main(argv=None):
    """Entry point; returns the exit status (2 for bad input, with a message, no traceback)."""
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        print(args.run(args))
    except RotorcueError as exc:
        print(f"rotorcue {args.command}: error: {exc}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
