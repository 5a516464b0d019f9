"""Bad input gets a clear error; the CLI contract (exit 2, JSON keys)."""

import json
import math
import subprocess
import sys

import pytest

from rotorcue.cli import main
from rotorcue.config import default_path
from rotorcue.errors import RotorcueError
from rotorcue.heli.parameters import load_parameters
from rotorcue.heli.trim import numeric_trim


def test_defaults_load_through_the_package_not_the_cwd(tmp_path):
    """Run from an empty directory: the packaged models must still load."""
    code = "from rotorcue.heli.parameters import load_parameters; print(load_parameters().mass)"
    out = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, capture_output=True, text=True, check=True)
    assert float(out.stdout) == 4313.7


def _user_file(tmp_path, **changes):
    text = default_path("lynx.toml").read_text()
    for key, value in changes.items():
        start = text.index(f"[{key}]\nvalue = ") + len(f"[{key}]\nvalue = ")
        end = text.index("\n", start)
        text = text[:start] + value + text[end:]
    path = tmp_path / "heli.toml"
    path.write_text(text)
    return path


def test_negative_mass_is_named(tmp_path):
    with pytest.raises(RotorcueError, match=r"mass = -1\.0 .*> 0"):
        load_parameters(_user_file(tmp_path, mass="-1.0"))


def test_drag_area_number_overrides_disk(tmp_path):
    assert load_parameters(_user_file(tmp_path, drag_area="2.5")).drag_area == 2.5
    assert load_parameters().drag_area == pytest.approx(math.pi * 6.4**2)


@pytest.mark.parametrize("speed, match", [(0.31 * 228.032, "mu <= 0.3"), (math.nan, "finite"), (-1.0, "0 <= speed")])
def test_bad_speed(lynx, speed, match):
    with pytest.raises(RotorcueError, match=match):
        numeric_trim(lynx, speed)


def test_inflow_failure_names_the_point(lynx):
    """One Newton step from the hover guess cannot reach 1e-13 at 40 m/s: an error, not a value."""
    from rotorcue.heli.model import HelicopterModel

    starved = HelicopterModel(lynx.params, inflow_iterations=1)
    with pytest.raises(RotorcueError, match=r"inflow .*did not converge at u=40.*theta0=0.2.*theta1s="):
        starved.evaluate([40.0, 0.0, 0.0, 0.0], [0.2, 0.05])


def test_cli_bad_speed_exits_2_without_traceback():
    proc = subprocess.run(
        [sys.executable, "-m", "rotorcue.cli", "trim", "--speed", "nan"], capture_output=True, text=True
    )
    assert proc.returncode == 2
    assert "--speed: 'nan' is out of range" in proc.stderr and "Traceback" not in proc.stderr


def test_cli_missing_model_file_exits_2(capsys):
    assert main(["trim", "--model", "/nonexistent.toml"]) == 2
    assert "not found" in capsys.readouterr().err


def test_cli_trim_json_keys(capsys):
    assert main(["trim", "--speed", "0", "10", "--json"]) == 0
    points = json.loads(capsys.readouterr().out)
    assert [p["speed_m_s"] for p in points] == [0.0, 10.0]
    assert set(points[0]) == {
        "speed_m_s",
        "mu",
        "theta0_rad",
        "theta1s_rad",
        "pitch_rad",
        "lambda_i",
        "a1_rad",
        "thrust_n",
        "residual",
        "method",
    }


def test_cli_derivatives_json_with_padfield(capsys):
    assert main(["derivatives", "--speed", "0", "--compare", "padfield", "--json"]) == 0
    report = json.loads(capsys.readouterr().out)[0]
    assert {"speed_m_s", "trim", "stability", "control", "eigenvalues", "modes", "padfield"} <= set(report)
    assert report["padfield"]["speed_kt"] == 0
    assert set(report["padfield"]["stability"]) == set(report["stability"])
    assert len(report["eigenvalues"]) == 4


@pytest.mark.parametrize("figure", ["trim", "eigenvalues", "phugoid"])
def test_cli_plots_write_png(tmp_path, figure):
    out = tmp_path / f"{figure}.png"
    assert main(["plot", figure, "--out", str(out)]) == 0
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
