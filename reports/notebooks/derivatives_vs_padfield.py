# ---
# jupyter:
#   jupytext:
#     text_representation:
#       extension: .py
#       format_name: percent
# ---

# %% [markdown]
# # Where do our derivatives and Padfield's part, and why?
#
# rotorcue's Lynx is a 3-DOF model: quasi-steady flapping, a spring-less hinge, the hub right
# above the c.g., no H-force, no tail plane. Padfield's Helisim has all of those. The heave
# derivatives come from the inflow and should agree; the pitch damping and cyclic power come
# mostly from the hub moment and should not - until the hub stiffness is switched on.

# %%
import rotorcue as rc

for hub in (False, True):
    report = rc.helicopter("lynx", hub_stiffness=hub).derivative_report(0.0, compare_padfield=True)
    ours, theirs = (
        {**report["stability"], **report["control"]},
        {**report["padfield"]["stability"], **report["padfield"]["control"]},
    )
    print(
        f"hub stiffness {'on ' if hub else 'off'}:",
        ", ".join(f"{k} {ours[k]:.3g} (Padfield {theirs[k]:.3g})" for k in ("Zw", "Z_theta0", "Mq", "M_theta1s")),
    )

# %% [markdown]
# The cyclic naming matters: rotorcue's models take Padfield's theta1s (aft-positive); the
# reference's theta1c is forward-positive (= -theta1s), and Padfield's theta1c is *lateral*. The
# reference's Table 3-3 compared its X_theta1c with the lateral derivative (2) and found a large
# gap; compared with X_theta1s, as here, the two agree within 6 %:

# %%
report = rc.helicopter("lynx").derivative_report(0.0, compare_padfield=True)
print(report["control"]["X_theta1s"], report["padfield"]["control"]["X_theta1s"])
for note in report["notes"]:
    print("-", note)

# %% [markdown]
# ## The 6-DOF Lynx against Helisim in hover
#
# The 6-DOF model has the hub spring, the H-force, the tail plane and fin, and flaps with its
# own dynamics (quasi-steady in the derivatives, as Padfield tabulates them). Its 22 principal
# derivatives against Padfield's, on log axes of magnitude (a sign that differs is drawn as a
# cross), with the 25 % band:

# %%
import matplotlib.pyplot as plt
import numpy as np

six = rc.helicopter("lynx-6dof").derivative_report(0.0, compare_padfield=True)
names = list(six["principal"])
ours = np.array([six["principal"][k] for k in names])
theirs = np.array([six["padfield_principal"][k] for k in names])
same_sign = np.sign(ours) == np.sign(theirs)
fig, (ax, eig_ax) = plt.subplots(1, 2, figsize=(10.5, 4.6), layout="constrained")
span = np.array([1e-3, 300.0])
ax.loglog(span, span, "k-", lw=0.8, label="equal")
ax.fill_between(span, span / 1.25, span * 1.25, color="grey", alpha=0.2, label="within 25 %")
ax.loglog(np.abs(theirs[same_sign]), np.abs(ours[same_sign]), "o", label="same sign")
if not same_sign.all():  # a legend lists only what is drawn
    ax.loglog(np.abs(theirs[~same_sign]), np.abs(ours[~same_sign]), "x", color="C3", label="opposite sign")
for k, x, y in zip(names, np.abs(theirs), np.abs(ours)):
    if abs(y / x - 1) > 0.25:
        ax.annotate(k, (x, y), textcoords="offset points", xytext=(4, -10), fontsize="x-small")
ax.set_xlabel("|Padfield's Helisim| (SI, per unit state or control)")
ax.set_ylabel("|rotorcue 6-DOF|")
ax.set_title("Principal derivatives, hover")
ax.legend(loc="upper left", fontsize="small")
for source, marker in ((six["eigenvalues"], "o"), (six["padfield_eigenvalues"], "+")):
    z = np.array(source)
    eig_ax.plot(
        z[:, 0],
        z[:, 1],
        marker,
        ms=8,
        mfc="none",
        ls="none",
        label="rotorcue 6-DOF" if marker == "o" else "Padfield's Helisim",
    )
eig_ax.axvline(0, color="grey", lw=0.8)
eig_ax.set_xlabel("real part (1/s)")
eig_ax.set_ylabel("imaginary part (rad/s)")
eig_ax.set_title("Eigenvalues, hover")
eig_ax.legend(loc="upper left", fontsize="small")
within = np.abs(ours / theirs - 1) <= 0.25
print(
    f"{within.sum()} of {len(names)} principal derivatives within 25 %; outside: "
    + ", ".join(k for k, ok in zip(names, within) if not ok)
)

# %% [markdown]
# **Exercise.** In hover the roll motion is nearly decoupled and fast, so its subsidence mode
# should sit close to the roll damping L_p alone (a one-state model, p-dot = L_p p). Is it, for
# both models? *Answer:* yes, within 2 % (checked below); the 7 % gap in L_p between the models
# therefore shows, nearly whole, as a 7 % gap in the roll mode.

# %%
for label, modes, lp in (
    ("rotorcue", six["modes"], six["principal"]["Lp"]),
    ("Padfield", six["padfield_modes"], six["padfield_principal"]["Lp"]),
):
    roll = next(m for m in modes if m["mode"] == "roll subsidence")["eigenvalue"][0]
    assert abs(roll / lp - 1) < 0.02, (label, roll, lp)
    print(f"{label:8}: roll subsidence {roll:.3f} 1/s, L_p {lp:.3f} 1/s")
