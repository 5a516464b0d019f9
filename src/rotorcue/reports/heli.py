"""Report ``heli-trim-derivatives``: trim, derivatives and modes against Padfield (reference ch. 3)."""

import numpy as np

from .. import plots
from ..heli.analysis import analytic_trim_residual, derivative_report, drag_area_for_cyclic
from ..heli.helicopter import helicopter
from ..heli.linearise import linearise
from ..heli.padfield import KNOT, padfield_longitudinal_eigenvalues
from ..heli.simulate import cyclic_block_response
from ..heli.trim import MAX_ADVANCE_RATIO, analytic_trim, numeric_trim

PADFIELD_SPEEDS_KT = (0, 20, 40, 60, 80, 100, 120)  # 140 kt is beyond mu = 0.3 for this rotor


def _valid_mu(residual, threshold=0.05):
    return max(r["mu"] for r in residual if abs(r["u_dot"]) < threshold and abs(r["w_dot"]) < threshold)


def _valid_mu_pitch(residual):
    """The largest mu up to which (from hover) the pitch residual stays below the canals' lower threshold."""
    from ..cueing.vestibular import ANGULAR_ACCELERATION_THRESHOLD

    valid = 0.0
    for r in sorted(residual, key=lambda r: r["mu"]):
        if abs(r["q_dot"]) >= ANGULAR_ACCELERATION_THRESHOLD[0]:
            break
        valid = r["mu"]
    return valid


def _reference_cyclic(control):
    """Control derivatives in the reference's forward cyclic theta1c = -theta1s, as its Tables
    3-2 and 3-3 quote them (the models' control is Padfield's theta1s)."""
    return {
        name.replace("theta1s", "theta1c"): -value if name.endswith("theta1s") else value
        for name, value in control.items()
    }


def _trim_end(report, model, numeric_end, analytic_end, speeds):
    """The mu = 0.3 end of reference Fig. 3-7 against its text's "up to 4 deg"."""
    area = drag_area_for_cyclic(model, numeric_end.speed_m_s, np.radians(4.0))
    small = model.with_values(drag_area=area)
    report.text(
        f"At the mu = {numeric_end.mu:.1f} end of the curve the exact trim needs theta1c = "
        f"{report.fact('theta1c_numeric_mu03', np.degrees(numeric_end.theta1c_rad), '{:.2f}')} deg (analytic "
        f"{report.fact('theta1c_analytic_mu03', np.degrees(analytic_end.theta1c_rad), '{:.2f}')} deg) with the drag "
        f"the reference states (C_D {model.params.drag_coefficient:g} on the disc area, "
        f'{model.params.drag_area:.1f} m^2), not the "up to 4 deg" of its text. Reaching 4 deg needs a drag area '
        f"of {report.fact('drag_area_for_4deg_m2', area, '{:.2f}')} m^2, and with that the analytic trim stays below "
        f"the otolith threshold up to mu = {report.fact('analytic_trim_valid_mu_4deg', _valid_mu(analytic_trim_residual(small, speeds)), '{:.2f}')}, "
        'not the reference\'s 0.2: no single drag area gives both its "up to 4 deg" and its "valid up to '
        'mu = 0.2" (docs/design.md §11). Drag acts against the air-relative velocity (-D u/V, -D w/V); in '
        "level trim that is the reference's -D (cos theta, sin theta), so these trims are the reference's "
        "equations."
    )


