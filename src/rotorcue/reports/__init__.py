"""Regenerable reports: ``rotorcue report [NAME ...|all] [--out reports/] [--quick]``."""
from ..progress import ProgressBar
from . import heli, mte, omct, tailored
from .builder import ReportBuilder

REPORTS = {
    "heli-trim-derivatives": ("Lynx trim, derivatives and modes against Padfield", heli.build, 9),
    "omct-verification": ("OMCT verification: ten tests, analytic and time domain", omct.build_verification, 2),
    "omct-sensitivity": ("OMCT sensitivity: settings, amplitude, test-1 surge input", omct.build_sensitivity, 4),
    "mte": ("Mission task elements: take-off & abort, hover", mte.build, 2),
    "tailored-omct": ("The tailored OMCT", tailored.build, 3),
    "criteria": ("Sinacori-Schroeder criteria", omct.build_criteria, 0),
}


def build_reports(names, out_dir, quick=False, progress=None):
    """Build reports and ``index.md`` listing all; return the written index paths.

    Parameters
    ----------
    names : list of str
        Report names, or ``["all"]``.
    out_dir : str or pathlib.Path
    quick : bool
        Fewer points (a smoke test for CI).
    progress : bool or None
        Progress bar (None: on a terminal only).
    """
    from pathlib import Path

    from ..errors import out_of_range
    names = list(REPORTS) if names in (None, [], ["all"]) else names
    for name in names:
        if name not in REPORTS:
            raise out_of_range("report", name, " | ".join(["all", *REPORTS]))
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    total = sum(REPORTS[n][2] + 1 for n in names)
    written = []
    with ProgressBar(total, "reports", show=progress) as bar:
        for name in names:
            title, build, _ = REPORTS[name]
            report = ReportBuilder(name, title, out)
            build(report, quick=quick, progress=bar.update)
            written.append(report.write())
            bar.update()
    lines = ["# rotorcue reports", "", "Regenerate with `rotorcue report all` (add `--quick` for a smoke run).", ""]
    lines += [f"- [{REPORTS[n][0]}]({n}/index.md)" for n in REPORTS if (out / n / "index.md").exists()]
    (out / "index.md").write_text("\n".join(lines) + "\n")
    return written
