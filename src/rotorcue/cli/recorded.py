"""The OMCT on a real simulator: omct signals (the test signals as files), omct measured (the
analysis of the recorded responses)."""

import json

from ..cliargs import Parser, _number, applies, figure_file
from ..errors import RotorcueError
from ..omct.recorded import (
    ANGLE_UNITS,
    DISTORTION,
    FORCE_UNITS,
    FORMS,
    IMU_LOCATION,
    LAYOUTS,
    RATE,
    REST_TIME,
    SETTLE_TIME,
)
from ..omct.run import ROW_COLUMNS
from ..traces import DELIMITERS
from .common import point_option, test_signal_options

# The OMCT's row columns up to the unit, then what the measurement supports.
MEASURED_COLUMNS = ROW_COLUMNS[: ROW_COLUMNS.index("gain_unit") + 1] + (
    "snr_db",
    "harmonic_2",
    "harmonic_3",
    "supported",
)


def _signals(args):
    from .. import budget
    from ..omct.recorded import omct_signals
    from ..outputs import atomic_folder, check_folder_replaceable
    from ..tables import format_table
    from ..traces import write_trace

    if not args.folder.strip():
        raise RotorcueError("--out = '' is empty; valid: a folder name")
    folder = check_folder_replaceable(args.folder, "--out", force=args.force)
    signal_set = omct_signals(
        tests=args.tests,
        rate=args.rate,
        amplitude_scale=args.amplitude_scale,
        settle_time=args.settle_time,
        test1_surge=args.test1_surge,
        cross_output=args.cross_output,
        layout=args.format,
        rest_time=args.rest_time,
        delimiter=DELIMITERS[args.delimiter],
        angle_unit=args.angle_unit,
        force_unit=args.force_unit,
    )
    files = signal_set.files()
    samples = sum(signal_set.samples(name) for name in files)
    values = samples * len(signal_set.column_units())
    budget.check_disk(
        "--out",
        args.folder,
        values * budget.TRACE_WRITE_BYTES_PER_VALUE,
        folder.parent,
        how=f"{values:.3g} values x {budget.TRACE_WRITE_BYTES_PER_VALUE:g} B",
        valid="fewer tests, a lower --rate, a shorter --settle-time, or a disk with more room",
    )
    with atomic_folder(folder) as staged:
        for name in files:
            write_trace(staged / name, signal_set.file_columns(name), delimiter=signal_set.delimiter)
        (staged / "manifest.json").write_text(signal_set.as_json() + "\n")
        (staged / "build.json").write_text(
            json.dumps({"rotorcue": signal_set.version, "command": "omct signals", "files": len(files)}) + "\n"
        )
    summary = {
        "out": str(folder),
        "files": len(files),
        "records": len(signal_set.runs),
        "samples": samples,
        "rate_hz": signal_set.rate_hz,
        "tests": sorted({t for r in signal_set.runs for t in r.tests}),
        "manifest": str(folder / "manifest.json"),
    }
    if args.json:
        return json.dumps(summary, indent=1)
    return format_table(
        [{k: v for k, v in summary.items() if k != "tests"}], ["out", "files", "records", "samples", "rate_hz"]
    )


def _measured(args):
    from ..omct.recorded import omct_measured, read_signal_set

    for option, value in (("--manifest", args.manifest), ("--responses", args.responses)):
        if not value.strip():
            raise RotorcueError(f"{option} = '' is empty; valid: a file (--manifest) or a folder (--responses)")
    signal_set = read_signal_set(args.manifest)
    geometry = None
    if args.geometry:
        from ..cueing.hexapod import load_geometry

        geometry = load_geometry(args.geometry)
    rows, notes = omct_measured(
        signal_set,
        args.responses,
        form=args.form,
        geometry=geometry,
        imu_location=tuple(args.imu_location),
        time_offset=args.time_offset,
    )
    if args.compare_mca:
        rows = _with_predictions(args, signal_set, rows)
    if args.plot:
        from ..plots import draw_bode_rows, save

        save(draw_bode_rows(rows, "test"), args.plot)
    if args.json:
        return json.dumps({"rows": rows, "notes": notes}, indent=1)
    from ..tables import format_table

    flagged = [r for r in rows if r["method"] == "measured" and not r["supported"]]
    text = format_table(rows, [c for c in MEASURED_COLUMNS if any(c in r for r in rows)])
    if flagged:
        text += "\n\nthe measurement cannot support 1 % / 1 deg at: " + ", ".join(
            f"test {r['test']} {r['omega_rad_s']:g} rad/s" for r in flagged
        )
    distorted = [r for r in rows if r["method"] == "measured" and max(r["harmonic_2"], r["harmonic_3"]) > DISTORTION]
    if distorted:
        text += (
            f"\n\nharmonics above {DISTORTION:.0%} of the fundamental (the gain is a describing function there) at: "
            + ", ".join(f"test {r['test']} {r['omega_rad_s']:g} rad/s" for r in distorted)
        )
    return "\n".join([text] + [f"note: {n}" for n in notes])


