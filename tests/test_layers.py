"""The package layers: a module imports its own layer or lower ones, never a higher one.

    robot < motion < envs < curricula < nn < objectives < training < evaluation < deploy, viz
      < the apps (train, cli, report, compare, policies; the root package `bezlab`)

`schema` (and `bezlab.conf`, the configs) are the base: any layer may import them, and they import
nothing above the base. Every `import` and `from ... import` counts, at the top of a module or
inside a function (a lazy import is still a dependency), under `if TYPE_CHECKING:` too, and so
do `importlib.resources.files("bezlab...")` and `importlib.import_module("bezlab...")` calls. The
modules are read with `ast`, not imported. Beyond the layers: no two modules depend on each other
(no cycle of imports; `if TYPE_CHECKING:` imports, which never run, are left out of that one), and
`import bezlab.robot` or `import bezlab.motion` loads neither TorchRL nor `bezlab.envs`.
"""

from __future__ import annotations

import ast
import importlib
import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PACKAGE = ROOT / "bezlab"

BASE = -1
APPS = 9
LAYERS = {  # the name right under bezlab -> its layer
    "schema": BASE, "conf": BASE,
    "robot": 0,
    "motion": 1,
    "envs": 2,
    "curricula": 3,
    "nn": 4,
    "objectives": 5,
    "training": 6,
    "evaluation": 7,
    "deploy": 8, "viz": 8,
    "train": APPS, "cli": APPS, "report": APPS, "compare": APPS, "policies": APPS,
}
# modules that load TorchRL or the environments, which the low packages must not pull in
HEAVY = ("torchrl", "bezlab.envs")


def layer_of(module: str) -> int:
    """The layer of a dotted module name under bezlab; KeyError for a package not in LAYERS."""
    parts = module.split(".")
    return APPS if len(parts) == 1 else LAYERS[parts[1]]


def find_modules(package: Path = PACKAGE) -> dict[str, Path]:
    """Dotted name -> file of every module under `package` (packages by their __init__.py)."""
    found = {}
    for folder, dirs, files in os.walk(package):  # symlinks are not followed
        dirs[:] = sorted(d for d in dirs if d != "__pycache__")
        for name in sorted(files):
            if not name.endswith(".py"):
                continue
            path = Path(folder) / name
            parts = path.relative_to(package.parent).with_suffix("").parts
            if parts[-1] == "__init__":
                parts = parts[:-1]
            found[".".join(parts)] = path
    return found


def _is_type_checking(node: ast.If) -> bool:
    test = node.test
    return (isinstance(test, ast.Name) and test.id == "TYPE_CHECKING") or (
        isinstance(test, ast.Attribute) and test.attr == "TYPE_CHECKING")


def _nodes(tree: ast.AST, type_only: bool = False):
    """(node, under `if TYPE_CHECKING:`) for every node of the tree."""
    for child in ast.iter_child_nodes(tree):
        yield child, type_only
        if isinstance(child, ast.If) and _is_type_checking(child):
            for sub in child.body:
                yield sub, True
                yield from _nodes(sub, True)
            for sub in child.orelse:
                yield sub, type_only
                yield from _nodes(sub, type_only)
        else:
            yield from _nodes(child, type_only)


def _is_bezlab(name: str) -> bool:
    return name == "bezlab" or name.startswith("bezlab.")


def imports_of(module: str, source: str, is_package: bool, known: set[str]) -> list[tuple[str, int, bool]]:
    """(imported bezlab module, line, type-only) for every import in `source`, the source of
    `module`. `from X import name` is the module X.name when there is one (a submodule), else X."""
    package = module if is_package else module.rpartition(".")[0]
    found = []
    for node, type_only in _nodes(ast.parse(source)):
        if isinstance(node, ast.Import):
            found += [(a.name, node.lineno, type_only) for a in node.names if _is_bezlab(a.name)]
        elif isinstance(node, ast.ImportFrom):
            if node.level:  # relative: from the package, up level - 1 parents
                base = package.split(".")
                base = base[:len(base) - (node.level - 1)]
                target = ".".join([*base, *([node.module] if node.module else [])])
            else:
                target = node.module or ""
            if not _is_bezlab(target):
                continue
            for alias in node.names:
                sub = f"{target}.{alias.name}"
                found.append((sub if sub in known else target, node.lineno, type_only))
        elif isinstance(node, ast.Call) and node.args and isinstance(node.args[0], ast.Constant):
            fn = node.func
            name = fn.attr if isinstance(fn, ast.Attribute) else getattr(fn, "id", "")
            arg = node.args[0].value
            if name in ("files", "import_module", "__import__") and isinstance(arg, str) and _is_bezlab(arg):
                found.append((arg, node.lineno, type_only))
    return found


