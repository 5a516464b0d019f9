"""CLI contract for the washout: show, simulate (CSV in/out), stroke limit, motion space."""

import json

import numpy as np

from rotorcue.cli import main
from rotorcue.traces import read_trace, write_trace


def _trace(tmp_path, **columns):
    t = np.arange(0, 20, 0.01)
    path = tmp_path / "in.csv"
    write_trace(path, {"t": t, **{k: v(t) for k, v in columns.items()}})
    return path


def test_mca_show_lists_blocks_and_parameters(capsys):
    assert main(["mca", "show", "--set", "surge.omega_n=0.5"]) == 0
    text = capsys.readouterr().out
    for needle in ("tilt_rate_limiter", "highpass_heave", "to_inertial", "surge.omega_n        0.5"):
        assert needle in text


def test_mca_simulate_round_trip(tmp_path, capsys):
    """Missing columns are zero (specific_force_z: -g): a pure surge pulse moves surge; heave only
    by the second-order tilt terms g (1 - cos theta) (under 5 % of the surge excursion)."""
    path = _trace(tmp_path, specific_force_x=lambda t: np.where((t > 1) & (t < 3), 1.0, 0.0))
    out = tmp_path / "out.csv"
    assert main(["mca", "simulate", "--input", str(path), "--out", str(out), "--json"]) == 0
    summary = json.loads(capsys.readouterr().out)
    assert summary["stroke"]["in_stroke"]
    result = read_trace(out)
    assert {"simulator_specific_force_x", "simulator_pitch", "actuator_1", "actuator_6"} <= set(result)
    assert np.max(np.abs(result["simulator_x"])) > 0.05
    assert np.max(np.abs(result["simulator_z"])) < 0.05 * np.max(np.abs(result["simulator_x"]))
    assert result["simulator_specific_force_z"][0] == -9.81


def test_mca_simulate_unknown_column_exits_2(tmp_path, capsys):
    path = _trace(tmp_path, surge_force=lambda t: 0 * t)
    assert main(["mca", "simulate", "--input", str(path), "--out", str(tmp_path / "o.csv")]) == 2
    assert "unknown column(s) ['surge_force']" in capsys.readouterr().err


def test_mca_simulate_bad_setting_exits_2(tmp_path, capsys):
    path = _trace(tmp_path, specific_force_x=lambda t: 0 * t)
    assert (
        main(["mca", "simulate", "--input", str(path), "--out", str(tmp_path / "o.csv"), "--set", "heave.zeta=0"]) == 2
    )
    assert "heave.zeta = 0.0" in capsys.readouterr().err


def test_stroke_limited_run_stays_in_stroke(tmp_path, capsys):
    """5 m/s^2 surge at 0.5 rad/s asks ~1.3 m of surge, past the buffers; --stroke-limit keeps the legs inside."""
    path = _trace(tmp_path, specific_force_x=lambda t: 5.0 * np.sin(0.5 * t) * (t < 12.6))
    free, limited = tmp_path / "free.csv", tmp_path / "limited.csv"
    assert main(["mca", "simulate", "--input", str(path), "--out", str(free), "--json"]) == 0
    report = json.loads(capsys.readouterr().out)["stroke"]
    assert not report["in_stroke"]
    assert main(["mca", "simulate", "--input", str(path), "--out", str(limited), "--stroke-limit", "--json"]) == 0
    capsys.readouterr()
    lim = read_trace(limited)
    legs = np.column_stack([lim[f"actuator_{i}"] for i in range(1, 7)])
    low, high = report["operational_range_m"]
    assert legs.min() >= low - 1e-9 and legs.max() <= high + 1e-9
    unclipped = lim["stroke_clipped"] == 0
    np.testing.assert_allclose(lim["simulator_x"][unclipped], read_trace(free)["simulator_x"][unclipped], atol=1e-9)
    assert np.max(np.abs(lim["simulator_x"])) < np.max(np.abs(read_trace(free)["simulator_x"]))


def test_motion_space_plot(tmp_path):
    out = tmp_path / "ms.png"
    assert main(["plot", "motion-space", "--out", str(out), "--json"]) == 0
    assert out.read_bytes()[:4] == b"\x89PNG"
