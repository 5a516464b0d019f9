"""The six-degree-of-freedom Lynx: parameters, CasADi functions, trim, exact linearisation.

Generated from :func:`rotorcue.heli.sixdof_equations.sixdof_equations`. The rotor's internal
unknowns (uniform inflow, three flapping harmonics, tail-rotor inflow) are solved by CasADi's
Newton rootfinder inside every evaluation, and differentiated through it by the implicit
function theorem, so the Jacobians are exact.
"""

import math
from dataclasses import dataclass, field
from functools import cached_property, lru_cache

import casadi as ca
import numpy as np

from ..config import load_values
from ..errors import RotorcueError, out_of_range
from ..validation import ANY, POSITIVE, Rule
from ..vocabulary import AXES
from .helicopter import Helicopter, Trim
from .sixdof_equations import (
    CONTROLS,
    GUSTS,
    INFLOW_MODELS,
    OUTPUTS,
    PARAMETERS,
    PITT_PETERS_MASS,
    STATES,
    rotor_unknowns,
    sixdof_equations,
)
from .symbolic import to_casadi

MODEL_FILE = "lynx_6dof.toml"
ROTOR_TOLERANCE = 1e-12
TRIM_TOLERANCE = 1e-9
_POSITIVE = (
    "mass",
    "roll_inertia",
    "pitch_inertia",
    "yaw_inertia",
    "rotor_radius",
    "rotor_speed",
    "blade_chord",
    "blade_count",
    "lift_curve_slope",
    "lock_number",
    "flap_frequency_ratio_squared",
    "tail_rotor_radius",
    "tail_rotor_solidity",
    "tail_rotor_gearing",
    "tail_rotor_lift_curve_slope",
    "air_density",
    "gravity",
)
_OPTIONS = ("tail_on", "spring_on")  # switches for the reduction to the 3-DOF physics (1 = on)


ROTATIONS = {"anticlockwise": 1.0, "clockwise": -1.0}  # seen from above
DESCRIPTION = ("aircraft", "reference_data")  # text keys: the aircraft's name, its comparison data
DEFAULT_INFLOW = "uniform"  # a file without an ``inflow`` key
# Physical ranges, checked at load (rotorcue.validation.Rule): what a helicopter can have.
PHYSICAL = {
    "lock_number": Rule(1.0, 20.0),
    "tail_rotor_lock_number": Rule(0.1, 20.0),
    "lift_curve_slope": Rule(2.0, 7.5, unit="1/rad"),
    "tail_rotor_lift_curve_slope": Rule(2.0, 7.5, unit="1/rad"),
    "tailplane_lift_curve_slope": Rule(0.5, 7.5, unit="1/rad"),
    "fin_lift_curve_slope": Rule(0.5, 7.5, unit="1/rad"),
    "flap_frequency_ratio_squared": Rule(1.0, 2.0),
    "blade_count": Rule(2, 8, integer=True),
    "tail_rotor_solidity": Rule(0.01, 0.4),
    "tail_rotor_gearing": Rule(1.0, 10.0),
    "tail_rotor_delta3": Rule(-1.4, 1.4, unit="rad"),
    "fin_blockage": Rule(0.0, 1.0),
    # A fuselage's Munk-like moment volume is of the order of its own volume, either sign (the
    # Lynx's fitted 17.6 and 19.5 m^3; Padfield's Bo105 pitching slope 22.4 m^3).
    "fuselage_pitch_volume": Rule(-200.0, 200.0, unit="m^3"),
    "fuselage_yaw_volume": Rule(-200.0, 200.0, unit="m^3"),
    "blade_twist": Rule(-0.6, 0.2, unit="rad"),
    "shaft_forward_tilt": Rule(-0.2, 0.3, unit="rad"),
    "air_density": Rule(0.3, 1.5, unit="kg/m^3"),
    "gravity": Rule(9.7, 9.9, unit="m/s^2"),
}
TIP_SPEED = Rule(150.0, 250.0, unit="m/s")  # Omega R of every helicopter flying
FLAP_CONSISTENCY = 0.05  # lambda_beta^2 - 1 and K_beta gamma / (rho a c R^4 Omega^2) agree this well


def check_inflow(value):
    """An inflow model's name (a key of ``INFLOW_MODELS``), or the error naming ``inflow``."""
    if not isinstance(value, str) or value not in INFLOW_MODELS:
        raise out_of_range("inflow", value, " | ".join(INFLOW_MODELS))
    return value


