"""The OMCT explorer: its logic without a browser, and the page in a real headless browser."""

import html
import json
import math
import os
import re
import shutil
import socket
import subprocess
import sys
import time

import numpy as np
import pytest

from rotorcue.cueing.engine import WashoutEngine
from rotorcue.cueing.parameters import load_washout
from rotorcue.errors import RotorcueError
from rotorcue.explore.figures import write_static_page
from rotorcue.explore.state import CHANNELS, Explorer, safe_name
from rotorcue.omct.run import run_omct
from rotorcue.outputs import made_by_rotorcue


def _flat_trace(duration=20.0, dt=0.01):
    t = np.arange(0.0, duration, dt)
    return {
        "t": t,
        "specific_force_x": 0.5 * np.sin(0.7 * t),
        "specific_force_z": -9.81 + 0.3 * np.sin(1.3 * t),
        "pitch_acceleration": 0.05 * np.sin(0.9 * t),
    }


def _six_axis_trace(duration=30.0, dt=0.01):
    """A trace moving every axis: each input a sinusoid of its own frequency."""
    t = np.arange(0.0, duration, dt)
    trace = _flat_trace(duration, dt)
    trace.update(
        {
            "specific_force_y": 0.4 * np.sin(0.6 * t),
            "roll_acceleration": 0.08 * np.sin(0.8 * t),
            "yaw_acceleration": 0.03 * np.sin(1.1 * t),
        }
    )
    return trace


def test_a_setting_change_gives_the_library_answer(tmp_path):
    """Test 6 at 1 rad/s after a change of the surge low-pass equals run_omct's for that setting;
    the 100-point curve passes through the 12 points (same describing function, same branch)."""
    explorer = Explorer(load_washout("srs_reference"), save_dir=tmp_path)
    explorer.set("surge.omega_lp", 0.8)
    view = explorer.bode()[6]
    expected = run_omct(load_washout("srs_reference", {"surge.omega_lp": 0.8}), tests=[6], method="analytic")
    np.testing.assert_allclose(view.points_gain, [r["gain"] for r in expected], rtol=1e-12)
    np.testing.assert_allclose(view.points_phase_deg, [r["phase_deg"] for r in expected], rtol=1e-12, atol=1e-9)
    on_curve = np.interp(np.log(view.points_omega), np.log(view.omega), view.phase_deg)
    assert np.max(np.abs(on_curve - view.points_phase_deg)) < 5.0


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
            on_line = np.interp(np.log(view.points_omega), np.log(view.omega), view.phase_deg)
            assert np.max(np.abs(on_line - view.points_phase_deg)) < 1.0, (overrides, test)


def test_the_tours_notch_of_test_6(tmp_path):
    """The guided tour's exercise 1 (docs/explorer.md): with the surge high-pass and the tilt
    low-pass both at 1 rad/s with damping 1 (the reference's damping), the uncompensated test 6 is
    K s^2/(s+1)^2 + K/(s+1)^2 = K (s^2+1)/(s+1)^2 (by hand), so its gain is
    K |1 - w^2| / (1 + w^2), zero at 1 rad/s; K = 0.7. The rate limit raised to 30 deg/s keeps the
    tilt linear at every OMCT frequency."""
    explorer = Explorer(load_washout("srs_reference"), save_dir=tmp_path)
    assert explorer.washout.structure == "uncompensated"
    explorer.set("surge.omega_lp", 1.0).set("tilt.rate_limit", 30.0).set("tests", [6])
    curve = explorer.bode()[6]
    w = curve.points_omega
    np.testing.assert_allclose(curve.points_gain, 0.7 * np.abs(1 - w**2) / (1 + w**2), rtol=1e-9, atol=1e-12)


