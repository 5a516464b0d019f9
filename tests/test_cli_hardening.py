"""The command line refuses bad input with one line and exit 2, leaves no partial file, and
reads real recorded traces (rounded or float32 times; uneven ones resampled on request)."""

import os
from pathlib import Path

import numpy as np
import pytest

from rotorcue import outputs
from rotorcue.cli import main
from rotorcue.config import default_path
from rotorcue.errors import RotorcueError
from rotorcue.signals import sample_interval
from rotorcue.traces import read_trace, write_trace

MODELS = Path(default_path("lynx.toml")).parent


def _files(tmp_path):
    """Input files for the table below, written into the working folder."""
    t = np.arange(0, 5, 0.01)
    (tmp_path / "empty.csv").write_text("")
    (tmp_path / "header.csv").write_text("t,specific_force_x\n")
    (tmp_path / "text.csv").write_text("t,specific_force_x\n0,a\n0.01,b\n")
    (tmp_path / "nan.csv").write_text(
        "t,specific_force_x\n" + "".join(f"{x:.2f},{'nan' if i == 5 else 0.1}\n" for i, x in enumerate(t))
    )
    (tmp_path / "unknown.csv").write_text("t,foo\n" + "".join(f"{x:.2f},0\n" for x in t))
    (tmp_path / "uneven.csv").write_text(
        "t,specific_force_x\n" + "".join(f"{x + (0.003 if i == 7 else 0):.3f},0.1\n" for i, x in enumerate(t))
    )
    (tmp_path / "backwards.csv").write_text("t,specific_force_x\n0,0\n0.01,0\n0.005,0\n0.02,0\n")
    (tmp_path / "twice.csv").write_text("t,t\n0,0\n")
    (tmp_path / "short.csv").write_text("t,specific_force_x\n0,0\n0.01,0\n")
    (tmp_path / "slow.csv").write_text("t,specific_force_x\n" + "".join(f"{0.02 * i:.2f},0\n" for i in range(100)))
    (tmp_path / "ok.csv").write_text("t,specific_force_x\n" + "".join(f"{x:.2f},0.1\n" for x in t))
    (tmp_path / "empty.toml").write_text("")
    (tmp_path / "bad.toml").write_text("[[[")
    (tmp_path / "rpm.toml").write_text((MODELS / "lynx.toml").read_text().replace('unit = "rad/s"', 'unit = "rpm"'))
    (tmp_path / "emptydir").mkdir()
    (tmp_path / "folder.png").mkdir()


