"""Every command the README shows runs, in the README's order (later ones read what earlier ones
wrote), and again with ``--json`` added or removed."""

import re
import shlex
from pathlib import Path

import pytest

from rotorcue.cli import main

ROOT = Path(__file__).parents[1]
README = (ROOT / "README.md").read_text()
COMMANDS = [shlex.split(c)[1:] for c in re.findall(r"^\| `(rotorcue [^`]+)`", README, flags=re.M)]


def _toggled(argv):
    return [a for a in argv if a != "--json"] if "--json" in argv else argv + ["--json"]


@pytest.fixture(scope="module")
def workdir(tmp_path_factory):
    folder = tmp_path_factory.mktemp("readme")
    (folder / "reports").symlink_to(ROOT / "reports")  # the README reads reports/mte/... traces
    return folder


def test_readme_lists_the_commands():
    assert len(COMMANDS) >= 15 and all(COMMANDS)


# Each command as the README writes it, and again with --json toggled. The toggled run and a
# command that builds a report carry the slow marker (its definition: report builds, second runs).
PARAMS = [
    pytest.param(a, toggle, marks=pytest.mark.slow) if a[0] == "report" or toggle else pytest.param(a, toggle)
    for a in COMMANDS
    for toggle in (False, True)
]


@pytest.mark.parametrize(
    "argv, toggle",
    PARAMS,
    ids=[" ".join(a[:2]) + (" --json toggled" if t else "") for a in COMMANDS for t in (False, True)],
)
def test_readme_command_runs_with_and_without_json(workdir, monkeypatch, capsys, argv, toggle):
    monkeypatch.chdir(workdir)
    for variant in [_toggled(argv)] if toggle else [argv]:
        assert main(variant) == 0, (variant, capsys.readouterr().err)
        out = capsys.readouterr().out
        assert out.strip(), variant
        if "--json" in variant:
            import json

            json.loads(out)
