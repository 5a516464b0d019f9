"""The seven hardening rules, one table of command-line cases and one of library calls.

Each command-line case runs ``rotorcue`` in a prepared folder under umask 027 and asserts: the
exit status; on a refusal one stderr line naming the argument and no traceback; and the state of
the folder afterwards: everything that existed is unchanged (content, mode, link target), nothing
hidden is left, and every new file or folder has the mode the umask gives (0640, 0750).

The rules (docs/design.md, "Outputs and refusals"):
1. a failure never destroys what was there; 2. outputs are ordinary files (umask, no input, no file
rotorcue did not make without --force, no output twice, a failed write is exit 2);
3. sizes bounded before any work; 4. readers take gzip, a byte-order mark and CRLF, refuse UTF-16
and binary in one line; 5. values are the type they claim, single-valued options once, no
ignored option; 6. the library refuses plain mistakes with a ValueError naming the argument;
7. messages give the real reason.
"""

import gzip
import hashlib
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

import rotorcue as rc
from rotorcue import outputs, reports
from rotorcue.cli import main
from rotorcue.config import default_path
from rotorcue.errors import RotorcueError

UMASK = 0o027
MODELS = Path(default_path("lynx.toml")).parent
WASHOUT = (MODELS / "washout" / "paper.toml").read_text()


def _alpha(report, quick=False, progress=None):
    report.text("alpha, rebuilt")


def _beta(report, quick=False, progress=None):
    report.text("beta, rebuilt")


def _boom(report, quick=False, progress=None):
    raise RotorcueError("boom: the build failed")


def _interrupted(report, quick=False, progress=None):
    raise KeyboardInterrupt


FAKE_REPORTS = {  # the transaction's logic, without the cost of the real reports
    "alpha": reports.Report("Alpha", _alpha, 0),
    "beta": reports.Report("Beta", _beta, 0),
    "boom": reports.Report("Boom", _boom, 0),
    "interrupted": reports.Report("Interrupted", _interrupted, 0),
}


def _trace_text(newline="\n", seconds=5.0):
    t = np.arange(0.0, seconds, 0.01)
    return "t,specific_force_x" + newline + "".join(f"{x:.2f},{0.1 * np.sin(x):.6f}{newline}" for x in t)


@pytest.fixture(scope="module")
def template(tmp_path_factory):
    """The prepared folder, made once and copied for each case."""
    root = tmp_path_factory.mktemp("template")
    text = _trace_text()
    (root / "t.csv").write_text(text)
    (root / "t.csv.gz").write_bytes(gzip.compress(text.encode()))
    (root / "bom.csv").write_bytes(b"\xef\xbb\xbf" + text.encode())
    (root / "crlf.csv").write_bytes(_trace_text("\r\n").encode())
    (root / "utf16.csv").write_bytes(text.encode("utf-16"))
    (root / "binary.csv").write_bytes(bytes(range(256)) * 4)
    (root / "damaged.csv.gz").write_bytes(gzip.compress(text.encode())[:60])
    (root / "latin1.csv").write_bytes("t,specific_force_x\n0,é\n".encode("latin-1"))
    (root / "notes.png").write_text("my notes, not a figure\n")
    (root / "notes.csv").write_text("name,score\nme,1\n")
    (root / "notes.toml").write_text("# my own settings\nx = 1\n")
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from rotorcue.plots import save

    fig, ax = plt.subplots()
    ax.plot([0, 1], [0, 1], label="line")
    save(ax, root / "made.png")  # a figure rotorcue made: stamped
    (root / "link_full.csv").symlink_to("/dev/full")
    (root / "broken.csv").symlink_to(root / "nowhere.csv")
    (root / "link_t.csv").symlink_to("t.csv")
    (root / "link_made.png").symlink_to("made.png")
    (root / "link_trace.png").symlink_to("old.csv")
    (root / "old.csv").write_text(text)  # a trace rotorcue wrote earlier (trace-shaped)
    (root / "rx").mkdir()
    (root / "rx" / "alpha").write_text("my notes where a report would go\n")
    (root / "ry" / "alpha").mkdir(parents=True)
    (root / "ry" / "alpha" / "mine.txt").write_text("a folder of mine\n")
    (root / "rz").mkdir()
    (root / "rz" / "index.md").write_text("# my index\n")
    (root / "wb_true.toml").write_text(WASHOUT.replace("gain = { value = 0.6,", "gain = { value = true,", 1))
    (root / "wb_bom.toml").write_bytes(b"\xef\xbb\xbf" + WASHOUT.encode())
    (root / "wb_crlf.toml").write_bytes(WASHOUT.replace("\n", "\r\n").encode())
    (root / "wb_utf16.toml").write_bytes(WASHOUT.encode("utf-16"))
    (root / "wb_gz.toml").write_bytes(gzip.compress(WASHOUT.encode()))
    lynx = (MODELS / "lynx.toml").read_text()
    (root / "model_true.toml").write_text(lynx.replace("value = 4313.7", "value = true", 1))
    (root / "model_binary.toml").write_bytes(b"\x00\x01\x02" * 100)
    previous = os.umask(UMASK)
    try:
        cwd = os.getcwd()
        os.chdir(root)
        original = dict(reports.REPORTS)
        reports.REPORTS.clear()
        reports.REPORTS.update(FAKE_REPORTS)
        try:
            reports.build_reports(["alpha", "beta"], "R", progress=False)  # an earlier complete report
        finally:
            reports.REPORTS.clear()
            reports.REPORTS.update(original)
            os.chdir(cwd)
    finally:
        os.umask(previous)
    return root


