"""The one helicopter interface: what every model (the reference's 3-DOF Lynx, the 6-DOF Lynx,
a model file of either) offers the rest of the package.

Everything above the model package (tasks, cueing, the OMCT, the command line, the reports)
talks to a model through :class:`Helicopter` alone. The number of degrees of freedom is a
property of the model (``states``, ``controls``, ``axes``), never a module name or a kind check.

* named ``states``, ``controls`` and ``axes`` (the washout axes its motion moves, in
  :data:`rotorcue.vocabulary.AXES` order);
* ``trim(speed, climb_rate=0, sideslip=0)`` returning a :class:`Trim`;
* ``linearise(trim)`` returning a named ``control.StateSpace``;
* ``dynamics``: the CasADi function ``(x, controls) -> (x_dot, outputs)`` flight integrates;
* ``derivative_report(speed, compare_padfield)`` and ``format_derivatives(report)`` for the
  ``derivatives`` command; ``figures`` for ``plot``.

:func:`helicopter` is the one factory: a packaged name (:data:`PACKAGED`) or a model file.
"""

from __future__ import annotations

import os
from abc import ABC, abstractmethod

import numpy as np

from ..errors import RotorcueError, out_of_range

#: Packaged models: name -> (file in ``models/``, description).
PACKAGED = {
    "lynx": ("lynx.toml", "the reference's 3-DOF longitudinal Lynx"),
    "lynx-6dof": ("lynx_6dof.toml", "the 6-DOF Lynx at Helisim's level"),
    "bo105": ("bo105.toml", "the 6-DOF Bo105, from Padfield's data alone"),
}


class Trim(ABC):
    """A trimmed flight condition of one model: ``speed_m_s``, ``state`` and ``controls`` (in
    the model's ``states`` and ``controls`` order, SI and rad), ``as_dict()`` for tables and JSON."""

    speed_m_s: float
    state: np.ndarray
    controls: np.ndarray

    @abstractmethod
    def as_dict(self) -> dict:
        """Plain-float dict for JSON and tables."""


class Helicopter(ABC):
    """A helicopter model (see the module docstring for what every model offers)."""

    #: The model's name (``"lynx"``, ``"lynx-6dof"`` or the file it was read from).
    name: str
    #: A label for tables and figures, e.g. "3-DOF Lynx".
    label: str
    states: tuple[str, ...]
    controls: tuple[str, ...]
    #: Names of the outputs ``dynamics`` returns beside x_dot.
    outputs: tuple
    #: Which flight (controller and course engine) flies this model: a key of
    #: :data:`rotorcue.mte.flight.FLIGHTS`.
    flight: str
    #: Washout axes the model's motion moves (:data:`rotorcue.vocabulary.AXES` order).
    axes: tuple
    #: The ``plot`` figures this model draws: figure name -> the :mod:`rotorcue.plots` ``draw_*``
    #: that draws it from :meth:`figure_reports`.
    figures: dict

    @abstractmethod
    def with_values(self, **changes):
        """The same model with some parameters changed (the file's names, SI units)."""

    @abstractmethod
    def trim(self, speed, climb_rate=0.0, sideslip=0.0, **options):
        """Straight flight at ``speed`` (m/s), climbing at ``climb_rate`` (m/s, up positive),
        ``sideslip`` (rad, velocity to the right of the heading). Returns a :class:`Trim`."""

    @abstractmethod
    def linearise(self, point):
        """Exact linear model at a trim of this model, a named ``control.StateSpace``."""

    @abstractmethod
    def derivative_report(self, speed, compare_padfield=False):
        """Trim, derivatives, eigenvalues and named modes at one speed (dict, JSON-ready)."""

    @abstractmethod
    def format_derivatives(self, report):
        """The ``derivatives`` command's text of one :meth:`derivative_report`."""

    @abstractmethod
    def figure_reports(self, figure):
        """The data the ``plot`` figure ``figure`` (a key of :attr:`figures`) draws."""

    def check_trim(self, point: object) -> None:
        """Refuse a trim of another model (by its type and state size) with the argument named."""
        if not isinstance(point, Trim) or len(point.state) != len(self.states):
            raise out_of_range(
                "point",
                type(point).__name__,
                f"a trim of this model ({self.label}): model.trim(speed) or rc.trim(model, speed)",
            )

    def refit(self, speed_kt=None):
        """Rerun the fit of the values the model file says are fitted, against the model's
        comparison data: ``[{parameter, file, fitted, derivative, target}]``. A model with nothing
        fitted says so."""
        raise RotorcueError(f"{self.label} has no fitted values (every value of its file is from data)")

    def check_figure(self, figure: str) -> None:
        if figure not in self.figures:
            raise out_of_range("figure", figure, f"{' | '.join(self.figures)} for {self.label} (--model {self.name})")


def helicopter(name: str | os.PathLike | None = "lynx", hub_stiffness: bool = False) -> Helicopter:
    """The model named by a packaged name (:data:`PACKAGED`) or a model file.

    A model file is the 6-DOF kind when it has the 6-DOF model's keys (``roll_inertia``), else
    the 3-DOF kind.

    Parameters
    ----------
    name : str or path-like
    hub_stiffness : bool
        The 3-DOF model's hingeless-hub moment (off, as the reference); the 6-DOF model always
        has its hub spring and refuses it.

    Returns
    -------
    Helicopter
    """
    from pathlib import Path

    from ..config import load_toml

    if name is None:
        name = "lynx"
    if isinstance(name, bool) or not isinstance(name, (str, Path)) or not str(name).strip():
        raise out_of_range("model", name, f"{' | '.join(PACKAGED)} or a model file")
    if not isinstance(hub_stiffness, bool):
        raise out_of_range("hub_stiffness", hub_stiffness, "True | False")
    key = str(name)
    path = None if key in PACKAGED else Path(key)
    if path is not None and not path.is_file():
        raise RotorcueError(f"model = {key!r}: file not found; valid: {' | '.join(PACKAGED)} or an existing model file")
    if path is None:
        from ..config import default_path

        packaged = default_path(PACKAGED[key][0])
    sixdof = "roll_inertia" in load_toml(path if path is not None else packaged)
    if sixdof:
        if hub_stiffness:
            raise RotorcueError(
                "hub_stiffness = True is the 3-DOF model's option; the 6-DOF model always has its "
                "hub spring (valid: False)"
            )
        from .sixdof import build_sixdof

        return build_sixdof(path if path is not None else packaged, name=key)
    from .model import HelicopterModel
    from .parameters import load_parameters

    return HelicopterModel(load_parameters(path), hub_stiffness=hub_stiffness, name=key)
