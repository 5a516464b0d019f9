"""One-call helicopter analyses behind the CLI: trims, derivative reports, sweeps."""

from .linearise import derivative_table, linearise
from .model import HelicopterModel
from .modes import name_modes
from .padfield import AXIS_NOTES, padfield_derivatives
from .trim import analytic_trim, numeric_trim, trim


def derivative_report(model, speed, method="numeric", compare_padfield=False):
    """Trim, derivatives, eigenvalues and modes at one speed.

    Parameters
    ----------
    model : HelicopterModel
    speed : float
        Airspeed (m/s).
    method : {"numeric", "analytic"}
        Trim method the linearisation is taken at.
    compare_padfield : bool
        Add Padfield's derivatives (nearest tabulated speed, our conventions).

    Returns
    -------
    dict
        Keys ``speed_m_s, hub_stiffness, trim, stability, control, eigenvalues, modes``
        and, when compared, ``padfield``, ``notes`` and ``variants`` (derivatives
        with the hub stiffness off and on).
    """
    point = trim(model, speed, method)
    stability, control = derivative_table(model, point)
    modes = name_modes(linearise(model, point).A)
    eigenvalues = []
    for mode in modes:
        re, im = mode["eigenvalue"]
        eigenvalues += [[re, im], [re, -im]] if im else [[re, 0.0]]
    report = {
        "speed_m_s": float(speed),
        "hub_stiffness": model.hub_stiffness,
        "trim": point.as_dict(),
        "stability": stability,
        "control": control,
        "eigenvalues": eigenvalues,
        "modes": modes,
    }
    if compare_padfield:
        report["padfield"] = padfield_derivatives(speed)
        report["notes"] = list(AXIS_NOTES)
        # Both hub variants side by side: the hub moment is what closes the Mq, M_theta1c gap.
        other = HelicopterModel(model.params, hub_stiffness=not model.hub_stiffness, name=model.name)
        other_stability, other_control = derivative_table(other, trim(other, speed, method))
        report["variants"] = {
            f"hub_stiffness_{'on' if model.hub_stiffness else 'off'}": {"stability": stability, "control": control},
            f"hub_stiffness_{'off' if model.hub_stiffness else 'on'}": {
                "stability": other_stability,
                "control": other_control,
            },
        }
    return report


def drag_area_for_cyclic(model, speed, theta1c, bracket=(1e-3, None)):
    """The drag area (m^2, at the model's drag coefficient) whose exact level trim at ``speed``
    needs longitudinal cyclic ``theta1c`` (rad); brentq over fresh models.

    Parameters
    ----------
    bracket : (float, float or None)
        Search interval (m^2); None is the model's own drag area, which must need more cyclic.
    """
    from scipy.optimize import brentq

    def gap(area):
        return numeric_trim(HelicopterModel(model.params.with_values(drag_area=area)), speed).theta1c_rad - theta1c

    low, high = bracket[0], bracket[1] or model.params.drag_area
    return float(brentq(gap, low, high, xtol=1e-6))


def analytic_trim_residual(model, speeds):
    """What the analytic trim leaves unbalanced in the nonlinear model: ``mu, u_dot, w_dot, q_dot``
    per speed (m/s^2, rad/s^2)."""
    rows = []
    for speed in speeds:
        point = analytic_trim(model, speed)
        rest = model.evaluate(point.state, point.controls)[0][[0, 1, 3]]
        rows.append({"mu": point.mu, **dict(zip(("u_dot", "w_dot", "q_dot"), map(float, rest)))})
    return rows