@pytest.mark.parametrize(
    "key, value, named",
    [
        ("surge.omega_lp", 50, "0.05 <= value <= 10"),
        ("surge.omega_lp", "abc", "a number"),
        ("surge.omega_lp", float("nan"), "finite"),
        ("surge.omega_lp", True, "surge.omega_lp"),
        ("surge.gain", -0.1, "0 <= value"),
        ("tilt.rate_limit", 0, "0.1 <= value <= 30"),
        ("bogus.key", 1, "setting"),
        ("structure", "other", "reid-nahon"),
        ("structure", True, "reid-nahon"),
        ("tests", [6, 6], "distinct"),
        ("tests", [], "at least one"),
        ("tests", [True], "distinct"),
        ("tests", "6", "distinct"),
        ("amplitude_scale", 10, "scale <="),
        ("amplitude_scale", 0.0, "0.05 <= scale"),
    ],
)
def test_out_of_range_values_never_reach_the_setting(tmp_path, key, value, named):
    explorer = Explorer(load_washout("srs_reference"), save_dir=tmp_path)
    before = explorer.washout, explorer.tests, explorer.amplitude_scale
    with pytest.raises(RotorcueError, match=re.escape(named)):
        explorer.set(key, value)
    assert (explorer.washout, explorer.tests, explorer.amplitude_scale) == before


def test_settings_by_channel_with_the_reference_marked(tmp_path):
    """Every setting sits in its channel (the six axes, then the tilt), break frequencies and the
    rate limit on log sliders, and the mark is the value in the reference's own settings file
    (srs_reference.toml), whatever file the page starts from."""
    explorer = Explorer(load_washout("paper"), save_dir=tmp_path)
    reference = load_washout("srs_reference")
    channels = explorer.channels()
    assert tuple(channels) == CHANNELS == ("roll", "pitch", "yaw", "surge", "sway", "heave", "tilt")
    assert [s.name for s in channels["tilt"]] == ["rate_limit"]
    for setting in explorer.settings():
        assert setting.key == f"{setting.channel}.{setting.name}"
        assert setting.reference == reference.value(setting.key)
        assert setting.log == (setting.name in ("omega_n", "omega_lp", "rate_limit"))
        assert setting.low <= setting.value <= setting.high


def test_reset_one_channel_keeps_the_others(tmp_path):
    explorer = Explorer(load_washout("srs_reference"), save_dir=tmp_path)
    explorer.set("surge.omega_lp", 0.8).set("surge.gain", 0.5).set("pitch.omega_n", 2.0)
    explorer.reset("surge")
    assert explorer.washout == load_washout("srs_reference", {"pitch.omega_n": 2.0})
    with pytest.raises(RotorcueError, match="channel"):
        explorer.reset("bogus")


def test_stroke_view_flags_a_setting_beyond_the_stroke(tmp_path):
    """A surge high-pass break frequency of 0.01 rad/s lets the test-6 drive (1 m/s^2 at
    0.1 rad/s: 100 m of unwashed travel) far past SIMONA's stroke; the reference settings stay in."""
    explorer = Explorer(load_washout("srs_reference"), _flat_trace(), "trace", tmp_path)
    explorer.set("tests", [6])
    assert not explorer.stroke().exceeded
    explorer.set("surge.omega_n", 0.01)
    stroke = explorer.stroke()
    assert stroke.exceeded and stroke.omct > 1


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


def test_views_of_a_three_axis_task(tmp_path):
    explorer = Explorer(load_washout("srs_reference"), _flat_trace(), "trace", tmp_path)
    views = explorer.views()
    assert views.stroke.task is not None
    assert [a.axis for a in views.trace.axes] == ["pitch", "surge", "heave"]
    assert {r["axis"] for r in views.tailored.tailored} == {"pitch", "surge", "heave"}


def test_a_six_axis_task_on_every_axis(tmp_path):
    """A trace moving all six axes is shown on all six, tailored on all six. The aircraft's roll
    rate is its roll acceleration 0.08 sin(0.8 t) integrated from rest, 0.1 (1 - cos 0.8 t) rad/s
    (by hand); the simulator's, integrated from the washout's angular acceleration, equals the
    derivative of the simulator's roll angle (a second method: with roll alone among the
    rotations the Euler rate is the body rate)."""
    trace = {k: v for k, v in _six_axis_trace().items() if k not in ("pitch_acceleration", "yaw_acceleration")}
    explorer = Explorer(load_washout("srs_reference"), _six_axis_trace(), "six", tmp_path)
    views = explorer.views()
    assert [a.axis for a in views.trace.axes] == ["roll", "pitch", "yaw", "surge", "sway", "heave"]
    assert {r["axis"] for r in views.tailored.tailored} == {"roll", "pitch", "yaw", "surge", "sway", "heave"}
    units = {a.axis: (a.cue, a.unit) for a in views.trace.axes}
    assert units["roll"] == ("p", "deg/s") and units["sway"] == ("f_y", "m/s^2")
    roll_only = Explorer(load_washout("srs_reference"), trace, "roll", tmp_path)
    roll = next(a for a in roll_only.through_washout().axes if a.axis == "roll")
    t = trace["t"]
    np.testing.assert_allclose(roll.aircraft, np.degrees(0.1 * (1 - np.cos(0.8 * t))), atol=1e-4)
    engine = WashoutEngine(roll_only.washout, 0.01).run({k: v for k, v in trace.items() if k != "t"})
    angle_rate = np.degrees(np.gradient(engine["simulator_roll"], t))
    np.testing.assert_allclose(roll.simulator[5:-5], angle_rate[5:-5], atol=2e-3 * np.max(np.abs(angle_rate)))


