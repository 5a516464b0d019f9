"""rotorcue.compiled: a CasADi function compiled to C, cached by its source's hash, equals the
virtual machine's evaluation; without a compiler the function comes back as it is."""

import casadi as ca
import numpy as np
import pytest

from rotorcue.compiled import compiled, compiler


def _function():
    x = ca.SX.sym("x", 3)
    return ca.Function("compiled_check", [x], [ca.vertcat(ca.sin(x[0]) * x[1], ca.exp(x[2]) / (1 + x[0] ** 2))])


@pytest.mark.skipif(compiler() is None, reason="no C compiler on the PATH")
def test_compiled_equals_the_virtual_machine_and_is_cached(tmp_path, monkeypatch):
    """sin(x0) x1 and exp(x2) / (1 + x0^2) at random points: compiled and VM agree to 1e-15
    relative; a second call loads the same library (one file, not rebuilt)."""
    monkeypatch.setenv("ROTORCUE_CACHE", str(tmp_path))
    f = _function()
    native = compiled(f)
    assert native is not f
    points = np.random.default_rng(0).normal(size=(3, 50))
    np.testing.assert_allclose(np.asarray(native.map(50)(points)), np.asarray(f.map(50)(points)), rtol=1e-15)
    libraries = list(tmp_path.glob("compiled_check_*.so"))
    assert len(libraries) == 1
    stamp = libraries[0].stat().st_mtime_ns
    compiled(f)
    assert [p.stat().st_mtime_ns for p in tmp_path.glob("compiled_check_*.so")] == [stamp]


def test_compiling_off_returns_the_function(monkeypatch):
    monkeypatch.setenv("ROTORCUE_COMPILE", "0")
    f = _function()
    assert compiler() is None and compiled(f) is f
