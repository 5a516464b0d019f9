"""The 6-DOF Lynx against Padfield's Helisim matrices: one report per speed.

Matrices compare one to one: both are the Jacobians of the nonlinear equations in Padfield's
form (states u, w, q, theta, v, p, phi, r; controls theta0, theta1s, theta1c, theta0T; SI, rad;
gravity and kinematics in A, so the X row's q column is X_q - W_e, and L, N are the
inertia-coupled L', N').
"""
import numpy as np

from .modes import name_modes_6dof
from .padfield import KNOT, load_padfield, tabulated_speed_kt
from .sixdof import linearise_sixdof, trim_sixdof
from .sixdof_equations import CONTROLS, STATES

# Padfield's principal derivatives: name -> (matrix, row state, column state or control).
PRINCIPAL = {"Xu": ("A", "u", "u"), "Xw": ("A", "u", "w"), "Zu": ("A", "w", "u"), "Zw": ("A", "w", "w"),
             "Mu": ("A", "q", "u"), "Mw": ("A", "q", "w"), "Mq": ("A", "q", "q"), "Yv": ("A", "v", "v"),
             "Lv": ("A", "p", "v"), "Lp": ("A", "p", "p"), "Lr": ("A", "p", "r"), "Nv": ("A", "r", "v"),
             "Np": ("A", "r", "p"), "Nr": ("A", "r", "r"), "X_theta1s": ("B", "u", "theta1s"),
             "Z_theta0": ("B", "w", "theta0"), "M_theta0": ("B", "q", "theta0"), "M_theta1s": ("B", "q", "theta1s"),
             "L_theta1c": ("B", "p", "theta1c"), "Y_theta0T": ("B", "v", "theta0T"), "N_theta0": ("B", "r", "theta0"),
             "N_theta0T": ("B", "r", "theta0T")}
ROTOR_DOMINATED = ("Zw", "Z_theta0", "Mq", "M_theta1s", "Lp", "L_theta1c", "X_theta1s")


def principal(a, b):
    """``{name: value}`` of :data:`PRINCIPAL` from A and B."""
    matrices = {"A": a, "B": b}
    return {name: float(matrices[m][STATES.index(row), (STATES if m == "A" else CONTROLS).index(col)])
            for name, (m, row, col) in PRINCIPAL.items()}


def padfield_matrices(speed_m_s, data=None):
    """Padfield's (A, B) and speed in knots at a tabulated speed (within 0.05 m/s, else an error)."""
    data = data or load_padfield()
    kt = tabulated_speed_kt(speed_m_s, data)
    return np.array(data["A"][str(kt)]), np.array(data["B"][str(kt)]), kt


def _relative(ours, theirs):
    with np.errstate(divide="ignore", invalid="ignore"):
        error = np.abs(ours - theirs) / np.abs(theirs)
    return [[None if not np.isfinite(e) else float(e) for e in row] for row in error]


def _roots(a):
    return [[float(z.real), float(z.imag)] for z in sorted(np.linalg.eigvals(a), key=lambda z: (z.real, z.imag))]


def sixdof_report(model, speed, compare_padfield=False):
    """Trim, Padfield-form A and B, eigenvalues and named modes at one speed (and Padfield's).

    Returns
    -------
    dict
        ``speed_m_s``, ``trim``, ``states``, ``controls``, ``A`` (8x8), ``B`` (8x4),
        ``principal``, ``eigenvalues`` ([re, im]), ``modes``; with the comparison also
        ``speed_kt``, ``padfield_A``, ``padfield_B``, ``relative_error_A``, ``relative_error_B``
        (None where Padfield's entry is 0), ``padfield_principal``, ``principal_error``
        (relative), ``padfield_eigenvalues``, ``padfield_modes``.
    """
    point = trim_sixdof(model, speed)
    linear = linearise_sixdof(model, point)
    a, b = np.asarray(linear.A), np.asarray(linear.B)
    report = {"speed_m_s": float(speed), "trim": point.as_dict(), "states": list(STATES), "controls": list(CONTROLS),
              "A": a.tolist(), "B": b.tolist(), "principal": principal(a, b), "eigenvalues": _roots(a),
              "modes": name_modes_6dof(a)}
    if compare_padfield:
        pa, pb, kt = padfield_matrices(speed)
        theirs = principal(pa, pb)
        report.update(speed_kt=kt, padfield_A=pa.tolist(), padfield_B=pb.tolist(),
                      relative_error_A=_relative(a, pa), relative_error_B=_relative(b, pb),
                      padfield_principal=theirs,
                      principal_error={k: (abs(v - theirs[k]) / abs(theirs[k]) if theirs[k] else None)
                                       for k, v in report["principal"].items()},
                      padfield_eigenvalues=_roots(pa), padfield_modes=name_modes_6dof(pa))
    return report


def padfield_speeds_m_s(data=None):
    """Padfield's tabulated speeds in m/s."""
    data = data or load_padfield()
    return [kt * KNOT for kt in data["speeds_kt"]]
