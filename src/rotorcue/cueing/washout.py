"""The six-axis classical washout (Reid & Nahon) as python-control interconnections.

Block diagram (DESIGN section 5), every arrow a named signal:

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
(``linear=True``) uses small angles, a linear tilt and no rate limiter, and takes
*deviations from rest* (f - (0, 0, -g)) as its specific-force inputs and outputs.
"""
import math

import control as ct
import numpy as np

from .filters import highpass, lowpass
from .parameters import ROTATIONAL_AXES, STRUCTURES, TRANSLATIONAL_AXES
from .rotations import to_body, to_inertial

SPECIFIC_FORCES = ("specific_force_x", "specific_force_y", "specific_force_z")
ANGULAR_ACCELERATIONS = ("roll_acceleration", "pitch_acceleration", "yaw_acceleration")
INPUTS = SPECIFIC_FORCES + ANGULAR_ACCELERATIONS
OUTPUTS = ("simulator_specific_force_x", "simulator_specific_force_y", "simulator_specific_force_z",
           "simulator_roll", "simulator_pitch", "simulator_yaw", "simulator_x", "simulator_y", "simulator_z")
_XYZ = ("x", "y", "z")
_TILT_AXIS = {"surge": "x", "sway": "y"}
# The continuous reference approximates the ideal rate limiter by high-gain tracking:
# d(tilt)/dt = clip((command - tilt) / tau, -R, R). tau = 1 ms keeps its lag (tau*omega)
# below 1e-3 rad of phase at the OMCT's tilt frequencies while staying integrable.
TRACKING_TIME_CONSTANT = 1e-3


def translational_attitude(structure):
    """The attitude signals (roll, pitch, yaw) that rotate the scaled specific force into the
    inertial frame: the whole simulator attitude (``reid-nahon``) or the rotational channel's
    alone (``uncompensated``)."""
    if structure == "reid-nahon":
        return ["simulator_roll", "simulator_pitch", "simulator_yaw"]
    if structure == "uncompensated":
        return ["highpass_roll_angle", "highpass_pitch_angle", "highpass_yaw_angle"]
    raise ValueError(f"structure {structure!r}; valid: {STRUCTURES}")


def _filter_block(num, den, inp, out, name):
    return ct.tf2ss(ct.tf(num, den), inputs=[inp], outputs=[out], name=name)


def static_gain(matrix, inputs, outputs, name):
    """A named memoryless linear block y = D u."""
    return ct.ss(np.zeros((0, 0)), np.zeros((0, len(inputs))), np.zeros((len(outputs), 0)),
                 np.atleast_2d(matrix), inputs=list(inputs), outputs=list(outputs), name=name)


