"""Data flows one way (docs/design: layers): models -> heli -> mte -> cueing -> omct -> plots/report.

A module may import its own layer, utilities and lower layers, never a higher one; every form of
import counts (relative, absolute ``rotorcue.x``, ``import rotorcue.x``, ``importlib.import_module``
and ``__import__`` with a constant name). The model package is entered only through its one
interface: ``mte/`` and ``omct/`` import nothing from ``heli`` but ``heli.helicopter``, and no
module outside ``heli`` names a model class or asks which kind of model it has."""

import ast
from pathlib import Path

import pytest

import rotorcue

PACKAGE = Path(rotorcue.__file__).parent
LAYERS = {
    "config": 0,
    "errors": 0,
    "signals": 0,
    "traces": 0,
    "progress": 0,
    "phase": 0,
    "tables": 0,
    "models": 0,
    "vocabulary": 0,
    "validation": 0,
    "integrate": 0,
    "outputs": 0,
    "readers": 0,
    "budget": 0,
    "interrupts": 0,
    "compiled": 0,
    "workers": 0,
    "heli": 1,
    "mte": 2,
    "cueing": 3,
    "omct": 4,
    "pipeline": 5,
    "plots": 5,
    "reports": 6,
    "api": 6,
    "explore": 6,
    "cliargs": 7,
    "cli": 7,
}
INTERFACE = ["heli", "helicopter"]  # the one module of the model package that mte/ and omct/ may import
MODEL_CLASSES = {"HelicopterModel", "SixDofModel"}
KIND_WORDS = {"3dof", "6dof", "model_kind", "is_sixdof", "_is_sixdof"}


def _layer(parts):
    return LAYERS[parts[0]] if parts and parts[0] in LAYERS else None


def imports(tree, rel):
    """Every rotorcue module a module's syntax tree imports, as package-relative parts."""
    found = []
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom):
            if node.level:
                base = list(rel[:-1])[: len(rel) - node.level] if node.level > 1 else list(rel[:-1])
                target = base + (node.module.split(".") if node.module else [])
            elif node.module and node.module.split(".")[0] == "rotorcue":
                target = node.module.split(".")[1:]
            else:
                continue
            if len(target) <= 1 or target == ["heli"]:  # "from . import x" / "from rotorcue import x"
                found += [target + [alias.name] for alias in node.names]
            else:
                found.append(target)
        elif isinstance(node, ast.Import):
            found += [a.name.split(".")[1:] for a in node.names if a.name.split(".")[0] == "rotorcue"]
        elif isinstance(node, ast.Call) and node.args and isinstance(node.args[0], ast.Constant):
            func = node.func
            name = func.attr if isinstance(func, ast.Attribute) else getattr(func, "id", None)
            value = node.args[0].value
            if name in ("import_module", "__import__") and isinstance(value, str):
                if value.startswith("rotorcue."):
                    found.append(value.split(".")[1:])
                elif value.startswith("."):
                    found.append(list(rel[:-1]) + value.lstrip(".").split("."))
    return [t for t in found if t]


def violations(package=PACKAGE, sources=None):
    """(upward imports, model-package crossings other than the interface, kind checks)."""
    upward, crossings, kinds = [], [], []
    items = (
        sources
        if sources is not None
        else [(path.relative_to(package).with_suffix("").parts, path.read_text()) for path in package.rglob("*.py")]
    )
    for rel, text in items:
        own = _layer(rel) if rel[0] != "__init__" else 8  # the package root is the public facade over all
        tree = ast.parse(text)
        for target in imports(tree, rel):
            layer = _layer(target)
            if layer is not None and own is not None and layer > own:
                upward.append(f"{'/'.join(rel)} imports {'.'.join(target)}")
            if rel[0] in ("mte", "omct") and target[0] == "heli" and target[:2] != INTERFACE:
                crossings.append(f"{'/'.join(rel)} imports {'.'.join(target)}")
        if rel[0] != "heli":
            for node in ast.walk(tree):
                word = (
                    node.id
                    if isinstance(node, ast.Name)
                    else node.attr
                    if isinstance(node, ast.Attribute)
                    else node.value
                    if isinstance(node, ast.Constant) and isinstance(node.value, str)
                    else None
                )
                if word in MODEL_CLASSES or word in KIND_WORDS:
                    kinds.append(f"{'/'.join(rel)}:{node.lineno} {word}")
                if isinstance(node, ast.alias) and node.name in MODEL_CLASSES:
                    kinds.append(f"{'/'.join(rel)} imports {node.name}")
    return upward, crossings, kinds


def test_no_module_imports_a_higher_layer():
    assert violations()[0] == []


def test_only_the_helicopter_interface_crosses_into_mte_and_omct():
    assert violations()[1] == []


def test_no_kind_checks_outside_the_model_package():
    assert violations()[2] == []


@pytest.mark.parametrize(
    "planted, kind",
    [
        ("from rotorcue.api import omct\n", 0),
        ("import rotorcue.cli\n", 0),
        ("import importlib\nimportlib.import_module('rotorcue.reports.mte')\n", 0),
        ("__import__('rotorcue.pipeline')\n", 0),
        ("from ..heli.sixdof import trim_sixdof\n", 1),
        ("from rotorcue.heli.model import HelicopterModel\n", 1),
        ("def f(model):\n    return isinstance(model, SixDofModel)\n", 2),
        ("def f(args):\n    return model_kind(args.model) == '6dof'\n", 2),
    ],
)
def test_each_check_catches_a_planted_violation(planted, kind):
    """Each rule fails on a planted line in mte/tasks.py (an upward import in every form, a
    crossing past the interface, a kind check)."""
    assert violations(sources=[(("mte", "tasks"), planted)])[kind] != []
    assert violations(sources=[(("mte", "tasks"), "from ..heli.helicopter import Helicopter\n")]) == ([], [], [])
