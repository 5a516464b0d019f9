"""Objective Motion Cueing Test: signals, analytic and time-domain runs, sweeps, criteria.

A plain package. The library's ``rc.omct(washout, ...)`` is the function
:func:`rotorcue.api.omct`; :mod:`rotorcue` binds that name after loading this package, so the
function, not this package, is what ``rotorcue.omct`` names.
"""
