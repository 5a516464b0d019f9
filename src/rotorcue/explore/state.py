"""What the OMCT explorer shows and recomputes, without a browser (``rotorcue explore``).

:class:`Explorer` holds one washout setting, the OMCT input amplitude, the tests shown and an
optional task trace. Every change goes through :meth:`Explorer.set`, which refuses a value
outside its valid range with the range named (the page shows the message and keeps the old
value), and :meth:`Explorer.views` recomputes everything the page draws, analytically:

* ``bode``: the chosen tests on a 100-point grid and at the 12 OMCT frequencies (linear
  washout with the tilt rate limiter's describing function at the table's amplitudes);
* ``criteria``: the direct tests at 1 rad/s on the Sinacori-Schroeder plane;
* ``stroke``: the predicted actuator stroke used (fraction of the SIMONA operational stroke,
  :func:`rotorcue.omct.optimise.stroke_fraction`) by the OMCT and by the task;
* ``trace``: the task through the washout (aircraft against simulator surge specific force
  and pitch rate, with the vestibular thresholds);
* ``tailored``: the task's tailored OMCT beside the original tests 1, 6, 10.

:meth:`Explorer.time_markers` runs the time domain on request; :meth:`Explorer.save` writes
the setting as a washout file (every value with a source line) under a name it makes safe,
inside the save folder only.
"""

import datetime
import math
import re
from pathlib import Path

import numpy as np

from ..cueing.engine import WashoutEngine
from ..cueing.hexapod import load_geometry
from ..cueing.parameters import STRUCTURES, washout_toml
from ..cueing.vestibular import ANGULAR_RATE_THRESHOLD, SPECIFIC_FORCE_THRESHOLD
from ..errors import RotorcueError, out_of_range
from ..omct.analytic import analytic_curve
from ..omct.criteria import CRITERION_FREQUENCY, DIRECT_TESTS, classify, load_regions
from ..omct.definitions import load_signal_table
from ..omct.optimise import predict, stroke_fraction, task_spectrum
from ..omct.run import analytic_batch, max_amplitude_scale, run_omct
from ..omct.sweep import TAILORED_KINDS, tailored_options
from ..omct.tailored_inputs import present_axes
from ..outputs import atomic_path, transaction
from ..phase import nearest_branch
from ..validation import ANY, Rule
from ..vocabulary import DIRECT_TEST, ROTATIONAL_AXES, WASHOUT_INPUTS

CURVE_POINTS = 100
# Slider ranges (file units): every value inside is valid for the washout (gains >= 0, break
# frequencies and damping > 0); the fields refuse anything outside with this range named.
RANGES = {
    "gain": (0.0, 1.5, "-"),
    "omega_n": (0.01, 10.0, "rad/s"),
    "zeta": (0.1, 3.0, "-"),
    "omega_b": (0.0, 5.0, "rad/s"),
    "omega_lp": (0.05, 10.0, "rad/s"),
    "zeta_lp": (0.1, 3.0, "-"),
    "rate_limit": (0.1, 30.0, "deg/s"),
}
_SAFE = re.compile(r"[^A-Za-z0-9_-]+")


def safe_name(text, default="explorer"):
    """A file stem from anything typed: letters, digits, ``_`` and ``-`` only, at most 64 characters
    (so no separator, no ``..``, no absolute path can reach the file system)."""
    stem = _SAFE.sub("_", str(text)).strip("_-")[:64]
    return stem or default


