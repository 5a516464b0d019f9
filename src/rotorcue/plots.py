"""Figures. Field conventions: Bode gain linear on log axes, phase in degrees,
frequency in rad/s with the 12 OMCT frequencies marked; angles in degrees.

Every ``draw_*`` follows python-control's plotting API: it takes the data and ``ax=None`` (axes to
draw into, or a new figure), draws, and returns the axes; it never writes a file. :func:`save` is
the one place a figure becomes a file. No backend is chosen here: in a notebook or a script the
figures use the user's backend; the command line, which only writes files, selects the
non-interactive Agg for its own process (:func:`rotorcue.cli.main`)."""

import matplotlib.pyplot as plt
import matplotlib.ticker as mticker
import numpy as np

from .outputs import atomic_path, figure_metadata
from .phase import nearest_branch, response_phase
from .vocabulary import AXES, OMCT_FREQUENCIES, POSE_AXES


def save(axes, path):
    """Write the figure that ``axes`` (from any ``draw_*``) belong to, whole or absent
    (:mod:`rotorcue.outputs`), and close it: the one place a figure becomes a file.

    Parameters
    ----------
    axes : matplotlib Axes or array of them
    path : str or path-like
        Any format matplotlib writes (by the suffix).

    Returns
    -------
    path
    """
    fig = np.ravel(axes)[0].figure
    _log_ticks_in_view(fig)
    fig.tight_layout()
    # tight_layout leaves a placeholder layout engine behind, and savefig draws the whole figure
    # once more (without rendering) before it renders whenever a figure has an engine: no
    # engine, one draw fewer, the same pixels (design record §10).
    fig.set_layout_engine(None)
    try:
        with atomic_path(path) as temporary:
            fig.savefig(temporary, dpi=120, metadata=figure_metadata(path))
    finally:
        plt.close(fig)
    return path


class _InView(mticker.Locator):
    """A log axis's tick locator that gives only the ticks in the view: matplotlib's
    ``LogLocator`` also gives a decade beyond each end, and the axis makes, places and labels a
    tick for each before it drops those outside (``Axis._update_ticks``). The figure is the same
    pixel for pixel (a test); a 12-axis spectra figure makes 570 ticks instead of 828, 7 % less
    CPU (design record, §10)."""

    def __init__(self, locator):
        self.locator = locator

    def set_axis(self, axis):
        super().set_axis(axis)
        self.locator.set_axis(axis)

    def __call__(self):
        locations = np.asarray(self.locator(), dtype=float)
        transform = self.axis.get_transform()
        low, high = sorted(transform.transform(np.asarray(self.axis.get_view_interval(), dtype=float)))
        margin = 1e-6 * (high - low)  # wider than the axis's own test (1e-10): nothing it draws is lost
        with np.errstate(all="ignore"):  # a log transform of a non-positive location: nan, dropped
            position = transform.transform(locations)
        return locations[(position >= low - margin) & (position <= high + margin)]

    def tick_values(self, vmin, vmax):
        return self.locator.tick_values(vmin, vmax)

    def nonsingular(self, v0, v1):
        return self.locator.nonsingular(v0, v1)

    def view_limits(self, vmin, vmax):
        return self.locator.view_limits(vmin, vmax)


def _log_ticks_in_view(fig):
    """Every log axis of ``fig`` gives its ticks in the view only (:class:`_InView`)."""
    for ax in fig.axes:
        for axis in (ax.xaxis, ax.yaxis):
            for get, put in (
                (axis.get_major_locator, axis.set_major_locator),
                (axis.get_minor_locator, axis.set_minor_locator),
            ):
                if isinstance(get(), mticker.LogLocator):
                    put(_InView(get()))


def _legend_above(ax, ncol=3):
    """The panel's legend above it, off the data (none when nothing is labelled)."""
    if ax.get_legend_handles_labels()[0]:
        ax.legend(fontsize=7, loc="lower left", bbox_to_anchor=(0.0, 1.0), ncol=ncol, frameon=False)


def _subplots(ax, nrows=1, ncols=1, **options):
    """A new figure's axes, or the caller's ``ax`` checked against the layout a ``draw_*``
    needs (python-control's ``ax=`` convention): (figure, axes) either way."""
    if ax is None:
        return plt.subplots(nrows, ncols, **options)
    axes = np.asarray(ax, dtype=object)
    single = nrows == ncols == 1 and options.get("squeeze", True)
    expected = (
        ()
        if single
        else ((nrows, ncols) if not options.get("squeeze", True) or (nrows > 1 and ncols > 1) else (max(nrows, ncols),))
    )
    if axes.shape != expected:
        raise ValueError(f"ax has shape {axes.shape}; valid: axes of shape {expected or 'one Axes'} for this figure")
    return np.ravel(axes)[0].figure, (axes.item() if single else axes)


def draw_trim(analytic, numeric, ax=None):
    """Trim collective, cyclic with the flapping a1, and pitch against mu, both methods (reference
    Fig. 3-7). a1 equals theta1c in this model's trim (eq. 3-17), so it is drawn as markers on
    the cyclic's line rather than hidden under it."""
    fig, axes = _subplots(ax, 1, 3, figsize=(13, 4.4))
    for points, style in ((analytic, "--"), (numeric, "-")):
        mu = [p.mu for p in points]
        label = points[0].method
        axes[0].plot(mu, np.degrees([p.theta0_rad for p in points]), "C0" + style, label=f"theta0 ({label})")
        axes[1].plot(mu, np.degrees([p.theta1c_rad for p in points]), "C1" + style, label=f"theta1c ({label})")
        marker = "o" if label == "numeric" else "x"
        axes[1].plot(mu, np.degrees([p.a1_rad for p in points]), "C2" + marker, mfc="none", ms=5, label=f"a1 ({label})")
        axes[2].plot(mu, np.degrees([p.pitch_rad for p in points]), "C3" + style, label=f"pitch ({label})")
    titles = ("Collective", "Longitudinal cyclic and flapping", "Trim pitch attitude")
    for ax, title in zip(axes, titles):
        ax.set_xlabel("advance ratio mu [-]")
        ax.set_ylabel("angle [deg]")
        ax.set_title(title)
        ax.grid(True, alpha=0.4)
        ax.legend(fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.16), ncol=2)
    return axes