def build(report, quick=False, progress=None):
    """Fill ``report`` (a :class:`ReportBuilder`)."""
    model, hub = helicopter(), helicopter(hub_stiffness=True)
    tip = model.params.tip_speed
    speeds = np.linspace(0, MAX_ADVANCE_RATIO * tip, 7 if quick else 16)
    analytic = [analytic_trim(model, s) for s in speeds]
    numeric = [numeric_trim(model, s) for s in speeds]
    at_02 = numeric_trim(model, 0.2 * tip), analytic_trim(model, 0.2 * tip)
    report.text(
        "Trim, linearisation and eigenmotions of the 3-DOF Lynx, against Padfield's Helisim Lynx. "
        "Derivatives are per unit mass or inertia (Padfield's normalisation); the tables quote "
        "longitudinal cyclic as the reference does, positive forward (theta1c = -theta1s, Padfield's "
        "theta1s being the models' control)."
    )
    report.figure(
        "trim.png",
        lambda p: plots.save(plots.draw_trim(analytic, numeric), p),
        "Reference Fig. 3-7: trimmed controls, flapping and pitch against mu, the reference's analytic "
        "trim (dashed) and rotorcue's exact trim (solid); the flapping a1 equals theta1c in this model's trim "
        "(eq. 3-17), so it is drawn as markers on the cyclic. They agree below mu = 0.1 and part beyond "
        f"0.2, as the reference notes: at mu = 0.2 theta1c is {report.fact('theta1c_numeric_mu02', np.degrees(at_02[0].theta1c_rad), '{:.2f}')} deg exact and "
        f"{report.fact('theta1c_analytic_mu02', np.degrees(at_02[1].theta1c_rad), '{:.2f}')} deg analytic. "
        "The reference's figure is not in its text, so its curves cannot be overlaid.",
    )
    report.table(
        "trim.csv",
        [{**p.as_dict(), "theta1c_rad": p.theta1c_rad} for p in analytic + numeric],
        ["method", "speed_m_s", "mu", "theta0_rad", "theta1c_rad", "pitch_rad", "a1_rad", "residual"],
        "Trim points behind the figure; residual is max |du, dw, dq| of the nonlinear model.",
    )
    residual = analytic_trim_residual(model, speeds)
    report.figure(
        "trim_residual.png",
        lambda p: plots.save(plots.draw_trim_residual(residual), p),
        "Reference Fig. 3-8: what the analytic trim leaves unbalanced in the nonlinear model, the surge and "
        "heave accelerations against the 0.05 m/s^2 otolith threshold and the pitch acceleration against the "
        "canals' (their 0.1-0.5 deg/s rate thresholds as sustained accelerations, rotorcue.cueing.vestibular). "
        "The translational residuals stay below the otolith's up to mu = "
        f"{report.fact('analytic_trim_valid_mu', _valid_mu(residual), '{:.2f}')} "
        "on this grid (the reference: 0.2); the pitch residual stays below the canals' lower threshold up to mu = "
        f"{report.fact('analytic_trim_valid_mu_pitch', _valid_mu_pitch(residual), '{:.2f}')}; the exact trim's "
        "residual is below 1e-9 everywhere.",
    )
    _trim_end(report, model, numeric[-1], analytic[-1], speeds)
    rows = []
    for kt in PADFIELD_SPEEDS_KT:
        for variant, m in (("reference", model), ("hub stiffness", hub)):
            r = derivative_report(m, kt * KNOT, compare_padfield=True)
            rows.append({"speed_kt": kt, "model": variant, **r["stability"], **_reference_cyclic(r["control"])})
            if variant == "reference":
                rows.append(
                    {
                        "speed_kt": kt,
                        "model": "Padfield",
                        **r["padfield"]["stability"],
                        **_reference_cyclic(r["padfield"]["control"]),
                    }
                )
        if progress:
            progress()
    hover = {row["model"]: row for row in rows if row["speed_kt"] == 0}
    names = [
        "Xu",
        "Xw",
        "Xq",
        "Zu",
        "Zw",
        "Zq",
        "Mu",
        "Mw",
        "Mq",
        "X_theta0",
        "X_theta1c",
        "Z_theta0",
        "Z_theta1c",
        "M_theta0",
        "M_theta1c",
    ]
    report.text("## Derivatives against Padfield (reference Tables 3-2, 3-3)")
    report.table(
        "derivatives.csv",
        rows,
        ["speed_kt", "model"] + names,
        "Stability and control derivatives at Padfield's speeds (140 kt lies beyond mu = 0.3), the "
        "cyclic in the reference's theta1c (forward, = -theta1s, as its tables quote it; the models "
        "take Padfield's theta1s). The reference's Table 3-3 compares its cyclic with Padfield's "
        "lateral theta1c; here the partner is -theta1s (docs/design.md §11).",
        fmt="{:.4g}",
    )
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
        "c.g. with the shaft vertical; Padfield's shaft tilt and offset give them."
    )
    eig_speeds = np.linspace(0, 60, 7 if quick else 13)
    eig = [derivative_report(model, s) for s in eig_speeds]
    phugoid0 = next(m for m in eig[0]["modes"] if m["mode"] == "phugoid")
    report.figure(
        "eigenvalues.png",
        lambda p: plots.save(plots.draw_eigenvalues(eig), p),
        "Reference Fig. 3-10: eigenvalues from hover to 60 m/s. The phugoid stays unstable (hover: "
        f"{report.fact('phugoid_real_hover', phugoid0['eigenvalue'][0])} "
        f"+/- {report.fact('phugoid_imag_hover', phugoid0['eigenvalue'][1])}j 1/s, period "
        f"{report.fact('phugoid_period_hover', phugoid0['period_s'], '{:.1f}')} s); pitch and heave "
        "subsidences are stable, as the reference found.",
    )
    padfield_eig = [
        {
            "speed_kt": kt,
            "source": source,
            "eigenvalues": ", ".join(
                f"{z.real:.3f}{z.imag:+.3f}j" for z in sorted(values, key=lambda z: (z.real, z.imag))
            ),
        }
        for kt in PADFIELD_SPEEDS_KT
        for source, values in (
            ("rotorcue", np.array([complex(*e) for e in derivative_report(model, kt * KNOT)["eigenvalues"]])),
            ("Padfield (longitudinal subset)", padfield_longitudinal_eigenvalues(kt)),
        )
    ]
    report.table(
        "eigenvalues_vs_padfield.csv",
        padfield_eig,
        ["speed_kt", "source", "eigenvalues"],
        "Eigenvalues against Padfield's longitudinal subset (lateral coupling cut). Padfield's pitch "
        "damping (Mq about -2 against -0.25) makes his short-period roots much faster.",
    )
    report.table(
        "modes.csv",
        [
            {"speed_m_s": r["speed_m_s"], **m, "eigenvalue": f"{m['eigenvalue'][0]:.4f} +/- {m['eigenvalue'][1]:.4f}j"}
            for r in eig
            for m in r["modes"]
        ],
        ["speed_m_s", "mode", "eigenvalue", "frequency_rad_s", "damping"],
        "Named modes.",
    )
    point = numeric_trim(model, 0.0)
    response = cyclic_block_response(model, point, linearise(model, point))
    every = 100  # samples: one row per second
    report.table(
        "phugoid.csv",
        [
            {
                "time_s": float(response["time"][k]),
                "theta1c_rad": float(response["theta1c"][k]),
                "u_nonlinear": float(response["nonlinear"]["u"][k]),
                "u_linear": float(response["linear"]["u"][k]),
                "theta_nonlinear": float(response["nonlinear"]["theta"][k]),
                "theta_linear": float(response["linear"]["theta"][k]),
            }
            for k in range(0, len(response["time"]), every)
        ],
        ["time_s", "theta1c_rad", "u_nonlinear", "u_linear", "theta_nonlinear", "theta_linear"],
        "The block response, one row per second.",
    )
    nonlinear, linear = np.degrees(response["nonlinear"]["theta"]), np.degrees(response["linear"]["theta"])
    apart = np.flatnonzero(np.abs(nonlinear - linear) > 1.0)
    parting = (
        f"They stay within 1 deg of each other until "
        f"{report.fact('pitch_part_time_s', response['time'][apart[0]], '{:.1f}')} s (pitch "
        f"{report.fact('pitch_part_deg', nonlinear[apart[0]], '{:.1f}')} deg) and differ by at most "
        f"{report.fact('pitch_largest_gap_deg', np.max(np.abs(nonlinear - linear)), '{:.1f}')} deg in 30 s"
        if apart.size
        else "They stay within 1 deg of each other for the whole 30 s"
    )
    report.figure(
        "phugoid.png",
        lambda p: plots.save(plots.draw_cyclic_block(response), p),
        "Reference Fig. 3-11: a 0.5 deg, 1 s forward-cyclic block from hover, linear (dashed) and "
        f"nonlinear (solid). {parting}; the largest pitch is "
        f"{report.fact('pitch_peak_nonlinear', np.max(np.abs(nonlinear)), '{:.1f}')} deg nonlinear and "
        f"{report.fact('pitch_peak_linear', np.max(np.abs(linear)), '{:.1f}')} deg linear. The reference has "
        "them parting after 20 s, once the pitch passes -20 deg.",
    )
    aircraft = _bo105_section(report, _sixdof_section(report, progress), progress)
    _inflow_section(report, aircraft, progress)


