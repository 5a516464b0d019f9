"""The teaching notebooks: on the public API only, each drawing figures, each running as a
script (its exercises assert their answers against closed forms, the reference or Padfield)."""

import ast
import subprocess
import sys
from pathlib import Path

import pytest

import rotorcue

NOTEBOOKS = sorted((Path(__file__).parents[1] / "reports" / "notebooks").glob("*.py"))
# What a notebook may import besides ``import rotorcue as rc``: the ecosystem it teaches with.
ALLOWED_MODULES = {"numpy", "matplotlib", "matplotlib.pyplot", "control", "scipy", "math"}


def _problems(source):
    """Imports of rotorcue's internals and ``rc.`` names outside ``rotorcue.__all__``."""
    tree = ast.parse(source)
    problems, aliases = [], set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for name in node.names:
                if name.name == "rotorcue":
                    aliases.add(name.asname or "rotorcue")
                elif name.name.startswith("rotorcue.") or name.name.split(".")[0] not in {
                    m.split(".")[0] for m in ALLOWED_MODULES
                }:
                    problems.append(f"line {node.lineno}: import {name.name}")
        elif isinstance(node, ast.ImportFrom):
            problems.append(f"line {node.lineno}: from {node.module} import ...")
    for node in ast.walk(tree):
        if isinstance(node, ast.Attribute) and isinstance(node.value, ast.Name) and node.value.id in aliases:
            if node.attr not in rotorcue.__all__:
                problems.append(f"line {node.lineno}: {node.value.id}.{node.attr} is not in rotorcue.__all__")
    return problems


def test_the_check_catches_internals():
    """The check itself, on sources whose answer is known."""
    assert _problems("import rotorcue as rc\nrc.omct(w)\nimport numpy as np\n") == []
    assert _problems("from rotorcue.omct.describing import rate_limiter_df\n") == [
        "line 1: from rotorcue.omct.describing import ..."
    ]
    assert _problems("import rotorcue as rc\nrc.cueing.parameters\n") == [
        "line 2: rc.cueing is not in rotorcue.__all__"
    ]
    assert _problems("import pandas\n") == ["line 1: import pandas"]


@pytest.mark.parametrize("notebook", NOTEBOOKS, ids=lambda p: p.stem)
def test_notebooks_use_only_the_public_api(notebook):
    assert _problems(notebook.read_text()) == []


@pytest.mark.slow
@pytest.mark.parametrize("notebook", NOTEBOOKS, ids=lambda p: p.stem)
def test_notebooks_run_and_draw(notebook):
    """Run as a script (matplotlib's Agg backend): exit 0, something printed, a figure drawn."""
    runner = (
        "import runpy, sys, matplotlib; matplotlib.use('Agg'); import matplotlib.pyplot as plt; "
        "runpy.run_path(sys.argv[1], run_name='__main__'); print('figures:', len(plt.get_fignums()))"
    )
    proc = subprocess.run([sys.executable, "-c", runner, str(notebook)], capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    *printed, last = proc.stdout.strip().splitlines()
    assert printed and last.startswith("figures:") and int(last.split()[1]) >= 1, proc.stdout
