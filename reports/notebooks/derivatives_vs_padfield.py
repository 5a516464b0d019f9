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
    ours, theirs = {**report["stability"], **report["control"]}, {**report["padfield"]["stability"],
                                                                   **report["padfield"]["control"]}
    print(f"hub stiffness {'on ' if hub else 'off'}:",
          ", ".join(f"{k} {ours[k]:.3g} (Padfield {theirs[k]:.3g})" for k in ("Zw", "Z_theta0", "Mq", "M_theta1s")))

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
