"""Tailored OMCT: input estimation against synthetic spectra, FRFs, IMU check, statistics."""

import json
import math

import numpy as np
import pytest

from rotorcue.cli import main
from rotorcue.cueing.parameters import load_washout
from rotorcue.errors import RotorcueError
from rotorcue.mte.tasks import fly_task
from rotorcue.omct.definitions import load_signal_table
from rotorcue.omct.tailored import imu_check, imu_noise, load_imu, statistics
from rotorcue.omct.tailored_analysis import tailored_omct
from rotorcue.omct.tailored_inputs import estimate_inputs
from rotorcue.omct.tailored_six import run_tailored

OMEGA = load_signal_table().frequencies


def synthetic_trace():
    """Sinusoids on every FFT bin (spacing 0.001 rad/s, so every OMCT frequency is a bin) with
    smooth known amplitudes and phases, synthesised exactly by an inverse FFT. The surge phase
    relative to pitch, 170 + 20 log10(omega) deg, wraps through +/-180 deg inside the band."""
    n = 2**20
    duration = 2 * math.pi / 0.001
    omega = 2 * math.pi * np.fft.rfftfreq(n, duration / n)
    truth = {
        "pitch_acceleration": (0.02 / (1 + omega**2 / 4), 0.3 * omega),
        "specific_force_x": (0.05 * np.exp(-omega / 5), 0.3 * omega + np.radians(170 + 20 * np.log10(omega + 1e-12))),
        "specific_force_z": (0.01 + 0.002 * omega, 0.3 * omega - 0.5),
    }
    trace = {"t": np.arange(n) * duration / n}
    for name, (amp, phase) in truth.items():
        spectrum = amp * np.exp(1j * phase) * n / 2
        spectrum[0] = 0.0
        trace[name] = np.fft.irfft(spectrum, n)
    return trace, truth


def expected(truth, w):
    amp = {
        name: float(np.interp(w, 2 * math.pi * np.fft.rfftfreq(2**20, (2 * math.pi / 0.001) / 2**20), a))
        for name, (a, _) in truth.items()
    }
    relative_x = (170 + 20 * math.log10(w) + 180) % 360 - 180
    return amp, relative_x, math.degrees(-0.5)


@pytest.fixture(scope="module")
def synthetic():
    return synthetic_trace()


def _angle_gap(a, b):
    return abs((a - b + 180) % 360 - 180)


def test_nearest_recovers_synthetic_inputs_exactly(synthetic):
    trace, truth = synthetic
    rows, notes = estimate_inputs(trace, "nearest")
    assert notes == []
    for row in rows:
        amp, rel_x, rel_z = expected(truth, row["omega_rad_s"])
        assert row["pitch_acceleration_amp"] == pytest.approx(amp["pitch_acceleration"], rel=1e-9)
        assert row["surge_amp"] == pytest.approx(amp["specific_force_x"], rel=1e-9)
        assert row["heave_amp"] == pytest.approx(amp["specific_force_z"], rel=1e-9)
        assert _angle_gap(row["surge_phase_deg"], rel_x) < 1e-6
        assert _angle_gap(row["heave_phase_deg"], rel_z) < 1e-6


def test_spline_recovers_synthetic_inputs_within_two_percent(synthetic):
    trace, truth = synthetic
    rows, notes = estimate_inputs(trace, "spline")
    assert notes == []  # 157 FFT points per section: well posed
    for row in rows:
        amp, rel_x, rel_z = expected(truth, row["omega_rad_s"])
        assert row["pitch_acceleration_amp"] == pytest.approx(amp["pitch_acceleration"], rel=0.02)
        assert row["surge_amp"] == pytest.approx(amp["specific_force_x"], rel=0.02)
        assert row["heave_amp"] == pytest.approx(amp["specific_force_z"], rel=0.02)
        # 2 % of a radian, through the +/-180 deg wrap
        assert _angle_gap(row["surge_phase_deg"], rel_x) < math.degrees(0.02)
        assert _angle_gap(row["heave_phase_deg"], rel_z) < math.degrees(0.02)


