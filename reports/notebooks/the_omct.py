# ---
# jupyter:
#   jupytext:
#     text_representation:
#       extension: .py
#       format_name: percent
# ---

# %% [markdown]
# # What does the OMCT measure, and do its two methods agree?
#
# The Objective Motion Cueing Test (ICAO 9625) drives a motion cueing system with one sine at a
# time, in one aircraft axis, at 12 frequencies from 0.1 to 15.8 rad/s, and measures the
# simulator's response: gain and phase, output over input. Ten tests cover the direct responses
# (1 pitch, 3 roll, 5 yaw, 6 surge, 8 sway, 10 heave) and the cross-couplings a washout creates
# (2 surge from pitch, 4 sway from roll, 7 pitch from surge, 9 roll from sway). rotorcue answers
# each test two ways: **analytic** (the linear washout's transfer function, with the tilt rate
# limiter's describing function) and in the **time domain** (the nonlinear washout run on the
# signal, the response's fundamental read over whole periods after a settling time).

# %%
import matplotlib.pyplot as plt
import numpy as np

import rotorcue as rc

washout = rc.load_washout("paper")

# %% [markdown]
# ## 1. The signal
#
# One record of test 10 (heave) at 1 rad/s: the aircraft's specific force f_z = -g + A sin(omega t)
# (z down, so at rest f_z = -g), a settling time, then the whole periods the response is read over.

# %%
signals = rc.omct_signals(tests=[10])
run = next(r for r in signals.runs if r.omega_rad_s == 1.0)
record = signals.record(run)
fig, ax = plt.subplots(figsize=(7.6, 3.0), layout="constrained")
ax.plot(record["t"], record["specific_force_z"], lw=1, label="f_z, aircraft (input)")
ax.axvspan(run.analysis_start_s, run.analysis_end_s, color="C1", alpha=0.15, label=f"analysed: {run.periods} periods")
ax.set_xlabel("time (s)")
ax.set_ylabel("specific force (m/s^2)")
ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0))
ax.set_title(f"Test 10 at {run.omega_rad_s:g} rad/s, amplitude {run.amplitude:g} {run.amplitude_unit}")
print(f"{len(signals.runs)} records; this one {run.samples} samples at {signals.rate_hz:g} Hz")

# %% [markdown]
# ## 2. The ten tests, both methods
#
# All ten are computed; four are drawn (pitch, surge from pitch, surge, heave); the OMCT
# verification report draws the rest.

# %%
result = rc.omct(washout, method="both")
shown = [1, 2, 6, 10]
axes = rc.omct(washout, tests=shown, method="analytic").plot()
for column, label in enumerate(shown):
    rows = result.curve(label, "time")
    omega = [r["omega_rad_s"] for r in rows]
    axes[0, column].plot(omega, [r["gain"] for r in rows], "o", ms=4, mfc="none", color="k", label="time domain")
    axes[1, column].plot(omega, [r["phase_deg"] for r in rows], "o", ms=4, mfc="none", color="k")
    axes[0, column].legend(loc="lower center", bbox_to_anchor=(0.5, 1.12), fontsize="small", ncols=2)

# %% [markdown]
# **Exercise 1.** Test 10 by hand. The heave channel is a third-order high-pass,
# K s^2 / (s^2 + 2 zeta omega_n s + omega_n^2) * s / (s + omega_b), and nothing else acts on
# heave, so test 10 *is* that transfer function. Check rotorcue's test 10 against it.
# *Answer:* equal at all 12 frequencies (phases compared on the circle, since a phase is only
# defined modulo 360 deg).

# %%
h = washout.axes["heave"]
for row in result.curve(10, "analytic"):
    s = 1j * row["omega_rad_s"]
    by_hand = h["gain"] * s**2 / (s**2 + 2 * h["zeta"] * h["omega_n"] * s + h["omega_n"] ** 2) * s / (s + h["omega_b"])
    assert abs(row["gain"] / abs(by_hand) - 1) < 1e-9
    assert abs((row["phase_deg"] - np.degrees(np.angle(by_hand)) + 180) % 360 - 180) < 1e-6
print(f"test 10 at 15.85 rad/s: {result.curve(10)[-1]['gain']:.4f}; K_z = {h['gain']} is its high-frequency limit")

# %% [markdown]
# **Exercise 2.** Where do the two methods differ by more than the OMCT's 1 % or 1 deg, and why?
# *Answer:* only test 2 at 10 and 15.8 rad/s. Test 2 reads the surge specific force from a
# pitch input: a small difference (f_x - g sin theta), so a small error in either term is a
# large one in the difference. Two errors show: the surge channel's slow transient is still
# there after the 10 s settling time and the single-bin DFT leaks it (with 60 s to settle, 10
# rad/s agrees: checked below); and at 15.8 rad/s the engine's 100 Hz sampling (omega dt = 0.16
# rad) leaves about 1.2 deg, which a higher sample rate removes (0.07 deg at 400 Hz).


# %%
def worst(a, b):
    gain = abs(a["gain"] / b["gain"] - 1)
    phase = abs((a["phase_deg"] - b["phase_deg"] + 180) % 360 - 180)
    return gain, phase


apart = []
for label in result.labels:
    for a, b in zip(result.curve(label, "analytic"), result.curve(label, "time")):
        gain, phase = worst(a, b)
        if gain > 0.01 or phase > 1.0:
            apart.append((label, a["omega_rad_s"], round(100 * gain, 2), round(phase, 2)))
print("apart (test, rad/s, gain %, phase deg):", apart)
assert [(t, w) for t, w, *_ in apart] == [(2, 10.0), (2, 15.849)]
settled = rc.omct(washout, tests=[2], method="both", settle_time=60.0)
for a, b in zip(settled.curve(2, "analytic"), settled.curve(2, "time")):
    gain, phase = worst(a, b)
    assert gain < 0.01 and (phase < 1.0 or a["omega_rad_s"] > 15), (a["omega_rad_s"], gain, phase)
    if a["omega_rad_s"] >= 10:
        print(f"settled 60 s, test 2 at {a['omega_rad_s']} rad/s: {100 * gain:.2f} %, {phase:.2f} deg")
