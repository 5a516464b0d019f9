"""rotorcue: how faithfully does a flight simulator's motion system cue helicopter motion?

Model the Lynx helicopter (trim, derivatives against Padfield), fly ADS-33 tasks, cue them
through a classical washout on the SIMONA hexapod, and measure the cueing with the Objective
Motion Cueing Test (ICAO 9625), analytic and time-domain, original and tailored to the
helicopter's own spectra. Every command prints a readable table; --json gives the same numbers
for machines. Bad input: one line naming the option, its value and the valid range, exit 2.
"""

import argparse
import json
import os
import sys

import numpy as np

from .cliargs import (
    Parser,
    _number,
    check_outputs,
    check_unique,
    csv_file,
    figure_file,
    finite_float,
    fraction_below_one,
    nonnegative_float,
    nonnegative_int,
    output_file,
    positive_float,
    positive_int,
    version_line,
)
from .cueing.parameters import STRUCTURES
from .errors import RotorcueError
from .mte import TASKS
from .outputs import command_outputs


def _washout(args, default=None):
    """The washout of ``--mca``, ``--set`` and ``--structure``."""
    from .cueing.parameters import load_washout, parse_overrides

    if args.mca is not None and not args.mca.strip():
        raise RotorcueError("--mca = '' is empty; valid: 'paper', 'srs_reference' or a settings file")
    return load_washout(
        args.mca if args.mca is not None else default, parse_overrides(args.set), structure=args.structure
    )


def _rest(washout):
    """Values of the 3-DOF task's signals at rest: a trace column left out is these."""
    return {"specific_force_x": 0.0, "specific_force_z": -washout.gravity, "pitch_acceleration": 0.0}


def _model(args):
    """The model of ``--model`` (and ``--hub-stiffness`` where the command has it)."""
    from .heli.helicopter import helicopter

    return helicopter(args.model, hub_stiffness=getattr(args, "hub_stiffness", False))


def _trim(args):
    from .tables import format_table

    model = _model(args)
    points = [
        model.trim(s, climb_rate=args.climb_rate, sideslip=np.radians(args.sideslip), method=args.method).as_dict()
        for s in args.speed
    ]
    if args.json:
        return json.dumps(points, indent=1)
    return format_table(points, list(points[0]))


def _derivatives(args):
    model = _model(args)
    reports = [model.derivative_report(s, args.compare == "padfield", method=args.method) for s in args.speed]
    if args.json:
        return json.dumps(reports, indent=1)
    return "\n\n".join(model.format_derivatives(r) for r in reports)


def _plot(args):
    from . import plots

    if args.figure == "motion-space":
        return _plot_motion_space(args)
    model = _model(args)
    model.check_figure(args.figure)
    plots.save(getattr(plots, model.figures[args.figure])(*model.figure_reports(args.figure)), args.out)
    return _wrote(args, [args.out])


def _wrote(args, paths):
    """What a figure- or file-only command prints: the files, as a table or JSON."""
    if args.json:
        return json.dumps({"wrote": [str(p) for p in paths]}, indent=1)
    return "\n".join(f"wrote {p}" for p in paths)


def _mca_show(args):
    from .cueing.washout import describe_washout, washout_description

    washout = _washout(args)
    return json.dumps(washout_description(washout), indent=1) if args.json else describe_washout(washout)


def _read_trace(args, path, defaults=None, **options):
    """A trace file, resampled to ``--resample`` Hz when given (stated in ``args.notes``); missing
    columns of ``defaults`` take their constant rest value."""
    from .traces import read_trace, resample_trace, with_defaults

    trace = read_trace(path, **options)
    if defaults:
        trace = with_defaults(trace, defaults)
    if getattr(args, "resample", None):
        trace = resample_trace(trace, args.resample)
        args.notes.append(f"{path}: resampled to {args.resample:g} Hz ({len(trace['t'])} samples, cubic spline)")
    return trace


