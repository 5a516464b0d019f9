"""Sinacori-Schroeder placement of the direct OMCT tests at 1 rad/s."""

import math

from ..config import load_checked
from ..vocabulary import ROTATIONAL_AXES
from .definitions import load_signal_table
from .run import run_omct

DIRECT_TESTS = (1, 3, 5, 6, 8, 10)
CRITERION_FREQUENCY = 1.0


def load_regions(path=None):
    """Fidelity regions (``models/sinacori_schroeder.toml``)."""
    return load_checked(path, "sinacori_schroeder.toml")


def classify(gain, phase_deg, regions):
    """'high', 'medium' or 'low' for one point of one axis kind's regions."""
    distortion = abs((phase_deg + 180.0) % 360.0 - 180.0)
    for level in ("high", "medium"):
        box = regions[level]
        if box["gain_min"] <= gain <= box["gain_max"] and distortion <= box["phase_max_deg"]:
            return level
    return "low"


def criteria(washout, method="analytic", regions=None, table=None):
    """Place each direct test at 1 rad/s on the Sinacori-Schroeder plane.

    Returns
    -------
    list of dict
        ``test, axis_kind, gain, phase_deg, phase_distortion_deg, fidelity, approximate``.
    """
    regions = regions or load_regions()
    table = table or load_signal_table()
    rows = run_omct(washout, tests=list(DIRECT_TESTS), method=method, table=table)
    result = []
    for row in rows:
        if not math.isclose(row["omega_rad_s"], CRITERION_FREQUENCY):
            continue
        kind = "rotational" if table.tests[row["test"]].input in ROTATIONAL_AXES else "translational"
        result.append(
            {
                "test": row["test"],
                "method": row["method"],
                "axis_kind": kind,
                "gain": row["gain"],
                "phase_deg": row["phase_deg"],
                "phase_distortion_deg": abs((row["phase_deg"] + 180.0) % 360.0 - 180.0),
                "fidelity": classify(row["gain"], row["phase_deg"], regions[kind]),
                "approximate": bool(regions.get("approximate", False)),
            }
        )
    return result
