"""The library interface: the README example, result objects against python-control, docstrings."""

import doctest
import inspect
import re
from pathlib import Path

import control as ct
import numpy as np
import pytest

import rotorcue
import rotorcue.api

README = (Path(__file__).parents[1] / "README.md").read_text()


def test_readme_library_example_runs():
    code = re.search(r"## As a library\n\n```python\n(.*?)```", README, flags=re.S).group(1)
    namespace = {}
    exec(compile(code, "README.md", "exec"), namespace)
    assert isinstance(namespace["frd"], ct.FrequencyResponseData)
    assert isinstance(namespace["lin"], ct.StateSpace) and namespace["tail"].tests == ["pitch", "surge", "heave"]


@pytest.mark.parametrize("structure", ["reid-nahon", "uncompensated"])
def test_frd_equals_the_linear_interconnection(structure):
    """Limiter idle (1e4 deg/s): test 6's FRD is the linear interconnection's f_x -> f_x response
    at the twelve frequencies, to 1e-9."""
    w = rotorcue.load_washout("paper", overrides={"tilt.rate_limit": 1e4}, structure=structure)
    frd = rotorcue.omct(w, tests=[6]).frd(6)
    system = rotorcue.washout_system(w, linear=True)
    i, j = system.output_labels.index("simulator_specific_force_x"), system.input_labels.index("specific_force_x")
    reference = np.asarray(system.frequency_response(frd.omega).complex)[i, j]
    np.testing.assert_allclose(np.asarray(frd.complex).ravel(), reference, rtol=1e-9)


def test_a_batchs_frd_equals_the_linear_interconnection():
    """The batch path (omct_batch) of two settings, limiter idle: setting 1's test-6 FRD is the
    linear interconnection's f_x -> f_x response of that setting at the twelve frequencies, to
    1e-9; a test or a setting outside the batch is refused by name."""
    from rotorcue.errors import RotorcueError

    paper = rotorcue.load_washout("paper", overrides={"tilt.rate_limit": 1e4})
    other = paper.with_overrides({"surge.omega_lp": 2.0})
    batch = rotorcue.omct_batch([paper, other], tests=[1, 6])
    assert isinstance(batch, rotorcue.OmctBatch) and len(batch) == 2 and batch.tests == (1, 6)
    frd = batch.frd(6, setting=1)
    system = rotorcue.washout_system(other, linear=True)
    i, j = system.output_labels.index("simulator_specific_force_x"), system.input_labels.index("specific_force_x")
    reference = np.asarray(system.frequency_response(frd.omega).complex)[i, j]
    np.testing.assert_allclose(np.asarray(frd.complex).ravel(), reference, rtol=1e-9)
    with pytest.raises(RotorcueError, match="test = 3"):
        batch.frd(3)
    for setting in (2, -1, True, 0.5):
        with pytest.raises(RotorcueError, match=f"setting = {setting!r}"):
            batch.frd(6, setting=setting)


def test_doctests_run():
    failures, tried = doctest.testmod(rotorcue.api)
    assert tried >= 5 and failures == 0


def test_every_public_name_is_documented():
    for name in rotorcue.__all__:
        obj = getattr(rotorcue, name)
        doc = inspect.getdoc(obj) or ""
        assert doc, name
        if inspect.isfunction(obj):
            assert "Returns" in doc, name
            if inspect.signature(obj).parameters:
                assert "Parameters" in doc, name
    with pytest.raises(AttributeError):
        rotorcue.not_a_name  # noqa: B018


def test_result_refuses_an_unknown_test():
    from rotorcue.errors import RotorcueError

    res = rotorcue.omct(rotorcue.load_washout(), tests=[1])
    with pytest.raises(RotorcueError, match="test = 6"):
        res.frd(6)


def _public_callables():
    import inspect

    import rotorcue as rc

    for name in rc.__all__:
        obj = getattr(rc, name)
        yield name, obj
        if inspect.isclass(obj):
            for member, value in vars(obj).items():
                if not member.startswith("_") and inspect.isfunction(value):
                    yield f"{name}.{member}", value


@pytest.mark.parametrize("name, obj", list(_public_callables()), ids=lambda v: v if isinstance(v, str) else "")
def test_every_public_name_documents_parameters_and_returns(name, obj):
    """numpydoc's own parser reads each public docstring: a summary, every argument under
    Parameters (self excepted), and Returns (classes: Attributes or Parameters instead)."""
    import inspect

    from numpydoc.docscrape import ClassDoc, FunctionDoc

    if inspect.isclass(obj):
        doc = ClassDoc(obj)
        assert doc["Summary"] and (doc["Attributes"] or doc["Parameters"]), name
        return
    doc = FunctionDoc(obj)
    assert doc["Summary"], name
    documented = {p.name.split(":")[0].strip() for p in doc["Parameters"]}
    documented = {part.strip() for entry in documented for part in entry.split(",")}
    arguments = [
        a for a, p in inspect.signature(obj).parameters.items() if a != "self" and p.kind not in (p.VAR_POSITIONAL,)
    ]
    missing = [a for a in arguments if a not in documented and f"**{a}" not in documented]
    assert not missing, f"{name}: undocumented parameters {missing}"
    assert doc["Returns"], f"{name}: no Returns section"