def test_surge_opposite_to_pitch_reads_180_deg():
    """f_x = -c q_dot (the reference's high-frequency finding, eq. 4: f_x ~ -I_yy / (m h_R) q_dot)."""
    t = np.arange(0, 200, 0.01)
    rng = np.random.default_rng(3)
    q_dot = sum(rng.uniform(0.005, 0.02) * np.sin(w * t + rng.uniform(0, 6)) for w in np.linspace(0.3, 16, 40))
    trace = {
        "t": t,
        "pitch_acceleration": q_dot,
        "specific_force_x": -2.53 * q_dot,
        "specific_force_z": -9.81 + 0.1 * q_dot,
    }
    for fit in ("nearest", "spline"):
        rows, _ = estimate_inputs(trace, fit)
        for row in rows:
            if row["missing_reason"] is None:
                assert _angle_gap(row["surge_phase_deg"], 180.0) < 1e-6
                assert row["surge_amp"] == pytest.approx(2.53 * row["pitch_acceleration_amp"], rel=1e-9)


def test_short_record_reports_missing_and_degrades_visibly():
    t = np.arange(0, 40, 0.01)
    trace = {
        "t": t,
        "pitch_acceleration": 0.01 * np.sin(2 * t),
        "specific_force_x": 0.02 * np.sin(2 * t),
        "specific_force_z": -9.81 + 0.01 * np.sin(3 * t),
    }
    rows, notes = estimate_inputs(trace, "spline")
    missing = {r["omega_rad_s"]: r["missing_reason"] for r in rows if r["missing_reason"]}
    assert set(missing) == {0.1, 0.158, 0.251}  # 2 periods of 0.314 rad/s fill 40 s
    assert "fewer than 2 periods" in missing[0.1]
    assert notes and "33 were used" in notes[0]


@pytest.fixture(scope="module")
def hover_result(lynx):
    trace = fly_task(lynx, "hover", seed=1)
    return tailored_omct(load_washout(), [trace], fit="spline", method="both")


def test_tailored_analytic_equals_time_domain(hover_result):
    rows = hover_result["frf"]
    assert rows and not any(r["rate_limited"] for r in rows)
    for a in (r for r in rows if r["method"] == "analytic"):
        t = next(
            r for r in rows if r["method"] == "time" and r["axis"] == a["axis"] and r["omega_rad_s"] == a["omega_rad_s"]
        )
        assert t["gain"] == pytest.approx(a["gain"], rel=0.01)
        assert abs(t["phase_deg"] - a["phase_deg"]) < 1.0


def test_hover_tailored_findings(hover_result):
    """Reference: amplitudes ~50x below 1 m/s^2; surge about 180 deg from pitch above 1 rad/s;
    heave nearly uncoupled, so its tailored FRF stays close to test 10."""
    inputs = [r for r in hover_result["inputs"] if r["missing_reason"] is None]
    assert max(r["surge_amp"] for r in inputs) < 1.0 / 20
    assert max(r["heave_amp"] for r in inputs) < 1.0 / 20
    high = [r for r in inputs if r["omega_rad_s"] >= 1.0]
    assert np.mean([_angle_gap(r["surge_phase_deg"], 180.0) for r in high]) < 20.0
    test10 = {r["omega_rad_s"]: r for r in hover_result["original"] if r["test"] == 10}
    for r in hover_result["frf"]:
        if r["axis"] == "heave" and r["method"] == "analytic":
            assert r["gain"] == pytest.approx(test10[r["omega_rad_s"]]["gain"], rel=0.05)


