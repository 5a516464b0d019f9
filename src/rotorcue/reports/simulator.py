"""Report ``omct-simulator``: running the OMCT on your simulator. The package's own simulator
(washout, SRS hexapod, an IMU model) stands in for the hardware: the signals, three recorded forms,
a transport delay and IMU noise, each analysed by ``rotorcue.omct.recorded``."""

import dataclasses
import math

import numpy as np

from .. import plots
from ..cueing.hexapod import load_geometry
from ..cueing.motion import delayed, imu_record, simulate_motion
from ..cueing.parameters import load_washout
from ..omct.core import GAIN_TOLERANCE
from ..omct.recorded import omct_measured, omct_signals
from ..omct.run import run_omct
from ..omct.tailored import imu_noise, load_imu

SETTLE = 60.0  # s: the time-domain OMCT's DFT then has no start transient left to leak (test 2)
IMU_AT = (0.5, -0.3, 1.0)  # m from the pilot reference point, body axes
DELAY = 0.03  # s, three samples at 100 Hz
NOISE_SCALES = (1.0, 10.0, 100.0)


def _recordings(washout, geometry, signals):
    out = {}
    for run in signals.runs:
        columns = signals.record(run)
        time = columns.pop("t")
        motion, _ = simulate_motion(washout, geometry, time, columns)
        motion = {k: v for k, v in motion.items() if np.shape(v) == time.shape}
        out[run.file] = {"t": time, **motion, **imu_record(motion, time[1] - time[0], IMU_AT)}
    return out


def _worst(rows, reference):
    gain = max(abs(r["gain"] / q["gain"] - 1) for r, q in zip(rows, reference)) * 100
    phase = max(abs((r["phase_deg"] - q["phase_deg"] + 180) % 360 - 180) for r, q in zip(rows, reference))
    return gain, phase


def build(report, quick=False, progress=None):
    washout, geometry = load_washout(), load_geometry()
    tests = [6, 10] if quick else list(range(1, 11))
    signals = omct_signals(tests=tests, settle_time=SETTLE)
    report.text(
        "The OMCT (ICAO 9625) measures the whole motion system, so it is run on the hardware: "
        "`rotorcue omct signals` writes the test signals (one CSV per input axis and frequency, the "
        "columns `mca simulate --input` reads, and `manifest.json`), the platform is driven with them "
        "and its motion recorded, and `rotorcue omct measured` analyses the recordings (a least-squares "
        "fit of a constant, a drift, the fundamental and two harmonics over the analysis window). Here "
        "the package's own simulator (the paper washout on the SRS) stands in for the hardware, so every "
        "measurement has a known answer: the time-domain OMCT of the same washout. The signals use a "
        f"{SETTLE:g} s settling time, where the time-domain OMCT's single-bin DFT has no start transient "
        "left to leak (see the end of this page)."
    )
    recordings = _recordings(washout, geometry, signals)
    reference = run_omct(washout, tests=tests, method="time", settle_time=SETTLE)
    analytic = run_omct(washout, tests=tests, method="analytic")
    if progress:
        progress()
    rows, worst = {}, []
    for form in ("pose", "actuators", "imu"):
        rows[form], _ = omct_measured(signals, recordings, form=form, imu_location=IMU_AT)
        gain, phase = _worst(rows[form], reference)
        worst.append({"form": form, "worst_gain_pct": gain, "worst_phase_deg": phase, "points": len(rows[form])})
    report.table(
        "round_trip.csv",
        worst,
        ["form", "worst_gain_pct", "worst_phase_deg", "points"],
        "Round trip: the largest difference from the time-domain OMCT, every test and frequency, by recorded "
        "form (pose at the pilot point; the six actuator lengths through the forward kinematics; an IMU at "
        f"({', '.join(f'{v:g}' for v in IMU_AT)}) m, moved to the pilot point, its rates integrated).",
        fmt="{:.3g}",
    )
    report.text(
        f"Every form reproduces the time-domain OMCT: within {report.fact('round_trip_gain_pct', max(w['worst_gain_pct'] for w in worst), '{:.2f}')} % "
        f"and {report.fact('round_trip_phase_deg', max(w['worst_phase_deg'] for w in worst), '{:.2f}')} deg at all "
        f"{len(rows['pose'])} points."
    )
    shown = [n for n in (2, 6, 7, 10) if n in tests]
    drawn = [r for r in analytic + reference + rows["pose"] if r["test"] in shown]
    report.figure(
        "round_trip.png",
        lambda p: plots.save(plots.draw_bode_rows(drawn, "test"), p),
        f"Tests {', '.join(map(str, shown))}: analytic (line), the time-domain OMCT (squares) and the measurement "
        "from the recorded pose (diamonds).",
    )
    if progress:
        progress()
    _delay(report, signals, recordings, rows["pose"])
    _noise(report, signals, recordings, NOISE_SCALES[::2] if quick else NOISE_SCALES)
    if progress:
        progress()
    _leakage(report, washout, geometry)