def load_sixdof_parameters(path=None):
    """Parameters of ``models/lynx_6dof.toml`` (or a user file with its keys and units), validated:
    the one rule for numbers, the physical ranges (:data:`PHYSICAL`, the tip speed, the flap
    frequency against the hub spring, a positive-definite inertia).

    Returns
    -------
    dict
        ``{name: value}`` in SI units (``rotation`` as +1 anticlockwise, -1 clockwise), plus the
        switches ``tail_on`` and ``spring_on`` (1.0), the text keys ``aircraft`` and
        ``reference_data`` (None where a user's file leaves them out) and ``inflow`` (a key of
        :data:`~.sixdof_equations.INFLOW_MODELS`; :data:`DEFAULT_INFLOW` where left out).
    """
    values = load_values(path, MODEL_FILE, optional=(*DESCRIPTION, "inflow"))
    source = str(path) if path is not None else f"models/{MODEL_FILE}"
    text = {key: values.pop(key, None) for key in DESCRIPTION}
    for key, value in text.items():
        if value is not None and (not isinstance(value, str) or not value.strip()):
            raise out_of_range(key, value, "a text")
    inflow = check_inflow(values.pop("inflow", DEFAULT_INFLOW))
    rotation = values.get("rotation")
    if rotation not in ROTATIONS:
        raise out_of_range("rotation", rotation, f"{' | '.join(ROTATIONS)} (the main rotor seen from above)")
    values["rotation"] = ROTATIONS[rotation]
    for name, value in values.items():  # the one rule for numbers (rotorcue.validation)
        (POSITIVE if name in _POSITIVE else ANY).check(name, value)
        if name in PHYSICAL:
            PHYSICAL[name].check(name, value)
    tip = values["rotor_speed"] * values["rotor_radius"]
    if not TIP_SPEED.accepts(tip):
        raise out_of_range(
            "rotor_speed", values["rotor_speed"], f"a tip speed Omega R {TIP_SPEED.describe()} ({source})"
        )
    inertia = values["air_density"] * values["lift_curve_slope"] * values["blade_chord"] * values["rotor_radius"] ** 4
    implied = values["hub_stiffness"] * values["lock_number"] / (inertia * values["rotor_speed"] ** 2)
    stated = values["flap_frequency_ratio_squared"] - 1.0
    if abs(implied - stated) > FLAP_CONSISTENCY * max(stated, 0.01):
        raise out_of_range(
            "flap_frequency_ratio_squared",
            values["flap_frequency_ratio_squared"],
            f"1 + K_beta gamma / (rho a c R^4 Omega^2) = {1 + implied:.4g} within {FLAP_CONSISTENCY:.0%} "
            f"(the hub spring, Lock number and blade say so; {source})",
        )
    ixx, iyy, izz = values["roll_inertia"], values["pitch_inertia"], values["yaw_inertia"]
    if ixx * izz <= values["product_of_inertia"] ** 2:
        raise out_of_range(
            "product_of_inertia", values["product_of_inertia"], "|I_xz| < sqrt(I_xx I_zz) (a positive-definite inertia)"
        )
    if max(ixx, iyy, izz) > 1.05 * (ixx + iyy + izz - max(ixx, iyy, izz)):
        raise out_of_range("yaw_inertia", izz, "principal inertias obeying the triangle inequality I_a <= I_b + I_c")
    from ..config import default_path, load_toml

    table = load_toml(default_path(MODEL_FILE) if path is None else path)
    fitted = tuple(k for k, e in table.items() if isinstance(e, dict) and str(e.get("source", "")).startswith("fitted"))
    return {
        **{k: float(v) for k, v in values.items()},
        "tail_on": 1.0,
        "spring_on": 1.0,
        **text,
        "inflow": inflow,
        "fitted": fitted,
    }