def _mca_simulate(args):
    from .cueing.hexapod import load_geometry
    from .cueing.motion import simulate_motion
    from .tables import format_table
    from .traces import write_trace
    from .vocabulary import WASHOUT_INPUTS

    trace = _read_trace(args, args.input, allowed=("t",) + WASHOUT_INPUTS)
    time = trace.pop("t")
    outputs, stroke = simulate_motion(
        _washout(args), load_geometry(), time, trace, stroke_limit=args.stroke_limit, pilot_offset=args.pilot_offset
    )
    columns = {"t": time, **{k: v for k, v in outputs.items() if np.shape(v) == np.shape(time)}}
    write_trace(args.out, columns)
    result = {
        "out": args.out,
        "samples": int(len(time)),
        "rate_limited": bool(outputs["rate_limited"]),
        "stroke": stroke,
        "notes": args.notes,
    }
    if args.json:
        return json.dumps(result, indent=1)
    summary = [
        {
            "out": args.out,
            "samples": len(time),
            "rate_limited": result["rate_limited"],
            **{k: v for k, v in stroke.items() if not isinstance(v, (list, dict))},
        }
    ]
    return "\n".join([format_table(summary, list(summary[0]))] + [f"note: {n}" for n in args.notes])


def _plot_motion_space(args):
    from .cueing.hexapod import load_geometry
    from .plots import draw_motion_space, save

    save(draw_motion_space(load_geometry(args.geometry)), args.out)
    return _wrote(args, [args.out])


_OMCT_COLUMNS = [
    "test",
    "method",
    "omega_rad_s",
    "gain",
    "phase_deg",
    "gain_unit",
    "rate_limited",
    "actuator_min_m",
    "actuator_max_m",
    "in_stroke",
]


def _omct_table(rows, extra=()):
    from .tables import format_table

    columns = list(extra) + _OMCT_COLUMNS + (["methods_disagree"] if rows and "methods_disagree" in rows[0] else [])
    return format_table(rows, columns)


def _omct(args):
    from .omct.curves import omct_curves
    from .omct.definitions import load_signal_table
    from .omct.run import run_omct
    from .plots import draw_omct, save

    washout = _washout(args)
    table = load_signal_table()
    rows = run_omct(washout, table=table, **_options(args))
    if args.plot:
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
    from .omct.sweep import run_sweep
    from .plots import draw_sweep, save

    washout = _washout(args)
    options = _options(args)
    if args.tailored:
        from .omct.sweep import tailored_options

        options = tailored_options(_fly(args, args.tailored, "--tailored"), washout.gravity, args.fit, args.method)
    rows = run_sweep(washout, args.param, args.values, dask=args.dask, workers=args.workers, **options)
    if args.plot:
        save(draw_sweep(rows, args.param), args.plot)
    if args.json:
        return json.dumps(rows, indent=1)
    if args.tailored:
        from .tables import format_table

        return format_table(
            rows,
            [
                k
                for k in ("value", "axis", "test", "method", "omega_rad_s", "gain", "phase_deg", "in_stroke")
                if k in rows[0]
            ],
        )
    return _omct_table(rows, extra=["value"])


def _fly(args, task, argument="--mte", seed=None):
    """The task of ``--mte`` (or ``argument``) flown by the model of ``--model``, not cued."""
    from .mte.flight import check_task, fly

    model = _model(args)
    check_task(model, task, argument)
    return fly(
        model,
        task,
        seed=args.seed if seed is None else seed,
        turbulence=None if getattr(args, "turbulence", None) is None else args.turbulence == "on",
    )


def _tune(args):
    from .omct.tuning import tuning_view
    from .plots import draw_tuning, save

    washout = _washout(args)
    trace = _read_trace(args, args.trace, _rest(washout)) if args.trace else _fly(args, args.mte)
    view = tuning_view(washout, args.param, args.values, args.test, trace)
    if args.plot:
        save(draw_tuning(view), args.plot)
    summary = [
        {
            "value": v,
            "in_stroke": view["in_stroke"][v],
            "actuator_min_m": view["actuator_range"][v][0],
            "actuator_max_m": view["actuator_range"][v][1],
        }
        for v in view["values"]
    ]
    if args.json:
        return json.dumps({"test": view["test"], "param": view["param"], "settings": summary}, indent=1)
    from .tables import format_table

    return format_table(summary, ["value", "in_stroke", "actuator_min_m", "actuator_max_m"])


