"""Report ``tuning``: the reference's washout settings against the optimum of
:func:`rotorcue.omct.optimise.optimise` for the take-off & abort and the hover."""

from .. import plots
from ..cueing.parameters import load_washout
from ..heli.helicopter import helicopter
from ..mte.flight import fly
from ..omct.criteria import criteria, load_regions
from ..omct.optimise import optimise, parse_bounds
from ..omct.tailored_analysis import tailored_omct

PARAMS = ["surge.omega_n=0.1:3", "surge.omega_lp=0.5:5", "pitch.omega_n=0.1:3", "heave.omega_n=0.1:3"]
TASKS = (("takeoff-abort", 0), ("hover", 1))


def build(report, quick=False, progress=None):
    """Optimise the four settings of :data:`PARAMS` for both tasks; compare with the reference's."""
    washout = load_washout("srs_reference")
    model = helicopter()
    regions = load_regions()
    bounds = parse_bounds(washout, PARAMS)
    report.text(
        "The SRS reference settings (Table 4-2) against the optimum of `rotorcue optimise` over "
        f"{', '.join(f'`{p}`' for p in PARAMS)}, stroke margin 0.05. The fidelity objective is the mean over "
        "the direct axes of the input-power-weighted error of the tailored OMCT from unity gain and zero "
        "phase (0 perfect, 1 no cue), plus the canal false-cue penalty of the tilt; the search runs on the "
        "analytic prediction and the optimum is checked in the time domain on the whole trace "
        "(`rotorcue.omct.optimise` states the definitions and sources)."
        + (" Quick build: a short search (8 generations, population 6 per setting)." if quick else "")
    )
    for task, seed in TASKS:
        trace = fly(model, task, seed=seed)
        options = {"maxiter": 8, "popsize": 6} if quick else {}
        result = optimise(washout, trace, bounds, **options)
        key = task.replace("-", "_")
        base, best = result.baseline, result.best
        better = 1 - best["objective"] / base["objective"]
        report.text(
            f"## {task}\n\nObjective {report.fact(f'{key}_baseline_objective', base['objective'], '{:.4f}')} "
            f"with the reference's settings, {report.fact(f'{key}_best_objective', best['objective'], '{:.4f}')} "
            f"at the optimum ({report.fact(f'{key}_improvement_percent', 100 * better, '{:.0f}')} % better); "
            f"stroke used in the time domain {report.fact(f'{key}_baseline_stroke', base['stroke_used'], '{:.3f}')} "
            f"and {report.fact(f'{key}_best_stroke', best['stroke_used'], '{:.3f}')} of the operational "
            f"stroke ({result.evaluations} settings evaluated, "
            f"{len(best['rounds'])} search round(s))."
        )
        report.figure(
            f"{key}_pareto.png",
            lambda p, r=result: plots.save(plots.draw_pareto(r), p),
            f"{task}: fidelity objective against the predicted stroke used for every setting the search "
            "evaluated (Pareto front), with the reference's settings and the optimum at their "
            "time-domain stroke.",
        )
        frf = {
            name: [r for r in tailored_omct(w, [trace], method="analytic")["frf"]]
            for name, w in (("reference settings", washout), ("optimum", result.best_washout))
        }
        report.figure(
            f"{key}_tailored.png",
            lambda p, c=frf: plots.save(plots.draw_frf_comparison(c), p),
            f"{task}: tailored OMCT (analytic) of the reference's settings and of the optimum.",
        )
        rows = [{"quantity": k, "reference": base["settings"][k], "optimum": best["settings"][k]} for k in bounds]
        rows += [
            {"quantity": f"error {axis}", "reference": base["axis_errors"][axis], "optimum": best["axis_errors"][axis]}
            for axis in base["axis_errors"]
        ]
        rows += [
            {"quantity": q, "reference": base[q], "optimum": best[q]}
            for q in ("false_cue", "objective", "criteria_distance", "predicted_stroke_used", "stroke_used")
        ]
        report.table(
            f"{key}_settings.csv",
            rows,
            ["quantity", "reference", "optimum"],
            f"{task}: settings, per-axis errors, objectives and stroke use.",
        )
        placement = [
            {"setting": name, **p}
            for name, w in (("reference", washout), ("optimum", result.best_washout))
            for p in criteria(w, regions=regions)
        ]
        report.table(
            f"{key}_criteria.csv",
            placement,
            ["setting", "test", "gain", "phase_deg", "fidelity"],
            f"{task}: Sinacori-Schroeder placement of the direct tests at 1 rad/s.",
        )
        if progress:
            progress()
