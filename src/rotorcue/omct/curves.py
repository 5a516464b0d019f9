"""Smooth analytic curves for OMCT figures."""

import numpy as np

from .analytic import analytic_curve

CURVE_POINTS = 200


def omct_curves(washout, table, tests, amplitude_scale=1.0, test1_surge="gravity", cross_output="angle"):
    """``{test: (omega, complex response)}`` on a dense grid spanning the 12 frequencies,
    describing function applied at the table's (interpolated) amplitudes."""
    omega = np.logspace(np.log10(table.frequencies[0]), np.log10(table.frequencies[-1]), CURVE_POINTS)
    curves = {}
    for number in tests:
        test = table.tests[number]
        amplitude = table.amplitude_curve(test.input, omega, amplitude_scale)
        curves[number] = (omega, analytic_curve(washout, test, omega, amplitude, cross_output, test1_surge))
    return curves
