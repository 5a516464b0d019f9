"""The six-axis tailored OMCT from a trace (rotorcue.omct.tailored_six)."""

import numpy as np
import pytest

from rotorcue.cueing.parameters import load_washout
from rotorcue.omct.definitions import load_signal_table
from rotorcue.omct.tailored_six import AXIS_INPUTS, estimate_inputs_six, is_six_axis, run_tailored_six

DURATION, DT = 200.0, 0.01
AMPLITUDES = {"roll": 0.05, "pitch": 0.04, "yaw": 0.03, "surge": 0.4, "sway": 0.3, "heave": 0.5}
PHASES_DEG = {"roll": 30.0, "pitch": 0.0, "yaw": -50.0, "surge": 70.0, "sway": -120.0, "heave": 150.0}


def _synthetic():
    """Each axis a sum of sinusoids at the FFT bins nearest the OMCT frequencies, with known
    amplitudes (scaled 1, 0.8, ... by frequency) and phases relative to pitch (constant per axis)."""
    table = load_signal_table()
    t = np.arange(0.0, DURATION, DT)
    bins = 2 * np.pi * np.fft.rfftfreq(t.size, DT)
    omegas = [bins[int(np.argmin(np.abs(bins - w)))] for w in table.frequencies]
    trace = {"t": t}
    for axis, name in AXIS_INPUTS.items():
        signal = sum(
            AMPLITUDES[axis] * (0.5 + 0.5 * k / 11) * np.sin(w * t + np.radians(PHASES_DEG[axis]))
            for k, w in enumerate(omegas)
        )
        trace[name] = signal - (9.81 if axis == "heave" else 0.0)
    return trace


def test_nearest_fit_recovers_known_amplitudes_and_phases():
    """At a bin the amplitude-scaled FFT of A sin(w t + phi) is A exp(j (phi - 90 deg)), so the
    nearest fit returns A and, relative to the reference axis (heave, the most power in the
    band), phi_a - phi_heave exactly."""
    trace = _synthetic()
    rows, _ = estimate_inputs_six(trace, fit="nearest")
    reference = rows[0]["reference_axis"]
    assert reference == "heave"
    for k, row in enumerate(rows):
        if row["missing_reason"]:
            continue
        for axis in AXIS_INPUTS:
            assert row[f"{axis}_amp"] == pytest.approx(AMPLITUDES[axis] * (0.5 + 0.5 * k / 11), rel=1e-9)
            expected = PHASES_DEG[axis] - PHASES_DEG[reference]
            assert np.cos(np.radians(row[f"{axis}_phase_deg"] - expected)) == pytest.approx(1.0, abs=1e-12)


def test_analytic_and_time_domain_agree_where_the_limiter_is_idle():
    """Both methods on the fitted inputs (limiter idle: 30 deg/s), direct and per-test rows,
    within 1 % / 1 deg (a 30 s start transient discarded: with the table's 10 s, test 2 at
    10 rad/s is 1.1 deg apart, the settling gap the original OMCT documents); every test
    appears, every axis is a direct row. Cues below 1 % of their input (heave at 0.1-0.16 rad/s,
    gain ~1e-3, under the heave high-pass) are held to 1e-3 absolute: there the nonlinear
    engine's second-order cross terms (f_x sin(theta) of the tilts, the cos of roll and pitch
    on f_z), which the linear analysis omits, are as large as the cue itself."""
    from dataclasses import replace

    trace = _synthetic()
    assert is_six_axis(trace)
    rows, _ = estimate_inputs_six(trace, fit="nearest")
    washout = load_washout("srs_reference").with_overrides({"tilt.rate_limit": 30.0})
    frf = run_tailored_six(washout, rows, method="both", table=replace(load_signal_table(), settle_time=30.0))
    assert {r["axis"] for r in frf if r["test"] is None} == set(AXIS_INPUTS)
    assert {r["test"] for r in frf if r["test"] is not None} == set(range(1, 11))
    analytic = {(r["axis"], r["test"], r["omega_rad_s"]): r for r in frf if r["method"] == "analytic"}
    for t in (r for r in frf if r["method"] == "time"):
        a = analytic[(t["axis"], t["test"], t["omega_rad_s"])]
        assert not a["rate_limited"]
        if a["gain"] >= 0.01:
            assert t["gain"] == pytest.approx(a["gain"], rel=0.01)
            assert abs(t["phase_deg"] - a["phase_deg"]) < 1.0
        else:  # cues below 1 % of their input: the second-order cross terms the linear model omits
            assert abs(t["gain"] - a["gain"]) < 1e-3, (t["axis"], t["test"], t["omega_rad_s"])


def test_a_longitudinal_trace_is_not_six_axis():
    t = np.arange(0.0, 10.0, 0.01)
    trace = {
        "t": t,
        "specific_force_x": np.sin(t),
        "specific_force_z": -9.81 + 0 * t,
        "pitch_acceleration": np.sin(t),
        "roll_acceleration": 0 * t,
    }
    assert not is_six_axis(trace)


