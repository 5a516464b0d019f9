"""Every report builds under --quick, its figures exist, its quoted numbers are the library's."""

import json
import re
from pathlib import Path

import numpy as np
import pytest

from rotorcue.cli import main
from rotorcue.cueing.parameters import load_washout
from rotorcue.heli.linearise import derivative_table
from rotorcue.heli.trim import numeric_trim
from rotorcue.mte.tasks import fly_task
from rotorcue.omct.run import run_omct
from rotorcue.reports import REPORTS

pytestmark = pytest.mark.slow  # builds every report once (about a minute and a half on two cores)

DRAWN = []  # (draw_* name, what it returned, the files it wrote): recorded while the reports build
FIGURE_PROBLEMS = []  # (report, file, panel's y label, problem): every saved figure checked as it is saved
CHECKED = []  # (report, file): the figures the check saw
OVERLAPS = []  # (report, file, panel, problem): legends over data, found after the figure is saved


def _figure_problems(axes):
    """A figure's panels with data lines (per-run curves, means, bands, phase scatter) that have
    no legend on them, on their column partner or on the figure, no unit in the y label, or a line beyond the
    axis limits. Read before the figure is laid out and drawn, so the check changes no pixel."""
    fig = np.ravel(axes)[0].figure
    problems = []
    for ax in fig.axes:
        lines = [line for line in ax.get_lines() if len(line.get_xdata()) > 2]
        if not lines:
            continue
        partner = [
            a
            for a in fig.axes
            if a is not ax and a.get_legend() is not None and abs(a.get_position().x0 - ax.get_position().x0) < 1e-6
        ]
        if ax.get_legend() is None and not partner and not fig.legends:
            problems.append((ax.get_ylabel(), "no legend"))
        if "[" not in ax.get_ylabel():
            problems.append((ax.get_ylabel(), "no unit"))
        low, high = sorted(ax.get_ylim())
        for line in lines:
            y = np.asarray(line.get_ydata(), float)
            y = y[np.isfinite(y) & ((y > 0) if ax.get_yscale() == "log" else True)]
            if y.size and (y.min() < low or y.max() > high):
                problems.append((ax.get_ylabel(), "cut"))
    return problems


