"""Report ``tailored-omct``: inputs, tailored vs original, sensitivity, IMU check, many runs (reference ch. 5)."""

import numpy as np

from .. import plots
from ..cueing.parameters import load_washout
from ..heli.helicopter import helicopter
from ..mte.flight import fly
from ..omct.definitions import load_signal_table
from ..omct.sweep import run_sweep
from ..omct.tailored import imu_limits, imu_noise
from ..omct.tailored_analysis import tailored_omct
from ..omct.tailored_inputs import estimate_inputs
from ..phase import nearest_branch
from ..vocabulary import DIRECT_TEST


def build(report, quick=False, progress=None):
    """Tailored OMCT for both tasks, the hover over several seeds."""
    model, washout, table = helicopter(), load_washout("paper"), load_signal_table()
    seeds = (1, 2) if quick else tuple(range(1, 11))
    report.text(
        "The tailored OMCT drives pitch, surge and heave together with the amplitudes and relative "
        "phases of the helicopter's own spectra (least-squares quadratic spline, reference §5-2), "
        "with the paper's washout (Table 2)."
    )
    traces = {"takeoff-abort": [fly(model, "takeoff-abort")], "hover": [fly(model, "hover", seed=s) for s in seeds]}
    results = {task: tailored_omct(washout, tr, method="analytic" if quick else "both") for task, tr in traces.items()}
    if progress:
        progress()
    hover = results["hover"]
    _task_against_omct(report, traces["hover"][0], hover, washout.gravity, table)
    # The task's statistics over every run (seed), not the first run's.
    usable = [r for r in hover["inputs"] if r["missing_reason"] is None]
    peak = max(r["surge_amp"] for r in usable)
    high = [r for r in usable if r["omega_rad_s"] >= 1.0]
    phase_gap = float(np.mean([abs((r["surge_phase_deg"] - 180 + 180) % 360 - 180) for r in high]))
    for task, result in results.items():
        report.figure(
            f"inputs_{task}.png",
            lambda p, r=result: plots.save(plots.draw_tailored_inputs(r, imu_limits()), p),
            f"Reference Fig. 11, 5-4, 5-5, 5-8: tailored inputs from the {task} with twice the Xsens "
            f"MTi-10 noise; {len([f for f in result['imu'] if f.get('run', 0) == 0])} point(s) of the "
            "first run fall below it.",
        )
        report.figure(
            f"tailored_{task}.png",
            lambda p, r=result: plots.save(plots.draw_tailored(r), p),
            f"Reference Fig. 12: tailored ({task}) against the original tests 1, 6 and 10.",
        )
        report.table(
            f"inputs_{task}.csv",
            result["inputs"],
            [
                "omega_rad_s",
                "pitch_acceleration_amp",
                "surge_amp",
                "surge_phase_deg",
                "heave_amp",
                "heave_phase_deg",
                "missing_reason",
            ]
            + (["run"] if len(traces[task]) > 1 else []),
        )
        for note in result["notes"][:3]:
            report.text(f"- {note}")
    report.text(
        f"Over the {len(seeds)} hover runs the largest tailored surge amplitude is "
        f"{report.fact('hover_peak_surge_amp', peak, '{:.3f}')} "
        "m/s^2, far below the OMCT's 1 m/s^2 (the reference: about 50 times smaller); above 1 rad/s "
        f"surge sits on average {report.fact('hover_surge_phase_gap_deg', phase_gap, '{:.1f}')} deg from "
        "anti-phase with pitch, the reference's 180 deg finding (a nose-up pitch acceleration comes with "
        "a backward thrust tilt)."
    )
    sigma = imu_noise(highest_frequency=float(table.frequencies[-1]))
    report.text(
        f"The IMU check samples every {report.fact('imu_dt_s', sigma['dt'], '{:g}')} s (Nyquist "
        f"{np.pi / sigma['dt']:.1f} rad/s, above the 15.8 rad/s test frequency; the reference's 0.3 s aliases it). "
        "From the Xsens MTi-10 noise densities, one-sided and band-limited at Nyquist, sigma = N0 / sqrt(2 dt): "
        f"{report.fact('imu_sigma_rate_deg_s', np.degrees(sigma['rate']), '{:.4f}')} deg/s and "
        f"{report.fact('imu_sigma_acc_m_s2', sigma['acceleration'], '{:.5f}')} m/s^2 (the reference's eq. 5-2, "
        "N0 / sqrt(dt) at 0.3 s, gives 0.055 deg/s and 0.0014 m/s^2)."
    )
    if "mean" in hover:
        mean = [r for r in hover["mean"]["frf"] if r["method"] == "analytic"]
        std = {(r["axis"], r["omega_rad_s"]): r for r in hover["std"]["frf"] if r["method"] == "analytic"}
        # The mean phase on the branch nearest the original test's at each frequency: the branch
        # rule's third step, as the tailored figure draws it (rotorcue.phase, plots.draw_tailored).
        original = {(r["test"], r["omega_rad_s"]): r["phase_deg"] for r in hover["original"]}
        rows = [
            {
                **m,
                "phase_deg": nearest_branch(
                    m["phase_deg"], original.get((DIRECT_TEST[m["axis"]], m["omega_rad_s"]), m["phase_deg"])
                ),
                "gain_std": std[(m["axis"], m["omega_rad_s"])]["gain"],
                "phase_std": std[(m["axis"], m["omega_rad_s"])]["phase_deg"],
            }
            for m in mean
        ]
        report.table(
            "hover_statistics.csv",
            rows,
            ["axis", "omega_rad_s", "count", "gain", "gain_std", "phase_deg", "phase_std"],
            f"Reference App. L, M: mean and standard deviation over {len(seeds)} turbulence seeds; phases "
            "by circular mean and circular standard deviation (rotorcue.phase), each mean on the branch "
            "nearest the original test's phase at its frequency.",
        )
        surge10 = next((r for r in rows if r["axis"] == "surge" and r["omega_rad_s"] == 10.0), None)
        if surge10 and surge10["phase_std"] is not None:
            report.text(
                f"Surge at 10 rad/s reads {report.fact('hover_surge10_phase_mean_deg', surge10['phase_deg'], '{:.1f}')} "
                f"+/- {report.fact('hover_surge10_phase_std_deg', surge10['phase_std'], '{:.1f}')} deg over the "
                "seeds, on the branch nearest the original test 6 (as the figure draws it): phases straddling "
                "+/-180 deg are averaged as angles, not as numbers."
            )
    _direct_and_fits(report, washout, {task: trs[0] for task, trs in traces.items()})
    _sensitivity(report, washout, {task: trs[0] for task, trs in traces.items()}, quick, progress)
    _six_axis(report, quick)
    if progress:
        progress()