def test_non_finite_values_are_refused():
    from rotorcue.errors import RotorcueError

    trace = _synthetic()
    trace["roll_acceleration"] = trace["roll_acceleration"].copy()
    trace["roll_acceleration"][10] = np.nan
    with pytest.raises(RotorcueError, match="roll_acceleration contains non-finite"):
        estimate_inputs_six(trace)


def test_command_line_on_a_six_axis_trace(tmp_path, capsys):
    """`rotorcue tailored --trace` takes the six-axis path when roll, yaw or sway moves: frf rows
    carry axis and test, inputs every axis; `rotorcue spectrum` covers the six inputs; a
    longitudinal-only fit (`--fit direct`) is refused with exit 2."""
    import json

    from rotorcue.cli import main
    from rotorcue.traces import write_trace

    path = write_trace(tmp_path / "six.csv", _synthetic())
    assert main(["tailored", "--trace", str(path), "--fit", "nearest", "--method", "analytic", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert {r["axis"] for r in out["frf"]} == set(AXIS_INPUTS)
    assert {r["test"] for r in out["frf"]} == {None, *range(1, 11)}
    assert all(f"{a}_amp" in out["inputs"][0] and f"{a}_phase_deg" in out["inputs"][0] for a in AXIS_INPUTS)
    assert main(["spectrum", str(path), "--json"]) == 0
    assert set(json.loads(capsys.readouterr().out)) == set(AXIS_INPUTS.values())
    assert main(["tailored", "--trace", str(path), "--fit", "direct"]) == 2
    assert "--fit" in capsys.readouterr().err


def test_several_six_axis_traces_give_run_statistics(tmp_path, capsys):
    """Two traces: rows carry run 0 and 1, and the statistics over runs have count 2. The second
    trace is the first with every input doubled: a linear washout's FRFs do not change (the
    limiter idle at 30 deg/s), so the mean equals the single-trace FRF and the spread is zero."""
    import json

    from rotorcue.cli import main
    from rotorcue.traces import write_trace

    trace = _synthetic()
    doubled = {k: (2 * v if k != "t" else v) for k, v in trace.items()}
    doubled["specific_force_z"] = 2 * (trace["specific_force_z"] + 9.81) - 9.81
    first, second = write_trace(tmp_path / "a.csv", trace), write_trace(tmp_path / "b.csv", doubled)
    common = ["--fit", "nearest", "--method", "analytic", "--set", "tilt.rate_limit=30", "--json"]
    assert main(["tailored", "--trace", str(first), *common]) == 0
    single = {(r["axis"], r["test"], r["omega_rad_s"]): r for r in json.loads(capsys.readouterr().out)["frf"]}
    assert main(["tailored", "--trace", str(first), str(second), *common]) == 0
    out = json.loads(capsys.readouterr().out)
    assert {r["run"] for r in out["frf"]} == {0, 1}
    for m, s in zip(out["mean"]["frf"], out["std"]["frf"]):
        assert m["count"] == 2
        reference = single[(m["axis"], m["test"], m["omega_rad_s"])]
        assert m["gain"] == pytest.approx(reference["gain"], rel=1e-6)
        assert s["gain"] == pytest.approx(0.0, abs=1e-6 * max(1.0, reference["gain"]))
    assert main(["tailored", "--mte", "pirouette"]) == 2  # the 3-DOF model does not fly it
    assert "--model lynx-6dof" in capsys.readouterr().err


def test_six_axis_imu_check_by_hand():
    """The Xsens MTi-10 at 0.1 s: sigma_rate = 0.03 deg/s sqrt(5) = 1.1708e-3 rad/s and
    sigma_acc = 80e-6 g sqrt(5) = 1.7540e-3 m/s^2; twice them as input amplitudes at 10 rad/s:
    rotational 2 sigma_rate 10 = 0.023416 rad/s^2 (the gyros read A / omega), translational
    0.003508 m/s^2. Roll 0.03, pitch 0.05, surge 0.01 and heave 0.004 pass; yaw 0.02 and
    sway 0.003 fall below."""
    from rotorcue.omct.tailored import imu_check, imu_limits
    from rotorcue.omct.tailored_six import INPUT_UNITS

    limits = imu_limits()
    assert float(limits["roll"](10.0)) == pytest.approx(2 * np.radians(0.03) * np.sqrt(5) * 10, rel=1e-12)
    assert float(limits["sway"](10.0)) == pytest.approx(2 * 80e-6 * 9.80665 * np.sqrt(5), rel=1e-12)
    row = {
        "omega_rad_s": 10.0,
        "missing_reason": None,
        "roll_amp": 0.03,
        "pitch_amp": 0.05,
        "yaw_amp": 0.02,
        "surge_amp": 0.01,
        "sway_amp": 0.003,
        "heave_amp": 0.004,
    }
    keys = {axis: (f"{axis}_amp", unit) for axis, unit in INPUT_UNITS.items()}
    assert {f["axis"] for f in imu_check([row], keys=keys)} == {"yaw", "sway"}
