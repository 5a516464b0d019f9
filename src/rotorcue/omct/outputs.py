"""How each OMCT output signal is formed from the washout's outputs, linearly and nonlinearly.

Rotational outputs are measured through the simulator angle: for a periodic steady state
the fundamental of the angular acceleration is exactly -omega^2 times that of the angle,
so no numerical differentiation is needed. Accelerations without gravity come from
L_SI (a - g) = f: body acceleration = f + g (-sin theta, sin phi cos theta, ...).
"""

import numpy as np

_ANGLE = {"pitch": "simulator_pitch", "roll": "simulator_roll", "yaw": "simulator_yaw"}


def linear_combination(output, omega, gravity):
    """``{linear washout output: coefficient}`` whose sum is the output signal (small angles)."""
    axis, _, kind = output.partition("_")
    if kind == "acceleration" and axis in _ANGLE:
        return {_ANGLE[axis]: -(omega**2)}
    if kind == "angle":
        return {_ANGLE[axis]: 1.0}
    if output == "surge_acceleration":
        return {"simulator_specific_force_x": 1.0, "simulator_pitch": -gravity}
    if output == "sway_acceleration":
        return {"simulator_specific_force_y": 1.0, "simulator_roll": gravity}
    return {f"simulator_{output}": 1.0}


def nonlinear_signal(output, outputs, omega, gravity):
    """(signal array, factor): the output's fundamental is ``factor`` times that of ``signal``."""
    axis, _, kind = output.partition("_")
    if kind == "acceleration" and axis in _ANGLE:
        return outputs[_ANGLE[axis]], -(omega**2)
    if kind == "angle":
        return outputs[_ANGLE[axis]], 1.0
    if output == "surge_acceleration":
        return outputs["simulator_specific_force_x"] - gravity * np.sin(outputs["simulator_pitch"]), 1.0
    if output == "sway_acceleration":
        return (
            outputs["simulator_specific_force_y"]
            + gravity * np.sin(outputs["simulator_roll"]) * np.cos(outputs["simulator_pitch"])
        ), 1.0
    return outputs[f"simulator_{output}"], 1.0
