"""Reports ``omct-verification``, ``omct-sensitivity`` and ``criteria`` (reference ch. 4, App. D, E, H)."""
from .. import plots
from ..cueing.parameters import load_washout
from ..omct.amplitude import amplitude_dependence, matching_rate_limit
from ..omct.criteria import criteria, load_regions
from ..omct.curves import omct_curves
from ..omct.definitions import load_signal_table
from ..omct.run import run_omct
from ..omct.sweep import run_sweep

COLUMNS = ["test", "method", "omega_rad_s", "gain", "phase_deg", "gain_unit", "rate_limited", "actuator_min_m",
           "actuator_max_m", "in_stroke", "methods_disagree"]


def build_verification(report, quick=False, progress=None):
    """All ten tests of the SRS reference washout, analytic and time domain (App. D)."""
    washout, table = load_washout("srs_reference"), load_signal_table()
    rows = run_omct(washout, method="both", table=table)
    flagged = sorted({(r["test"], r["omega_rad_s"]) for r in rows if r.get("methods_disagree")})
    report.text("The ten OMCT tests of the SRS reference settings (reference Table 4-2), analytic (linear "
                "interconnection with the tilt rate limiter's describing function) and time domain (the "
                "nonlinear MCA, reference record lengths, single DFT bin).")
    for group in ((1, 2, 3, 4, 5), (6, 7, 8, 9, 10)):
        subset = [r for r in rows if r["test"] in group]
        curves = omct_curves(washout, table, group)
        report.figure(f"tests_{group[0]}_{group[-1]}.png", lambda p, s=subset, c=curves: plots.plot_omct(s, c, p),
                      f"Reference App. D: tests {group[0]}-{group[-1]}, analytic lines, time-domain markers. "
                      "The reference compared with SRS measurements not included in its text.")
        if progress:
            progress()
    test6 = next(r for r in rows if r["test"] == 6 and r["method"] == "analytic" and r["omega_rad_s"] == 1.0)
    report.text(f"The methods agree within 1 % and 1 deg except at {report.fact('disagreeing_points', len(flagged), '{:d}')} "
                f"point(s) ({', '.join(f'test {t} at {w:g} rad/s' for t, w in flagged) or 'none'}), where the gain is "
                "tiny and the g sin(theta) terms the linear model drops matter. Test 6 at 1 rad/s reads "
                f"{report.fact('test6_gain_1rad', test6['gain'])} with the default 3 deg/s tilt-rate limit active.")
    report.table("omct.csv", rows, COLUMNS, "All rows.")


SENSITIVITY = (("pitch.omega_n", (0.4, 0.8, 1.2, 1.6), (1, 2), "App. E-1 / Fig. 6 (pitch high-pass: pitch-to-surge cross-talk)"),
               ("surge.omega_lp", (0.5, 1.0, 2.0, 3.0), (1, 2, 6, 7), "App. E-2 / Fig. 4 (tilt low-pass: surge-to-pitch cross-talk)"),
               ("surge.omega_n", (0.1, 0.5, 1.0, 2.0), (6,), "App. E-3 / Fig. 4-5 (surge high-pass)"),
               ("heave.omega_n", (1.0, 2.5, 4.0), (10,), "App. E-3 (heave high-pass)"))


