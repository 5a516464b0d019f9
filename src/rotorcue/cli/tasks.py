"""Task commands: mte, spectrum, tailored, tune, optimise, explore."""

import json

import numpy as np

from ..cliargs import (
    _number,
    applies,
    csv_file,
    figure_file,
    fraction_below_one,
    nonnegative_int,
    output_file,
    positive_int,
)
from ..errors import RotorcueError
from ..mte import TASKS
from .common import (
    FLOWN,
    TIME_DOMAIN,
    fly_task_of,
    model_of,
    model_option,
    output_options,
    read_trace,
    resample_option,
    rest_of,
    save_figure,
    task_source,
    turbulence_options,
    values_option,
    washout_of,
    washout_options,
    wrote,
)


def _tune(args):
    from ..omct.tuning import tuning_view

    washout = washout_of(args)
    trace = read_trace(args, args.trace, rest_of(washout)) if args.trace else fly_task_of(args, args.mte)
    view = tuning_view(washout, args.param, args.values, args.test, trace)
    save_figure(args, "draw_tuning", view)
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
    from ..tables import format_table

    return format_table(summary, ["value", "in_stroke", "actuator_min_m", "actuator_max_m"])


def _optimise(args):
    import datetime

    from ..cueing.parameters import washout_toml
    from ..omct.optimise import check_search, optimise, parse_bounds
    from ..outputs import atomic_path
    from ..progress import ProgressBar

    washout = washout_of(args, default="srs_reference")
    bounds = parse_bounds(washout, args.param)  # before flying: bad bounds cost nothing
    check_search(bounds, args.maxiter, args.popsize)
    if args.trace:
        trace, task = read_trace(args, args.trace, rest_of(washout)), f"trace {args.trace}"
    else:
        trace, task = fly_task_of(args, args.mte), f"task {args.mte} seed {args.seed} ({args.model or 'lynx'})"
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
        from ..plots import draw_pareto, save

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
    from ..tables import columns_of, format_table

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
        from ..explore.app import serve
    except ImportError:
        raise RotorcueError("explore needs the optional dependency: pip install 'rotorcue[explore]'") from None
    from ..explore.state import Explorer

    if not args.host.strip():
        raise RotorcueError("--host = '' is empty; valid: an address to listen on, e.g. 127.0.0.1")
    save_dir = Path(args.save_dir)
    if not args.save_dir.strip() or not save_dir.is_dir():
        raise RotorcueError(f"--save-dir = {args.save_dir!r} is not a folder; valid: an existing folder")
    washout = washout_of(args, default="srs_reference")
    if args.trace:
        trace, task = read_trace(args, args.trace, rest_of(washout)), f"trace {Path(args.trace).name}"
    elif args.mte:
        trace, task = fly_task_of(args, args.mte), f"{args.mte} task (seed {args.seed}, {args.model or 'lynx'})"
    else:
        trace, task = None, None
    source = f"--mca {args.mca or 'srs_reference'} (see that file for its source)"

    def make():
        return Explorer(washout, trace, task, save_dir, source)

    explorer = make()  # fail here, not in the browser, if the setting or the trace cannot be explored
    if args.out:  # the page without a server: one static HTML file (BokehJS inline)
        from ..explore.figures import write_static_page

        return wrote(args, [write_static_page(explorer, args.out)])
    serve(
        make, host=args.host, port=args.port, show_address=lambda url: print(f"rotorcue explorer at {url}", flush=True)
    )
    return "explorer stopped"


def _mte(args):
    from ..mte.flight import flight_of
    from ..pipeline import DEFAULT_MCA, fly_and_cue
    from ..tables import format_mte_summary
    from ..traces import write_trace

    model = model_of(args)
    from ..mte.flight import check_task

    check_task(model, args.task)
    turbulence = None if args.turbulence is None else args.turbulence == "on"
    trace = fly_and_cue(model, args.task, seed=args.seed, turbulence=turbulence, washout=washout_of(args, DEFAULT_MCA))
    summary = {**trace.summary, "trace": args.out}
    if args.out:
        write_trace(args.out, trace)
    save_figure(args, flight_of(model).plot, trace, summary)
    if args.json:
        return json.dumps(summary, indent=1)
    return format_mte_summary(summary)


def _spectrum(args):
    from ..mte.spectra import check_window, trace_spectra

    window = check_window(args.window)  # before the trace is read
    spectra = trace_spectra(read_trace(args, args.trace), window=window)
    save_figure(args, "draw_spectra", spectra)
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
        return [read_trace(args, path, rest_of(washout_of(args))) for path in paths]
    from .. import budget

    budget.check(
        "--seed",
        f"{len(args.seed)} seeds",
        memory=len(args.seed) * budget.FLIGHT_BYTES,
        seconds=len(args.seed) * budget.FLIGHT_SECONDS,
        how=f"{len(args.seed)} flights x {budget.FLIGHT_BYTES / 1e6:g} MB and {budget.FLIGHT_SECONDS:g} s each",
        valid="fewer seeds (the statistics settle within a few dozen)",
    )
    turbulence = (args.mte == "hover") if args.turbulence is None else args.turbulence == "on"
    if len(args.seed) > 1 and not turbulence:
        args.notes.append(
            f"{args.mte} flies in still air (add --turbulence): its {len(args.seed)} seeds give identical runs"
        )
    return [fly_task_of(args, args.mte, seed=seed) for seed in args.seed]


