"""Regenerable reports: ``rotorcue report [NAME ...|all] [--out reports/] [--quick]``."""

from ..progress import ProgressBar
from . import heli, mte, mte_sixdof, omct, simulator, tailored, tuning
from .builder import ReportBuilder

REPORTS = {
    "heli-trim-derivatives": ("Lynx and Bo105 trim, derivatives and modes against Padfield", heli.build, 11),
    "omct-verification": ("OMCT verification: ten tests, analytic and time domain", omct.build_verification, 2),
    "omct-sensitivity": ("OMCT sensitivity: settings, amplitude, test-1 surge input", omct.build_sensitivity, 4),
    "mte": ("Mission task elements: take-off & abort, hover", mte.build, 2),
    "mte-6dof": (
        "Mission task elements of the 6-DOF Lynx: hover, take-off & abort, lateral reposition, pirouette",
        mte_sixdof.build,
        5,
    ),
    "tailored-omct": ("The tailored OMCT", tailored.build, 4),
    "criteria": ("Sinacori-Schroeder criteria", omct.build_criteria, 0),
    "omct-simulator": ("Running the OMCT on your simulator: signals, recordings, delay and noise", simulator.build, 3),
    "tuning": ("Washout tuning by optimisation", tuning.build, 2),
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


def build_reports(names, out_dir, quick=False, progress=None, force=False):
    """Build reports and ``index.md`` listing all; return the written index paths.

    Each report is built into a temporary folder; all of them and the index are put in place
    together when every report asked for is complete (:func:`rotorcue.outputs.transaction`), so
    an interrupted or failing build leaves the previous reports as they were. A folder in the way
    that rotorcue did not make (no ``build.json``) is refused unless ``force``.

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
    """
    import json
    from pathlib import Path

    from ..errors import RotorcueError, out_of_range
    from ..outputs import atomic_folder, atomic_path, check_folder_replaceable, check_replaceable, transaction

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
    total = sum(REPORTS[n][2] + 1 for n in names)
    written = []
    with transaction() as outputs, ProgressBar(total, "reports", show=progress) as bar:
        outputs.make_folder(out)  # removed again if the build fails and leaves it empty
        for name in names:
            title, build, _ = REPORTS[name]
            with atomic_folder(out / name) as folder:
                report = ReportBuilder(name, title + (" (quick build)" if quick else ""), folder.parent, folder=folder)
                build(report, quick=quick, progress=bar.update)
                report.write()
                (folder / BUILD_FILE).write_text(json.dumps({"quick": bool(quick)}) + "\n")
            written.append(out / name / "index.md")
            bar.update()
        lines = ["# rotorcue reports", "", "Regenerate with `rotorcue report all` (add `--quick` for a smoke run).", ""]
        lines += [
            f"- [{REPORTS[n][0]}]({n}/index.md)" for n in REPORTS if n in names or (out / n / "index.md").exists()
        ]
        with atomic_path(out / "index.md") as temporary:
            temporary.write_text("\n".join(lines) + "\n")
    return written