def _with_predictions(args, signal_set, rows):
    """The washout's analytic and time-domain OMCT beside the measurement, on the signals' own
    rate, settling time and amplitudes; the measured phases on the analytic branch."""
    from dataclasses import replace

    from ..cueing.parameters import load_washout
    from ..omct.definitions import load_signal_table
    from ..omct.run import run_omct
    from ..phase import nearest_branch

    washout = load_washout(args.compare_mca)
    table = replace(load_signal_table(), sample_rate=signal_set.rate_hz)
    predicted = run_omct(
        washout,
        tests=sorted({r["test"] for r in rows}),
        method="both",
        amplitude_scale=signal_set.amplitude_scale,
        test1_surge=signal_set.test1_surge,
        cross_output=signal_set.cross_output,
        settle_time=signal_set.settle_time_s,
        table=table,
    )
    analytic = {(r["test"], r["omega_rad_s"]): r["phase_deg"] for r in predicted if r["method"] == "analytic"}
    for r in rows:
        r["phase_deg"] = float(nearest_branch(r["phase_deg"], analytic[(r["test"], r["omega_rad_s"])]))
    keep = ("test", "method", "omega_rad_s", "gain", "phase_deg", "gain_unit")
    combined = [{k: r[k] for k in keep if k in r} for r in predicted] + rows
    return sorted(combined, key=lambda r: (r["test"], r["method"], r["omega_rad_s"]))


def add_subcommands(command, omct):
    """``omct signals`` and ``omct measured`` under the ``omct`` command's parser."""
    sub = omct.add_subparsers(dest="omct_command", metavar="[SUBCOMMAND]", parser_class=Parser)
    p = command(
        "signals",
        "write the OMCT test signals for a real simulator: one CSV per input axis and frequency "
        "(t and the six washout inputs, as mca simulate --input reads) and manifest.json",
        _signals,
        sub,
    )
    test_signal_options(p)
    p.add_argument(
        "--rate",
        type=_number(float, RATE.low, RATE.high),
        default=100.0,
        metavar="HZ",
        help=f"sample rate, {RATE.low:g}-{RATE.high:g} Hz (default: 100)",
    )
    p.add_argument(
        "--settle-time",
        type=_number(float, SETTLE_TIME.low, SETTLE_TIME.high),
        metavar="SECONDS",
        help=f"transient before the analysed periods, {SETTLE_TIME.low:g}-{SETTLE_TIME.high:g} s (default: 10)",
    )
    p.add_argument(
        "--format",
        choices=LAYOUTS,
        default="files",
        help="files: one CSV per record; sequence: every record in one file (sequence.csv), each followed by "
        "--rest-time at rest (default: files)",
    )
    p.add_argument(
        "--rest-time",
        type=_number(float, REST_TIME.low, REST_TIME.high),
        metavar="SECONDS",
        help=f"with --format sequence: time at rest after each record, {REST_TIME.low:g}-{REST_TIME.high:g} s "
        "(default: the settling time)",
    )
    p.add_argument("--delimiter", choices=tuple(DELIMITERS), default="comma", help="column delimiter (default: comma)")
    p.add_argument(
        "--angle-unit",
        choices=ANGLE_UNITS,
        default="rad",
        help="angular accelerations in rad/s^2 or deg/s^2 (a non-SI column is headed name[unit]) (default: rad)",
    )
    p.add_argument(
        "--force-unit",
        choices=FORCE_UNITS,
        default="m/s^2",
        help="specific forces in m/s^2 or g (the manifest's gravity) (default: m/s^2)",
    )
    p.add_argument("--out", dest="folder", required=True, metavar="DIR", help="folder to write (whole or absent)")
    p.add_argument("--force", action="store_true", help="replace an existing folder rotorcue did not make")
    p.add_argument("--json", action="store_true", help="machine-readable output (default: a readable table)")
    applies(p, rest_time=(lambda args: args.format == "sequence", "with --format sequence"))

    p = command(
        "measured",
        "gains and phases of the OMCT from a simulator's recorded responses to omct signals",
        _measured,
        sub,
    )
    p.add_argument("--manifest", required=True, metavar="JSON", help="manifest.json written by omct signals")
    p.add_argument(
        "--responses",
        required=True,
        metavar="DIR",
        help="folder of recordings, one per signal file under the same name (CSV, .csv.gz allowed; comma, "
        "semicolon, tab or space delimited; a header name[unit], e.g. simulator_roll[deg], is converted)",
    )
    p.add_argument(
        "--form",
        choices=tuple(FORMS),
        default="pose",
        help="what was recorded: pose (simulator_x/y/z, simulator_roll/pitch/yaw), actuators "
        "(actuator_1..6) or imu (imu_specific_force_x/y/z, imu_roll/pitch/yaw_rate) (default: pose)",
    )
    p.add_argument("--geometry", metavar="TOML", help="hexapod geometry for --form actuators (default: the SRS)")
    point_option(p, "--imu-location", IMU_LOCATION, "for --form imu: the IMU from the pilot reference point")
    p.add_argument(
        "--time-offset",
        type=_number(float, -3600.0, 3600.0),
        default=0.0,
        metavar="SECONDS",
        help="the recordings' time at which each signal started, within +-3600 s (default: 0)",
    )
    p.add_argument(
        "--compare-mca",
        metavar="NAME_OR_FILE",
        help="also the analytic and time-domain OMCT of this washout ('paper', 'srs_reference' or a file)",
    )
    p.add_argument("--plot", type=figure_file, metavar="FILE", help="also draw a figure (.png, .pdf, .svg, ...)")
    p.add_argument("--force", action="store_true", help="replace an existing --plot file rotorcue did not make")
    p.add_argument("--json", action="store_true", help="machine-readable output (default: a readable table)")
    applies(
        p,
        geometry=(lambda args: args.form == "actuators", "with --form actuators"),
        imu_location=(lambda args: args.form == "imu", "with --form imu"),
        force=(lambda args: bool(args.plot), "with --plot FILE"),
    )
