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
from rotorcue.omct.describing import rate_limiter_df

washout = load_washout("paper")

# %% [markdown]
# The tilt command at 1 rad/s is K_x |LP(j)| A / g. The limiter starts to act when its rate,
# omega times that amplitude, exceeds the limit:

# %%
omega = 1.0  # rad/s
lp = abs(4 / (3 + 4j))  # LP(j omega) for omega_lp = 2 rad/s, zeta = 1
for amplitude in (0.5, 1.0, 2.0):
    tilt = washout.axes["surge"]["gain"] * lp * amplitude / washout.gravity
    n = rate_limiter_df(tilt, omega, washout.rate_limit)
    print(f"A = {amplitude} m/s^2: tilt {np.degrees(tilt):.2f} deg, rate {np.degrees(omega * tilt):.2f} deg/s, "
          f"describing function |N| = {abs(n):.3f}, phase {np.degrees(np.angle(n)):.1f} deg")

# %% [markdown]
# Through the whole washout, analytic (describing function) and nonlinear time domain, in both
# washout structures. `reid-nahon` rotates the scaled specific force into the inertial frame with
# the whole simulator attitude, tilt included, so the translational high-pass sees f - g sin(tilt)
# and makes up for a tilt the limiter holds back; `uncompensated` rotates it with the rotational
# channel's attitude only, so nothing makes up for the limited tilt.

# %%
from rotorcue.omct.amplitude import amplitude_study

rows, matches = amplitude_study(washout, (0.1, 1.0, 1.5, 2.0))
for row in rows:
    print(f"{row['structure']:13}  {row['amplitude_m_s2']:4} m/s^2  {row['method']:8}  gain {row['gain']:.3f}  "
          f"phase {row['phase_deg']:7.1f}")

# %% [markdown]
# The reference reads test 6 at 1 rad/s falling from about 0.3 to about 0.05 at 2 m/s^2, with an
# unstated limit. The describing function depends on R / (a omega) only, so for each structure the
# gain at one frequency has a floor over all limits; only the uncompensated structure gets down to 0.05:

# %%
for structure, match in matches.items():
    print(f"{structure:13}  closest to 0.05: {match['gain']:.3f} at {match['rate_limit_deg_s']:.2f} deg/s "
          f"(reachable: {match['reachable']})")