def draw_padfield_derivatives(reports, ax=None):
    """The 6-DOF model's principal derivatives against speed (lines) with Padfield's (markers),
    one panel each (kt on x, SI units per unit mass or inertia)."""
    from .heli.sixdof_analysis import derivative_unit

    names = list(reports[0]["principal"])
    columns = 6
    rows = -(-len(names) // columns)
    fig, axes = _subplots(ax, rows, columns, figsize=(3.0 * columns, 2.4 * rows), sharex=True, squeeze=False)
    kt = [r["speed_kt"] for r in reports]
    for ax, name in zip(axes.ravel(), names):
        ax.plot(kt, [r["principal"][name] for r in reports], "C0-", label="rotorcue 6-DOF")
        ax.plot(kt, [r["padfield_principal"][name] for r in reports], "ko", mfc="none", ms=4, label="Padfield")
        ax.set_title(name, fontsize=9)
        ax.set_ylabel(f"[{derivative_unit(name)}]", fontsize=7)
        ax.grid(True, alpha=0.3)
        ax.tick_params(labelsize=7)
        ax.legend(fontsize=6)
    for ax in axes[-1]:
        ax.set_xlabel("speed [kt]", fontsize=8)
    for ax in axes.ravel()[len(names) :]:
        ax.set_visible(False)
    fig.suptitle(
        f"Principal derivatives: rotorcue {reports[0]['model']} (lines) and Padfield's Helisim (markers); "
        "X, Y, Z per unit mass, L', M, N' per unit inertia",
        fontsize=9,
    )
    return axes


def draw_inflow_derivatives(aircraft, names=("Lp", "Mq", "L_theta1c"), ax=None):
    """Derivatives against speed with each inflow model (lines) and Padfield's (markers).

    Parameters
    ----------
    aircraft : dict
        ``{aircraft label: {inflow label: reports}}`` (reports as ``sixdof_report`` gives them,
        compared with Padfield), one column per aircraft.
    names : sequence of str
        Principal derivatives, one row each.
    """
    from .heli.sixdof_analysis import derivative_unit

    columns = len(aircraft)
    fig, axes = _subplots(
        ax, len(names), columns, figsize=(5.2 * columns, 2.5 * len(names)), sharex=True, squeeze=False
    )
    styles = ("C0-", "C3--", "C2:")
    for column, (label, by_inflow) in enumerate(aircraft.items()):
        for row, name in enumerate(names):
            panel = axes[row, column]
            for style, (inflow, reports) in zip(styles, by_inflow.items()):
                kt = [r["speed_kt"] for r in reports]
                panel.plot(kt, [r["principal"][name] for r in reports], style, label=f"rotorcue, {inflow}")
            first = next(iter(by_inflow.values()))
            panel.plot(
                kt, [r["padfield_principal"][name] for r in first], "ko", mfc="none", ms=4, label="Padfield's Helisim"
            )
            panel.set_ylabel(f"{name} [{derivative_unit(name)}]", fontsize=8)
            panel.grid(True, alpha=0.3)
            panel.tick_params(labelsize=7)
        axes[-1, column].set_xlabel("speed [kt]", fontsize=8)
        # Above each column, off the data: the aircraft as the legend's title.
        axes[0, column].legend(
            title=label, fontsize=7, loc="lower left", bbox_to_anchor=(0.0, 1.0), ncol=3, frameon=False
        )
    return axes


def draw_error_heatmap(reports, ax=None):
    """Relative error |ours - Padfield| / |Padfield| of each principal derivative at each speed."""
    names = list(reports[0]["principal"])
    error = np.array(
        [[r["principal_error"][n] if r["principal_error"][n] is not None else np.nan for r in reports] for n in names]
    )
    fig, ax = _subplots(ax, figsize=(7, 7))
    image = ax.imshow(np.minimum(error * 100, 100), cmap="RdYlGn_r", vmin=0, vmax=100, aspect="auto")
    ax.set_xticks(range(len(reports)), [f"{r['speed_kt']}" for r in reports])
    ax.set_yticks(range(len(names)), names)
    ax.set_xlabel("speed [kt]")
    for i in range(len(names)):
        for j in range(len(reports)):
            if np.isfinite(error[i, j]):
                ax.text(j, i, f"{100 * error[i, j]:.0f}", ha="center", va="center", fontsize=6)
    fig.colorbar(image, ax=ax, label="relative error [%] (capped at 100)")
    ax.set_title(f"{reports[0]['model']} against Padfield: |error| / |Padfield| [%]")
    return ax


def draw_eigenvalues_6dof(reports, ax=None):
    """Roots of the 6-DOF model and of Padfield's matrices over speed, in the complex plane."""
    fig, ax = _subplots(ax, figsize=(7, 5))
    cmap = plt.get_cmap("viridis")
    top = max(r["speed_kt"] for r in reports) or 1
    for r in reports:
        colour = cmap(r["speed_kt"] / top)
        ours, theirs = np.array(r["eigenvalues"]), np.array(r["padfield_eigenvalues"])
        ax.plot(ours[:, 0], ours[:, 1], "o", color=colour, ms=4)
        ax.plot(theirs[:, 0], theirs[:, 1], "x", color=colour, ms=5)
    ax.plot([], [], "ko", ms=4, label=f"rotorcue {reports[0]['model']}")
    ax.plot([], [], "kx", ms=5, label="Padfield (Helisim)")
    ax.axvline(0, color="k", lw=0.8)
    ax.set_xscale("symlog", linthresh=1.0)
    ax.set_xlabel("real [1/s] (linear within +/-1)")
    ax.set_ylabel("imaginary [rad/s]")
    ax.set_title(f"Eigenvalues 0-{top} kt (dark to light)")
    ax.grid(True, alpha=0.3)
    ax.legend()
    return ax


def draw_trim_residual(rows, ax=None):
    """Accelerations the analytic trim leaves in the nonlinear model against mu (reference Fig. 3-8):
    the translational ones against the otolith's specific-force threshold, the pitch acceleration
    against the sustained accelerations the canals feel at their rate thresholds
    (:mod:`rotorcue.cueing.vestibular`). Points of zero residual (hover) are left off the log axes."""
    from .cueing.vestibular import ANGULAR_ACCELERATION_THRESHOLD, SPECIFIC_FORCE_THRESHOLD

    fig, axes = _subplots(ax, 1, 2, figsize=(11, 4.4))
    mu = np.array([r["mu"] for r in rows])
    for ax, keys in ((axes[0], (("u_dot", "|du/dt|"), ("w_dot", "|dw/dt|"))), (axes[1], (("q_dot", "|dq/dt|"),))):
        for key, label in keys:
            value = np.abs([r[key] for r in rows])
            shown = value > 0
            ax.plot(mu[shown], value[shown], "o-", ms=4, label=label)
    axes[0].axhline(
        SPECIFIC_FORCE_THRESHOLD, color="r", ls=":", label=f"otolith threshold {SPECIFIC_FORCE_THRESHOLD:g} m/s^2"
    )
    low, high = ANGULAR_ACCELERATION_THRESHOLD
    axes[1].axhspan(low, high, color="r", alpha=0.12, label="canal threshold (0.1-0.5 deg/s, sustained over 5.9 s)")
    axes[0].set_ylabel("residual [m/s^2]")
    axes[1].set_ylabel("residual [rad/s^2]")
    axes[0].set_title("Translational: the otolith")
    axes[1].set_title("Pitch: the semicircular canals")
    for ax in axes:
        ax.set_yscale("log")
        ax.set_xlabel("advance ratio mu [-]")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.16), ncol=2)
    return axes


def draw_eigenvalues(results, ax=None):
    """Eigenvalues against speed in the complex plane (reference Fig. 3-10)."""
    fig, ax = _subplots(ax, figsize=(6, 5))
    speeds = [r["speed_m_s"] for r in results]
    cmap = plt.get_cmap("viridis")
    markers = {"phugoid": "o", "pitch subsidence": "s", "heave subsidence": "^"}
    for r in results:
        colour = cmap(r["speed_m_s"] / max(max(speeds), 1e-9))
        for mode in r["modes"]:
            re, im = mode["eigenvalue"]
            marker = markers.get(mode["mode"], "x")
            ax.plot([re, re], [im, -im], marker, color=colour, linestyle="none")
    for name, marker in markers.items():
        ax.plot([], [], marker, color="k", linestyle="none", label=name)
    ax.axvline(0, color="k", lw=0.8)
    ax.set_xlabel("real [1/s]")
    ax.set_ylabel("imaginary [rad/s]")
    ax.set_title(f"Eigenvalues, {min(speeds):g}-{max(speeds):g} m/s (dark to light)")
    ax.grid(True)
    ax.legend()
    return ax


