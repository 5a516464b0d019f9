"""One classical fourth-order Runge-Kutta step, for every fixed-step simulator in rotorcue."""


def rk4_step(f, x, dt):
    """x(t + dt) from x(t) for x' = f(x, stage).

    ``stage`` is where in the step f is evaluated: 0 (start), 1 (the two midpoints), 2 (end),
    so a caller can feed inputs sampled at t, t + dt/2 and t + dt (the task controller's
    references); a zero-order-hold input ignores it. Works on numbers and CasADi symbols.
    """
    k1 = f(x, 0)
    k2 = f(x + dt / 2 * k1, 1)
    k3 = f(x + dt / 2 * k2, 1)
    k4 = f(x + dt * k3, 2)
    return x + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
