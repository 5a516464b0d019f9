"""The OMCT explorer: its logic without a browser, and the page in a real headless browser."""

import html
import os
import re
import shutil
import socket
import subprocess
import sys
import time

import numpy as np
import pytest

from rotorcue.cueing.parameters import load_washout
from rotorcue.errors import RotorcueError
from rotorcue.explore.state import Explorer, safe_name
from rotorcue.omct.run import run_omct


def _flat_trace(duration=20.0, dt=0.01):
    t = np.arange(0.0, duration, dt)
    return {
        "t": t,
        "specific_force_x": 0.5 * np.sin(0.7 * t),
        "specific_force_z": -9.81 + 0.3 * np.sin(1.3 * t),
        "pitch_acceleration": 0.05 * np.sin(0.9 * t),
    }


def test_a_setting_change_gives_the_library_answer(tmp_path):
    """Test 6 at 1 rad/s after a change of the surge low-pass equals run_omct's for that setting;
    the 100-point curve passes through the 12 points (same describing function, same branch)."""
    explorer = Explorer(load_washout("srs_reference"), save_dir=tmp_path)
    explorer.set("surge.omega_lp", 0.8)
    view = explorer.bode()[6]
    expected = run_omct(load_washout("srs_reference", {"surge.omega_lp": 0.8}), tests=[6], method="analytic")
    np.testing.assert_allclose(view["points_gain"], [r["gain"] for r in expected], rtol=1e-12)
    np.testing.assert_allclose(view["points_phase_deg"], [r["phase_deg"] for r in expected], rtol=1e-12, atol=1e-9)
    on_curve = np.interp(np.log(view["points_omega"]), np.log(view["omega"]), view["phase_deg"])
    assert np.max(np.abs(on_curve - view["points_phase_deg"])) < 5.0


@pytest.mark.parametrize("seed", range(4))
def test_the_phase_line_runs_through_its_own_points(tmp_path, seed):
    """#28: test 6's line was drawn 360 deg from its own markers after the dip where the
    rate-limited curve wraps the other way from the points' linear guide (40 of 750 random
    curves). Each line now lies on the branch of its points: within 1 deg of them at all 12
    frequencies, for random surge and pitch settings and amplitudes (the first case is one that
    failed, found by that search)."""
    rng = np.random.default_rng(seed)
    settings = [
        {"surge.omega_n": 2.2852, "surge.omega_lp": 2.8293, "pitch.omega_n": 1.0562, "surge.zeta_lp": 1.2461},
        *(
            {
                "surge.omega_n": float(rng.uniform(0.1, 3)),
                "surge.omega_lp": float(rng.uniform(0.3, 5)),
                "pitch.omega_n": float(rng.uniform(0.1, 3)),
                "surge.zeta_lp": float(rng.uniform(0.3, 1.5)),
            }
            for _ in range(10)
        ),
    ]
    for number, overrides in enumerate(settings):
        explorer = Explorer(load_washout("srs_reference", overrides), save_dir=tmp_path)
        explorer.set("tests", [1, 2, 6, 7, 10])
        explorer.set("amplitude_scale", 0.98 if number == 0 else float(rng.uniform(0.2, 2.5)))
        for test, view in explorer.bode().items():
            on_line = np.interp(np.log(view["points_omega"]), np.log(view["omega"]), view["phase_deg"])
            assert np.max(np.abs(on_line - view["points_phase_deg"])) < 1.0, (overrides, test)


@pytest.mark.parametrize(
    "key, value, named",
    [
        ("surge.omega_lp", 50, "0.05 <= value <= 10"),
        ("surge.omega_lp", "abc", "a number"),
        ("surge.omega_lp", float("nan"), "finite"),
        ("surge.gain", -0.1, "0 <= value"),
        ("bogus.key", 1, "setting"),
        ("structure", "other", "reid-nahon"),
        ("tests", [6, 6], "distinct"),
        ("tests", [], "at least one"),
        ("amplitude_scale", 10, "scale <="),
    ],
)
def test_out_of_range_values_never_reach_the_setting(tmp_path, key, value, named):
    explorer = Explorer(load_washout("srs_reference"), save_dir=tmp_path)
    before = explorer.washout
    with pytest.raises(RotorcueError, match=re.escape(named)):
        explorer.set(key, value)
    assert explorer.washout == before