def _delay(report, signals, recordings, base):
    late = {}
    for name, columns in recordings.items():
        columns = dict(columns)
        time = columns.pop("t")
        shifted, samples = delayed(columns, time[1] - time[0], DELAY)
        late[name] = {"t": time, **shifted}
    lagged, _ = omct_measured(signals, late)
    curves, errors = {}, []
    for number in sorted({r["test"] for r in base}):
        pairs = [(a, b) for a, b in zip(base, lagged) if a["test"] == number]
        omega = np.array([a["omega_rad_s"] for a, _ in pairs])
        lag = np.array([(b["phase_deg"] - a["phase_deg"] + 180) % 360 - 180 for a, b in pairs])
        curves[f"test {number}"] = (omega, lag)
        errors.append(np.max(np.abs(lag + np.degrees(omega * DELAY))))
    report.figure(
        "delay.png",
        lambda p: plots.save(plots.draw_delay(curves, DELAY), p),
        f"A transport delay of {DELAY:g} s added to every recorded output: the measured phase lag against -omega tau.",
    )
    report.text(
        f"A known delay shows as the phase it must: {DELAY:g} s lags every test by omega tau "
        f"({math.degrees(15.849 * DELAY):.1f} deg at 15.85 rad/s) to within "
        f"{report.fact('delay_phase_error_deg', max(errors), '{:.3f}')} deg, the gains unchanged."
    )


def _noise(report, signals, recordings, scales):
    runs = tuple(r for r in signals.runs if r.axis == "heave")
    subset = dataclasses.replace(signals, runs=runs)
    sigma = imu_noise({**load_imu(), "output_interval": 1.0 / signals.rate_hz})
    curves, supported = {}, {}
    for k, scale in enumerate(scales):
        noisy = {}
        for run in runs:
            motion = {c: v for c, v in recordings[run.file].items() if c.startswith("simulator_")}
            noise = {c: v * scale for c, v in sigma.items() if c != "dt"}
            noisy[run.file] = {
                "t": recordings[run.file]["t"],
                **imu_record(motion, 1.0 / signals.rate_hz, IMU_AT, noise=noise, seed=k),
            }
        rows, _ = omct_measured(subset, noisy, form="imu", imu_location=IMU_AT)
        curves[f"IMU noise x {scale:g}"] = (np.array([r["omega_rad_s"] for r in rows]), [r["snr_db"] for r in rows])
        supported[scale] = [r["omega_rad_s"] for r in rows if r["supported"]]
    threshold = -20 * math.log10(GAIN_TOLERANCE / 2)
    report.figure(
        "noise.png",
        lambda p: plots.save(plots.draw_snr(curves, threshold), p),
        "Test 10 (heave) measured by an IMU with the packaged Xsens MTi noise at 100 Hz, and "
        f"{' and '.join(f'{s:g}' for s in scales[1:])} times it: the signal-to-noise ratio from the neighbouring bins. Below the dashed line the measurement "
        "cannot support 1 %.",
    )
    low, high = min(supported[1.0]), max(supported[1.0])
    report.text(
        f"With the packaged IMU's noise ({sigma['rate']:.4f} rad/s and {sigma['acceleration']:.4f} m/s^2 per "
        f"sample at 100 Hz) test 10 is measurable to 1 % from {report.fact('noise_supported_low', low, '{:.3g}')} to "
        f"{report.fact('noise_supported_high', high, '{:.3g}')} rad/s: below, the washout's small heave output is "
        "lost in the accelerometer noise; above, the gyro noise differentiated for the IMU's lever arm. The "
        "rows outside say so (`supported` False) rather than print a number the recording cannot support."
    )


def _leakage(report, washout, geometry):
    from ..omct.recorded import dft_and_fit

    settled, _ = dft_and_fit(washout, 2, 120.0, geometry=geometry)
    dft, fit = dft_and_fit(washout, 2, 10.0, geometry=geometry)

    def off(value):
        return abs(abs(value) / abs(settled) - 1) * 100, abs(math.degrees(np.angle(value / settled)))

    (dft_pct, dft_deg), (fit_pct, fit_deg) = off(dft), off(fit)
    report.text(
        "Why the signals settle for 60 s: on test 2 at 15.85 rad/s, after the signal table's 10 s, the surge "
        "channel's slow start transient is still large beside the small surge acceleration. Against the settled "
        f"value (120 s) the time-domain OMCT's single-bin DFT reads {report.fact('leak_dft_pct', dft_pct, '{:.2f}')} % "
        f"and {report.fact('leak_dft_deg', dft_deg, '{:.2f}')} deg off; the measurement's fit, whose drift term "
        f"absorbs the transient, {report.fact('leak_fit_pct', fit_pct, '{:.2f}')} % and "
        f"{report.fact('leak_fit_deg', fit_deg, '{:.2f}')} deg."
    )
