"""Sphinx configuration of rotorcue's documentation: the API reference from the numpydoc
docstrings, the teaching notebooks executed with their outputs (jupytext percent files,
rendered by myst-nb), and the committed reports (markdown with figures and CSV tables).

Build: ``pip install ".[docs]" && sphinx-build -W -b html docs docs/_build/html``.
"""
import shutil
from pathlib import Path

import rotorcue
from rotorcue.reports import REPORTS  # the committed reports, one folder each

HERE = Path(__file__).parent
ROOT = HERE.parent

project = "rotorcue"
author = "the rotorcue developers"
copyright = "2026, the rotorcue developers"
release = version = rotorcue.__version__
extensions = ["sphinx.ext.autodoc", "sphinx.ext.autosummary", "sphinx.ext.intersphinx", "numpydoc", "myst_nb"]
autosummary_generate = True
autodoc_default_options = {"members": True}
numpydoc_show_class_members = False
numpydoc_class_members_toctree = False
numpydoc_xref_param_type = False
source_suffix = {".rst": "restructuredtext", ".md": "myst-nb", ".ipynb": "myst-nb", ".py": "myst-nb"}
nb_custom_formats = {".py": ["jupytext.reads", {"fmt": "py:percent"}]}
nb_execution_mode = "force"
nb_execution_timeout = 300
nb_execution_raise_on_error = True
myst_enable_extensions = ["dollarmath"]
exclude_patterns = ["_build", "conf.py", "**/.ipynb_checkpoints"]
# The theme numpy, scipy and python-control use; the version in the navigation bar and the title.
html_theme = "pydata_sphinx_theme"
html_title = f"rotorcue {version}"
html_theme_options = {
    "logo": {"text": f"rotorcue {version}"},
    "navbar_end": ["theme-switcher", "navbar-icon-links"],
    "secondary_sidebar_items": ["page-toc"],
    "show_toc_level": 2,
}
html_static_path = ["_static"]
html_css_files = ["rotorcue.css"]
suppress_warnings = ["myst.header"]


def _gallery():
    """``gallery.md``: every report figure with its caption and what draws it (the report's
    command and the module holding its drawing code), read from the committed reports."""
    import re

    lines = [
        "# Gallery",
        "",
        "Every figure of the reports, with its caption and the code that draws it: the command",
        "regenerates it, the module holds its drawing code (each figure is a `rotorcue.plots.draw_*`",
        "call that takes `ax=` and returns its axes).",
        "",
    ]
    for name, report in REPORTS.items():
        title, build = report.title, report.build
        text = (ROOT / "reports" / name / "index.md").read_text()
        figures = re.findall(r"!\[([^\]]+)\]\(([^)]+\.png)\)\n\n\*(.+?)\*\n", text, flags=re.S)
        if not figures:
            continue
        lines += [f"## {title}", "", f"`rotorcue report {name}` (code: `{build.__module__}`)", ""]
        for _, path, caption in figures:
            lines += [f"```{{figure}} reports/{name}/{path}", ":width: 90%", "", " ".join(caption.split()), "```", ""]
    (HERE / "gallery.md").write_text("\n".join(lines))


def _copy_generated(app):
    """Copy the notebooks and the committed reports into the source tree (git-ignored), and
    write the gallery from them."""
    notebooks = HERE / "notebooks"
    notebooks.mkdir(exist_ok=True)
    for path in sorted((ROOT / "reports" / "notebooks").glob("*.py")):
        shutil.copy2(path, notebooks / path.name)
    for name in REPORTS:
        target = HERE / "reports" / name
        if target.exists():
            shutil.rmtree(target)
        shutil.copytree(ROOT / "reports" / name, target, ignore=shutil.ignore_patterns("index.html", "build.json"))
    _gallery()


def setup(app):
    app.connect("builder-inited", _copy_generated)