# Padfield's Bo105 fuselage yaw moment dN_f/dbeta (N m/rad) at his reference speed (m/s), from his
# fuselage polynomials (models/bo105.toml, fuselage_yaw_volume's source), which the file leaves out.
BO105_FUSELAGE_YAW, FUSELAGE_REFERENCE_SPEED = -10028.0, 30.48

# Why the largest remaining disagreements remain: the physical term responsible, measured by the
# section below where it can be (the text quotes only measured numbers).
_CAUSES = {
    "Lr": "at 0 and 20 kt the rolling moment per yaw rate L'_r, low there mostly by the main rotor's share (its hub "
    "ahead of the c.g. moving sideways with yaw rate), which Padfield's L_r, a small difference of two large "
    "terms (I_zz L'_r + I_xz N'_r over det), magnifies; at speed, with the fuselage's yaw moment and the "
    "fin's height fitted, it is his (the lateral moments split in the Bo105 section below)",
    "Nv": "at 0 and 20 kt the roll moment with sideslip L'_v, which the product of inertia carries into "
    "Padfield's N_v; the yaw moment itself is nearly his (the lateral moments split in the Bo105 section below)",
    "Xw": "the main rotor's X force with w, nearly all of rotorcue's X_w (the budget; the fuselage's share "
    "is small): the H force and the thrust's tilt as the inflow changes, which Helisim resolves in hub-wind "
    "axes with its own H-force terms",
    "Zu": "the rotor's Z force with speed near its minimum, where both values are small and a small absolute "
    "difference is a large relative one",
    "X_theta1s": "the rotor's in-plane (H) force under cyclic: rotorcue resolves blade-element in-plane forces in "
    "shaft axes, Helisim in hub-wind axes with its own H-force terms",
    "Lv": "lateral flapping with sideslip at low speed: the uniform inflow gives too little of it and Pitt-Peters' "
    "first harmonics too much (the inflow section below), so Helisim's inflow lies between the two",
}


def _sixdof_section(report, progress=None):
    """The 6-DOF Lynx against Padfield's Helisim matrices, 0-140 kt; returns the reports (per speed)."""
    from ..heli.helicopter import helicopter
    from ..heli.sixdof_analysis import (
        FIT_SPEED_KT,
        FITTED,
        goal_summary,
        mode_errors,
        padfield_speeds_m_s,
        sixdof_report,
    )

    model = helicopter("lynx-6dof")
    reports = [sixdof_report(model, s, compare_padfield=True) for s in padfield_speeds_m_s(model.reference_matrices())]
    if progress:
        progress()
    hover, fast = reports[0], reports[-1]
    report.text("## The 6-DOF Lynx against Padfield's Helisim (0-140 kt)")
    report.text(
        "rotorcue's `lynx-6dof` model (`models/lynx_6dof.toml`): blade-element rotor with quasi-steady "
        "centre-spring flapping and Glauert's uniform inflow, tail rotor with delta-3, tailplane, fin and a "
        "fuselage, trimmed in straight and level flight and linearised exactly in Padfield's form. "
        f"The unknowns Padfield's table does not give ({', '.join(FITTED)}) are fitted at {FIT_SPEED_KT} kt only, "
        f"each to one derivative ({', '.join(FITTED.values())}); everything else is a prediction. The hover "
        f"trim attitudes come out at Theta_e {report.fact('sixdof_hover_theta_deg', np.degrees(hover['trim']['theta_rad']), '{:.2f}')} deg "
        f"and Phi_e {report.fact('sixdof_hover_phi_deg', np.degrees(hover['trim']['phi_rad']), '{:.2f}')} deg "
        "(Padfield's A matrix: 4.22 and -3.05 deg); at 140 kt Theta_e is "
        f"{report.fact('sixdof_140kt_theta_deg', np.degrees(fast['trim']['theta_rad']), '{:.2f}')} deg (Padfield: -3.60)."
    )
    report.figure(
        "sixdof_derivatives.png",
        lambda p: plots.save(plots.draw_padfield_derivatives(reports), p),
        "The principal derivatives against speed: rotorcue's 6-DOF Lynx (lines) and Padfield's Helisim (markers).",
    )
    report.figure(
        "sixdof_error_heatmap.png",
        lambda p: plots.save(plots.draw_error_heatmap(reports), p),
        "Relative error of each principal derivative at each of Padfield's speeds, %.",
    )
    report.figure(
        "sixdof_eigenvalues.png",
        lambda p: plots.save(plots.draw_eigenvalues_6dof(reports), p),
        "Eigenvalues of both models over 0-140 kt (dark to light).",
    )
    goals = goal_summary(reports)
    report.table(
        "sixdof_goals.csv",
        goals,
        GOAL_COLUMNS,
        "The goals per speed: fraction of the rotor-dominated derivatives (Zw, Z_theta0, Mq, M_theta1s, "
        "Lp, L_theta1c, X_theta1s) within 10 %, of all 22 principal derivatives within 25 %, of the six "
        "modes within 15 % (|lambda - lambda_P| / |lambda_P|), and what misses.",
        fmt="{:.2f}",
    )
    low = [g for g in goals if g["speed_kt"] <= 80]
    rotor_misses = "; ".join(f"{g['speed_kt']} kt {g['rotor_misses']}" for g in goals if g["rotor_misses"])
    report.text(
        "Rotor-dominated derivatives within 10 %: at "
        f"{report.fact('sixdof_rotor_speeds_met', sum(g['rotor_within_10pct'] == 1 for g in goals), '{:d}')} of "
        f"{len(goals)} speeds (misses: {rotor_misses or 'none'}). "
        f"All principal derivatives within 25 % at 0-80 kt: {report.fact('sixdof_all_low_fraction', min(g['all_within_25pct'] for g in low), '{:.2f}')} "
        "of them at the worst of those speeds. Modes within 15 %: "
        f"{report.fact('sixdof_modes_min_fraction', min(g['modes_within_15pct'] for g in goals), '{:.2f}')} to "
        f"{report.fact('sixdof_modes_max_fraction', max(g['modes_within_15pct'] for g in goals), '{:.2f}')} per speed; "
        "the spiral misses everywhere, the hover Dutch roll and phugoid too."
    )
    rows = []
    for r in reports:
        rows.append(
            {
                "speed_kt": r["speed_kt"],
                **{f"{k} [%]": 100 * v if v is not None else None for k, v in r["principal_error"].items()},
                **{f"{k} mode [%]": 100 * v for k, v in mode_errors(r).items()},
            }
        )
    report.table("sixdof_errors.csv", rows, list(rows[0]), "Every relative error, % (full table as CSV).", fmt="{:.1f}")
    _reduction(report)
    _misses(report, "the model", model, reports, goals, _CAUSES)
    return reports


