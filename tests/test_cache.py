"""The cache between runs (:mod:`rotorcue.cache`): a result loaded is the result derived; a damaged
file, a changed key, an unwritable folder or an interrupted write never changes a result."""

import os
import stat

import pytest

from rotorcue import cache


@pytest.fixture
def folder(tmp_path, monkeypatch):
    monkeypatch.setenv("ROTORCUE_CACHE", str(tmp_path / "cache"))
    return tmp_path / "cache"


def test_the_6dof_equations_loaded_are_the_derived_ones(folder):
    """The Pitt-Peters equations (the larger set) derived, written, then loaded in their place:
    every expression equal as a sympy tree to a fresh derivation (sympy's == compares the trees),
    and the symbols the same (name and assumptions), so the CasADi built from them is the same."""
    from rotorcue.heli import sixdof_equations as equations

    derived = equations.sixdof_equations.__wrapped__("pitt-peters")  # past the in-process cache: written
    assert len(list(folder.glob("sixdof_equations_pitt-peters_*.pickle"))) == 1
    loaded = equations.sixdof_equations.__wrapped__("pitt-peters")  # read back
    fresh = equations._derived_equations("pitt-peters")
    assert loaded is not derived and set(loaded) == set(fresh)
    for name, expressions in fresh.items():
        if name == "symbols":
            assert loaded[name] == expressions
            continue
        assert list(loaded[name]) == list(expressions), name


def test_a_damaged_file_is_derived_again_and_replaced(folder):
    calls = []

    def build():
        calls.append(1)
        return {"value": 42}

    assert cache.pickled("thing", "key", build) == {"value": 42}
    (path,) = folder.glob("thing_*.pickle")
    path.write_bytes(b"not a pickle")
    assert cache.pickled("thing", "key", build) == {"value": 42}
    assert cache.pickled("thing", "key", build) == {"value": 42}  # the replaced file read
    assert len(calls) == 2


def test_another_key_is_another_file(folder):
    assert cache.pickled("thing", "source 1", lambda: 1) == 1
    assert cache.pickled("thing", "source 2", lambda: 2) == 2
    assert cache.pickled("thing", "source 1", lambda: 3) == 1
    assert len(list(folder.glob("thing_*.pickle"))) == 2


@pytest.mark.skipif(os.geteuid() == 0 if hasattr(os, "geteuid") else True, reason="root writes anywhere")
def test_an_unwritable_folder_still_gives_the_result(folder):
    folder.mkdir()
    folder.chmod(stat.S_IRUSR | stat.S_IXUSR)
    try:
        assert cache.pickled("thing", "key", lambda: [1, 2]) == [1, 2]
        assert list(folder.iterdir()) == []
    finally:
        folder.chmod(stat.S_IRWXU)


def test_an_unwritable_path_still_gives_the_result(tmp_path, monkeypatch):
    """The cache folder's place is a file (so no folder can be made there): the result, no error."""
    blocker = tmp_path / "file"
    blocker.write_text("")
    monkeypatch.setenv("ROTORCUE_CACHE", str(blocker / "cache"))
    assert cache.pickled("thing", "key", lambda: [1, 2]) == [1, 2]


class _Interrupting:
    def __reduce__(self):
        raise KeyboardInterrupt


def test_an_interrupted_write_leaves_no_file(folder):
    with pytest.raises(KeyboardInterrupt):
        cache.pickled("thing", "key", _Interrupting)
    assert list(folder.iterdir()) == []
