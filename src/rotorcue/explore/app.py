"""The OMCT explorer's page (Panel on Bokeh): a thin layer over :class:`.state.Explorer`.

Every control writes through :meth:`Explorer.set`; a refused value shows its valid range in
the page's message line and the field returns to the current value, so nothing out of range
reaches the library. After each accepted change the analytic views are redrawn from
:meth:`Explorer.views`. Bokeh data sources carry names (``points_<test>``, ``stroke``, ...)
so a test can read what is plotted.
"""

import asyncio

import numpy as np
import panel as pn
from bokeh.models import ColumnDataSource, Span
from bokeh.plotting import figure

from ..cueing.parameters import STRUCTURES
from ..errors import RotorcueError
from ..interrupts import SIGNALS, Interrupted
from ..vocabulary import TEST_AXES

# Axis -> (its tailored curve's colour, its original direct test's lighter colour): matplotlib's tab20 pairs.
AXIS_COLOURS = {
    "pitch": ("#1f77b4", "#aec7e8"),
    "surge": ("#ff7f0e", "#ffbb78"),
    "heave": ("#2ca02c", "#98df8a"),
    "roll": ("#d62728", "#ff9896"),
    "yaw": ("#9467bd", "#c5b0d5"),
    "sway": ("#8c564b", "#c49c94"),
}


_COLOURS = (
    "#1f77b4",
    "#ff7f0e",
    "#2ca02c",
    "#d62728",
    "#9467bd",
    "#8c564b",
    "#e377c2",
    "#7f7f7f",
    "#bcbd22",
    "#17becf",
)


def field_class(key):
    """The CSS class of a setting's field (``surge.omega_lp`` -> ``field-surge-omega_lp``)."""
    return "field-" + key.replace(".", "-")


def _bode_figures(explorer):
    gain = figure(
        height=260,
        width=520,
        x_axis_type="log",
        y_axis_type="log",
        title="OMCT tests: gain",
        x_axis_label="frequency [rad/s]",
        y_axis_label="gain [-]",
    )
    phase = figure(
        height=260,
        width=520,
        x_axis_type="log",
        title="phase",
        x_range=gain.x_range,
        x_axis_label="frequency [rad/s]",
        y_axis_label="phase [deg]",
    )
    for w in explorer.table.frequencies:  # the 12 OMCT frequencies
        for fig in (gain, phase):
            fig.add_layout(Span(location=float(w), dimension="height", line_color="#cccccc", line_width=1))
    sources = {}
    for number in explorer.table.tests:
        colour = _COLOURS[(number - 1) % len(_COLOURS)]
        curve = ColumnDataSource({"omega": [], "gain": [], "phase_deg": []}, name=f"curve_{number}")
        points = ColumnDataSource({"omega": [], "gain": [], "phase_deg": []}, name=f"points_{number}")
        timed = ColumnDataSource({"omega": [], "gain": [], "phase_deg": []}, name=f"time_{number}")
        label = f"test {number}"
        gain.line("omega", "gain", source=curve, color=colour, legend_label=label)
        gain.scatter("omega", "gain", source=points, color=colour, legend_label=label)
        gain.scatter(
            "omega",
            "gain",
            source=timed,
            color=colour,
            marker="square",
            fill_alpha=0,
            legend_label=f"{label} time domain",
        )
        phase.line("omega", "phase_deg", source=curve, color=colour, legend_label=label)
        phase.scatter("omega", "phase_deg", source=points, color=colour, legend_label=label)
        phase.scatter(
            "omega",
            "phase_deg",
            source=timed,
            color=colour,
            marker="square",
            fill_alpha=0,
            legend_label=f"{label} time domain",
        )
        sources[number] = (curve, points, timed)
    for fig in (gain, phase):
        fig.legend.label_text_font_size = "7pt"
        fig.legend.click_policy = "hide"
    return gain, phase, sources


