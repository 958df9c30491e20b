"""sim.scenario.registry is the one table of scenario ids."""

import ast
from pathlib import Path

from sim.scenario.registry import SCENARIOS, entries

ROOT = Path(__file__).resolve().parents[3]
PACKAGES = ("stereo", "planning", "hardware", "sim", "scenarios")
REGISTRY = ROOT / "sim" / "scenario" / "registry.py"


def listed_ids(tree: ast.AST, ids: set[str]) -> list[tuple[int, str]]:
    """(line, id) for every id in a tuple, list, set or dict literal, or passed to a call."""
    out = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Tuple | ast.List | ast.Set):
            items = node.elts
        elif isinstance(node, ast.Dict):
            items = [*node.keys, *node.values]
        elif isinstance(node, ast.Call):
            items = [*node.args, *(k.value for k in node.keywords)]
        else:
            continue
        out += [(i.lineno, i.value) for i in items
                if isinstance(i, ast.Constant) and i.value in ids]
    return out


def test_the_registry_table_is_every_registered_id():
    import sim.envs  # noqa: F401  (registration must not add scenario ids of its own)

    assert [e.id for e in entries()] == sorted(row[0] for row in SCENARIOS)
    assert len({row[0] for row in SCENARIOS}) == len(SCENARIOS)


def test_no_module_but_the_registry_lists_scenario_ids():
    """Docstrings and help texts may name an id as an example; no code lists or registers one
    outside sim/scenario/registry.py (sim.envs.registration takes its ids from the table)."""
    ids = {e.id for e in entries()}
    paths = sorted(p for pkg in PACKAGES for p in (ROOT / pkg).rglob("*.py"))
    assert REGISTRY in paths and listed_ids(ast.parse(REGISTRY.read_text("utf-8")), ids)
    offences = [f"{p.relative_to(ROOT)}:{line}: {i}" for p in paths if p != REGISTRY
                for line, i in listed_ids(ast.parse(p.read_text("utf-8")), ids)]
    assert not offences, offences


def test_listed_ids_sees_tuples_dicts_and_calls():
    tree = ast.parse('A = ("box-2m-v0", 1)\nB = {"x": "box-1m-v0"}\nregister("empty-room-v0")\n'
                     '"""box-4m-v0"""\nhelp = "e.g. box-4m-v0"\n')
    ids = {"box-2m-v0", "box-1m-v0", "empty-room-v0", "box-4m-v0"}
    assert listed_ids(tree, ids) == [(1, "box-2m-v0"), (2, "box-1m-v0"), (3, "empty-room-v0")]
