"""One call for the tailored OMCT from one or several traces (MTE runs or recorded CSVs)."""

from ..cueing.hexapod import load_geometry
from ..cueing.motion import simulate_motion
from ..mte.spectra import check_window
from ..vocabulary import SPLINE_SECTIONS
from .definitions import load_signal_table
from .run import run_omct
from .tailored import AXES, ORIGINAL_TEST, direct_frf, imu_check, statistics
from .tailored_inputs import estimate_inputs
from .tailored_six import run_tailored

INPUT_KEYS = ("pitch_acceleration_amp", "surge_amp", "surge_phase_deg", "heave_amp", "heave_phase_deg")


def _simulator_response(washout, trace, geometry):
    """The simulator's response for the direct FRF, the washout started at rest. The FFT ratio
    reads the record as one period of a periodic input; a settled start adds the release of the
    held first sample, a transient the input's spectrum does not hold. Measured against the
    closed-form linear washout on the 3-DOF hover's own inputs (ten seeds, one axis at a time,
    mean gain error at the OMCT frequencies): from rest heave 20 % and surge 2 %, settled 115 %
    and 17 % (the hover's first sample is a gust it was not trimmed for); pitch 5 % either way."""
    inputs = {name: trace[name] for name, _ in AXES.values()}
    outputs, _ = simulate_motion(washout, geometry, trace["t"], inputs, initial="rest")
    return {name: outputs[f"simulator_{name}"] for name, _ in AXES.values()}


def tailored_omct(
    washout, traces, fit="spline", method="both", sections=SPLINE_SECTIONS, window=None, table=None, stroke_limit=False
):
    """Tailored inputs, FRFs and IMU check for each trace, with statistics over several.

    Parameters
    ----------
    washout : WashoutParameters
    traces : list of dict
        Each with ``t, specific_force_x, specific_force_z, pitch_acceleration``.
    fit : {"spline", "nearest", "direct"}
        ``direct`` adds the direct FRF (the trace through the MCA, FFT over FFT).
    stroke_limit : bool
        Time domain through the stroke-limited hexapod.

    Returns
    -------
    dict
        ``inputs`` and ``frf`` (rows carry ``run`` when several traces), ``imu``, ``notes``,
        ``original`` (tests 1, 6, 10 at the same amplitude-free settings) and, with several
        traces, ``mean`` and ``std`` (each ``{"inputs": [...], "frf": [...]}``; phases
        circular, see :func:`rotorcue.omct.tailored.statistics`).
    """
    check_window(window)  # before any trace's work
    table, geometry = table or load_signal_table(), load_geometry()  # the defaults, once, passed down
    all_inputs, all_frf, imu, notes, curves = [], [], [], [], []
    for run, trace in enumerate(traces):
        inputs, run_notes = estimate_inputs(trace, fit, sections, window, table)
        frf = run_tailored(washout, inputs, method, table, geometry, stroke_limit=stroke_limit)
        if fit == "direct":
            rows, curve = direct_frf(trace, _simulator_response(washout, trace, geometry), table, window)
            frf += rows
            curves.append(curve)
        flagged = imu_check(inputs, table=table)
        if len(traces) > 1:
            for row in inputs + frf + flagged:
                row["run"] = run
            run_notes = [f"run {run}: {n}" for n in run_notes]
        all_inputs.append(inputs)
        all_frf.append(frf)
        imu += flagged
        notes += run_notes
    result = {
        "inputs": [r for rows in all_inputs for r in rows],
        "frf": [r for rows in all_frf for r in rows],
        "imu": imu,
        "notes": notes,
        "original": run_omct(
            washout, tests=list(ORIGINAL_TEST.values()), method="analytic", table=table, geometry=geometry
        ),
    }
    if curves:
        result["direct_curves"] = curves
    if len(traces) > 1:
        mean_in, std_in = statistics(
            all_inputs,
            INPUT_KEYS,
            ("omega_rad_s",),
            phases={"surge_phase_deg": "surge_amp", "heave_phase_deg": "heave_amp"},
        )
        mean_frf, std_frf = statistics(
            all_frf, ("gain", "phase_deg"), ("axis", "method", "omega_rad_s"), phases={"phase_deg": "gain"}
        )
        result["mean"] = {"inputs": mean_in, "frf": mean_frf}
        result["std"] = {"inputs": std_in, "frf": std_frf}
    return result
