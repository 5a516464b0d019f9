"""Report ``mte``: both tasks' traces, ADS-33 scores, simulator response and spectra (reference §3-5 ... 3-7)."""

import numpy as np

from .. import plots
from ..heli.helicopter import helicopter
from ..mte.spectra import trace_spectra
from ..mte.tasks import load_mte_settings
from ..mte.turbulence import FOOT, DrydenSettings, dryden_gusts
from ..pipeline import fly_and_cue
from ..traces import write_trace


def _rms(values):
    return float(np.sqrt(np.mean(np.square(values))))


def build(report, quick=False, progress=None):
    """Fly both tasks (hover seed 1), score, cue, and show spectra."""
    model = helicopter()
    report.text(
        "Both ADS-33 tasks flown by the cascaded controller with the gains of reference Tables 3-4 and "
        "3-5, cued by the SRS reference washout (Table 4-2). Traces are written beside this page."
    )
    _gains_and_turbulence(report)
    gravity = model.params.gravity
    for task, seed in (("takeoff-abort", 0), ("hover", 1)):
        trace = fly_and_cue(model, task, seed=seed)
        summary = trace.summary
        write_trace(report.folder / f"{task}.csv", trace)
        # The aircraft-side columns alone: the input format of `rotorcue mca simulate`.
        write_trace(
            report.folder / f"{task}_aircraft.csv",
            {k: trace[k] for k in ("t", "specific_force_x", "specific_force_z", "pitch_acceleration")},
        )
        score = summary["ads33"]
        key = task.replace("-", "_")
        figure = "Fig. 3-14 ... 3-16" if task == "takeoff-abort" else "Fig. 3-19 ... 3-21"
        if task == "takeoff-abort":
            detail = (
                f"peak ground speed {report.fact('takeoff_peak_speed_m_s', summary['max_speed_m_s'], '{:.2f}')} m/s "
                "(reference 23.3 m/s), largest altitude error "
                f"{report.fact('takeoff_altitude_error_m', float(np.max(np.abs(trace['altitude'] - trace['altitude_ref']))), '{:.2f}')} m "
                f"(reference 0.3 m), time to complete {report.fact('takeoff_time_to_complete_s', score['time_to_complete']['value'], '{:.1f}')} s, "
                f"overshoot {report.fact('takeoff_overshoot_ft', score['overshoot']['value'], '{:.1f}')} ft"
            )
        else:
            detail = (
                f"stabilised after {report.fact('hover_time_to_stabilise_s', score['time_to_stabilise']['value'], '{:.1f}')} s "
                "(reference about 5 s), position within "
                f"{report.fact('hover_position_ft', score['longitudinal_position']['value'], '{:.1f}')} ft"
            )
        report.figure(
            f"{task}.png",
            lambda p, t=trace, s=summary: plots.save(plots.draw_mte(t, s), p),
            f"Reference {figure}: {task}: {detail}. ADS-33 level: {score['level']}. Actuators "
            f"{summary['simulator']['actuator_min_m']:.3f}-{summary['simulator']['actuator_max_m']:.3f} m, "
            f"{'inside' if summary['simulator']['in_stroke'] else 'outside'} the operational stroke.",
        )
        report.table(
            f"{key}_ads33.csv",
            [{"criterion": k, **v} for k, v in score.items() if isinstance(v, dict)],
            ["criterion", "value", "unit", "desired", "adequate", "level"],
            f"ADS-33 ({score['column']}).",
        )
        report.figure(
            f"{task}_forces.png",
            lambda p, t=trace: plots.save(plots.draw_forces(t, gravity), p),
            f"Reference {'Fig. 3-15' if task == 'takeoff-abort' else 'Fig. 3-20'}: rotor thrust, fuselage drag, and "
            "the surge acceleration against its gravity component. The specific force f_x, their difference, has an "
            f"RMS of {report.fact(f'{key}_fx_rms', _rms(trace['specific_force_x']), '{:.3f}')} m/s^2 against "
            f"{report.fact(f'{key}_gravity_x_rms', _rms(gravity * np.sin(trace['theta'])), '{:.3f}')} m/s^2 of "
            "g sin(theta).",
        )
        spectra = trace_spectra(trace)
        report.figure(
            f"{task}_spectra.png",
            lambda p, s=spectra: plots.save(plots.draw_spectra(s), p),
            f"Reference Fig. 3-22, 3-23: amplitude and phase spectra of the {task} (no window).",
        )
        if progress:
            progress()


# Reference Table 3-1 as printed: V (m/s), L_u and L_w (ft, from h = 500 ft), sigma_u, sigma_w (m/s).
TABLE_3_1 = {"airspeed": 45.0, "length_u_ft": 944.7, "length_w_ft": 250.0, "sigma_u": 2.5, "sigma_w": 1.0}


def _gains_and_turbulence(report):
    """Reference Tables 3-4 and 3-5 (the controller gains) and Table 3-1, Fig. 3-5 (Dryden)."""
    settings = load_mte_settings()
    names = sorted(settings["hover"]["controller"])
    report.table(
        "controller_gains.csv",
        [
            {
                "gain": name,
                "takeoff_abort": settings["takeoff_abort"]["controller"][name],
                "hover": settings["hover"]["controller"][name],
            }
            for name in names
        ],
        ["gain", "takeoff_abort", "hover"],
        "Reference Tables 3-4 (take-off and abort) and 3-5 (hover): the controller's gains, from models/mte.toml "
        "(units and the sign convention there).",
    )
    dryden = DrydenSettings(**settings["turbulence"])
    rows = [
        {"quantity": "V [m/s]", "rotorcue": dryden.airspeed, "reference": TABLE_3_1["airspeed"]},
        {"quantity": "L_u [ft]", "rotorcue": dryden.length_u / FOOT, "reference": TABLE_3_1["length_u_ft"]},
        {"quantity": "L_w [ft]", "rotorcue": dryden.length_w / FOOT, "reference": TABLE_3_1["length_w_ft"]},
        {"quantity": "sigma_u [m/s]", "rotorcue": dryden.sigma_u, "reference": TABLE_3_1["sigma_u"]},
        {"quantity": "sigma_w [m/s]", "rotorcue": dryden.sigma_w, "reference": TABLE_3_1["sigma_w"]},
    ]
    report.table(
        "dryden.csv",
        rows,
        ["quantity", "rotorcue", "reference"],
        f"Reference Table 3-1: the Dryden model's values, rotorcue's from h = {dryden.altitude_ft:g} ft by the "
        "handbook's scale lengths (L_u = h / (0.177 + 0.000823 h)^1.2, L_w = h / 2).",
    )
    time = np.arange(0.0, 100.0, 0.01)
    gusts = dryden_gusts(time, dryden, seed=1)
    report.figure(
        "dryden.png",
        lambda p: plots.save(plots.draw_gusts(time, gusts), p),
        "Reference Fig. 3-5: 100 s of the Dryden gusts (seed 1, the hover's). Their standard deviations over this "
        f"record are {report.fact('dryden_sigma_u_100s', float(np.std(gusts[:, 0])), '{:.2f}')} and "
        f"{report.fact('dryden_sigma_w_100s', float(np.std(gusts[:, 1])), '{:.2f}')} m/s against the model's 2.5 "
        f"and 1: the longitudinal gust's time scale L_u / V is {dryden.length_u / dryden.airspeed:.1f} s, so 100 s "
        "holds few independent samples of it.",
    )