def all_imports() -> dict[str, list[tuple[str, int, bool]]]:
    modules = find_modules()
    known = set(modules)
    return {m: imports_of(m, p.read_text(), p.name == "__init__.py", known) for m, p in modules.items()}


def layer_violations(imports: dict[str, list[tuple[str, int, bool]]]) -> list[str]:
    bad = []
    for module, targets in sorted(imports.items()):
        own = layer_of(module)
        for target, line, _ in targets:
            if layer_of(target) > own:
                bad.append(f"{module}:{line} imports {target} (layer {layer_of(target)} > {own})")
    return bad


def import_cycles(imports: dict[str, list[tuple[str, int, bool]]]) -> list[list[str]]:
    """The strongly connected components of more than one module (Tarjan) among the imports
    that run (all but `if TYPE_CHECKING:` ones; a package naming its own data is no cycle)."""
    graph = {m: sorted({t for t, _, type_only in ts if not type_only and t in imports and t != m})
             for m, ts in imports.items()}
    index, low, stack, on_stack, cycles = {}, {}, [], set(), []

    def visit(v: str) -> None:
        index[v] = low[v] = len(index)
        stack.append(v)
        on_stack.add(v)
        for w in graph[v]:
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            component = []
            while True:
                w = stack.pop()
                on_stack.discard(w)
                component.append(w)
                if w == v:
                    break
            if len(component) > 1:
                cycles.append(sorted(component))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return cycles


# ----------------------------------------------------------------------------- the package
def test_every_module_has_a_layer():
    modules = find_modules()
    assert "bezlab.robot.constants" in modules and "bezlab.train" in modules
    unmapped = sorted(m for m in modules if m != "bezlab" and m.split(".")[1] not in LAYERS)
    assert not unmapped, f"modules in no layer (add their package to LAYERS): {unmapped}"
    targets = {t for ts in all_imports().values() for t, _, _ in ts}
    unknown = sorted(t for t in targets if t != "bezlab" and t.split(".")[1] not in LAYERS)
    assert not unknown, f"imports of bezlab modules in no layer: {unknown}"


def test_no_module_imports_a_higher_layer():
    bad = layer_violations(all_imports())
    assert not bad, "imports of a higher layer:\n" + "\n".join(bad)


def test_no_import_cycles():
    cycles = import_cycles(all_imports())
    assert not cycles, f"modules that import each other: {cycles}"


@pytest.mark.parametrize("package", ["bezlab", "bezlab.robot", "bezlab.motion"])
def test_low_packages_load_neither_torchrl_nor_the_envs(package):
    code = f"import sys, {package}, bezlab; print(bezlab.__file__); print([m for m in {HEAVY!r} if m in sys.modules])"
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(ROOT), *filter(None, [os.environ.get("PYTHONPATH")])])}
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, cwd=ROOT, timeout=120)
    assert out.returncode == 0, out.stderr
    where, loaded = out.stdout.strip().splitlines()
    assert Path(where).resolve().is_relative_to(PACKAGE), f"imported bezlab from {where}, not {PACKAGE}"
    assert loaded == "[]", f"import {package} loads {loaded}"


