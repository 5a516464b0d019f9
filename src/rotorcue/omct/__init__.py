"""Objective Motion Cueing Test: signals, analytic and time-domain runs, sweeps, criteria.

``rotorcue.omct`` is also the library's ``rc.omct(washout, ...)`` (see :func:`rotorcue.api.omct`):
the package and the function share the name the field uses, so this module is callable and
hands the call to the public API (looked up at call time; the API sits above this layer).
"""
import importlib
import sys
import types


class _CallableModule(types.ModuleType):
    def __call__(self, *args, **kwargs):
        return importlib.import_module("rotorcue.api").omct(*args, **kwargs)


sys.modules[__name__].__class__ = _CallableModule