def _task_against_omct(report, trace, hover, gravity, table, window=(10.0, 20.0), number=7):
    """Paper Fig. 1: ten seconds of the hover's inputs against OMCT test 1's at its seventh
    frequency (1.585 rad/s), and the phase of surge against pitch in each."""
    from ..omct.definitions import time_inputs
    from ..phase import circular_mean, wrap

    omega = float(table.frequencies[number - 1])
    t = np.asarray(trace["t"])
    keep = (t >= window[0]) & (t <= window[1])
    names = ("pitch_acceleration", "specific_force_x", "specific_force_z")
    task = {name: np.asarray(trace[name])[keep] for name in names}
    signals, _ = time_inputs("pitch", table.amplitude("pitch", number - 1), omega, t[keep] - window[0], gravity)
    omct = {name: signals[name] for name in names if name in signals}
    report.figure(
        "hover_against_omct.png",
        lambda p: plots.save(plots.draw_task_against_omct(t[keep] - window[0], task, omct), p),
        f"Paper Fig. 1: {window[1] - window[0]:g} s of the hover (seed 1, from t = {window[0]:g} s) against OMCT test 1 "
        f"at its {number}th frequency, {omega:g} rad/s: the OMCT drives pitch and, through g sin(theta), surge; the "
        "hover moves heave too.",
    )
    at = [r for r in hover["inputs"] if r["omega_rad_s"] == omega and r["missing_reason"] is None]
    phase = float(wrap(circular_mean([r["surge_phase_deg"] for r in at])))
    report.text(
        "The paper reads its Fig. 1 as the OMCT's f_x about 180 deg from the hover's while their pitch "
        "accelerations agree in phase. With rotorcue's conventions (x forward, theta nose-up, f_x = a_x + g "
        f"sin(theta)) the OMCT puts f_x in anti-phase with q_dot by construction (theta = -q_dot / omega^2), and the "
        f"hover's f_x at {omega:g} rad/s sits at {report.fact('hover_surge_phase_1585_deg', phase, '{:.0f}')} deg from "
        f"its q_dot (circular mean over the {len(at)} runs): "
        + (
            "in anti-phase too, so the two agree in surge as well and the 180 deg difference the paper reads is not "
            "there"
            if abs(abs(phase) - 180) < 45
            else "not in anti-phase, so the two differ in surge as the paper reads"
        )
        + "."
    )


