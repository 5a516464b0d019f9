"""CasADi functions generated from the symbolic equations: inflow solve and dynamics.

The inflow lambda_i is the root of C_T(blade element) - C_T(Glauert); CasADi's
Newton rootfinder solves it, and differentiates through it by the implicit function
theorem, so linearisation is exact (no finite perturbations).
"""

import math
from dataclasses import dataclass, field
from functools import cached_property

import casadi as ca
import numpy as np

from ..errors import RotorcueError, out_of_range
from ..vocabulary import LONGITUDINAL_AXES
from .equations import OUTPUTS, PARAMETERS, STATES, longitudinal_equations
from .helicopter import Helicopter
from .symbolic import to_casadi

INFLOW_TOLERANCE = 1e-13  # on C_T residual; C_T is O(5e-3), so ~1e-10 relative


def _parameter_values(params, hub_stiffness):
    values = {
        "mass": params.mass,
        "pitch_inertia": params.pitch_inertia,
        "rotor_radius": params.rotor_radius,
        "rotor_speed": params.rotor_speed,
        "solidity": params.solidity,
        "lift_curve_slope": params.lift_curve_slope,
        "lock_number": params.lock_number,
        "hub_height": params.hub_height,
        "hub_stiffness": params.hub_stiffness,
        "blade_count": params.blade_count,
        "drag_coefficient": params.drag_coefficient,
        "drag_area": params.drag_area,
        "air_density": params.air_density,
        "gravity": params.gravity,
        "hub_stiffness_on": 1.0 if hub_stiffness else 0.0,
    }
    return [float(values[name]) for name in PARAMETERS]


#: The model's controls: Padfield's collective and longitudinal cyclic. theta1s is positive aft
#: (nose-up moment); the reference's equations use theta1c = -theta1s, positive forward.
CONTROLS = ("theta0", "theta1s")


def _format_point(x, controls):
    parts = [f"{n}={float(v):.6g}" for n, v in zip(STATES + CONTROLS, list(x) + list(controls))]
    return ", ".join(parts)