class ExplorerApp:
    """The page of one session (one :class:`Explorer`)."""

    def __init__(self, explorer):
        self.explorer = explorer
        self.message = pn.pane.Markdown("", name="message", css_classes=["message"])
        self.fields = {}
        for spec in explorer.settings():
            field = pn.widgets.TextInput(
                name=f"{spec['key']} [{spec['unit']}] ({spec['low']:g}-{spec['high']:g})",
                value=f"{spec['value']:g}",
                width=190,
                css_classes=[field_class(spec["key"])],
            )
            field.param.watch(lambda event, key=spec["key"]: self._typed(key, event), "value")
            self.fields[spec["key"]] = field
        self.structure = pn.widgets.Select(
            name="structure", options=list(STRUCTURES), value=explorer.washout.structure, width=190
        )
        self.structure.param.watch(lambda e: self._change("structure", e.new), "value")
        self.amplitude = pn.widgets.FloatSlider(
            name="OMCT input amplitude (scale)", start=0.1, end=2.0, step=0.05, value=1.0, width=190
        )
        self.amplitude.param.watch(lambda e: self._change("amplitude_scale", e.new), "value")
        self.tests = pn.widgets.CheckBoxGroup(
            name="tests",
            options=[str(n) for n in explorer.table.tests],
            value=[str(n) for n in explorer.tests],
            inline=True,
        )
        self.tests.param.watch(lambda e: self._change("tests", [int(v) for v in e.new]), "value")
        self.time_button = pn.widgets.Button(name="time domain markers", button_type="default")
        self.time_button.on_click(self._time_domain)
        self.progress = pn.indicators.Progress(value=0, max=100, width=190, visible=False)
        self.save_name = pn.widgets.TextInput(name="file name", value="explorer", width=190, css_classes=["save-name"])
        self.save_button = pn.widgets.Button(name="Save settings", button_type="primary", css_classes=["save"])
        self.save_button.on_click(self._save)
        self.reset_button = pn.widgets.Button(name="Reset", css_classes=["reset"])
        self.reset_button.on_click(self._reset)
        self.gain, self.phase, self.sources = _bode_figures(explorer)
        self.criteria_source = ColumnDataSource(
            {"gain": [], "distortion": [], "label": [], "kind": []}, name="criteria"
        )
        self.criteria_fig = figure(
            height=260,
            width=360,
            title="Sinacori-Schroeder plane, 1 rad/s",
            x_axis_label="phase distortion [deg]",
            y_axis_label="gain [-]",
            x_range=(0, 90),
            y_range=(0, 1.2),
        )
        self.criteria_fig.scatter("distortion", "gain", source=self.criteria_source, size=9, legend_field="label")
        self.stroke_source = ColumnDataSource(
            {"what": ["OMCT", "task"], "used": [0.0, 0.0], "color": ["green", "green"]}, name="stroke"
        )
        self.stroke_fig = figure(
            height=220,
            width=360,
            x_range=["OMCT", "task"],
            y_range=(0, 1.6),
            title="predicted stroke used (fraction of SIMONA's)",
            y_axis_label="fraction [-]",
        )
        self.stroke_fig.vbar(
            x="what", top="used", width=0.6, color="color", source=self.stroke_source, legend_label="stroke used"
        )
        self.stroke_fig.add_layout(Span(location=1.0, dimension="width", line_color="red", line_dash="dashed"))
        self.trace_source = ColumnDataSource(
            {"t": [], "aircraft_fx": [], "simulator_fx": [], "aircraft_q": [], "simulator_q": []}, name="trace"
        )
        self.force_fig = figure(
            height=220,
            width=520,
            title="task: surge specific force",
            x_axis_label="time [s]",
            y_axis_label="f_x [m/s^2]",
        )
        self.force_fig.line("t", "aircraft_fx", source=self.trace_source, color="black", legend_label="aircraft")
        self.force_fig.line("t", "simulator_fx", source=self.trace_source, color="#1f77b4", legend_label="simulator")
        self.rate_fig = figure(
            height=220,
            width=520,
            title="task: pitch rate",
            x_axis_label="time [s]",
            y_axis_label="q [deg/s]",
            x_range=self.force_fig.x_range,
        )
        self.rate_fig.line("t", "aircraft_q", source=self.trace_source, color="black", legend_label="aircraft")
        self.rate_fig.line("t", "simulator_q", source=self.trace_source, color="#1f77b4", legend_label="simulator")
        self.tailored_source = ColumnDataSource({"omega": [], "gain": [], "label": [], "color": []}, name="tailored")
        self.tailored_fig = figure(
            height=260,
            width=520,
            x_axis_type="log",
            y_axis_type="log",
            title="tailored OMCT (task) against the direct tests of its axes",
            x_axis_label="frequency [rad/s]",
            y_axis_label="gain [-]",
        )
        self.tailored_fig.scatter("omega", "gain", source=self.tailored_source, color="color", legend_field="label")
        self.redraw()

    # ----------------------------------------------------------------- events
    def _typed(self, key, event):
        current = f"{self.explorer.washout.value(key):g}"
        if event.new == current:
            return  # the field shows the current value again (e.g. after a refusal): nothing to do
        try:
            self.explorer.set(key, event.new)
        except RotorcueError as exc:
            self.message.object = f"**Refused:** {exc}"
            self._later(lambda: setattr(self.fields[key], "value", current))
            return
        self.message.object = f"{key} = {float(event.new):g}"
        self.redraw()

    @staticmethod
    def _later(callback):
        """Run after the current event (a widget changed from inside its own callback would
        re-enter Bokeh's document lock)."""
        doc = pn.state.curdoc
        if doc is not None and doc.session_context is not None:
            doc.add_next_tick_callback(callback)
        else:
            callback()

    def _change(self, key, value):
        try:
            self.explorer.set(key, value)
        except RotorcueError as exc:
            self.message.object = f"**Refused:** {exc}"
            return
        self.redraw()

    def _save(self, _event):
        path = self.explorer.save(self.save_name.value)
        self.message.object = f"saved `{path.name}` in the save folder"

    def _reset(self, _event):
        self.explorer.reset()
        for spec in self.explorer.settings():
            self.fields[spec["key"]].value = f"{spec['value']:g}"  # equal to the setting: no redraw each
        self.structure.value, self.amplitude.value = self.explorer.washout.structure, 1.0
        self.tests.value = [str(n) for n in self.explorer.tests]
        self.redraw()
        self.message.object = "reset to the file's values"

    async def _time_domain(self, _event):
        doc = pn.state.curdoc
        self.progress.visible, self.progress.value = True, 0

        def report(done, total):
            if doc is not None:
                doc.add_next_tick_callback(lambda: setattr(self.progress, "value", int(100 * done / total)))

        rows = await asyncio.to_thread(self.explorer.time_markers, report)

        def draw():
            for number, (_, _, timed) in self.sources.items():
                mine = [r for r in rows if r["test"] == number]
                timed.data = {
                    "omega": [r["omega_rad_s"] for r in mine],
                    "gain": [r["gain"] for r in mine],
                    "phase_deg": [r["phase_deg"] for r in mine],
                }

        self._later(draw)
        self.progress.visible = False
        self.message.object = "time-domain markers drawn"

    # ----------------------------------------------------------------- drawing
    def redraw(self):
        """Recompute the analytic views (:meth:`Explorer.views`) and draw them; the Bokeh sources
        are written in a next-tick callback, which holds the document lock."""
        views = self.explorer.views()
        self._later(lambda: self._draw(views))

    def _draw(self, views):
        empty = {"omega": [], "gain": [], "phase_deg": []}
        for number, (curve, points, timed) in self.sources.items():
            view = views["bode"].get(number)
            if view is None:
                curve.data, points.data = dict(empty), dict(empty)
            else:
                curve.data = {"omega": view["omega"], "gain": view["gain"], "phase_deg": view["phase_deg"]}
                points.data = {
                    "omega": view["points_omega"],
                    "gain": view["points_gain"],
                    "phase_deg": view["points_phase_deg"],
                }
            timed.data = dict(empty)  # time-domain markers belong to the setting they were run for
        rows = views["criteria"]
        self.criteria_source.data = {
            "gain": [r["gain"] for r in rows],
            "distortion": [abs((r["phase_deg"] + 180) % 360 - 180) for r in rows],
            "label": [f"test {r['test']} ({r['fidelity']})" for r in rows],
            "kind": [r["kind"] for r in rows],
        }
        stroke = views["stroke"]
        used = [stroke["omct"], stroke["task"] or 0.0]
        self.stroke_source.data = {
            "what": ["OMCT", "task"],
            "used": used,
            "color": ["red" if u > 1 else "green" for u in used],
        }
        trace = views["trace"]
        if trace is not None:
            step = max(1, len(trace["t"]) // 2000)
            self.trace_source.data = {
                "t": trace["t"][::step],
                "aircraft_fx": trace["aircraft_fx"][::step],
                "simulator_fx": trace["simulator_fx"][::step],
                "aircraft_q": np.degrees(trace["aircraft_q"][::step]),
                "simulator_q": np.degrees(trace["simulator_q"][::step]),
            }
        tailored = views["tailored"]
        if tailored is not None:
            data = {"omega": [], "gain": [], "label": [], "color": []}
            for r in tailored["tailored"]:
                data["omega"].append(r["omega_rad_s"]), data["gain"].append(r["gain"])
                data["label"].append(f"tailored {r['axis']}"), data["color"].append(AXIS_COLOURS[r["axis"]][0])
            for r in tailored["original"]:
                data["omega"].append(r["omega_rad_s"]), data["gain"].append(r["gain"])
                data["label"].append(f"test {r['test']}"), data["color"].append(AXIS_COLOURS[TEST_AXES[r["test"]]][1])
            self.tailored_source.data = data

    def layout(self):
        """The page: controls on the left, views on the right."""
        controls = pn.Column(
            "## Washout settings",
            *self.fields.values(),
            self.structure,
            self.amplitude,
            "### Tests",
            self.tests,
            self.time_button,
            self.progress,
            "### Save",
            self.save_name,
            pn.Row(self.save_button, self.reset_button),
            width=230,
        )
        views = pn.Column(
            self.message,
            pn.Row(pn.pane.Bokeh(self.gain), pn.pane.Bokeh(self.criteria_fig)),
            pn.Row(pn.pane.Bokeh(self.phase), pn.pane.Bokeh(self.stroke_fig)),
            pn.Row(pn.pane.Bokeh(self.force_fig), pn.pane.Bokeh(self.tailored_fig)),
            pn.Row(pn.pane.Bokeh(self.rate_fig)),
        )
        return pn.Row(controls, views)


def serve(make_explorer, host="127.0.0.1", port=0, show_address=print):
    """Serve the page: each browser session gets its own :class:`Explorer` from ``make_explorer()``.

    Parameters
    ----------
    make_explorer : callable
        Returns a fresh :class:`Explorer`.
    host : str
        Address to listen on (default only this machine).
    port : int
        0 picks a free port (chosen before the server starts, so the page's origin is exact).
    show_address : callable
        Called with the page's address once the server listens.

    Returns
    -------
    None
        Runs until interrupted.
    """

    def page():
        return ExplorerApp(make_explorer()).layout()

    if not port:
        import socket

        with socket.socket() as probe:
            probe.bind((host, 0))
            port = probe.getsockname()[1]
    try:
        server = _server(page, host, port)
    except OSError as exc:
        raise RotorcueError(
            f"--port = {port}: cannot listen on {host}:{port} ({exc.strerror or exc}); valid: another port, "
            "or 0 for a free one"
        ) from None
    stopped = _stop_on_signals(server.io_loop)  # before the address is shown: a signal from then on counts
    server.start()
    show_address(f"http://{host}:{server.port}/explore")
    server.io_loop.start()
    if stopped:  # Ctrl-C or SIGTERM stopped the loop: the command's exit says so (130, 143)
        raise Interrupted(stopped[0])


def _stop_on_signals(loop):
    """Stop ``loop`` on SIGINT/SIGTERM/SIGHUP (the server's own handlers would end it quietly);
    returns the list the signal is recorded in."""
    import signal
    import threading

    stopped = []
    if threading.current_thread() is not threading.main_thread():
        return stopped

    def stop(signum, frame):
        if not stopped:
            stopped.append(signum)
            loop.add_callback_from_signal(loop.stop)

    for number in SIGNALS:
        signal.signal(number, stop)
    return stopped


def _server(page, host, port):
    return pn.serve(
        {"explore": page},
        address=host,
        port=port,
        show=False,
        start=False,
        title="rotorcue explorer",
        websocket_origin=[f"{host}:{port}", f"localhost:{port}"],
        threaded=False,
    )