FITS = {"direct": "direct FRF", "nearest": "direct interpolation", "spline": "least-squares spline"}


def _direct_and_fits(report, washout, traces):
    """Reference Fig. 5-3 (the direct FRF of test 6 from both tasks) and Figs. 5-6 / 5-7 (the
    direct FRF, the interpolated and the spline-fitted tailored OMCT side by side), one run each."""
    report.text(
        "## The direct FRF and the two fits (reference §5-2, Figs. 5-3, 5-6, 5-7)\n\n"
        "The direct FRF divides the simulator's response to the task, through the washout, by the task's own "
        "spectrum (FFT over FFT, no OMCT signal). The tailored OMCT instead drives the washout with sinusoids "
        "whose amplitudes and phases come from the task's spectrum, read at the OMCT frequencies either by "
        "direct interpolation or by the least-squares quadratic spline."
    )
    results = {
        task: {fit: tailored_omct(washout, [trace], fit=fit, method="analytic") for fit in FITS}
        for task, trace in traces.items()
    }
    original = next(iter(results.values()))["spline"]["original"]
    test6 = [r for r in original if r["test"] == DIRECT_TEST["surge"]]
    curves = {task: result["direct"]["direct_curves"][0]["surge"] for task, result in results.items()}
    quoted, values = [], []
    for task, (omega, response) in curves.items():
        value = float(np.abs(np.interp(1.0, omega, response.real) + 1j * np.interp(1.0, omega, response.imag)))
        key = "direct_surge_1rad_" + task.replace("-", "_")
        quoted.append(f"{report.fact(key, value, '{:.2f}')} ({task})")
        values.append(value)
    dip = next(r["gain"] for r in test6 if r["omega_rad_s"] == 1.0)
    verdict = (
        "neither comes near it, as the reference finds (its reading: the task drives pitch and surge together, "
        "so the pitch channel's false surge cue and the tilt share the response)"
        if min(values) > 2 * dip
        else "at least one comes within a factor 2 of it, unlike the reference's"
    )
    labelled = {f"direct FRF, {task}": curve for task, curve in curves.items()}
    report.figure(
        "direct_frf_test6.png",
        lambda p: plots.save(plots.draw_direct_frf(labelled, test6, "surge: direct FRF against test 6"), p),
        "Reference Fig. 5-3: the direct surge FRF of each task (one run) against the original test 6. At 1 rad/s "
        f"test 6 has its dip, {report.fact('test6_dip_gain', dip, '{:.3f}')}; the direct FRFs read "
        + " and ".join(quoted)
        + f": {verdict}.",
    )
    closeness = {}
    for task, result in results.items():
        direct = {(r["axis"], r["omega_rad_s"]): r["gain"] for r in result["direct"]["frf"] if r["method"] == "direct"}
        rows = {
            FITS[fit]: [r for r in result[fit]["frf"] if r["method"] == ("direct" if fit == "direct" else "analytic")]
            for fit in FITS
        }
        for fit in ("nearest", "spline"):
            gaps = [
                abs(np.log(r["gain"] / direct[(r["axis"], r["omega_rad_s"])]))
                for r in rows[FITS[fit]]
                if (r["axis"], r["omega_rad_s"]) in direct
            ]
            closeness[(task, fit)] = float(np.exp(np.mean(gaps)) - 1) * 100
        figure = "Fig. 5-6" if task == "hover" else "Fig. 5-7"
        key = task.replace("-", "_")
        interpolation = report.fact(f"{key}_interpolation_gap_pct", closeness[(task, "nearest")], "{:.0f}")
        spline = report.fact(f"{key}_spline_gap_pct", closeness[(task, "spline")], "{:.0f}")
        report.figure(
            f"fits_{key}.png",
            lambda p, c=rows: plots.save(plots.draw_frf_comparison(c), p),
            f"Reference {figure}: the {task}'s direct FRF and its tailored OMCT by direct interpolation and by the "
            "least-squares spline, pitch, surge and heave, analytic. Mean gain distance from the direct FRF: "
            f"interpolation {interpolation} %, spline {spline} %.",
        )
    closer = [task for task in results if closeness[(task, "spline")] < closeness[(task, "nearest")]]
    farther = [task for task in results if task not in closer]
    if not farther:
        found = "here too, for both tasks"
    elif not closer:
        found = "not reproduced here: the interpolation is the closer for both tasks"
    else:
        found = f"reproduced for the {', '.join(closer)} and not for the {', '.join(farther)}"
    report.text(
        "The reference finds the spline's OMCT closer to the direct FRF than the interpolated one (hover, Fig. "
        f"5-6): {found} (mean distance of the gains at the OMCT frequencies, exp(mean |ln ratio|) - 1)."
    )


