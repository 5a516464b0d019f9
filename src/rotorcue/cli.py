"""Command line: parses arguments and calls the library; nothing else lives here."""
import argparse
import json
import sys

import numpy as np

from .cueing.parameters import STRUCTURES
from .errors import RotorcueError


def _washout(args, default=None):
    """The washout of ``--mca``, ``--set`` and ``--structure``."""
    from .cueing.parameters import load_washout, parse_overrides
    return load_washout(args.mca or default, parse_overrides(args.set), structure=args.structure)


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
    from .cueing.washout import describe_washout
    return describe_washout(_washout(args))


def _mca_simulate(args):
    from .cueing.hexapod import load_geometry
    from .cueing.motion import TRACE_INPUTS, simulate_motion
    from .traces import read_trace, write_trace
    trace = read_trace(args.input, allowed=("t",) + TRACE_INPUTS)
    time = trace.pop("t")
    outputs, stroke = simulate_motion(_washout(args), load_geometry(),
                                      time, trace, stroke_limit=args.stroke_limit, pilot_offset=args.pilot_offset)
    columns = {"t": time, **{k: v for k, v in outputs.items() if np.shape(v) == np.shape(time)}}
    write_trace(args.out, columns)
    return json.dumps({"out": args.out, "rate_limited": bool(outputs["rate_limited"]), "stroke": stroke}, indent=1)


def _plot_motion_space(args):
    from .cueing.hexapod import load_geometry
    from .plots import plot_motion_space
    plot_motion_space(load_geometry(args.geometry), args.out)
    return f"wrote {args.out}"


_OMCT_COLUMNS = ["test", "method", "omega_rad_s", "gain", "phase_deg", "gain_unit", "rate_limited",
                 "actuator_min_m", "actuator_max_m", "in_stroke"]


def _omct_options(args):
    return {"tests": args.tests, "method": args.method, "amplitude_scale": args.amplitude_scale,
            "test1_surge": args.test1_surge, "cross_output": args.cross_output, "stroke_limit": args.stroke_limit,
            "settle_time": args.settle_time}


def _omct_table(rows, extra=()):
    from .tables import format_table
    columns = list(extra) + _OMCT_COLUMNS + (["methods_disagree"] if rows and "methods_disagree" in rows[0] else [])
    return format_table(rows, columns)


def _omct(args):
    from .omct.curves import omct_curves
    from .omct.definitions import load_signal_table
    from .omct.run import run_omct
    from .plots import plot_omct
    washout = _washout(args)
    table = load_signal_table()
    rows = run_omct(washout, table=table, **_omct_options(args))
    if args.plot:
        tests = sorted({r["test"] for r in rows})
        plot_omct(rows, omct_curves(washout, table, tests, args.amplitude_scale, args.test1_surge,
                                    args.cross_output), args.plot, table.frequencies)
    if args.json:
        return json.dumps(rows, indent=1)
    text = _omct_table(rows)
    flagged = [r for r in rows if r.get("methods_disagree") and r["method"] == "time"]
    if flagged:
        text += "\n\nmethods disagree (> 1 % or > 1 deg) at: " + ", ".join(
            f"test {r['test']} {r['omega_rad_s']:g} rad/s" for r in flagged)
    return text


def _sweep(args):
    from .omct.sweep import run_sweep
    from .plots import plot_sweep
    washout = _washout(args)
    options = _omct_options(args)
    if args.tailored:
        from .heli.analysis import build_model
        from .mte.tasks import fly_task
        from .omct.tailored_inputs import estimate_inputs
        inputs, _ = estimate_inputs(fly_task(build_model(args.model), args.tailored, seed=args.seed), args.fit)
        options = {"kind": "tailored", "inputs": inputs, "method": args.method}
    rows = run_sweep(washout, args.param, args.values, dask=args.dask, workers=args.workers, **options)
    if args.plot:
        plot_sweep(rows, args.param, args.plot)
    if args.json:
        return json.dumps(rows, indent=1)
    if args.tailored:
        from .tables import format_table
        return format_table(rows, ["value", "axis", "method", "omega_rad_s", "gain", "phase_deg", "in_stroke"])
    return _omct_table(rows, extra=["value"])


