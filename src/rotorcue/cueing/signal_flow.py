"""The classical washout's signal flow, written once as data.

Every implementation of the washout walks this one list of blocks in order, each block
reading named signals and writing named signals:

* :func:`rotorcue.cueing.washout.build_washout` turns each block into a named
  python-control system and joins them with ``ct.interconnect`` (the reference);
* :class:`rotorcue.cueing.engine.WashoutEngine` applies each block to whole sampled
  records (the fast nonlinear time domain);
* :func:`rotorcue.cueing.linear.linear_responses` multiplies each block's transfer
  function into complex responses, vectorised over frequencies and settings (the fast
  analytic frequency domain).

So the wiring (which signal feeds which block, the tilt signs, the attitude sum, the
attitude each frame rotation uses) exists only here; a new structure is a change to
:func:`signal_flow`, a new kind of block one implementation per evaluator.

Block kinds (``u`` inputs, ``y`` outputs, per-channel settings from ``axes``):

====================  ======================================================================================
``scale_force``       y = f_rest + K (u - f_rest), f_rest = (0, 0, -g) (linear: y = K u on deviations)
``scale``             y = K u
``highpass``          y = HP(s) u, HP of the axis (:func:`rotorcue.cueing.filters.highpass`)
``double_integral``   y = u / s^2
``lowpass``           y = LP(s) u (:func:`rotorcue.cueing.filters.lowpass`)
``tilt``              y = sign asin(u / g) (linear: sign u / g)
``rate_limit``        abs(dy/dt) <= R, tracking u (linear: y = u)
``sum``               y = M u
``to_inertial``       a_I = L_IS(beta) f + g, u = (f_x, f_y, f_z, phi, theta, psi)
                      (linear: (f_x - g theta, f_y + g phi, f_z))
``to_simulator``      f = L_SI(beta) (a - g), u = (a_x, a_y, a_z, phi, theta, psi)
                      (linear: (a_x + g theta, a_y - g phi, a_z))
====================  ======================================================================================

Sign conventions: body axes x forward, y right, z down; Euler angles 3-2-1. Tilt pitches
nose-up for +f_x (theta = asin(f_x / g)) and rolls left-wing-down for +f_y
(phi = -asin(f_y / g)), because a right roll phi turns the rest specific force (0, 0, -g)
into body f_y = -g sin(phi) (:mod:`rotorcue.cueing.rotations`).
"""

from dataclasses import dataclass
from functools import lru_cache

from ..vocabulary import ANGULAR_ACCELERATIONS, SPECIFIC_FORCES, WASHOUT_INPUTS
from .parameters import ROTATIONAL_AXES, STRUCTURES, TRANSLATIONAL_AXES

INPUTS = WASHOUT_INPUTS
ATTITUDE = ("simulator_roll", "simulator_pitch", "simulator_yaw")
ROTATIONAL_ATTITUDE = ("highpass_roll_angle", "highpass_pitch_angle", "highpass_yaw_angle")
OUTPUTS = (
    "simulator_specific_force_x",
    "simulator_specific_force_y",
    "simulator_specific_force_z",
    *ATTITUDE,
    "simulator_x",
    "simulator_y",
    "simulator_z",
)
TILT = ("tilt_pitch", "tilt_roll")
KINDS = (
    "scale_force",
    "scale",
    "highpass",
    "double_integral",
    "lowpass",
    "tilt",
    "rate_limit",
    "sum",
    "to_inertial",
    "to_simulator",
)
_XYZ = ("x", "y", "z")


@dataclass(frozen=True)
class Block:
    """One block of the flow.

    Attributes
    ----------
    name : str
        Unique block name (also the python-control system's name).
    kind : str
        One of :data:`KINDS`.
    inputs, outputs : tuple of str
        Signal names read and written.
    axes : tuple of str
        Washout axis whose settings each channel uses (``scale*``, ``highpass``, ``lowpass``).
    matrix : tuple of tuple of float
        ``sum`` blocks: y = M u.
    signs : tuple of float
        ``tilt`` blocks: the sign of each channel's angle.
    """

    name: str
    kind: str
    inputs: tuple
    outputs: tuple
    axes: tuple = ()
    matrix: tuple = ()
    signs: tuple = ()


def translational_attitude(structure):
    """The attitude signals (roll, pitch, yaw) that rotate the scaled specific force into the
    inertial frame: the whole simulator attitude (``reid-nahon``) or the rotational channel's
    alone (``uncompensated``)."""
    if structure == "reid-nahon":
        return list(ATTITUDE)
    if structure == "uncompensated":
        return list(ROTATIONAL_ATTITUDE)
    raise ValueError(f"structure {structure!r}; valid: {STRUCTURES}")


@lru_cache(maxsize=None)
def signal_flow(structure):
    """The washout's blocks in evaluation order (every block's inputs are written earlier).

    Parameters
    ----------
    structure : {"reid-nahon", "uncompensated"}

    Returns
    -------
    tuple of Block
    """
    scaled_f = tuple(f"scaled_{name}" for name in SPECIFIC_FORCES)
    blocks = [
        Block("scale_specific_force", "scale_force", SPECIFIC_FORCES, scaled_f, TRANSLATIONAL_AXES),
        Block(
            "scale_angular_acceleration",
            "scale",
            ANGULAR_ACCELERATIONS,
            tuple(f"scaled_{name}" for name in ANGULAR_ACCELERATIONS),
            ROTATIONAL_AXES,
        ),
    ]
    for axis in ROTATIONAL_AXES:
        blocks += [
            Block(
                f"highpass_{axis}",
                "highpass",
                (f"scaled_{axis}_acceleration",),
                (f"highpass_{axis}_acceleration",),
                (axis,),
            ),
            Block(
                f"integrate_{axis}", "double_integral", (f"highpass_{axis}_acceleration",), (f"highpass_{axis}_angle",)
            ),
        ]
    lowpassed = ("lowpass_specific_force_x", "lowpass_specific_force_y")
    commands = ("tilt_pitch_command", "tilt_roll_command")
    blocks += [
        Block("tilt_lowpass_surge", "lowpass", (scaled_f[0],), (lowpassed[0],), ("surge",)),
        Block("tilt_lowpass_sway", "lowpass", (scaled_f[1],), (lowpassed[1],), ("sway",)),
        Block("tilt_angle", "tilt", lowpassed, commands, signs=(1.0, -1.0)),
        Block("tilt_rate_limiter", "rate_limit", commands, TILT),
        # attitude = rotational-channel angle + tilt: roll += tilt_roll, pitch += tilt_pitch.
        Block(
            "attitude",
            "sum",
            ROTATIONAL_ATTITUDE + TILT,
            ATTITUDE,
            matrix=((1, 0, 0, 0, 1), (0, 1, 0, 1, 0), (0, 0, 1, 0, 0)),
        ),
    ]
    inertial = tuple(f"inertial_acceleration_{c}" for c in _XYZ)
    acceleration = tuple(f"simulator_acceleration_{c}" for c in _XYZ)
    blocks.append(Block("to_inertial", "to_inertial", scaled_f + tuple(translational_attitude(structure)), inertial))
    for axis, c, a_i, a_s in zip(TRANSLATIONAL_AXES, _XYZ, inertial, acceleration):
        blocks += [
            Block(f"highpass_{axis}", "highpass", (a_i,), (a_s,), (axis,)),
            Block(f"integrate_{axis}", "double_integral", (a_s,), (f"simulator_{c}",)),
        ]
    blocks.append(Block("to_simulator", "to_simulator", acceleration + ATTITUDE, OUTPUTS[:3]))
    return tuple(blocks)