# The washout settings swept on the tailored OMCT (reference §5-3, Figs. 5-10 to 5-13, App. I,
# paper Figs. 13 and 14): the setting, its values and the reference's figures of it.
SENSITIVITY = (
    ("pitch.omega_n", (0.5, 0.8, 1.2, 1.5, 2.2), "Fig. 14 / 5-10b, 5-12 (pitch high-pass)"),
    ("surge.omega_n", (0.1, 0.5, 1.0, 2.0), "Fig. 5-11a (surge high-pass)"),
    ("surge.omega_lp", (0.5, 1.0, 2.0, 3.0), "Fig. 13 / 5-10a, 5-11b (tilt low-pass)"),
    ("heave.omega_n", (1.0, 2.5, 4.0), "Fig. 5-13 (heave high-pass)"),
)


def _sensitivity(report, washout, traces, quick, progress=None):
    """The tailored OMCT of each task (one run) against each setting of :data:`SENSITIVITY`."""
    report.text(
        "## Sensitivity of the tailored OMCT to the washout settings (reference §5-3, App. I)\n\n"
        "Each setting swept on the tailored OMCT of one run of each task (hover: seed 1), analytic; "
        "dotted segments leave the actuator stroke. The reference's App. I-1 to I-3 are the take-off "
        "and abort's, I-4 to I-6 and Figs. 5-10 to 5-13 the hover's."
    )
    spread, leaves = {}, {}
    if quick:  # a quick build draws each kind of figure once
        traces = {"hover": traces["hover"]}
    for task, trace in traces.items():
        inputs, _ = estimate_inputs(trace, "spline")
        for param, values, figure in SENSITIVITY:
            values = values[::2] if quick else values
            rows = run_sweep(
                washout, param, values, kind="tailored", inputs=inputs, method="analytic", progress=False, workers=1
            )
            name = param.replace(".", "_")
            out = sorted({r["value"] for r in rows if not r["in_stroke"]})
            if out:
                leaves[(task, param)] = out
            report.figure(
                f"sensitivity_{task.replace('-', '_')}_{name}.png",
                lambda p, r=rows, q=param: plots.save(plots.draw_sweep(r, q), p),
                f"Reference {figure}{', App. I' if task == 'takeoff-abort' else ''}: tailored ({task}) OMCT for "
                f"{param} = {', '.join(f'{v:g}' for v in values)}; "
                + (
                    f"{param} = {', '.join(f'{v:g}' for v in out)} leaves the stroke."
                    if out
                    else "all within the stroke."
                ),
            )
            for axis in ("pitch", "surge", "heave"):
                gains = {}
                for r in rows:
                    if r["axis"] == axis:
                        gains.setdefault(r["omega_rad_s"], []).append(r["gain"])
                spread[(task, param, axis)] = max((max(g) / min(g) - 1) * 100 for g in gains.values())
        if progress:
            progress()
    others = max(v for (t, q, a), v in spread.items() if a == "heave" and q != "heave.omega_n")
    own = min(v for (t, q, a), v in spread.items() if a == "heave" and q == "heave.omega_n")
    report.text(
        "The reference finds the tailored heave cue set by the heave high-pass alone (§5-3-3). Measured: over "
        "the pitch and surge settings the heave FRF of both tasks moves by at most "
        f"{report.fact('tailored_heave_spread_others_pct', others, '{:.2f}')} % at any frequency, over the "
        f"heave break frequency by at least {report.fact('tailored_heave_spread_own_pct', own, '{:.0f}')} %. "
        "Out of the stroke: "
        + (
            "; ".join(f"the {t} at {q} = {', '.join(f'{v:g}' for v in vs)}" for (t, q), vs in leaves.items())
            or "nothing"
        )
        + " (the reference: a 'cliff' at surge.omega_n = 0.1, where the simulator leaves its workspace, Fig. 5-11a)."
    )