def test_stroke_view_flags_a_setting_beyond_the_stroke(tmp_path):
    """A surge high-pass break frequency of 0.01 rad/s lets the test-6 drive (1 m/s^2 at
    0.1 rad/s: 100 m of unwashed travel) far past SIMONA's stroke; the reference settings stay in."""
    explorer = Explorer(load_washout("srs_reference"), _flat_trace(), "trace", tmp_path)
    explorer.set("tests", [6])
    assert not explorer.stroke()["exceeded"]
    explorer.set("surge.omega_n", 0.01)
    stroke = explorer.stroke()
    assert stroke["exceeded"] and stroke["omct"] > 1


def test_save_is_safe_and_loads_back(tmp_path):
    explorer = Explorer(load_washout("srs_reference"), save_dir=tmp_path)
    explorer.set("surge.omega_lp", 0.8)
    path = explorer.save("../../etc/passwd")
    assert path.parent == tmp_path and path.name == "etc_passwd.toml"
    assert explorer.save("../../etc/passwd").name == "etc_passwd-2.toml"
    assert safe_name("") == "explorer" and safe_name("/") == "explorer" and "/" not in safe_name("a/b\\c..d")
    loaded = load_washout(path)
    assert loaded.value("surge.omega_lp") == 0.8 and loaded == explorer.washout
    assert "rotorcue explore" in path.read_text()
    explorer.reset()
    assert explorer.washout == load_washout("srs_reference")


def test_views_of_a_task(tmp_path):
    explorer = Explorer(load_washout("srs_reference"), _flat_trace(), "trace", tmp_path)
    views = explorer.views()
    assert set(views) == {"bode", "criteria", "stroke", "trace", "tailored"}
    assert views["stroke"]["task"] is not None and views["trace"]["t"].size == 2000
    assert {r["axis"] for r in views["tailored"]["tailored"]} == {"pitch", "surge", "heave"}


# ------------------------------------------------------------------ the page in a browser
CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
DRIVER = shutil.which("chromedriver")
_DEEP = """
const [cls, inner] = arguments;
function walk(root) {
  for (const el of root.querySelectorAll('*')) {
    if (el.classList && el.classList.contains(cls)) return el;
    if (el.shadowRoot) { const r = walk(el.shadowRoot); if (r) return r; }
  }
  return null;
}
const host = walk(document);
if (!host) return null;
return inner ? (host.shadowRoot || host).querySelector(inner) : host;
"""
_MODEL = (
    "const d = window.Bokeh && Bokeh.documents[0]; if (!d) return null; const m = d.get_model_by_name(arguments[0]);"
    " return m ? m.data[arguments[1]] : null;"
)
_MESSAGE = (
    "const d = Bokeh.documents[0]; for (const m of d._all_models.values()) { if (m.css_classes && "
    "m.css_classes.includes('message')) return m.text; } return null;"
)


def _wait(condition, timeout=30.0):
    start = time.time()
    while time.time() - start < timeout:
        value = condition()
        if value:
            return value
        time.sleep(0.2)
    raise AssertionError("timed out")


@pytest.fixture
def page(tmp_path):
    missing = [name for name, path in (("chromium", CHROMIUM), ("chromedriver", DRIVER)) if path is None]
    try:
        import panel  # noqa: F401
        from selenium import webdriver
    except ImportError as exc:
        missing.append(exc.name)
    if missing:
        pytest.skip(
            f"browser test needs {', '.join(missing)} (Debian: apt install chromium chromium-driver; "
            "pip install 'rotorcue[explore]' selenium)"
        )
    from selenium.webdriver.chrome.options import Options
    from selenium.webdriver.chrome.service import Service

    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        port = probe.getsockname()[1]
    server = subprocess.Popen(
        [sys.executable, "-m", "rotorcue.cli", "explore", "--port", str(port), "--save-dir", str(tmp_path)],
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
        env={**os.environ, "PYTHONUNBUFFERED": "1"},
    )
    try:
        line = ""
        while "rotorcue explorer at" not in line:
            line = server.stdout.readline()
            assert line or server.poll() is None, "the explorer did not start"
        url = line.split(" at ", 1)[1].strip()
        assert url.startswith(f"http://127.0.0.1:{port}/")
        options = Options()
        options.binary_location = CHROMIUM
        for argument in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage"):
            options.add_argument(argument)
        driver = webdriver.Chrome(service=Service(DRIVER), options=options)
        try:
            driver.get(url)
            yield driver, tmp_path
        finally:
            driver.quit()
    finally:
        server.terminate()
        server.wait(timeout=10)


