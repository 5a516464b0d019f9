"""Mission task elements: turbulence statistics, task performance, eq. 3-19, spectra, CLI."""

import json
import math

import numpy as np
import pytest
from scipy.signal import welch

from rotorcue.cli import main
from rotorcue.errors import RotorcueError
from rotorcue.mte.scoring import score_hover, score_takeoff_abort
from rotorcue.mte.spectra import amplitude_phase
from rotorcue.mte.tasks import fly_task, load_mte_settings
from rotorcue.mte.turbulence import DrydenSettings, dryden_gusts, dryden_spectrum

KNOT, FOOT = 0.514444, 0.3048


@pytest.fixture(scope="module")
def settings():
    return load_mte_settings()


@pytest.fixture(scope="module")
def takeoff(lynx, settings):
    return fly_task(lynx, "takeoff-abort", settings=settings)


def test_dryden_scale_lengths_match_table_3_1():
    s = DrydenSettings()
    assert s.length_u / FOOT == pytest.approx(944.7, abs=0.05)
    assert s.length_w / FOOT == pytest.approx(250.0)


def test_dryden_variance_and_spectrum():
    """Long record: standard deviations within 5 % of sigma; Welch PSD follows the Dryden shape."""
    s = DrydenSettings()
    t = np.arange(0, 40000, 0.1)
    gusts = dryden_gusts(t, s, seed=7)
    np.testing.assert_allclose(gusts.std(axis=0), [s.sigma_u, s.sigma_w], rtol=0.05)
    f, psd = welch(gusts.T, fs=10.0, nperseg=4096)
    omega = 2 * np.pi * f
    band = (omega > 0.05) & (omega < 5.0)
    expected = np.array(dryden_spectrum(s, omega[band]))
    measured = psd[:, band] / (2 * np.pi)  # per Hz -> per rad/s
    ratio = np.exp(np.mean(np.log(measured / expected), axis=1))
    np.testing.assert_allclose(ratio, 1.0, rtol=0.1)


def test_lateral_dryden_variance_and_spectrum():
    """gust_v: standard deviation within 5 % of sigma_v over a long record, Welch PSD within 10 %
    of sigma_v^2 (2 L_v / (pi V)) (1 + 3 x) / (1 + x)^2, x = (2 L_v omega / V)^2; another seed
    gives another record."""
    from rotorcue.mte.turbulence import dryden_lateral_gusts, dryden_lateral_spectrum

    s = DrydenSettings()
    assert 2 * s.length_v == pytest.approx(s.length_u) and s.sigma_v == s.sigma_u
    t = np.arange(0, 40000, 0.1)
    gust = dryden_lateral_gusts(t, s, seed=7)
    assert gust.std() == pytest.approx(s.sigma_v, rel=0.05)
    f, psd = welch(gust, fs=10.0, nperseg=4096)
    omega = 2 * np.pi * f
    band = (omega > 0.05) & (omega < 5.0)
    ratio = np.exp(np.mean(np.log(psd[band] / (2 * np.pi) / dryden_lateral_spectrum(s, omega[band]))))
    assert ratio == pytest.approx(1.0, rel=0.1)
    assert not np.allclose(dryden_lateral_gusts(t[:1000], s, seed=8), gust[:1000])


def test_same_seed_same_gusts_different_seed_different():
    t = np.arange(0, 100, 0.01)
    a, b, c = dryden_gusts(t, seed=1), dryden_gusts(t, seed=1), dryden_gusts(t, seed=2)
    np.testing.assert_array_equal(a, b)
    assert np.max(np.abs(a - c)) > 0.5


def test_cli_bad_seed_and_unwritable_output_exit_2(tmp_path, capsys):
    with pytest.raises(SystemExit) as exit_:
        main(["mte", "hover", "--seed", "-1"])
    assert exit_.value.code == 2 and "--seed: '-1' is out of range" in capsys.readouterr().err
    with pytest.raises(SystemExit) as exit_:
        main(["mte", "takeoff-abort", "--out", str(tmp_path / "missing" / "trace.csv")])
    assert exit_.value.code == 2 and "does not exist" in capsys.readouterr().err


def test_dryden_rejects_bad_altitude():
    with pytest.raises(RotorcueError, match="altitude_ft = 5000"):
        dryden_gusts(np.arange(0, 1, 0.01), DrydenSettings(altitude_ft=5000))