_BO105_CAUSES = {
    "Mw": "the fuselage's pitching moment: rotorcue takes Padfield's fuselage slope dM_f/dalpha = 12752 N m/rad "
    "as its linear term (K_M = 22.4 m^3), and nothing in the model offsets it as much as Helisim's total M_w "
    "says something does (the fuselage in the rotor wake, its cubic terms, the tailplane's downwash)",
    "Mu": "the main rotor's speed stability (its share alone exceeds Padfield's total; the fuselage's is "
    "small): the disc flapping back with speed against the hub spring, not yet traced further",
    "Xw": _CAUSES["Xw"],
    "Lr": "the rolling moment per yaw rate L'_r and the yaw damping N'_r, both short at speed (the lateral "
    "moments split above), Padfield's L_r mixing the two through the product of inertia; the Bo105's fin "
    "height is a HEROES value (0.86 m), not Padfield's, and the fin sees no rotor wake in rotorcue",
    "Lv": _CAUSES["Lv"],
    "Nv": "at 0 and 20 kt mostly the roll moment with sideslip L'_v, too small, which the product of inertia "
    "carries into Padfield's N_v (the lateral moments split above); the yaw moment itself, the tail rotor's, is nearer his",
    "Zu": _CAUSES["Zu"],
    "N_theta0": "the yaw moment per collective, the main rotor's torque change less the tail rotor's "
    "response; not yet split between the two",
    "M_theta0": "the collective's pitching moment near the hover, where the rotor's and the tailplane's "
    "shares nearly cancel (the budget): the tailplane's comes through the rotor's downwash on it, whose "
    "factor is an assumption (tailplane_wash_factor), and the rotor's is sensitive to the hub's fore and aft "
    "offset (x_cg read as for the Lynx)",
}


GOAL_COLUMNS = [
    "speed_kt",
    "rotor_within_10pct",
    "all_within_25pct",
    "modes_within_15pct",
    "rotor_misses",
    "all_misses",
    "mode_misses",
]


def _misses(report, who, model, reports, goals, causes):
    """Each principal derivative more than 25 % off somewhere: where, its worst speed with its
    budget there (the rotor's, the tail's and the fuselage's shares), its cause."""
    from ..heli.sixdof import trim_sixdof
    from ..heli.sixdof_analysis import derivative_budget

    misses = sorted({name for g in goals for name in g["all_misses"].split(", ") if name})
    report.text(
        f"Where {who} falls short, and why; each at its worst speed as the sum of its shares there (the main "
        "rotor with gravity and the kinematics, the tail: tail rotor, fin and tailplane, the fuselage; "
        "`sixdof_analysis.derivative_budget`):"
    )
    for name in misses:
        off = [r for r in reports if r["principal_error"][name] is None or r["principal_error"][name] > 0.25]
        worst = max(off, key=lambda r: r["principal_error"][name] or np.inf)
        budget = derivative_budget(model, trim_sixdof(model, worst["speed_m_s"]))
        report.text(
            f"- {name}, more than 25 % off at {', '.join(str(r['speed_kt']) for r in off)} kt (worst "
            f"{worst['speed_kt']} kt: rotorcue {worst['principal'][name]:.4g} = rotor {budget.rotor[name]:.4g} + "
            f"tail {budget.tail[name]:.4g} + fuselage {budget.fuselage[name]:.4g}; Padfield "
            f"{worst['padfield_principal'][name]:.4g}): {causes.get(name, 'not yet traced to one term')}."
        )


def _trim_attitudes(reports):
    """Trim Theta_e and Phi_e of rotorcue and those Padfield's A implies (X_theta = -g cos Theta_e,
    Z_theta = -g sin Theta_e cos Phi_e, theta-dot's r entry -sin Phi_e), deg, per speed."""
    rows = []
    for r in reports:
        pa = np.array(r["padfield_A"])
        rows.append(
            {
                "speed_kt": r["speed_kt"],
                "theta_deg": np.degrees(r["trim"]["theta_rad"]),
                "padfield_theta_deg": np.degrees(np.arctan2(-pa[1, 3], -pa[0, 3])),
                "phi_deg": np.degrees(r["trim"]["phi_rad"]),
                "padfield_phi_deg": np.degrees(-np.arcsin(pa[3, 7])),
            }
        )
    return rows