def test_pin_and_compare(tmp_path):
    """Pinned at the reference setting, then the surge low-pass moved: the comparison names the
    setting, gives test 6 at 1 rad/s for both settings as run_omct gives them, and leaves out the
    roll and yaw tests (3, 5), which no surge setting reaches; the pinned views are the reference's."""
    explorer = Explorer(load_washout("srs_reference"), _flat_trace(), "trace", tmp_path)
    assert explorer.comparison() == ()
    pinned = explorer.pin()
    explorer.set("surge.omega_lp", 0.8)
    rows = {m.name: m for m in explorer.comparison()}
    assert rows["surge.omega_lp"].pinned == 2.0 and rows["surge.omega_lp"].current == 0.8
    one = 5  # 1 rad/s is the sixth OMCT frequency
    before = run_omct(load_washout("srs_reference"), tests=[6], method="analytic")[one]["gain"]
    after = run_omct(load_washout("srs_reference", {"surge.omega_lp": 0.8}), tests=[6], method="analytic")[one]
    gain = rows["test 6 gain at 1 rad/s"]
    assert gain.pinned == pytest.approx(before, rel=1e-12) and gain.current == pytest.approx(after["gain"], rel=1e-12)
    assert gain.difference == pytest.approx(after["gain"] - before, rel=1e-9)
    assert not any(name.startswith(("test 3 ", "test 5 ")) for name in rows)
    assert {"OMCT stroke used", "task stroke used", "tailored surge gain at 1 rad/s"} <= set(rows)
    assert pinned.views.bode[6].points_gain[one] == pytest.approx(before, rel=1e-12)
    assert explorer.unpin().comparison() == ()


def test_the_static_page_is_whole_and_marked(tmp_path):
    """The export is one HTML file carrying BokehJS itself (no script fetched from a server),
    marked as rotorcue's (so a later export may replace it, nothing else), with the comparison."""
    explorer = Explorer(load_washout("srs_reference"), save_dir=tmp_path)
    explorer.pin()
    explorer.set("surge.omega_lp", 0.8)
    path = write_static_page(explorer, tmp_path / "page.html")
    text = path.read_text()
    assert "<script src=" not in text and "Bokeh" in text and "surge.omega_lp" in text
    assert made_by_rotorcue(path) and [p.name for p in tmp_path.iterdir()] == ["page.html"]


