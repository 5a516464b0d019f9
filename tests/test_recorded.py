"""The OMCT on a real simulator: the signals as files, recorded responses analysed.

The package's own simulator (washout, hexapod, an IMU model) stands in for the hardware; a
system that is no washout at all (a python-control transfer function with a pure delay,
simulated here) checks the analysis against a response known in closed form.
"""

import dataclasses
import json
import math

import numpy as np
import pytest

from rotorcue.cli import main
from rotorcue.cueing.hexapod import load_geometry
from rotorcue.cueing.motion import delayed, imu_record, simulate_motion
from rotorcue.cueing.parameters import load_washout
from rotorcue.errors import RotorcueError
from rotorcue.omct.definitions import load_signal_table
from rotorcue.omct.recorded import SignalSet, omct_measured, omct_signals, read_signal_set, sine_fit
from rotorcue.omct.run import run_omct

TESTS = list(range(1, 11))
SETTLE = 60.0  # long enough that the time-domain OMCT's single-bin DFT has no transient left (see below)
IMU_AT = (0.5, -0.3, 1.0)


def _phase_difference(a, b):
    return abs((a - b + 180.0) % 360.0 - 180.0)


@pytest.fixture(scope="module")
def washout():
    return load_washout()


@pytest.fixture(scope="module")
def signals():
    return omct_signals(tests=TESTS, settle_time=SETTLE)


@pytest.fixture(scope="module")
def recordings(washout, signals):
    """Every record through the washout and the SRS, recorded as pose, actuators and IMU."""
    geometry = load_geometry()
    out = {}
    for run in signals.runs:
        columns = signals.record(run)
        time = columns.pop("t")
        motion, _ = simulate_motion(washout, geometry, time, columns)
        motion = {k: v for k, v in motion.items() if np.shape(v) == time.shape}  # the columns mca simulate writes
        out[run.file] = {"t": time, **motion, **imu_record(motion, time[1] - time[0], IMU_AT)}
    return out


@pytest.fixture(scope="module")
def time_domain(washout):
    return run_omct(washout, tests=TESTS, method="time", settle_time=SETTLE)


def test_manifest_round_trips_and_rebuilds_the_records(signals, tmp_path):
    """The manifest alone defines the drive: read back, it is the same set and rebuilds the same
    records; tests on one axis share its records (1/2 pitch, 3/4 roll, 6/7 surge, 8/9 sway)."""
    path = tmp_path / "manifest.json"
    path.write_text(signals.as_json())
    again = read_signal_set(path)
    assert again == signals
    assert len(signals.runs) == 6 * 12
    assert {r.tests for r in signals.runs} == {(1, 2), (3, 4), (5,), (6, 7), (8, 9), (10,)}
    run = signals.runs[5]
    first, second = signals.record(run), again.record(run)
    assert all(np.array_equal(first[k], second[k]) for k in first)
    # The analysis window: whole periods after the settling time, inside the record.
    period = 2 * math.pi / run.omega_rad_s
    assert (run.analysis_end_s - run.analysis_start_s) == pytest.approx(run.periods * period, rel=1e-12)
    assert run.analysis_start_s >= SETTLE and run.analysis_end_s <= run.samples / signals.rate_hz + 1e-9
    with pytest.raises(RotorcueError, match="not a rotorcue OMCT signal manifest"):
        SignalSet.from_json(json.dumps({"format": "other"}))


# The actuators form runs the forward kinematics of every sample (1.49 M): slow.
@pytest.mark.parametrize("form", ["pose", pytest.param("actuators", marks=pytest.mark.slow), "imu"])
def test_round_trip_reproduces_the_time_domain_omct(signals, recordings, time_domain, form):
    """signals -> the package's simulator -> measured, for every test: the time-domain OMCT of the
    same washout within 0.5 % and 0.5 deg. Pose: specific force from the position's second
    derivative; actuators: through the forward kinematics; IMU: at (0.5, -0.3, 1.0) m, moved to
    the pilot point, the attitude integrated from its rates."""
    rows, notes = omct_measured(signals, recordings, form=form, imu_location=IMU_AT)
    assert notes == []
    assert [(r["test"], r["omega_rad_s"]) for r in rows] == [(r["test"], r["omega_rad_s"]) for r in time_domain]
    for r, t in zip(rows, time_domain):
        assert r["gain"] == pytest.approx(t["gain"], rel=5e-3), (r["test"], r["omega_rad_s"])
        assert _phase_difference(r["phase_deg"], t["phase_deg"]) < 0.5, (r["test"], r["omega_rad_s"])
        assert r["supported"] and r["snr_db"] > 40