def draw_cyclic_block(response, ax=None):
    """Linear vs nonlinear response to a cyclic block from hover (reference Fig. 3-11)."""
    fig, axes = _subplots(ax, 3, 1, figsize=(7, 7), sharex=True)
    t = response["time"]
    axes[0].plot(t, np.degrees(response["theta1c"]), label="cyclic block (input)")
    axes[0].set_ylabel("theta1c [deg]")
    for key, style in (("nonlinear", "-"), ("linear", "--")):
        axes[1].plot(t, response[key]["u"], style, label=key)
        axes[2].plot(t, np.degrees(response[key]["theta"]), style, label=key)
    axes[1].set_ylabel("u [m/s]")
    axes[2].set_ylabel("pitch [deg]")
    axes[2].set_xlabel("time [s]")
    for ax in axes:
        ax.grid(True)
        ax.legend(fontsize=8)
    return axes


def draw_motion_space(geometry, points=161, ax=None):
    """Operational motion space in the surge-heave and surge-pitch planes, with the single-axis
    limits (reference Fig. 4-6)."""
    from matplotlib.patches import Patch

    from .cueing.hexapod import actuator_lengths, single_axis_limits

    def feasible(poses):
        lengths = actuator_lengths(geometry, poses)
        return np.all(
            (lengths >= geometry.min_operational_length) & (lengths <= geometry.max_operational_length), axis=-1
        )

    surge = np.linspace(-2.5, 2.5, points)
    heave = np.linspace(-1.0, 1.0, points)
    pitch = np.radians(np.linspace(-40, 40, points))
    x_low, x_high = single_axis_limits(geometry, "x")
    fig, axes = _subplots(ax, 1, 2, figsize=(11, 4.8))
    for ax, other, label, axis, scale in (
        (axes[0], heave, "heave z [m] (down +)", "z", 1.0),
        (axes[1], pitch, "pitch [deg]", "pitch", 180 / np.pi),
    ):
        index = POSE_AXES.index(axis)
        xx, yy = np.meshgrid(surge, other)
        poses = np.zeros(xx.shape + (6,))
        poses[..., 0], poses[..., index] = xx, yy
        ax.contourf(xx, yy * scale, feasible(poses).astype(float), levels=[0.5, 1.5], colors=["#8fd18f"])
        ax.contour(xx, yy * scale, feasible(poses).astype(float), levels=[0.5], colors="g")
        low, high = single_axis_limits(geometry, axis)
        ax.plot([x_low, x_high], [0, 0], "k-", marker="|", ms=12)
        ax.plot([0, 0], [low * scale, high * scale], "k-", marker="_", ms=12)
        ax.set_xlabel("surge x [m]")
        ax.set_ylabel(label)
        ax.grid(True, alpha=0.4)
        ax.legend(
            [Patch(color="#8fd18f", ec="g"), plt.Line2D([], [], color="k", marker="|", ms=10)],
            ["all six legs within the operational stroke", "single-axis limits (the other axes at neutral)"],
            fontsize=8,
            loc="upper center",
            bbox_to_anchor=(0.5, -0.14),
        )
    axes[0].invert_yaxis()  # z is down: up drawn up
    axes[0].set_title("Surge-heave (up is up)")
    axes[1].set_title("Surge-pitch")
    return axes


def _mark_omct_frequencies(axes, frequencies):
    for ax in axes:
        for w in frequencies:
            ax.axvline(w, color="0.85", lw=0.6, zorder=0)


def _label_bode(axes, j, title, gain_unit="-"):
    axes[0, j].set_title(title)
    axes[0, j].set_ylabel(f"gain [{gain_unit}]")
    axes[1, j].set_ylabel("phase [deg]")
    # The legend below the column, off the data (the curves are drawn on the gain panel's labels).
    handles, labels = axes[0, j].get_legend_handles_labels()
    if handles:
        axes[1, j].legend(handles, labels, fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.22), ncol=2)


def _bode_axes(count, ax=None):
    fig, axes = _subplots(ax, 2, count, figsize=(max(6.0, 4.2 * count), 6), sharex=True, squeeze=False)
    for j in range(count):
        axes[0, j].set_xscale("log")
        axes[0, j].set_yscale("log")
        axes[1, j].set_xlabel("frequency [rad/s]")
        axes[0, j].grid(True, which="both", alpha=0.3)
        axes[1, j].grid(True, which="both", alpha=0.3)
    return fig, axes


def draw_bode_rows(rows, key="test", ax=None, frequencies=OMCT_FREQUENCIES):
    """Bode panels of OMCT rows (one column per test or axis): gain on log axes, phase in degrees,
    one style per method, OMCT frequencies marked; returns the axes (no file)."""
    groups = list(dict.fromkeys(r[key] for r in rows))
    _, axes = _bode_axes(len(groups), ax)
    styles = {"analytic": "C0o-", "time": "C3s", "direct": "C2^", "measured": "C1D"}
    for j, group in enumerate(groups):
        for method, style in styles.items():
            pts = [r for r in rows if r[key] == group and r["method"] == method]
            if pts:
                w = [r["omega_rad_s"] for r in pts]
                axes[0, j].plot(w, [r["gain"] for r in pts], style, mfc="none", ms=4, label=method)
                axes[1, j].plot(w, [r["phase_deg"] for r in pts], style, mfc="none", ms=4, label=method)
        unit = next((r.get("gain_unit", "-") for r in rows if r[key] == group), "-")
        _label_bode(axes, j, f"{key} {group}" if key in ("test", "axis") else str(group), unit)
    _mark_omct_frequencies(axes.ravel(), frequencies)
    return axes


def draw_omct(rows, curves, frequencies=OMCT_FREQUENCIES, ax=None):
    """OMCT Bode figure: per test a gain (linear value, log axes) and phase (deg) panel pair.

    Parameters
    ----------
    rows : list of dict
        :func:`rotorcue.omct.run.run_omct` rows; time-domain rows are drawn as markers.
    curves : dict
        ``{test: (omega array, complex response array)}`` smooth analytic curves.
    """
    tests = sorted({r["test"] for r in rows})
    fig, axes = _bode_axes(len(tests), ax)
    for j, test in enumerate(tests):
        if test in curves:
            omega, response = curves[test]
            phase = response_phase(response)
            tabulated = [r for r in rows if r["test"] == test and r["method"] == "analytic"] or [
                r for r in rows if r["test"] == test
            ]
            if tabulated:  # each curve point on the branch of the tabulated phases near it
                guide = np.interp(
                    np.log(omega), np.log([r["omega_rad_s"] for r in tabulated]), [r["phase_deg"] for r in tabulated]
                )
                phase += 360.0 * np.round((guide - phase) / 360.0)
            axes[0, j].plot(omega, np.abs(response), "C0-", label="analytic")
            axes[1, j].plot(omega, phase, "C0-")
        for method, style in (("time", "C3o"), ("analytic", "C0.")):
            points = [r for r in rows if r["test"] == test and r["method"] == method]
            if points and (method == "time" or test not in curves):
                w = [r["omega_rad_s"] for r in points]
                axes[0, j].plot(w, [r["gain"] for r in points], style, mfc="none", label=method)
                axes[1, j].plot(w, [r["phase_deg"] for r in points], style, mfc="none")
        _label_bode(axes, j, f"test {test}", next(r["gain_unit"] for r in rows if r["test"] == test))
    _mark_omct_frequencies(axes.ravel(), frequencies)
    return axes


