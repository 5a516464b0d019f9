"""Regenerable reports: ``rotorcue report [NAME ...|all] [--out reports/] [--quick]``."""

from collections.abc import Callable
from typing import NamedTuple

from ..progress import ProgressBar
from . import heli, mte, mte_sixdof, omct, simulator, tailored, tuning
from .builder import ReportBuilder


class Report(NamedTuple):
    """One report of :data:`REPORTS`."""

    title: str
    build: Callable  #: ``build(report, quick=False, progress=None)`` fills a ReportBuilder
    steps: int  #: progress-bar steps the build reports
    seconds: float = 0.0
    """Its full build's time in one process (2-core machine, 2026-12-24): a parallel build starts
    the longest first, so that its workers finish together (not a limit, only an order)."""


REPORTS = {
    "heli-trim-derivatives": Report("Lynx and Bo105 trim, derivatives and modes against Padfield", heli.build, 12, 9.6),
    "omct-verification": Report(
        "OMCT verification: ten tests, analytic and time domain", omct.build_verification, 2, 3.3
    ),
    "omct-sensitivity": Report(
        "OMCT sensitivity: settings, amplitude, test-1 surge input", omct.build_sensitivity, 4, 9.8
    ),
    "mte": Report("Mission task elements: take-off & abort, hover", mte.build, 2, 4.4),
    "mte-6dof": Report(
        "Mission task elements of the 6-DOF Lynx: hover, take-off & abort, lateral reposition, pirouette",
        mte_sixdof.build,
        5,
        10.3,
    ),
    "tailored-omct": Report("The tailored OMCT", tailored.build, 4, 18.7),
    "criteria": Report("Sinacori-Schroeder criteria", omct.build_criteria, 0, 1.5),
    "omct-simulator": Report(
        "Running the OMCT on your simulator: signals, recordings, delay and noise", simulator.build, 3, 8.3
    ),
    "tuning": Report("Washout tuning by optimisation", tuning.build, 2, 15.6),
}


BUILD_FILE = "build.json"  # {"quick": bool}: what kind of build a report folder holds


def _build_kind(folder):
    """ "quick" or "full" from a report folder's ``build.json`` (None: none there)."""
    import json

    from ..errors import RotorcueError

    path = folder / BUILD_FILE
    if not path.is_file():
        return None
    try:
        return "quick" if json.loads(path.read_text()).get("quick", True) else "full"
    except (ValueError, AttributeError, OSError):
        raise RotorcueError(
            f"--out: {str(path)!r} is damaged (not rotorcue's JSON); valid: --force to rebuild the folder"
        ) from None


def _build_into(name, entry, folder, quick, progress=None):
    """Build report ``name`` (its ``REPORTS`` entry) into ``folder``, its staged temporary folder."""
    import json

    title, build = entry.title, entry.build
    report = ReportBuilder(name, title + (" (quick build)" if quick else ""), folder.parent, folder=folder)
    build(report, quick=quick, progress=progress)
    report.write()
    (folder / BUILD_FILE).write_text(json.dumps({"quick": bool(quick)}) + "\n")


def _worker_start():
    """A report worker: figures to files only (Agg), and SIGINT and SIGHUP left to the parent,
    which stops the workers itself (SIGTERM) before it removes what they were writing."""
    import os
    import signal

    os.environ["MPLBACKEND"] = "Agg"
    for signum in (signal.SIGINT, signal.SIGHUP):
        signal.signal(signum, signal.SIG_IGN)


def _build_job(name, entry, folder, quick):
    """Worker: one report into its staged folder, its files whole or absent."""
    from pathlib import Path

    from ..outputs import transaction

    with transaction():
        _build_into(name, entry, Path(folder), quick)
    return name


