"""The layering of the design, checked on the source's import statements.

Every import counts: at module level, inside functions (lazy) and under ``if TYPE_CHECKING:``.

- Packages: stereo imports neither planning, sim nor hardware; planning neither sim nor
  hardware; hardware never sim; sim never hardware; the scenarios data package nothing of the
  project. Platform-only packages (picamera2, gpiozero, ray) are imported inside functions only.
- No import circle between project modules.
- Inside sim, layers ``scenario`` ← ``world`` ← ``envs`` ← ``episodes`` ← ``harness`` ← ``cli``:
  a module imports from its own layer or lower ones only.
- The schema (the models of scenario and suite files) imports no behaviour: only the standard
  library, pydantic, numpy, the other schema modules and the pure configuration modules it builds
  on, which in turn import only the standard library, pydantic, numpy, yaml and each other.
"""

import ast
import subprocess
import sys
from functools import cache
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PACKAGES = ("stereo", "planning", "hardware", "sim", "scenarios")

#: package -> project packages it never imports.
FORBIDDEN = {
    "stereo": {"planning", "sim", "hardware"},
    "planning": {"sim", "hardware"},
    "hardware": {"sim"},
    "sim": {"hardware"},
    "scenarios": {"stereo", "planning", "hardware", "sim"},
}
#: Imported inside functions only (they exist on some platforms or extras only).
LAZY_ONLY = {"picamera2", "gpiozero", "ray"}
#: The layers inside sim, lowest first.
SIM_LAYERS = ("sim.scenario", "sim.world", "sim.envs", "sim.episodes", "sim.harness", "sim.cli")
#: The models of scenario and suite files.
SCHEMA = {"sim.scenario.schema", "sim.scenario.suite_schema"}
#: The cheap pure modules the schema builds on: configuration models and YAML reading, errors,
#: the numpy-only frame math of the camera mount (planning.transforms), and the agent's settings
#: (planning.settings, with the follower's model in the numpy-only planning.follow).
PURE_CONFIG = {"stereo.config", "stereo.errors", "stereo.matcher_config", "planning.drive",
               "planning.mount", "planning.transforms", "planning.settings", "planning.follow"}
#: module -> what it may import besides the standard library.
MAY_IMPORT = {
    **dict.fromkeys(SCHEMA, {"pydantic", "numpy"} | SCHEMA | PURE_CONFIG),
    **dict.fromkeys(PURE_CONFIG, {"pydantic", "numpy", "yaml"} | PURE_CONFIG),
}
#: Never loaded by loading a scenario or a suite.
HEAVY = ("cv2", "mujoco", "scipy", "numba", "gymnasium")
#: Names listed in one module only: module -> its tuple of names. Elsewhere no literal tuple,
#: list, set, dict or Literal holds two or more of them (derive from the one declaration).
DECLARED_ONCE = {
    "stereo.matcher_config": "BACKENDS",
    "sim.scenario.suite_schema": ("CHECK_KINDS", "AGENTS"),
}


def _module_name(path: Path, root: Path) -> str:
    parts = path.relative_to(root).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def _walk_imports(node: ast.AST, in_function: bool = False):
    """(import statement, inside a function?) for every import under ``node``, at any depth."""
    for child in ast.iter_child_nodes(node):
        if isinstance(child, ast.Import | ast.ImportFrom):
            yield child, in_function
        inside = in_function or isinstance(child, ast.FunctionDef | ast.AsyncFunctionDef
                                           | ast.Lambda)
        yield from _walk_imports(child, inside)


def _resolve(name: str, modules: dict) -> str:
    """The longest project module that ``name`` is or lies in; else its top-level package."""
    parts = name.split(".")
    for n in range(len(parts), 0, -1):
        if ".".join(parts[:n]) in modules:
            return ".".join(parts[:n])
    return parts[0]


def _targets(node: ast.Import | ast.ImportFrom, module: str, modules: dict) -> list[str]:
    """What an import statement loads: project modules by name (``from pkg import sub`` loads
    ``pkg.sub``), anything else by its top-level package."""
    if isinstance(node, ast.Import):
        return [_resolve(a.name, modules) for a in node.names]
    base = node.module or ""
    if node.level:
        package = module if modules[module].name == "__init__.py" else module.rpartition(".")[0]
        for _ in range(node.level - 1):
            package = package.rpartition(".")[0]
        base = ".".join(p for p in (package, base) if p)
    return [_resolve(f"{base}.{a.name}" if f"{base}.{a.name}" in modules else base, modules)
            for a in node.names]