def test_page_in_a_real_browser(page):
    """The page loads; typing a surge low-pass break frequency redraws test 6 at 1 rad/s to the
    library's value; an out-of-range value is refused with its range and changes nothing; a
    setting inside the stroke turns the stroke bar green and one beyond it red; saving writes a file
    the CLI loads."""
    from selenium.webdriver.common.keys import Keys

    from rotorcue.cli import main

    driver, folder = page
    one = 5  # 1 rad/s is the sixth OMCT frequency
    initial = _wait(lambda: (driver.execute_script(_MODEL, "points_6", "gain") or [None] * 6)[one])
    reference = run_omct(load_washout("srs_reference"), tests=[6], method="analytic")[one]["gain"]
    assert initial == pytest.approx(reference, rel=1e-9)

    def type_into(key, text):
        field = _wait(lambda: driver.execute_script(_DEEP, "field-" + key.replace(".", "-"), "input"))
        driver.execute_script("arguments[0].value = ''", field)  # no event: the typing below is the edit
        field.send_keys(text, Keys.ENTER)

    type_into("surge.omega_lp", "0.8")
    expected = run_omct(load_washout("srs_reference", {"surge.omega_lp": 0.8}), tests=[6], method="analytic")[one][
        "gain"
    ]
    moved = _wait(
        lambda: (lambda g: g if g and abs(g[one] - initial) > 1e-6 else None)(
            driver.execute_script(_MODEL, "points_6", "gain")
        )
    )
    assert moved[one] == pytest.approx(expected, rel=1e-9)
    type_into("surge.omega_lp", "50")
    message = _wait(
        lambda: (lambda m: m if m and "Refused" in m else None)(
            html.unescape(html.unescape(driver.execute_script(_MESSAGE) or ""))
        )
    )
    assert "0.05 <= value <= 10" in message
    assert driver.execute_script(_MODEL, "points_6", "gain")[one] == pytest.approx(expected, rel=1e-9)
    # The packaged settings leave the stroke in tests 1 and 2 at 0.1 rad/s (the uncompensated surge
    # channel carries their g sin(theta)): red; a stiffer surge high-pass brings it in, a soft one out.
    assert driver.execute_script(_MODEL, "stroke", "color")[0] == "red"
    type_into("surge.omega_n", "2")
    _wait(lambda: driver.execute_script(_MODEL, "stroke", "color")[0] == "green")
    type_into("surge.omega_n", "0.01")
    _wait(lambda: driver.execute_script(_MODEL, "stroke", "color")[0] == "red")
    name = _wait(lambda: driver.execute_script(_DEEP, "save-name", "input"))
    driver.execute_script("arguments[0].value = ''", name)
    name.send_keys("../my settings", Keys.ENTER)
    button = _wait(lambda: driver.execute_script(_DEEP, "save", "button"))
    button.click()
    # The save is whole or absent: its hidden temporary may be seen while it is written, never kept.
    saved = _wait(lambda: [p for p in folder.glob("*.toml") if not p.name.startswith(".")])
    assert [p.name for p in saved] == ["my_settings.toml"]
    assert _wait(lambda: not [p for p in folder.iterdir() if p.name.startswith(".")])  # nothing hidden left
    assert main(["mca", "show", "--mca", str(saved[0])]) == 0
    assert load_washout(saved[0]).value("surge.omega_n") == 0.01
