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


# A README command that builds a report carries the slow marker (its definition: report builds).
PARAMS = [pytest.param(a, marks=pytest.mark.slow) if a[0] == "report" else a for a in COMMANDS]


@pytest.mark.parametrize("argv", PARAMS, ids=[" ".join(a[:2]) for a in COMMANDS])
def test_readme_command_runs_with_and_without_json(workdir, monkeypatch, capsys, argv):
    monkeypatch.chdir(workdir)
    for variant in (argv, _toggled(argv)):
        assert main(variant) == 0, (variant, capsys.readouterr().err)
        out = capsys.readouterr().out
        assert out.strip(), variant
        if "--json" in variant:
            import json

            json.loads(out)