def test_takeoff_abort_performance(takeoff, settings):
    speed_kt = takeoff["ground_speed"].max() / KNOT
    assert 40 <= speed_kt <= 50
    assert np.max(np.abs(takeoff["altitude"] - takeoff["altitude_ref"])) < 1.0
    assert abs(takeoff["x"][-1] - takeoff["x_ref"][-1]) < 20 * FOOT
    score = score_takeoff_abort(takeoff, settings)
    assert math.isfinite(score["time_to_complete"]["value"])
    assert score["time_to_complete"]["level"] in ("desired", "adequate", "not adequate")
    assert score["level"] in ("desired", "adequate", "not adequate")


@pytest.mark.parametrize("seed", [1, 2, 3, 4, 5])
def test_hover_stabilises_within_adequate_time(lynx, settings, seed):
    trace = fly_task(lynx, "hover", seed=seed, settings=settings)
    assert np.std(trace["gust_u"]) > 0.5  # turbulence is really on
    score = score_hover(trace, settings)
    assert score["time_to_stabilise"]["value"] <= 8.0
    assert {"longitudinal_position", "altitude", "hold"} <= set(score)


def test_specific_forces_equal_eq_3_19_from_states(takeoff, lynx):
    """f_x = u_dot + g sin(theta) + w q, f_z = w_dot - g cos(theta) - u q, derivatives by
    central differences of the sampled states (a second method), rms error < 1e-3 m/s^2."""
    t, u, w, theta, q = (takeoff[k] for k in ("t", "u", "w", "theta", "q"))
    g = lynx.params.gravity
    dt = t[1] - t[0]
    inner = slice(1, -1)
    u_dot = (u[2:] - u[:-2]) / (2 * dt)
    w_dot = (w[2:] - w[:-2]) / (2 * dt)
    fx = u_dot + g * np.sin(theta[inner]) + w[inner] * q[inner]
    fz = w_dot - g * np.cos(theta[inner]) - u[inner] * q[inner]
    assert np.sqrt(np.mean((fx - takeoff["specific_force_x"][inner]) ** 2)) < 1e-3
    assert np.sqrt(np.mean((fz - takeoff["specific_force_z"][inner]) ** 2)) < 1e-3


def test_spectrum_of_sinusoids():
    """Two cosines on bins, plus a mean: amplitudes, phases (cosine reference) and mean come back."""
    t = np.arange(0, 100, 0.01)
    w1, w2 = 2 * np.pi * 3 / 100, 2 * np.pi * 40 / 100
    x = 0.7 + 1.5 * np.cos(w1 * t + 0.4) + 0.2 * np.cos(w2 * t - 2.0)
    omega, amplitude, phase = amplitude_phase(t, x)
    for w, a, p in ((w1, 1.5, 0.4), (w2, 0.2, -2.0)):
        k = int(np.argmin(np.abs(omega - w)))
        assert amplitude[k] == pytest.approx(a, rel=1e-9)
        assert phase[k] == pytest.approx(np.degrees(p), abs=1e-6)
    assert amplitude[0] == pytest.approx(0.7, rel=1e-9)
    _, hann, _ = amplitude_phase(t, x, window="hann")
    assert hann[3] == pytest.approx(1.5, rel=1e-9)  # coherent gain corrected


def test_cli_mte_json_and_csv(tmp_path, capsys):
    out, plot = tmp_path / "trace.csv", tmp_path / "mte.png"
    assert main(["mte", "takeoff-abort", "--json", "--out", str(out), "--plot", str(plot)]) == 0
    summary = json.loads(capsys.readouterr().out)
    assert {"task", "duration_s", "max_speed_m_s", "ads33", "simulator", "trace"} <= set(summary)
    assert summary["trace"] == str(out) and "level" in summary["ads33"]
    assert {"value", "desired", "adequate", "unit"} <= set(summary["ads33"]["time_to_complete"])
    assert {"actuator_min_m", "actuator_max_m", "in_stroke"} <= set(summary["simulator"])
    header = out.read_text().splitlines()[0].split(",")
    for column in (
        "t",
        "u",
        "w",
        "theta",
        "q",
        "theta0",
        "theta1s",
        "x",
        "altitude",
        "specific_force_x",
        "specific_force_z",
        "pitch_acceleration",
    ):
        assert column in header
    assert plot.read_bytes()[:4] == b"\x89PNG"
    assert main(["spectrum", str(out), "--json"]) == 0
    spectra = json.loads(capsys.readouterr().out)
    assert set(spectra) == {"specific_force_x", "specific_force_z", "pitch_acceleration"}


def test_cli_mte_bad_task_exits_2(capsys):
    with pytest.raises(SystemExit) as exc:
        main(["mte", "circuit"])
    assert exc.value.code == 2
