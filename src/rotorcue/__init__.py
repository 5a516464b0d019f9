"""rotorcue: objective motion-cueing analysis of helicopter flight simulation.

The library in one import (names from :mod:`rotorcue.api`, loaded on first use so that the
command line starts fast)::

    import rotorcue as rc
    w = rc.load_washout("srs_reference", overrides={"surge.omega_n": 0.5})
    res = rc.omct(w, tests=[1, 6, 10], method="analytic")   # OmctResult
    frd = res.frd(6)                                         # control.FrequencyResponseData
    model = rc.helicopter("lynx")
    lin = rc.linearise(model, rc.trim(model, speed=20.0))    # control.StateSpace

Layers (data flows one way): ``rotorcue.heli`` (helicopter models) -> ``rotorcue.mte`` (tasks)
-> ``rotorcue.cueing`` (washout MCA, hexapod) -> ``rotorcue.omct`` -> plots/reports -> CLI.
"""

__version__ = "0.1.0"


# The package rotorcue.omct is loaded here, once, so that the function rc.omct below is what the
# name means: the import system binds a subpackage to its parent only when it first loads it.
from . import omct as _omct_package  # noqa: E402,F401
from .api import __all__  # noqa: E402 (the public names are the API's)
from .api import omct as omct  # noqa: E402
from .memory import keep_freed_memory as _keep_freed_memory  # noqa: E402

_keep_freed_memory()  # numpy's temporaries reuse freed heap instead of faulting in new pages (.memory)


def __getattr__(name):
    if name in __all__:
        from . import api

        return getattr(api, name)
    raise AttributeError(f"module 'rotorcue' has no attribute {name!r}")


def __dir__():
    return sorted(list(globals()) + __all__)