def build_sensitivity(report, quick=False, progress=None):
    """MCA settings, input amplitude, test-1 surge variants (App. E, H, Fig. 4-7)."""
    washout, table = load_washout("paper"), load_signal_table()
    method = "analytic" if quick else "both"
    report.text("Sensitivity of the OMCT to the washout settings of the reference's paper (Table 2) and to "
                f"the input amplitude. Method: {method}; dotted segments leave the actuator stroke.")
    for param, values, tests, source in SENSITIVITY:
        values = values[::2] if quick else values
        rows = run_sweep(washout, param, values, tests=list(tests), method=method, progress=False,
                         workers=1 if quick else None, table=table)
        name = param.replace(".", "_")
        report.figure(f"{name}.png", lambda p, r=rows, q=param: plots.plot_sweep(r, q, p),
                      f"Reference {source}: {param} = {', '.join(f'{v:g}' for v in values)}.")
        report.table(f"{name}.csv", rows, ["value"] + COLUMNS[:-1])
        if progress:
            progress()
    amplitudes = (0.1, 1.0, 2.0) if quick else (0.1, 0.25, 0.5, 1.0, 1.5, 2.0)
    dependence = amplitude_dependence(washout, amplitudes, table=table)
    match = matching_rate_limit(washout)
    low = next(r["gain"] for r in dependence if r["method"] == "analytic" and r["amplitude_m_s2"] == amplitudes[0])
    high = next(r["gain"] for r in dependence if r["method"] == "analytic" and r["amplitude_m_s2"] == 2.0)
    rows = run_sweep(washout, "amplitude", amplitudes, tests=[6], method="both", progress=False, workers=1,
                     table=table)
    report.figure("amplitude_test6.png", lambda p: plots.plot_sweep(rows, "amplitude [m/s^2]", p),
                  "Reference Fig. 7 / 4-8 and App. H: test 6 against input amplitude, describing function "
                  "(lines) and nonlinear time domain (markers). Above about 1 m/s^2 the 3 deg/s tilt-rate "
                  "limit moves the dip left; with rotorcue's washout (the tilt enters the frame rotation "
                  "after the limiter, DESIGN section 5) the dip also fills rather than deepens.")
    report.table("amplitude.csv", dependence, ["amplitude_m_s2", "method", "gain", "phase_deg", "rate_limited"],
                 "Test 6 at 1 rad/s against amplitude.")
    report.text(
        f"With the default 3 deg/s limit, test 6 at 1 rad/s goes from {report.fact('test6_low_amplitude', low, '{:.3f}')} "
        f"at {amplitudes[0]:g} m/s^2 to {report.fact('test6_2ms2', high, '{:.3f}')} at 2 m/s^2; the reference reads "
        "about 0.3 to 0.05. No tilt-rate limit reaches 0.05 with this washout: the describing function depends "
        "on R / (a omega) only, and the lowest test-6 value it can give at 1 rad/s is "
        f"{report.fact('test6_floor', match['gain'], '{:.3f}')}, at {report.fact('rate_limit_floor_deg_s', match['rate_limit_deg_s'], '{:.2f}')} deg/s.")
    variants = {v: run_omct(washout, tests=[1], method="analytic", test1_surge=v, table=table)
                for v in ("gravity", "zero", "inverted")}
    merged = [dict(r, test=f"1 ({v})") for v, rows_ in variants.items() for r in rows_]
    report.figure("test1_surge_variants.png", lambda p: plots.plot_omct(merged, {}, p),
                  "Reference Fig. 5: test 1 with f_x = g sin(theta) (the OMCT), 0 (coordinated) and "
                  f"-g sin(theta). At 0.1 rad/s the gains are {report.fact('test1_gravity_low', variants['gravity'][0]['gain'], '{:.3f}')}, "
                  f"{report.fact('test1_zero_low', variants['zero'][0]['gain'], '{:.3f}')} and "
                  f"{report.fact('test1_inverted_low', variants['inverted'][0]['gain'], '{:.3f}')}.")


def build_criteria(report, quick=False, progress=None):
    """Sinacori-Schroeder placement of the reference settings."""
    regions = load_regions()
    for name in ("paper", "srs_reference"):
        points = criteria(load_washout(name), regions=regions)
        report.figure(f"criteria_{name}.png", lambda p, pts=points: plots.plot_criteria(pts, regions, p),
                      f"Reference Fig. 2-12: the direct tests of the '{name}' settings at 1 rad/s. The region "
                      "boundaries are approximate (see models/sinacori_schroeder.toml).")
        report.table(f"criteria_{name}.csv", points, ["test", "axis_kind", "gain", "phase_deg", "fidelity"])
    pitch = next(p for p in criteria(load_washout("paper"), regions=regions) if p["test"] == 1)
    report.text(f"Test 1 of the paper settings reads {report.fact('test1_gain_1rad', pitch['gain'], '{:.3f}')} at "
                f"{report.fact('test1_phase_1rad', pitch['phase_deg'], '{:.1f}')} deg: {pitch['fidelity']} fidelity.")