def _optimise(args):
    import datetime

    from .cueing.parameters import washout_toml
    from .omct.optimise import optimise, parse_bounds
    from .outputs import atomic_path
    from .progress import ProgressBar

    washout = _washout(args, default="srs_reference")
    bounds = parse_bounds(washout, args.param)  # before flying: bad bounds cost nothing
    if args.trace:
        trace, task = _read_trace(args, args.trace, _rest(washout)), f"trace {args.trace}"
    else:
        trace, task = _fly(args, args.mte), f"task {args.mte} seed {args.seed} ({args.model or 'lynx'})"
    with ProgressBar(args.maxiter, "optimise") as bar:
        result = optimise(
            washout,
            trace,
            bounds,
            stroke_margin=args.stroke_margin,
            seed=args.search_seed,
            maxiter=args.maxiter,
            popsize=args.popsize,
            progress=lambda done, total: bar.update(),
        )
    if args.pareto:
        from .plots import draw_pareto, save

        save(draw_pareto(result), args.pareto)
    if args.save:
        date = datetime.date.today().isoformat()
        line = (
            f"rotorcue optimise {date}: {task}, fidelity objective {result.best['objective']:.4g} "
            f"(baseline {result.baseline['objective']:.4g}), stroke margin {args.stroke_margin:g}"
        )
        text = washout_toml(
            result.best_washout,
            {k: line for k in bounds},
            f"unchanged from --mca {args.mca or 'srs_reference'} (see that file for its source)",
            f"Washout settings found by rotorcue optimise on {date} ({task}).\nSearched: {', '.join(args.param)}.",
        )
        with atomic_path(args.save) as temporary:
            temporary.write_text(text)
    payload = {
        "baseline": result.baseline,
        "best": result.best,
        "evaluations": result.evaluations,
        "seconds": result.seconds,
        "pareto": result.front,
    }
    if args.json:
        return json.dumps(payload, indent=1)
    from .tables import columns_of, format_table

    rows = [
        {"setting": name, **{k: v for k, v in getattr(result, name).items() if not isinstance(v, (dict, list))}}
        for name in ("baseline", "best")
    ]
    columns = columns_of(rows)
    settings = [
        {"parameter": k, "baseline": result.baseline["settings"][k], "best": result.best["settings"][k]} for k in bounds
    ]
    return (
        format_table(rows, columns)
        + "\n\n"
        + format_table(settings, ["parameter", "baseline", "best"])
        + f"\n\n{result.evaluations} evaluations in {result.seconds:.1f} s"
    )


def _explore(args):
    from pathlib import Path

    try:
        from .explore.app import serve
    except ImportError:
        raise RotorcueError("explore needs the optional dependency: pip install 'rotorcue[explore]'") from None
    from .explore.state import Explorer

    if not args.host.strip():
        raise RotorcueError("--host = '' is empty; valid: an address to listen on, e.g. 127.0.0.1")
    save_dir = Path(args.save_dir)
    if not args.save_dir.strip() or not save_dir.is_dir():
        raise RotorcueError(f"--save-dir = {args.save_dir!r} is not a folder; valid: an existing folder")
    washout = _washout(args, default="srs_reference")
    if args.trace:
        trace, task = _read_trace(args, args.trace, _rest(washout)), f"trace {Path(args.trace).name}"
    elif args.mte:
        trace, task = _fly(args, args.mte), f"{args.mte} task (seed {args.seed}, {args.model or 'lynx'})"
    else:
        trace, task = None, None
    source = f"--mca {args.mca or 'srs_reference'} (see that file for its source)"

    def make():
        return Explorer(washout, trace, task, save_dir, source)

    make()  # fail here, not in the browser, if the setting or the trace cannot be explored
    serve(
        make, host=args.host, port=args.port, show_address=lambda url: print(f"rotorcue explorer at {url}", flush=True)
    )
    return "explorer stopped"