@lru_cache(maxsize=64)  # about 0.2 MB each
def _expressions(model):
    """A model's equations as CasADi SX, built once per parameter set and inflow (what the model's
    equality compares; 0.5 s each from the sympy equations), shared by every equal instance: a
    model loaded twice, or the same variant made twice, reuses them. SX expressions are
    immutable, so sharing them changes no result.

    Returns
    -------
    symbols : tuple
        (x, u, z, gust) as SX and the sympy-to-CasADi leaves (parameters as numbers).
    gusty : tuple
        (x, u, z, gust, residual, derivative, outputs), the gust an input.
    """
    eqs = sixdof_equations(model.inflow)
    sym = eqs["symbols"]
    x, u = ca.SX.sym("x", len(STATES)), ca.SX.sym("u", len(CONTROLS))
    z, g = ca.SX.sym("z", len(model.rotor_unknowns)), ca.SX.sym("gust", len(GUSTS))
    leaves = {
        **dict(zip(sym["states"], ca.vertsplit(x))),
        **dict(zip(sym["controls"], ca.vertsplit(u))),
        **dict(zip(sym["unknowns"], ca.vertsplit(z))),
        **dict(zip(sym["gusts"], ca.vertsplit(g))),
        **{s: model.params[name] for s, name in zip(sym["parameters"], PARAMETERS)},
    }
    cache = {}
    convert = [to_casadi(e, leaves, cache) for e in eqs["rotor_residuals"]]
    derivative = [to_casadi(e, leaves, cache) for e in eqs["state_derivative"]]
    outputs = [to_casadi(e, leaves, cache) for e in eqs["outputs"]]
    return (x, u, z, g, leaves), (x, u, z, g, ca.vertcat(*convert), ca.vertcat(*derivative), ca.vertcat(*outputs))


