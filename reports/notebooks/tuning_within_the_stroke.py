# ---
# jupyter:
#   jupytext:
#     text_representation:
#       extension: .py
#       format_name: percent
# ---

# %% [markdown]
# # Can the washout cue the hover better without leaving the stroke?
#
# Every washout setting trades fidelity against stroke: a lower surge break frequency passes
# more of a sustained acceleration to the pilot, and moves the platform further to do it. The
# optimiser searches the settings for the best fidelity on a task's own motion (its spectra
# through the linear washout, a prediction that takes milliseconds per setting) while the
# predicted stroke stays inside the hexapod's, then checks the best in the nonlinear time domain.
#
# Fidelity here is the objective the tuning report uses (smaller is better): each axis' error
# between the simulator's and the aircraft's motion over the task's spectrum, plus the false cues.

# %%
import matplotlib.pyplot as plt
import numpy as np

import rotorcue as rc

washout = rc.load_washout("srs_reference")
trace = rc.fly("hover", seed=1)
bounds = {"surge.omega_n": (0.3, 2.0), "pitch.omega_n": (0.3, 2.0)}
result = rc.optimise(washout, trace, bounds, maxiter=15, seed=0)
for name, summary in (("baseline", result.baseline), ("best", result.best)):
    settings = ", ".join(f"{k} {v:.3f}" for k, v in summary["settings"].items())
    print(f"{name:8}: objective {summary['objective']:.3f}, stroke used {summary['stroke_used']:.1%} ({settings})")

# %% [markdown]
# ## 1. The trade: the Pareto front
#
# Every setting the search evaluated whose tilt stays inside its rate limit (where the linear
# prediction holds), reduced to those no other beats in both fidelity and stroke:

# %%
front = sorted(result.front, key=lambda p: p["stroke_used"])
fig, ax = plt.subplots(figsize=(7.6, 4.2), layout="constrained")
ax.plot([p["stroke_used"] for p in front], [p["objective"] for p in front], ".-", label="Pareto front (predicted)")
ax.plot(result.baseline["stroke_used"], result.baseline["objective"], "s", ms=8, label="baseline (SRS reference)")
ax.plot(result.best["stroke_used"], result.best["objective"], "*", ms=12, label="best, time domain")
ax.axvline(
    1 - result.stroke_margin, color="grey", ls=":", label=f"stroke limit less the {result.stroke_margin:.0%} margin"
)
ax.set_xlabel("stroke used (fraction of the actuators' stroke)")
ax.set_ylabel("objective (smaller is better)")
ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), fontsize="small")
ax.set_title("The hover: fidelity against stroke")
assert all(a["objective"] > b["objective"] for a, b in zip(front, front[1:]))  # more stroke, better

# %% [markdown]
# **Exercise 1.** The search trusts a linear prediction of the stroke. Does the nonlinear time
# domain agree at the baseline and at the best? *Answer:* within 2 % of the stroke used (checked
# below: two methods, the spectra through the linear washout against the nonlinear run).

# %%
for name, summary in (("baseline", result.baseline), ("best", result.best)):
    predicted, measured = summary["predicted_stroke_used"], summary["stroke_used"]
    print(f"{name:8}: predicted {predicted:.4f}, time domain {measured:.4f}, in stroke {summary['in_stroke']}")
    assert abs(predicted / measured - 1) < 0.02 and summary["in_stroke"]

# %% [markdown]
# ## 2. What the best settings change: test 6
#
# The search drove the surge break frequency to (nearly) its lower bound. In the packaged
# (uncompensated) wiring test 6 is K_x [HP(s) + LP(s)] (the washout structures notebook derives
# it): a lower omega_n lifts the high-pass, and with it the cue, at the hover's frequencies
# (0.3-2 rad/s).


# %%
def test6_by_hand(omega, surge):
    s = 1j * np.asarray(omega)
    hp = s**2 / (s**2 + 2 * surge["zeta"] * surge["omega_n"] * s + surge["omega_n"] ** 2)
    lp = surge["omega_lp"] ** 2 / (s**2 + 2 * surge["zeta_lp"] * surge["omega_lp"] * s + surge["omega_lp"] ** 2)
    return surge["gain"] * (hp + lp)


fig, ax = plt.subplots(figsize=(7.6, 3.8), layout="constrained")
dense = np.logspace(-1, np.log10(15.849), 300)
for name, w, colour in (("baseline", washout, "C1"), ("best", result.best_washout, "C2")):
    assert w.structure == "uncompensated" and w.axes["surge"]["omega_b"] == 0.0
    rows = rc.omct(w, tests=[6], amplitude_scale=0.1).curve(6)
    omega = np.array([r["omega_rad_s"] for r in rows])
    assert np.allclose([r["gain"] for r in rows], np.abs(test6_by_hand(omega, w.axes["surge"])), rtol=1e-6)
    ax.loglog(
        dense,
        np.abs(test6_by_hand(dense, w.axes["surge"])),
        "-",
        color=colour,
        lw=1,
        label=f"{name}: by hand, omega_n {w.axes['surge']['omega_n']:.2f} rad/s",
    )
    ax.loglog(omega, [r["gain"] for r in rows], "o", color=colour, label=f"{name}: rotorcue (test 6)")
ax.axvspan(0.3, 2.0, color="grey", alpha=0.12, label="the hover's surge band")
ax.set_xlabel("frequency (rad/s)")
ax.set_ylabel("test 6 gain (-)")
ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), fontsize="small")
ax.set_title("Test 6 before and after tuning for the hover")

# %% [markdown]
# **Exercise 2.** Where does the extra stroke go? The platform's surge displacement per unit
# of aircraft specific force is the translational channel's acceleration over s^2; in this
# wiring the channel sees K_x f_x alone, so x / f_x = K_x HP(s) / s^2 =
# K_x / (s^2 + 2 zeta omega_n s + omega_n^2): at low frequency K_x / omega_n^2, so a lower break
# frequency costs stroke as its inverse square. Check it against python-control's frequency
# response of the linear washout (`rc.washout_system`), and compare the two settings at the
# hover's frequencies. *Answer:* equal (checked below); the ratio is printed.

# %%
import control as ct


def surge_displacement_by_hand(omega, surge):
    s = 1j * np.asarray(omega)
    hp = s**2 / (s**2 + 2 * surge["zeta"] * surge["omega_n"] * s + surge["omega_n"] ** 2)
    return surge["gain"] * hp / s**2


omega = np.array([0.3, 0.5, 1.0, 2.0])
per_force = {}
for name, w in (("baseline", washout), ("best", result.best_washout)):
    linear = rc.washout_system(w, linear=True)
    path = linear[linear.output_labels.index("simulator_x"), linear.input_labels.index("specific_force_x")]
    from_control = ct.frequency_response(path, omega).complex
    by_hand = surge_displacement_by_hand(omega, w.axes["surge"])
    assert np.allclose(from_control, by_hand, rtol=1e-6), name
    per_force[name] = np.abs(by_hand)
    print(f"{name:8}: |x / f_x| at {omega} rad/s = {np.round(per_force[name], 3)} m per m/s^2")
print("ratio best / baseline:", np.round(per_force["best"] / per_force["baseline"], 2))
assert np.all(per_force["best"] > per_force["baseline"])