def _criteria(args):
    from .omct.criteria import criteria, load_regions
    from .plots import draw_criteria, save
    from .tables import format_table

    regions = load_regions()
    points = criteria(_washout(args), method=args.method, regions=regions)
    if args.plot:
        save(draw_criteria(points, regions), args.plot)
    if args.json:
        return json.dumps(points, indent=1)
    note = (
        "\n(region boundaries are approximate: see models/sinacori_schroeder.toml)"
        if regions.get("approximate")
        else ""
    )
    return format_table(points, ["test", "method", "axis_kind", "gain", "phase_deg", "fidelity"]) + note


def _amplitude(args):
    from .omct.amplitude import REFERENCE_READING, amplitude_study
    from .tables import format_amplitude_report

    washout = _washout(args)
    structures = [args.structure] if args.structure else STRUCTURES  # both side by side unless one is named
    rows, matches = amplitude_study(washout, args.amplitudes, structures)
    if args.json:
        return json.dumps(
            {"test6_at_1_rad_s": rows, "reference_reading": REFERENCE_READING, "matching_rate_limit": matches}, indent=1
        )
    return format_amplitude_report(rows, matches, REFERENCE_READING)


def _mte(args):
    from . import plots
    from .mte.flight import flight_of
    from .pipeline import DEFAULT_MCA, fly_and_cue
    from .tables import format_mte_summary
    from .traces import write_trace

    model = _model(args)
    from .mte.flight import check_task

    check_task(model, args.task)
    turbulence = None if args.turbulence is None else args.turbulence == "on"
    trace = fly_and_cue(model, args.task, seed=args.seed, turbulence=turbulence, washout=_washout(args, DEFAULT_MCA))
    summary = {**trace.summary, "trace": args.out}
    if args.out:
        write_trace(args.out, trace)
    if args.plot:
        plots.save(getattr(plots, flight_of(model).plot)(trace, summary), args.plot)
    if args.json:
        return json.dumps(summary, indent=1)
    return format_mte_summary(summary)


def _spectrum(args):
    from .mte.spectra import trace_spectra
    from .plots import draw_spectra, save

    spectra = trace_spectra(_read_trace(args, args.trace), window=args.window)
    if args.plot:
        save(draw_spectra(spectra), args.plot)
    if args.json:
        return json.dumps(
            {
                name: {"omega_rad_s": o.tolist(), "amplitude": a.tolist(), "phase_deg": p.tolist()}
                for name, (o, a, p) in spectra.items()
            }
        )
    lines = []
    for name, (omega, amplitude, phase) in spectra.items():
        k = 1 + int(np.argmax(amplitude[1:]))
        mean = amplitude[0] * np.cos(np.radians(phase[0]))  # the 0 rad/s bin keeps the mean's sign in its phase
        lines.append(
            f"{name}: {len(omega)} bins to {omega[-1]:.1f} rad/s, resolution {omega[1]:.4f} rad/s, "
            f"mean {mean:.4g}, largest {amplitude[k]:.4g} at {omega[k]:.3f} rad/s"
        )
    return "\n".join(lines + [f"note: {n}" for n in args.notes])


def _tailored_traces(args):
    if args.trace:
        from pathlib import Path

        if args.turbulence is not None:
            raise RotorcueError(
                f"--{'no-' if args.turbulence == 'off' else ''}turbulence flies --mte tasks; a recorded "
                "--trace has its own air (valid: --mte TASK with it)"
            )
        paths = []
        for path in map(Path, args.trace):  # a folder stands for its CSV files, in name order
            found = sorted(path.glob("*.csv")) if path.is_dir() else [path]
            if not found:
                raise RotorcueError(
                    f"--trace {str(path)!r} is a folder with no .csv file; valid: trace CSV files "
                    "or folders holding them"
                )
            paths += found
        return [_read_trace(args, path, _rest(_washout(args))) for path in paths]
    turbulence = (args.mte == "hover") if args.turbulence is None else args.turbulence == "on"
    if len(args.seed) > 1 and not turbulence:
        args.notes.append(
            f"{args.mte} flies in still air (add --turbulence): its {len(args.seed)} seeds give identical runs"
        )
    return [_fly(args, args.mte, seed=seed) for seed in args.seed]