@pytest.fixture
def work(template, tmp_path, monkeypatch):
    folder = tmp_path / "w"
    shutil.copytree(template, folder, symlinks=True)
    for link in ("broken.csv",):  # absolute links point into the copy
        (folder / link).unlink()
        (folder / link).symlink_to(folder / "nowhere.csv")
    monkeypatch.chdir(folder)
    monkeypatch.setattr(reports, "REPORTS", dict(FAKE_REPORTS))
    previous = os.umask(UMASK)
    yield folder
    os.umask(previous)


def _state(root):
    """{relative path: (kind, mode, content digest or link target)} of everything under root."""
    state = {}
    for folder, dirs, files in os.walk(root):
        for name in dirs + files:
            path = Path(folder) / name
            rel = str(path.relative_to(root))
            if path.is_symlink():
                state[rel] = ("link", None, os.readlink(path))
            elif path.is_dir():
                state[rel] = ("dir", path.stat().st_mode & 0o777, None)
            else:
                state[rel] = ("file", path.stat().st_mode & 0o777, hashlib.sha256(path.read_bytes()).hexdigest())
    return state


def _run(argv):
    try:
        return main(argv)
    except SystemExit as exc:
        return exc.code


# Patches a case may need: name -> function(monkeypatch).
def _rename_fails_for(name):
    def patch(monkeypatch):
        real = os.replace

        def replace(src, dst, *args, **kwargs):
            if Path(dst).name == name and ".part" in Path(src).name:
                raise PermissionError(13, "Permission denied", str(dst))
            return real(src, dst, *args, **kwargs)

        monkeypatch.setattr(outputs.os, "replace", replace)

    return patch


def _disk_full(monkeypatch):
    import rotorcue.traces as traces

    def full(*args, **kwargs):
        raise OSError(28, "No space left on device", "t_out.csv")

    monkeypatch.setattr(traces.np, "savetxt", full)


def _figure_fails(monkeypatch):
    import rotorcue.plots as plots

    def broken(*args, **kwargs):
        raise RotorcueError("figure failed")

    monkeypatch.setattr(plots, "draw_mte", broken)


PATCHES = {
    "rename-beta-fails": _rename_fails_for("beta"),
    "rename-index-fails": _rename_fails_for("index.md"),
    "disk-full": _disk_full,
    "figure-fails": _figure_fails,
}