def _six_axis(report, quick):
    """The six-axis tailored OMCT of the 6-DOF tasks: tailored against original for all ten tests."""
    from ..heli.helicopter import helicopter
    from ..omct.run import run_omct
    from ..omct.tailored_six import run_tailored_six, tailored_six_omct

    model, washout = helicopter("lynx-6dof"), load_washout("paper")
    seeds = (1, 2) if quick else tuple(range(1, 6))
    report.text(
        "## Six axes: the 6-DOF Lynx\n\n"
        "The six-axis tailored OMCT (`rotorcue.omct.tailored_six`) drives all six washout inputs at "
        "their own spectra, phases relative to the axis of most input power; for each of the ten OMCT "
        "tests the test's output over its input axis with the other five at their measured amplitude "
        "ratio and relative phase (the paper's washout, as above)."
    )
    original = run_omct(washout, method="analytic")
    hover = tailored_six_omct(washout, [fly(model, "hover", seed=s) for s in seeds], method="analytic")
    reposition = tailored_six_omct(washout, [fly(model, "lateral-reposition")], method="analytic" if quick else "both")
    for task, result in (("hover_6dof", hover), ("lateral_reposition", reposition)):
        rows = result.get("mean", {}).get("frf") or result["frf"]
        first = [r for r in rows if r.get("run", 0) == 0]
        report.figure(
            f"tailored_{task}_tests.png",
            lambda p, r=first: plots.save(plots.draw_tailored_vs_original(r, original), p),
            f"Tailored ({task.replace('_', ' ')}{', mean over %d seeds' % len(seeds) if 'mean' in result else ''}) "
            "against the original OMCT, all ten tests, analytic.",
        )
        report.figure(
            f"inputs_{task}.png",
            lambda p, r=result: plots.save(plots.draw_tailored_inputs_six(r, imu_limits()), p),
            f"Six-axis tailored inputs of the {task.replace('_', ' ')} with the IMU check's limit; "
            f"{len([f for f in result['imu'] if f.get('run', 0) == 0])} point(s) of the first run fall "
            "below it.",
        )
    direct = [r for r in reposition["frf"] if r["test"] is None and r["method"] == "analytic"]
    peak = max((r for r in direct if r["axis"] == "sway"), key=lambda r: r["gain"])
    at_peak = [dict(r, roll_amp=0.0) for r in reposition["inputs"] if r["omega_rad_s"] == peak["omega_rad_s"]]
    without_roll = next(
        r for r in run_tailored_six(washout, at_peak, method="analytic") if r["axis"] == "sway" and r["test"] is None
    )
    text = (
        f"The lateral reposition's direct sway cue (simulator f_y over aircraft f_y, all six axes driven) peaks at a "
        f"gain of {report.fact('reposition_sway_peak_gain', peak['gain'], '{:.2f}')} at "
        f"{report.fact('reposition_sway_peak_omega', peak['omega_rad_s'], '{:.3g}')} rad/s; with the roll input "
        f"removed it is {report.fact('reposition_sway_without_roll', without_roll['gain'], '{:.3f}')}. The "
        "aircraft's side force is small in its coordinated manoeuvre, while the simulator's roll, high-passed "
        "without the lateral acceleration that coordinates it, tilts gravity into f_y: the false cue of OMCT "
        "test 4, here larger than the cue itself."
    )
    timed = {(r["axis"], r["omega_rad_s"]): r for r in reposition["frf"] if r["test"] is None and r["method"] == "time"}
    if timed:
        errors = [
            (abs(timed[(r["axis"], r["omega_rad_s"])]["gain"] / r["gain"] - 1), r)
            for r in direct
            if (r["axis"], r["omega_rad_s"]) in timed
        ]
        strong = max(e for e, r in errors if r["gain"] >= 0.1)
        worst, row = max(errors, key=lambda item: item[0])
        text += (
            f" The time domain agrees with the closed form within "
            f"{report.fact('reposition_time_vs_analytic_percent', 100 * strong, '{:.2f}')} % on the direct gains "
            f"of 0.1 and above; the largest difference, {100 * worst:.1f} %, is {row['axis']} at "
            f"{row['omega_rad_s']:g} rad/s, a cue of {row['gain']:.3f} of its input (the engine's second-order "
            "cross terms)."
        )
    report.text(text)
    report.table(
        "tailored_six_hover_statistics.csv",
        hover["mean"]["frf"],
        ["axis", "test", "omega_rad_s", "count", "gain", "phase_deg"],
        f"6-DOF hover: mean over {len(seeds)} turbulence seeds of every six-axis row (circular phases).",
    )