def _tailored(args):
    """The tailored OMCT of the traces: three-axis for the reference's longitudinal traces, the
    six-axis one for a trace that moves roll, yaw or sway (the same estimator and measurement,
    restricted); every table is built from the result's own fields."""
    from . import plots
    from .omct.tailored_analysis import tailored_omct
    from .omct.tailored_six import FITS, is_six_axis, tailored_six_omct
    from .tables import format_tailored

    washout = _washout(args)
    traces = _tailored_traces(args)
    if any(is_six_axis(t, washout.gravity) for t in traces):
        if args.fit not in FITS:
            raise RotorcueError(f"--fit = {args.fit!r} for a six-axis trace; valid: {' | '.join(FITS)}")
        result = tailored_six_omct(
            washout,
            traces,
            fit=args.fit,
            method=args.method,
            sections=args.sections,
            window=args.window,
            stroke_limit=args.stroke_limit,
        )
        result["notes"] += ["six-axis trace (roll, yaw or sway moves): every axis at its own spectrum"]
        if args.plot:
            rows = result.get("mean", {}).get("frf") or result["frf"]
            plots.save(
                plots.draw_bode_rows([r for r in rows if r["test"] is None and r.get("run", 0) == 0], "axis"), args.plot
            )
    else:
        result = tailored_omct(
            washout,
            traces,
            fit=args.fit,
            method=args.method,
            sections=args.sections,
            window=args.window,
            stroke_limit=args.stroke_limit,
        )
        if args.plot:
            plots.save(plots.draw_tailored(result), args.plot)
        result.pop("direct_curves", None)
    result["notes"] += args.notes
    if args.json:
        return json.dumps(result, indent=1)
    return format_tailored(result)


def _report(args):
    from .reports import build_reports

    return _wrote(args, build_reports(args.names, args.out, quick=args.quick, force=args.force))


_LIST_OPTIONS = ("speed", "tests", "values", "seed", "amplitudes", "trace", "names", "set")
_OUTPUT_OPTIONS = ("out", "plot", "pareto", "save")


def _washout_options(p, default="paper"):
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


def _output_options(p, plot=True):
    p.add_argument("--json", action="store_true", help="machine-readable output (default: a readable table)")
    if plot:
        p.add_argument("--plot", type=figure_file, metavar="FILE", help="also draw a figure (.png, .pdf, .svg, ...)")


def _model_option(p, purpose=""):
    p.add_argument(
        "--model",
        metavar="NAME_OR_FILE",
        help=f"helicopter{purpose}: 'lynx' (the reference's 3-DOF longitudinal Lynx), 'lynx-6dof' (six "
        "degrees of freedom) or a model file of either (default: lynx)",
    )


def _task_source(p, required=True, purpose=""):
    """``--mte TASK`` or ``--trace CSV`` (one of them; ``required``), with ``--resample``, ``--seed``
    and ``--model``: the options of every command that analyses a task."""
    source = p.add_mutually_exclusive_group(required=required)
    source.add_argument(
        "--mte", choices=TASKS, help=f"fly this task{purpose} (lateral-reposition, pirouette: --model lynx-6dof)"
    )
    source.add_argument("--trace", metavar="CSV", help=f"trace CSV, missing signal columns at rest{purpose}")
    _resample_option(p)
    p.add_argument("--seed", type=nonnegative_int, default=0, help="turbulence seed for --mte (default: 0)")
    _model_option(p)


def _turbulence_options(p, purpose=""):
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


