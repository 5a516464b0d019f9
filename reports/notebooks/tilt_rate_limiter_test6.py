# ---
# jupyter:
#   jupytext:
#     text_representation:
#       extension: .py
#       format_name: percent
# ---

# %% [markdown]
# # What does the tilt rate limiter do to test 6?
#
# Test 6 drives the aircraft's surge specific force with a sine and measures the simulator's.
# Low frequencies reach the pilot through **tilt coordination** (the cockpit pitches so that
# gravity supplies the force), high frequencies through the surge high-pass. The tilt is
# rate-limited (3 deg/s in the paper's settings) to stay below the semicircular canals'
# threshold, so test 6 depends on the input *amplitude*: something no linear frequency response
# can show. This notebook looks at the limiter alone, then in the time domain, then through the
# whole washout in both of its wirings (the reference's Fig. 4-8).
#
# Conventions: body axes x forward, z down; pitch positive nose-up; a forward specific force
# f_x > 0 is cued by pitching nose-up, since then gravity's component along the pilot's x axis
# is g sin(theta) > 0 for the pilot's senses.

# %%
import matplotlib.pyplot as plt
import numpy as np

import rotorcue as rc

washout = rc.load_washout("paper")
limit = washout.rate_limit  # rad/s
print(f"tilt rate limit {np.degrees(limit):.1f} deg/s, structure {washout.structure!r}")

# %% [markdown]
# ## 1. The limiter alone: its describing function
#
# A sine a sin(omega t) passes a rate limiter R unchanged while its largest rate, a omega, is
# below R. Far above, the output is a triangle wave of slope +-R: period 2 pi / omega, so its
# amplitude is R pi / (2 omega), and a triangle wave's fundamental is 8 / pi^2 of its amplitude.
# The gain of the fundamental is therefore
#
# $$ |N| = \frac{8}{\pi^2} \frac{R \pi}{2 \omega} \frac{1}{a} = \frac{4}{\pi} \frac{R}{a \omega}, $$
#
# and the triangle's peak comes a quarter period after the sine's zero crossing, not at the
# sine's peak: the phase tends to -90 deg.

# %%
ratio = np.logspace(-0.5, 1.5, 300)  # a omega / R
n = rc.describing_function(ratio, 1.0, 1.0)
fig, (gain_ax, phase_ax) = plt.subplots(2, 1, sharex=True, figsize=(6.4, 5.2), layout="constrained")
gain_ax.loglog(ratio, np.abs(n), label="describing function |N|")
gain_ax.loglog(ratio[ratio > 1], 4 / np.pi / ratio[ratio > 1], ":", label="triangle wave: 4 R / (pi a omega)")
gain_ax.set_ylabel("gain (-)")
gain_ax.legend(loc="lower left")
phase_ax.semilogx(ratio, np.degrees(np.angle(n)), label="phase of N")
phase_ax.axhline(-90, color="grey", lw=0.8, ls=":", label="-90 deg (fully limited)")
phase_ax.set_xlabel("a omega / R (input rate over the limit)")
phase_ax.set_ylabel("phase (deg)")
phase_ax.legend(loc="lower left")
gain_ax.set_title("The rate limiter's describing function")

# %% [markdown]
# **Exercise 1.** At ten times the limit, how much of the input's fundamental passes, and with
# what phase? *Answer:* 4 / (10 pi) = 0.127, and nearly -90 deg (checked below against the closed
# form above, not against the package).

# %%
n10 = rc.describing_function(10.0, 1.0, 1.0)
assert abs(abs(n10) - 4 / (10 * np.pi)) < 1e-9
assert -90.0 < np.degrees(np.angle(n10)) < -80.0
print(f"|N| = {abs(n10):.4f} (4/(10 pi) = {4 / (10 * np.pi):.4f}), phase {np.degrees(np.angle(n10)):.1f} deg")

# %% [markdown]
# ## 2. The limited tilt in the time domain
#
# Test 6's signal at 1 rad/s, at the table's amplitude and at three times it, through the
# package's simulator. With no pitch input the simulator's pitch is the tilt alone.

