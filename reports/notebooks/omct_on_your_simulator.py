# ---
# jupyter:
#   jupytext:
#     text_representation:
#       extension: .py
#       format_name: percent
# ---

# %% [markdown]
# # How do I run the OMCT on a real simulator?
#
# The Objective Motion Cueing Test measures the *whole* motion system: the washout, the
# platform's kinematics and control loops, the hardware. So it is run on the simulator itself:
# drive it with the test signals, record its motion, analyse the recordings. This notebook walks
# through the procedure with the package's own simulator standing in for the hardware, so every
# step has an answer we can check.
#
# Conventions: body axes x forward, y right, z down; the test signals are aircraft motion at the
# pilot reference point (specific force f = a - g, angular accelerations); a recorded pose is that
# of the pilot reference point.

# %%
import matplotlib.pyplot as plt
import numpy as np

import rotorcue as rc

# %% [markdown]
# ## 1. The signals
#
# One record per input axis and frequency; tests on the same axis (6 and 7: surge) share it.
# The signal set says, for each record, the tests it serves, the amplitude and the analysis
# window: the ten whole periods after the settling time.

# %%
signals = rc.omct_signals(tests=[6, 7])
run = signals.runs[5]
print(len(signals.runs), "records;", run.file, "serves tests", run.tests, f"at {run.omega_rad_s} rad/s,")
print(
    f"amplitude {run.amplitude} {run.amplitude_unit}, analysis window {run.analysis_start_s:.1f}-{run.analysis_end_s:.1f} s"
)
record = signals.record(run)
fig, ax = plt.subplots(figsize=(7, 2.5))
ax.plot(record["t"], record["specific_force_x"], label="specific_force_x [m/s^2]")
ax.axvspan(run.analysis_start_s, run.analysis_end_s, color="0.9", label="analysis window")
ax.set_xlabel("time [s]")
ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8)
plt.show()

# %% [markdown]
# `rotorcue omct signals --tests 6 7 --out signals` writes the same records as CSV files with a
# `manifest.json`; a simulator operator plays them into the motion system.
#
# ## 2. "The simulator": the washout on the SRS, with a transport delay
#
# A real motion system adds delay (computation, the actuators' servo loops). We add 0.05 s to the
# package's simulator and pretend not to know it.

# %%
washout = rc.load_washout("paper")
secret_delay = 0.05
recordings = {r.file: rc.simulate_record(washout, signals.record(r), delay=secret_delay).columns for r in signals.runs}

# %% [markdown]
# ## 3. The analysis
#
# `rc.omct_measured` fits each recording over its window and returns an `OmctResult`, like
# `rc.omct`: gains, phases and what the recording can support.

# %%
measured = rc.omct_measured(signals, recordings, form="pose")
predicted = rc.omct(washout, tests=[6, 7], method="analytic")
axes = predicted.plot()
for j, test in enumerate((6, 7)):
    rows = measured.curve(test, method="measured")
    w = [r["omega_rad_s"] for r in rows]
    axes[0, j].plot(w, [r["gain"] for r in rows], "C1D", mfc="none", label="measured")
    axes[1, j].plot(w, [r["phase_deg"] for r in rows], "C1D", mfc="none", label="measured")
    axes[0, j].legend(fontsize=7)
plt.show()

# %% [markdown]
# The gains agree; the phase falls away from the prediction as the frequency rises. A pure delay
# tau adds -omega tau to every phase and changes no gain.
#
# **Exercise.** Estimate the delay from the phase difference between the measurement and the
# time-domain prediction of the same washout (without the delay).

# %%
time_domain = rc.omct(washout, tests=[6], method="time")
m = measured.curve(6, method="measured")
t = time_domain.curve(6, method="time")
omega = np.array([r["omega_rad_s"] for r in m])
lag = np.radians([(a["phase_deg"] - b["phase_deg"] + 180) % 360 - 180 for a, b in zip(m, t)])
estimate = -np.sum(omega * lag) / np.sum(omega**2)  # least squares through the origin: lag = -omega tau
print(f"estimated delay {estimate:.4f} s")
assert abs(estimate - secret_delay) < 1e-3  # the answer, checked

# %% [markdown]
# ## 4. What a noisy recording can support
#
# Each row carries the signal-to-noise ratio from its neighbouring frequency bins and a
# `supported` flag: False where twice the measurement's uncertainty exceeds the OMCT's 1 % or
# 1 deg. Add noise to the recorded pose and see which points survive.

# %%
rng = np.random.default_rng(0)
noisy = {
    name: {k: (v + rng.normal(0, 2e-4, v.shape) if k.startswith("simulator_") else v) for k, v in columns.items()}
    for name, columns in recordings.items()
}
result = rc.omct_measured(signals, noisy, form="pose")
for r in result.curve(6, method="measured"):
    print(f"{r['omega_rad_s']:7.3f} rad/s  gain {r['gain']:.4f}  SNR {r['snr_db']:6.1f} dB  supported {r['supported']}")

# %% [markdown]
# **Exercise.** Why do the high frequencies fail first, although the gain of test 6 is largest
# there? (The specific force comes from the pose's second derivative, which multiplies position
# noise by omega^2 at every frequency but most at the highest: the noise at the highest OMCT
# frequencies comes from the differentiation, not from the motion.)

# %%
snr = {r["omega_rad_s"]: r["snr_db"] for r in result.curve(6, method="measured")}
assert snr[15.849] < snr[1.0]  # the answer, checked
