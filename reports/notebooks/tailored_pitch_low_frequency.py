# ---
# jupyter:
#   jupytext:
#     text_representation:
#       extension: .py
#       format_name: percent
# ---

# %% [markdown]
# # Why does the tailored pitch response lose its low-frequency gain?
#
# The original OMCT's test 1 drives the pitch channel with a pitch angle theta and, at the same
# time, the surge channel with f_x = g sin(theta): an *uncoordinated* pitch, as a fixed-wing
# aircraft pitching at constant speed feels it. The washout's tilt coordination turns that f_x
# into more pitch, so at low frequency test 1 tends to the surge gain K_x. A helicopter pitches
# *to accelerate*: nose down, the rotor's thrust tilts forward and the aircraft speeds up, so its
# f_x = u-dot + g sin(theta) stays small. The tailored OMCT, driven by the helicopter's own
# spectra, measures that case.
#
# Conventions: pitch positive nose-up, f_x positive forward (body axes), phases output minus
# input in degrees.

# %%
import matplotlib.pyplot as plt
import numpy as np

import rotorcue as rc

washout = rc.load_washout("paper")
pitch, surge = washout.axes["pitch"], washout.axes["surge"]
print("pitch channel:", pitch)
print("surge channel:", surge)

# %% [markdown]
# ## 1. Test 1 by hand
#
# With the paper's settings the pitch high-pass is second order (omega_b = 0) and the tilt's
# low-pass second order:
#
# $$ HP(s) = \frac{s^2}{s^2 + 2 \zeta \omega_n s + \omega_n^2}, \qquad
#    LP(s) = \frac{\omega_{lp}^2}{s^2 + 2 \zeta_{lp} \omega_{lp} s + \omega_{lp}^2}. $$
#
# For small angles the tilt is K_x LP(s) f_x / g, so the simulator's pitch over the aircraft's is
#
# $$ \frac{\theta_{sim}}{\theta} = K_\theta HP(s) + K_x LP(s) \frac{f_x}{g \theta}, $$
#
# with f_x / (g theta) = +1 in the original test 1, 0 with the surge input left out, -1 with it
# inverted. While the tilt rate stays below its limit this is the whole answer.


# %%
def by_hand(omega, ratio):
    """theta_sim / theta for f_x = ratio * g * theta (the closed form above)."""
    s = 1j * np.asarray(omega)
    hp = s**2 / (s**2 + 2 * pitch["zeta"] * pitch["omega_n"] * s + pitch["omega_n"] ** 2)
    lp = surge["omega_lp"] ** 2 / (s**2 + 2 * surge["zeta_lp"] * surge["omega_lp"] * s + surge["omega_lp"] ** 2)
    return pitch["gain"] * hp + surge["gain"] * lp * ratio


variants = {"gravity": 1.0, "zero": 0.0, "inverted": -1.0}
fig, (gain_ax, phase_ax) = plt.subplots(2, 1, sharex=True, figsize=(7.6, 5.6), layout="constrained")
dense = np.logspace(-1, 1.2, 200)
for (variant, ratio), colour in zip(variants.items(), ("C2", "C3", "C4")):
    rows = rc.omct(washout, tests=[1], test1_surge=variant).curve(1)
    omega = np.array([r["omega_rad_s"] for r in rows])
    gain_ax.loglog(
        dense, np.abs(by_hand(dense, ratio)), "-", color=colour, lw=1, label=f"f_x = {ratio:+g} g theta: by hand"
    )
    gain_ax.loglog(omega, [r["gain"] for r in rows], "o", color=colour, label=f"test 1, surge '{variant}': rotorcue")
    phase_ax.semilogx(dense, np.degrees(np.angle(by_hand(dense, ratio))), "-", color=colour, lw=1)
    phase_ax.semilogx(omega, [r["phase_deg"] for r in rows], "o", color=colour)
    low = omega <= 1.0  # the tilt rate stays below 3 deg/s there at the table's amplitudes
    assert np.allclose(
        [r["gain"] for r in rows if r["omega_rad_s"] <= 1.0], np.abs(by_hand(omega[low], ratio)), rtol=2e-3
    )