# %%
signals = rc.omct_signals(tests=[6])
run = next(r for r in signals.runs if r.omega_rad_s == 1.0)
fig, (tilt_ax, rate_ax) = plt.subplots(2, 1, sharex=True, figsize=(7.6, 5.2), layout="constrained")
for scale in (1.0, 3.0):
    record = signals.record(run)
    record = {k: (v * scale if k == "specific_force_x" else v) for k, v in record.items()}
    result = rc.simulate_record(washout, record)
    t, pitch = result.columns["t"], result.columns["simulator_pitch"]
    rate = np.gradient(pitch, t)
    label = f"input {scale * run.amplitude:g} m/s^2"
    tilt_ax.plot(t, np.degrees(pitch), label=label)
    rate_ax.plot(t, np.degrees(rate), label=label)
    if scale == 3.0:
        largest = np.max(np.abs(rate[t > 1.0]))
for sign in (1, -1):
    rate_ax.axhline(sign * np.degrees(limit), color="k", ls=":", lw=0.8, label="the limit" if sign > 0 else None)
tilt_ax.set_ylabel("tilt (deg)")
rate_ax.set_ylabel("tilt rate (deg/s)")
rate_ax.set_xlabel("time (s)")
tilt_ax.set_xlim(0, 40)
tilt_ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0))
rate_ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0))
tilt_ax.set_title("Test 6 at 1 rad/s: the tilt, and its rate against the limit")

# %% [markdown]
# **Exercise 2.** Can the simulated tilt ever turn faster than the limit? *Answer:* no; the
# limiter clips the rate sample by sample (central differences of the sampled tilt may
# overshoot by rounding only).

# %%
assert largest <= limit * (1 + 1e-6), (np.degrees(largest), np.degrees(limit))
print(f"largest tilt rate at 3 m/s^2: {np.degrees(largest):.4f} deg/s (limit {np.degrees(limit):.4f})")

# %% [markdown]
# ## 3. Through the whole washout, in both structures
#
# `reid-nahon` rotates the scaled specific force into the inertial frame with the whole simulator
# attitude, tilt included, so the translational high-pass sees f - g sin(tilt) and makes up for
# a tilt the limiter holds back; `uncompensated` rotates it with the rotational channel's attitude
# only, so nothing makes up for the limited tilt. The analytic OMCT uses the describing function
# above; the time domain runs the nonlinear washout.

# %%
amplitudes = (0.1, 0.5, 1.0, 1.5, 2.0)  # m/s^2 at 1 rad/s
fig, ax = plt.subplots(figsize=(6.4, 4.0), layout="constrained")
at_one = {}
for structure, colour in (("uncompensated", "C0"), ("reid-nahon", "C1")):
    w = rc.load_washout("paper", structure=structure)
    gains = []
    for a in amplitudes:
        rows = rc.omct(w, tests=[6], method="both", amplitude_scale=a / run.amplitude)
        gains.append({m: rows.curve(6, m)[5]["gain"] for m in ("analytic", "time")})
    at_one[structure] = gains
    ax.plot(amplitudes, [g["analytic"] for g in gains], "-", color=colour, label=f"{structure}: analytic")
    ax.plot(amplitudes, [g["time"] for g in gains], "o", color=colour, label=f"{structure}: time domain")
ax.axhline(0.05, color="grey", ls=":", lw=0.8, label="the reference's 0.05 at 2 m/s^2")
ax.set_xlabel("input amplitude at 1 rad/s (m/s^2)")
ax.set_ylabel("test 6 gain at 1 rad/s (-)")
ax.set_ylim(0, None)
ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0))
ax.set_title("Test 6 at 1 rad/s against the input amplitude")

# %% [markdown]
# **Exercise 3.** At a small amplitude the limiter never acts. What must the analytic gain then
# be? *Answer:* the linear washout's, here computed independently by python-control from the
# washout's interconnection (`rc.washout_system`, a different evaluator of the same wiring).

# %%
import control as ct

for structure in ("uncompensated", "reid-nahon"):
    linear = rc.washout_system(rc.load_washout("paper", structure=structure), linear=True)
    surge = linear[
        linear.output_labels.index("simulator_specific_force_x"), linear.input_labels.index("specific_force_x")
    ]
    expected = abs(ct.frequency_response(surge, [1.0]).complex[0])
    small = at_one[structure][0]["analytic"]
    assert abs(small / expected - 1) < 1e-3, (structure, small, expected)
    print(f"{structure:13}: 0.1 m/s^2 gives {small:.4f}; the linear washout {expected:.4f}")