@dataclass(frozen=True)
class SixDofModel(Helicopter):
    """The nonlinear 6-DOF model for one parameter set (a dict from :func:`load_sixdof_parameters`),
    a :class:`~.helicopter.Helicopter`.

    Use :meth:`with_values` for variants (e.g. ``tail_on=0``); instances are hashable by
    their parameter tuple, so CasADi functions are built once per parameter set.
    """

    values: tuple  # ((name, value), ...) in PARAMETERS order
    inflow: str = DEFAULT_INFLOW  # a key of INFLOW_MODELS: the equations' form, so part of the identity
    name: str = field(default="lynx-6dof", compare=False)
    aircraft: str = field(default="Lynx", compare=False)  # its name in labels
    reference_data: str | None = field(default=None, compare=False)  # packaged comparison matrices
    fitted: tuple = field(default=(), compare=False)  # keys whose source line says "fitted"

    states = STATES
    controls = CONTROLS
    outputs = OUTPUTS
    flight = "sixdof"
    axes = AXES
    figures = {"padfield": "draw_padfield_derivatives", "eigenvalues": "draw_eigenvalues_6dof"}

    @classmethod
    def from_parameters(cls, params, name="lynx-6dof"):
        inflow = check_inflow(params.get("inflow", DEFAULT_INFLOW))
        return cls(
            tuple((key, float(params[key])) for key in PARAMETERS),
            inflow=inflow,
            name=name,
            aircraft=params.get("aircraft") or str(name),
            reference_data=params.get("reference_data"),
            fitted=tuple(params.get("fitted", ())),
        )

    @property
    def label(self):
        return f"6-DOF {self.aircraft}"

    def trim(self, speed, climb_rate=0.0, sideslip=0.0, method="numeric", initial=None, longitudinal=False):
        """:func:`trim_sixdof` (``method`` is "numeric": the closed-form trim is the 3-DOF model's)."""
        if method != "numeric":
            raise out_of_range("method", method, f"numeric for {self.label} (the analytic trim is the 3-DOF model's)")
        return trim_sixdof(
            self, speed, initial=initial, longitudinal=longitudinal, climb_rate=climb_rate, sideslip=sideslip
        )

    def linearise(self, point, heading=False, inflow_states=False):
        """:func:`linearise_sixdof` at a trim of this model."""
        self.check_trim(point)
        return linearise_sixdof(self, point, heading=heading, inflow_states=inflow_states)

    def derivative_report(self, speed, compare_padfield=False, method="numeric"):
        """:func:`rotorcue.heli.sixdof_analysis.sixdof_report` (Padfield's A and B beside ours)."""
        from .sixdof_analysis import sixdof_report

        if method != "numeric":
            raise out_of_range("method", method, f"numeric for {self.label} (the analytic trim is the 3-DOF model's)")
        if compare_padfield:  # no reference data, or an untabulated speed, is refused before any work
            from .padfield import tabulated_speed_kt

            tabulated_speed_kt(speed, self.reference_matrices())
        return sixdof_report(self, speed, compare_padfield)

    def refit(self, speed_kt=None):
        """:func:`rotorcue.heli.sixdof_analysis.fit_unknowns` at ``speed_kt`` (default: the file's
        fit speed, 100 kt), beside the file's values and Padfield's targets."""
        from .padfield import KNOT
        from .sixdof_analysis import FIT_SPEED_KT, FITTED, fit_unknowns, padfield_matrices, principal

        if not self.fitted:
            return super().refit(speed_kt)
        speed_kt = FIT_SPEED_KT if speed_kt is None else speed_kt
        data = self.reference_matrices()
        pa, pb, kt = padfield_matrices(speed_kt * KNOT, data)  # an untabulated speed is refused here
        target = principal(pa, pb)
        found = fit_unknowns(self, kt)
        return [
            {
                "parameter": name,
                "file": self.params[name],
                "fitted": found[name],
                "derivative": derivative,
                "target": target[derivative],
                "speed_kt": kt,
            }
            for name, derivative in FITTED.items()
        ]

    def reference_matrices(self):
        """The aircraft's own comparison data (its file's ``reference_data``: Padfield's Helisim
        A and B matrices for it), or an error saying the model has none."""
        from ..config import default_path, load_json

        if not self.reference_data:
            raise RotorcueError(
                f"--compare padfield: {self.label} ({self.name}) names no reference data; valid: a model "
                "file with reference_data = 'padfield_lynx.json' or 'padfield_bo105.json' (Padfield's "
                "matrices for that aircraft)"
            )
        try:
            return load_json(default_path(self.reference_data))
        except (OSError, RotorcueError, ValueError):
            raise out_of_range(
                "reference_data", self.reference_data, "'padfield_lynx.json' | 'padfield_bo105.json' (packaged)"
            ) from None

    def format_derivatives(self, report):
        from ..tables import format_sixdof_report

        return format_sixdof_report(report)

    def figure_reports(self, figure):
        """Both figures: the reports at Padfield's tabulated speeds (0-140 kt), compared."""
        from .sixdof_analysis import padfield_speeds_m_s, sixdof_report

        self.check_figure(figure)
        data = self.reference_matrices()
        return ([sixdof_report(self, s, compare_padfield=True) for s in padfield_speeds_m_s(data)],)

    @property
    def params(self):
        return dict(self.values)

    @property
    def rotor_unknowns(self):
        """The rotor's internal unknowns, solved at every evaluation (:func:`rotor_unknowns`)."""
        return rotor_unknowns(self.inflow)

    def with_values(self, **changes):
        """The model with parameters changed; ``inflow`` (a key of ``INFLOW_MODELS``) changes the
        inflow model."""
        unknown = set(changes) - set(PARAMETERS) - {"inflow"}
        if unknown:
            raise RotorcueError(f"unknown 6-DOF parameter(s) {sorted(unknown)}")
        return SixDofModel.from_parameters(
            {
                **self.params,
                "inflow": self.inflow,
                **changes,
                "aircraft": self.aircraft,
                "reference_data": self.reference_data,
                "fitted": self.fitted,
            },
            name=self.name,
        )

    @property
    def _symbols(self):
        """(x, u, z, gust) as CasADi SX and the sympy-to-CasADi leaves (parameters as numbers)."""
        return _expressions(self)[0]

    @property
    def _gusty_functions(self):
        """(x, u, z, gust, residual, derivative, outputs) as CasADi SX, with the gust an input."""
        return _expressions(self)[1]

    @cached_property
    def inflow_parts(self):
        """The Pitt-Peters inflow's pieces for a flight that integrates it: (held, free, flap, rates).

        ``held`` are the indices in z (:attr:`rotor_unknowns`) of the inflow states (lambda_0,
        lambda_1c, lambda_1s), ``free`` the others' (flapping, tail-rotor inflow: quasi-steady);
        ``flap`` is the SX function (z_free, [x; controls; inflow; gust]) -> their residuals;
        ``rates`` the SX function (x, controls, z, gust) -> (x_dot with psi_dot, inflow_dot), with
        inflow_dot = Omega M^-1 L~^-1 (L~ C - lambda) (:func:`~.sixdof_equations.pitt_peters_gain`,
        :data:`~.sixdof_equations.PITT_PETERS_MASS`). Refused for the uniform inflow, which is
        quasi-steady only.
        """
        if not INFLOW_MODELS[self.inflow]:
            raise out_of_range("inflow", self.inflow, "pitt-peters (the uniform inflow is quasi-steady only)")
        eqs = sixdof_equations(self.inflow)
        x, u, z, g, residual, derivative, _ = self._gusty_functions
        leaves, cache = self._symbols[-1], {}
        gain = ca.vertcat(
            *[ca.horzcat(*[to_casadi(e, leaves, cache) for e in row]) for row in eqs["inflow_gain"].tolist()]
        )
        static = ca.vertcat(*[to_casadi(e, leaves, cache) for e in eqs["inflow_static"]])
        names = self.rotor_unknowns
        held = [names.index(n) for n in ("lambda0", *INFLOW_MODELS[self.inflow])]
        free = [i for i in range(len(names)) if i not in held]
        lam, zq = ca.SX.sym("inflow", len(held)), ca.SX.sym("z_free", len(free))
        # The residuals of the flapping and the tail-rotor inflow (sixdof_equations' order: three
        # flap harmonics, the main inflow, the tail's, then the harmonics').
        rows = [0, 1, 2, 4]
        flap = ca.Function(
            "flap_residual",
            [zq, ca.vertcat(x, u, lam, g)],
            [ca.substitute(residual[rows], z, _assemble(held, lam, free, zq))],
        )
        rate = self.params["rotor_speed"] * ca.solve(gain, static - z[held]) / ca.DM(PITT_PETERS_MASS)
        return held, free, flap, ca.Function("inflow_rates", [x, u, z, g], [derivative, rate])

    @property
    def has_inflow_states(self):
        """Whether the inflow can be flown as states (:attr:`inflow_parts`): the Pitt-Peters inflow."""
        return bool(INFLOW_MODELS[self.inflow])

    def assemble_rotor(self, inflow, rest):
        """The rotor unknowns z (CasADi) from the inflow states and the quasi-steady rest, in the
        order of :attr:`inflow_parts`' ``held`` and ``free``."""
        held, free = self.inflow_parts[:2]
        return _assemble(held, inflow, free, rest)

    @cached_property
    def inflow_dynamics(self):
        """The Pitt-Peters inflow as states, for flight: CasADi function
        (x, controls, inflow, gust) -> (x_dot with psi_dot, inflow_dot, rotor unknowns z).

        ``inflow`` is (lambda_0, lambda_1c, lambda_1s) of the rotor as it turns (for a clockwise
        rotor, its mirror image's harmonics, as in z), the flapping and the tail-rotor inflow
        solved quasi-steady by Newton (:attr:`inflow_parts`). Where inflow_dot = 0 the flight is
        the quasi-steady model's.
        """
        held, free, flap, rates = self.inflow_parts
        solver = ca.rootfinder(
            "rotor_flap", "newton", flap, {"abstol": ROTOR_TOLERANCE, "max_iter": 50, "error_on_fail": True}
        )
        xm, um = ca.MX.sym("x", len(STATES)), ca.MX.sym("u", len(CONTROLS))
        lm, gm = ca.MX.sym("inflow", len(held)), ca.MX.sym("gust", len(GUSTS))
        solved = solver([self.rotor_guess[i] for i in free], ca.vertcat(xm, um, lm, gm))
        zm = _assemble(held, lm, free, solved)
        der, lam_dot = rates(xm, um, zm, gm)
        return ca.Function(
            "sixdof_inflow_dynamics",
            [xm, um, lm, gm],
            [der, lam_dot, zm],
            ["x", "controls", "inflow", "gust"],
            ["x_dot", "inflow_dot", "z"],
        )

    @cached_property
    def _functions(self):
        """(x, u, z, residual, derivative, outputs) in still air (gust 0)."""
        x, u, z, g, residual, derivative, outputs = self._gusty_functions
        still = ca.DM.zeros(len(GUSTS))
        return (x, u, z, *(ca.substitute(e, g, still) for e in (residual, derivative, outputs)))

    @cached_property
    def rotor_parts(self):
        """(derivative (x, controls, rotor unknowns, gust) -> x_dot with psi_dot, residual
        (z, [x; controls; gust]) -> rotor residuals, outputs (x, controls, z, gust)): for a
        simulator that solves the rotor itself (e.g. warm-started) in gusts (body axes, m/s)."""
        x, u, z, g, residual, derivative, outputs = self._gusty_functions
        return (
            ca.Function("derivative_given_rotor", [x, u, z, g], [derivative]),
            ca.Function("rotor_residual_given", [z, ca.vertcat(x, u, g)], [residual]),
            ca.Function("outputs_given_rotor", [x, u, z, g], [outputs]),
        )

    @cached_property
    def rotor_solver(self):
        """Rootfinder (z guess, [x; u]) -> rotor unknowns z (:attr:`rotor_unknowns`)."""
        x, u, z, residual, _, _ = self._functions
        function = ca.Function("rotor_residual", [z, ca.vertcat(x, u)], [residual])
        return ca.rootfinder(
            "rotor", "newton", function, {"abstol": ROTOR_TOLERANCE, "max_iter": 50, "error_on_fail": True}
        )

    @property
    def rotor_guess(self):
        p = self.params
        ct_hover = (
            p["mass"]
            * p["gravity"]
            / (p["air_density"] * (p["rotor_speed"] * p["rotor_radius"]) ** 2 * math.pi * p["rotor_radius"] ** 2)
        )
        return [math.sqrt(ct_hover / 2), 0.05, 0.0, 0.0, 0.05] + [0.0] * len(INFLOW_MODELS[self.inflow])

    @cached_property
    def dynamics(self):
        """CasADi function (x, u) -> (x_dot in :data:`STATES` order, psi_dot; outputs)."""
        x, u, z, _, derivative, outputs = self._functions
        with_rotor = ca.Function("with_rotor", [x, u, z], [derivative, outputs])
        xm, um = ca.MX.sym("x", len(STATES)), ca.MX.sym("u", len(CONTROLS))
        zm = self.rotor_solver(self.rotor_guess, ca.vertcat(xm, um))
        der, out = with_rotor(xm, um, zm)
        return ca.Function("sixdof_dynamics", [xm, um], [der, out], ["x", "controls"], ["x_dot", "outputs"])

    def evaluate(self, x, controls):
        """(x_dot with psi_dot, outputs dict) at a state and controls; a rotor that does not
        converge is an error naming the point."""
        try:
            der, out = self.dynamics(np.asarray(x, float), np.asarray(controls, float))
        except RuntimeError:
            point = ", ".join(f"{n}={v:.4g}" for n, v in zip(STATES + CONTROLS, list(x) + list(controls)))
            raise RotorcueError(f"6-DOF rotor (inflow and flapping) did not converge at {point}") from None
        return np.asarray(der).ravel(), dict(zip(OUTPUTS, np.asarray(out).ravel()))

    @cached_property
    def _jacobians(self):
        xm, um = ca.MX.sym("x", len(STATES)), ca.MX.sym("u", len(CONTROLS))
        der, _ = self.dynamics(xm, um)
        der = der[: len(STATES)]
        return ca.Function("sixdof_jacobians", [xm, um], [ca.jacobian(der, xm), ca.jacobian(der, um)])

    def jacobians(self, x, controls):
        """Exact (A, B) in Padfield's state and control order (gravity and kinematics included)."""
        a, b = self._jacobians(np.asarray(x, float), np.asarray(controls, float))
        return np.asarray(a), np.asarray(b)


