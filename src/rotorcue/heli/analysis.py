"""One-call helicopter analyses behind the CLI: trims, derivative reports, sweeps."""
from .linearise import derivative_table, linearise
from .model import HelicopterModel
from .modes import name_modes
from .padfield import AXIS_NOTES, padfield_derivatives
from .parameters import load_parameters
from .trim import trim


def build_model(model_file=None, hub_stiffness=False):
    """The nonlinear model from a parameter file (default: the packaged Lynx)."""
    return HelicopterModel(load_parameters(model_file), hub_stiffness=hub_stiffness)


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
    report = {"speed_m_s": float(speed), "hub_stiffness": model.hub_stiffness, "trim": point.as_dict(),
              "stability": stability, "control": control, "eigenvalues": eigenvalues, "modes": modes}
    if compare_padfield:
        report["padfield"] = padfield_derivatives(speed)
        report["notes"] = list(AXIS_NOTES)
        # Both hub variants side by side: the hub moment is what closes the Mq, M_theta1c gap.
        other = HelicopterModel(model.params, hub_stiffness=not model.hub_stiffness)
        other_stability, other_control = derivative_table(other, trim(other, speed, method))
        report["variants"] = {
            f"hub_stiffness_{'on' if model.hub_stiffness else 'off'}": {"stability": stability, "control": control},
            f"hub_stiffness_{'off' if model.hub_stiffness else 'on'}": {"stability": other_stability,
                                                                        "control": other_control}}
    return report
