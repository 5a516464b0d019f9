"""The 6-DOF Lynx against Padfield's Helisim matrices: one report per speed.

Matrices compare one to one: both are the Jacobians of the nonlinear equations in Padfield's
form (states u, w, q, theta, v, p, phi, r; controls theta0, theta1s, theta1c, theta0T; SI, rad;
gravity and kinematics in A, so the X row's q column is X_q - W_e, and L, N are the
inertia-coupled L', N').
"""

from dataclasses import dataclass

import numpy as np

from ..errors import RotorcueError
from .modes import name_modes_6dof
from .padfield import KNOT, load_padfield, tabulated_speed_kt
from .sixdof import linearise_sixdof, trim_sixdof
from .sixdof_equations import CONTROLS, STATES

# Padfield's principal derivatives: name -> (matrix, row state, column state or control).
PRINCIPAL = {
    "Xu": ("A", "u", "u"),
    "Xw": ("A", "u", "w"),
    "Zu": ("A", "w", "u"),
    "Zw": ("A", "w", "w"),
    "Mu": ("A", "q", "u"),
    "Mw": ("A", "q", "w"),
    "Mq": ("A", "q", "q"),
    "Yv": ("A", "v", "v"),
    "Lv": ("A", "p", "v"),
    "Lp": ("A", "p", "p"),
    "Lr": ("A", "p", "r"),
    "Nv": ("A", "r", "v"),
    "Np": ("A", "r", "p"),
    "Nr": ("A", "r", "r"),
    "X_theta1s": ("B", "u", "theta1s"),
    "Z_theta0": ("B", "w", "theta0"),
    "M_theta0": ("B", "q", "theta0"),
    "M_theta1s": ("B", "q", "theta1s"),
    "L_theta1c": ("B", "p", "theta1c"),
    "Y_theta0T": ("B", "v", "theta0T"),
    "N_theta0": ("B", "r", "theta0"),
    "N_theta0T": ("B", "r", "theta0T"),
}
ROTOR_DOMINATED = ("Zw", "Z_theta0", "Mq", "M_theta1s", "Lp", "L_theta1c", "X_theta1s")
# A derivative's unit from its row and column (SI per unit mass or inertia, angles in rad): a force
# row is an acceleration (m/s^2), a moment row an angular one (rad/s^2); per velocity (m/s), per
# rate (rad/s) or per control angle (rad).
_UNITS = {
    ("force", "velocity"): "1/s",
    ("force", "rate"): "m/(s rad)",
    ("force", "control"): "m/s^2/rad",
    ("moment", "velocity"): "rad/(m s)",
    ("moment", "rate"): "1/s",
    ("moment", "control"): "1/s^2",
}


def derivative_unit(name):
    """The unit of principal derivative ``name`` (:data:`PRINCIPAL`), e.g. ``"1/s"`` for Zw and
    ``"1/s^2"`` for M_theta1s."""
    matrix, row, column = PRINCIPAL[name]
    kind = "force" if row in ("u", "v", "w") else "moment"
    by = "control" if matrix == "B" else ("velocity" if column in ("u", "v", "w") else "rate")
    return _UNITS[(kind, by)]


def principal(a, b):
    """``{name: value}`` of :data:`PRINCIPAL` from A and B."""
    matrices = {"A": a, "B": b}
    return {
        name: float(matrices[m][STATES.index(row), (STATES if m == "A" else CONTROLS).index(col)])
        for name, (m, row, col) in PRINCIPAL.items()
    }


def lateral_moments(a, params):
    """The rolling and yawing moments themselves per unit state, (L', N') in N m per unit, from the
    p-dot and r-dot rows of a Padfield-form A, which mixes them through the product of inertia.

    Euler's equations at a trim without rates give p-dot = (I_zz L + I_xz N) / det and
    r-dot = (I_xz L + I_xx N) / det, det = I_xx I_zz - I_xz^2, so
    [L'; N'] = [[I_xx, -I_xz], [-I_xz, I_zz]] [p-dot row; r-dot row]. ``params``: the inertias
    (a model's ``params``; Padfield's matrices are for the same aircraft's inertias).
    """
    ixx, izz, ixz = params["roll_inertia"], params["yaw_inertia"], params["product_of_inertia"]
    a = np.asarray(a, dtype=float)
    rolling, yawing = a[STATES.index("p")], a[STATES.index("r")]
    return ixx * rolling - ixz * yawing, izz * yawing - ixz * rolling


def mixed_rates(rolling, yawing, params):
    """The inverse of :func:`lateral_moments`: p-dot and r-dot per unit state from the rolling
    and yawing moments L', N' (Euler's equations, p-dot = (I_zz L + I_xz N) / det,
    r-dot = (I_xz L + I_xx N) / det)."""
    ixx, izz, ixz = params["roll_inertia"], params["yaw_inertia"], params["product_of_inertia"]
    det = ixx * izz - ixz**2
    return (izz * rolling + ixz * yawing) / det, (ixz * rolling + ixx * yawing) / det