def _assemble(held, inflow, free, rest):
    parts = {**dict(zip(held, ca.vertsplit(inflow))), **dict(zip(free, ca.vertsplit(rest)))}
    return ca.vertcat(*[parts[i] for i in range(len(held) + len(free))])


def build_sixdof(path=None, name=None):
    """The 6-DOF model from a parameter file (default: the packaged Lynx); ``name`` defaults to
    ``"lynx-6dof"`` or the file."""
    return SixDofModel.from_parameters(load_sixdof_parameters(path), name=name or str(path or "lynx-6dof"))


@dataclass(frozen=True)
class SixDofTrim(Trim):
    """Straight and level trim: controls (rad, Padfield's convention), attitudes, state."""

    speed_m_s: float
    controls: np.ndarray
    theta: float
    phi: float
    state: np.ndarray
    outputs: dict
    residual: float

    def as_dict(self):
        return {
            "speed_m_s": self.speed_m_s,
            **{f"{n}_rad": float(v) for n, v in zip(CONTROLS, self.controls)},
            "theta_rad": self.theta,
            "phi_rad": self.phi,
            **{
                k: float(self.outputs[k])
                for k in ("beta0", "beta1c", "beta1s", "lambda0", "lambda0T", "mu", "thrust", "tail_rotor_thrust")
            },
            "residual": self.residual,
        }