def _legend_overlaps(axes):
    """A figure's legends that cover plotted data: any line vertex or scatter point inside a
    panel's area and inside a legend's box (drawn once on an Agg canvas of its own, so the saved
    file is not touched)."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    fig = np.ravel(axes)[0].figure
    canvas = fig.canvas if isinstance(fig.canvas, FigureCanvasAgg) else FigureCanvasAgg(fig)
    renderer = canvas.get_renderer()
    fig.draw(renderer)
    legends = [a.get_legend() for a in fig.axes if a.get_legend() is not None] + list(fig.legends)
    problems = []
    for legend in legends:
        box = legend.get_window_extent(renderer)
        for ax in fig.axes:
            area = ax.get_window_extent(renderer)
            points = [line.get_xydata() for line in ax.get_lines()]
            points += [c.get_offsets() for c in ax.collections if hasattr(c, "get_offsets")]
            for xy in points:
                xy = np.asarray(xy, float)
                if xy.ndim != 2 or not len(xy):
                    continue
                xy = xy[np.all(np.isfinite(xy), axis=1)]
                if ax.get_yscale() == "log":
                    xy = xy[xy[:, 1] > 0]
                if ax.get_xscale() == "log":
                    xy = xy[xy[:, 0] > 0]
                if not len(xy):
                    continue
                d = ax.transData.transform(xy)
                inside = (
                    (d[:, 0] >= area.x0)
                    & (d[:, 0] <= area.x1)
                    & (d[:, 1] >= area.y0)
                    & (d[:, 1] <= area.y1)
                    & (d[:, 0] >= box.x0)
                    & (d[:, 0] <= box.x1)
                    & (d[:, 1] >= box.y0)
                    & (d[:, 1] <= box.y1)
                )
                if inside.any():
                    problems.append((ax.get_ylabel() or ax.get_title(), "legend over data"))
                    break
    return sorted(set(problems))


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    """Every report built once (quick), every ``draw_*`` call watched: it must return its axes
    and write nothing (the file is ``plots.save``'s, the caller's separate step); every figure
    checked by :func:`_figure_problems` as it is saved (one build serves both)."""
    import rotorcue.plots as plots

    out = tmp_path_factory.mktemp("reports")

    def watched(name, draw):
        def call(*args, **kwargs):
            before = set(out.rglob("*"))
            result = draw(*args, **kwargs)
            DRAWN.append((name, result, set(out.rglob("*")) - before))
            return result

        return call

    save = plots.save

    def checked(axes, path):
        report = Path(path).parent.name.lstrip(".").split(".")[0]  # the staged folder: .NAME.XXXX.part
        name = Path(path).name
        CHECKED.append((report, name))
        FIGURE_PROBLEMS.extend((report, name, *problem) for problem in _figure_problems(axes))
        written = save(axes, path)
        OVERLAPS.extend((report, name, *problem) for problem in _legend_overlaps(axes))
        return written

    with pytest.MonkeyPatch.context() as patch:
        for name in dir(plots):
            if name.startswith("draw_"):
                patch.setattr(plots, name, watched(name, getattr(plots, name)))
        patch.setattr(plots, "save", checked)
        # One process: the watched draw_* and save are this process's (workers are spawned fresh).
        assert main(["report", "all", "--quick", "--workers", "1", "--out", str(out)]) == 0
    return out


def test_every_draw_returns_its_axes_and_writes_nothing(built):
    """python-control's plotting convention: draw_*(data, ax=None) returns the axes it drew on
    and writes no file; every draw_* is one the reports use, so every one is checked here."""
    from matplotlib.axes import Axes

    import rotorcue.plots as plots

    assert DRAWN
    for name, result, written in DRAWN:
        assert all(isinstance(a, Axes) for a in np.ravel(result)), name
        assert written == set(), (name, written)
    drawn = {name for name, _, _ in DRAWN}
    every = {name for name in dir(plots) if name.startswith("draw_")}
    assert every - drawn == set()


def test_every_report_and_figure_exists(built):
    index = (built / "index.md").read_text()
    for name in REPORTS:
        assert f"({name}/index.md)" in index
        page = (built / name / "index.md").read_text()
        assert (built / name / "index.html").read_text().startswith("<!DOCTYPE html>")
        figures = re.findall(r"!\[[^\]]*\]\(([^)]+\.png)\)", page)
        assert figures, name
        for figure in figures:
            data = (built / name / figure).read_bytes()
            assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 1000, (name, figure)


def test_every_fact_is_quoted_in_its_page(built):
    for name in REPORTS:
        page = (built / name / "index.md").read_text()
        for key, fact in json.loads((built / name / "facts.json").read_text()).items():
            assert fact["text"] in page, (name, key)


def test_at_a_glance_says_what_every_number_is(built):
    """#25 item 5: every quoted number has an entry in the reports' glance table (the quantity in
    words and its unit; the reference's value where the entry gives one), every entry is a number
    the committed (full) reports quote, and the page's table shows the words, not the key, with
    the figure or table the number is shown in (on this quick build, whose facts are a subset)."""
    from rotorcue.reports.builder import glance_entries

    entries = glance_entries()
    assert set(entries) == set(REPORTS)
    committed = Path(__file__).parent.parent / "reports"
    for name in REPORTS:
        if (committed / name / "facts.json").is_file():
            assert set(json.loads((committed / name / "facts.json").read_text())) == set(entries[name]), name
        facts = json.loads((built / name / "facts.json").read_text())
        assert set(facts) <= set(entries[name]), name
        page = (built / name / "index.md").read_text()
        glance = page.split("## At a glance", 1)[1].split("Every number here is recorded", 1)[0]
        for key, fact in facts.items():
            assert fact["quantity"].strip() and isinstance(fact["unit"], str) and fact["unit"], (name, key)
            unit = "" if fact["unit"] == "-" else f" {fact['unit']}"
            assert f"| {fact['quantity']} | {fact['text']}{unit} |" in glance, (name, key)
            assert f"| {key} |" not in glance
            if fact["shown_in"]:
                assert (built / name / fact["shown_in"]).is_file(), (name, key, fact["shown_in"])


def _fact(built, report, key):
    return json.loads((built / report / "facts.json").read_text())[key]["value"]


def test_quoted_numbers_are_the_library_results(built, lynx, lynx_hub):
    """Recompute a fact from each numeric report directly with the library."""
    stability, control = derivative_table(lynx, numeric_trim(lynx, 0.0))
    assert _fact(built, "heli-trim-derivatives", "Zw_hover") == pytest.approx(stability["Zw"], rel=1e-12)
    assert _fact(built, "heli-trim-derivatives", "Mtheta1c_hover") == pytest.approx(
        -control["M_theta1s"], rel=1e-12
    )  # the reference quoted: theta1c = -theta1s
    hub_stability, _ = derivative_table(lynx_hub, numeric_trim(lynx_hub, 0.0))
    assert _fact(built, "heli-trim-derivatives", "Mq_hub") == pytest.approx(hub_stability["Mq"], rel=1e-12)
    rows = run_omct(load_washout("paper", structure="reid-nahon"), tests=[6], method="analytic", amplitude_scale=2.0)
    at_one = next(r for r in rows if r["omega_rad_s"] == 1.0)
    assert _fact(built, "omct-sensitivity", "test6_2ms2") == pytest.approx(at_one["gain"], rel=1e-12)
    uncompensated = load_washout("paper", structure="uncompensated")
    rows = run_omct(uncompensated, tests=[6], method="analytic", amplitude_scale=2.0)
    at_one = next(r for r in rows if r["omega_rad_s"] == 1.0)
    assert _fact(built, "omct-sensitivity", "test6_2ms2_uncompensated") == pytest.approx(at_one["gain"], rel=1e-12)
    # Linear limit K |HP(j) + LP(j)| = 0.7 |j/2 + 4/(3 + 4j)| = 0.7 * 0.5 (0.1 m/s^2 leaves the limiter idle).
    assert _fact(built, "omct-sensitivity", "test6_low_amplitude_uncompensated") == pytest.approx(0.35, rel=1e-9)
    # Fig. D-8's breakdown at 1 rad/s by hand: K |HP(j)| = 0.7 x 0.5, K |LP(j)| = 0.7 x 0.8, their sum 0.350.
    assert _fact(built, "omct-sensitivity", "d8_highpass_1rad") == pytest.approx(0.35, rel=1e-9)
    assert _fact(built, "omct-sensitivity", "d8_lowpass_1rad") == pytest.approx(0.56, rel=1e-9)
    assert _fact(built, "omct-sensitivity", "d8_uncompensated_1rad") == pytest.approx(0.35, rel=1e-9)
    # The simulator report: a whole-sample delay is exact; the fit leaves test 2's transient out, the DFT not.
    assert _fact(built, "omct-simulator", "delay_phase_error_deg") < 0.01
    assert _fact(built, "omct-simulator", "round_trip_gain_pct") < 0.5
    assert _fact(built, "omct-simulator", "round_trip_phase_deg") < 0.5
    assert _fact(built, "omct-simulator", "leak_fit_deg") < 0.2 < 1.0 < _fact(built, "omct-simulator", "leak_dft_deg")
    tip = lynx.params.tip_speed
    assert _fact(built, "heli-trim-derivatives", "theta1c_numeric_mu03") == pytest.approx(
        np.degrees(numeric_trim(lynx, 0.3 * tip).theta1c_rad), rel=1e-9
    )
    assert _fact(built, "tailored-omct", "imu_sigma_rate_deg_s") == pytest.approx(0.03 * np.sqrt(5), rel=1e-12)
    from rotorcue.heli.sixdof import build_sixdof, trim_sixdof

    assert _fact(built, "heli-trim-derivatives", "sixdof_hover_theta_deg") == pytest.approx(
        np.degrees(trim_sixdof(build_sixdof(), 0.0).theta), rel=1e-9
    )
    trace = fly_task(lynx, "takeoff-abort")
    assert _fact(built, "mte", "takeoff_peak_speed_m_s") == pytest.approx(np.max(trace["ground_speed"]), rel=1e-12)
    # Tuning: the reference settings' objective recomputed from the flown trace (the prediction
    # itself is held to the time-domain engine in test_optimise), and the quoted improvement.
    from rotorcue.cueing.hexapod import load_geometry
    from rotorcue.omct.optimise import predict, task_spectrum

    reference = load_washout("srs_reference")
    objective = predict([reference], task_spectrum(trace, reference.gravity), load_geometry()).fidelity[0]
    assert _fact(built, "tuning", "takeoff_abort_baseline_objective") == pytest.approx(objective, rel=1e-12)
    best = _fact(built, "tuning", "takeoff_abort_best_objective")
    assert _fact(built, "tuning", "takeoff_abort_improvement_percent") == pytest.approx(
        100 * (1 - best / objective), rel=1e-9
    )
    assert _fact(built, "tuning", "takeoff_abort_best_stroke") <= 1.0


def test_sixdof_task_facts_are_the_library_results(built):
    """mte-6dof: the least phase margin recomputed from the linearised closed loops at hover and
    40 kt, and the pirouette's circle error from a fresh flight and its score."""
    from rotorcue.heli.sixdof import build_sixdof, trim_sixdof
    from rotorcue.mte.sixdof_control import load_gains, loop_margins
    from rotorcue.mte.sixdof_tasks import fly_sixdof

    model, gains = build_sixdof(), load_gains()
    least = min(
        m["phase_margin_deg"]
        for kt in (0.0, 40.0)
        for m in loop_margins(model, trim_sixdof(model, kt * 0.514444), gains).values()
    )
    assert _fact(built, "mte-6dof", "least_phase_margin_deg") == pytest.approx(least, rel=1e-9)
    summary, _ = fly_sixdof(model, "pirouette")
    assert _fact(built, "mte-6dof", "pirouette_circle_ft") == pytest.approx(
        summary["ads33"]["circle"]["value"], rel=1e-9
    )
    assert _fact(built, "mte-6dof", "pirouette_level") == summary["ads33"]["level"]
    # tailored-omct, six axes: the lateral reposition's direct sway peak from a fresh flight.
    from rotorcue.omct.tailored_six import tailored_six_omct

    _, trace = fly_sixdof(model, "lateral-reposition")
    rows = tailored_six_omct(load_washout("paper"), [trace], method="analytic")["frf"]
    peak = max(r["gain"] for r in rows if r["axis"] == "sway" and r["test"] is None)
    assert _fact(built, "tailored-omct", "reposition_sway_peak_gain") == pytest.approx(peak, rel=1e-9)
    assert _fact(built, "tailored-omct", "reposition_sway_without_roll") < 1.0 < peak  # the roll's false cue