def _segments(x, y, mask):
    """The segments of the polyline (x, y) that ``mask`` (one flag per segment) selects, as one
    line broken by NaN where the selection is interrupted (one artist instead of one per segment)."""
    xs, ys = [], []
    for k in np.flatnonzero(mask):
        if xs and xs[-1] != x[k]:
            xs.append(np.nan)
            ys.append(np.nan)
        if not xs or xs[-1] != x[k]:
            xs.append(x[k])
            ys.append(y[k])
        xs.append(x[k + 1])
        ys.append(y[k + 1])
    return np.asarray(xs, float), np.asarray(ys, float)


def draw_sweep(rows, param, frequencies=OMCT_FREQUENCIES, ax=None):
    """One curve per swept value and test (or tailored axis): the analytic line in the value's colour,
    the time domain as circles of the same colour; segments touching a point out of stroke are
    dotted. One legend entry per value, below each column."""
    key = "test" if "test" in rows[0] else "axis"

    # Numbered tests in their order (7 before 10), named ones (e.g. "6 (reid-nahon)") after them;
    # tailored axes in the vocabulary's order (pitch, surge, heave: tests 1, 6, 10).
    def order(t):
        if key == "axis":
            return (AXES.index(t) if t in AXES else len(AXES), str(t))
        return (isinstance(t, str), t if not isinstance(t, str) else 0, str(t))

    tests = sorted({r[key] for r in rows}, key=order)
    timed = any(r["method"] == "time" for r in rows)
    left = any(not r["in_stroke"] for r in rows)
    values = sorted({r["value"] for r in rows})
    fig, axes = _bode_axes(len(tests), ax)
    cmap = plt.get_cmap("viridis")
    for j, test in enumerate(tests):
        for i, value in enumerate(values):
            colour = cmap(i / max(len(values) - 1, 1))
            for method, marker in (("analytic", None), ("time", "o")):
                pts = [r for r in rows if r[key] == test and r["value"] == value and r["method"] == method]
                if not pts:
                    continue
                w = np.array([r["omega_rad_s"] for r in pts])
                gain = np.array([r["gain"] for r in pts])
                phase = np.array([r["phase_deg"] for r in pts])
                ok = np.array([r["in_stroke"] for r in pts])
                if marker:
                    axes[0, j].plot(w, gain, marker, color=colour, mfc="none", ms=4, label="_time")
                    axes[1, j].plot(w, phase, marker, color=colour, mfc="none", ms=4)
                    continue
                solid = ok[:-1] & ok[1:]  # segment k joins points k and k + 1
                for mask, style, label in ((solid, "-", f"{param} = {value:g}"), (~solid, ":", None)):
                    for a, y in ((axes[0, j], gain), (axes[1, j], phase)):
                        a.plot(*_segments(w, y, mask), style, color=colour, label=label if a is axes[0, j] else None)
        axes[0, j].set_title(f"{key} {test}")
        axes[0, j].set_ylabel(f"gain [{next((r.get('gain_unit') or '-' for r in rows if r[key] == test), '-')}]")
        axes[1, j].set_ylabel("phase [deg]")
        handles, labels = axes[0, j].get_legend_handles_labels()
        if timed:
            handles.append(plt.Line2D([], [], color="0.3", marker="o", mfc="none", ls="none"))
            labels.append("circles: time domain")
        if left:
            handles.append(plt.Line2D([], [], color="0.3", ls=":"))
            labels.append("dotted: out of stroke")
        axes[1, j].legend(handles, labels, fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.22), ncol=2)
    _mark_omct_frequencies(axes.ravel(), frequencies)
    return axes


def draw_criteria(points, regions, ax=None):
    """Direct tests at 1 rad/s on the Sinacori-Schroeder gain / phase-distortion plane."""
    fig, axes = _subplots(ax, 1, 2, figsize=(10, 4.5))
    for ax, kind in zip(axes, ("rotational", "translational")):
        for level, colour in (("medium", "#f3e3a0"), ("high", "#a8dba8")):
            box = regions[kind][level]
            ax.add_patch(
                plt.Rectangle(
                    (box["gain_min"], 0),
                    box["gain_max"] - box["gain_min"],
                    box["phase_max_deg"],
                    color=colour,
                    label=f"{level} fidelity",
                )
            )
        for p in points:
            if p["axis_kind"] == kind:
                ax.plot(p["gain"], p["phase_distortion_deg"], "ko")
                ax.annotate(
                    f"test {p['test']}",
                    (p["gain"], p["phase_distortion_deg"]),
                    fontsize=8,
                    xytext=(4, 4),
                    textcoords="offset points",
                )
        ax.set_xlim(0, 1.2)
        ax.set_ylim(0, 180)
        ax.set_xlabel("gain at 1 rad/s [-]")
        ax.set_ylabel("phase distortion at 1 rad/s [deg]")
        title = f"{kind} (boundaries approximate)" if regions.get("approximate") else kind
        ax.set_title(title)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
    return axes


def draw_gusts(time, gusts, ax=None):
    """Dryden gust velocities u and w against time (reference Fig. 3-5)."""
    fig, axes = _subplots(ax, 2, 1, figsize=(10, 5), sharex=True)
    for a, column, name in zip(axes, gusts.T, ("u_g", "w_g")):
        a.plot(time, column, lw=0.8, label=f"{name}\n(sigma {np.std(column):.2f} m/s\nover the record)")
        a.set_ylabel(f"{name} [m/s]")
        a.grid(True, alpha=0.3)
        a.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    axes[-1].set_xlabel("time [s]")
    return axes


def draw_forces(trace, gravity, ax=None):
    """Rotor thrust and fuselage drag, and the surge acceleration a_x = f_x - g sin(theta) against
    the gravity component -g sin(theta) (reference Figs. 3-15, 3-20): where they overlap the
    specific force f_x, their difference, is small and the manoeuvre coordinated."""
    t = trace["t"]
    fig, axes = _subplots(ax, 3, 1, figsize=(9, 8), sharex=True)
    axes[0].plot(t, np.asarray(trace["thrust"]) / 1e3, label="thrust")
    axes[0].set_ylabel("thrust [kN]")
    axes[1].plot(t, trace["drag"], color="C1", label="fuselage drag")
    axes[1].set_ylabel("drag [N]")
    gravity_x = -gravity * np.sin(trace["theta"])
    axes[2].plot(t, np.asarray(trace["specific_force_x"]) + gravity_x, label="a_x = f_x - g sin(theta)")
    axes[2].plot(t, gravity_x, "--", label="-g sin(theta)")
    axes[2].plot(t, trace["specific_force_x"], lw=0.8, color="0.4", label="f_x, their difference")
    axes[2].set_ylabel("surge [m/s^2]")
    axes[2].set_xlabel("time [s]")
    for a in axes:
        a.grid(True, alpha=0.3)
        a.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    return axes