gain_ax.set_ylabel("gain (rad/rad)")
phase_ax.set_ylabel("phase (deg)")
phase_ax.set_xlabel("frequency (rad/s)")
gain_ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), fontsize="small")
gain_ax.set_title("Test 1: pitch, with the surge input as g sin(theta), left out, or inverted")

# %% [markdown]
# **Exercise 1.** What does test 1 tend to at low frequency, and why? *Answer:* K_x = 0.7: the
# pitch high-pass passes nothing, the tilt low-pass passes everything, so the simulator pitches by
# K_x theta through tilt coordination alone. Without the surge input it tends to 0.

# %%
low = rc.omct(washout, tests=[1]).curve(1)[0]
print(f"test 1 at {low['omega_rad_s']} rad/s: {low['gain']:.3f} (K_x = {surge['gain']})")
assert abs(low["gain"] - surge["gain"]) < 0.02

# %% [markdown]
# ## 2. The hover's own pitch
#
# Fly the ADS-33 hover and run the tailored OMCT: its inputs are the task's own spectra at the
# OMCT frequencies (amplitude and phase of each input against the pitch acceleration).

# %%
trace = rc.fly("hover", seed=1)
tailored = rc.tailored_omct(trace, washout)
g = washout.gravity
rows = {r["omega_rad_s"]: r for r in tailored.curve("pitch")}
ratios = {}
for row in tailored.extra["inputs"]:
    omega = row["omega_rad_s"]
    if omega in rows and row["missing_reason"] is None:
        # theta = -q_dot / omega^2: its amplitude q_dot / omega^2, its phase 180 deg from q_dot's.
        theta = row["pitch_acceleration_amp"] / omega**2 * np.exp(1j * np.pi)
        ratios[omega] = row["surge_amp"] * np.exp(1j * np.radians(row["surge_phase_deg"])) / (g * theta)
for omega, ratio in ratios.items():
    print(f"{omega:6.3f} rad/s: f_x / (g theta) = {abs(ratio):.3f} at {np.degrees(np.angle(ratio)):4.0f} deg")

# %% [markdown]
# Below 1 rad/s the hover's f_x is 4-10 % of g sin(theta) (26 % at 1 rad/s): the helicopter's pitch comes
# with almost no surge specific force, so it is test 1 with the surge input *left out*, not the
# original test 1, and the low-frequency gain goes with it. (An earlier version of this notebook
# said "nearly the opposite of g sin(theta)"; the numbers say nearly zero.)
#
# **Exercise 2.** Predict the tailored pitch response from the closed form and the hover's own
# ratio, then compare with the tailored OMCT. *Answer:* they agree at every frequency (checked
# below), so the loss is the tilt coordination having almost nothing to coordinate.

# %%
fig, ax = plt.subplots(figsize=(7.6, 3.8), layout="constrained")
omega = np.array(sorted(ratios))
predicted = np.array([by_hand(w, ratios[w]) for w in omega])
measured = np.array([rows[w]["gain"] for w in omega])
assert np.allclose(measured, np.abs(predicted), rtol=5e-3), (measured, np.abs(predicted))
ax.loglog(omega, measured, "o", label="tailored pitch (hover): rotorcue")
ax.loglog(omega, np.abs(predicted), "-", label="by hand, the hover's f_x / (g theta)")
for (variant, ratio), colour in zip(variants.items(), ("C2", "C3", "C4")):
    ax.loglog(
        dense, np.abs(by_hand(dense, ratio)), ":", color=colour, lw=1, label=f"test 1, surge '{variant}' (by hand)"
    )
ax.set_xlabel("frequency (rad/s)")
ax.set_ylabel("gain (rad/rad)")
ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), fontsize="small")
ax.set_title("The hover's tailored pitch against test 1's three surge inputs")