# (arguments, exit status, text the one stderr line names (None: success), patch)
CASES = [
    # 1. a failure never destroys what was there
    # several reports in one process (--workers 1), and side by side in two (spawned: slower)
    ("report alpha boom --out R --workers 1", 2, "boom", None),
    ("report boom alpha --out R --workers 1", 2, "boom", None),
    ("report alpha beta --out R --workers 1", 2, "Permission denied", "rename-beta-fails"),
    ("report alpha --out R", 2, "Permission denied", "rename-index-fails"),
    ("report alpha interrupted --out R --workers 1", 130, "interrupted", None),
    ("report alpha boom --out R --workers 2", 2, "boom", None),
    ("report alpha interrupted --out R --workers 2", 130, "interrupted", None),
    ("report alpha beta --out R --workers 2", 2, "Permission denied", "rename-beta-fails"),
    ("report alpha --out R --workers 0", 2, "--workers", None),
    ("report alpha --out R --workers two", 2, "--workers", None),
    ("report alpha --out R --workers 100000", 2, "workers", None),
    ("report alpha --out R --workers 1 --workers 2", 2, "--workers", None),
    ("report interrupted --out new_folder/sub", 130, "interrupted", None),
    ("report boom --out new_folder", 2, "boom", None),
    ("mte takeoff-abort --out old.csv --plot fig.png", 2, "figure failed", "figure-fails"),
    ("mca simulate --input t.csv --out t_out.csv", 2, "No space left", "disk-full"),
    ("mca simulate --input t.csv --out old.csv", 2, "No space left", "disk-full"),
    # 2. outputs are ordinary files: nothing overwritten that is not rotorcue's, no input
    ("report alpha --out rx", 2, "--out alpha", None),
    ("report alpha --out ry", 2, "--out alpha", None),
    ("report alpha --out rz", 2, "index.md", None),
    ("report alpha --out t.csv", 2, "--out", None),
    ("mca simulate --input t.csv --out t.csv", 2, "input", None),
    ("mca simulate --input t.csv --out link_t.csv", 2, "input", None),
    ("mca simulate --input link_t.csv --out t.csv", 2, "input", None),
    ("mca simulate --input t.csv --out t.csv --force", 2, "input", None),
    ("mca simulate --input t.csv --out link_full.csv", 2, "/dev/full", None),
    ("mca simulate --input t.csv --out broken.csv", 2, "broken link", None),
    ("mca simulate --input t.csv --out notes.csv", 2, "--force", None),
    ("mca simulate --input t.csv --out R", 2, "--out", None),
    ("omct --tests 6 --method analytic --plot notes.png", 2, "--plot", None),
    ("omct --tests 6 --method analytic --plot R", 2, "--plot", None),
    ("criteria --plot notes.png", 2, "--plot", None),
    ("spectrum t.csv --plot notes.png", 2, "--plot", None),
    ("mte hover --out old.csv --plot link_trace.png", 2, "--plot", None),
    ("mte hover --out notes.csv", 2, "--out", None),
    ("plot trim --out notes.png", 2, "--out", None),
    ("optimise --trace t.csv --param surge.omega_n=0.1:3 --save notes.toml", 2, "--save", None),
    ("omct --tests 6 --method analytic --force", 2, "--force", None),
    # replacing what rotorcue made is fine, --force replaces the rest (never an input)
    ("omct --tests 6 --method analytic --plot made.png", 0, None, None),
    ("omct --tests 6 --method analytic --plot link_made.png", 0, None, None),
    ("omct --tests 6 --method analytic --plot notes.png --force", 0, None, None),
    ("omct --tests 6 --method analytic --plot new.svg", 0, None, None),
    ("mca simulate --input t.csv --out old.csv", 0, None, None),
    ("mca simulate --input t.csv --out notes.csv --force", 0, None, None),
    ("report alpha --out R", 0, None, None),
    ("report alpha --out rx --force", 0, None, None),
    ("report beta --out new_reports", 0, None, None),
    # 3. every size bounded before any work
    ("omct --tests 6 --method time --settle-time 1e6", 2, "settle_time", None),
    (
        "sweep --param surge.omega_n --values 1 2 3 4 5 6 7 8 --method time --settle-time 5e4",
        2,
        "would take about",
        None,
    ),
    ("sweep --param surge.omega_n --values 1 2 --method time --settle-time 1e6", 2, "values", None),
    ("sweep --param surge.omega_n --values 1 --workers 100000 --tests 6 --method analytic", 2, "workers", None),
    ("spectrum t.csv --resample 1e9", 2, "--resample", None),
    ("mca simulate --input t.csv --out o.csv --resample 1e10", 2, "--resample", None),
    ("tailored --trace t.csv --resample 1e12 --method analytic", 2, "--resample", None),
    ("optimise --trace t.csv --param surge.omega_n=0.1:3 --maxiter 1000000", 2, "maxiter", None),
    ("optimise --trace t.csv --param surge.omega_n=0.1:3 --popsize 10000000", 2, "maxiter", None),
    ("tailored --mte hover --seed " + " ".join(map(str, range(2000))), 2, "--seed", None),
    ("amplitude --amplitudes " + " ".join(f"{0.01 + 1e-4 * k:.4f}" for k in range(6000)), 2, "amplitudes", None),
    # 4. readers take what users have
    ("spectrum t.csv.gz", 0, None, None),
    ("spectrum bom.csv", 0, None, None),
    ("spectrum crlf.csv", 0, None, None),
    ("mca simulate --input t.csv.gz --out o.csv", 0, None, None),
    ("mca simulate --input bom.csv --out o.csv", 0, None, None),
    ("mca show --mca wb_bom.toml", 0, None, None),
    ("mca show --mca wb_crlf.toml", 0, None, None),
    ("mca show --mca wb_gz.toml", 0, None, None),
    ("spectrum utf16.csv", 2, "UTF-16", None),
    ("spectrum binary.csv", 2, "binary", None),
    ("spectrum damaged.csv.gz", 2, "damaged gzip", None),
    ("spectrum latin1.csv", 2, "UTF-8", None),
    ("mca simulate --input utf16.csv --out o.csv", 2, "utf16.csv", None),
    ("tailored --trace binary.csv --method analytic", 2, "binary.csv", None),
    ("mca show --mca wb_utf16.toml", 2, "UTF-16", None),
    ("trim --model model_binary.toml", 2, "binary", None),
    # 5. values are the type they claim; single-valued options once; no ignored option
    ("mca show --mca wb_true.toml", 2, "roll.gain", None),
    ("trim --model model_true.toml", 2, "mass", None),
    ("mca show --set surge.omega_n=true", 2, "surge.omega_n", None),
    ("omct --structure uncompensated --structure reid-nahon --tests 6 --method analytic", 2, "--structure", None),
    ("omct --mca paper --mca srs_reference --tests 6 --method analytic", 2, "--mca", None),
    ("omct --tests 1 --tests 6 --method analytic", 2, "--tests", None),
    ("omct --method analytic --method time --tests 6", 2, "--method", None),
    ("omct --json --json --tests 6 --method analytic", 2, "--json", None),
    ("mte hover --seed 1 --seed 2", 2, "--seed", None),
    ("trim --speed 10 --speed 20", 2, "--speed", None),
    ("explore --port 1 --port 2", 2, "--port", None),
    ("mca simulate --input t.csv --out o.csv --pilot-offset 1e9 0 0", 2, "--pilot-offset", None),
    ("mca simulate --input t.csv --out o.csv --pilot-offset 0 0 11", 2, "--pilot-offset", None),
    ("omct --method analytic --settle-time 5 --tests 6", 2, "--settle-time", None),
    ("omct --method analytic --stroke-limit --tests 6", 2, "--stroke-limit", None),
    ("sweep --param surge.omega_n --values 1 --tailored hover --tests 6", 2, "--tests", None),
    ("sweep --param surge.omega_n --values 1 --tailored hover --amplitude-scale 2", 2, "--amplitude-scale", None),
    ("sweep --param surge.omega_n --values 1 --seed 3 --tests 6", 2, "--seed", None),
    ("sweep --param surge.omega_n --values 1 --model lynx-6dof --tests 6", 2, "--model", None),
    ("tailored --trace t.csv --seed 3", 2, "--seed", None),
    ("tailored --trace t.csv --model lynx-6dof", 2, "--model", None),
    ("tailored --mte hover --fit nearest --sections 5", 2, "--sections", None),
    ("tailored --mte hover --method analytic --stroke-limit", 2, "--stroke-limit", None),
    ("tune --trace t.csv --seed 2 --param surge.omega_n --values 1", 2, "--seed", None),
    ("optimise --trace t.csv --model lynx-6dof --param surge.omega_n=0.1:3", 2, "--model", None),
    ("tailored --mte hover --model lynx-6dof --window bogus --method analytic", 2, "window", None),
    ("omct --tests 6 --cross-output acceleration --method analytic", 2, "--cross-output", None),
    ("omct --tests 6 --test1-surge zero --method analytic", 2, "--test1-surge", None),
    ("mte takeoff-abort --seed 3", 2, "--seed", None),
    ("plot trim --out fig.png --geometry notes.toml", 2, "--geometry", None),
    ("plot motion-space --out fig.png --model lynx-6dof", 2, "--model", None),
    ("sweep --param surge.omega_n --values 1 --dask tcp://127.0.0.1:1 --workers 2 --tests 6", 2, "--workers", None),
    ("optimise --mte hover --param surge.omega_n=0.1:3 --stroke-margin 1.5", 2, "--stroke-margin", None),
    # 7. messages give the real reason and the fix
    ("mte pirouette", 2, "--model lynx-6dof", None),
    ("tailored --mte lateral-reposition", 2, "--model lynx-6dof", None),
    ("tune --mte hover --test 3 --param surge.omega_n --values 1", 2, "pitch, surge, heave", None),
]