def test_pyproject_lists_every_package_and_its_entry_points_exist():
    tomllib = pytest.importorskip("tomllib")  # Python 3.11+
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())
    packages = {m for m, p in find_modules().items() if p.name == "__init__.py"}
    listed = set(project["tool"]["setuptools"]["packages"])
    assert packages <= listed, f"packages missing from pyproject.toml: {sorted(packages - listed)}"
    assert listed - packages <= {"bezlab.conf"}, f"listed packages that do not exist: {sorted(listed - packages - {'bezlab.conf'})}"
    for package in project["tool"]["setuptools"]["package-data"]:
        assert package in listed, f"package-data for {package}, which is not a package"
    for script, target in project["project"]["scripts"].items():
        module, _, name = target.partition(":")
        assert callable(getattr(importlib.import_module(module), name, None)), f"{script} = {target}: no such function"


# ----------------------------------------------------------------------------- the checker itself
def _check(module: str, source: str, is_package: bool = False) -> tuple[list[str], list[list[str]]]:
    known = {*find_modules(), module}
    imports = {module: imports_of(module, source, is_package, known)}
    return layer_violations(imports), import_cycles(imports)


@pytest.mark.parametrize("source", [
    "from bezlab.envs.factory import make_env\n",                               # at the top
    "import bezlab.training.checkpoint\n",
    "def f():\n    from bezlab.envs import BezEnv\n    return BezEnv\n",      # lazy, in a function
    "class A:\n    def f(self):\n        import bezlab.cli\n",
    "from typing import TYPE_CHECKING\nif TYPE_CHECKING:\n    from bezlab.envs.state import BezState\n",
    "from ..envs import sim\n",                                               # relative
    "from bezlab import policies\n",                                          # an app, as a submodule
    "import bezlab\nbezlab.make_env('walk', 1)\n",                           # the root package: an app
    "from importlib import resources\nresources.files('bezlab.policies')\n",
    "import importlib\nimportlib.import_module('bezlab.evaluation.policy')\n",
])
def test_the_checker_sees_an_import_of_a_higher_layer(source):
    bad, _ = _check("bezlab.motion.made_up", source)
    assert len(bad) == 1 and bad[0].startswith("bezlab.motion.made_up:"), bad


@pytest.mark.parametrize("module, source", [
    ("bezlab.motion.made_up", "from bezlab.robot import constants\nfrom bezlab.schema import check_env\n"),
    ("bezlab.motion.made_up", "from bezlab.motion.clip import MotionClip\nfrom . import kinematics\n"),
    ("bezlab.evaluation.made_up", "def f():\n    from bezlab.training import checkpoint\n"),
    ("bezlab.cli", "from bezlab import policies\nimport bezlab.deploy.export\n"),
])
def test_the_checker_allows_the_same_or_a_lower_layer(module, source):
    bad, _ = _check(module, source)
    assert not bad, bad


def test_the_checker_sees_a_cycle_and_the_base_importing_up():
    assert _check("bezlab.schema", "from bezlab.robot import constants\n")[0]
    imports = {
        "bezlab.motion.a": [("bezlab.motion.b", 1, False)],
        "bezlab.motion.b": [("bezlab.motion.c", 1, False)],
        "bezlab.motion.c": [("bezlab.motion.a", 9, False)],
        "bezlab.motion.d": [("bezlab.motion.a", 1, False)],
    }
    assert import_cycles(imports) == [["bezlab.motion.a", "bezlab.motion.b", "bezlab.motion.c"]]
    imports["bezlab.motion.c"] = [("bezlab.motion.a", 9, True)]  # only for annotations: never runs
    assert import_cycles(imports) == []


def private_imports(source: str) -> list[str]:
    """`from bezlab.x import _name` in a source: a private name used outside its module."""
    return [f"line {node.lineno}: from {node.module} import {alias.name}"
            for node in ast.walk(ast.parse(source)) if isinstance(node, ast.ImportFrom)
            and node.module and node.module.startswith("bezlab") for alias in node.names
            if alias.name.startswith("_") and not alias.name.startswith("__")]


def test_no_module_imports_another_modules_private_names():
    found = {m: private_imports(p.read_text()) for m, p in find_modules().items()}
    assert {m: v for m, v in found.items() if v} == {}
    assert private_imports("from bezlab.motion.retarget.build import build_clip, _helper") == [
        "line 1: from bezlab.motion.retarget.build import _helper"]