def test_a_transport_delay_shows_as_its_phase(signals, recordings):
    """Outputs delayed by 3 samples (0.03 s) lag by omega tau: -27.2 deg at 15.85 rad/s; the gain stays."""
    runs = [r for r in signals.runs if r.axis == "heave"]
    subset = dataclasses.replace(signals, runs=tuple(runs))
    base, _ = omct_measured(subset, recordings)
    late = {}
    for run in runs:
        columns = dict(recordings[run.file])
        time = columns.pop("t")
        shifted, samples = delayed(columns, 0.01, 0.03)
        assert samples == 3
        late[run.file] = {"t": time, **shifted}
    lagged, _ = omct_measured(subset, late)
    for a, b in zip(base, lagged):
        assert b["gain"] == pytest.approx(a["gain"], rel=1e-3)
        expected = -math.degrees(a["omega_rad_s"] * 0.03)
        assert _phase_difference(b["phase_deg"] - a["phase_deg"], expected) < 0.05


def test_a_system_that_is_not_a_washout_is_measured_to_its_closed_form(signals):
    """Heave: a second-order system y = w_n^2 / (s^2 + 2 zeta w_n s + w_n^2) u with a pure delay of
    0.05 s, simulated with python-control outside the package and recorded by an IMU at the pilot
    point (f_z = -g + y, no rotation). Measured: H(j omega) exp(-j omega tau) within 0.5 % and
    0.5 deg at all 12 frequencies."""
    import control as ct

    wn, zeta, tau = 4.0, 0.5, 0.05
    plant = ct.tf([wn**2], [1, 2 * zeta * wn, wn**2])
    runs = tuple(r for r in signals.runs if r.axis == "heave")
    subset = dataclasses.replace(signals, runs=runs)
    responses = {}
    for run in runs:
        columns = signals.record(run)
        time = columns["t"]
        u = columns["specific_force_z"] + signals.gravity
        y = ct.forced_response(plant, time, u).outputs
        shift = int(round(tau * signals.rate_hz))
        y = np.concatenate([np.zeros(shift), y[:-shift]])
        zero = np.zeros_like(time)
        responses[run.file] = {
            "t": time,
            "imu_specific_force_x": zero,
            "imu_specific_force_y": zero,
            "imu_specific_force_z": y - signals.gravity,
            "imu_roll_rate": zero,
            "imu_pitch_rate": zero,
            "imu_yaw_rate": zero,
        }
    rows, _ = omct_measured(subset, responses, form="imu")
    for r in rows:
        s = 1j * r["omega_rad_s"]
        known = wn**2 / (s**2 + 2 * zeta * wn * s + wn**2) * np.exp(-s * tau)
        assert r["gain"] == pytest.approx(abs(known), rel=5e-3)
        assert _phase_difference(r["phase_deg"], math.degrees(np.angle(known))) < 0.5


def test_the_sine_fit_is_the_single_bin_dft_of_a_clean_record_and_removes_a_drift():
    """A sin(w t + phi) + c over whole periods: the fit's complex amplitude is A exp(j (phi - pi/2)),
    as the single-bin DFT's. Add a drift d t: the DFT's bin leaks d-dependent error of order
    d / (w A), the fit's drift term removes it exactly."""
    from rotorcue.signals import single_bin_dft

    w, a, phi = 2.0, 0.7, 0.4
    t = np.arange(0.0, 40.0, 0.01)
    x = a * np.sin(w * t + phi) + 0.3
    start, end = 10.0, 10.0 + 10 * 2 * math.pi / w
    fit = sine_fit(t, x, w, start, end)
    assert fit.amplitude == pytest.approx(a * np.exp(1j * (phi - math.pi / 2)), abs=1e-9)
    assert fit.amplitude == pytest.approx(single_bin_dft(t, x, w, start), abs=2e-3)
    drift = sine_fit(t, x + 0.05 * t, w, start, end)
    assert drift.amplitude == pytest.approx(fit.amplitude, abs=1e-9)
    assert abs(single_bin_dft(t, x + 0.05 * t, w, start) - fit.amplitude) > 1e-3