@pytest.mark.parametrize("argv, code, named, patch", CASES, ids=[c[0][:80] for c in CASES])
def test_command_line_rule(work, monkeypatch, capsys, argv, code, named, patch):
    if patch:
        PATCHES[patch](monkeypatch)
    before = _state(work)
    status = _run(argv.split())
    err = capsys.readouterr().err
    assert status == code, err
    after = _state(work)
    assert not [p for p in after if any(part.startswith(".") for part in Path(p).parts)], after
    if named is None:
        assert "Traceback" not in err
        for path, (kind, mode, _) in after.items():
            if path not in before and kind != "link":  # new outputs: the umask's modes
                assert mode == (0o750 if kind == "dir" else 0o640), (path, oct(mode))
        changed = {p for p in before if after.get(p) != before[p]}
        named_outputs = {a for a in argv.split()} | {
            os.readlink(work / a) for a in argv.split() if (work / a).is_symlink()
        }
        assert all(p.split("/")[0] in named_outputs for p in changed), changed  # only what the command names
        return
    lines = err.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in err, err
    assert named in lines[0], lines[0]
    assert after == before  # what existed is unchanged, nothing new is left


def test_the_table_has_80_cases_across_the_rules():
    assert len(CASES) >= 80
    codes = {c[1] for c in CASES}
    assert codes >= {0, 2, 130}


