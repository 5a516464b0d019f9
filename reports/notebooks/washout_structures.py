# ---
# jupyter:
#   jupytext:
#     text_representation:
#       extension: .py
#       format_name: percent
# ---

# %% [markdown]
# # How was the SRS washout wired, and how can a figure tell?
#
# A classical washout cues a sustained surge specific force two ways at once: the translational
# channel moves the platform (a high-pass, since the stroke is short) and tilt coordination
# pitches it (a low-pass, rate-limited), so that gravity supplies the rest. How the two are
# joined is the *structure*, and the reference does not say which the SRS used:
#
# * `uncompensated`: the translational channel sees the scaled specific force K_x f_x alone, so
#   the simulator's surge specific force is the plain sum of the two channels,
#   f_sim = K_x [HP(s) + LP(s)] f_x.
# * `reid-nahon` (Reid and Nahon's wiring): the specific force is rotated into the inertial frame
#   with the whole simulator attitude, tilt included, so the translational channel sees
#   K_x f_x - g theta_tilt and makes up for the tilt: f_sim = K_x [HP(s) (1 - LP(s)) + LP(s)] f_x.
#
# The packaged settings files carry `uncompensated`, the wiring that reproduces the most of the
# reference's figures (three against two: the omct-sensitivity report's evidence table); one
# argument, `structure=`, switches it.
#
# (Small angles; body axes x forward, z down; pitching nose-up by theta gives a forward specific
# force g sin(theta), so the tilt theta_tilt = K_x LP(s) f_x / g supplies K_x LP(s) f_x.)

# %%
import matplotlib.pyplot as plt
import numpy as np

import rotorcue as rc

structures = ("uncompensated", "reid-nahon")
washouts = {s: rc.load_washout("paper", structure=s) for s in structures}
surge = washouts["uncompensated"].axes["surge"]
print("surge channel (paper settings):", surge)


def channels(omega):
    """HP(j omega), LP(j omega) of the paper's surge channel (second order each, omega_b = 0)."""
    s = 1j * np.asarray(omega)
    hp = s**2 / (s**2 + 2 * surge["zeta"] * surge["omega_n"] * s + surge["omega_n"] ** 2)
    lp = surge["omega_lp"] ** 2 / (s**2 + 2 * surge["zeta_lp"] * surge["omega_lp"] * s + surge["omega_lp"] ** 2)
    return hp, lp


def by_hand(omega, structure):
    hp, lp = channels(omega)
    return surge["gain"] * (hp + lp if structure == "uncompensated" else hp * (1 - lp) + lp)


# %% [markdown]
# ## 1. Test 6 in both structures, against the closed forms
#
# A small input (a tenth of the table's amplitude) keeps the tilt below its rate limit, so the
# analytic OMCT must equal the closed forms above. The reference's App. D-4 describes test 6 as
# exactly that breakdown ("the translational channel which is a high pass filter and the tilt
# coordination which is a low pass filter", Fig. D-8: both channels and their total).

# %%
dense = np.logspace(-1, np.log10(15.849), 300)
hp, lp = channels(dense)
fig, (gain_ax, phase_ax) = plt.subplots(2, 1, sharex=True, figsize=(7.6, 5.6), layout="constrained")
gain_ax.loglog(dense, surge["gain"] * np.abs(hp), ":", color="grey", label="translational channel K_x HP")
gain_ax.loglog(dense, surge["gain"] * np.abs(lp), "--", color="grey", label="tilt channel K_x LP")
for structure, colour in zip(structures, ("C0", "C1")):
    rows = rc.omct(washouts[structure], tests=[6], amplitude_scale=0.1).curve(6)
    omega = np.array([r["omega_rad_s"] for r in rows])
    gain = np.array([r["gain"] for r in rows])
    phase = np.array([r["phase_deg"] for r in rows])
    expected = by_hand(omega, structure)
    assert np.allclose(gain, np.abs(expected), rtol=1e-6), structure
    assert np.all(np.abs((phase - np.degrees(np.angle(expected)) + 180) % 360 - 180) < 1e-4), structure
    gain_ax.loglog(dense, np.abs(by_hand(dense, structure)), "-", color=colour, lw=1, label=f"{structure}: by hand")
    gain_ax.loglog(omega, gain, "o", color=colour, label=f"{structure}: rotorcue")
    phase_ax.semilogx(dense, np.degrees(np.angle(by_hand(dense, structure))), "-", color=colour, lw=1)
    phase_ax.semilogx(omega, phase, "o", color=colour)