def test_the_omcts_own_dft_leaks_the_surge_transient_into_test_2():
    """Test 2 (surge acceleration from a pitch input) at 15.85 rad/s, Reid and Nahon's wiring
    (the uncompensated one leaks less, 0.23 %): after the table's 10 s the
    surge channel's slow transient is still large beside the tiny fundamental. Against the settled
    value (120 s), the single-bin DFT of the time-domain OMCT reads about 0.7 % and 1.5 deg off, the
    fit with its drift term within 0.2 % and 0.2 deg (a finding; the OMCT keeps its DFT)."""
    from rotorcue.omct.recorded import dft_and_fit

    washout = load_washout(structure="reid-nahon")
    settled, _ = dft_and_fit(washout, 2, 120.0)  # the second method: a transient long gone
    dft, fit = dft_and_fit(washout, 2, 10.0)
    assert abs(abs(dft) / abs(settled) - 1) > 4e-3 and math.degrees(abs(np.angle(dft / settled))) > 1.0
    assert abs(abs(fit) / abs(settled) - 1) < 2e-3 and math.degrees(abs(np.angle(fit / settled))) < 0.2


def _heave(signals, recordings, form="pose"):
    runs = tuple(r for r in signals.runs if r.axis == "heave")
    return dataclasses.replace(signals, runs=runs), {r.file: dict(recordings[r.file]) for r in runs}


def test_offset_resampled_and_gappy_recordings_are_aligned_and_stated(signals, recordings):
    """A recorder that started 5 s early (its clock 5 s ahead), one at 250 Hz (cubic resampling of
    the 100 Hz record), and one with 20 samples missing: each gives the clean gains within 0.1 %
    and 0.1 deg, with a note saying what was done."""
    from scipy.interpolate import CubicSpline

    subset, clean = _heave(signals, recordings)
    base, _ = omct_measured(subset, clean)

    early = {}
    for name, columns in clean.items():
        time = columns["t"]
        before = np.arange(-5.0, 0.0, 0.01)
        early[name] = {k: np.concatenate([np.full(before.size, v[0]), v]) for k, v in columns.items() if k != "t"}
        early[name]["t"] = np.concatenate([before, time]) + 5.0  # the recorder's clock
    rows, notes = omct_measured(subset, early, time_offset=5.0)
    assert any("before the signal" in n for n in notes)
    _same(rows, base)

    fast = {}
    for name, columns in clean.items():
        time = columns["t"]
        grid = np.arange(0.0, time[-1] + 1e-9, 1 / 250)
        fast[name] = {"t": grid} | {
            k: CubicSpline(time, v)(grid) for k, v in columns.items() if k.startswith("simulator_")
        }
    rows, notes = omct_measured(subset, fast)
    assert any("250 Hz" in n for n in notes)
    _same(rows, base)

    holes = {}
    for name, columns in clean.items():
        keep = np.ones(columns["t"].size, dtype=bool)
        keep[-400:-380] = False
        holes[name] = {k: v[keep] for k, v in columns.items()}
    rows, notes = omct_measured(subset, holes)
    assert any("gap" in n for n in notes)
    _same(rows, base)


def _same(rows, base):
    for r, b in zip(rows, base):
        assert r["gain"] == pytest.approx(b["gain"], rel=1e-3)
        assert _phase_difference(r["phase_deg"], b["phase_deg"]) < 0.1