def test_plotting_leaves_the_users_backend_alone(tmp_path):
    """A user's backend survives importing rotorcue, its plots and a result's .plot() (plots.py
    used to switch every importer to Agg); run in a fresh interpreter that chose 'svg' first."""
    import subprocess
    import sys

    code = (
        "import matplotlib; matplotlib.use('svg')\n"
        "import rotorcue as rc, rotorcue.plots\n"
        "rc.omct(rc.load_washout(), tests=[6], method='analytic').plot()\n"
        "print(matplotlib.get_backend())\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=tmp_path, check=True)
    assert out.stdout.strip() == "svg"


def test_the_command_line_draws_without_a_display(tmp_path):
    """The CLI picks Agg for its own process: a figure is written with no display at hand."""
    import os
    import subprocess
    import sys

    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "MPLBACKEND")}
    subprocess.run(
        [
            sys.executable,
            "-m",
            "rotorcue.cli",
            "omct",
            "--tests",
            "6",
            "--method",
            "analytic",
            "--plot",
            str(tmp_path / "o.png"),
        ],
        capture_output=True,
        text=True,
        env=env,
        check=True,
    )
    assert (tmp_path / "o.png").stat().st_size > 10_000


def test_describing_function_meets_its_closed_forms_and_checks_its_arguments():
    """An ideal rate limiter R on a sine a sin(omega t): unchanged while a omega <= R (N = 1);
    fully limited, a triangle wave of slope +-R, amplitude R pi / (2 omega), whose fundamental is
    8 / pi^2 of that: |N| = 4 R / (pi a omega). The triangle peaks where it meets the falling
    input, a sin(omega t_p) = R pi / (2 omega) with omega t_p in (pi/2, pi), so its fundamental lags
    the input's (peak at pi/2) by omega t_p - pi/2 = pi/2 - asin(pi R / (2 a omega))."""
    import rotorcue as rc
    from rotorcue.errors import RotorcueError

    assert rc.describing_function(0.5, 2.0, 1.0) == 1.0
    for ratio in (5.0, 20.0, 100.0):
        n = rc.describing_function(ratio, 1.0, 1.0)
        assert abs(n) == pytest.approx(4 / (np.pi * ratio), rel=1e-12)
        assert np.angle(n) == pytest.approx(-(np.pi / 2 - np.arcsin(np.pi / (2 * ratio))), abs=1e-12)
    grid = rc.describing_function(np.array([0.1, 10.0]), 1.0, 1.0)
    assert grid.shape == (2,) and grid[0] == 1.0
    for name, args in (
        ("amplitude", (-1.0, 1.0, 1.0)),
        ("omega", (1.0, 0.0, 1.0)),
        ("rate_limit", (1.0, 1.0, -0.1)),
        ("amplitude", (True, 1.0, 1.0)),
        ("omega", (1.0, "fast", 1.0)),
        ("rate_limit", (1.0, 1.0, float("nan"))),
    ):
        with pytest.raises(RotorcueError, match=name):
            rc.describing_function(*args)


def test_optimise_checks_its_bounds_before_any_work():
    import rotorcue as rc
    from rotorcue.errors import RotorcueError

    washout = rc.load_washout()
    trace = {"t": np.arange(0.0, 10.0, 0.01), "specific_force_x": np.zeros(1000)}
    for bounds, words in (
        ({}, "bounds"),
        ([("surge.omega_n", (0.3, 2.0))], "bounds"),
        ({"surge.omega_n": (2.0, 1.0)}, "LOW < HIGH"),
        ({"surge.omega_n": "0.3:2"}, r"bounds\['surge.omega_n'\]"),
        ({"surge.omega_n": (True, 2.0)}, r"bounds\['surge.omega_n'\]"),
        ({"surge.omega_n": (0.3, 2.0, 3.0)}, r"bounds\['surge.omega_n'\]"),
        ({"surge.omega_n": (-1.0, 2.0)}, "omega_n"),
        ({"not.a_setting": (0.0, 1.0)}, "a washout setting"),
    ):
        with pytest.raises(RotorcueError, match=words):
            rc.optimise(washout, trace, bounds)
