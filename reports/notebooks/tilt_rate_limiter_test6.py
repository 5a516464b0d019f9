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
# Test 6 drives the surge specific force with a sine and measures the simulator's surge
# specific force. Low frequencies reach the pilot through tilt coordination (the cockpit
# pitches so gravity supplies the force), high frequencies through the surge high-pass.
# The tilt is rate-limited (3 deg/s by default) to stay below the canal threshold, so the
# result depends on the input *amplitude* - something a linear frequency response cannot show.

# %%
import numpy as np

from rotorcue.cueing.parameters import load_washout
from rotorcue.omct.amplitude import amplitude_dependence, matching_rate_limit
from rotorcue.omct.describing import rate_limiter_df

washout = load_washout("paper")

# %% [markdown]
# The tilt command at 1 rad/s is K_x |LP(j)| A / g. The limiter starts to act when its rate,
# omega times that amplitude, exceeds the limit:

# %%
lp = abs(4 / (3 + 4j))  # LP(j) for omega_lp = 2 rad/s, zeta = 1
for amplitude in (0.5, 1.0, 2.0):
    tilt = washout.axes["surge"]["gain"] * lp * amplitude / washout.gravity
    n = rate_limiter_df(tilt, 1.0, washout.rate_limit)
    print(f"A = {amplitude} m/s^2: tilt {np.degrees(tilt):.2f} deg, rate {np.degrees(tilt):.2f} deg/s, "
          f"describing function |N| = {abs(n):.3f}, phase {np.degrees(np.angle(n)):.1f} deg")

# %% [markdown]
# Through the whole washout, analytic (describing function) and nonlinear time domain:

# %%
for row in amplitude_dependence(washout, (0.5, 1.0, 1.5, 2.0)):
    print(f"{row['amplitude_m_s2']:4} m/s^2  {row['method']:8}  gain {row['gain']:.3f}  phase {row['phase_deg']:7.1f}")

# %% [markdown]
# The reference reads test 6 at 1 rad/s falling to about 0.05 at 2 m/s^2, with an unstated limit.
# The describing function depends on R / (a omega) only, so the gain at one frequency has a floor:

# %%
print(matching_rate_limit(washout))
