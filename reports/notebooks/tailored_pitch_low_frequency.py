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
# The original OMCT's test 1 feeds surge with f_x = g sin(theta): an *uncoordinated* pitch, as
# a fixed-wing aircraft pitching at constant speed. Tilt coordination then adds to the pitch
# channel and test 1 tends to K_x at low frequency. A helicopter pitches to accelerate: f_x is
# nearly the opposite of g sin(theta), so the tilt cancels the pitch high-pass instead.

# %%
import numpy as np

from rotorcue.cueing.parameters import load_washout
from rotorcue.heli.helicopter import helicopter
from rotorcue.mte.tasks import fly_task
from rotorcue.omct.analytic import analytic_curve
from rotorcue.omct.definitions import load_signal_table
from rotorcue.omct.tailored_six import run_tailored
from rotorcue.omct.tailored_inputs import estimate_inputs

washout, table = load_washout("paper"), load_signal_table()
omega = np.array([0.4, 0.63, 1.0])
for variant in ("gravity", "zero", "inverted"):
    gain = np.abs(analytic_curve(washout, table.tests[1], omega, variant=variant))
    print(f"test 1, f_x {variant:8}: gain {np.round(gain, 3)}")

# %% [markdown]
# The hover task's own spectra put surge in anti-phase with pitch:

# %%
trace = fly_task(helicopter(), "hover", seed=1)
inputs, notes = estimate_inputs(trace, "spline")
for row in inputs[3:7]:
    print(f"{row['omega_rad_s']:5} rad/s: surge/pitch amplitude {row['surge_amp'] / row['pitch_acceleration_amp']:.2f}, "
          f"relative phase {row['surge_phase_deg']:.0f} deg")

# %% [markdown]
# and the tailored pitch FRF is low at low frequency, like the 'inverted' test 1:

# %%
for row in run_tailored(washout, inputs, "analytic"):
    if row["axis"] == "pitch" and row["omega_rad_s"] <= 1.0:
        print(f"tailored pitch at {row['omega_rad_s']} rad/s: gain {row['gain']:.3f}, phase {row['phase_deg']:.0f} deg")
