"""Report ``heli-trim-derivatives``: trim, derivatives and modes against Padfield (reference ch. 3)."""
import numpy as np

from .. import plots
from ..heli.analysis import analytic_trim_residual, build_model, derivative_report, drag_area_for_cyclic
from ..heli.model import HelicopterModel
from ..heli.linearise import linearise
from ..heli.padfield import KNOT, padfield_longitudinal_eigenvalues
from ..heli.simulate import cyclic_block_response
from ..heli.trim import MAX_ADVANCE_RATIO, analytic_trim, numeric_trim

PADFIELD_SPEEDS_KT = (0, 20, 40, 60, 80, 100, 120)  # 140 kt is beyond mu = 0.3 for this rotor


def _valid_mu(residual, threshold=0.05):
    return max(r["mu"] for r in residual if abs(r["u_dot"]) < threshold and abs(r["w_dot"]) < threshold)


def _trim_end(report, model, numeric_end, analytic_end, speeds):
    """The mu = 0.3 end of reference Fig. 3-7 against its text's "up to 4 deg"."""
    area = drag_area_for_cyclic(model, numeric_end.speed_m_s, np.radians(4.0))
    small = HelicopterModel(model.params.with_values(drag_area=area))
    report.text(
        f"At the mu = {numeric_end.mu:.1f} end of the curve the exact trim needs theta1c = "
        f"{report.fact('theta1c_numeric_mu03', np.degrees(numeric_end.theta1c_rad), '{:.2f}')} deg (analytic "
        f"{report.fact('theta1c_analytic_mu03', np.degrees(analytic_end.theta1c_rad), '{:.2f}')} deg) with the drag "
        f"the reference states (C_D {model.params.drag_coefficient:g} on the disc area, "
        f"{model.params.drag_area:.1f} m^2), not the \"up to 4 deg\" of its text. Reaching 4 deg needs a drag area "
        f"of {report.fact('drag_area_for_4deg_m2', area, '{:.2f}')} m^2, and with that the analytic trim stays below "
        f"the otolith threshold up to mu = {report.fact('analytic_trim_valid_mu_4deg', _valid_mu(analytic_trim_residual(small, speeds)), '{:.2f}')}, "
        "not the reference's 0.2: no single drag area gives both its \"up to 4 deg\" and its \"valid up to "
        "mu = 0.2\" (DESIGN section 11). Drag acts against the air-relative velocity (-D u/V, -D w/V); in "
        "level trim that is the reference's -D (cos theta, sin theta), so these trims are the reference's "
        "equations.")