def test_unknown_report_exits_2(tmp_path, capsys):
    assert main(["report", "nonsense", "--out", str(tmp_path)]) == 2
    assert "report = 'nonsense'" in capsys.readouterr().err


def test_figures_have_legends_units_and_uncut_curves(built):
    """Every panel with data lines in every report figure has a legend on it or on its column
    partner, a y label with a unit in brackets, and no line or band beyond its axis limits
    (checked on the one build, as each figure is saved)."""
    assert {report for report, _ in CHECKED} == set(REPORTS)
    assert FIGURE_PROBLEMS == []


def test_legends_cover_no_data(built):
    """#25 item 4: no legend in any report figure covers a plotted point of any panel."""
    assert CHECKED
    assert OVERLAPS == [], "\n".join(map(str, OVERLAPS))


def test_the_derivative_units_by_hand():
    """The principal derivatives' units (the derivative figures' y labels), by hand: a force per
    mass per velocity is (m/s^2)/(m/s) = 1/s (Zw), per control angle m/s^2/rad (Z_theta0); a
    moment per inertia per velocity (rad/s^2)/(m/s) = rad/(m s) (Mu), per rate 1/s (Mq), per
    control angle 1/s^2 (M_theta1s)."""
    from rotorcue.heli.sixdof_analysis import PRINCIPAL, derivative_unit

    expected = {"Zw": "1/s", "Z_theta0": "m/s^2/rad", "Mu": "rad/(m s)", "Mq": "1/s", "M_theta1s": "1/s^2"}
    assert {name: derivative_unit(name) for name in expected} == expected
    assert {derivative_unit(name) for name in PRINCIPAL} <= {"1/s", "m/s^2/rad", "rad/(m s)", "1/s^2"}