def _bo105_section(report, lynx, progress=None):
    """The Bo105 from Padfield's data alone, beside the Lynx (``lynx``: its reports), 0-140 kt."""
    import matplotlib.pyplot as plt

    from ..heli.helicopter import helicopter
    from ..heli.sixdof_analysis import goal_summary, padfield_speeds_m_s, sixdof_report

    model = helicopter("bo105")
    aircraft = {
        "lynx-6dof": lynx,
        "bo105": [
            sixdof_report(model, s, compare_padfield=True) for s in padfield_speeds_m_s(model.reference_matrices())
        ],
    }
    if progress:
        progress()
    bo105 = aircraft["bo105"]
    report.text("## The Bo105 from Padfield's data alone, beside the Lynx")
    report.text(
        "`--model bo105` (`models/bo105.toml`) is the same physics with the Bo105's data: Padfield's "
        "Appendix 4B as a public toolbox transcribes it, the Lock number and flap frequency derived from his "
        "blade data, the fuselage areas and pitching volume derived from his fuselage polynomials' linear "
        "terms (the rest of his fuselage data is not in the model: his yaw moment dN_f/dbeta = "
        f"{BO105_FUSELAGE_YAW:.0f} N m/rad, which disagrees with his own matrices (the lateral moments split "
        "below; the file's fuselage yaw volume is 0), his zero-incidence moment M_f(0) = -1191.8 N m, his "
        "fuselage lift and the cubic terms; with them the goals below fall, the design record's 6-DOF section "
        "says by how much and which terms). "
        "Nothing in it is fitted to his Helisim matrices, which are the comparison "
        "(`models/padfield_bo105.json`). Both aircraft turn anticlockwise (his hover roll attitudes are "
        "negative for both), so the rotation key is the same; a clockwise rotor is the exact mirror image."
    )
    goals = {name: goal_summary(reports) for name, reports in aircraft.items()}

    def mean(name, key):
        return float(np.mean([g[key] for g in goals[name]]))

    report.text(
        "Averaged over the eight speeds, rotor-dominated derivatives within 10 %: Bo105 "
        f"{report.fact('bo105_rotor_within_10pct', mean('bo105', 'rotor_within_10pct'), '{:.2f}')}, Lynx "
        f"{report.fact('lynx_rotor_within_10pct', mean('lynx-6dof', 'rotor_within_10pct'), '{:.2f}')}; all "
        f"principal derivatives within 25 %: Bo105 {report.fact('bo105_all_within_25pct', mean('bo105', 'all_within_25pct'), '{:.2f}')}, "
        f"Lynx {report.fact('lynx_all_within_25pct', mean('lynx-6dof', 'all_within_25pct'), '{:.2f}')}; modes "
        f"within 15 %: Bo105 {report.fact('bo105_modes_within_15pct', mean('bo105', 'modes_within_15pct'), '{:.2f}')}, "
        f"Lynx {report.fact('lynx_modes_within_15pct', mean('lynx-6dof', 'modes_within_15pct'), '{:.2f}')}. "
        "The rotor carries over (the hub spring's damping and the cyclic moments); what misses is the "
        "airframe, whose data enter only through linear terms."
    )

    def heat_maps(path):
        fig, axes = plt.subplots(1, 2, figsize=(13, 7))
        for ax, name in zip(axes, aircraft):
            plots.draw_error_heatmap(aircraft[name], ax=ax)
        plots.save(axes, path)

    report.figure(
        "bo105_lynx_heatmaps.png",
        heat_maps,
        "Relative error of each principal derivative at each of Padfield's speeds, %: the Lynx (left) and "
        "the Bo105 from data alone (right).",
    )
    report.figure(
        "bo105_derivatives.png",
        lambda p: plots.save(plots.draw_padfield_derivatives(bo105), p),
        "The Bo105's principal derivatives against speed: rotorcue (lines) and Padfield's Helisim (markers).",
    )
    report.figure(
        "bo105_eigenvalues.png",
        lambda p: plots.save(plots.draw_eigenvalues_6dof(bo105), p),
        "Eigenvalues of the Bo105, rotorcue and Padfield, over 0-140 kt (dark to light).",
    )
    report.table(
        "bo105_goals.csv",
        goals["bo105"],
        GOAL_COLUMNS,
        "The Bo105's goals per speed (as for the Lynx above) and what misses.",
        fmt="{:.2f}",
    )
    attitudes = _trim_attitudes(bo105)
    worst = max(attitudes[:6], key=lambda r: abs(r["theta_deg"] - r["padfield_theta_deg"]))
    report.table(
        "bo105_trim_attitudes.csv",
        attitudes,
        ["speed_kt", "theta_deg", "padfield_theta_deg", "phi_deg", "padfield_phi_deg"],
        "The Bo105's trim attitudes against those Padfield's A implies, deg.",
        fmt="{:.2f}",
    )
    report.text(
        "Trim attitudes: roll within "
        f"{report.fact('bo105_phi_worst_deg', max(abs(r['phi_deg'] - r['padfield_phi_deg']) for r in attitudes), '{:.2f}')} "
        "deg at every speed; pitch within "
        f"{report.fact('bo105_theta_worst_to_100kt_deg', abs(worst['theta_deg'] - worst['padfield_theta_deg']), '{:.2f}')} "
        "deg to 100 kt and "
        f"{report.fact('bo105_theta_140kt_deg', abs(attitudes[-1]['theta_deg'] - attitudes[-1]['padfield_theta_deg']), '{:.2f}')} "
        "deg off at 140 kt, where the fuselage's pitching moment (below) sets the attitude."
    )
    _lateral_moment_split(report, aircraft)
    _misses(report, "the Bo105", model, bo105, goals["bo105"], _BO105_CAUSES)
    return aircraft


LATERAL_COLUMNS = [
    "aircraft",
    "speed_kt",
    *(f"{who}{kind}_moment_{state}" for state in ("v", "r") for kind in ("roll", "yaw") for who in ("", "padfield_")),
]