def test_a_successful_report_replaces_only_its_own_folders(work, capsys):
    """Rebuilding alpha leaves beta (built earlier) as it was and lists both in the index."""
    beta = _state(work / "R" / "beta")
    assert _run(["report", "alpha", "--out", "R"]) == 0
    assert "alpha, rebuilt" in (work / "R" / "alpha" / "index.md").read_text()
    assert _state(work / "R" / "beta") == beta
    index = (work / "R" / "index.md").read_text()
    assert "alpha/index.md" in index and "beta/index.md" in index


def test_writing_through_a_link_keeps_the_link(work, capsys):
    assert _run(["omct", "--tests", "6", "--method", "analytic", "--plot", "link_made.png"]) == 0
    assert (work / "link_made.png").is_symlink() and os.readlink(work / "link_made.png") == "made.png"
    assert outputs.made_by_rotorcue(work / "made.png")


def test_figure_stamps_are_recognised_per_format(tmp_path):
    """Every format with a metadata field carries the stamp; one without it (jpg) does not, so
    replacing it takes --force."""
    import matplotlib.pyplot as plt

    from rotorcue.plots import save

    for suffix in ("png", "svg", "pdf", "eps", "ps"):
        fig, ax = plt.subplots()
        save(ax, tmp_path / f"f.{suffix}")
        assert outputs.made_by_rotorcue(tmp_path / f"f.{suffix}"), suffix
    (tmp_path / "user.svg").write_text("<svg>mine</svg>")
    assert not outputs.made_by_rotorcue(tmp_path / "user.svg")