def draw_mte(trace, summary, ax=None):
    """Task trace: speed and distance vs reference, altitude, controls, aircraft vs simulator
    specific forces and pitch acceleration, actuator lengths (reference Fig. 3-14 ... 3-21)."""
    t = trace["t"]
    fig, axes = _subplots(ax, 4, 2, figsize=(12, 11), sharex=True)
    axes[0, 0].plot(t, trace["ground_speed"], label="ground speed")
    axes[0, 0].plot(t, trace["u_ref"], "--", label="reference")
    axes[0, 0].set_ylabel("speed [m/s]")
    axes[0, 1].plot(t, trace["x"], label="x")
    axes[0, 1].plot(t, trace["x_ref"], "--", label="reference")
    axes[0, 1].set_ylabel("distance [m]")
    axes[1, 0].plot(t, trace["altitude"] - trace["altitude_ref"], label="altitude - reference")
    axes[1, 0].set_ylabel("altitude error [m]")
    axes[1, 1].plot(t, np.degrees(trace["theta0"]), label="theta0")
    axes[1, 1].plot(t, np.degrees(trace["theta1s"]), label="theta1s")
    axes[1, 1].plot(t, np.degrees(trace["theta"]), label="pitch")
    axes[1, 1].set_ylabel("angle [deg]")
    for ax, name, label in (
        (axes[2, 0], "specific_force_x", "f_x [m/s^2]"),
        (axes[2, 1], "specific_force_z", "f_z [m/s^2]"),
        (axes[3, 0], "pitch_acceleration", "q_dot [rad/s^2]"),
    ):
        ax.plot(t, trace[name], label="aircraft")
        ax.plot(t, trace[f"simulator_{name}"], label="simulator")
        ax.set_ylabel(label)
    for i in range(1, 7):
        axes[3, 1].plot(t, trace[f"actuator_{i}"], lw=0.8, label=f"actuator {i}")
    low, high = summary["simulator"]["operational_range_m"]
    for limit, label in ((low, "operational stroke"), (high, None)):
        axes[3, 1].axhline(limit, color="r", ls=":", label=label)
    axes[3, 1].set_ylabel("actuator length [m]")
    for ax in axes.ravel():
        ax.grid(True, alpha=0.3)
        _legend_above(ax, ncol=4)
    for ax in axes[-1]:
        ax.set_xlabel("time [s]")
    fig.suptitle(f"{summary['task']}: ADS-33 level {summary['ads33']['level']}")
    return axes


def draw_mte_sixdof(trace, summary, ax=None):
    """A 6-DOF task: ground track (north up, east right) and height against their references,
    Euler angles, the four controls, aircraft against simulator for the six washout inputs."""
    t = trace["t"]
    fig, axes = _subplots(ax, 3, 3, figsize=(14, 10))
    ax = axes[0, 0]
    ax.plot(trace["y"], trace["x"], label="aircraft")
    ax.plot(trace["y_ref"], trace["x_ref"], "--", label="reference")
    ax.set_xlabel("east [m]")
    ax.set_ylabel("north [m]")
    ax.set_aspect("equal", adjustable="datalim")
    axes[0, 1].plot(t, trace["altitude"], label="height")
    axes[0, 1].plot(t, trace["altitude_ref"], "--", label="reference")
    axes[0, 1].set_ylabel("height [m]")
    for name, label in (
        ("phi", "roll phi"),
        ("theta", "pitch theta"),
        ("psi", "heading psi"),
        ("psi_ref", "heading reference"),
    ):
        axes[0, 2].plot(t, np.degrees(trace[name]), "--" if name == "psi_ref" else "-", label=label)
    axes[0, 2].set_ylabel("angle [deg]")
    for name in ("theta0", "theta1s", "theta1c", "theta0T"):
        axes[1, 0].plot(t, np.degrees(trace[name]), label=name)
    axes[1, 0].set_ylabel("control [deg]")
    panels = [
        (axes[1, 1], "specific_force_x"),
        (axes[1, 2], "specific_force_y"),
        (axes[2, 0], "specific_force_z"),
        (axes[2, 1], "roll_acceleration"),
        (axes[2, 2], "yaw_acceleration"),
    ]
    for ax, name in panels:
        ax.plot(t, trace[name], lw=0.8, label="aircraft")
        if f"simulator_{name}" in trace:
            ax.plot(t, trace[f"simulator_{name}"], lw=0.8, label="simulator")
        ax.set_ylabel(f"{name} [{SIGNAL_UNITS[name]}]")
    for ax in axes.ravel():
        ax.grid(True, alpha=0.3)
        if ax is not axes[0, 0]:
            ax.set_xlabel("time [s]")
        _legend_above(ax)
    verified = "" if summary["ads33"].get("verified", True) else " (standards not verified)"
    fig.suptitle(f"{summary['task']} (lynx-6dof): ADS-33 level {summary['ads33']['level']}{verified}")
    return axes


SIGNAL_UNITS = {
    "specific_force_x": "m/s^2",
    "specific_force_y": "m/s^2",
    "specific_force_z": "m/s^2",
    "pitch_acceleration": "rad/s^2",
    "roll_acceleration": "rad/s^2",
    "yaw_acceleration": "rad/s^2",
}
RELIABLE_FRACTION = 0.01  # phase drawn grey where the amplitude is below this fraction of the peak


def _label_spectrum(axes, j, title, unit, phase_label):
    """Title, labels, grid and legends of column j of an amplitude-over-phase figure."""
    axes[0, j].set_title(title)
    axes[0, j].set_ylabel(f"amplitude [{unit}]")
    axes[1, j].set_ylabel(phase_label)
    axes[1, j].set_xlabel("frequency [rad/s]")
    handles, labels = [], []
    for ax in axes[:, j]:
        ax.grid(True, which="both", alpha=0.3)
        more = ax.get_legend_handles_labels()
        handles, labels = handles + more[0], labels + more[1]
    # One legend for the column, below it, off the data.
    axes[1, j].legend(handles, labels, fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.2), ncol=2)


def draw_spectra(spectra, frequencies=OMCT_FREQUENCIES, ax=None):
    """Amplitude (log axes) and phase (deg) spectra per signal against rad/s, OMCT frequencies marked;
    phases of bins below 1 % of the peak amplitude (noise) are grey."""
    fig, axes = _subplots(ax, 2, len(spectra), figsize=(4.5 * len(spectra), 6), sharex=True, squeeze=False)
    for j, (name, (omega, amplitude, phase)) in enumerate(spectra.items()):
        keep = omega > 0
        axes[0, j].loglog(omega[keep], amplitude[keep], lw=0.8, label="amplitude")
        strong = keep & (amplitude >= RELIABLE_FRACTION * amplitude[keep].max())
        weak = keep & ~strong
        axes[1, j].semilogx(omega[strong], phase[strong], ".", ms=2, color="C0", label="phase")
        axes[1, j].semilogx(
            omega[weak],
            phase[weak],
            ".",
            ms=1.5,
            color="0.75",
            label=f"phase, amplitude < {RELIABLE_FRACTION:.0%} of peak",
        )
        _label_spectrum(axes, j, name, SIGNAL_UNITS.get(name, "-"), "phase [deg]")
    _mark_omct_frequencies(axes.ravel(), frequencies)
    return axes


def draw_task_against_omct(time, task, omct, ax=None):
    """A task's washout inputs against an OMCT test's over the same seconds (paper Fig. 1).

    Parameters
    ----------
    time : ndarray
    task, omct : dict
        ``{signal name: ndarray}`` for ``pitch_acceleration``, ``specific_force_x`` and
        ``specific_force_z`` (missing ones are not drawn).
    """
    names = [n for n in ("pitch_acceleration", "specific_force_x", "specific_force_z") if n in task]
    fig, axes = _subplots(ax, len(names), 1, figsize=(9, 2.4 * len(names)), sharex=True, squeeze=False)
    for a, name in zip(axes[:, 0], names):
        a.plot(time, task[name], lw=1.0, label="hover task")
        if name in omct:
            a.plot(time, omct[name], "--", lw=1.0, label="OMCT test 1 signal")
        a.set_ylabel(f"{name} [{SIGNAL_UNITS.get(name, '-')}]")
        a.grid(True, alpha=0.3)
        _legend_above(a)
    axes[-1, 0].set_xlabel("time [s]")
    return axes