def _lateral_moment_split(report, aircraft):
    """Padfield's A mixes the rolling and yawing moments through the product of inertia; split both
    aircraft's and his (:func:`~rotorcue.heli.sixdof_analysis.lateral_moments`) per v and per r at
    every speed, and say what the split shows about N_v at low speed and L_r and N_r at speed."""
    from ..heli.padfield import KNOT
    from ..heli.sixdof import trim_sixdof
    from ..heli.sixdof_analysis import (
        FIT_SPEED_KT,
        implied_fuselage_yaw_volume,
        lateral_moments,
        main_rotor_only,
        mixed_rates,
        sixdof_report,
    )
    from ..heli.sixdof_equations import STATES

    rows, params = [], {}
    for name, reports in aircraft.items():
        params[name] = p = helicopter(name).params
        for r in reports:
            row = {"aircraft": r["model"], "speed_kt": r["speed_kt"]}
            for who, a in (("", r["A"]), ("padfield_", r["padfield_A"])):
                rolling, yawing = lateral_moments(a, p)
                for state in ("v", "r"):
                    row[f"{who}roll_moment_{state}"] = rolling[STATES.index(state)]
                    row[f"{who}yaw_moment_{state}"] = yawing[STATES.index(state)]
            rows.append(row)
    report.table(
        "lateral_moments.csv",
        rows,
        LATERAL_COLUMNS,
        "The rolling and yawing moments themselves per side velocity (N s/m) and per yaw rate (N m s), "
        "rotorcue's and those in Padfield's A, which mixes them through the product of inertia "
        "(r-dot = (I_xz L + I_xx N) / det).",
        fmt="{:.4g}",
    )
    at = {(row["aircraft"], row["speed_kt"]): row for row in rows}
    lynx_reports, bo105_reports = aircraft.values()
    lynx_name, bo105_name = lynx_reports[0]["model"], bo105_reports[0]["model"]
    lynx_p, bo105_p = params.values()

    def off(row, key):
        return 100 * abs(row[key] - row[f"padfield_{key}"]) / abs(row[f"padfield_{key}"])

    lynx0, bo0 = at[(lynx_name, 0)], at[(bo105_name, 0)]
    lynx_at = {r["speed_kt"]: r for r in lynx_reports}
    report.text(
        "At 0 and 20 kt N_v is mostly not a yaw moment. Padfield's A gives r-dot per v, which through the "
        "product of inertia carries the roll moment L'_v (the rotor's flapping away from the sideslip) "
        "beside the yaw moment N'_v (the tail rotor's). In hover rotorcue's yaw moment is within "
        f"{report.fact('lynx_yaw_moment_v_hover_error_pct', off(lynx0, 'yaw_moment_v'), '{:.1f}')} % of his for "
        f"the Lynx and {report.fact('bo105_yaw_moment_v_hover_error_pct', off(bo0, 'yaw_moment_v'), '{:.0f}')} % "
        "for the Bo105; its roll moment is "
        f"{report.fact('lynx_roll_moment_v_hover_error_pct', off(lynx0, 'roll_moment_v'), '{:.0f}')} % and "
        f"{report.fact('bo105_roll_moment_v_hover_error_pct', off(bo0, 'roll_moment_v'), '{:.0f}')} % too small. "
        "With his L'_v and its own N'_v, the Lynx's hover N_v would be "
        f"{report.fact('lynx_nv_hover_with_padfield_roll', mixed_rates(lynx0['padfield_roll_moment_v'], lynx0['yaw_moment_v'], lynx_p)[1], '{:.4f}')} "
        f"(his {lynx_reports[0]['padfield_principal']['Nv']:.4f}, rotorcue's "
        f"{report.fact('lynx_nv_hover', lynx_reports[0]['principal']['Nv'], '{:.4f}')}) and the Bo105's "
        f"{report.fact('bo105_nv_hover_with_padfield_roll', mixed_rates(bo0['padfield_roll_moment_v'], bo0['yaw_moment_v'], bo105_p)[1], '{:.4f}')} "
        f"(his {bo105_reports[0]['padfield_principal']['Nv']:.4f}, rotorcue's "
        f"{report.fact('bo105_nv_hover', bo105_reports[0]['principal']['Nv'], '{:.4f}')}): the low-speed N_v "
        "miss is mostly the L_v miss (the inflow's, below), seen through the product of inertia."
    )
    fast = max(row["speed_kt"] for row in rows)
    lynx_fast, bo_fast, lynx80 = at[(lynx_name, fast)], at[(bo105_name, fast)], at[(lynx_name, 80)]

    def arm(row, who=""):
        return -row[f"{who}yaw_moment_r"] / row[f"{who}yaw_moment_v"]

    def volume(name, row, who=""):
        """The fuselage yaw volume (m^3) that one tail surface at the tail rotor's arm leaves."""
        p = params[name]
        point = trim_sixdof(helicopter(name), row["speed_kt"] * KNOT)
        return implied_fuselage_yaw_volume(
            row[f"{who}yaw_moment_v"],
            row[f"{who}yaw_moment_r"],
            p["tail_rotor_arm"],
            point.state[STATES.index("u")],
            p["air_density"],
        )

    lynx_key, bo105_key = aircraft
    hover = trim_sixdof(helicopter(lynx_key), 0.0)
    rotor_rolling, _ = lateral_moments(
        main_rotor_only(helicopter(lynx_key)).jacobians(hover.state, hover.controls)[0], lynx_p
    )
    tail_ratio = lynx_p["tail_rotor_height"] / lynx_p["tail_rotor_arm"]
    his_tail_share = -tail_ratio * lynx0["padfield_yaw_moment_r"]
    bo80 = at[(bo105_name, 80)]
    his_volume = -BO105_FUSELAGE_YAW / (0.5 * bo105_p["air_density"] * FUSELAGE_REFERENCE_SPEED**2)
    with_his = sixdof_report(helicopter(bo105_key).with_values(fuselage_yaw_volume=his_volume), fast * KNOT)
    report.text(
        "At speed, the yaw damping and the weathercock stiffness. A tail surface l aft of the c.g. gives both, "
        "N'_r = -l N'_v; a fuselage's unstable yaw moment -(1/2) rho K_N u v lowers N'_v and leaves N'_r, so "
        "where Padfield's lever arm -N'_r / N'_v is longer than the tail's, his fuselage has such a moment "
        "(`sixdof_analysis.implied_fuselage_yaw_volume`, which recovers a model's own K_N to 0.5 m^3). At "
        f"{fast} kt his lever arm is "
        f"{report.fact('lynx_padfield_yaw_arm_fast_m', arm(lynx_fast, 'padfield_'), '{:.1f}')} m for the Lynx, "
        f"whose tail rotor is {lynx_p['tail_rotor_arm']:.2f} m aft and its fin {lynx_p['fin_arm']:.2f} m: at the "
        "tail rotor's arm his Lynx matrices imply K_N = "
        f"{report.fact('lynx_padfield_fuselage_yaw_volume_80kt', volume(lynx_key, lynx80, 'padfield_'), '{:.1f}')} m^3 "
        f"at 80 kt and {report.fact('lynx_padfield_fuselage_yaw_volume_fast', volume(lynx_key, lynx_fast, 'padfield_'), '{:.1f}')} "
        f"m^3 at {fast} kt, nearly constant with speed as a fuselage's is. The Lynx file fits K_N to his N_r at "
        f"{FIT_SPEED_KT} kt ({lynx_p['fuselage_yaw_volume']:.1f} m^3) beside the fin's lift slope "
        f"({lynx_p['fin_lift_curve_slope']:.2f} per rad, fitted to N_v) and its height ({lynx_p['fin_height']:.2f} m, "
        "fitted to L_r); fitted to N_v alone, the fin's slope takes the fuselage's part and the yaw damping "
        "falls short (the design record's 6-DOF section). Its lever arm is then "
        f"{report.fact('lynx_yaw_arm_fast_m', arm(lynx_fast), '{:.1f}')} m at {fast} kt and its N'_r within "
        f"{report.fact('lynx_yaw_moment_r_80kt_error_pct', off(lynx80, 'yaw_moment_r'), '{:.0f}')} % of his at "
        f"80 kt. For the Bo105, his lever arm is "
        f"{report.fact('bo105_padfield_yaw_arm_fast_m', arm(bo_fast, 'padfield_'), '{:.1f}')} m at {fast} kt "
        f"(tail rotor {bo105_p['tail_rotor_arm']:.2f} m, fin {bo105_p['fin_arm']:.2f} m), and his matrices imply "
        f"K_N = {report.fact('bo105_padfield_fuselage_yaw_volume_80kt', volume(bo105_key, bo80, 'padfield_'), '{:.1f}')} m^3 "
        f"at 80 kt and {report.fact('bo105_padfield_fuselage_yaw_volume_fast', volume(bo105_key, bo_fast, 'padfield_'), '{:.1f}')} "
        f"m^3 at {fast} kt with its tail, while his own fuselage data (dN_f/dbeta = {BO105_FUSELAGE_YAW:.0f} N m/rad "
        f"at {FUSELAGE_REFERENCE_SPEED} m/s) are K_N = {report.fact('bo105_fuselage_yaw_volume_from_data', his_volume, '{:.1f}')} m^3. "
        f"With that, rotorcue's Bo105 N_v at {fast} kt is "
        f"{report.fact('bo105_nv_fast_with_padfield_fuselage_yaw', with_his['principal']['Nv'], '{:.4f}')} "
        f"against his {bo105_reports[-1]['padfield_principal']['Nv']:.4f}: his Bo105 fuselage data and his Bo105 "
        "matrices disagree, and the file leaves the moment out (K_N = 0; its source line says why). Padfield's "
        "L_r is p-dot per r, I_zz L'_r plus I_xz N'_r over det, two nearly cancelling terms: with its own L'_r "
        "and his N'_r the Lynx's L_r at 80 kt would be "
        f"{report.fact('lynx_lr_80kt_with_padfield_yaw', mixed_rates(lynx80['roll_moment_r'], lynx80['padfield_yaw_moment_r'], lynx_p)[0], '{:.4f}')} "
        f"(his {lynx_at[80]['padfield_principal']['Lr']:.4f}, rotorcue's "
        f"{report.fact('lynx_lr_80kt', lynx_at[80]['principal']['Lr'], '{:.4f}')}; its L'_r "
        f"{report.fact('lynx_roll_moment_r_80kt_error_pct', off(lynx80, 'roll_moment_r'), '{:.0f}')} % off his). "
        "In hover, where the yaw damping is his, the Lynx's L'_r is "
        f"{report.fact('lynx_roll_moment_r_hover_error_pct', off(lynx0, 'roll_moment_r'), '{:.0f}')} % low, and "
        "that is its hover L_r miss. A tail rotor's share is -N'_r times its height over its arm, "
        f"h_T / l_T = {tail_ratio:.3f}, and his whole L'_r is that share of his N'_r to "
        f"{report.fact('lynx_padfield_roll_moment_r_hover_tail_share_pct', 100 * abs(his_tail_share / lynx0['padfield_roll_moment_r'] - 1), '{:.1f}')} %, "
        f"leaving {lynx0['padfield_roll_moment_r'] - his_tail_share:.0f} N m s for his main rotor. rotorcue's main rotor adds "
        f"{report.fact('lynx_rotor_roll_moment_r_hover', rotor_rolling[STATES.index('r')], '{:.0f}')} N m s: its hub, "
        f"{lynx_p['hub_forward_offset']:.3f} m ahead of the c.g., moves sideways at x_h r, so the rotor's L'_v times "
        f"x_h ({rotor_rolling[STATES.index('v')] * lynx_p['hub_forward_offset']:.0f} N m s). His matrices show none "
        "of it; the model keeps it, as the rotor's kinematics."
    )