W, L, G = str(MODELS / "washout" / "paper.toml"), str(MODELS / "lynx.toml"), str(MODELS / "srs_geometry.toml")
# (arguments, a text the one-line message must contain: the option or parameter it is about)
BAD = [
    ("trim --speed -1", "speed"),
    ("trim --speed nan", "--speed"),
    ("trim --speed inf", "--speed"),
    ("trim --speed 1000", "speed"),
    ("trim --speed abc", "--speed"),
    ("trim --speed 0 0", "--speed"),
    ("trim --speed", "--speed"),
    ("trim --model nofile.toml", "nofile.toml"),
    (f"trim --model {W}", "right kind"),
    ("trim --model empty.toml", "missing parameter"),
    ("trim --model bad.toml", "bad.toml"),
    ("trim --model rpm.toml", "rotor_speed has unit 'rpm'"),
    ("trim --method foo", "--method"),
    (f"derivatives --speed 0 --model {G}", "right kind"),
    ("derivatives --speed 5 --compare padfield", "speed = 5"),
    ("derivatives --speed 0 --compare nobody", "--compare"),
    ("plot trim --out x.xyz", "--out"),
    ("plot trim --out x", "--out"),
    ("plot trim --out nodir/x.png", "--out"),
    ("plot trim --out folder.png", "--out"),
    (f"plot motion-space --geometry {L} --out m.png", "right kind"),
    ("plot nonsense --out x.png", "figure"),
    ("mca show --mca nofile", "nofile"),
    (f"mca show --mca {L}", "right kind"),
    ("mca show --set surge.omega_n=abc", "surge.omega_n"),
    ("mca show --set foo", "--set"),
    ("mca show --set surge.omega_n=-1", "surge.omega_n"),
    ("mca show --set", "--set"),
    ("mca show --set surge.omega_n=nan", "surge.omega_n"),
    ("mca show --set surge.omega_xx=1", "surge.omega_xx"),
    ("mca show --set surge.omega_n=1 surge.omega_n=2", "--set"),
    ("mca show --structure compensated", "--structure"),
    ("mca simulate --input missing.csv --out o.csv", "missing.csv"),
    ("mca simulate --input empty.csv --out o.csv", "empty.csv"),
    ("mca simulate --input header.csv --out o.csv", "header.csv"),
    ("mca simulate --input text.csv --out o.csv", "text.csv"),
    ("mca simulate --input nan.csv --out o.csv", "nan.csv"),
    ("mca simulate --input unknown.csv --out o.csv", "foo"),
    ("mca simulate --input uneven.csv --out o.csv", "t is not evenly spaced: sample 7"),
    ("mca simulate --input backwards.csv --out o.csv", "t does not increase"),
    ("mca simulate --input twice.csv --out o.csv", "more than once"),
    ("mca simulate --input short.csv --out o.csv", "t ="),
    ("mca simulate --input slow.csv --out o.csv", "t ="),
    ("mca simulate --input emptydir --out o.csv", "emptydir"),
    ("mca simulate --input short.csv --out o.txt", "--out"),
    ("mca simulate --input short.csv --out nodir/o.csv", "--out"),
    ("mca simulate --input short.csv --out o.csv --pilot-offset nan 0 0", "--pilot-offset"),
    ("mca simulate --input short.csv --out o.csv --resample 0", "--resample"),
    ("mca simulate --input short.csv --out o.csv --resample -5", "--resample"),
    ("omct --tests 11 --method analytic", "tests"),
    ("omct --tests 0 --method analytic", "--tests"),
    ("omct --tests 6 6 --method analytic", "--tests"),
    ("omct --tests 1.5", "--tests"),
    ("omct --amplitude-scale 0", "--amplitude-scale"),
    ("omct --amplitude-scale -1", "--amplitude-scale"),
    ("omct --amplitude-scale nan", "--amplitude-scale"),
    ("omct --amplitude-scale 100 --method analytic --tests 6", "amplitude_scale"),
    ("omct --tests 1 --method analytic --plot x.xyz", "--plot"),
    ("omct --settle-time -1", "--settle-time"),
    ("omct --method fast", "--method"),
    ("omct --cross-output angles", "--cross-output"),
    ("sweep --param foo --values 1", "foo"),
    ("sweep --param surge.omega_n --values nan", "--values"),
    ("sweep --param surge.omega_n --values 1 1", "--values"),
    ("sweep --param surge.omega_n --values -1 --tests 6", "surge.omega_n"),
    ("sweep --param surge.omega_n --values 1 --workers 0", "--workers"),
    ("sweep --param surge.omega_n --values 1 --workers -1", "--workers"),
    ("sweep --param surge.omega_n --values 1 --dask notanaddress --tests 6 --method analytic", "--dask"),
    ("sweep --param amplitude --values 1 --tailored hover --method analytic", "amplitude"),
    ("tune --trace missing.csv --param surge.omega_n --values 1", "missing.csv"),
    ("tune --mte hover --test 3 --param surge.omega_n --values 1", "test"),
    ("tune --trace header.csv --param surge.omega_n --values 1", "header.csv"),
    ("mte hover --seed -1", "--seed"),
    ("mte hover --seed x", "--seed"),
    ("mte hover --out x.txt", "--out"),
    ("mte hover --plot x.xyz", "--plot"),
    ("mte takeoff-abort --mca nofile", "nofile"),
    ("mte pirouette", "task"),  # the 3-DOF model (the default) does not fly it
    ("tailored --mte lateral-reposition", "--mte"),
    ("tailored --trace a.csv --turbulence", "--turbulence"),
    ("mte hover --turbulence --no-turbulence", "--no-turbulence"),
    ("spectrum missing.csv", "missing.csv"),
    ("spectrum header.csv", "header.csv"),
    ("spectrum empty.csv", "empty.csv"),
    ("spectrum ok.csv --window foo", "window"),
    ("spectrum short.csv --plot s.xyz", "--plot"),
    ("tailored --trace emptydir --method analytic", "emptydir"),
    ("tailored --mte hover --sections 0", "--sections"),
    ("tailored --trace nan.csv --method analytic", "nan.csv"),
    ("tailored --mte hover --seed 1 1", "--seed"),
    ("tailored --trace a.csv --mte hover", "--mte"),
    ("tailored --mte hover --window foo --method analytic", "window"),
    ("report nonsense", "report"),
    ("report criteria --out empty.csv", "--out"),
    ("criteria --method foo", "--method"),
    ("criteria --plot x.xyz", "--plot"),
    ("amplitude --amplitudes 0", "--amplitudes"),
    ("amplitude --amplitudes 100", "amplitudes"),
    ("amplitude --amplitudes 1 1", "--amplitudes"),
    ("nonsense", "COMMAND"),
    ("trim --model lynx-6dof --speed 100", "speed"),
    ("trim --model lynx-6dof --speed 10 --climb-rate 50", "climb_rate"),
    ("trim --model lynx-6dof --speed 10 --sideslip 100", "sideslip"),
    ("trim --speed 10 --climb-rate 1", "climb_rate"),
    ("trim --model lynx-6dof --method analytic", "method"),
    ("derivatives --model lynx-6dof --speed 5 --compare padfield", "speed = 5"),
    ("derivatives --model lynx-6dof --hub-stiffness", "hub_stiffness"),
    ("plot padfield --out p.png", "--model"),
    ("mte pirouette --model lynx-6dof --out x.txt", "--out"),
    ("mte lateral-reposition --model lynx-6dof --plot h.xyz", "--plot"),
    ("optimise --trace ok.csv --param surge.omega_n=2:1", "surge.omega_n"),
    ("optimise --trace ok.csv", "param"),
    ("optimise --trace ok.csv --param nonsense=1:2", "nonsense"),
    ("optimise --trace ok.csv --param surge.omega_n=0:1", "surge.omega_n"),
    ("optimise --trace ok.csv --param surge.omega_n=0.1:1 --param surge.omega_n=0.2:2", "twice"),
    ("optimise --mte hover --param surge.omega_n=0.1:1 --stroke-margin 1", "--stroke-margin"),
    ("optimise --mte hover --param surge.omega_n=0.1:1 --maxiter 0", "--maxiter"),
    ("optimise --mte hover --param surge.omega_n=0.1:1 --save best.txt", "--save"),
    ("optimise --mte hover --param surge.omega_n=0.1:1 --pareto p.xyz", "--pareto"),
    ("optimise --mte hover --param surge.omega_n=0.1:1 --resample 100", "--resample"),
    ("explore --port 70000", "--port"),
    ("explore --port x", "--port"),
    ("explore --save-dir nowhere", "--save-dir"),
    ("explore --mte hover --trace ok.csv", "--trace"),
    ("explore --structure other", "--structure"),
    ("explore --out x.png", "--out"),
    ("explore --out ok.csv", "--out"),
    ("explore --out nofolder/x.html", "--out"),
    ("explore --out x.html --port 5", "--port"),
    ("explore --out x.html --host 0.0.0.0", "--host"),
    ("explore --out x.html --save-dir emptydir", "--save-dir"),
    ("explore --force", "--force"),
    ("tailored --mte hover --resample 100", "--resample"),
    ("tune --mte hover --resample 50 --param surge.omega_n --values 1", "--resample"),
]