def draw_tailored(result, frequencies=OMCT_FREQUENCIES, ax=None):
    """Tailored vs original OMCT per axis (reference Fig. 12): pitch vs test 1, surge vs test 6,
    heave vs test 10; direct FRF as a thin line when present.

    One run: its analytic and time-domain points in colour. Several runs: each run thin and grey,
    their circular mean in colour with a +/-1 standard-deviation band. Phases follow the branch
    rule's third step: the tailored curve (the mean, or the one run) on the branch nearest the
    original test at each frequency, each run nearest the mean. Points whose input lies below twice
    the IMU noise are crossed. The original test is a wide pale dashed line under the tailored
    curves, so a tailored curve equal to it stays visible. Legends sit below each column."""
    axes_order = (("pitch", 1), ("surge", 6), ("heave", 10))
    fig, axes = _bode_axes(3, ax)
    runs = sorted({r.get("run", 0) for r in result["frf"]}) or [0]
    several = len(runs) > 1
    noisy = {(f["omega_rad_s"], f["axis"], f.get("run", 0)) for f in result.get("imu", [])}
    colours = {"analytic": "C0", "time": "C3", "direct": "C2"}
    markers = {"analytic": "o-", "time": "s", "direct": "^"}
    for j, (axis, test) in enumerate(axes_order):
        original = sorted((r for r in result["original"] if r["test"] == test), key=lambda r: r["omega_rad_s"])
        w0 = np.array([r["omega_rad_s"] for r in original])
        p0 = np.array([r["phase_deg"] for r in original])

        def partner(w, w0=w0, p0=p0):
            """The original test's phase at ``w`` (interpolated in log frequency)."""
            return np.interp(np.log(w), np.log(w0), p0) if w0.size else np.zeros(np.shape(w))

        style = {"color": "0.4", "lw": 2.5, "alpha": 0.5}
        axes[0, j].plot(w0, [r["gain"] for r in original], "--", label=f"original test {test}", **style)
        axes[1, j].plot(w0, p0, "--", **style)
        for curve in result.get("direct_curves", []):
            omega, frf = curve[axis]
            keep = (omega >= frequencies[0]) & (omega <= frequencies[-1])
            axes[0, j].plot(omega[keep], np.abs(frf[keep]), color="0.6", lw=0.6, label="direct FRF (trace)")
        means = {}
        for m in result.get("mean", {}).get("frf", []):
            if m["axis"] == axis:
                means[(m["omega_rad_s"], m["method"])] = float(
                    nearest_branch(m["phase_deg"], partner(m["omega_rad_s"]))
                )
        for method in ("analytic", "time", "direct"):
            for i, run in enumerate(runs):
                pts = [
                    r for r in result["frf"] if r["axis"] == axis and r["method"] == method and r.get("run", 0) == run
                ]
                if not pts:
                    continue
                w = np.array([r["omega_rad_s"] for r in pts])
                gain = np.array([r["gain"] for r in pts])
                reference = [means.get((x, method), partner(x)) for x in w]
                phase = np.array([float(nearest_branch(r["phase_deg"], ref)) for r, ref in zip(pts, reference)])
                if several and method != "direct":
                    label = f"each run, {method}" if i == 0 else "_run"
                    thin = {"color": "0.65", "lw": 0.6, "ms": 2.5, "mfc": "none", "zorder": 1}
                    axes[0, j].plot(w, gain, markers[method], label=label, **thin)
                    axes[1, j].plot(w, phase, markers[method], **thin)
                else:
                    label = f"tailored, {method}"
                    axes[0, j].plot(
                        w, gain, markers[method], color=colours[method], mfc="none", ms=4, lw=0.9, label=label
                    )
                    axes[1, j].plot(w, phase, markers[method], color=colours[method], mfc="none", ms=4, lw=0.9)
                grey = np.array([(x, axis, run) in noisy for x in w])
                if grey.any():
                    first = "input below 2 x IMU noise" not in axes[0, j].get_legend_handles_labels()[1]
                    axes[0, j].plot(
                        w[grey],
                        gain[grey],
                        "x",
                        color="0.45",
                        ms=5,
                        label="input below 2 x IMU noise" if first else "_noise",
                    )
                    axes[1, j].plot(w[grey], phase[grey], "x", color="0.45", ms=5)
        _mean_band(
            axes[:, j],
            [
                {**m, "phase_deg": means[(m["omega_rad_s"], m["method"])]}
                for m in result.get("mean", {}).get("frf", [])
                if m["axis"] == axis
            ],
            {(r["method"], r["omega_rad_s"]): r for r in result.get("std", {}).get("frf", []) if r["axis"] == axis},
            colours,
        )
        axes[0, j].set_title(f"{axis} (tailored) vs test {test}")
        axes[0, j].set_ylabel("gain [-]")
        axes[1, j].set_ylabel("phase [deg]")
        handles, labels = axes[0, j].get_legend_handles_labels()
        axes[1, j].legend(handles, labels, fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.22), ncol=2)
    _mark_omct_frequencies(axes.ravel(), frequencies)
    return axes


def _mean_band(pair, mean, std, colours=None):
    """Mean over runs and a +/-1 standard-deviation band, gain and phase (black, or ``colours``
    by method)."""
    for method in sorted({m["method"] for m in mean}):
        colour = (colours or {}).get(method, "k")
        rows = sorted((m for m in mean if m["method"] == method), key=lambda m: m["omega_rad_s"])
        w = np.array([m["omega_rad_s"] for m in rows])
        spread = [std.get((method, x), {}) for x in w]
        for ax, key in zip(pair, ("gain", "phase_deg")):
            centre = np.array([m[key] for m in rows], dtype=float)
            width = np.array([s.get(key) or 0.0 for s in spread], dtype=float)
            low = np.maximum(centre - width, centre * 0.05) if key == "gain" else centre - width
            ax.plot(w, centre, "-", color=colour, lw=1.6, zorder=3, label=f"mean, {method}" if key == "gain" else None)
            ax.fill_between(
                w,
                low,
                centre + width,
                color=colour,
                alpha=0.15,
                zorder=2,
                label=f"+/-1 std, {method}" if key == "gain" else None,
            )


def draw_tailored_inputs(result, imu_limits, frequencies=OMCT_FREQUENCIES, ax=None):
    """Tailored amplitudes and relative phases (reference Fig. 11) with twice the IMU noise (Fig. 5-8);
    one colour per run (several runs: marker size falls with the run, so equal points stay visible)."""
    fig, axes = _subplots(ax, 2, 3, figsize=(13, 6), sharex=True)
    keys = (
        ("pitch", "pitch_acceleration_amp", None),
        ("surge", "surge_amp", "surge_phase_deg"),
        ("heave", "heave_amp", "heave_phase_deg"),
    )
    rows = [r for r in result["inputs"] if r["missing_reason"] is None]
    runs = sorted({r.get("run", 0) for r in rows}) or [0]
    w_all = np.array(sorted({r["omega_rad_s"] for r in rows}))
    for j, (axis, amp, phase) in enumerate(keys):
        for i, run in enumerate(runs):
            pts = [r for r in rows if r.get("run", 0) == run]
            w = np.array([r["omega_rad_s"] for r in pts])
            label = f"run {run}" if len(runs) > 1 else "tailored"
            size = 4 + 1.5 * (len(runs) - 1 - i)
            axes[0, j].loglog(w, [r[amp] for r in pts], "o", mfc="none", ms=size, color=f"C{i % 10}", label=label)
            values = [r[phase] for r in pts] if phase else np.zeros_like(w)
            axes[1, j].semilogx(w, values, "o", mfc="none", ms=size, color=f"C{i % 10}", label=label)
        if w_all.size:
            axes[0, j].loglog(w_all, imu_limits[axis](w_all), "r:", label="2 x IMU noise")
        axes[0, j].set_title(axis)
        axes[0, j].set_ylabel("amplitude [rad/s^2]" if axis == "pitch" else "amplitude [m/s^2]")
        axes[1, j].set_ylabel("phase relative to pitch [deg]" if phase else "phase (reference, 0) [deg]")
        axes[1, j].set_xlabel("frequency [rad/s]")
        for ax in axes[:, j]:
            ax.grid(True, which="both", alpha=0.3)
            ax.legend(fontsize=6, ncol=2 if len(runs) > 4 else 1)
    _mark_omct_frequencies(axes.ravel(), frequencies)
    return axes