def test_the_command_writes_the_static_page(tmp_path, capsys):
    """``rotorcue explore --out FILE.html`` writes the page and exits (no server); a second run
    replaces its own page, never a file rotorcue did not write (exit 2, the file kept)."""
    from rotorcue.cli import main

    page = tmp_path / "handout.html"
    assert main(["explore", "--out", str(page), "--json"]) == 0
    assert json.loads(capsys.readouterr().out) == {"wrote": [str(page)]}
    assert made_by_rotorcue(page) and "points_6" in page.read_text()
    assert main(["explore", "--out", str(page), "--set", "surge.omega_lp=0.8"]) == 0
    foreign = tmp_path / "notes.html"
    foreign.write_text("<p>my notes</p>")
    with pytest.raises(SystemExit) as exit_:
        main(["explore", "--out", str(foreign)])
    assert exit_.value.code == 2 and "not written by rotorcue" in capsys.readouterr().err
    assert foreign.read_text() == "<p>my notes</p>"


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
if (!inner) return host;
const root = host.shadowRoot || host;
return root.querySelector(inner) || (function deeper(r) {
  for (const el of r.querySelectorAll('*')) {
    if (!el.shadowRoot) continue;
    const found = el.shadowRoot.querySelector(inner) || deeper(el.shadowRoot);
    if (found) return found;
  }
  return null;
})(root);
"""
_MODEL = (
    "const d = window.Bokeh && Bokeh.documents[0]; if (!d) return null; const m = d.get_model_by_name(arguments[0]);"
    " if (!m) return null; const v = m.data[arguments[1]]; return v ? Array.from(v) : null;"
)
_MESSAGE = (
    "const d = Bokeh.documents[0]; for (const m of d._all_models.values()) { if (m.css_classes && "
    "m.css_classes.includes(arguments[0])) return m.text || m.object || ''; } return null;"
)
# Every figure of the page: each glyph renderer that draws something (non-empty data) must be in
# an entry of a legend placed to the right of the frame, and that legend must lie wholly inside
# the figure's canvas (not cut off) and clear of the frame (off the data). Returns the problems.
_LEGENDS = """
const problems = [];
let figures = 0, drawn = 0;
const d = Bokeh.documents[0];
for (const m of d._all_models.values()) {
  if (m.renderers === undefined || m.right === undefined || m.frame_width === undefined) continue;
  const view = Bokeh.index.get_one(m);
  if (!view) continue;
  figures++;
  const title = m.title && m.title.text;
  const legends = m.right.filter((x) => x.items !== undefined);
  for (const other of [...m.center, ...m.left, ...m.above, ...m.below])
    if (other.items !== undefined && other.items.length) problems.push(`${title}: a legend inside or beside the axes`);
  const labelled = new Set();
  for (const legend of legends) {
    for (const item of legend.items) {
      const label = item.label && (item.label.value || item.label);
      if (!label) problems.push(`${title}: an entry without a label`);
      for (const r of item.renderers) labelled.add(r);
    }
    const box = view.owner.get_one(legend).bbox, frame = view.frame.bbox, canvas = view.bbox;
    if (legend.items.length && (box.x1 > canvas.width + 0.5 || box.y1 > canvas.height + 0.5))
      problems.push(`${title}: legend cut off (${box.x1}x${box.y1} in ${canvas.width}x${canvas.height})`);
    if (legend.items.length && box.x0 < frame.x1) problems.push(`${title}: legend over the data`);
  }
  for (const r of m.renderers) {
    if (r.data_source === undefined || r.glyph === undefined) continue;
    const columns = Object.values(r.data_source.data);  // drawn: some finite number (NaN draws nothing)
    if (!columns.some((c) => Array.from(c).some((v) => typeof v === 'number' && isFinite(v)))) continue;
    drawn++;
    if (!labelled.has(r)) problems.push(`${title}: a ${r.glyph.type} drawn without a legend entry`);
  }
}
return {figures, drawn, problems};
"""


def _wait(condition, timeout=30.0):
    start = time.time()
    while time.time() - start < timeout:
        value = condition()
        if value:
            return value
        time.sleep(0.2)
    raise AssertionError("timed out")


def _browser_or_skip():
    missing = [name for name, path in (("chromium", CHROMIUM), ("chromedriver", DRIVER)) if path is None]
    try:
        import panel  # noqa: F401
        import selenium  # noqa: F401
    except ImportError as exc:
        missing.append(exc.name)
    if missing:
        pytest.skip(
            f"browser test needs {', '.join(missing)} (Debian: apt install chromium chromium-driver; "
            "pip install 'rotorcue[explore]' selenium)"
        )


@pytest.fixture(scope="module")
def server(tmp_path_factory):
    """One explorer server for the module, flying the 6-DOF Lynx's pirouette (it moves all six
    axes); every test opens its own page, so its own session and setting."""
    _browser_or_skip()
    folder = tmp_path_factory.mktemp("explorer")
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        port = probe.getsockname()[1]
    command = [sys.executable, "-m", "rotorcue.cli", "explore", "--port", str(port), "--save-dir", str(folder)]
    process = subprocess.Popen(
        [*command, "--mte", "pirouette", "--model", "lynx-6dof"],
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
        env={**os.environ, "PYTHONUNBUFFERED": "1"},
    )
    try:
        line = ""
        while "rotorcue explorer at" not in line:
            line = process.stdout.readline()
            assert line or process.poll() is None, "the explorer did not start"
        url = line.split(" at ", 1)[1].strip()
        assert url.startswith(f"http://127.0.0.1:{port}/")
        yield url, folder
    finally:
        process.terminate()
        process.wait(timeout=10)


def _driver():
    from selenium import webdriver
    from selenium.webdriver.chrome.options import Options
    from selenium.webdriver.chrome.service import Service

    options = Options()
    options.binary_location = CHROMIUM
    for argument in (
        "--headless=new",
        "--no-sandbox",
        "--disable-gpu",
        "--disable-dev-shm-usage",
        "--disable-background-networking",
        "--window-size=1700,1400",
    ):
        options.add_argument(argument)
    options.set_capability("goog:loggingPrefs", {"browser": "ALL"})  # the console, read by the tests
    return webdriver.Chrome(service=Service(DRIVER), options=options)


@pytest.fixture
def page(server):
    url, folder = server
    driver = _driver()
    try:
        driver.get(url)
        _wait(lambda: driver.execute_script(_MODEL, "points_6", "gain"))
        yield driver, folder
    finally:
        driver.quit()


ONE = 5  # 1 rad/s is the sixth OMCT frequency


def _test6_at_one(overrides=None):
    return run_omct(load_washout("srs_reference", overrides or {}), tests=[6], method="analytic")[ONE]["gain"]


def _type_into(driver, key, text):
    from selenium.webdriver.common.keys import Keys

    field = _wait(lambda: driver.execute_script(_DEEP, "field-" + key.replace(".", "-"), "input"))
    driver.execute_script("arguments[0].value = ''", field)  # no event: the typing below is the edit
    field.send_keys(text, Keys.ENTER)


def _moved(driver, name, column, before):
    """Wait for ``name``'s ``column`` to differ from ``before`` at 1 rad/s; returns it."""
    return _wait(
        lambda: (lambda g: g if g and abs(g[ONE] - before) > 1e-9 else None)(
            driver.execute_script(_MODEL, name, column)
        )
    )