def test_reports_regenerate_byte_for_byte(built, tmp_path):
    """Built again, a report's files (CSV tables, PNG figures, markdown, facts) are the same
    bytes: no wall time or other run-dependent value in a committed file, and the figures equal
    pixel for pixel (the draw_*/save split changed none of them). Built again in two worker
    processes, side by side, against the one-process build: the same bytes too (no report
    depends on what an earlier one left in the process)."""
    from rotorcue.reports import build_reports

    names = ["criteria", "mte", "tuning"]
    build_reports(names, tmp_path, quick=True, workers=2)
    for name in names:
        files = sorted(p.relative_to(built / name) for p in (built / name).rglob("*") if p.is_file())
        assert files and files == sorted(p.relative_to(tmp_path / name) for p in (tmp_path / name).rglob("*"))
        for f in files:
            assert (built / name / f).read_bytes() == (tmp_path / name / f).read_bytes(), (name, f)


def test_bo105_trim_facts_are_the_library_results(built):
    """heli-trim-derivatives: the Bo105's quoted trim misses recomputed from its trims and the
    attitudes Padfield's A implies (theta-dot's r entry is -sin Phi_e; X_theta, Z_theta give Theta_e)."""
    import math

    import rotorcue as rc
    from rotorcue.heli.padfield import KNOT

    model = rc.helicopter("bo105")
    data = model.reference_matrices()
    phi_miss, theta_miss = [], {}
    for kt in data["speeds_kt"]:
        point, a = model.trim(kt * KNOT), np.array(data["A"][str(kt)])
        phi_miss.append(abs(math.degrees(point.phi) + math.degrees(math.asin(a[3, 7]))))
        theta_miss[kt] = abs(math.degrees(point.theta) - math.degrees(math.atan2(-a[1, 3], -a[0, 3])))
    assert _fact(built, "heli-trim-derivatives", "bo105_phi_worst_deg") == pytest.approx(max(phi_miss), rel=1e-9)
    assert _fact(built, "heli-trim-derivatives", "bo105_theta_140kt_deg") == pytest.approx(theta_miss[140], rel=1e-9)
    assert _fact(built, "heli-trim-derivatives", "bo105_theta_worst_to_100kt_deg") == pytest.approx(
        max(v for k, v in theta_miss.items() if k <= 100), rel=1e-9
    )