def implied_fuselage_yaw_volume(yaw_moment_v, yaw_moment_r, arm, forward_speed, air_density):
    """The fuselage yaw volume K_N (m^3) at which yawing moments per v and per r (N'_v in N s/m,
    N'_r in N m s, e.g. from :func:`lateral_moments`) are one tail surface's plus a fuselage's.

    A tail surface ``arm`` (l) aft of the c.g. with side force Y_t per unit sideslip velocity at
    it sees v - l r, so gives N'_r = l^2 Y_t and N'_v = -l Y_t = -N'_r / l (a fin alone has lever
    arm N'_r / N'_v = -l). The fuselage's moment -(1/2) rho K_N u v adds -(1/2) rho K_N u to N'_v
    and nothing to N'_r, so K_N = -(N'_v + N'_r / l) / ((1/2) rho u): positive (the unstable sense)
    where the lever arm -N'_r / N'_v is longer than the tail's. The main rotor's small yawing
    moments are left in; with two tail surfaces at nearly one arm (a fin beside a tail rotor) the
    tail rotor's arm is the one to give.
    """
    return -(yaw_moment_v + yaw_moment_r / arm) / (0.5 * air_density * forward_speed)


# The airframe's parts beside the main rotor, each switched off by parameter values: the tail
# (tail rotor, fin and tailplane, the model's tail switch) and the fuselage (its drag and side
# areas, its pitching and yawing volumes). A derivative budget switches them off one at a time,
# the reduction to the 3-DOF physics both.
AIRFRAME_PARTS = {
    "tail": {"tail_on": 0.0},
    "fuselage": {
        "fuselage_drag_area": 0.0,
        "fuselage_side_area": 0.0,
        "fuselage_pitch_volume": 0.0,
        "fuselage_yaw_volume": 0.0,
    },
}


def main_rotor_only(model):
    """The model with every part of :data:`AIRFRAME_PARTS` off: the main rotor with gravity and
    the kinematics."""
    return model.with_values(**{k: v for changes in AIRFRAME_PARTS.values() for k, v in changes.items()})


@dataclass(frozen=True)
class DerivativeBudget:
    """Each part's share of the principal derivatives at one trim (``{name: value}`` each, the
    names of :data:`PRINCIPAL`).

    Attributes
    ----------
    rotor : dict
        The main rotor with gravity and the kinematics: the derivatives with the tail and the
        fuselage off.
    tail : dict
        The tail rotor, fin and tailplane: the full derivative less the one with the tail off.
    fuselage : dict
        Likewise for the fuselage.
    """

    rotor: dict
    tail: dict
    fuselage: dict

    def total(self, name):
        """The three shares of one derivative added (the full derivative where the parts do not
        interact, which they do not in this model: the tail and fuselage loads are independent)."""
        return self.rotor[name] + self.tail[name] + self.fuselage[name]