def _click(driver, css, inner="button"):
    """A real click on a control (scrolled into view first: the controls column scrolls)."""
    element = _wait(lambda: driver.execute_script(_DEEP, css, inner))
    driver.execute_script("arguments[0].scrollIntoView({block: 'center'})", element)
    element.click()


@pytest.mark.slow  # a server flying the 6-DOF pirouette, a browser each
def test_page_in_a_real_browser(page):
    """The page loads drawn; typing a surge low-pass break frequency redraws test 6 at 1 rad/s to
    the library's value; an out-of-range value is refused, in the surge card beside the field,
    with its range, and changes nothing; a setting inside the stroke turns the OMCT's stroke bar
    green and one beyond it red; saving writes a file the CLI loads."""
    from selenium.webdriver.common.keys import Keys

    from rotorcue.cli import main

    driver, folder = page
    initial = driver.execute_script(_MODEL, "points_6", "gain")[ONE]
    assert initial == pytest.approx(_test6_at_one(), rel=1e-9)
    _type_into(driver, "surge.omega_lp", "0.8")
    expected = _test6_at_one({"surge.omega_lp": 0.8})
    assert _moved(driver, "points_6", "gain", initial)[ONE] == pytest.approx(expected, rel=1e-9)
    _type_into(driver, "surge.omega_lp", "50")
    message = _wait(
        lambda: (lambda m: m if m and "Refused" in m else None)(
            html.unescape(html.unescape(driver.execute_script(_MESSAGE, "message-surge") or ""))
        )
    )
    assert "0.05 <= value <= 10" in message
    assert driver.execute_script(_MESSAGE, "message-pitch") == ""  # beside its own field only
    assert driver.execute_script(_MODEL, "points_6", "gain")[ONE] == pytest.approx(expected, rel=1e-9)
    # The packaged settings leave the stroke in tests 1 and 2 at 0.1 rad/s (the uncompensated surge
    # channel carries their g sin(theta)): red; a stiffer surge high-pass brings it in, a soft one out.
    assert driver.execute_script(_MODEL, "stroke", "color")[0] == "red"
    _type_into(driver, "surge.omega_n", "2")
    _wait(lambda: driver.execute_script(_MODEL, "stroke", "color")[0] == "green")
    _type_into(driver, "surge.omega_n", "0.01")
    _wait(lambda: driver.execute_script(_MODEL, "stroke", "color")[0] == "red")
    name = _wait(lambda: driver.execute_script(_DEEP, "save-name", "input"))
    driver.execute_script("arguments[0].value = ''", name)
    name.send_keys("../my settings", Keys.ENTER)
    _click(driver, "save")
    # The save is whole or absent: its hidden temporary may be seen while it is written, never kept.
    saved = _wait(lambda: [p for p in folder.glob("my_settings*.toml")])
    assert [p.name for p in saved] == ["my_settings.toml"]
    assert _wait(lambda: not [p for p in folder.iterdir() if p.name.startswith(".")])  # nothing hidden left
    assert main(["mca", "show", "--mca", str(saved[0])]) == 0
    assert load_washout(saved[0]).value("surge.omega_n") == 0.01


