"""The six-axis classical washout (Reid & Nahon) as python-control interconnections.

Each block of :func:`rotorcue.cueing.signal_flow.signal_flow` (the wiring, written once)
becomes a named python-control system; ``ct.interconnect`` joins them by signal name.

Block diagram (docs/design.md §5), every arrow a named signal:

    specific_force_* --scale--> scaled_specific_force_* --+--> to_inertial --> inertial_acceleration_*
          |                                                |        ^                  |
          +--> tilt_lowpass_{surge,sway} --> tilt_angle --> tilt_rate_limiter --+      highpass_{surge,sway,heave}
    *_acceleration --scale--> highpass_{roll,pitch,yaw} --> integrate_* --> attitude (+ tilt) = simulator_*
                                                   simulator_acceleration_* --> integrate --> simulator_x/y/z
                                            to_simulator: L_SI(beta)(a_sim - g) --> simulator_specific_force_*

Two structures, one switch (:func:`translational_attitude`): the attitude that ``to_inertial``
rotates the scaled specific force with, a_I = L_IS(beta_T) f_s + g.

* ``reid-nahon`` (Reid & Nahon): beta_T = simulator attitude, rotational channel + tilt. The
  translational high-pass then sees f_s - g sin(tilt) and makes up for a lagging tilt;
  test 6 (linear) = K [HP (1 - LP) + LP].
* ``uncompensated``: beta_T = rotational-channel attitude only; the tilt is added to the
  output attitude alone. Test 6 (linear) = K (HP + LP), the sum of a high-pass translational
  and a low-pass tilt channel (reference App. D-4).

The nonlinear system uses Euler rotations, asin and the rate limiter; the linear one
(``linear=True``) uses small angles, a linear tilt and a pass-through for the rate limiter, and takes
*deviations from rest* (f - (0, 0, -g)) as its specific-force inputs and outputs.
"""

import control as ct
import numpy as np

from .filters import highpass, lowpass
from .rotations import to_body, to_inertial
from .signal_flow import (  # noqa: F401
    ANGULAR_ACCELERATIONS,
    INPUTS,
    KINDS,
    OUTPUTS,
    SPECIFIC_FORCES,
    signal_flow,
    translational_attitude,
)

# The continuous reference approximates the ideal rate limiter by high-gain tracking:
# d(tilt)/dt = clip((command - tilt) / tau, -R, R). tau = 1 ms keeps it integrable; its lag,
# atan(tau omega), is 1e-4 rad at 0.1 rad/s but 0.016 rad (0.91 deg) at the OMCT's top frequency,
# 15.85 rad/s, which the python-control comparisons of the tilt tests (test 7) allow for.
TRACKING_TIME_CONSTANT = 1e-3


def _filter_block(num, den, block):
    return ct.tf2ss(ct.tf(num, den), inputs=list(block.inputs), outputs=list(block.outputs), name=block.name)


def static_gain(matrix, inputs, outputs, name):
    """A named memoryless linear block y = D u."""
    return ct.ss(
        np.zeros((0, 0)),
        np.zeros((0, len(inputs))),
        np.zeros((len(outputs), 0)),
        np.atleast_2d(matrix),
        inputs=list(inputs),
        outputs=list(outputs),
        name=name,
    )


def _static(block, function):
    return ct.nlsys(
        None, lambda t, x, u, p: function(u), inputs=list(block.inputs), outputs=list(block.outputs), name=block.name
    )


def _block_system(block, params, linear):
    """One flow block (:mod:`.signal_flow`) as a named python-control system."""
    g, kind = params.gravity, block.kind
    gains = [params.axes[a]["gain"] for a in block.axes]
    if kind == "scale_force" and not linear:
        # Scaling acts on the deviation from rest: f_s = f_rest + K (f - f_rest), f_rest = (0, 0, -g).
        rest = np.array([0.0, 0.0, -g])
        return _static(block, lambda u: rest + np.array(gains) * (u - rest))
    if kind in ("scale", "scale_force"):
        return static_gain(np.diag(gains), block.inputs, block.outputs, block.name)
    if kind == "highpass":
        return _filter_block(*highpass(params.axes[block.axes[0]]), block)
    if kind == "lowpass":
        return _filter_block(*lowpass(params.axes[block.axes[0]]), block)
    if kind == "double_integral":
        return _filter_block([1.0], [1.0, 0.0, 0.0], block)
    if kind == "tilt":
        signs = np.array(block.signs)
        if linear:
            return static_gain(np.diag(signs / g), block.inputs, block.outputs, block.name)
        return _static(block, lambda u: signs * np.arcsin(u / g))
    if kind == "rate_limit":
        if linear:
            return static_gain(np.eye(len(block.inputs)), block.inputs, block.outputs, block.name)
        return ct.nlsys(
            lambda t, x, u, p: np.clip(
                (u - x) / p["tilt_tracking_time_constant"], -p["tilt_rate_limit"], p["tilt_rate_limit"]
            ),
            lambda t, x, u, p: x,
            inputs=list(block.inputs),
            outputs=list(block.outputs),
            states=list(block.outputs),
            name=block.name,
            params={"tilt_rate_limit": params.rate_limit, "tilt_tracking_time_constant": TRACKING_TIME_CONSTANT},
        )
    if kind == "sum":
        return static_gain(block.matrix, block.inputs, block.outputs, block.name)
    if kind in ("to_inertial", "to_simulator"):
        sign = 1.0 if kind == "to_inertial" else -1.0
        if linear:
            # to_inertial: (f_x - g theta, f_y + g phi, f_z); to_simulator: (a_x + g theta, a_y - g phi, a_z).
            matrix = [[1, 0, 0, 0, -sign * g, 0], [0, 1, 0, sign * g, 0, 0], [0, 0, 1, 0, 0, 0]]
            return static_gain(matrix, block.inputs, block.outputs, block.name)
        gravity = np.array([0.0, 0.0, g])
        if kind == "to_inertial":
            return _static(block, lambda u: to_inertial(u[:3], u[3], u[4], u[5]) + gravity)
        return _static(block, lambda u: to_body(u[:3] - gravity, u[3], u[4], u[5]))
    raise ValueError(f"block {block.name}: unknown kind {kind!r}; valid: {KINDS}")