gain_ax.set_ylim(1e-2, 1.5)
gain_ax.set_ylabel("gain (-)")
phase_ax.set_ylabel("phase (deg)")
phase_ax.set_xlabel("frequency (rad/s)")
gain_ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), fontsize="small")
gain_ax.set_title("Test 6, small input: two wirings of the same two channels")

# %% [markdown]
# **Exercise 1.** Test 6 at 1 rad/s by hand. With omega_n = 1, zeta = 1: HP(j) = -1 / (2j) =
# 0.5j. With omega_lp = 2, zeta_lp = 1: LP(j) = 4 / (3 + 4j) = 0.48 - 0.64j. So the plain sum is
# 0.7 |0.48 - 0.14j| = 0.7 x 0.5 = 0.350, and Reid and Nahon's 0.7 |0.16 - 0.38j| = 0.289.
# *Answer:* checked below against rotorcue.

# %%
for structure, value in (("uncompensated", 0.7 * abs(0.48 - 0.14j)), ("reid-nahon", 0.7 * abs(0.16 - 0.38j))):
    at_one = rc.omct(washouts[structure], tests=[6], amplitude_scale=0.1).curve(6)[5]
    assert at_one["omega_rad_s"] == 1.0 and abs(at_one["gain"] - value) < 1e-9
    print(f"{structure:13}: test 6 at 1 rad/s {at_one['gain']:.4f} (by hand {value:.4f})")

# %% [markdown]
# ## 2. What each structure reproduces
#
# The reference's figures are missing from its text; what it says of them can be measured.
# Its headline amplitude finding (Fig. 4-8, paper Fig. 7) has test 6 at 1 rad/s falling from
# about 0.3 to 0.05 as the input grows from 0.1 to 2 m/s^2. Only a wiring in which nothing makes
# up for a limited tilt can fall that far (the notebook on the tilt rate limiter draws it):

# %%
table_amplitude = rc.omct_signals(tests=[6]).runs[5].amplitude  # m/s^2 at 1 rad/s
for structure in structures:
    gains = [
        rc.omct(washouts[structure], tests=[6], amplitude_scale=a / table_amplitude).curve(6)[5]["gain"]
        for a in (0.1, 2.0)
    ]
    print(f"{structure:13}: {gains[0]:.3f} at 0.1 m/s^2 -> {gains[1]:.3f} at 2 m/s^2 (reference: ~0.3 -> 0.05)")

# %% [markdown]
# **Exercise 2.** Which structure does App. D-4's breakdown describe? *Answer:* `uncompensated`:
# its test 6 is the sum of the two channels to rounding, while Reid and Nahon's differs from that
# sum by K_x |HP LP| = 0.7 x 0.5 x 0.8 = 0.28 at 1 rad/s (checked below). Tests 1, 7 and 10 cannot tell:
# they are identical in both wirings.

# %%
omega = np.array([0.1, 0.398, 1.0, 2.512, 6.31])
hp, lp = channels(omega)
for structure in structures:
    rows = rc.omct(washouts[structure], tests=[6], amplitude_scale=0.1).curve(6)
    response = {r["omega_rad_s"]: r["gain"] * np.exp(1j * np.radians(r["phase_deg"])) for r in rows}
    gap = np.abs(np.array([response[w] for w in omega]) - surge["gain"] * (hp + lp))
    print(f"{structure:13}: |test 6 - (K_x HP + K_x LP)| = {np.round(gap, 4)}")
    assert (gap.max() < 1e-6) == (structure == "uncompensated")
    if structure == "reid-nahon":
        assert np.allclose(gap, surge["gain"] * np.abs(hp * lp), rtol=1e-6)
for test in (1, 7, 10):
    a, b = (rc.omct(washouts[s], tests=[test]).curve(test) for s in structures)
    assert all(abs(x["gain"] / y["gain"] - 1) < 1e-12 for x, y in zip(a, b))
print("tests 1, 7 and 10: identical in both structures")