@pytest.mark.slow  # a server flying the 6-DOF pirouette, a browser each
def test_every_drawn_curve_has_a_visible_legend_entry(page):
    """#28: the Bode legends listed 20 entries and were cut off after test 4, over the curves.
    In every figure (Bode, Sinacori-Schroeder, stroke, the six task axes, tailored) each thing
    drawn has an entry in a legend right of the frame that fits the figure; after pinning and a
    change (the pinned curves drawn too) and with all ten tests shown, still."""
    driver, _ = page
    result = driver.execute_script(_LEGENDS)
    assert result["figures"] == 13 and result["drawn"] > 50 and result["problems"] == []
    _click(driver, "pin")
    _type_into(driver, "surge.omega_lp", "0.8")
    _wait(lambda: driver.execute_script(_MODEL, "pinned_6", "gain"))
    for box in range(10):  # every test shown: real clicks on the checkboxes
        check = _wait(lambda box=box: driver.execute_script(_DEEP, "tests-shown", f"input[value='{box}']"))
        if not check.is_selected():
            driver.execute_script("arguments[0].scrollIntoView({block: 'center'})", check)
            check.click()
    _wait(lambda: driver.execute_script(_MODEL, "curve_9", "gain"))
    result = driver.execute_script(_LEGENDS)
    assert result["drawn"] > 70 and result["problems"] == []
    _click(driver, "svg")  # the save tool then writes SVG: every figure drawn by the SVG backend
    backends = (
        "return [...Bokeh.documents[0]._all_models.values()].filter((m) => m.output_backend)"
        ".map((m) => m.output_backend)"
    )
    assert _wait(lambda: set(driver.execute_script(backends)) == {"svg"})
    assert driver.execute_script(_LEGENDS)["problems"] == []


@pytest.mark.slow  # a server flying the 6-DOF pirouette, a browser each
def test_a_slider_moved_by_the_keyboard_redraws(page):
    """Arrow keys on the surge low-pass slider's handle (a real key event, as a user without a
    mouse moves it) change the setting and the field, and test 6 is redrawn at the value the
    field shows, as the library computes it."""
    from selenium.webdriver.common.keys import Keys

    driver, _ = page
    initial = driver.execute_script(_MODEL, "points_6", "gain")[ONE]
    handle = _wait(lambda: driver.execute_script(_DEEP, "slider-surge-omega_lp", ".noUi-handle"))
    for _ in range(5):
        handle.send_keys(Keys.ARROW_LEFT)
    moved = _moved(driver, "points_6", "gain", initial)
    field = driver.execute_script(_DEEP, "field-surge-omega_lp", "input")
    # Five steps down a log slider of 200 steps over 0.05-10 rad/s (2.3 decades): from the grid
    # position next to 2 rad/s, 5 x 0.0115 decades down, 1.74-1.76 rad/s at three figures. The
    # five key events are handled one after another, so the field is read once all five have
    # landed (on a loaded machine the first redraw comes while the rest are still queued).
    step = math.log10(10 / 0.05) / 200
    low, high = 2 * 10 ** (-6 * step), 2 * 10 ** (-4 * step)
    shown = _wait(lambda: (lambda v: v if v and low < float(v) < high else None)(field.get_attribute("value")))
    value = float(shown)
    _wait(
        lambda: (
            driver.execute_script(_MODEL, "points_6", "gain")[ONE]
            == pytest.approx(_test6_at_one({"surge.omega_lp": value}), rel=1e-9)
        )
    )
    assert moved[ONE] != initial