def _modules(root: Path = ROOT, packages=PACKAGES) -> dict[str, Path]:
    paths = sorted(p for pkg in packages for p in (root / pkg).rglob("*.py"))
    return {_module_name(p, root): p for p in paths}


def import_graph(root: Path, packages) -> dict[str, list[tuple[str, bool]]]:
    """module -> [(what it imports, inside a function?)] for every module of ``packages``."""
    modules = _modules(root, packages)
    return {m: [(t, lazy) for node, lazy in _walk_imports(ast.parse(p.read_text("utf-8")))
                for t in _targets(node, m, modules)]
            for m, p in modules.items()}


@cache
def project_graph() -> dict[str, list[tuple[str, bool]]]:
    return import_graph(ROOT, PACKAGES)


def find_cycle(graph: dict[str, list[tuple[str, bool]]]) -> list[str] | None:
    """An import circle ``[a, b, ..., a]`` between the graph's modules, or None."""
    done: set[str] = set()
    path: list[str] = []

    def visit(module: str) -> list[str] | None:
        if module in path:
            return [*path[path.index(module):], module]
        if module in done or module not in graph:
            return None
        path.append(module)
        for target, _ in graph[module]:
            if cycle := visit(target):
                return cycle
        path.pop()
        done.add(module)
        return None

    return next((c for m in sorted(graph) if (c := visit(m))), None)


def sim_layer(module: str) -> int | None:
    return next((i for i, layer in enumerate(SIM_LAYERS)
                 if module == layer or module.startswith(layer + ".")), None)


def layer_offences(graph: dict[str, list[tuple[str, bool]]]) -> list[str]:
    """``a imports b`` for every import of a higher sim layer by a lower one."""
    return [f"{m} ({SIM_LAYERS[sim_layer(m)]}) imports {t}" for m, imports in graph.items()
            for t, _ in imports
            if sim_layer(m) is not None and sim_layer(t) is not None
            and sim_layer(t) > sim_layer(m)]


@pytest.mark.parametrize("package", sorted(FORBIDDEN))
def test_package_imports_respect_the_layering(package):
    offences = []
    for module, imports in project_graph().items():
        if module.split(".")[0] != package:
            continue
        for target, lazy in imports:
            top = target.split(".")[0]
            if top in FORBIDDEN[package]:
                offences.append(f"{module} imports {target}")
            if top in LAZY_ONLY and not lazy:
                offences.append(f"{module} imports {top} outside a function")
    assert not offences, offences


def test_no_import_circle():
    cycle = find_cycle(project_graph())
    assert cycle is None, "import circle: " + " -> ".join(cycle)


def test_sim_layers_import_only_their_own_or_lower_layers():
    offences = layer_offences(project_graph())
    assert not offences, offences


@pytest.mark.parametrize("module", sorted(MAY_IMPORT))
def test_schema_and_pure_config_import_no_behaviour(module):
    graph = project_graph()
    assert module in graph, f"{module} is gone: update SCHEMA / PURE_CONFIG"
    offences = {t for t, _ in graph[module]
                if t not in MAY_IMPORT[module] and t.split(".")[0] not in sys.stdlib_module_names}
    assert not offences, f"{module} imports {sorted(offences)}"


def test_every_section_model_lives_in_the_schema():
    """Each pydantic model reachable from a scenario's or a suite's fields is defined in a schema
    or pure configuration module (so the test above covers it)."""
    import typing

    import pydantic

    from sim.scenario.schema import ScenarioSpec
    from sim.scenario.suite_schema import SuiteSpec

    seen: set[type] = set()

    def visit(tp) -> None:
        if isinstance(tp, type) and issubclass(tp, pydantic.BaseModel) and tp not in seen:
            seen.add(tp)
            for f in tp.model_fields.values():
                visit(f.annotation)
        for arg in typing.get_args(tp):
            visit(arg)

    visit(ScenarioSpec)
    visit(SuiteSpec)
    assert len(seen) > 20
    assert not {m.__qualname__: m.__module__ for m in seen
                if m.__module__ not in SCHEMA | PURE_CONFIG}


