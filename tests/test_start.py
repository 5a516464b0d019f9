"""The command line's start: the analytic path and ``--help`` import none of the heavy libraries
(python-control, matplotlib, CasADi, sympy, scipy), which their runs do not use (issue #26; the
times are measured by benchmarks/bench_cli.py, not here). The unit table that replaced
scipy.constants equals it."""

import json
import subprocess
import sys

import pytest

HEAVY = ("control", "matplotlib", "casadi", "sympy", "scipy")

PROBE = """
import json, sys
from rotorcue.cli import main
try:
    status = main(sys.argv[1:])
except SystemExit as exc:  # --help
    status = exc.code
print(json.dumps({"status": status, "modules": sorted(m for m in sys.modules if "." not in m)}))
"""


@pytest.mark.parametrize("argv", [["omct", "--tests", "6", "--method", "analytic"], ["--help"], ["omct", "--help"]])
def test_the_light_paths_import_no_heavy_library(argv):
    out = subprocess.run([sys.executable, "-c", PROBE, *argv], capture_output=True, text=True, check=True).stdout
    result = json.loads(out.strip().splitlines()[-1])
    assert result["status"] == 0
    assert sorted(set(HEAVY) & set(result["modules"])) == []


def test_a_run_that_needs_scipy_still_gets_it():
    """The lazy imports are not a missing import: the time-domain path loads scipy's filters."""
    argv = ["omct", "--tests", "10", "--method", "time"]
    out = subprocess.run([sys.executable, "-c", PROBE, *argv], capture_output=True, text=True, check=True).stdout
    result = json.loads(out.strip().splitlines()[-1])
    assert result["status"] == 0 and "scipy" in result["modules"]


def test_the_unit_table_equals_scipy_constants():
    """config's exact units, written out, are scipy.constants' values bit for bit."""
    from scipy import constants

    from rotorcue import config

    assert config.DEGREE == constants.degree
    assert config.FOOT == constants.foot
    assert config.KNOT == constants.knot
    assert config.CONVERSIONS[("mm", "m")] == constants.milli
    assert config.CONVERSIONS[("km", "m")] == constants.kilo
    assert config.CONVERSIONS[("g", "kg")] == constants.gram