INFLOW_DERIVATIVES = ("Lp", "Mq", "L_theta1c", "Lv")  # the rotor derivatives the inflow moves most
INFLOW_GOAL_COLUMNS = [
    "aircraft",
    "inflow",
    "rotor_within_10pct",
    "all_within_25pct",
    "modes_within_15pct",
    *(f"{who}_{name}" for name in INFLOW_DERIVATIVES for who in ("hover", "padfield")),
]


def _inflow_section(report, uniform, progress=None):
    """What Pitt-Peters' first-harmonic inflow changes, both aircraft (``uniform``: their reports
    with the files' uniform inflow, by model name)."""
    from ..heli.sixdof_analysis import goal_summary, padfield_speeds_m_s, sixdof_report

    models = {name: helicopter(name) for name in uniform}
    pitt = {
        name: [
            sixdof_report(model.with_values(inflow="pitt-peters"), s, compare_padfield=True)
            for s in padfield_speeds_m_s(model.reference_matrices())
        ]
        for name, model in models.items()
    }
    if progress:
        progress()
    report.text("## First-harmonic inflow (Pitt-Peters): what it changes")
    report.text(
        "A model file's `inflow` chooses the inflow: `uniform` (Glauert's, both packaged aircraft) or "
        "`pitt-peters`, Pitt and Peters' mean and first-harmonic inflow lambda_0 + x (lambda_1c cos psi + "
        "lambda_1s sin psi), driven by the thrust and the lift's first-harmonic moments with the wake-skew "
        "couplings (design record, the 6-DOF section). In trims and derivatives it is quasi-steady, as "
        "Padfield tabulates his; `SixDofModel.inflow_dynamics` and `linearise(..., inflow_states=True)` give "
        "it as three states for flight."
    )
    rows = {}
    for name, model in models.items():
        for inflow, reports in (("uniform", uniform[name]), ("pitt-peters", pitt[name])):
            goals = goal_summary(reports)
            hover = reports[0]
            rows[name, inflow] = {
                "aircraft": model.aircraft,
                "inflow": inflow,
                **{k: float(np.mean([g[k] for g in goals])) for k in INFLOW_GOAL_COLUMNS[2:5]},
                **{f"hover_{n}": hover["principal"][n] for n in INFLOW_DERIVATIVES},
                **{f"padfield_{n}": hover["padfield_principal"][n] for n in INFLOW_DERIVATIVES},
            }
    report.table(
        "inflow_goals.csv",
        list(rows.values()),
        INFLOW_GOAL_COLUMNS,
        "Goals averaged over Padfield's eight speeds with each inflow, and the hover roll damping L_p (1/s), "
        "pitch damping M_q (1/s), roll control L_theta1c (1/s^2) and dihedral L_v (rad/(m s)), rotorcue's and "
        "Padfield's.",
        fmt="{:.3f}",
    )
    lynx = models["lynx-6dof"]
    lam = lynx.trim(0.0).outputs["lambda0"]
    p = lynx.params
    a_s = p["lift_curve_slope"] * p["blade_count"] * p["blade_chord"] / (np.pi * p["rotor_radius"])

    def fact(name, inflow, key, fmt="{:.2f}"):
        which = "" if key.startswith("padfield") else f"_{inflow.replace('-', '_')}"
        return report.fact(f"{name.split('-')[0]}_{key}{which}", rows[name, inflow][key], fmt)

    report.text(
        "In hover the first harmonics follow the blade's aerodynamic moment (local momentum theory, "
        "lambda_1 = C_1 / lambda_0), which divides the Lock number by 1 + a s / (16 lambda_0) = "
        f"{report.fact('lynx_lock_reduction', 1 + a_s / (16 * lam), '{:.2f}')} for the Lynx. The disc then lags a "
        "body rate more, so the hub moment per rate grows: the Lynx's hover L_p goes from "
        f"{fact('lynx-6dof', 'uniform', 'hover_Lp')} to {fact('lynx-6dof', 'pitt-peters', 'hover_Lp')} /s "
        f"(Padfield {fact('lynx-6dof', 'uniform', 'padfield_Lp')}) and the Bo105's from "
        f"{fact('bo105', 'uniform', 'hover_Lp')} to {fact('bo105', 'pitt-peters', 'hover_Lp')} "
        f"(Padfield {fact('bo105', 'uniform', 'padfield_Lp')}), while the cyclic's moment falls (the same "
        "reduced Lock number, less flapping per cyclic). In forward flight the wake skew adds Glauert's "
        "gradient, more inflow at the rear of the disc; L_p approaches the uniform model's (and Padfield's) above 60 kt "
        "as the mass flow grows, M_q stays larger at every speed; the dihedral L_v comes closer to Padfield's "
        "above 40 kt and overshoots it below. Averaged over the speeds, the principal derivatives within 25 % go from "
        f"{fact('lynx-6dof', 'uniform', 'all_within_25pct')} to {fact('lynx-6dof', 'pitt-peters', 'all_within_25pct')} "
        f"(Lynx) and from {fact('bo105', 'uniform', 'all_within_25pct')} to "
        f"{fact('bo105', 'pitt-peters', 'all_within_25pct')} (Bo105), the modes within 15 % from "
        f"{fact('lynx-6dof', 'uniform', 'modes_within_15pct')} to {fact('lynx-6dof', 'pitt-peters', 'modes_within_15pct')} "
        f"and from {fact('bo105', 'uniform', 'modes_within_15pct')} to "
        f"{fact('bo105', 'pitt-peters', 'modes_within_15pct')}. So Padfield's tabulated derivatives carry no "
        "first-harmonic inflow feedback on the rates, and the packaged aircraft keep the uniform inflow to be "
        "compared with them; the Pitt-Peters form is there for flight, where the inflow's lag matters."
    )
    labelled = {models[n].aircraft: {"uniform": uniform[n], "pitt-peters": pitt[n]} for n in models}
    report.figure(
        "inflow_derivatives.png",
        lambda path: plots.save(plots.draw_inflow_derivatives(labelled, INFLOW_DERIVATIVES), path),
        "Rotor derivatives against speed with the uniform inflow (solid) and Pitt-Peters' (dashed), against "
        "Padfield's Helisim (markers): the first harmonics raise the rate damping and the low-speed dihedral "
        "L_v and lower the cyclic's moment, most in hover.",
    )


