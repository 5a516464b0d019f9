"""The one closed-loop flight engine: a model's RK4 closed-loop step chained over the record.

Every flight (:mod:`rotorcue.mte.flight`) writes its closed loop as one CasADi step function
``(x, stage references, gust, parameters) -> x at t + dt``, the controller evaluated at the RK4
stages with the reference sampled at t, t + dt/2 and t + dt (:func:`stage_references`). The
engine chains it over the n steps of the record with CasADi's ``mapaccum``, so the flight is one
call; an SX step is compiled to C where a compiler is found (:mod:`rotorcue.compiled`), any other
step (one holding a rootfinder, MX) runs on CasADi's virtual machine, the fallback.
"""

import numpy as np

from ..compiled import compiled


def stage_references(reference, n, dt):
    """The reference at each step's RK4 stages: array (3 * rows, n) of the rows at t, t + dt/2
    and t + dt, from ``reference(times) -> (rows, len(times))``."""
    half_steps = reference(np.arange(2 * n + 1) * dt / 2)
    return np.vstack([half_steps[:, 0:-1:2], half_steps[:, 1::2], half_steps[:, 2::2]])


def chained(step, n, compile=True):
    """``step`` chained over ``n`` steps (``mapaccum``), compiled when it is an SX function and
    ``compile`` is set (the callers cache the result per model, step and length)."""
    if compile and step.is_a("SXFunction"):
        step = compiled(step)
    return step.mapaccum(f"{step.name()}_flight", n)


def fly_chain(step, x0, stages, gusts, parameters, compile=True, flight=None):
    """Fly a closed-loop step from ``x0`` over ``stages.shape[1]`` steps.

    Parameters
    ----------
    step : casadi.Function
        ``(x, stages[:, k], gusts[:, k], parameters[:, k]) -> x`` one step on.
    x0 : array_like
    stages, gusts, parameters : ndarray, shape (., n)
        Per step.
    compile : bool
    flight : casadi.Function, optional
        ``chained(step, n, compile)`` built already (a caller's cache).

    Returns
    -------
    ndarray, shape (n + 1, len(x0))
        The state at every sample, x0 first.
    """
    flight = flight or chained(step, stages.shape[1], bool(compile))
    accumulated = np.asarray(flight(np.asarray(x0, float), stages, gusts, parameters)).T
    return np.vstack([np.asarray(x0, float), accumulated])