def _resample_option(p):
    p.add_argument(
        "--resample",
        type=positive_float,
        metavar="HZ",
        help="first resample the trace to this rate, Hz (cubic spline), for uneven sample times "
        "(default: the trace's own times, which must be even within 5 %% of the interval)",
    )


def _omct_options(p):
    _washout_options(p)
    p.add_argument(
        "--tests", type=positive_int, nargs="+", metavar="N", help="OMCT test numbers 1-10 (default: all ten)"
    )
    p.add_argument(
        "--method",
        choices=("analytic", "time", "both"),
        default="both",
        help="analytic (linear + rate-limiter describing function), time (nonlinear MCA), or both (default: both)",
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
    p.add_argument("--stroke-limit", action="store_true", help="time domain through the stroke-limited hexapod")
    p.add_argument(
        "--settle-time",
        type=nonnegative_float,
        metavar="SECONDS",
        help="time domain: transient discarded before the 10 analysed periods, s (default: 10)",
    )
    _output_options(p)


def _options(args):
    return {
        "tests": args.tests,
        "method": args.method,
        "amplitude_scale": args.amplitude_scale,
        "test1_surge": args.test1_surge,
        "cross_output": args.cross_output,
        "stroke_limit": args.stroke_limit,
        "settle_time": args.settle_time,
    }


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

    def speeds(p):
        _model_option(p)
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
        _output_options(p, plot=False)

    p = command("trim", "level-flight trim: controls, attitude, flapping, inflow, thrust", _trim)
    speeds(p)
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
    speeds(p)
    p.add_argument(
        "--hub-stiffness",
        action="store_true",
        help="add the hingeless-hub moment (default: off, the reference's spring-less hinge)",
    )
    p.add_argument("--compare", choices=("padfield",), help="side by side with Padfield's Helisim Lynx")

    p = command("plot", "helicopter and hexapod figures", _plot)
    _model_option(p)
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
    _output_options(p, plot=False)

    p = command("omct", "Objective Motion Cueing Test, analytic and time-domain", _omct)
    _omct_options(p)

    p = command("sweep", "OMCT sensitivity to one washout setting or the input amplitude", _sweep)
    _omct_options(p)
    p.add_argument(
        "--param",
        required=True,
        help="setting to sweep, e.g. surge.omega_n (rad/s), tilt.rate_limit "
        "(deg/s), or 'amplitude' (the amplitude scale)",
    )
    p.add_argument(
        "--values",
        type=finite_float,
        nargs="+",
        required=True,
        metavar="VALUE",
        help="values of --param, in the settings file's units",
    )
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
    _model_option(p, " for --tailored")

    p = command(
        "tune",
        "tuning view: a test per setting, the task's dominant frequencies, settings that leave the stroke dotted",
        _tune,
    )
    _task_source(p)
    p.add_argument("--param", required=True, help="setting to sweep, e.g. surge.omega_n")
    p.add_argument(
        "--values",
        type=finite_float,
        nargs="+",
        required=True,
        metavar="VALUE",
        help="values of --param, in the settings file's units",
    )
    p.add_argument(
        "--test",
        type=positive_int,
        default=6,
        help="OMCT test driven by pitch, surge or heave (1, 2, 6, 7, 10; default: 6)",
    )
    _washout_options(p)
    _output_options(p)

    p = command(
        "optimise",
        "washout settings that cue a task best inside the hexapod stroke (differential "
        "evolution on the analytic prediction, then checked in the time domain)",
        _optimise,
    )
    _task_source(p)
    p.add_argument(
        "--param",
        action="append",
        metavar="KEY=LOW:HIGH",
        help="a setting to search and its bounds in the file's units, e.g. surge.omega_n=0.1:3 "
        "(repeat for each; required)",
    )
    p.add_argument(
        "--stroke-margin",
        type=fraction_below_one,
        default=0.05,
        metavar="FRACTION",
        help="fraction of the actuator stroke kept free in the search, 0 <= m < 1 (default: 0.05)",
    )
    p.add_argument("--maxiter", type=positive_int, default=60, help="differential-evolution generations (default: 60)")
    p.add_argument("--popsize", type=positive_int, default=12, help="population per searched setting (default: 12)")
    p.add_argument("--search-seed", type=nonnegative_int, default=0, help="seed of the search (default: 0)")
    p.add_argument("--pareto", type=figure_file, metavar="FILE", help="draw the front of fidelity against stroke used")
    p.add_argument(
        "--save",
        type=output_file(["toml"]),
        metavar="FILE.toml",
        help="write the best settings as a washout file with its provenance",
    )
    _washout_options(p, default="srs_reference")
    _output_options(p, plot=False)

    p = command("explore", "the interactive OMCT explorer in the browser (needs rotorcue[explore])", _explore)
    _task_source(p, required=False, purpose=" for the task views (default: no task)")
    p.add_argument(
        "--port",
        type=_number(int, 0, 65535),
        default=0,
        help="port to listen on, 0-65535 (default: 0, a free port; the address is printed)",
    )
    p.add_argument("--host", default="127.0.0.1", help="address to listen on (default: 127.0.0.1, this machine only)")
    p.add_argument(
        "--save-dir",
        default=".",
        metavar="FOLDER",
        help="folder 'Save settings' writes into (default: the working folder)",
    )
    _washout_options(p, default="srs_reference")

    p = command("criteria", "Sinacori-Schroeder placement of the direct tests at 1 rad/s", _criteria)
    _washout_options(p)
    p.add_argument(
        "--method", choices=("analytic", "time", "both"), default="analytic", help="OMCT method (default: analytic)"
    )
    _output_options(p)

    p = command(
        "amplitude",
        "test 6 against input amplitude (tilt rate limiter) in both washout structures, and "
        "the rate limit matching the reference",
        _amplitude,
    )
    _washout_options(p)
    p.add_argument(
        "--amplitudes",
        type=positive_float,
        nargs="+",
        default=[0.1, 0.25, 0.5, 1.0, 1.5, 2.0],
        metavar="M_S2",
        help="surge input amplitudes, m/s^2 (default: 0.1 0.25 0.5 1 1.5 2)",
    )
    _output_options(p, plot=False)

    p = command("mte", "fly a mission task element, score it (ADS-33), cue it", _mte)
    p.add_argument("task", choices=TASKS, help="the task (lateral-reposition and pirouette: --model lynx-6dof)")
    _model_option(p)
    p.add_argument("--seed", type=nonnegative_int, default=0, help="turbulence seed, >= 0 (default: 0)")
    _turbulence_options(p)
    _washout_options(p, "srs_reference")
    p.add_argument("--out", type=csv_file, metavar="CSV", help="write the trace CSV")
    _output_options(p)

    p = command("spectrum", "amplitude and phase spectra of the signals in a trace CSV", _spectrum)
    p.add_argument("trace", help="trace CSV with t and any of specific_force_x, specific_force_z, pitch_acceleration")
    _resample_option(p)
    p.add_argument(
        "--window", help="FFT window, a scipy.signal.get_window name, e.g. hann (default: none, as the reference)"
    )
    _output_options(p)

    p = command("tailored", "tailored OMCT from helicopter spectra (task runs or recorded traces)", _tailored)
    source = p.add_mutually_exclusive_group(required=True)
    source.add_argument(
        "--mte",
        choices=TASKS,
        help="fly this task (one run per --seed; lateral-reposition and pirouette: --model lynx-6dof)",
    )
    source.add_argument(
        "--trace",
        nargs="+",
        metavar="CSV",
        help="trace CSV file(s) or folder(s) of them (missing signal columns are zero)",
    )
    _resample_option(p)
    p.add_argument(
        "--seed", type=nonnegative_int, nargs="+", default=[0], help="turbulence seed(s) for --mte (default: 0)"
    )
    _turbulence_options(p, "for --mte ")
    _model_option(p)
    p.add_argument(
        "--fit",
        choices=("spline", "nearest", "direct"),
        default="spline",
        help="input estimate: LSQ spline, nearest FFT bin, or direct FRF (default: spline)",
    )
    p.add_argument(
        "--sections", type=positive_int, default=100, help="spline sections on 0.1-15.8 rad/s, >= 1 (default: 100)"
    )
    p.add_argument("--window", help="FFT window (default: none, as the reference)")
    _washout_options(p)
    p.add_argument("--method", choices=("analytic", "time", "both"), default="both", help="(default: both)")
    p.add_argument("--stroke-limit", action="store_true", help="time domain through the stroke-limited hexapod")
    _output_options(p)

    p = command("report", "regenerate the analyses of the reference as markdown/HTML reports", _report)
    p.add_argument("names", nargs="*", default=["all"], help="report names or 'all' (default: all)")
    p.add_argument("--out", default="reports", metavar="FOLDER", help="output folder (default: reports)")
    p.add_argument(
        "--quick",
        action="store_true",
        help="fewer points: a smoke run (refuses to replace a full build unless --force)",
    )
    p.add_argument("--force", action="store_true", help="let --quick replace a full build")
    _output_options(p, plot=False)

    mca = command("mca", "the classical washout motion cueing algorithm", None).add_subparsers(
        dest="mca_command", required=True, metavar="SUBCOMMAND", parser_class=Parser
    )
    p = command("show", "print the interconnection: blocks, signals, settings", _mca_show, mca)
    _washout_options(p)
    _output_options(p, plot=False)
    p = command("simulate", "run recorded aircraft motion through the washout and the hexapod", _mca_simulate, mca)
    _washout_options(p)
    p.add_argument(
        "--input",
        required=True,
        metavar="CSV",
        help="CSV: t (s) and any of specific_force_x/y/z (m/s^2), roll/pitch/yaw_acceleration (rad/s^2)",
    )
    _resample_option(p)
    p.add_argument(
        "--out", required=True, type=csv_file, metavar="CSV", help="CSV of simulator motion and actuator lengths"
    )
    p.add_argument("--stroke-limit", action="store_true", help="clip actuators to the operational stroke")
    p.add_argument(
        "--pilot-offset",
        type=finite_float,
        nargs=3,
        default=(0.0, 0.0, 0.0),
        metavar=("X", "Y", "Z"),
        help="pilot eye from the upper-gimbal centroid, body axes, m, z down (default: 0 0 0)",
    )
    _output_options(p, plot=False)
    return parser


def main(argv=None):
    """Entry point; returns the exit status: 0, 2 for bad input (one message line, no traceback),
    130 when interrupted (Ctrl-C). A command that fails removes the files it wrote."""
    if "matplotlib" not in sys.modules:  # the command line only writes figures: Agg, for this process
        os.environ["MPLBACKEND"] = "Agg"
    parser = build_parser()
    args = parser.parse_args(argv)
    args.notes = []
    check_unique(args.parser, args, _LIST_OPTIONS)
    if getattr(args, "resample", None) and getattr(args, "mte", None):
        args.parser.error("argument --resample: resamples a --trace file; a flown --mte task is evenly sampled")
    if args.command == "report" and not args.out.strip():
        args.parser.error("argument --out: '' is empty; valid: a folder name")
    check_outputs(args.parser, args, _OUTPUT_OPTIONS if args.command != "report" else ("plot",))
    name = f"rotorcue {args.command}" + (f" {args.mca_command}" if args.command == "mca" else "")
    try:
        with command_outputs():
            print(args.run(args))
    except RotorcueError as exc:
        print(f"{name}: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f"{name}: interrupted; no partial output left", file=sys.stderr)
        return 130
    except BrokenPipeError:  # output piped into e.g. `head`: stop quietly
        sys.stderr.close()
        return 0
    except OSError as exc:  # an output file or folder that cannot be written
        print(f"{name}: error: {exc.strerror or exc}: {exc.filename!r}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