@pytest.mark.slow  # a server flying the 6-DOF pirouette, a browser each
def test_pinning_and_a_change_show_both_curves(page):
    """Pinned, then the surge low-pass set to 0.8: test 6 is drawn twice, the pinned line at the
    reference setting's values and the current one at the new setting's, and the comparison
    table states the change in test 6's gain at 1 rad/s."""
    driver, _ = page
    _click(driver, "pin")
    _type_into(driver, "surge.omega_lp", "0.8")
    _moved(driver, "points_6", "gain", _test6_at_one())
    pinned_omega = np.array(_wait(lambda: driver.execute_script(_MODEL, "pinned_6", "omega")))
    pinned_gain = np.array(driver.execute_script(_MODEL, "pinned_6", "gain"))
    at_one = float(np.interp(0.0, np.log(pinned_omega), pinned_gain))
    assert at_one == pytest.approx(_test6_at_one(), rel=1e-2)  # the 100-point line near 1 rad/s
    assert driver.execute_script(_MODEL, "points_6", "gain")[ONE] == pytest.approx(
        _test6_at_one({"surge.omega_lp": 0.8}), rel=1e-9
    )
    table = _wait(lambda: driver.execute_script(_MESSAGE, "comparison"))
    change = _test6_at_one({"surge.omega_lp": 0.8}) - _test6_at_one()
    assert "surge.omega_lp" in table and "test 6 gain at 1 rad/s" in table and f"{change:+.3g}" in table
    assert driver.execute_script(_MODEL, "trace_pinned_surge", "simulator")  # the task's pinned cue too
    assert driver.execute_script(_MODEL, "tailored_pinned_surge", "gain")


@pytest.mark.slow  # a server flying the 6-DOF pirouette, a browser each
def test_a_six_axis_task_draws_roll_and_sway(page):
    """The pirouette of the 6-DOF Lynx moves every axis: the roll-rate and sway-force traces are
    drawn (aircraft against simulator), and the tailored OMCT has roll and sway points."""
    driver, _ = page
    for axis in ("roll", "sway"):
        aircraft = np.array(driver.execute_script(_MODEL, f"trace_{axis}", "aircraft"))
        simulator = np.array(driver.execute_script(_MODEL, f"trace_{axis}", "simulator"))
        assert aircraft.size > 1000 and simulator.size == aircraft.size and np.ptp(aircraft) > 0
        assert driver.execute_script(_MODEL, f"tailored_{axis}", "gain")


@pytest.mark.slow  # a server flying the 6-DOF pirouette, a browser each
def test_the_static_export_opens_without_the_server(page):
    """'export page' writes one HTML file; opened from the disk (file://, no server behind it) it
    loads with no error in the console and shows test 6 at the setting the page had, as the
    library computes it, with every legend clear of the data."""
    driver, folder = page
    _type_into(driver, "surge.omega_lp", "0.8")
    _moved(driver, "points_6", "gain", _test6_at_one())
    name = _wait(lambda: driver.execute_script(_DEEP, "save-name", "input"))
    driver.execute_script("arguments[0].value = ''", name)
    from selenium.webdriver.common.keys import Keys

    name.send_keys("handout", Keys.ENTER)
    _click(driver, "export")
    exported = _wait(lambda: [p for p in folder.glob("handout*.html")])
    assert len(exported) == 1 and made_by_rotorcue(exported[0])
    driver.get_log("browser")  # the served page's console, read and left behind
    driver.get(exported[0].as_uri())
    gain = _wait(lambda: driver.execute_script(_MODEL, "points_6", "gain"))
    errors = [e["message"] for e in driver.get_log("browser") if e["level"] == "SEVERE"]
    assert errors == []  # nothing it asked for was missing (no script or style to fetch)
    assert gain[ONE] == pytest.approx(_test6_at_one({"surge.omega_lp": 0.8}), rel=1e-9)
    assert driver.execute_script(_LEGENDS)["problems"] == []