def _build_parallel(names, folders, quick, workers, bar):
    """Build ``names`` into ``folders`` in ``workers`` fresh processes (spawned: nothing of this
    process's state is shared but the report entries sent), the longest first
    (:attr:`Report.seconds`: longest-processing-time scheduling, which on the 2-core machine
    ends ``report all`` 41 s after its start where the table's order ended it at 48 s). A
    failure in a worker is raised here as it was raised there, as soon as it comes; a failure or
    a signal here stops every worker before the caller removes the folders."""
    import multiprocessing
    from concurrent.futures import FIRST_EXCEPTION, wait

    from ..workers import process_pool, stop_workers

    pool = process_pool(min(workers, len(names)), multiprocessing.get_context("spawn"), _worker_start, threads=1)
    try:
        longest_first = sorted(names, key=lambda name: -REPORTS[name].seconds)  # stable: ties in the table's order
        jobs = {pool.submit(_build_job, name, REPORTS[name], str(folders[name]), quick): name for name in longest_first}
        pending = set(jobs)
        while pending:
            done, pending = wait(pending, return_when=FIRST_EXCEPTION)
            for job in done:
                job.result()
                bar.update(REPORTS[jobs[job]].steps + 1)
    except BaseException:
        stop_workers(pool)
        raise
    finally:
        pool.shutdown(wait=True, cancel_futures=True)


def build_reports(names, out_dir, quick=False, progress=None, force=False, workers=1):
    """Build reports and ``index.md`` listing all; return the written index paths.

    Each report is built into a temporary folder; all of them and the index are put in place
    together when every report asked for is complete (:func:`rotorcue.outputs.transaction`), so
    an interrupted or failing build leaves the previous reports as they were. A folder in the way
    that rotorcue did not make (no ``build.json``) is refused unless ``force``. With ``workers``
    above 1 the reports are built side by side in that many processes: the same files, byte for
    byte (a test holds a parallel build to the one-process one), each process's math libraries on
    one thread (:func:`rotorcue.workers.single_threaded`).

    Parameters
    ----------
    names : list of str
        Report names, or ``["all"]``.
    out_dir : str or pathlib.Path
    quick : bool
        Fewer points (a smoke test for CI).
    progress : bool or None
        Progress bar (None: on a terminal only).
    force : bool
        Let a quick build replace a full one, and replace what rotorcue did not make.
    workers : int or None
        Processes to build in (None: one per CPU; 1: this process, the default).
    """
    from contextlib import ExitStack
    from pathlib import Path

    from ..budget import check_workers
    from ..errors import RotorcueError, out_of_range
    from ..outputs import atomic_folder, atomic_path, check_folder_replaceable, check_replaceable, transaction
    from ..workers import single_threaded

    workers = check_workers(workers)
    names = list(REPORTS) if names in (None, [], ["all"]) else names
    for name in names:
        if name not in REPORTS:
            raise out_of_range("report", name, " | ".join(["all", *REPORTS]))
    out = Path(out_dir)
    if out.exists() and not out.is_dir():
        raise RotorcueError(f"--out = {str(out)!r} is a file; valid: a folder")
    for name in names:  # before any work: what would be replaced is rotorcue's and removable
        check_folder_replaceable(out / name, f"--out {name}", force=force)
    check_replaceable(out / "index.md", "--out index.md", force=force)
    if quick and not force:
        full = [n for n in names if _build_kind(out / n) == "full"]
        if full:
            raise RotorcueError(
                f"--quick would replace the full build of {full} in {str(out)!r}; valid: another "
                "--out folder, or --force"
            )
    total = sum(REPORTS[n].steps + 1 for n in names)
    with transaction() as outputs, ProgressBar(total, "reports", show=progress) as bar:
        outputs.make_folder(out)  # removed again if the build fails and leaves it empty
        if workers > 1 and len(names) > 1:
            with ExitStack() as folders:
                staged = {name: folders.enter_context(atomic_folder(out / name)) for name in names}
                _build_parallel(names, staged, quick, workers, bar)
        else:
            with single_threaded():  # as each worker of a parallel build: the same bytes (workers.py)
                for name in names:
                    with atomic_folder(out / name) as folder:
                        _build_into(name, REPORTS[name], folder, quick, progress=bar.update)
                    bar.update()
        written = [out / name / "index.md" for name in names]
        lines = ["# rotorcue reports", "", "Regenerate with `rotorcue report all` (add `--quick` for a smoke run).", ""]
        lines += [
            f"- [{REPORTS[n].title}]({n}/index.md)" for n in REPORTS if n in names or (out / n / "index.md").exists()
        ]
        with atomic_path(out / "index.md") as temporary:
            temporary.write_text("\n".join(lines) + "\n")
    return written
