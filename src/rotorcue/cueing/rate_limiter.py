"""Per-sample rate limiter, vectorised between the instants where it acts.

y[k] = y[k-1] + clip(u[k] - y[k-1], -R dt, R dt). Chosen over a continuous
high-gain limiter because it is exactly transparent when not limiting (the
analytic response is then exact), it is what a real-time MCA runs, and it
converges to the ideal continuous limiter at second order in dt: it leaves the
input one sample late at most and rejoins it exactly on a sample.
"""

import numpy as np


def _ramp_end(u, start, origin, direction, max_step, chunk=256):
    """First j >= start where a ramp from ``origin`` (one ``max_step`` per sample from
    ``start``) is within one step of u, i.e. stops limiting; len(u) if never. Scans in
    growing chunks so a long ramp costs O(length), not O(n)."""
    n = len(u)
    j = start
    while j < n:
        stop = min(n, j + chunk)
        hits = np.flatnonzero(direction * (u[j:stop] - origin) <= max_step * (np.arange(j, stop) - start + 1))
        if hits.size:
            return j + int(hits[0])
        j, chunk = stop, chunk * 2
    return n


def rate_limit(command, max_step, initial=None):
    """Rate-limit a sampled signal.

    Parameters
    ----------
    command : ndarray, shape (n,)
        Unlimited signal.
    max_step : float
        Largest change per sample, R * dt (> 0).
    initial : float, optional
        Output before the first sample (default: ``command[0]``, i.e. start settled).

    Returns
    -------
    limited : ndarray, shape (n,)
    active : bool
        Whether the limit acted on any sample.
    """
    u = np.asarray(command, dtype=float)
    n = len(u)
    y = np.empty_like(u)
    prev = u[0] if initial is None else float(initial)
    # Samples where a settled output would have to move by more than one step.
    jumps = np.flatnonzero(np.abs(np.diff(u)) > max_step) + 1
    k, active = 0, False
    while k < n:
        if abs(u[k] - prev) <= max_step:
            # Transparent: y follows u until the next over-large jump.
            nxt = jumps[np.searchsorted(jumps, k + 1)] if jumps.size and jumps[-1] >= k + 1 else n
            y[k:nxt] = u[k:nxt]
            prev, k = u[nxt - 1], nxt
            continue
        active = True
        direction = np.sign(u[k] - prev)
        start, origin = k, prev
        # Ramp at the limit while u stays more than one step beyond it.
        end = _ramp_end(u, start, origin, direction, max_step)
        y[start:end] = origin + direction * max_step * (np.arange(start, end) - start + 1)
        prev, k = y[end - 1], end
    return y, active