def washout_blocks(params, linear=False):
    """Every block of the washout as a named python-control system.

    Parameters
    ----------
    params : WashoutParameters
    linear : bool
        Small-angle blocks, no rate limiter (for the analytic frequency response).

    Returns
    -------
    dict
        ``{block_name: InputOutputSystem}``; replace any entry with a system having
        the same input and output names to swap a channel.
    """
    g = params.gravity
    blocks = {}
    scaled_f = [f"scaled_{name}" for name in SPECIFIC_FORCES]
    gains = [params.axes[a]["gain"] for a in TRANSLATIONAL_AXES]
    if linear:
        blocks["scale_specific_force"] = static_gain(np.diag(gains), SPECIFIC_FORCES, scaled_f, "scale_specific_force")
    else:
        # Scaling acts on the deviation from rest: f_s = f_rest + K (f - f_rest), f_rest = (0, 0, -g).
        rest = np.array([0.0, 0.0, -g])
        blocks["scale_specific_force"] = ct.nlsys(
            None, lambda t, x, u, p: rest + np.array(gains) * (u - rest),
            inputs=list(SPECIFIC_FORCES), outputs=scaled_f, name="scale_specific_force")
    scaled_alpha = [f"scaled_{name}" for name in ANGULAR_ACCELERATIONS]
    blocks["scale_angular_acceleration"] = static_gain(
        np.diag([params.axes[a]["gain"] for a in ROTATIONAL_AXES]), ANGULAR_ACCELERATIONS, scaled_alpha,
        "scale_angular_acceleration")
    for axis in ROTATIONAL_AXES:
        num, den = highpass(params.axes[axis])
        blocks[f"highpass_{axis}"] = _filter_block(num, den, f"scaled_{axis}_acceleration",
                                                   f"highpass_{axis}_acceleration", f"highpass_{axis}")
        blocks[f"integrate_{axis}"] = _filter_block([1.0], [1.0, 0.0, 0.0], f"highpass_{axis}_acceleration",
                                                    f"highpass_{axis}_angle", f"integrate_{axis}")
    for axis, c in _TILT_AXIS.items():
        num, den = lowpass(params.axes[axis])
        blocks[f"tilt_lowpass_{axis}"] = _filter_block(num, den, f"scaled_specific_force_{c}",
                                                       f"lowpass_specific_force_{c}", f"tilt_lowpass_{axis}")
    lp = ["lowpass_specific_force_x", "lowpass_specific_force_y"]
    # Tilt: pitch nose-up for +f_x (theta = asin(f_x/g)); roll left-wing-down... i.e. phi = -asin(f_y/g)
    # because a right roll phi turns (0, 0, -g) into body f_y = -g sin(phi) (see rotations.py).
    if linear:
        blocks["tilt_angle"] = static_gain([[1 / g, 0.0], [0.0, -1 / g]], lp, ["tilt_pitch", "tilt_roll"], "tilt_angle")
    else:
        blocks["tilt_angle"] = ct.nlsys(
            None, lambda t, x, u, p: np.array([math.asin(u[0] / g), -math.asin(u[1] / g)]),
            inputs=lp, outputs=["tilt_pitch_command", "tilt_roll_command"], name="tilt_angle")
        blocks["tilt_rate_limiter"] = ct.nlsys(
            lambda t, x, u, p: np.clip((u - x) / p["tilt_tracking_time_constant"],
                                       -p["tilt_rate_limit"], p["tilt_rate_limit"]),
            lambda t, x, u, p: x,
            inputs=["tilt_pitch_command", "tilt_roll_command"], outputs=["tilt_pitch", "tilt_roll"],
            states=["tilt_pitch", "tilt_roll"], name="tilt_rate_limiter",
            params={"tilt_rate_limit": params.rate_limit, "tilt_tracking_time_constant": TRACKING_TIME_CONSTANT})
    blocks["attitude"] = static_gain(
        [[1, 0, 0, 0, 1], [0, 1, 0, 1, 0], [0, 0, 1, 0, 0]],
        ["highpass_roll_angle", "highpass_pitch_angle", "highpass_yaw_angle", "tilt_pitch", "tilt_roll"],
        ["simulator_roll", "simulator_pitch", "simulator_yaw"], "attitude")
    attitude = ["simulator_roll", "simulator_pitch", "simulator_yaw"]
    rotating = translational_attitude(params.structure)
    inertial = [f"inertial_acceleration_{c}" for c in _XYZ]
    sim_acc = [f"simulator_acceleration_{c}" for c in _XYZ]
    sim_f = [f"simulator_specific_force_{c}" for c in _XYZ]
    if linear:
        # a_I = L_IS f_s + g ~ (df_x - g theta, df_y + g phi, df_z); f_sim ~ (a_x + g theta, a_y - g phi, a_z).
        blocks["to_inertial"] = static_gain([[1, 0, 0, 0, -g, 0], [0, 1, 0, g, 0, 0], [0, 0, 1, 0, 0, 0]],
                                        scaled_f + rotating, inertial, "to_inertial")
        blocks["to_simulator"] = static_gain([[1, 0, 0, 0, g, 0], [0, 1, 0, -g, 0, 0], [0, 0, 1, 0, 0, 0]],
                                         sim_acc + attitude, sim_f, "to_simulator")
    else:
        gravity = np.array([0.0, 0.0, g])
        blocks["to_inertial"] = ct.nlsys(
            None, lambda t, x, u, p: to_inertial(u[:3], u[3], u[4], u[5]) + gravity,
            inputs=scaled_f + rotating, outputs=inertial, name="to_inertial")
        blocks["to_simulator"] = ct.nlsys(
            None, lambda t, x, u, p: to_body(u[:3] - gravity, u[3], u[4], u[5]),
            inputs=sim_acc + attitude, outputs=sim_f, name="to_simulator")
    for axis, c in zip(TRANSLATIONAL_AXES, _XYZ):
        num, den = highpass(params.axes[axis])
        blocks[f"highpass_{axis}"] = _filter_block(num, den, f"inertial_acceleration_{c}",
                                                   f"simulator_acceleration_{c}", f"highpass_{axis}")
        blocks[f"integrate_{axis}"] = _filter_block([1.0], [1.0, 0.0, 0.0], f"simulator_acceleration_{c}",
                                                    f"simulator_{c}", f"integrate_{axis}")
    return blocks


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
    return ct.interconnect(list(all_blocks.values()), inputs=list(INPUTS), outputs=list(OUTPUTS), name=name,
                           check_unused=False)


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
    blocks = [{"name": name, "inputs": list(block.input_labels), "outputs": list(block.output_labels),
               "kind": "nonlinear" if not isinstance(block, ct.StateSpace) else f"linear, {block.nstates} states"}
              for name, block in washout_blocks(params).items()]
    return {"structure": params.structure, "to_inertial_attitude": translational_attitude(params.structure),
            "blocks": blocks, "inputs": list(INPUTS), "outputs": list(OUTPUTS), "settings": _flat_settings(params)}


def describe_washout(params):
    """Readable description of the interconnection: blocks, their signals, parameters."""
    d = washout_description(params)
    lines = [f"classical washout, structure {d['structure']} (nonlinear interconnection)", "",
             f"to_inertial rotates with: {', '.join(d['to_inertial_attitude'])}", "", "blocks:"]
    for b in d["blocks"]:
        lines.append(f"  {b['name']:<28} {', '.join(b['inputs'])} -> {', '.join(b['outputs'])}  ({b['kind']})")
    lines += ["", f"inputs:  {', '.join(d['inputs'])}", f"outputs: {', '.join(d['outputs'])}", "", "parameters:"]
    for key, value in d["settings"].items():
        lines.append(f"  {key:<20} {value:g}")
    return "\n".join(lines)


def _flat_settings(params):
    table = params.as_table()
    return {f"{axis}.{key}": value for axis, entries in table.items() if isinstance(entries, dict)
            for key, value in entries.items()}