def _tune(args):
    from .heli.analysis import build_model
    from .mte.tasks import fly_task
    from .omct.tuning import tuning_view
    from .plots import plot_tuning
    from .traces import read_trace
    trace = read_trace(args.trace) if args.trace else fly_task(build_model(args.model), args.mte, seed=args.seed)
    view = tuning_view(_washout(args), args.param, args.values, args.test, trace)
    if args.plot:
        plot_tuning(view, args.plot)
    summary = [{"value": v, "in_stroke": view["in_stroke"][v], "actuator_min_m": view["actuator_range"][v][0],
                "actuator_max_m": view["actuator_range"][v][1]} for v in view["values"]]
    if args.json:
        return json.dumps({"test": view["test"], "param": view["param"], "settings": summary}, indent=1)
    from .tables import format_table
    return format_table(summary, ["value", "in_stroke", "actuator_min_m", "actuator_max_m"])


def _criteria(args):
    from .omct.criteria import criteria, load_regions
    from .plots import plot_criteria
    from .tables import format_table
    regions = load_regions()
    points = criteria(_washout(args), method=args.method, regions=regions)
    if args.plot:
        plot_criteria(points, regions, args.plot)
    if args.json:
        return json.dumps(points, indent=1)
    note = "\n(region boundaries are approximate: see models/sinacori_schroeder.toml)" if regions.get("approximate") else ""
    return format_table(points, ["test", "method", "axis_kind", "gain", "phase_deg", "fidelity"]) + note


def _amplitude(args):
    from .omct.amplitude import REFERENCE_READING, amplitude_study
    from .tables import format_amplitude_report
    washout = _washout(args)
    structures = [args.structure] if args.structure else STRUCTURES  # both side by side unless one is named
    rows, matches = amplitude_study(washout, args.amplitudes, structures)
    if args.json:
        return json.dumps({"test6_at_1_rad_s": rows, "reference_reading": REFERENCE_READING,
                           "matching_rate_limit": matches}, indent=1)
    return format_amplitude_report(rows, matches, REFERENCE_READING)


def _mte(args):
    from .heli.analysis import build_model
    from .pipeline import DEFAULT_MCA, run_mte
    from .plots import plot_mte
    from .traces import write_trace
    turbulence = None if args.turbulence is None else args.turbulence == "on"
    washout = _washout(args, DEFAULT_MCA)
    summary, trace = run_mte(build_model(args.model), args.task, seed=args.seed, turbulence=turbulence,
                             washout=washout)
    summary["trace"] = args.out
    if args.out:
        write_trace(args.out, trace)
    if args.plot:
        plot_mte(trace, summary, args.plot)
    if args.json:
        return json.dumps(summary, indent=1)
    from .tables import format_mte_summary
    return format_mte_summary(summary)


def _spectrum(args):
    from .mte.spectra import trace_spectra
    from .plots import plot_spectra
    from .traces import read_trace
    spectra = trace_spectra(read_trace(args.trace), window=args.window)
    if args.plot:
        plot_spectra(spectra, args.plot)
    if args.json:
        return json.dumps({name: {"omega_rad_s": o.tolist(), "amplitude": a.tolist(), "phase_deg": p.tolist()}
                           for name, (o, a, p) in spectra.items()})
    lines = []
    for name, (omega, amplitude, _) in spectra.items():
        k = 1 + int(np.argmax(amplitude[1:]))
        lines.append(f"{name}: {len(omega)} bins to {omega[-1]:.1f} rad/s, resolution {omega[1]:.4f} rad/s, "
                     f"mean {amplitude[0]:.4g}, largest {amplitude[k]:.4g} at {omega[k]:.3f} rad/s")
    return "\n".join(lines)


def _tailored_traces(args):
    from .heli.analysis import build_model
    from .mte.tasks import fly_task
    from .traces import read_trace
    if args.trace:
        from pathlib import Path
        paths = []
        for path in map(Path, args.trace):  # a folder stands for its CSV files, in name order
            paths += sorted(path.glob("*.csv")) if path.is_dir() else [path]
        return [read_trace(path) for path in paths]
    model = build_model(args.model)
    return [fly_task(model, args.mte, seed=seed) for seed in args.seed]