@pytest.mark.parametrize("argv, named", BAD, ids=[a for a, _ in BAD])
def test_bad_input_is_one_line_and_exit_2(tmp_path, monkeypatch, capsys, argv, named):
    monkeypatch.chdir(tmp_path)
    _files(tmp_path)
    before = set(os.listdir(tmp_path))
    try:
        code = main(argv.split())
    except SystemExit as exc:
        code = exc.code
    err = capsys.readouterr().err
    assert code == 2, err
    lines = err.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in err and "error:" in lines[0], err
    assert named in lines[0], lines[0]
    assert set(os.listdir(tmp_path)) == before  # nothing written, not even a temporary file


def test_the_table_covers_every_command():
    commands = {argv.split()[0] for argv, _ in BAD}
    assert commands >= {
        "trim",
        "derivatives",
        "plot",
        "mca",
        "omct",
        "sweep",
        "tune",
        "mte",
        "spectrum",
        "tailored",
        "report",
        "criteria",
        "amplitude",
        "optimise",
    }
    assert len(BAD) >= 60


def test_interrupted_write_leaves_no_file(tmp_path, monkeypatch):
    """Ctrl-C in the middle of a large write: neither the target nor a temporary file remains."""
    import rotorcue.traces as traces

    calls = []

    def interrupted(handle, block, **kw):
        calls.append(1)
        if len(calls) == 2:
            raise KeyboardInterrupt
        handle.write("1,2\n")

    monkeypatch.setattr(traces.np, "savetxt", interrupted)
    monkeypatch.setattr(traces, "CHUNK_ROWS", 10)
    with pytest.raises(KeyboardInterrupt):
        write_trace(tmp_path / "trace.csv", {"t": np.arange(100.0), "x": np.zeros(100)})
    assert os.listdir(tmp_path) == []