def level_state(speed, theta, phi, climb_rate=0.0, sideslip=0.0):
    """Body state of straight flight at airspeed ``speed`` (m/s), climbing at ``climb_rate`` (m/s,
    up positive), with the velocity ``sideslip`` (rad) to the right of the heading (psi = 0):
    earth velocity V_E = (V_h cos beta, V_h sin beta, -climb_rate), V_h = sqrt(V^2 - climb_rate^2),
    into body axes by L_bE(phi, theta, 0); rates zero."""
    horizontal = ca.sqrt(speed**2 - climb_rate**2)
    earth = ca.vertcat(horizontal * ca.cos(sideslip), horizontal * ca.sin(sideslip), -climb_rate)
    c_t, s_t, c_p, s_p = ca.cos(theta), ca.sin(theta), ca.cos(phi), ca.sin(phi)
    u = c_t * earth[0] - s_t * earth[2]
    v = s_p * s_t * earth[0] + c_p * earth[1] + s_p * c_t * earth[2]
    w = c_p * s_t * earth[0] - s_p * earth[1] + c_p * c_t * earth[2]
    return ca.vertcat(u, w, 0, theta, v, 0, phi, 0)


def trim_sixdof(model, speed, initial=None, longitudinal=False, climb_rate=0.0, sideslip=0.0):
    """Straight-flight trim at ``speed`` (m/s): the four controls and both attitudes.

    Newton on (u_dot, w_dot, q_dot, v_dot, p_dot, r_dot) = 0 in the unknowns
    (theta0, theta1s, theta1c, theta0T, theta, phi); residual below 1e-9.

    Parameters
    ----------
    longitudinal : bool
        Balance u_dot, w_dot, q_dot only, in theta0, theta1s, theta (theta1c, theta0T, phi
        held at 0): for the reduced model without a tail rotor (the 3-DOF physics).
    climb_rate : float
        m/s, up positive, |climb_rate| <= speed (default 0: level).
    sideslip : float
        rad, the velocity to the right of the heading (default 0).

    Raises
    ------
    RotorcueError
        Naming the speed and the largest unbalanced equation when Newton fails.
    """
    if not Rule(0.0, 80.0).accepts(speed):
        raise out_of_range("speed", speed, "0 <= speed <= 80 m/s (156 kt)")
    if not (Rule().accepts(climb_rate) and abs(climb_rate) <= speed):
        raise out_of_range("climb_rate", climb_rate, f"|climb_rate| <= speed = {speed:g} m/s")
    if not (Rule().accepts(sideslip) and abs(sideslip) <= math.pi / 2):
        raise out_of_range("sideslip", sideslip, "|sideslip| <= pi/2 rad")
    names = ("u", "w", "q") if longitudinal else ("u", "w", "q", "v", "p", "r")
    free = [0, 1, 4] if longitudinal else [0, 1, 2, 3, 4, 5]  # of (theta0, theta1s, theta1c, theta0T, theta, phi)
    z = ca.MX.sym("z", len(free))
    full = ca.vertcat(*[z[free.index(i)] if i in free else 0 for i in range(6)])
    der, _ = model.dynamics(level_state(speed, full[4], full[5], climb_rate, sideslip), full[:4])
    rows = [STATES.index(n) for n in names]
    equations = ca.Function("trim", [z], [der[rows]])
    solver = ca.rootfinder("trim6", "newton", equations, {"abstol": 1e-12, "max_iter": 60, "error_on_fail": False})
    start = np.array(initial if initial is not None else [0.14, 0.0, 0.0, 0.1, 0.05, -0.03])[free]
    try:
        solved = np.asarray(solver(start)).ravel()
        solution = np.zeros(6)
        solution[free] = solved
        state = np.asarray(ca.evalf(level_state(speed, solution[4], solution[5], climb_rate, sideslip))).ravel()
        derivative, outputs = model.evaluate(state, solution[:4])
    except (RuntimeError, RotorcueError):
        raise RotorcueError(f"6-DOF trim at speed = {speed:g} m/s: the rotor did not converge on the way") from None
    residual_vector = derivative[rows]
    worst = int(np.argmax(np.abs(residual_vector)))
    residual = float(np.abs(residual_vector).max())
    if not residual < TRIM_TOLERANCE:
        raise RotorcueError(
            f"6-DOF trim at speed = {speed:g} m/s did not converge: {names[worst]}_dot "
            f"= {residual_vector[worst]:.3g} left unbalanced"
        )
    trimmed = SixDofTrim(float(speed), solution[:4], float(solution[4]), float(solution[5]), state, outputs, residual)
    check_plausible(trimmed)
    return trimmed