def _signalled(argv, folder, signals, wait_for):
    """Start ``rotorcue argv`` in ``folder``, send ``signals`` once ``wait_for(folder)`` holds."""
    process = subprocess.Popen(
        [sys.executable, "-c", "import sys; from rotorcue.cli import main; sys.exit(main())", *argv],
        cwd=folder,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    deadline = time.monotonic() + 60
    while not wait_for(folder) and time.monotonic() < deadline and process.poll() is None:
        time.sleep(0.02)
    for number in signals:
        process.send_signal(number)
        time.sleep(0.05)
    out, err = process.communicate(timeout=60)
    return process.returncode, err


def _hidden(folder):
    return [p for p in Path(folder).rglob(".*")]


@pytest.mark.parametrize(
    "signals, code",
    [([signal.SIGTERM], 143), ([signal.SIGINT], 130), ([signal.SIGINT, signal.SIGINT], 130), ([signal.SIGHUP], 129)],
    ids=["SIGTERM", "SIGINT", "SIGINT twice", "SIGHUP"],
)
def test_a_signal_during_a_report_leaves_the_old_one_and_nothing_hidden(tmp_path, signals, code):
    """The real criteria report, interrupted while it builds (its .part folder exists): the
    status is 128 + the signal, the earlier report folder is as it was, nothing hidden is left."""
    (tmp_path / "R" / "criteria").mkdir(parents=True)
    (tmp_path / "R" / "criteria" / "build.json").write_text('{"quick": true}\n')
    (tmp_path / "R" / "criteria" / "index.md").write_text("# the old one\n")
    before = _state(tmp_path)
    status, err = _signalled(
        ["report", "criteria", "--out", "R", "--quick"], tmp_path, signals, lambda f: bool(_hidden(f / "R"))
    )
    assert status == code, err
    assert "Traceback" not in err and "interrupted" in err, err
    assert _hidden(tmp_path) == []
    assert _state(tmp_path) == before


def _processes_in(folder):
    """Processes (other than this one) whose working folder is ``folder`` (Linux /proc)."""
    found = []
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit() and int(entry.name) != os.getpid():
            try:
                if Path(os.readlink(entry / "cwd")) == Path(folder):
                    found.append(int(entry.name))
            except OSError:
                continue
    return found


@pytest.mark.slow  # builds two real reports in two spawned workers
@pytest.mark.skipif(not Path("/proc/self/cwd").exists(), reason="needs Linux /proc to find the workers")
@pytest.mark.parametrize("number, code", [(signal.SIGTERM, 143), (signal.SIGINT, 130)], ids=["SIGTERM", "SIGINT"])
def test_a_signal_during_a_parallel_build_stops_the_workers_and_leaves_the_old_reports(tmp_path, number, code):
    """Two real reports built by two worker processes, signalled once a worker has written into
    its staged folder: the status is 128 + the signal, the earlier report is as it was, nothing
    hidden is left, and no worker outlives the command (none still works in its folder)."""
    (tmp_path / "R" / "criteria").mkdir(parents=True)
    (tmp_path / "R" / "criteria" / "build.json").write_text('{"quick": true}\n')
    (tmp_path / "R" / "criteria" / "index.md").write_text("# the old one\n")
    before = _state(tmp_path)

    def writing(folder):
        return any(p.is_file() for part in _hidden(folder / "R") if part.is_dir() for p in part.iterdir())

    argv = ["report", "omct-verification", "criteria", "--out", "R", "--quick", "--workers", "2"]
    status, err = _signalled(argv, tmp_path, [number], writing)
    assert status == code, err
    assert "Traceback" not in err and "interrupted" in err, err
    deadline = time.monotonic() + 10
    while _processes_in(tmp_path) and time.monotonic() < deadline:
        time.sleep(0.1)
    assert _processes_in(tmp_path) == []
    assert _hidden(tmp_path) == []
    assert _state(tmp_path) == before


SIGNAL_AS_IMPORT_ERROR = """
import os, signal, sys, time
from rotorcue import reports
from rotorcue.cli import main
from rotorcue.interrupts import Interrupted

def build(report, quick=False, progress=None):
    report.text("begun")
    try:  # what a C extension's initialisation makes of the signal's exception
        os.kill(os.getpid(), signal.SIGTERM)
        time.sleep(5)
    except Interrupted:
        raise ImportError("initialization failed") from None

reports.REPORTS["fake"] = reports.Report("Fake", build, 0)
sys.exit(main(["report", "fake", "--out", "R", "--workers", "1"]))
"""


def test_a_signal_that_comes_back_as_another_error_is_still_the_signal(tmp_path):
    """A signal during a C extension's import surfaces as ImportError (seen in CI: SIGHUP while
    matplotlib's Agg backend initialised): the status is still 128 + the signal, one line, no
    traceback, nothing left."""
    process = subprocess.run(
        [sys.executable, "-c", SIGNAL_AS_IMPORT_ERROR], cwd=tmp_path, capture_output=True, text=True, timeout=60
    )
    assert process.returncode == 143, process.stderr
    assert process.stderr.strip() == "rotorcue: interrupted (SIGTERM); no partial output left"
    assert list(tmp_path.iterdir()) == []


def test_a_signal_before_any_output_exists_leaves_no_folder(tmp_path):
    status, err = _signalled(
        ["report", "criteria", "--out", "fresh", "--quick"],
        tmp_path,
        [signal.SIGTERM],
        lambda f: (f / "fresh").exists(),
    )
    assert status == 143, err
    assert list(tmp_path.iterdir()) == []


@pytest.mark.slow  # two explorer servers started, each flying its task
def test_the_explorer_stopped_by_a_signal_exits_with_it(tmp_path):
    pytest.importorskip("panel")
    for number, code in ((signal.SIGINT, 130), (signal.SIGTERM, 143)):
        process = subprocess.Popen(
            [sys.executable, "-c", "import sys; from rotorcue.cli import main; sys.exit(main())", "explore"],
            cwd=tmp_path,
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            text=True,
        )
        line = ""
        deadline = time.monotonic() + 60
        while "rotorcue explorer at" not in line and time.monotonic() < deadline:
            line = process.stdout.readline()
        process.send_signal(number)
        _, err = process.communicate(timeout=30)
        assert process.returncode == code, err
        assert "Traceback" not in err


def test_a_port_in_use_is_named(tmp_path, monkeypatch, capsys):
    pytest.importorskip("panel")
    import socket

    monkeypatch.chdir(tmp_path)
    with socket.socket() as taken:
        taken.bind(("127.0.0.1", 0))
        taken.listen()
        port = taken.getsockname()[1]
        assert _run(["explore", "--port", str(port)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and f"--port = {port}" in err[0] and "in use" in err[0], err


def test_the_optimiser_with_a_wide_margin_finishes(tmp_path, monkeypatch, capsys):
    """--stroke-margin 0.9 (any margin below 1 is valid): scipy may find no feasible member in a
    generation and evaluate an empty population; the search goes on and reports a result."""
    monkeypatch.chdir(tmp_path)
    argv = "optimise --mte takeoff-abort --param surge.omega_n=0.1:3 --stroke-margin 0.9 --maxiter 2 --popsize 4"
    assert _run(argv.split()) == 0, capsys.readouterr().err


def test_oversized_sections_are_reduced_before_any_work(tmp_path, monkeypatch, capsys):
    """--sections 1e9 would loop a billion times; the estimator starts at what the record can hold."""
    monkeypatch.chdir(tmp_path)
    start = time.perf_counter()
    assert _run(["tailored", "--mte", "hover", "--sections", "1000000000", "--method", "analytic"]) == 0
    assert "sections would hold fewer than 3 FFT points" in capsys.readouterr().out
    assert time.perf_counter() - start < 60


# Library calls: (the call, the argument the message names).
W = rc.load_washout("paper")
LYNX, LYNX6 = rc.helicopter("lynx"), rc.helicopter("lynx-6dof")
LIBRARY = [
    (lambda: rc.fly("hover", turbulence="no"), "turbulence"),
    (lambda: rc.fly("hover", turbulence=1), "turbulence"),
    (lambda: rc.fly("nothing"), "task"),
    (lambda: rc.fly("pirouette"), "task"),
    (lambda: rc.fly("hover", seed=-1), "seed"),
    (lambda: rc.fly("hover", seed=1.5), "seed"),
    (lambda: rc.fly("hover", seed=True), "seed"),
    (lambda: rc.fly("hover", model="lynx"), "model"),
    (lambda: rc.omct(W, tests=[6, 6]), "tests"),
    (lambda: rc.omct(W, tests=[True]), "tests"),
    (lambda: rc.omct(W, tests=6), "tests"),
    (lambda: rc.omct(W, tests="6"), "tests"),
    (lambda: rc.omct(W, tests=[]), "tests"),
    (lambda: rc.omct(W, tests=[11]), "tests"),
    (lambda: rc.omct("paper"), "washout"),
    (lambda: rc.omct(W, method="fast"), "method"),
    (lambda: rc.omct(W, tests=[6], amplitude_scale=0), "amplitude_scale"),
    (lambda: rc.omct(W, tests=[6], amplitude_scale=True), "amplitude_scale"),
    (lambda: rc.omct(W, tests=[6], amplitude_scale=float("nan")), "amplitude_scale"),
    (lambda: rc.omct(W, tests=[6], stroke_limit="yes"), "stroke_limit"),
    (lambda: rc.omct(W, tests=[6], method="time", settle_time=1e6), "settle_time"),
    (lambda: rc.omct(W, tests=[6], method="time", settle_time=-1), "settle_time"),
    (lambda: rc.omct(W, tests=[6], method="time", settle_time=True), "settle_time"),
    (lambda: rc.omct_batch([W], tests=[6], amplitude_scale=0), "amplitude_scale"),
    (lambda: rc.omct_batch([W], tests=[6], workers=0), "workers"),
    (lambda: rc.omct_batch([W], tests=[6], workers=True), "workers"),
    (lambda: rc.omct_batch([], tests=[6]), "settings"),
    (lambda: rc.omct_batch(["paper"], tests=[6]), "settings"),
    (lambda: rc.linearise(LYNX, rc.trim(LYNX6, 20)), "point"),
    (lambda: rc.linearise(LYNX6, rc.trim(LYNX, 20)), "point"),
    (lambda: rc.trim(LYNX, speed=True), "speed"),
    (lambda: rc.trim(LYNX6, speed=True), "speed"),
    (lambda: rc.trim(LYNX6, speed=10, climb_rate=True), "climb_rate"),
    (lambda: rc.trim("lynx", speed=10), "model"),
    (lambda: rc.helicopter(5), "model"),
    (lambda: rc.load_washout("paper", overrides={"surge.omega_n": True}), "surge.omega_n"),
    (lambda: rc.tailored_omct({}, W), "trace"),
    (lambda: rc.tailored_omct({"t": [0, 1]}, W), "trace"),
    (lambda: rc.tailored_omct({"t": np.arange(10.0), "specific_force_x": np.zeros(5)}, W), "trace"),
    (lambda: rc.tailored_omct(rc.fly("hover"), "paper"), "washout"),
    (lambda: rc.tailored_omct(_STILL_TRACE, W, window="bogus"), "window"),  # before any work
    (lambda: rc.tailored_omct(_STILL_TRACE, W, window=True), "window"),
]


_T = np.arange(0.0, 60.0, 0.01)
_STILL_TRACE = {"t": _T, "specific_force_x": 0 * _T, "specific_force_z": 0 * _T - 9.81, "pitch_acceleration": 0 * _T}


def _motion_offset():
    from rotorcue.cueing.hexapod import load_geometry
    from rotorcue.cueing.motion import simulate_motion

    t = np.arange(0, 1, 0.01)
    simulate_motion(W, load_geometry(), t, {"specific_force_x": np.zeros_like(t)}, pilot_offset=(0, 0, 1e9))


def _sweep_twice():
    from rotorcue.omct.sweep import run_sweep

    run_sweep(W, "surge.omega_n", [1.0, 1.0], tests=[6], method="analytic", workers=1)


def _table_with_true(tmp_path):
    from rotorcue.omct.definitions import load_signal_table

    text = (MODELS / "omct_icao.toml").read_text().replace("value = 10.0", "value = true", 1)
    (tmp_path / "table.toml").write_text(text)
    load_signal_table(tmp_path / "table.toml")


def _regions_with_true(tmp_path):
    from rotorcue.omct.criteria import load_regions

    text = (MODELS / "sinacori_schroeder.toml").read_text()
    (tmp_path / "regions.toml").write_text(text.replace("gain_max = 1.0", "gain_max = true", 1))
    load_regions(tmp_path / "regions.toml")


LIBRARY += [
    (_motion_offset, "pilot_offset"),
    (_sweep_twice, "values"),
]


@pytest.mark.parametrize("call, named", LIBRARY, ids=[f"{k}-{n}" for k, (_, n) in enumerate(LIBRARY)])
def test_library_refuses_plain_mistakes(call, named):
    with pytest.raises(ValueError) as caught:
        call()
    assert isinstance(caught.value, RotorcueError), type(caught.value)
    assert named in str(caught.value), str(caught.value)


@pytest.mark.parametrize("load", [_table_with_true, _regions_with_true])
def test_a_boolean_is_not_a_number_in_any_file(tmp_path, load):
    with pytest.raises(RotorcueError, match="True"):
        load(tmp_path)


def test_task_refusals_name_the_tasks_each_model_flies():
    """The refusal is built from the flights' own task lists, so it cannot go stale."""
    from rotorcue.mte.flight import check_task, flight_of

    for model in (LYNX, LYNX6):
        flown = set(flight_of(model).tasks)
        for task in rc.TASKS if hasattr(rc, "TASKS") else ("hover", "takeoff-abort", "lateral-reposition", "pirouette"):
            if task in flown:
                check_task(model, task)
                continue
            with pytest.raises(RotorcueError) as caught:
                check_task(model, task)
            message = str(caught.value)
            assert all(name in message for name in flown), message