def build(report, quick=False, progress=None):
    """Fill ``report`` (a :class:`ReportBuilder`)."""
    model, hub = build_model(), build_model(hub_stiffness=True)
    tip = model.params.tip_speed
    speeds = np.linspace(0, MAX_ADVANCE_RATIO * tip, 7 if quick else 16)
    analytic = [analytic_trim(model, s) for s in speeds]
    numeric = [numeric_trim(model, s) for s in speeds]
    at_02 = numeric_trim(model, 0.2 * tip), analytic_trim(model, 0.2 * tip)
    report.text("Trim, linearisation and eigenmotions of the 3-DOF Lynx, against Padfield's Helisim Lynx. "
                "Derivatives are per unit mass or inertia (Padfield's normalisation), longitudinal cyclic "
                "positive forward (Padfield's theta1s with the sign flipped).")
    report.figure("trim.png", lambda p: plots.plot_trim(analytic, numeric, p),
                  "Reference Fig. 3-7: trimmed controls, flapping and pitch against mu, the reference's analytic "
                  "trim (dashed) and rotorcue's exact trim (solid). They agree below mu = 0.1 and part beyond "
                  f"0.2, as the reference notes: at mu = 0.2 theta1c is {report.fact('theta1c_numeric_mu02', np.degrees(at_02[0].theta1c_rad), '{:.2f}')} deg exact and "
                  f"{report.fact('theta1c_analytic_mu02', np.degrees(at_02[1].theta1c_rad), '{:.2f}')} deg analytic. "
                  "The reference's figure is not in its text, so its curves cannot be overlaid.")
    report.table("trim.csv", [p.as_dict() for p in analytic + numeric],
                 ["method", "speed_m_s", "mu", "theta0_rad", "theta1c_rad", "pitch_rad", "a1_rad", "residual"],
                 "Trim points behind the figure; residual is max |du, dw, dq| of the nonlinear model.")
    residual = analytic_trim_residual(model, speeds)
    report.figure("trim_residual.png", lambda p: plots.plot_trim_residual(residual, p),
                  "Reference Fig. 3-8: what the analytic trim leaves unbalanced in the nonlinear model, against "
                  "the 0.05 m/s^2 otolith threshold. It stays below it up to mu = "
                  f"{report.fact('analytic_trim_valid_mu', _valid_mu(residual), '{:.2f}')} "
                  "on this grid (the reference: 0.2); the exact trim's residual is below 1e-9 everywhere.")
    _trim_end(report, model, numeric[-1], analytic[-1], speeds)
    rows = []
    for kt in PADFIELD_SPEEDS_KT:
        for variant, m in (("reference", model), ("hub stiffness", hub)):
            r = derivative_report(m, kt * KNOT, compare_padfield=True)
            rows.append({"speed_kt": kt, "model": variant, **r["stability"], **r["control"]})
            if variant == "reference":
                rows.append({"speed_kt": kt, "model": "Padfield", **r["padfield"]["stability"],
                             **r["padfield"]["control"]})
        if progress:
            progress()
    hover = {row["model"]: row for row in rows if row["speed_kt"] == 0}
    names = ["Xu", "Xw", "Xq", "Zu", "Zw", "Zq", "Mu", "Mw", "Mq", "X_theta0", "X_theta1c", "Z_theta0",
             "Z_theta1c", "M_theta0", "M_theta1c"]
    report.text("## Derivatives against Padfield (reference Tables 3-2, 3-3)")
    report.table("derivatives.csv", rows, ["speed_kt", "model"] + names,
                 "Stability and control derivatives at Padfield's speeds (140 kt lies beyond mu = 0.3). The "
                 "reference's Table 3-3 compares its cyclic with Padfield's lateral theta1c; here the partner is "
                 "-theta1s (DESIGN section 11).", fmt="{:.4g}")
    report.text(
        f"In hover Zw is {report.fact('Zw_hover', hover['reference']['Zw'])} against Padfield's "
        f"{report.fact('Zw_padfield', hover['Padfield']['Zw'])} (reference Table 3-2: -0.27) and Z_theta0 "
        f"{report.fact('Ztheta0_hover', hover['reference']['Z_theta0'])} against "
        f"{report.fact('Ztheta0_padfield', hover['Padfield']['Z_theta0'])}: the inflow model carries heave. "
        f"Mq is {report.fact('Mq_hover', hover['reference']['Mq'])} and M_theta1c "
        f"{report.fact('Mtheta1c_hover', hover['reference']['M_theta1c'])} (reference: -0.25, -3.88) against "
        f"Padfield's {report.fact('Mq_padfield', hover['Padfield']['Mq'])} and "
        f"{report.fact('Mtheta1c_padfield', hover['Padfield']['M_theta1c'])}; the spring-less hinge is the gap: "
        f"with the hub stiffness the model gives {report.fact('Mq_hub', hover['hub stiffness']['Mq'])} and "
        f"{report.fact('Mtheta1c_hub', hover['hub stiffness']['M_theta1c'])}. X_theta1c is "
        f"{report.fact('Xtheta1c_hover', hover['reference']['X_theta1c'])} against -X_theta1s = "
        f"{report.fact('Xtheta1c_padfield', hover['Padfield']['X_theta1c'])} (the reference's 9.81 vs 2 "
        "compared it with lateral cyclic). X_theta0 and M_theta0 are zero here because the hub sits above the "
        "c.g. with the shaft vertical; Padfield's shaft tilt and offset give them.")
    eig_speeds = np.linspace(0, 60, 7 if quick else 13)
    eig = [derivative_report(model, s) for s in eig_speeds]
    phugoid0 = next(m for m in eig[0]["modes"] if m["mode"] == "phugoid")
    report.figure("eigenvalues.png", lambda p: plots.plot_eigenvalues(eig, p),
                  "Reference Fig. 3-10: eigenvalues from hover to 60 m/s. The phugoid stays unstable (hover: "
                  f"{report.fact('phugoid_real_hover', phugoid0['eigenvalue'][0])} "
                  f"+/- {report.fact('phugoid_imag_hover', phugoid0['eigenvalue'][1])}j 1/s, period "
                  f"{report.fact('phugoid_period_hover', phugoid0['period_s'], '{:.1f}')} s); pitch and heave "
                  "subsidences are stable, as the reference found.")
    padfield_eig = [{"speed_kt": kt, "source": source, "eigenvalues": ", ".join(
        f"{z.real:.3f}{z.imag:+.3f}j" for z in sorted(values, key=lambda z: (z.real, z.imag)))}
        for kt in PADFIELD_SPEEDS_KT
        for source, values in (("rotorcue", np.array([complex(*e) for e in derivative_report(model, kt * KNOT)["eigenvalues"]])),
                               ("Padfield (longitudinal subset)", padfield_longitudinal_eigenvalues(kt)))]
    report.table("eigenvalues_vs_padfield.csv", padfield_eig, ["speed_kt", "source", "eigenvalues"],
                 "Eigenvalues against Padfield's longitudinal subset (lateral coupling cut). Padfield's pitch "
                 "damping (Mq about -2 against -0.25) makes his short-period roots much faster.")
    report.table("modes.csv", [{"speed_m_s": r["speed_m_s"], **m, "eigenvalue": f"{m['eigenvalue'][0]:.4f} "
                                f"+/- {m['eigenvalue'][1]:.4f}j"} for r in eig for m in r["modes"]],
                 ["speed_m_s", "mode", "eigenvalue", "frequency_rad_s", "damping"], "Named modes.")
    point = numeric_trim(model, 0.0)
    response = cyclic_block_response(model, point, linearise(model, point))
    every = 100  # samples: one row per second
    report.table("phugoid.csv", [{"time_s": float(response["time"][k]), "theta1c_rad": float(response["theta1c"][k]),
                                  "u_nonlinear": float(response["nonlinear"]["u"][k]),
                                  "u_linear": float(response["linear"]["u"][k]),
                                  "theta_nonlinear": float(response["nonlinear"]["theta"][k]),
                                  "theta_linear": float(response["linear"]["theta"][k])}
                                 for k in range(0, len(response["time"]), every)],
                 ["time_s", "theta1c_rad", "u_nonlinear", "u_linear", "theta_nonlinear", "theta_linear"],
                 "The block response, one row per second.")
    report.figure("phugoid.png", lambda p: plots.plot_cyclic_block(response, p),
                  "Reference Fig. 3-11: a 0.5 deg, 1 s forward-cyclic block from hover, linear (dashed) and "
                  "nonlinear (solid). They agree while the motion is small and part as the pitch grows past "
                  "20 deg, as the reference found: the largest nonlinear pitch in 30 s is "
                  f"{report.fact('pitch_peak_nonlinear', np.degrees(np.max(np.abs(response['nonlinear']['theta']))), '{:.1f}')} deg, "
                  f"the linear model's {report.fact('pitch_peak_linear', np.degrees(np.max(np.abs(response['linear']['theta']))), '{:.1f}')} deg.")