# A trim a helicopter can fly: controls, attitudes and flapping (deg). Beyond these the model
# file is wrong (a rotor speed of 1 rad/s trims with theta0 = 41 rad), not the flight.
PLAUSIBLE_DEG = {
    "theta0": 35.0,
    "theta1s": 25.0,
    "theta1c": 25.0,
    "theta0T": 45.0,
    "theta": 30.0,
    "phi": 30.0,
    "beta0": 15.0,
    "beta1c": 15.0,
    "beta1s": 15.0,
}


def check_plausible(point):
    """Refuse a trim outside :data:`PLAUSIBLE_DEG`, naming the speed and the quantity."""
    values = {
        **dict(zip(CONTROLS, point.controls)),
        "theta": point.theta,
        "phi": point.phi,
        **{k: point.outputs[k] for k in ("beta0", "beta1c", "beta1s")},
    }
    for name, limit in PLAUSIBLE_DEG.items():
        if not abs(math.degrees(values[name])) <= limit:
            raise RotorcueError(
                f"6-DOF trim at speed = {point.speed_m_s:g} m/s: {name} = {math.degrees(values[name]):.4g} deg is "
                f"not a helicopter's (valid: |{name}| <= {limit:g} deg); check the model file's values"
            )


def linearise_sixdof(model, point, heading=False, inflow_states=False):
    """Padfield's linear model at a trim: states (u, w, q, theta, v, p, phi, r), controls
    (theta0, theta1s, theta1c, theta0T), SI units and rad, gravity and kinematics in A.

    Parameters
    ----------
    heading : bool
        Add psi as a ninth state (its row psi_dot = (q sin phi + r cos phi) / cos theta; nothing
        depends on it), the form a simulation integrates.
    inflow_states : bool
        Add the Pitt-Peters inflow (lambda_0, lambda_1c, lambda_1s) as states after the others
        (:attr:`SixDofModel.inflow_dynamics`; the flapping stays quasi-steady); only for a model
        whose ``inflow`` is "pitt-peters". Without them the inflow is quasi-steady, as Padfield's
        derivatives are.

    Returns
    -------
    control.StateSpace
        Outputs are the states.
    """
    for name, flag in (("heading", heading), ("inflow_states", inflow_states)):
        if not isinstance(flag, (bool, np.bool_)):
            raise out_of_range(name, flag, "True | False")
    xm, um = ca.MX.sym("x", len(STATES)), ca.MX.sym("u", len(CONTROLS))
    states = list(STATES) + (["psi"] if heading else [])
    if inflow_states:
        dynamics = model.inflow_dynamics  # refuses the uniform inflow
        names = ("lambda0", *INFLOW_MODELS[model.inflow])
        z = np.asarray(model.rotor_solver(model.rotor_guess, np.concatenate([point.state, point.controls]))).ravel()
        lam0 = z[[model.rotor_unknowns.index(n) for n in names]]
        lm = ca.MX.sym("inflow", len(names))
        der, lam_dot, _ = dynamics(xm, um, lm, np.zeros(len(GUSTS)))
        rates = ca.vertcat(der[: len(states)], lam_dot)
        jac = ca.Function("jac_inflow", [xm, lm, um], [ca.jacobian(rates, ca.vertcat(xm, lm)), ca.jacobian(rates, um)])
        a_all, b = (np.asarray(m) for m in jac(point.state, lam0, point.controls))
        a = np.zeros((len(states) + len(names),) * 2)
        a[:, : len(STATES)] = a_all[:, : len(STATES)]
        a[:, len(states) :] = a_all[:, len(STATES) :]
        states += [f"{n}" for n in names]
    elif not heading:
        a, b = model.jacobians(point.state, point.controls)
    else:
        der, _ = model.dynamics(xm, um)
        jac = ca.Function("jac9", [xm, um], [ca.jacobian(der, xm), ca.jacobian(der, um)])
        a8, b = (np.asarray(m) for m in jac(point.state, point.controls))
        a = np.zeros((9, 9))
        a[:, :8] = a8
    n = len(states)
    import control as ct  # python-control only where a linear model is asked for

    return ct.ss(
        a,
        b,
        np.eye(n),
        np.zeros((n, len(CONTROLS))),
        states=states,
        inputs=list(CONTROLS),
        outputs=states,
        name="lynx_6dof_linear",
    )