def test_imu_noise_from_its_density_by_simulation():
    """A second method for sigma = N0 / sqrt(2 dt): white noise whose one-sided density (scipy's
    Welch estimate, the datasheet's convention) is N0, averaged over each output interval dt,
    has that standard deviation. The IMU's 0.1 s gives 0.03 sqrt(5) = 0.0671 deg/s and
    80e-6 g sqrt(5) = 0.00175 m/s^2 (the reference's N0 / sqrt(dt) at 0.3 s: 0.055, 0.0014)."""
    from scipy.signal import welch

    imu = load_imu()
    sigma = imu_noise(imu)
    assert math.degrees(sigma["rate"]) == pytest.approx(0.03 * math.sqrt(5), rel=1e-12)
    assert sigma["acceleration"] == pytest.approx(80e-6 * 9.80665 * math.sqrt(5), rel=1e-12)
    fast, n0 = 1000.0, 1.0  # Hz; unit density
    noise = np.random.default_rng(1).normal(0.0, n0 * math.sqrt(fast / 2), 2_000_000)
    _, psd = welch(noise, fs=fast, nperseg=4096)
    assert np.sqrt(np.mean(psd)) == pytest.approx(n0, rel=0.01)
    block = int(imu["output_interval"] * fast)
    averaged = noise[: noise.size // block * block].reshape(-1, block).mean(axis=1)
    unit = imu_noise({**imu, "gyro_noise_density": math.degrees(n0)})["rate"]
    assert np.std(averaged) == pytest.approx(unit, rel=0.01)
    row = {
        "omega_rad_s": 10.0,
        "pitch_acceleration_amp": 0.02,
        "surge_amp": 0.01,
        "heave_amp": 0.003,
        "surge_phase_deg": 0.0,
        "heave_phase_deg": 0.0,
        "missing_reason": None,
    }
    # pitch limit 2 * 0.0671 deg/s * 10 rad/s = 0.0234 rad/s^2 > 0.02; heave 0.003 < 2 * 0.00175
    assert {f["axis"] for f in imu_check([row])} == {"pitch", "heave"}


def test_imu_check_refuses_an_aliasing_interval():
    """15.849 rad/s needs dt <= pi / 15.849 = 0.198 s; the reference's 0.3 s aliases it."""
    row = {
        "omega_rad_s": 1.0,
        "pitch_acceleration_amp": 1.0,
        "surge_amp": 1.0,
        "heave_amp": 1.0,
        "surge_phase_deg": 0.0,
        "heave_phase_deg": 0.0,
        "missing_reason": None,
    }
    with pytest.raises(RotorcueError, match=r"output_interval = 0.3 .*0\.1982 s"):
        imu_check([row], imu={**load_imu(), "output_interval": 0.3})
    assert imu_check([row], imu={**load_imu(), "output_interval": 0.198}) == []


def test_statistics_over_runs():
    a = [{"omega_rad_s": 1.0, "x": 1.0}, {"omega_rad_s": 2.0, "x": None}]
    b = [{"omega_rad_s": 1.0, "x": 3.0}, {"omega_rad_s": 2.0, "x": 5.0}]
    mean, std = statistics([a, b], ["x"], ("omega_rad_s",))
    assert mean[0]["x"] == 2.0 and std[0]["x"] == pytest.approx(math.sqrt(2))
    assert mean[1]["x"] == 5.0 and std[1]["x"] is None and mean[1]["count"] == 2


def test_tailored_sensitivity_through_sweep(lynx):
    """Reference Fig. 14: the pitch high-pass break frequency changes the tailored surge FRF."""
    from rotorcue.omct.sweep import run_sweep

    trace = fly_task(lynx, "hover", seed=1)
    inputs, _ = estimate_inputs(trace, "spline")
    rows = run_sweep(
        load_washout(), "pitch.omega_n", [0.5, 1.5], kind="tailored", inputs=inputs, method="analytic", workers=1
    )
    at_low = {r["value"]: r["gain"] for r in rows if r["axis"] == "surge" and r["omega_rad_s"] == 0.398}
    direct = run_tailored(load_washout().with_overrides({"pitch.omega_n": 0.5}), inputs, "analytic")
    assert at_low[0.5] == next(r["gain"] for r in direct if r["axis"] == "surge" and r["omega_rad_s"] == 0.398)
    assert at_low[0.5] != pytest.approx(at_low[1.5], rel=0.05)


def test_cli_tailored_several_seeds_json(tmp_path, capsys):
    plot = tmp_path / "tailored.png"
    assert (
        main(["tailored", "--mte", "hover", "--seed", "1", "2", "--method", "analytic", "--json", "--plot", str(plot)])
        == 0
    )
    result = json.loads(capsys.readouterr().out)
    assert {"inputs", "frf", "imu", "mean", "std"} <= set(result)
    keys = {
        "omega_rad_s",
        "pitch_acceleration_amp",
        "surge_amp",
        "surge_phase_deg",
        "heave_amp",
        "heave_phase_deg",
        "missing_reason",
    }
    assert keys <= set(result["inputs"][0])
    assert {"axis", "method", "omega_rad_s", "gain", "phase_deg"} <= set(result["frf"][0])
    assert {r["run"] for r in result["frf"]} == {0, 1}
    assert plot.read_bytes()[:4] == b"\x89PNG"