def _tailored(args):
    """The tailored OMCT of the traces: three-axis for the reference's longitudinal traces, the
    six-axis one for a trace that moves roll, yaw or sway (the same estimator and measurement,
    restricted); every table is built from the result's own fields."""
    from ..mte.spectra import check_window
    from ..omct.tailored_analysis import tailored_omct
    from ..omct.tailored_six import FITS, is_six_axis, tailored_six_omct
    from ..tables import format_tailored

    washout = washout_of(args)
    check_window(args.window)  # before a task is flown or a trace read
    traces = _tailored_traces(args)
    six = any(is_six_axis(t, washout.gravity) for t in traces)
    if six and args.fit not in FITS:
        raise RotorcueError(f"--fit = {args.fit!r} for a six-axis trace; valid: {' | '.join(FITS)}")
    result = (tailored_six_omct if six else tailored_omct)(
        washout,
        traces,
        fit=args.fit,
        method=args.method,
        sections=args.sections,
        window=args.window,
        stroke_limit=args.stroke_limit,
    )
    if six:
        result["notes"] += ["six-axis trace (roll, yaw or sway moves): every axis at its own spectrum"]
        rows = result.get("mean", {}).get("frf") or result["frf"]
        save_figure(args, "draw_bode_rows", [r for r in rows if r["test"] is None and r.get("run", 0) == 0], "axis")
    else:
        save_figure(args, "draw_tailored", result)
        result.pop("direct_curves", None)
    result["notes"] += args.notes
    if args.json:
        return json.dumps(result, indent=1)
    return format_tailored(result)


def add_commands(command):
    """Declare this group's commands (``command(name, help, run[, parent])`` makes one)."""
    p = command(
        "tune",
        "tuning view: a test per setting, the task's dominant frequencies, settings that leave the stroke dotted",
        _tune,
    )
    task_source(p)
    p.add_argument("--param", required=True, help="setting to sweep, e.g. surge.omega_n")
    values_option(p)
    p.add_argument(
        "--test",
        type=positive_int,
        default=6,
        help="OMCT test driven by an axis the task moves (the 3-DOF tasks: 1, 2, 6, 7, 10; default: 6)",
    )
    washout_options(p)
    output_options(p)

    p = command(
        "optimise",
        "washout settings that cue a task best inside the hexapod stroke (differential "
        "evolution on the analytic prediction, then checked in the time domain)",
        _optimise,
    )
    task_source(p)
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
    washout_options(p, default="srs_reference")
    output_options(p, plot=False, force=True)

    p = command("explore", "the interactive OMCT explorer in the browser (needs rotorcue[explore])", _explore)
    task_source(p, required=False, purpose=" for the task views (default: no task)")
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
        help="folder the page's 'save' and 'export' write into (default: the working folder)",
    )
    p.add_argument(
        "--out",
        type=output_file(["html"]),
        metavar="FILE.html",
        help="write the starting view as one HTML page that opens without a server (a handout), and exit",
    )
    washout_options(p, default="srs_reference")
    output_options(p, plot=False, force=True)
    serving = (lambda args: not args.out, "without --out (serving the page)")
    applies(p, port=serving, host=serving, save_dir=serving)

    p = command("mte", "fly a mission task element, score it (ADS-33), cue it", _mte)
    p.add_argument("task", choices=TASKS, help="the task (lateral-reposition and pirouette: --model lynx-6dof)")
    model_option(p)
    p.add_argument("--seed", type=nonnegative_int, default=0, help="turbulence seed, >= 0 (default: 0)")
    turbulence_options(p)
    washout_options(p, "srs_reference")
    p.add_argument("--out", type=csv_file, metavar="CSV", help="write the trace CSV")
    output_options(p)
    applies(
        p,
        seed=(
            lambda args: args.turbulence == "on" or (args.turbulence is None and args.task == "hover"),
            "in turbulence (the hover, or --turbulence): in still air every seed flies the same",
        ),
    )

    p = command("spectrum", "amplitude and phase spectra of the signals in a trace CSV", _spectrum)
    p.add_argument("trace", help="trace CSV with t and any of specific_force_x, specific_force_z, pitch_acceleration")
    resample_option(p)
    p.add_argument(
        "--window", help="FFT window, a scipy.signal.get_window name, e.g. hann (default: none, as the reference)"
    )
    output_options(p)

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
    resample_option(p)
    p.add_argument(
        "--seed", type=nonnegative_int, nargs="+", default=[0], help="turbulence seed(s) for --mte (default: 0)"
    )
    turbulence_options(p, "for --mte ")
    model_option(p)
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
    washout_options(p)
    p.add_argument("--method", choices=("analytic", "time", "both"), default="both", help="(default: both)")
    p.add_argument("--stroke-limit", action="store_true", help="time domain through the stroke-limited hexapod")
    output_options(p)
    applies(
        p,
        seed=FLOWN,
        model=FLOWN,
        sections=(lambda args: args.fit == "spline", "with --fit spline"),
        stroke_limit=TIME_DOMAIN,
    )
