"""Report ``mte``: both tasks' traces, ADS-33 scores, simulator response and spectra (reference §3-5 ... 3-7)."""

import numpy as np

from .. import plots
from ..heli.helicopter import helicopter
from ..mte.spectra import trace_spectra
from ..pipeline import fly_and_cue
from ..traces import write_trace


def build(report, quick=False, progress=None):
    """Fly both tasks (hover seed 1), score, cue, and show spectra."""
    model = helicopter()
    report.text(
        "Both ADS-33 tasks flown by the cascaded controller with the gains of reference Tables 3-4 and "
        "3-5, cued by the SRS reference washout (Table 4-2). Traces are written beside this page."
    )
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
        spectra = trace_spectra(trace)
        report.figure(
            f"{task}_spectra.png",
            lambda p, s=spectra: plots.save(plots.draw_spectra(s), p),
            f"Reference Fig. 3-22, 3-23: amplitude and phase spectra of the {task} (no window).",
        )
        if progress:
            progress()