class Explorer:
    """One washout setting and its analytic views.

    Parameters
    ----------
    washout : WashoutParameters
        The starting setting (``reset`` returns to it).
    trace : dict of ndarray, optional
        A task trace (``t`` and washout inputs).
    task : str, optional
        The task's name, for the saved file's provenance.
    save_dir : str or path-like
        Where :meth:`save` writes.
    source : str
        Where the starting setting came from (the saved file's source lines).
    """

    def __init__(self, washout, trace=None, task=None, save_dir=".", source="the packaged washout"):
        self.initial, self.washout = washout, washout
        self.trace, self.task, self.source = trace, task, source
        self.save_dir = Path(save_dir)
        self.table, self.geometry, self.regions = load_signal_table(), load_geometry(), load_regions()
        self.amplitude_scale, self.tests = 1.0, [1, 6, 10]
        self._spectrum = task_spectrum(trace, washout.gravity) if trace is not None else None
        self._tailored = tailored_options(trace, washout.gravity, "spline", "analytic") if trace is not None else None
        self._direct_tests = (
            [DIRECT_TEST[a] for a in present_axes(trace, washout.gravity)] if trace is not None else None
        )

    # ----------------------------------------------------------------- settings
    def settings(self):
        """Every setting the page shows.

        Returns
        -------
        list of dict
            ``key, value, low, high, unit`` in file units (rate limit deg/s).
        """
        rows = []
        for axis, entries in self.washout.as_table().items():
            if not isinstance(entries, dict):
                continue
            for name, value in entries.items():
                if name in RANGES:
                    low, high, unit = RANGES[name]
                    rows.append(
                        {"key": f"{axis}.{name}", "value": float(value), "low": low, "high": high, "unit": unit}
                    )
        return rows

    def set(self, key, value):
        """Change one setting, the structure (``"structure"``), the amplitude scale
        (``"amplitude_scale"``) or the tests shown (``"tests"``, a list of 1-10).

        Parameters
        ----------
        key : str
        value : float, str or list

        Returns
        -------
        Explorer
            Itself.

        Raises
        ------
        RotorcueError
            The value is of the wrong type or outside its range (named in the message).
        """
        if key == "structure":
            if value not in STRUCTURES:
                raise out_of_range("structure", value, " | ".join(STRUCTURES))
            self.washout = self.washout.with_overrides({"structure": value})
        elif key == "tests":
            tests = list(value) if isinstance(value, (list, tuple)) else None
            if not tests or any(t not in self.table.tests for t in tests) or len(set(tests)) != len(tests):
                raise out_of_range("tests", value, "distinct OMCT test numbers 1-10, at least one")
            self.tests = sorted(tests)
        elif key == "amplitude_scale":
            number = _number(key, value)
            limit = max_amplitude_scale(self.washout, self.table, {t.input for t in self.table.tests.values()})
            limit = min(limit, 3.0)
            if not 0.05 <= number <= limit:
                raise out_of_range(key, value, f"0.05 <= scale <= {limit:.3g}")
            self.amplitude_scale = number
        else:
            spec = next((s for s in self.settings() if s["key"] == key), None)
            if spec is None:
                raise out_of_range("setting", key, ", ".join(s["key"] for s in self.settings()))
            number = Rule(spec["low"], spec["high"], unit=spec["unit"]).check(key, _number(key, value))
            self.washout = self.washout.with_overrides({key: number})
        return self

    def reset(self):
        """Return to the starting setting, amplitude and tests.

        Returns
        -------
        Explorer
        """
        self.washout, self.amplitude_scale, self.tests = self.initial, 1.0, [1, 6, 10]
        return self

    # ----------------------------------------------------------------- views
    def bode(self):
        """``{test: {"omega", "gain", "phase_deg", "points_omega", "points_gain", "points_phase_deg"}}``."""
        table = self.table
        grid = np.logspace(np.log10(table.frequencies[0]), np.log10(table.frequencies[-1]), CURVE_POINTS)
        batch = analytic_batch([self.washout], tests=self.tests, table=table, amplitude_scale=self.amplitude_scale)
        result = {}
        for j, number in enumerate(batch["tests"]):
            test = table.tests[number]
            curve = analytic_curve(
                self.washout, test, grid, table.amplitude_curve(test.input, grid, self.amplitude_scale)
            )
            points_phase = batch["phase_deg"][0, j]
            # The line on the branch of its own 12 points at every frequency (rotorcue.phase, rule
            # 3: nearest its partner, the points' phase interpolated in log frequency). The points
            # are continuous along the linear curve; the rate-limited line can wrap the other way
            # through test 6's dip, which drew it 360 deg from its points after the dip when it
            # was unwrapped on its own and matched at the lowest frequency only.
            partner = np.interp(np.log(grid), np.log(table.frequencies), points_phase)
            phase = nearest_branch(np.degrees(np.angle(curve)), partner)
            result[number] = {
                "omega": grid,
                "gain": np.abs(curve),
                "phase_deg": phase,
                "points_omega": table.frequencies,
                "points_gain": batch["gain"][0, j],
                "points_phase_deg": points_phase,
                "name": test.name,
            }
        return result

    def criteria(self):
        """The direct tests at 1 rad/s: ``test, kind, gain, phase_deg, fidelity``."""
        batch = analytic_batch(
            [self.washout], tests=list(DIRECT_TESTS), table=self.table, amplitude_scale=self.amplitude_scale
        )
        k = int(np.argmin(np.abs(batch["omega_rad_s"] - CRITERION_FREQUENCY)))
        rows = []
        for j, number in enumerate(batch["tests"]):
            kind = "rotational" if self.table.tests[number].input in ROTATIONAL_AXES else "translational"
            gain, phase = float(batch["gain"][0, j, k]), float(batch["phase_deg"][0, j, k])
            rows.append(
                {
                    "test": number,
                    "kind": kind,
                    "gain": gain,
                    "phase_deg": phase,
                    "fidelity": classify(gain, phase, self.regions[kind]),
                }
            )
        return rows

    def stroke(self):
        """Predicted stroke used (fraction of the operational stroke) by the OMCT tests shown and
        by the task; ``exceeded`` where a fraction passes 1."""
        batch = analytic_batch(
            [self.washout],
            tests=self.tests,
            table=self.table,
            amplitude_scale=self.amplitude_scale,
            geometry=self.geometry,
        )
        omct = float(np.max(stroke_fraction(self.geometry, batch["actuator_min_m"], batch["actuator_max_m"])))
        task = None
        if self._spectrum is not None:
            task = float(predict([self.washout], self._spectrum, self.geometry).stroke_used[0])
        return {"omct": omct, "task": task, "exceeded": bool(omct > 1 or (task is not None and task > 1))}

    def through_washout(self):
        """The task through the washout (nonlinear engine): ``t``, aircraft and simulator surge
        specific force (m/s^2) and pitch rate (rad/s), with the thresholds; None without a task."""
        if self.trace is None:
            return None
        t = np.asarray(self.trace["t"], dtype=float)
        dt = float(t[1] - t[0])
        inputs = {k: np.asarray(v, dtype=float) for k, v in self.trace.items() if k in WASHOUT_INPUTS}
        out = WashoutEngine(self.washout, dt).run(inputs)
        aircraft_q = np.cumsum(inputs.get("pitch_acceleration", np.zeros_like(t))) * dt
        return {
            "t": t,
            "aircraft_fx": inputs.get("specific_force_x", np.zeros_like(t)),
            "simulator_fx": out["simulator_specific_force_x"],
            "aircraft_q": aircraft_q,
            "simulator_q": np.gradient(out["simulator_pitch"], dt),
            "specific_force_threshold": SPECIFIC_FORCE_THRESHOLD,
            "rate_threshold": ANGULAR_RATE_THRESHOLD[1],
        }

    def tailored(self):
        """The task's tailored OMCT (analytic; each moving axis' direct response) and the original
        direct tests of those axes (1, 6, 10 for a longitudinal task) at the same frequencies:
        ``{"tailored": rows, "original": rows}``; None without a task."""
        if self._tailored is None:
            return None
        options = dict(self._tailored)
        rows = TAILORED_KINDS[options.pop("kind")](self.washout, table=self.table, geometry=self.geometry, **options)
        original = run_omct(
            self.washout, tests=self._direct_tests, method="analytic", table=self.table, geometry=self.geometry
        )
        return {"tailored": [r for r in rows if r.get("test") is None], "original": original}

    def views(self):
        """Everything the page draws, recomputed for the current setting.

        Returns
        -------
        dict
            ``bode``, ``criteria``, ``stroke``, ``trace``, ``tailored`` (see the module docstring).
        """
        return {
            "bode": self.bode(),
            "criteria": self.criteria(),
            "stroke": self.stroke(),
            "trace": self.through_washout(),
            "tailored": self.tailored(),
        }

    def time_markers(self, progress=None):
        """The chosen tests in the time domain (slow: seconds per test).

        Parameters
        ----------
        progress : callable, optional
            Called with (done, total) frequencies.

        Returns
        -------
        list of dict
            :func:`rotorcue.omct.run.run_omct` rows (method ``time``).
        """
        return run_omct(
            self.washout,
            tests=self.tests,
            method="time",
            amplitude_scale=self.amplitude_scale,
            table=self.table,
            geometry=self.geometry,
            progress=progress,
        )

    def save(self, name):
        """Write the setting as a washout file in the save folder.

        Parameters
        ----------
        name : str
            Anything typed; made safe by :func:`safe_name`, ``.toml`` added, never overwriting
            (``-2``, ``-3``... appended).

        Returns
        -------
        pathlib.Path
        """
        stem = safe_name(name)
        path = self.save_dir / f"{stem}.toml"
        count = 2
        while path.exists():
            path, count = self.save_dir / f"{stem}-{count}.toml", count + 1
        date = datetime.date.today().isoformat()
        changed = {
            s["key"]
            for s in self.settings()
            if not math.isclose(self.washout.value(s["key"]), self.initial.value(s["key"]))
        }
        line = f"rotorcue explore {date}: set in the OMCT explorer" + (f" for the {self.task}" if self.task else "")
        text = washout_toml(
            self.washout,
            {k: line for k in changed | ({"structure"} if self.washout.structure != self.initial.structure else set())},
            f"unchanged from {self.source}",
            f"Washout settings saved from the rotorcue OMCT explorer on {date}.",
        )
        with transaction(join=False), atomic_path(path) as temporary:  # in place now, not when the server stops
            temporary.write_text(text)
        return path


def _number(key, value):
    """A typed field's text (or a number) as a number, checked by the one rule (finite, not a bool)."""
    if isinstance(value, str):
        try:
            value = float(value)
        except ValueError:
            raise out_of_range(key, value, "a number") from None
    return ANY.check(key, value)


__all__ = ["Explorer", "safe_name", "RANGES", "RotorcueError"]