def test_failing_or_interrupted_command_removes_what_it_wrote(tmp_path, monkeypatch, capsys):
    """mte writes its trace CSV, then the figure fails: the CSV goes too; Ctrl-C exits 130."""
    import rotorcue.plots as plots

    monkeypatch.chdir(tmp_path)

    def broken(*args, **kwargs):
        raise RotorcueError("figure failed")

    monkeypatch.setattr(plots, "draw_mte", broken)
    assert main(["mte", "takeoff-abort", "--out", "trace.csv", "--plot", "trace.png"]) == 2
    assert os.listdir(tmp_path) == []

    def interrupt(*args, **kwargs):
        raise KeyboardInterrupt

    monkeypatch.setattr(plots, "draw_mte", interrupt)
    assert main(["mte", "takeoff-abort", "--out", "trace.csv", "--plot", "trace.png"]) == 130
    assert os.listdir(tmp_path) == []
    assert "interrupted" in capsys.readouterr().err


def test_recorded_times_rounded_or_float32_are_even(tmp_path):
    """300 Hz rounded to 0.1 ms is at most 1.5 % of the interval off the grid; float32 times over
    60 s are off by ~2e-6 s: both accepted, with the interval they were sampled at."""
    t = np.arange(18000) / 300.0
    assert sample_interval(np.round(t, 4)) == pytest.approx(1 / 300, rel=1e-6)
    assert sample_interval(t.astype(np.float32)) == pytest.approx(1 / 300, rel=1e-6)
    doubled = np.delete(t, 1000)  # one dropped sample: a whole interval off
    with pytest.raises(RotorcueError, match=r"sample \d+ .*off the uniform grid.*--resample"):
        sample_interval(doubled)