def washout_blocks(params, linear=False):
    """Every block of the washout (:func:`.signal_flow.signal_flow`) as a named python-control system.

    Parameters
    ----------
    params : WashoutParameters
    linear : bool
        Small-angle blocks, the rate limiter a pass-through (for the analytic frequency response).

    Returns
    -------
    dict
        ``{block_name: InputOutputSystem}``; replace any entry with a system having
        the same input and output names to swap a channel.
    """
    return {block.name: _block_system(block, params, linear) for block in signal_flow(params.structure)}


def build_washout(params, linear=False, blocks=None):
    """Join the washout blocks with ``ct.interconnect`` (signals connect by name).

    Parameters
    ----------
    params : WashoutParameters
    linear : bool
        The small-angle, rate-limiter-free interconnection (an LTI system).
    blocks : dict, optional
        Replacement blocks by name (see :func:`washout_blocks`).

    Returns
    -------
    control.InterconnectedSystem
        Inputs :data:`INPUTS`, outputs :data:`OUTPUTS`.
    """
    all_blocks = washout_blocks(params, linear)
    all_blocks.update(blocks or {})
    name = "classical_washout_linear" if linear else "classical_washout"
    return ct.interconnect(
        list(all_blocks.values()), inputs=list(INPUTS), outputs=list(OUTPUTS), name=name, check_unused=False
    )


def linear_frequency_response(params, output, input_, omega):
    """Analytic frequency response of the linear washout between one input and one output.

    Parameters
    ----------
    params : WashoutParameters
    output, input_ : str
        Names from :data:`OUTPUTS` and :data:`INPUTS`.
    omega : array_like
        Frequencies (rad/s).

    Returns
    -------
    ndarray of complex
    """
    system = build_washout(params, linear=True)
    i, j = system.output_labels.index(output), system.input_labels.index(input_)
    response = system.frequency_response(np.atleast_1d(np.asarray(omega, dtype=float)))
    return np.asarray(response.complex)[i, j]


def washout_description(params):
    """The interconnection as data: structure, blocks (inputs, outputs, kind), signals, settings."""
    blocks = [
        {
            "name": name,
            "inputs": list(block.input_labels),
            "outputs": list(block.output_labels),
            "kind": "nonlinear" if not isinstance(block, ct.StateSpace) else f"linear, {block.nstates} states",
        }
        for name, block in washout_blocks(params).items()
    ]
    return {
        "structure": params.structure,
        "to_inertial_attitude": translational_attitude(params.structure),
        "blocks": blocks,
        "inputs": list(INPUTS),
        "outputs": list(OUTPUTS),
        "settings": _flat_settings(params),
    }


def describe_washout(params):
    """Readable description of the interconnection: blocks, their signals, parameters."""
    d = washout_description(params)
    lines = [
        f"classical washout, structure {d['structure']} (nonlinear interconnection)",
        "",
        f"to_inertial rotates with: {', '.join(d['to_inertial_attitude'])}",
        "",
        "blocks:",
    ]
    for b in d["blocks"]:
        lines.append(f"  {b['name']:<28} {', '.join(b['inputs'])} -> {', '.join(b['outputs'])}  ({b['kind']})")
    lines += ["", f"inputs:  {', '.join(d['inputs'])}", f"outputs: {', '.join(d['outputs'])}", "", "parameters:"]
    for key, value in d["settings"].items():
        lines.append(f"  {key:<20} {value:g}")
    return "\n".join(lines)


def _flat_settings(params):
    table = params.as_table()
    return {
        f"{axis}.{key}": value
        for axis, entries in table.items()
        if isinstance(entries, dict)
        for key, value in entries.items()
    }


def settled_state(system, u0, duration=300.0):
    """The interconnection's state settled for the first inputs ``u0`` (:data:`INPUTS` order), what
    the engine's ``initial="steady"`` starts from: the final state of ``duration`` seconds of
    their specific forces held (:data:`rotorcue.cueing.engine.HELD_INPUTS`; the angular
    accelerations at zero, as in a trim), from rest (stiff: implicit BDF, which agrees with Radau to
    1e-15 here and with LSODA to 6e-9, at 2 s against LSODA's 5-35 s).
    ``control.find_operating_point`` cannot give it: the double integrators after the high-passes
    have zero input at equilibrium, so their positions are free there and its Jacobian is singular.
    Those positions (and the rotational channels' angles) are set to zero, the platform at neutral,
    as the engine's settled start has them.

    Returns
    -------
    ndarray
        The state vector, for ``input_output_response(..., X0=...)``.
    """
    from .engine import HELD_INPUTS

    time = np.linspace(0.0, duration, 301)
    held = [value if name in HELD_INPUTS else 0.0 for name, value in zip(INPUTS, np.asarray(u0, dtype=float))]
    u = np.repeat(np.asarray(held)[:, None], time.size, axis=1)
    response = ct.input_output_response(
        system, time, u, solve_ivp_method="BDF", solve_ivp_kwargs={"rtol": 1e-9, "atol": 1e-12}
    )
    state = np.asarray(response.states)[:, -1].copy()
    # The double integrals' states are free at equilibrium: at rest, the platform at neutral.
    state[[k for k, label in enumerate(system.state_labels) if label.startswith("integrate_")]] = 0.0
    return state