def derivative_budget(model, point):
    """The :class:`DerivativeBudget` of ``model`` at a trim ``point``, every Jacobian taken at the
    full model's trim state and controls (not re-trimmed without a part: a share is what that
    part's loads contribute at this flight condition)."""
    full = principal(*model.jacobians(point.state, point.controls))
    shares = {}
    for part, changes in AIRFRAME_PARTS.items():
        without = principal(*model.with_values(**changes).jacobians(point.state, point.controls))
        shares[part] = {name: full[name] - without[name] for name in full}
    bare = main_rotor_only(model)
    return DerivativeBudget(principal(*bare.jacobians(point.state, point.controls)), **shares)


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
        ``speed_m_s``, ``model`` (its label), ``trim``, ``states``, ``controls``, ``A`` (8x8), ``B`` (8x4),
        ``principal``, ``eigenvalues`` ([re, im]), ``modes``; with the comparison also
        ``speed_kt``, ``padfield_A``, ``padfield_B``, ``relative_error_A``, ``relative_error_B``
        (None where Padfield's entry is 0), ``padfield_principal``, ``principal_error``
        (relative), ``padfield_eigenvalues``, ``padfield_modes``.
    """
    point = trim_sixdof(model, speed)
    linear = linearise_sixdof(model, point)
    a, b = np.asarray(linear.A), np.asarray(linear.B)
    report = {
        "speed_m_s": float(speed),
        "model": model.label,
        "trim": point.as_dict(),
        "states": list(STATES),
        "controls": list(CONTROLS),
        "A": a.tolist(),
        "B": b.tolist(),
        "principal": principal(a, b),
        "eigenvalues": _roots(a),
        "modes": name_modes_6dof(a),
    }
    if compare_padfield:
        pa, pb, kt = padfield_matrices(speed, model.reference_matrices())
        theirs = principal(pa, pb)
        report.update(
            speed_kt=kt,
            padfield_A=pa.tolist(),
            padfield_B=pb.tolist(),
            relative_error_A=_relative(a, pa),
            relative_error_B=_relative(b, pb),
            padfield_principal=theirs,
            principal_error={
                k: (abs(v - theirs[k]) / abs(theirs[k]) if theirs[k] else None) for k, v in report["principal"].items()
            },
            padfield_eigenvalues=_roots(pa),
            padfield_modes=name_modes_6dof(pa),
        )
    return report


def padfield_speeds_m_s(data=None):
    """Padfield's tabulated speeds in m/s."""
    data = data or load_padfield()
    return [kt * KNOT for kt in data["speeds_kt"]]


def mode_errors(report):
    """``{mode: |lambda - lambda_P| / |lambda_P|}``, modes matched by name (a mode either side lacks
    is matched to the other side's nearest root)."""
    ours = {m["mode"]: complex(*m["eigenvalue"]) for m in report["modes"]}
    errors = {}
    for mode in report["padfield_modes"]:
        theirs = complex(*mode["eigenvalue"])
        mine = ours.get(mode["mode"])
        if mine is None:
            mine = min((complex(*m["eigenvalue"]) for m in report["modes"]), key=lambda z: abs(z - theirs))
        errors[mode["mode"]] = abs(mine - theirs) / abs(theirs)
    return errors


def goal_summary(reports):
    """The comparison's goals, measured per speed: the fraction of the rotor-dominated derivatives within
    10 % of Padfield, of all principal derivatives within 25 % (asked at 0-80 kt) and of the modes
    within 15 % (``|lambda - lambda_P| / |lambda_P|``).

    Returns
    -------
    list of dict
        ``speed_kt, rotor_within_10pct, all_within_25pct, modes_within_15pct`` (fractions) and
        the names that miss: ``rotor_misses``, ``all_misses``, ``mode_misses``.
    """
    rows = []
    for r in reports:
        error = r["principal_error"]
        rotor_miss = [n for n in ROTOR_DOMINATED if error[n] is None or error[n] > 0.10]
        all_miss = [n for n, e in error.items() if e is None or e > 0.25]
        modes = mode_errors(r)
        mode_miss = [n for n, e in modes.items() if e > 0.15]
        rows.append(
            {
                "speed_kt": r["speed_kt"],
                "rotor_within_10pct": 1 - len(rotor_miss) / len(ROTOR_DOMINATED),
                "all_within_25pct": 1 - len(all_miss) / len(error),
                "modes_within_15pct": 1 - len(mode_miss) / len(modes),
                "rotor_misses": ", ".join(rotor_miss),
                "all_misses": ", ".join(all_miss),
                "mode_misses": ", ".join(mode_miss),
            }
        )
    return rows


FIT_SPEED_KT = 100  # the one speed the unknowns are fitted at
# Unknowns Padfield's table does not give, each fitted to the one derivative it governs most.
FITTED = {
    "fuselage_side_area": "Yv",
    "fuselage_pitch_volume": "Mw",
    "tail_rotor_lock_number": "N_theta0T",
    "fin_lift_curve_slope": "Nv",
    "fuselage_yaw_volume": "Nr",
    "fin_height": "Lr",
}


def fit_unknowns(model, speed_kt=FIT_SPEED_KT, start=(13.0, 17.0, 4.0, 4.0, 20.0, 0.6)):
    """The unknowns of :data:`FITTED` (fuselage side area, fuselage pitching- and yawing-moment
    volumes, tail-rotor Lock number, fin lift slope and fin height) that make Y_v, M_w, N_theta0T,
    N_v, N_r and L_r equal Padfield's at one speed (scipy's ``root`` on the six relative errors).
    Every other derivative, speed and mode is a prediction.

    N_v and N_r are fitted together because a fin alone cannot give both: N'_r / N'_v is its lever
    arm only where nothing else yaws with sideslip, and Padfield's is longer than the tail's
    (:func:`implied_fuselage_yaw_volume`). With N_v alone, the fin's slope took the part of the
    fuselage's unstable yaw moment and came out 1.3 per rad, with the yaw damping 31 % short.

    Returns
    -------
    dict
        ``{parameter: value}`` for :data:`FITTED`.
    """
    from scipy.optimize import root

    pa, pb, _ = padfield_matrices(speed_kt * KNOT, model.reference_matrices())
    target = principal(pa, pb)

    def errors(values):
        trial = model.with_values(**dict(zip(FITTED, values)))
        point = trim_sixdof(trial, speed_kt * KNOT)
        ours = principal(*trial.jacobians(point.state, point.controls))
        return [(ours[d] - target[d]) / abs(target[d]) for d in FITTED.values()]

    solution = root(errors, list(start), method="hybr", options={"xtol": 1e-10})
    if not solution.success:
        raise RotorcueError(f"fit of {list(FITTED)} at {speed_kt} kt did not converge: {solution.message}")
    return {name: float(value) for name, value in zip(FITTED, solution.x)}


def reduced_to_3dof_physics(model):
    """The model stripped to the 3-DOF physics: no tail rotor, fin, tailplane or fuselage forces,
    no twist, shaft tilt, hub offset, profile drag or hub spring (lambda_beta = 1); trim it with
    ``trim_sixdof(..., longitudinal=True)``."""
    return main_rotor_only(model).with_values(
        spring_on=0.0,
        blade_twist=0.0,
        shaft_forward_tilt=0.0,
        hub_forward_offset=0.0,
        flap_frequency_ratio_squared=1.0,
        profile_drag_delta0=0.0,
        profile_drag_delta2=0.0,
    )