def test_resample_makes_an_uneven_trace_usable(tmp_path, monkeypatch, capsys):
    """Jittered times (up to 30 % of the interval) and a smooth signal: --resample 100 puts them on
    a 100 Hz grid (cubic spline), says so, and the simulation runs."""
    monkeypatch.chdir(tmp_path)
    rng = np.random.default_rng(0)
    t = np.arange(0, 20, 0.01) + rng.uniform(-0.003, 0.003, 2000)
    t[0] = 0.0
    np.savetxt(
        "jitter.csv",
        np.column_stack([t, 0.5 * np.sin(0.7 * t)]),
        delimiter=",",
        header="t,specific_force_x",
        comments="",
    )
    assert main(["mca", "simulate", "--input", "jitter.csv", "--out", "o.csv"]) == 2
    assert "not evenly spaced" in capsys.readouterr().err
    assert main(["mca", "simulate", "--input", "jitter.csv", "--out", "o.csv", "--resample", "100"]) == 0
    assert "resampled to 100 Hz" in capsys.readouterr().out
    out = read_trace("o.csv")
    assert sample_interval(out["t"]) == pytest.approx(0.01, rel=1e-9)


def test_time_only_trace_runs_at_rest(tmp_path, monkeypatch, capsys):
    """README: missing signal columns are zero (f_z is -g): a trace of times alone stays at neutral."""
    monkeypatch.chdir(tmp_path)
    Path("t.csv").write_text("t\n" + "".join(f"{0.01 * i:.2f}\n" for i in range(300)))
    assert main(["mca", "simulate", "--input", "t.csv", "--out", "o.csv", "--json"]) == 0
    out = read_trace("o.csv")
    assert np.max(np.abs(out["simulator_x"])) == 0 and np.allclose(out["simulator_specific_force_z"], -9.81)


def test_repeated_set_accumulates(capsys):
    assert main(["mca", "show", "--set", "surge.omega_n=0.5", "--set", "surge.zeta=0.8"]) == 0
    text = capsys.readouterr().out
    assert "surge.omega_n        0.5" in text and "surge.zeta           0.8" in text


def test_units_convert_exactly_or_are_refused(tmp_path):
    """A washout file giving the pitch break frequency in deg/s converts to rad/s (x pi/180)."""
    from rotorcue.cueing.parameters import load_washout

    text = (MODELS / "washout" / "paper.toml").read_text()
    pitch = text.index("[pitch]")
    start = text.index('omega_n = { value = 0.8, unit = "rad/s"', pitch)
    path = tmp_path / "mca.toml"
    path.write_text(
        text[:start]
        + text[start:].replace('value = 0.8, unit = "rad/s"', f'value = {float(np.degrees(0.8))!r}, unit = "deg/s"', 1)
    )
    assert load_washout(path).axes["pitch"]["omega_n"] == pytest.approx(0.8, rel=1e-15)
    path.write_text(text[:start] + text[start:].replace('unit = "rad/s"', 'unit = "Hz"', 1))
    with pytest.raises(RotorcueError, match=r"pitch.omega_n has unit 'Hz'; valid: 'rad/s'"):
        load_washout(path)


def test_quick_build_never_replaces_a_full_one(tmp_path, capsys):
    (tmp_path / "criteria").mkdir()
    (tmp_path / "criteria" / "build.json").write_text('{"quick": false}')
    assert main(["report", "criteria", "--quick", "--out", str(tmp_path)]) == 2
    assert "full build" in capsys.readouterr().err
    assert main(["report", "criteria", "--quick", "--force", "--out", str(tmp_path), "--json"]) == 0
    assert (tmp_path / "criteria" / "index.md").exists()


def test_version_and_help_say_what_it_does(capsys):
    with pytest.raises(SystemExit) as exit_:
        main(["--version"])
    assert exit_.value.code == 0 and capsys.readouterr().out.startswith("rotorcue ")
    with pytest.raises(SystemExit):
        main(["--help"])
    assert "motion" in capsys.readouterr().out


def test_every_option_has_help_with_its_default():
    """Every option of every command says what it is; options with a value say their default."""
    import argparse

    from rotorcue.cli import build_parser

    def parsers(parser):
        for action in parser._actions:
            if isinstance(action, argparse._SubParsersAction):
                for sub in action.choices.values():
                    yield sub
                    yield from parsers(sub)

    missing = []
    for sub in parsers(build_parser()):
        for action in sub._actions:
            if isinstance(action, (argparse._HelpAction, argparse._SubParsersAction)):
                continue
            text = action.help or ""
            takes_value = action.nargs != 0 and not isinstance(action, argparse._StoreConstAction)
            optional_output = action.default is None  # e.g. --plot, --out: nothing unless asked
            if not text or (
                takes_value
                and action.option_strings
                and not action.required
                and not optional_output
                and "default" not in text
            ):
                missing.append(f"{sub.prog} {'/'.join(action.option_strings) or action.dest}")
    assert missing == []


