"""One way to fly a task with any model: :func:`fly` returns a :class:`Trace` whose summary has
the same keys for every model.

A model's controller and integrator are its *flight* (:func:`flight_of`): the 3-DOF Lynx's
cascaded controller along the reference's trajectories (:mod:`.tasks`), the 6-DOF Lynx's along
its courses (:mod:`.sixdof_tasks`). :func:`flight_of` is a generic function over the
:class:`~rotorcue.heli.helicopter.Helicopter` classes, so the rest of the package never asks
which kind of model it has: it asks the flight which tasks it flies and flies them.

Summary keys (:data:`SUMMARY_KEYS`, every model): ``task``, ``model`` (its name), ``duration_s``,
``turbulence``, ``seed`` (None in still air), ``max_speed_m_s``, ``controls_range_deg`` (each
control's least and greatest value, deg), ``controls_saturated_fraction`` (the fraction of
samples with a control at its limit; None for a controller without limits), ``ads33`` (the
score), and ``simulator`` once cued (:func:`rotorcue.pipeline.fly_and_cue`).
"""

from __future__ import annotations

import os
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from pathlib import Path
from types import MappingProxyType

import numpy as np

from ..errors import out_of_range
from ..heli.helicopter import Helicopter
from . import TASKS
from .courses import load_course, load_longitudinal_course

SUMMARY_KEYS = (
    "task",
    "model",
    "duration_s",
    "turbulence",
    "seed",
    "max_speed_m_s",
    "controls_range_deg",
    "controls_saturated_fraction",
    "ads33",
)
MAX_SEED = 2**32 - 1  # numpy's SeedSequence takes any non-negative int; the CLI's range


class Trace(dict):
    """A flown (or recorded) task: ``{column: ndarray}`` (SI units) with its ``summary``.

    Attributes
    ----------
    summary : dict
        :data:`SUMMARY_KEYS` (and ``simulator`` once cued); empty for a recorded trace.
    """

    def __init__(self, columns: Mapping[str, np.ndarray] = MappingProxyType({}), summary: dict | None = None) -> None:
        super().__init__(columns)
        self.summary = dict(summary or {})

    @property
    def task(self) -> str | None:
        """The task flown (None for a recorded trace)."""
        return self.summary.get("task")

    def to_csv(self, path: str | os.PathLike) -> Path:
        """Write the trace's sample columns as CSV (whole or absent).

        Parameters
        ----------
        path : str or path-like

        Returns
        -------
        pathlib.Path
        """
        from ..traces import write_trace

        return write_trace(path, {k: v for k, v in self.items() if np.ndim(v) == 1 and len(v) == len(self["t"])})


@dataclass(frozen=True)
class Flight:
    """How one kind of model flies: the tasks it flies, ``run(model, task, seed, turbulence)
    -> (summary, columns)`` (summary without ``model``, which :func:`fly` adds), the name of
    the :mod:`rotorcue.plots` ``draw_*`` that draws its cued trace, and ``course(task)``, the
    :class:`~rotorcue.mte.courses.Course` each task follows. Both flights are a controller on the
    one engine (:mod:`rotorcue.mte.engine`)."""

    tasks: tuple[str, ...]
    run: Callable[..., tuple[dict, dict]]
    plot: str
    course: Callable[[str], object]


def flight_of(model: object) -> Flight:
    """The :class:`Flight` that flies a model (its ``flight`` names it)."""
    if not isinstance(model, Helicopter):
        raise out_of_range(
            "model",
            type(model).__name__,
            "a helicopter model: rc.helicopter('lynx'), rc.helicopter('lynx-6dof') or rc.helicopter(FILE)",
        )
    return FLIGHTS[model.flight]


def _fly_longitudinal(model, task, seed, turbulence):
    from .scoring import score_hover, score_takeoff_abort
    from .tasks import fly_task, load_mte_settings

    settings = load_mte_settings()
    columns = fly_task(model, task, seed=seed, turbulence=turbulence, settings=settings)
    score = score_takeoff_abort(columns, settings) if task == "takeoff-abort" else score_hover(columns, settings)
    used = bool(np.any(columns["gust_u"]) or np.any(columns["gust_w"]))
    summary = {
        "task": task,
        "duration_s": float(columns["t"][-1]),
        "turbulence": used,
        "seed": seed if used else None,
        "max_speed_m_s": float(np.max(columns["ground_speed"])),
        "controls_range_deg": _ranges(columns, model.controls),
        "controls_saturated_fraction": float(np.mean(columns["saturated"])),
        "ads33": score,
    }
    return summary, columns


def _fly_sixdof(model, task, seed, turbulence):
    from .sixdof_tasks import fly_sixdof

    summary, columns = fly_sixdof(model, task, seed=seed, turbulence=turbulence)
    summary["controls_range_deg"] = _ranges(columns, model.controls)
    summary["controls_saturated_fraction"] = None  # the 6-DOF controller has no control limits
    return summary, columns


def _ranges(columns, controls):
    return {c: [float(np.degrees(columns[c].min())), float(np.degrees(columns[c].max()))] for c in controls}


#: The flights, by the name a model's ``flight`` gives: the 3-DOF cascaded controller along the
#: reference's courses (``models/mte.toml``), the 6-DOF controller along its courses.
FLIGHTS = {
    "longitudinal": Flight(TASKS[:2], _fly_longitudinal, "draw_mte", load_longitudinal_course),
    "sixdof": Flight(TASKS, _fly_sixdof, "draw_mte_sixdof", load_course),
}


def all_tasks() -> tuple[str, ...]:
    """Every task some model flies (in :data:`~rotorcue.mte.TASKS` order)."""
    return TASKS


def check_task(model: Helicopter, task: str, argument: str = "task") -> str:
    """Refuse a task the model does not fly, naming the argument, its valid values and the fix."""
    tasks = flight_of(model).tasks
    if task not in tasks:
        others = [t for t in all_tasks() if t not in tasks]
        fix = f" ({', '.join(others)}: the 6-DOF model, --model lynx-6dof)" if task in others else ""
        raise out_of_range(argument, task, f"{' | '.join(tasks)} for {model.label}{fix}")
    return task


def check_seed(seed: object, argument: str = "seed") -> int:
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or not 0 <= seed <= MAX_SEED:
        raise out_of_range(argument, seed, f"an integer 0 <= {argument} <= {MAX_SEED}")
    return int(seed)


def fly(model: Helicopter, task: str, seed: int = 0, turbulence: bool | None = None) -> Trace:
    """Fly and score a task with any model (not cued: :func:`rotorcue.pipeline.fly_and_cue`).

    Parameters
    ----------
    model : Helicopter
    task : str
        One of the model's tasks (``flight_of(model).tasks``).
    seed : int
        Turbulence seed, 0 <= seed < 2^32.
    turbulence : bool, optional
        Default: on for the hover, off for the other tasks.

    Returns
    -------
    Trace
        With :data:`SUMMARY_KEYS` in its summary.
    """
    flight = flight_of(model)
    check_task(model, task)
    seed = check_seed(seed)
    if turbulence is not None and not isinstance(turbulence, (bool, np.bool_)):
        raise out_of_range("turbulence", turbulence, "True | False | None (None: on for the hover only)")
    summary, columns = flight.run(model, task, seed, None if turbulence is None else bool(turbulence))
    summary["model"] = model.name
    return Trace(columns, {key: summary[key] for key in SUMMARY_KEYS})