def _declared_once() -> dict[tuple[str, str], set[str]]:
    """(module, name of the tuple) -> its names, for :data:`DECLARED_ONCE`."""
    import importlib

    return {(module, attr): set(getattr(importlib.import_module(module), attr))
            for module, attrs in DECLARED_ONCE.items()
            for attr in ((attrs,) if isinstance(attrs, str) else attrs)}


def relisted(tree: ast.AST, declared: dict[tuple[str, str], set[str]], module: str) -> list[str]:
    """``line: tuple of module`` for each literal collection in ``tree`` (the module
    ``module``) that holds two or more names of a tuple declared in another module."""
    out = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Tuple | ast.List | ast.Set | ast.Dict):
            items = node.keys if isinstance(node, ast.Dict) else node.elts
            strings = {i.value for i in items if isinstance(i, ast.Constant)}
            out += [f"{node.lineno}: {attr} of {home}" for (home, attr), names in declared.items()
                    if home != module and len(strings & names) > 1]
    return out


def test_backends_check_kinds_and_agents_are_listed_once():
    names = _declared_once()
    offences = [f"{m}:{where}" for m, path in _modules().items()
                for where in relisted(ast.parse(path.read_text("utf-8")), names, m)]
    assert not offences, offences


def test_every_backend_and_check_kind_is_implemented():
    import importlib.util

    from sim.harness.checks import CHECKS
    from sim.scenario.suite_schema import CHECK_KINDS
    from stereo.matcher_config import BACKENDS
    from stereo.matching import LEFT_MATCHERS

    assert set(LEFT_MATCHERS) == set(BACKENDS)
    assert set(CHECKS) == set(CHECK_KINDS) == {"stereo", "calibration", "planning", "episode"}
    assert all(importlib.util.find_spec(t.split(":")[0]) for t in CHECKS.values())


def test_loading_scenarios_and_suites_loads_no_heavy_package():
    """Scenario and suite files load with pydantic and numpy only: no OpenCV, MuJoCo, SciPy,
    numba or Gymnasium (a suite is checked, and its jobs listed, before any worker starts)."""
    code = ("import sys, sim.scenario.loading as L, sim.harness.suite as S; "
            "L.load_scenario('box-2m-v0'); suite, path = S.load_suite('smoke'); "
            "assert S.expand_jobs(suite, path); "
            f"print(sorted(set({HEAVY!r}) & set(sys.modules)))")
    out = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True,
                         check=True).stdout
    assert out.strip() == "[]"


def test_loading_a_pi_config_does_not_import_the_compiled_planner():
    """``stereonav pi stream`` / ``pi calib`` read the live config but never plan: its models
    come from planning.settings, so numba (seconds to import on a Pi) and scipy stay unloaded."""
    code = ("import sys, hardware.camera_config; "
            "print(sorted({'numba', 'scipy.ndimage'} & set(sys.modules)))")
    out = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True,
                         check=True).stdout
    assert out.strip() == "[]"


# --------------------------------------------------------------- the checks themselves fail


def _write(root: Path, files: dict[str, str]) -> Path:
    for name, text in files.items():
        (root / name).parent.mkdir(parents=True, exist_ok=True)
        (root / name).write_text(text)
    return root


def test_a_circle_through_a_lazy_or_type_checking_import_is_found(tmp_path):
    root = _write(tmp_path, {
        "pkg/__init__.py": "",
        "pkg/a.py": "from pkg import b\n",
        "pkg/b.py": "def f():\n    from .c import g\n",
        "pkg/c.py": "from typing import TYPE_CHECKING\nif TYPE_CHECKING:\n    import pkg.a\n",
        "pkg/d.py": "import pkg.a\n",
    })
    assert find_cycle(import_graph(root, ["pkg"])) == ["pkg.a", "pkg.b", "pkg.c", "pkg.a"]
    (root / "pkg/c.py").write_text("import os\n")
    assert find_cycle(import_graph(root, ["pkg"])) is None


def test_a_lower_sim_layer_importing_a_higher_one_is_an_offence(tmp_path):
    root = _write(tmp_path, {
        "sim/__init__.py": "", "sim/world/__init__.py": "", "sim/envs/__init__.py": "",
        "sim/envs/env.py": "from sim.world import rig\n",
        "sim/world/rig.py": "def f():\n    from sim.envs.env import Env\n",
    })
    assert layer_offences(import_graph(root, ["sim"])) == [
        "sim.world.rig (sim.world) imports sim.envs.env"]