def test_outputs_module_rolls_back_a_folder(tmp_path):
    """atomic_folder: the new folder replaces the old only on success."""
    target = tmp_path / "report"
    target.mkdir()
    (target / "old.txt").write_text("old")
    with pytest.raises(RuntimeError), outputs.atomic_folder(target) as folder:
        (folder / "new.txt").write_text("new")
        raise RuntimeError
    assert os.listdir(target) == ["old.txt"] and sorted(os.listdir(tmp_path)) == ["report"]
    with outputs.atomic_folder(target) as folder:
        (folder / "new.txt").write_text("new")
    assert os.listdir(target) == ["new.txt"] and sorted(os.listdir(tmp_path)) == ["report"]


@pytest.mark.parametrize(
    "argv, named",
    [
        (["mca", "show", "--mca", ""], "--mca"),
        (["mte", "hover", "--mca", ""], "--mca"),
        (["report", "criteria", "--out", ""], "--out"),
        (["trim", "--model", ""], "''"),
        (["plot", "trim", "--out", ""], "--out"),
        (["explore", "--host", ""], "--host"),
        (["explore", "--save-dir", ""], "--save-dir"),
        (["optimise", "--mte", "hover", "--param", ""], "param"),
        (["optimise", "--mte", "hover", "--param", "surge.omega_n=0.1:1", "--save", ""], "--save"),
    ],
)
def test_empty_values_are_refused(tmp_path, monkeypatch, capsys, argv, named):
    monkeypatch.chdir(tmp_path)
    try:
        code = main(argv)
    except SystemExit as exc:
        code = exc.code
    err = capsys.readouterr().err
    assert code == 2 and named in err and len(err.strip().splitlines()) == 1, err
    assert os.listdir(tmp_path) == []


@pytest.mark.parametrize("helper_thread", [False, True], ids=["one thread", "a second thread"])
@pytest.mark.parametrize("kind", ["folder", "file"])
def test_a_signal_just_as_the_temporary_is_made_leaves_nothing(tmp_path, monkeypatch, kind, helper_thread):
    """A signal that arrives the instant ``mkdtemp``/``mkstemp`` has made the temporary (the
    moment a watcher sees it, as the report's signal test does) used to raise before the
    temporary had a name to remove: one hidden ``.part`` left behind (seen once in CI). Here the
    signal is sent from inside the maker, right after it made the file: the interrupt is raised,
    and nothing is left. With a second thread alive (numpy's BLAS threads in a real run) the
    kernel delivers the signal to that thread, which the main thread's mask does not stop."""
    import signal
    import tempfile
    import threading

    from rotorcue.interrupts import Interrupted, interrupts

    if threading.current_thread() is not threading.main_thread():
        pytest.skip("signals are handled in the main thread only")
    name = "mkdtemp" if kind == "folder" else "mkstemp"
    real = getattr(tempfile, name)

    def make_then_signal(*args, **kwargs):
        made = real(*args, **kwargs)
        os.kill(os.getpid(), signal.SIGTERM)
        return made

    monkeypatch.setattr(tempfile, name, make_then_signal)
    writer = outputs.atomic_folder if kind == "folder" else outputs.atomic_path
    release = threading.Event()
    helper = threading.Thread(target=release.wait) if helper_thread else None
    if helper:
        helper.start()
    try:
        with pytest.raises(Interrupted), interrupts(), writer(tmp_path / "out.txt"):
            pytest.fail("the block must not start once the signal came")
    finally:
        release.set()
        if helper:
            helper.join()
    assert os.listdir(tmp_path) == []