def test_what_cannot_be_aligned_is_refused_naming_the_file(signals, recordings):
    subset, clean = _heave(signals, recordings)
    name = subset.runs[-1].file
    short = {k: {c: v[: v.size // 2] for c, v in cols.items()} for k, cols in clean.items()}
    with pytest.raises(RotorcueError, match=r"heave_01.csv: the recording covers .* needs"):
        omct_measured(subset, short)
    jitter = {k: dict(v) for k, v in clean.items()}
    t = jitter[name]["t"].copy()
    t[100::7] += 0.003  # 30 % of the interval
    jitter[name]["t"] = t
    with pytest.raises(RotorcueError, match=rf"{name}: samples .* not evenly spaced"):
        omct_measured(subset, jitter)
    sparse = {k: dict(v) for k, v in clean.items()}
    run = subset.runs[-1]
    keep = np.ones(sparse[name]["t"].size, dtype=bool)
    inside = (sparse[name]["t"] > run.analysis_start_s) & (sparse[name]["t"] < run.analysis_end_s)
    keep[np.flatnonzero(inside)[::3]] = False  # a third missing, in 2-sample stretches
    sparse[name] = {c: v[keep] for c, v in sparse[name].items()}
    with pytest.raises(RotorcueError, match=rf"{name}: test 10 has .* usable samples"):
        omct_measured(subset, sparse)
    pose_only = {k: {c: v for c, v in cols.items() if not c.startswith("imu_")} for k, cols in clean.items()}
    with pytest.raises(RotorcueError, match="missing column"):
        omct_measured(subset, pose_only, form="imu")
    with pytest.raises(RotorcueError, match="imu_location"):
        omct_measured(subset, clean, form="imu", imu_location=(0.0, 0.0, 20.0))
    with pytest.raises(RotorcueError, match="form"):
        omct_measured(subset, clean, form="video")


def test_noise_is_measured_and_flagged_never_hidden(signals, recordings):
    """The packaged IMU's noise at 100 Hz (0.0037 rad/s, 0.0055 m/s^2 per sample) on the heave
    test, and 100 times that. Every row the measurement supports is within 0.5 % (or four of its
    uncertainties) of the noise-free gain; the rest say unsupported. With the real IMU, heave is
    measurable to 1 % from 1 to 6.3 rad/s: below, the washout's small output is lost in the noise;
    above, the rate noise differentiated for the 1.2 m lever arm's angular acceleration."""
    from rotorcue.omct.tailored import imu_noise, load_imu

    subset, clean = _heave(signals, recordings)
    base, _ = omct_measured(subset, clean, form="imu", imu_location=IMU_AT)
    sigma = imu_noise({**load_imu(), "output_interval": 0.01})
    supported = {}
    for scale, seed in ((1.0, 1), (100.0, 2)):
        noisy = {}
        for run in subset.runs:
            motion = {k: v for k, v in recordings[run.file].items() if k.startswith("simulator_")}
            noise = {k: v * scale for k, v in sigma.items() if k != "dt"}
            noisy[run.file] = {"t": clean[run.file]["t"], **imu_record(motion, 0.01, IMU_AT, noise=noise, seed=seed)}
        rows, _ = omct_measured(subset, noisy, form="imu", imu_location=IMU_AT)
        for r, b in zip(rows, base):
            assert math.isfinite(r["snr_db"]) and r["gain_uncertainty"] > 0
            if r["supported"]:
                assert r["gain"] == pytest.approx(b["gain"], rel=max(5e-3, 4 * r["gain_uncertainty"]))
        supported[scale] = {r["omega_rad_s"] for r in rows if r["supported"]}
    assert {r.omega_rad_s for r in subset.runs if 1.0 <= r.omega_rad_s < 7.0} <= supported[1.0]
    assert supported[100.0] < supported[1.0]


def test_command_line_round_trip(tmp_path, capsys):
    """omct signals -> mca simulate (with an IMU and a 0.02 s delay) -> omct measured --compare-mca:
    the delay shows beside the prediction; refusals are one line, exit 2."""
    out = tmp_path / "signals"
    assert main(["omct", "signals", "--tests", "10", "--out", str(out), "--json"]) == 0
    summary = json.loads(capsys.readouterr().out)
    assert summary["files"] == 12 and (out / "manifest.json").is_file() and (out / "build.json").is_file()
    responses = tmp_path / "responses"
    responses.mkdir()
    for run in read_signal_set(out / "manifest.json").runs:
        assert (
            main(
                [
                    "mca",
                    "simulate",
                    "--input",
                    str(out / run.file),
                    "--out",
                    str(responses / run.file),
                    "--imu",
                    "0.5",
                    "0",
                    "1",
                    "--delay",
                    "0.02",
                ]
            )
            == 0
        )
    capsys.readouterr()
    assert (
        main(
            [
                "omct",
                "measured",
                "--manifest",
                str(out / "manifest.json"),
                "--responses",
                str(responses),
                "--form",
                "imu",
                "--imu-location",
                "0.5",
                "0",
                "1",
                "--compare-mca",
                "paper",
                "--json",
            ]
        )
        == 0
    )
    rows = json.loads(capsys.readouterr().out)["rows"]
    time = {r["omega_rad_s"]: r for r in rows if r["method"] == "time"}
    for r in (r for r in rows if r["method"] == "measured"):
        assert r["gain"] == pytest.approx(time[r["omega_rad_s"]]["gain"], rel=5e-3)
        lag = r["phase_deg"] - time[r["omega_rad_s"]]["phase_deg"]
        assert _phase_difference(lag, -math.degrees(0.02 * r["omega_rad_s"])) < 0.5
    # Refusals: one line, exit 2.
    base = ["omct", "measured", "--manifest", str(out / "manifest.json")]
    for argv, words in (
        (base + ["--responses", str(tmp_path)], "no recording"),
        (base + ["--responses", str(responses), "--form", "pose", "--imu-location", "0", "0", "1"], "--imu-location"),
        (base + ["--responses", str(responses), "--geometry", "x.toml"], "--geometry"),
        (["omct", "signals", "--rate", "50", "--out", str(tmp_path / "x")], "--rate"),
        (["omct", "signals", "--tests", "11", "--out", str(tmp_path / "x")], "tests"),
        (["omct", "signals", "--out", str(responses)], "--out"),
        (["omct", "signals", "--out", ""], "--out"),
        (["omct", "signals", "--tests", "6", "--test1-surge", "zero", "--out", str(tmp_path / "x")], "--test1-surge"),
        (["omct", "measured", "--manifest", "", "--responses", str(responses)], "--manifest"),
        (["omct", "measured", "--manifest", str(out / "heave_01.csv"), "--responses", str(responses)], "manifest"),
    ):
        try:
            status = main(argv)
        except SystemExit as exc:  # argparse's refusals
            status = exc.code
        assert status == 2, argv
        err = capsys.readouterr().err
        assert words in err and "Traceback" not in err and len(err.strip().splitlines()) <= 2, (argv, err)
    # The omct command itself is unchanged.
    assert main(["omct", "--tests", "6", "--method", "analytic", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)[0]["test"] == 6


def test_signals_bounds_are_checked():
    for options, name in (
        ({"rate": 99.0}, "rate"),
        ({"rate": True}, "rate"),
        ({"settle_time": 601.0}, "settle_time"),
        ({"tests": [6, 6]}, "tests"),
        ({"amplitude_scale": 0.0}, "amplitude_scale"),
        ({"test1_surge": "up"}, "test1_surge"),
    ):
        with pytest.raises(RotorcueError, match=name):
            omct_signals(**options)


def test_the_signal_table_and_the_records_agree():
    """Each record is the time-domain OMCT's own input: amplitude and frequency of the table."""
    table = load_signal_table()
    s = omct_signals(tests=[6])
    for run in s.runs:
        record = s.record(run)
        k = run.frequency_index
        assert run.amplitude == table.amplitude("surge", k)
        fit = sine_fit(
            record["t"], record["specific_force_x"], run.omega_rad_s, run.analysis_start_s, run.analysis_end_s
        )
        assert fit.amplitude == pytest.approx(-1j * run.amplitude, rel=1e-9)


def test_simulate_record_is_mca_simulate_and_checks_its_options(signals, recordings):
    """rc.simulate_record drives the same engine as the recordings above (the same columns, bit for
    bit), adds the IMU's columns on request, and refuses a bad start, delay or noise without an IMU."""
    import rotorcue as rc

    run = signals.runs[3]
    result = rc.simulate_record(load_washout(), signals.record(run), imu=IMU_AT)
    for name in ("simulator_x", "simulator_pitch", "actuator_1", "imu_pitch_rate"):
        np.testing.assert_array_equal(result.columns[name], recordings[run.file][name])
    assert result.notes == () and isinstance(result.rate_limited, bool)
    for options, name in (
        ({"start": "engaged"}, "start"),
        ({"delay": 2.0}, "delay"),
        ({"imu_noise": True}, "imu_noise"),
    ):
        with pytest.raises(RotorcueError, match=name):
            rc.simulate_record(load_washout(), signals.record(run), **options)


def test_a_sequence_in_other_units_is_the_same_drive(tmp_path):
    """--format sequence with semicolons, deg/s^2 and g: read back (the header's units converted by
    the trace reader), each record's stretch is the record itself and each rest is the rest value
    (f_z = -g, reading -1 in g); 1 deg = pi/180 rad, 1 g = the manifest's gravity."""
    from rotorcue.traces import read_trace, write_trace

    s = omct_signals(tests=[1, 10], layout="sequence", rest_time=5.0, delimiter=";", angle_unit="deg", force_unit="g")
    assert s.files() == ["sequence.csv"] and len(s.runs) == 24
    columns = s.file_columns("sequence.csv")
    assert "pitch_acceleration[deg/s^2]" in columns and columns["specific_force_z[g]"][0] == -1.0
    path = write_trace(tmp_path / "sequence.csv", columns, delimiter=";")
    assert path.read_text().splitlines()[0].count(";") == 6
    back = read_trace(path, gravity=s.gravity)
    rest = int(5.0 * s.rate_hz)
    for a, b in zip(s.runs, s.runs[1:]):
        assert b.start_sample == a.start_sample + a.samples + rest
    for run in (s.runs[0], s.runs[17]):
        record = s.record(run)
        stretch = slice(run.start_sample, run.start_sample + run.samples)
        for name in ("pitch_acceleration", "specific_force_x", "specific_force_z"):
            np.testing.assert_allclose(back[name][stretch], record[name], rtol=1e-9, atol=1e-12)
        after = back["specific_force_z"][run.start_sample + run.samples : run.start_sample + run.samples + rest]
        np.testing.assert_allclose(after, -s.gravity, rtol=1e-12)
    np.testing.assert_allclose(back["t"], np.arange(back["t"].size) / s.rate_hz, atol=1e-9)
    again = SignalSet.from_json(s.as_json())
    assert again == s


def test_a_sequence_recorded_in_one_take_reproduces_the_time_domain_omct(washout, time_domain):
    """All 72 records in one file, each followed by the settling time at rest, through the
    package's simulator in one run (each record starts from what the last left): the same gains
    and phases as the time-domain OMCT of separate records, within 0.5 % and 0.5 deg."""
    s = omct_signals(tests=TESTS, settle_time=SETTLE, layout="sequence")
    columns = s.file_columns("sequence.csv")
    time = columns.pop("t")
    motion, _ = simulate_motion(washout, load_geometry(), time, columns)
    recording = {"t": time, **{k: v for k, v in motion.items() if np.shape(v) == time.shape}}
    rows, notes = omct_measured(s, {"sequence.csv": recording})
    assert notes == ["sequence.csv: 72 records cut from one recording at their manifest start times"]
    for r, t in zip(rows, time_domain):
        assert (r["test"], r["omega_rad_s"]) == (t["test"], t["omega_rad_s"])
        assert r["gain"] == pytest.approx(t["gain"], rel=5e-3), (r["test"], r["omega_rad_s"])
        assert _phase_difference(r["phase_deg"], t["phase_deg"]) < 0.5, (r["test"], r["omega_rad_s"])


def test_recordings_in_degrees_and_g_with_semicolons_read_as_si(signals, recordings, tmp_path):
    """The same heave recordings written with simulator_roll[deg], ..., imu rates in [deg/s], the
    IMU's force in [g] and ';' between columns: the same rows as the SI originals (to the
    10 significant digits written)."""
    from rotorcue.traces import write_trace
    from rotorcue.units import label

    subset, clean = _heave(signals, recordings)
    base, _ = omct_measured(subset, clean, form="imu", imu_location=IMU_AT)
    folder = tmp_path / "deg"
    folder.mkdir()
    for name, columns in clean.items():
        written = {}
        for column, values in columns.items():
            if column in ("simulator_roll", "simulator_pitch", "simulator_yaw") or column.endswith("_rate"):
                unit = "deg" if column.startswith("simulator") else "deg/s"
                written[label(column, unit)] = np.degrees(values)
            elif column.startswith("imu_specific_force"):
                written[label(column, "g")] = values / signals.gravity
            elif column == "t" or column.startswith("simulator_"):
                written[column] = values
        write_trace(folder / name, written, delimiter=";")
    for form in ("imu", "pose"):
        rows, _ = omct_measured(subset, folder, form=form, imu_location=IMU_AT)
        reference = base if form == "imu" else omct_measured(subset, clean)[0]
        for r, b in zip(rows, reference):
            assert r["gain"] == pytest.approx(b["gain"], rel=1e-6)
            assert _phase_difference(r["phase_deg"], b["phase_deg"]) < 1e-4


def test_units_and_formats_are_checked(tmp_path, capsys):
    """A unit of the wrong kind, an unknown one, one on a column without a known unit, [g] with no
    gravity: each refused naming the column and the valid units. The new export options refuse
    wrong values; a version-1 manifest (no layout, SI, commas) still reads."""
    from rotorcue.traces import read_trace

    for header, words in (
        ("t,simulator_roll[m]", r"simulator_roll\[m\].*valid: \['rad', 'deg'\]"),
        ("t,simulator_roll[furlong]", "furlong"),
        ("t,altitude[ft]", "no known unit"),
        ("t,specific_force_z[g]", "needs the gravity"),
        ("t;simulator_x;simulator_x[mm]", "more than once"),
    ):
        path = tmp_path / "bad.csv"
        path.write_text(header + "\n" + ";".join(["0"] * (header.count(",") + header.count(";") + 1)) + "\n")
        with pytest.raises(RotorcueError, match=words):
            read_trace(path)
    for options, name in (
        ({"layout": "one"}, "layout"),
        ({"layout": ["files"]}, "layout"),
        ({"delimiter": "|"}, "delimiter"),
        ({"angle_unit": "grad"}, "angle_unit"),
        ({"force_unit": "ft/s^2"}, "force_unit"),
        ({"rest_time": 5.0}, "rest_time"),
        ({"layout": "sequence", "rest_time": -1.0}, "rest_time"),
        ({"layout": "sequence", "rest_time": True}, "rest_time"),
    ):
        with pytest.raises(RotorcueError, match=name):
            omct_signals(**options)
    old = json.loads(omct_signals(tests=[10]).as_json())
    for key in ("layout", "rest_s", "delimiter", "angle_unit", "force_unit", "headers"):
        old.pop(key)
    old["format"] = "rotorcue-omct-signals/1"
    old["runs"] = [{k: v for k, v in r.items() if k != "start_sample"} for r in old["runs"]]
    assert SignalSet.from_json(json.dumps(old)) == omct_signals(tests=[10])  # read into the current form
    for argv, words in (
        (["omct", "signals", "--rest-time", "5", "--out", str(tmp_path / "x")], "--rest-time"),
        (["omct", "signals", "--delimiter", "pipe", "--out", str(tmp_path / "x")], "--delimiter"),
        (["omct", "signals", "--format", "sequence", "--rest-time", "601", "--out", str(tmp_path)], "--rest-time"),
    ):
        try:
            status = main(argv)
        except SystemExit as exc:
            status = exc.code
        assert status == 2, argv
        err = capsys.readouterr().err
        assert words in err and "Traceback" not in err and len(err.strip().splitlines()) <= 2, (argv, err)
    assert not (tmp_path / "x").exists()