def draw_tuning(view, frequencies=OMCT_FREQUENCIES, ax=None):
    """Tuning view (reference Fig. 4-7, App. G): gain and phase per setting, dotted where the
    task leaves the stroke, the task's normalised spectrum (eq. 4-10) on a second axis."""
    fig, axes = _bode_axes(1, ax)
    gain_ax, phase_ax = axes[0, 0], axes[1, 0]
    cmap = plt.get_cmap("viridis")
    for i, value in enumerate(view["values"]):
        omega, response = view["curves"][value]
        style = "-" if view["in_stroke"][value] else ":"
        colour = cmap(i / max(len(view["values"]) - 1, 1))
        suffix = "" if view["in_stroke"][value] else " (task out of stroke)"
        gain_ax.plot(omega, np.abs(response), style, color=colour, label=f"{view['param']} = {value:g}{suffix}")
        phase_ax.plot(omega, response_phase(response), style, color=colour)
    twin = gain_ax.twinx()
    spec_omega, spec = view["spectrum"]
    spectrum = twin.plot(spec_omega, spec, color="0.55", lw=0.7, label="the task's input spectrum (right axis)")
    twin.set_ylabel("task amplitude [-], eq. 4-10")
    gain_ax.set_title(f"test {view['test']}: tuning {view['param']}")
    gain_ax.set_ylabel(f"gain [{view.get('gain_unit', '-')}]")
    phase_ax.set_ylabel("phase [deg]")
    handles, labels = gain_ax.get_legend_handles_labels()
    phase_ax.legend(
        handles + spectrum,
        labels + [spectrum[0].get_label()],
        fontsize=7,
        loc="upper center",
        bbox_to_anchor=(0.5, -0.22),
        ncol=2,
    )
    _mark_omct_frequencies(axes.ravel(), frequencies)
    return axes


def draw_pareto(result, ax=None):
    """Fidelity objective against the predicted stroke used for every setting the search
    evaluated, the Pareto front, the baseline and the best point (time-domain stroke)."""
    front = result.front
    fig, ax = _subplots(ax, figsize=(6.4, 4.4))
    ax.plot(
        [p["stroke_used"] for p in front],
        [p["objective"] for p in front],
        "o-",
        color="C0",
        ms=3,
        label="Pareto front (predicted stroke)",
    )
    for name, colour, marker in (("baseline", "C3", "s"), ("best", "C2", "*")):
        point = getattr(result, name)
        ax.plot(
            point["stroke_used"], point["objective"], marker, color=colour, ms=10, label=f"{name} (time-domain stroke)"
        )
    ax.axvline(1.0, color="k", lw=1, label="operational stroke")
    ax.axvline(1.0 - result.stroke_margin, color="k", lw=1, ls="--", label="search limit (stroke margin)")
    ax.set_xscale("log")
    ax.set_xlabel("stroke used (fraction of the operational stroke)")
    ax.set_ylabel("fidelity objective [-] (0 = perfect, 1 = no cue)")
    ax.grid(True, alpha=0.3)
    ax.legend()
    return ax


def draw_frf_comparison(curves, frequencies=OMCT_FREQUENCIES, ax=None):
    """Bode panels per axis of several settings' FRFs (e.g. the reference's against an optimum).

    Parameters
    ----------
    curves : dict
        ``{label: rows}``, each rows a list of ``axis, omega_rad_s, gain, phase_deg`` dicts.
    """
    axes_names = list(dict.fromkeys(r["axis"] for rows in curves.values() for r in rows))
    fig, axes = _bode_axes(len(axes_names), ax)
    for colour, (label, rows) in enumerate(curves.items()):
        for j, axis in enumerate(axes_names):
            pts = sorted((r for r in rows if r["axis"] == axis), key=lambda r: r["omega_rad_s"])
            w = [r["omega_rad_s"] for r in pts]
            axes[0, j].plot(w, [r["gain"] for r in pts], "o-", color=f"C{colour}", ms=3, label=label)
            axes[1, j].plot(w, [r["phase_deg"] for r in pts], "o-", color=f"C{colour}", ms=3, label=label)
    for j, axis in enumerate(axes_names):
        _label_bode(axes, j, f"{axis} (tailored OMCT)", "-")
    _mark_omct_frequencies(axes.ravel(), frequencies)
    return axes