def _reduction(report):
    """The 6-DOF model reduced to the 3-DOF physics, against the 3-DOF model in hover."""
    from ..heli.helicopter import helicopter
    from ..heli.linearise import derivative_table
    from ..heli.sixdof import trim_sixdof
    from ..heli.sixdof_analysis import principal, reduced_to_3dof_physics

    reduced = reduced_to_3dof_physics(helicopter("lynx-6dof"))
    point = trim_sixdof(reduced, 0.0, longitudinal=True)
    a, b = reduced.jacobians(point.state, point.controls)
    six = principal(a, b)
    xq6 = float(a[0, 2])
    three = helicopter()
    stability, control = derivative_table(three, numeric_trim(three, 0.0))
    report.text(
        "Reduced to the 3-DOF physics (no tail rotor, fin, tailplane, fuselage, twist, shaft tilt, hub offset, "
        "profile drag or hub spring) the 6-DOF model gives the 3-DOF hover Z_w "
        f"({report.fact('reduced_Zw', six['Zw'], '{:.6f}')} against {report.fact('three_dof_Zw', stability['Zw'], '{:.6f}')}) and Z_theta0 "
        f"({report.fact('reduced_Ztheta0', six['Z_theta0'], '{:.4f}')} against {report.fact('three_dof_Ztheta0', control['Z_theta0'], '{:.4f}')}): the "
        "thrust, the inflow and the control tilt are the same physics. The rate and speed derivatives part "
        "by design: the 6-DOF blades carry the in-plane (H) force of the lagging disc, which the 3-DOF model "
        f"leaves out, so X_q is {report.fact('reduced_Xq', xq6, '{:.3f}')} against {report.fact('three_dof_Xq', stability['Xq'], '{:.3f}')} and, "
        f"through the hub height, M_q {report.fact('reduced_Mq', six['Mq'], '{:.3f}')} against "
        f"{report.fact('three_dof_Mq', stability['Mq'], '{:.3f}')}; X_u is {report.fact('reduced_Xu', six['Xu'], '{:.4f}')} "
        f"against {report.fact('three_dof_Xu', stability['Xu'], '{:.4f}')}."
    )