def test_lateral_moment_facts_are_the_library_results(built):
    """heli-trim-derivatives: the hover N_v rotorcue would have with Padfield's roll moment per v,
    recomputed by a second route: its own yaw moment N'_v = I_zz r-dot_v of the aircraft with
    I_xz = 0 (the same trim and moments), his L'_v = I_xx p-dot_v - I_xz r-dot_v from his A, then
    N_v = (I_xz L'_v + I_xx N'_v) / (I_xx I_zz - I_xz^2)."""
    import rotorcue as rc

    for name, fact in (
        ("lynx-6dof", "lynx_nv_hover_with_padfield_roll"),
        ("bo105", "bo105_nv_hover_with_padfield_roll"),
    ):
        model = rc.helicopter(name)
        p = model.params
        decoupled = model.with_values(product_of_inertia=0.0)
        n_v = p["yaw_inertia"] * np.asarray(decoupled.linearise(decoupled.trim(0.0)).A)[7, 4]
        his = np.array(model.reference_matrices()["A"]["0"])
        l_v = p["roll_inertia"] * his[5, 4] - p["product_of_inertia"] * his[7, 4]
        det = p["roll_inertia"] * p["yaw_inertia"] - p["product_of_inertia"] ** 2
        expected = (p["product_of_inertia"] * l_v + p["roll_inertia"] * n_v) / det
        assert _fact(built, "heli-trim-derivatives", fact) == pytest.approx(expected, rel=1e-8)
    # The Lynx's L_r at 80 kt with its own L'_r (I_xx p-dot_r of the decoupled aircraft) and his
    # N'_r (I_zz r-dot_r - I_xz p-dot_r from his A): p-dot = (I_zz L' + I_xz N') / det.
    from rotorcue.heli.padfield import KNOT

    model = rc.helicopter("lynx-6dof")
    p = model.params
    decoupled = model.with_values(product_of_inertia=0.0)
    l_r = p["roll_inertia"] * np.asarray(decoupled.linearise(decoupled.trim(80 * KNOT)).A)[5, 7]
    his = np.array(model.reference_matrices()["A"]["80"])
    n_r = p["yaw_inertia"] * his[7, 7] - p["product_of_inertia"] * his[5, 7]
    det = p["roll_inertia"] * p["yaw_inertia"] - p["product_of_inertia"] ** 2
    expected = (p["yaw_inertia"] * l_r + p["product_of_inertia"] * n_r) / det
    assert _fact(built, "heli-trim-derivatives", "lynx_lr_80kt_with_padfield_yaw") == pytest.approx(expected, rel=1e-8)


def test_a_number_is_shown_where_its_section_shows_it(tmp_path):
    """Where "at a glance" says a number is shown, traced by hand through a page of two sections:
    a number in a figure's caption is shown in that figure; a number in a section's text after a
    figure, in that figure; a number in a heading's text, before its section's first figure, in
    that figure, not in the figure that ended the section before (the tuning report's hover
    numbers were once shown in the take-off's criteria table); a number after the last figure of
    a section, in that last figure."""
    from rotorcue.reports.builder import ReportBuilder

    page = ReportBuilder("test-page", "A page", tmp_path)

    def draw(path):
        path.write_bytes(b"")

    page.text(f"## first\n\nbefore any figure {page.fact('a', 1.0)}")
    page.figure("one.png", draw, f"caption with {page.fact('b', 2.0)}")
    page.text(f"after the figure {page.fact('c', 3.0)}")
    page.text(f"## second\n\nthe heading's own {page.fact('d', 4.0)}")
    page.text(f"more before the figure {page.fact('e', 5.0)}")
    page.figure("two.png", draw, "no number")
    page.text(f"after it {page.fact('f', 6.0)}")
    assert page.shown_in == {
        "a": "one.png",
        "b": "one.png",
        "c": "one.png",
        "d": "two.png",
        "e": "two.png",
        "f": "two.png",
    }