def _tailored(args):
    from .omct.tailored_analysis import tailored_omct
    from .plots import plot_tailored
    from .tables import format_table
    washout = _washout(args)
    result = tailored_omct(washout, _tailored_traces(args), fit=args.fit, method=args.method,
                           sections=args.sections, window=args.window, stroke_limit=args.stroke_limit)
    if args.plot:
        plot_tailored(result, args.plot)
    result.pop("direct_curves", None)
    if args.json:
        return json.dumps(result, indent=1)
    parts = [format_table(result["inputs"], ["omega_rad_s", "pitch_acceleration_amp", "surge_amp", "surge_phase_deg",
                                             "heave_amp", "heave_phase_deg", "missing_reason"]),
             format_table(result["frf"], ["axis", "method", "omega_rad_s", "gain", "phase_deg", "in_stroke"])]
    parts += [f"note: {n}" for n in result["notes"]]
    parts.append(f"{len(result['imu'])} input point(s) below twice the reference IMU noise")
    return "\n\n".join(parts)


def _report(args):
    from .reports import build_reports
    written = build_reports(args.names, args.out, quick=args.quick)
    return "\n".join(f"wrote {path}" for path in written)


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

    def washout_options(p, default="paper"):
        p.add_argument("--mca", help=f"washout settings file, or 'paper' / 'srs_reference' (default: {default})")
        p.add_argument("--set", nargs="*", action="extend", metavar="KEY=VALUE",
                       help="override settings, e.g. surge.omega_n=0.5 (repeatable)")
        p.add_argument("--structure", choices=STRUCTURES,
                       help="washout wiring: reid-nahon rotates the specific force with the whole simulator "
                            "attitude, uncompensated with the rotational channel's only (default: the file's)")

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

    def omct_options(p):
        washout_options(p)
        p.add_argument("--tests", type=int, nargs="+", help="OMCT test numbers (default: all ten)")
        p.add_argument("--method", choices=("analytic", "time", "both"), default="both")
        p.add_argument("--amplitude-scale", type=float, default=1.0, help="multiply every input amplitude")
        p.add_argument("--test1-surge", choices=("gravity", "zero", "inverted"), default="gravity",
                       help="surge input of tests 1/2: f_x = g sin(theta), 0, -g sin(theta)")
        p.add_argument("--cross-output", choices=("angle", "acceleration"), default="angle",
                       help="output of tests 7/9")
        p.add_argument("--stroke-limit", action="store_true", help="time domain through the stroke-limited hexapod")
        p.add_argument("--settle-time", type=float, metavar="SECONDS",
                       help="time domain: transient discarded before the 10 analysed periods, s (default: 10)")
        p.add_argument("--json", action="store_true")
        p.add_argument("--plot", help="PNG Bode figure")

    p = sub.add_parser("omct", help="Objective Motion Cueing Test, analytic and time-domain")
    omct_options(p)
    p.set_defaults(run=_omct)

    p = sub.add_parser("sweep", help="OMCT sensitivity to one MCA setting or the input amplitude")
    omct_options(p)
    p.add_argument("--param", required=True, help="e.g. surge.omega_n, pitch.omega_n, tilt.rate_limit, amplitude")
    p.add_argument("--values", type=float, nargs="+", required=True)
    p.add_argument("--dask", metavar="ADDRESS", help="Dask scheduler address (default: local processes)")
    p.add_argument("--workers", type=int, help="local worker processes (default: CPU count)")
    p.add_argument("--tailored", choices=("hover", "takeoff-abort"),
                   help="sweep the tailored OMCT of this task instead (inputs from its spectra)")
    p.add_argument("--seed", type=int, default=0, help="turbulence seed for --tailored")
    p.add_argument("--fit", choices=("spline", "nearest"), default="spline", help="input fit for --tailored")
    p.add_argument("--model", help="helicopter parameter file for --tailored")
    p.set_defaults(run=_sweep)

    p = sub.add_parser("tune", help="tuning view: a test per setting, the task's dominant frequencies, "
                                    "settings that leave the stroke dotted")
    source = p.add_mutually_exclusive_group(required=True)
    source.add_argument("--mte", choices=("hover", "takeoff-abort"))
    source.add_argument("--trace", help="trace CSV")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--model")
    p.add_argument("--param", required=True)
    p.add_argument("--values", type=float, nargs="+", required=True)
    p.add_argument("--test", type=int, default=6)
    washout_options(p)
    p.add_argument("--json", action="store_true")
    p.add_argument("--plot", help="PNG figure")
    p.set_defaults(run=_tune)

    p = sub.add_parser("criteria", help="Sinacori-Schroeder placement of the direct tests at 1 rad/s")
    washout_options(p)
    p.add_argument("--method", choices=("analytic", "time", "both"), default="analytic")
    p.add_argument("--json", action="store_true")
    p.add_argument("--plot", help="PNG figure")
    p.set_defaults(run=_criteria)

    p = sub.add_parser("amplitude", help="test 6 against input amplitude (tilt rate limiter), and the "
                                         "rate limit matching the reference")
    washout_options(p)
    p.add_argument("--amplitudes", type=float, nargs="+", default=[0.1, 0.25, 0.5, 1.0, 1.5, 2.0])
    p.add_argument("--json", action="store_true")
    p.set_defaults(run=_amplitude)

    p = sub.add_parser("mte", help="fly a mission task element, score it (ADS-33), cue it")
    p.add_argument("task", choices=("takeoff-abort", "hover"))
    p.add_argument("--model", help="helicopter parameter file (default: packaged Lynx)")
    p.add_argument("--seed", type=int, default=0, help="turbulence seed")
    p.add_argument("--no-turbulence", dest="turbulence", action="store_const", const="off",
                   help="still air (default for take-off & abort)")
    p.add_argument("--turbulence", dest="turbulence", action="store_const", const="on",
                   help="Dryden gusts (default for hover)")
    washout_options(p, "srs_reference")
    p.add_argument("--out", help="write the trace CSV")
    p.add_argument("--json", action="store_true")
    p.add_argument("--plot", help="PNG figure")
    p.set_defaults(run=_mte, turbulence=None)

    p = sub.add_parser("spectrum", help="amplitude and phase spectra of a trace CSV")
    p.add_argument("trace")
    p.add_argument("--window", help="window name (default none, as the reference), e.g. hann")
    p.add_argument("--json", action="store_true")
    p.add_argument("--plot", help="PNG figure")
    p.set_defaults(run=_spectrum)

    p = sub.add_parser("tailored", help="tailored OMCT from helicopter spectra (MTE runs or recorded traces)")
    source = p.add_mutually_exclusive_group(required=True)
    source.add_argument("--mte", choices=("hover", "takeoff-abort"), help="fly this task (one run per --seed)")
    source.add_argument("--trace", nargs="+", help="trace CSV file(s) or folder(s) of them")
    p.add_argument("--seed", type=int, nargs="+", default=[0], help="turbulence seed(s) for --mte")
    p.add_argument("--model", help="helicopter parameter file (default: packaged Lynx)")
    p.add_argument("--fit", choices=("spline", "nearest", "direct"), default="spline")
    p.add_argument("--sections", type=int, default=100, help="spline sections on 0.1-15.8 rad/s")
    p.add_argument("--window", help="FFT window (default none, as the reference)")
    washout_options(p)
    p.add_argument("--method", choices=("analytic", "time", "both"), default="both")
    p.add_argument("--json", action="store_true")
    p.add_argument("--stroke-limit", action="store_true", help="time domain through the stroke-limited hexapod")
    p.add_argument("--plot", help="PNG: tailored vs original OMCT per axis")
    p.set_defaults(run=_tailored)

    p = sub.add_parser("report", help="regenerate the analyses of the reference as markdown/HTML reports")
    p.add_argument("names", nargs="*", default=["all"], help="report names or 'all'")
    p.add_argument("--out", default="reports", help="output folder (default: reports/)")
    p.add_argument("--quick", action="store_true", help="fewer points: a smoke run")
    p.set_defaults(run=_report)

    mca = sub.add_parser("mca", help="the classical washout motion cueing algorithm").add_subparsers(
        dest="mca_command", required=True)
    for name, helptext, run in (("show", "print the interconnection", _mca_show),
                                ("simulate", "run recorded aircraft motion", _mca_simulate)):
        p = mca.add_parser(name, help=helptext)
        washout_options(p)
        p.set_defaults(run=run)
        if name == "simulate":
            p.add_argument("--input", required=True, help="CSV: t, specific_force_x/y/z, roll/pitch/yaw_acceleration")
            p.add_argument("--out", required=True, help="CSV of simulator motion and actuator lengths")
            p.add_argument("--stroke-limit", action="store_true", help="clip actuators to the operational stroke")
            p.add_argument("--pilot-offset", type=float, nargs=3, default=(0.0, 0.0, 0.0), metavar=("X", "Y", "Z"),
                           help="pilot eye from the upper-gimbal centroid, body axes, m (z down)")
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
    except BrokenPipeError:  # output piped into e.g. `head`: stop quietly
        sys.stderr.close()
        return 0
    except OSError as exc:  # an output file or folder that cannot be written
        print(f"rotorcue {args.command}: error: {exc.strerror or exc}: {exc.filename!r}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
