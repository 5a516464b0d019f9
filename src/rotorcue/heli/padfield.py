"""Padfield's Helisim Lynx derivatives, mapped to rotorcue's conventions.

Mapping (docs/design.md §3 and §11):

* Both models take Padfield's controls: theta1s is longitudinal cyclic, positive aft
  (nose-up), so his B columns compare one to one. (The reference's theta1c, positive forward,
  is -theta1s; Padfield's own theta1c is LATERAL cyclic and has no partner in the 3-DOF model.)
* Padfield's A matrix holds (Xq - We) and (Zq + Ue) in the q column; we add back
  the kinematic terms with Ue = V cos(Theta_e), We = V sin(Theta_e), level flight,
  Theta_e read from the theta column (X_theta = -g cos Theta_e, Z_theta = -g sin Theta_e).
"""

import math

import numpy as np

from ..config import default_path, load_json
from ..errors import RotorcueError

KNOT = 0.514444  # m/s
AXIS_NOTES = (
    "Padfield's Helisim uses fuselage-reference body axes with the shaft tilted forward and the hub "
    "offset from the c.g., a flapping rotor with hub stiffness, tail plane and fuselage aerodynamics; "
    "rotorcue's axes are shaft-aligned with the hub above the c.g. Trim attitude differs, so X and Z "
    "derivatives mix by the attitude difference.",
    "Cyclic: Padfield's theta1s (longitudinal, positive aft) in both; the reference's theta1c = -theta1s.",
    "Kinematic terms removed from Padfield's q column: Xq = A[X,q] + We, Zq = A[Z,q] - Ue.",
)


def load_padfield(path=None):
    """Padfield's Lynx A/B matrices (``models/padfield_lynx.json``)."""
    return load_json(default_path("padfield_lynx.json") if path is None else path)


SPEED_TOLERANCE = 0.05  # m/s: how close a speed must be to one Padfield tabulates


def tabulated_speed_kt(speed_m_s, data=None):
    """Padfield's tabulated speed (kt) within 0.05 m/s of ``speed_m_s``, or an error listing them."""
    data = data or load_padfield()
    speeds = np.array(data["speeds_kt"], dtype=float)
    k = int(np.argmin(np.abs(speeds * KNOT - speed_m_s)))
    if abs(speeds[k] * KNOT - speed_m_s) > SPEED_TOLERANCE:
        listed = ", ".join(f"{v * KNOT:.3f} ({v:g} kt)" for v in speeds)
        raise RotorcueError(
            f"--compare padfield: speed = {speed_m_s:g} m/s is not a speed Padfield tabulates; "
            f"valid: within {SPEED_TOLERANCE} m/s of {listed} m/s"
        )
    return int(speeds[k])


def padfield_derivatives(speed_m_s, data=None):
    """Padfield's longitudinal derivatives at the tabulated speed within 0.05 m/s of ``speed_m_s``
    (:func:`tabulated_speed_kt`; another speed is an error).

    Parameters
    ----------
    speed_m_s : float
        Airspeed in m/s.
    data : dict, optional
        Loaded Padfield file (default: the packaged one).

    Returns
    -------
    dict
        ``speed_kt``, ``speed_m_s``, ``pitch_rad`` (Theta_e), ``stability`` and
        ``control`` dicts with rotorcue's names and sign conventions.
    """
    data = data or load_padfield()
    speed_kt = tabulated_speed_kt(speed_m_s, data)
    a = np.array(data["A"][str(speed_kt)])
    b = np.array(data["B"][str(speed_kt)])
    states, controls = data["state_order"], data["control_order"]
    row = {"X": 0, "Z": 1, "M": 2}
    col = {name: states.index(name) for name in ("u", "w", "q", "theta")}
    g_cos, g_sin = -a[row["X"], col["theta"]], -a[row["Z"], col["theta"]]
    pitch = math.atan2(g_sin, g_cos)
    v = speed_kt * KNOT
    kinematic = {"X": v * math.sin(pitch), "Z": -v * math.cos(pitch), "M": 0.0}
    stability = {}
    for axis in ("X", "Z", "M"):
        for var in ("u", "w", "q"):
            value = a[row[axis], col[var]]
            stability[f"{axis}{var}"] = float(value + (kinematic[axis] if var == "q" else 0.0))
    i_theta0, i_theta1s = controls.index("theta0"), controls.index("theta1s")
    control = {}
    for axis in ("X", "Z", "M"):
        control[f"{axis}_theta0"] = float(b[row[axis], i_theta0])
        control[f"{axis}_theta1s"] = float(b[row[axis], i_theta1s])
    return {"speed_kt": speed_kt, "speed_m_s": v, "pitch_rad": pitch, "stability": stability, "control": control}


def padfield_longitudinal_eigenvalues(speed_kt, data=None):
    """Eigenvalues of Padfield's longitudinal subset (u, w, q, theta rows and columns of A),
    the lateral coupling cut, for comparison with the 3-DOF model's modes."""
    data = data or load_padfield()
    a = np.array(data["A"][str(int(speed_kt))])
    index = [data["state_order"].index(name) for name in ("u", "w", "q", "theta")]
    return np.linalg.eigvals(a[np.ix_(index, index)])
