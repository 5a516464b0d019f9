"""The allocator setting of :mod:`rotorcue.memory`: freed temporaries are reused, not faulted in again."""

import subprocess
import sys

import pytest

from rotorcue import memory

# A fresh interpreter in which ``import rotorcue`` finds a stand-in for rotorcue.memory that changes
# nothing; the real setting is applied or not, then 20 calls of actuator_lengths on a pose of
# 14,000 samples (a time-domain OMCT record's size) and their minor page faults are counted.
_SCRIPT = """
import importlib.util, resource, sys, types
stand_in = types.ModuleType("rotorcue.memory")
stand_in.keep_freed_memory = lambda: False
sys.modules["rotorcue.memory"] = stand_in
import numpy as np
from rotorcue.cueing.hexapod import actuator_lengths, load_geometry
spec = importlib.util.spec_from_file_location("memory", {path!r})
memory = importlib.util.module_from_spec(spec)
spec.loader.exec_module(memory)
if {keep}:
    assert memory.keep_freed_memory()
geometry, pose = load_geometry(), np.zeros((6, 14_000))
pose[0], pose[4] = 0.1, np.linspace(-0.1, 0.1, 14_000)
actuator_lengths(geometry, pose.T)
before = resource.getrusage(resource.RUSAGE_SELF).ru_minflt
for _ in range(20):
    actuator_lengths(geometry, pose.T)
print(resource.getrusage(resource.RUSAGE_SELF).ru_minflt - before)
"""


def _faults(keep):
    code = _SCRIPT.format(path=memory.__file__, keep=keep)
    return int(subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout)


@pytest.mark.skipif(
    not (sys.platform.startswith("linux") and memory.keep_freed_memory()), reason="glibc's mallopt only"
)
def test_freed_temporaries_are_reused_without_page_faults():
    """A 14,000-sample array is 112 kB, 28 pages of 4 kB. With glibc's defaults the freed top of
    the heap goes back to the system between one temporary and the next, so the calls fault
    their temporaries' pages in again and again (measured: about 600 faults a call, every call);
    with freed memory kept, a call after the first reuses what the first faulted in (measured:
    none). Both counted, in fresh interpreters."""
    assert _faults(keep=False) > 20 * 100
    assert _faults(keep=True) < 100


def test_without_glibc_nothing_is_changed(monkeypatch):
    monkeypatch.setattr(sys, "platform", "darwin")
    assert memory.keep_freed_memory() is False