@dataclass(frozen=True)
class HelicopterModel(Helicopter):
    """The nonlinear 3-DOF model for one parameter set (a :class:`~.helicopter.Helicopter`).

    Parameters
    ----------
    params : HelicopterParameters
    hub_stiffness : bool
        Add the hingeless-hub moment -(N_b/2) K_beta (theta1c - a1) (off by default,
        as the reference's spring-less hinge).
    inflow_iterations : int
        Newton iteration limit for the inflow; not converging within it is an error.
    name : str
        ``"lynx"`` or the file the parameters came from (not part of equality).
    """

    params: object
    hub_stiffness: bool = False
    inflow_iterations: int = 60
    name: str = field(default="lynx", compare=False)

    states = STATES
    controls = CONTROLS
    outputs = OUTPUTS
    flight = "longitudinal"
    axes = LONGITUDINAL_AXES
    figures = {"trim": "draw_trim", "eigenvalues": "draw_eigenvalues", "phugoid": "draw_cyclic_block"}

    @property
    def label(self):
        return "3-DOF Lynx" if self.name == "lynx" else f"3-DOF model {self.name}"

    def with_values(self, **changes):
        """The same model with some parameters changed (``HelicopterParameters`` names)."""
        return HelicopterModel(
            self.params.with_values(**changes), self.hub_stiffness, self.inflow_iterations, self.name
        )

    def trim(self, speed, climb_rate=0.0, sideslip=0.0, method="numeric"):
        """Level trim (:func:`rotorcue.heli.trim.trim`, ``method`` "numeric" or "analytic"); the
        longitudinal model flies level without sideslip, so ``climb_rate`` and ``sideslip`` are 0."""
        from .trim import trim

        for argument, value in (("climb_rate", climb_rate), ("sideslip", sideslip)):
            if value != 0:
                raise out_of_range(
                    argument,
                    value,
                    f"0 for {self.label}, which trims in level flight (the 6-DOF "
                    "model, --model lynx-6dof, climbs and sideslips)",
                )
        return trim(self, speed, method)

    def linearise(self, point):
        """:func:`rotorcue.heli.linearise.linearise` at a trim of this model."""
        from .linearise import linearise

        self.check_trim(point)
        return linearise(self, point)

    def derivative_report(self, speed, compare_padfield=False, method="numeric"):
        """:func:`rotorcue.heli.analysis.derivative_report` (hub variants beside Padfield's)."""
        from .analysis import derivative_report

        return derivative_report(self, speed, method, compare_padfield)

    def format_derivatives(self, report):
        from ..tables import format_derivative_report

        return format_derivative_report(report)

    def figure_reports(self, figure):
        """``trim``: analytic and numeric trims to mu = 0.3 (reference Fig. 3-7); ``eigenvalues``:
        reports 0-60 m/s; ``phugoid``: the hover's response to a cyclic block."""
        import numpy as np

        from .simulate import cyclic_block_response
        from .trim import analytic_trim, numeric_trim

        self.check_figure(figure)
        if figure == "trim":
            speeds = np.linspace(0, 0.3 * self.params.tip_speed, 16)
            return [analytic_trim(self, s) for s in speeds], [numeric_trim(self, s) for s in speeds]
        if figure == "eigenvalues":
            return ([self.derivative_report(s) for s in np.linspace(0, 60, 13)],)
        point = numeric_trim(self, 0.0)
        return (cyclic_block_response(self, point, self.linearise(point)),)

    @cached_property
    def _symbolic(self):
        eqs = longitudinal_equations()
        sym = eqs["symbols"]
        x, u = ca.SX.sym("x", 4), ca.SX.sym("u", 2)
        lam, gust = ca.SX.sym("lambda_i"), ca.SX.sym("gust", 2)
        theta0, theta1c = sym["controls"]  # the reference's symbols; the model's control is theta1s = -theta1c
        leaves = {
            **dict(zip(sym["states"], ca.vertsplit(x))),
            theta0: u[0],
            theta1c: -u[1],
            sym["lambda_i"]: lam,
            **dict(zip(sym["gusts"], ca.vertsplit(gust))),
            **dict(zip(sym["parameters"], _parameter_values(self.params, self.hub_stiffness))),
        }
        cache = {}
        exprs = [
            to_casadi(e, leaves, cache) for e in [eqs["inflow_residual"], *eqs["state_derivative"], *eqs["outputs"]]
        ]
        residual, derivative, outputs = exprs[0], ca.vertcat(*exprs[1:5]), ca.vertcat(*exprs[5:])
        return x, u, lam, gust, residual, derivative, outputs

    @property
    def hover_inflow_guess(self):
        """Momentum-theory hover inflow sqrt(C_T/2) at weight = thrust (Newton's start)."""
        p = self.params
        ct = p.mass * p.gravity / (p.air_density * p.tip_speed**2 * p.disk_area)
        return math.sqrt(ct / 2)

    @cached_property
    def inflow_solver(self):
        """CasADi rootfinder: (lambda_i guess, [x; controls; gust]) -> lambda_i."""
        x, u, lam, gust, residual, _, _ = self._symbolic
        residual_fn = ca.Function("inflow_residual", [lam, ca.vertcat(x, u, gust)], [residual])
        return ca.rootfinder(
            "inflow",
            "newton",
            residual_fn,
            {"abstol": INFLOW_TOLERANCE, "max_iter": self.inflow_iterations, "error_on_fail": True},
        )

    @cached_property
    def gusty_dynamics(self):
        """CasADi function (x, controls, gust) -> (x_dot, outputs), inflow solved inside.

        ``gust = (gust_u, gust_w)``: wind along body x and z (m/s), see
        :mod:`rotorcue.heli.equations`.
        """
        x, u, lam, gust, _, derivative, outputs = self._symbolic
        with_inflow = ca.Function("with_inflow", [x, u, lam, gust], [derivative, outputs])
        xm, um, gm = ca.MX.sym("x", 4), ca.MX.sym("controls", 2), ca.MX.sym("gust", 2)
        lam_m = self.inflow_solver(self.hover_inflow_guess, ca.vertcat(xm, um, gm))
        der_m, out_m = with_inflow(xm, um, lam_m, gm)
        return ca.Function(
            "longitudinal_dynamics_gust", [xm, um, gm], [der_m, out_m], ["x", "controls", "gust"], ["x_dot", "outputs"]
        )

    @cached_property
    def dynamics(self):
        """CasADi function (x, controls) -> (x_dot, outputs) in still air.

        ``x = (u, w, theta, q)``, ``controls = (theta0, theta1s)`` (:data:`CONTROLS`); outputs are
        :data:`rotorcue.heli.equations.OUTPUTS` in order.
        """
        xm, um = ca.MX.sym("x", 4), ca.MX.sym("controls", 2)
        der_m, out_m = self.gusty_dynamics(xm, um, ca.DM.zeros(2))
        return ca.Function("longitudinal_dynamics", [xm, um], [der_m, out_m], ["x", "controls"], ["x_dot", "outputs"])

    def evaluate(self, x, controls):
        """Evaluate the model numerically.

        Parameters
        ----------
        x : array_like, shape (4,)
            State (u [m/s], w [m/s], theta [rad], q [rad/s]).
        controls : array_like, shape (2,)
            (theta0 [rad], theta1s [rad], Padfield's longitudinal cyclic).

        Returns
        -------
        x_dot : ndarray, shape (4,)
        outputs : dict
            Named outputs (thrust [N], a1 [rad], lambda_i, mu, lambda_c, drag [N],
            specific_force_x/z [m/s^2], pitch_acceleration [rad/s^2]).

        Raises
        ------
        RotorcueError
            If the inflow Newton iteration does not converge, naming the point.
        """
        x = np.asarray(x, dtype=float)
        controls = np.asarray(controls, dtype=float)
        if not (np.all(np.isfinite(x)) and np.all(np.isfinite(controls))):
            raise RotorcueError(f"non-finite state or control: {_format_point(x, controls)}")
        try:
            x_dot, outputs = self.dynamics(x, controls)
        except RuntimeError as exc:
            raise RotorcueError(
                f"inflow (blade element = Glauert) did not converge at {_format_point(x, controls)}"
            ) from exc
        return np.asarray(x_dot).ravel(), dict(zip(OUTPUTS, np.asarray(outputs).ravel()))