def draw_tailored_vs_original(tailored, original, frequencies=OMCT_FREQUENCIES, ax=None):
    """The ten OMCT tests, tailored (the six-axis drive at the helicopter's spectra) against the
    original (the ICAO signal table), analytic: gain on log axes and phase in degrees per test,
    tests 1-5 above 6-10, the OMCT frequencies marked. Each tailored phase is drawn on the branch
    nearest the original curve at its frequency (the tables keep rotorcue's branch rule).

    Parameters
    ----------
    tailored : list of dict
        Six-axis tailored rows with ``test`` (1-10), ``method``, ``omega_rad_s``, ``gain``, ``phase_deg``.
    original : list of dict
        :func:`rotorcue.omct.run.run_omct` rows.
    """
    fig, axes = _subplots(ax, 4, 5, figsize=(19, 12), sharex=True)
    for test in range(1, 11):
        row, col = 2 * ((test - 1) // 5), (test - 1) % 5
        gain_ax, phase_ax = axes[row, col], axes[row + 1, col]
        curve = sorted(
            (r for r in original if r["test"] == test and r["method"] == "analytic"), key=lambda r: r["omega_rad_s"]
        )
        for rows, style, label in ((original, "C0-", "original"), (tailored, "C3o", "tailored")):
            pts = sorted(
                (r for r in rows if r["test"] == test and r["method"] == "analytic"), key=lambda r: r["omega_rad_s"]
            )
            if pts:
                w = [r["omega_rad_s"] for r in pts]
                phase = [r["phase_deg"] for r in pts]
                if rows is tailored and curve:  # each tailored point on the original's branch at its frequency
                    phase = nearest_branch(
                        phase,
                        np.interp(
                            np.log(w), np.log([r["omega_rad_s"] for r in curve]), [r["phase_deg"] for r in curve]
                        ),
                    )
                gain_ax.loglog(w, [r["gain"] for r in pts], style, mfc="none", ms=4, label=label)
                phase_ax.semilogx(w, phase, style, mfc="none", ms=4, label=label)
        unit = next((r.get("gain_unit", "-") for r in original if r["test"] == test), "-")
        gain_ax.set_title(f"test {test}")
        gain_ax.set_ylabel(f"gain [{unit}]")
        phase_ax.set_ylabel("phase [deg]")
        phase_ax.set_xlabel("frequency [rad/s]")
        for ax in (gain_ax, phase_ax):
            ax.grid(True, which="both", alpha=0.3)
    # The two styles are the same in every panel: one legend for the figure, below it.
    handles, labels = axes[0, 0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="upper center", bbox_to_anchor=(0.5, 0.0), ncol=2, fontsize=9)
    _mark_omct_frequencies(axes.ravel(), frequencies)
    return axes


def draw_tailored_inputs_six(result, imu_limits, frequencies=OMCT_FREQUENCIES, ax=None):
    """Six-axis tailored inputs: amplitude (log axes, with the IMU check's limit) and phase
    relative to the reference axis (deg) per axis; one colour per run."""
    from .omct.tailored_six import AXIS_INPUTS, INPUT_UNITS

    fig, axes = _subplots(ax, 2, 6, figsize=(22, 6), sharex=True)
    rows = [r for r in result["inputs"] if r["missing_reason"] is None]
    runs = sorted({r.get("run", 0) for r in rows}) or [0]
    w_all = np.array(sorted({r["omega_rad_s"] for r in rows}))
    for j, axis in enumerate(AXIS_INPUTS):
        for i, run in enumerate(runs):
            pts = [r for r in rows if r.get("run", 0) == run and (r[f"{axis}_amp"] or 0) > 0]  # at rest: not drawn
            w = [r["omega_rad_s"] for r in pts]
            label = f"run {run}" if len(runs) > 1 else "tailored"
            axes[0, j].loglog(
                w, [r[f"{axis}_amp"] for r in pts], "o", mfc="none", ms=4, color=f"C{i % 10}", label=label
            )
            axes[1, j].semilogx(
                w, [r[f"{axis}_phase_deg"] for r in pts], "o", mfc="none", ms=4, color=f"C{i % 10}", label=label
            )
        if w_all.size:
            axes[0, j].loglog(w_all, imu_limits[axis](w_all), "r:", label="IMU check limit")
        _label_spectrum(axes, j, axis, INPUT_UNITS[axis], "phase relative to the reference axis [deg]")
    _mark_omct_frequencies(axes.ravel(), frequencies)
    return axes


def draw_delay(curves, delay_s, frequencies=OMCT_FREQUENCIES, ax=None):
    """Measured phase lag against frequency beside a pure delay's -omega tau (deg).

    Parameters
    ----------
    curves : dict
        ``{label: (omega, lag_deg)}``: a measurement's phase minus the same system's without the delay.
    delay_s : float
    """
    fig, ax = _subplots(ax, figsize=(6.4, 4))
    omega = np.geomspace(min(frequencies), max(frequencies), 200)
    ax.plot(omega, -np.degrees(omega * delay_s), "k-", lw=1, label=f"-omega tau, tau = {delay_s:g} s")
    for (label, (w, lag)), marker in zip(curves.items(), "osD^v"):
        ax.plot(w, lag, marker, mfc="none", ms=6, label=label)
    ax.set_xscale("log")
    ax.set_xlabel("frequency [rad/s]")
    ax.set_ylabel("phase lag [deg]")
    ax.grid(True, which="both", alpha=0.3)
    _mark_omct_frequencies([ax], frequencies)
    ax.legend(fontsize=8, loc="lower left")
    return ax


def draw_snr(curves, threshold_db, frequencies=OMCT_FREQUENCIES, ax=None):
    """Signal-to-noise ratio of measured OMCT points against frequency, with the level below which
    the measurement cannot support the OMCT's 1 % / 1 deg.

    Parameters
    ----------
    curves : dict
        ``{label: (omega, snr_db)}``.
    threshold_db : float
    """
    fig, ax = _subplots(ax, figsize=(6.4, 4))
    for (label, (w, snr)), style in zip(curves.items(), ("C0o-", "C1s-", "C3D-", "C2^-")):
        ax.plot(w, snr, style, mfc="none", ms=5, label=label)
    ax.axhline(threshold_db, color="k", ls="--", lw=1, label=f"{threshold_db:.0f} dB: 2 sigma = 1 %")
    ax.set_xscale("log")
    ax.set_xlabel("frequency [rad/s]")
    ax.set_ylabel("signal-to-noise [dB]")
    ax.grid(True, which="both", alpha=0.3)
    _mark_omct_frequencies([ax], frequencies)
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    return ax


def draw_direct_frf(curves, original, title, frequencies=OMCT_FREQUENCIES, ax=None):
    """Dense direct FRFs (simulator spectrum over aircraft spectrum) of one axis against the
    original OMCT test (reference Fig. 5-3).

    Parameters
    ----------
    curves : dict
        ``{label: (omega, response)}``, omega (rad/s) and complex response arrays; drawn within the
        OMCT band, phases by the branch rule (rotorcue.phase).
    original : list of dict
        The original test's rows (``omega_rad_s``, ``gain``, ``phase_deg``), drawn as markers.
    """
    fig, axes = _bode_axes(1, ax)
    low, high = frequencies[0], frequencies[-1]
    for colour, (label, (omega, response)) in enumerate(curves.items()):
        band = (omega >= low) & (omega <= high)
        w, h = omega[band], response[band]
        phase = response_phase(h)
        axes[0, 0].plot(w, np.abs(h), color=f"C{colour}", lw=0.9, label=label)
        axes[1, 0].plot(w, phase, color=f"C{colour}", lw=0.9)
    rows = sorted(original, key=lambda r: r["omega_rad_s"])
    ow = [r["omega_rad_s"] for r in rows]
    axes[0, 0].plot(ow, [r["gain"] for r in rows], "ko--", mfc="none", ms=5, lw=0.8, label="original OMCT test")
    axes[1, 0].plot(ow, [r["phase_deg"] for r in rows], "ko--", mfc="none", ms=5, lw=0.8)
    axes[0, 0].set_title(title)
    axes[0, 0].set_ylabel("gain [-]")
    axes[1, 0].set_ylabel("phase [deg]")
    handles, labels = axes[0, 0].get_legend_handles_labels()
    axes[1, 0].legend(handles, labels, fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.22), ncol=3)
    _mark_omct_frequencies(axes.ravel(), frequencies)
    return axes


def draw_variants(curves, title, frequencies=OMCT_FREQUENCIES, ax=None):
    """Several curves of one test overlaid on one Bode pair (as the reference overlays them).

    Parameters
    ----------
    curves : dict
        ``{label: rows}``, rows with ``omega_rad_s``, ``gain``, ``phase_deg`` (and ``gain_unit``).
    title : str
    """
    fig, axes = _bode_axes(1, ax)
    for (label, rows), style in zip(curves.items(), ("C0o-", "C1s--", "C2^:", "C3D-.")):
        rows = sorted(rows, key=lambda r: r["omega_rad_s"])
        w = [r["omega_rad_s"] for r in rows]
        axes[0, 0].plot(w, [r["gain"] for r in rows], style, mfc="none", ms=4, label=label)
        axes[1, 0].plot(w, [r["phase_deg"] for r in rows], style, mfc="none", ms=4)
    unit = next((r.get("gain_unit", "-") for rows in curves.values() for r in rows), "-")
    axes[0, 0].set_title(title)
    axes[0, 0].set_ylabel(f"gain [{unit}]")
    axes[1, 0].set_ylabel("phase [deg]")
    handles, labels = axes[0, 0].get_legend_handles_labels()
    columns = len(labels) if len(labels) <= 3 else 2  # four long labels in one row leave the figure
    axes[1, 0].legend(handles, labels, fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.22), ncol=columns)
    _mark_omct_frequencies(axes.ravel(), frequencies)
    return axes
