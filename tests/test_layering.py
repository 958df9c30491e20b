"""The package layering of the developers' brief, checked on the source's import statements.

stereo and planning import neither sim nor hardware; hardware never imports sim; sim never
imports hardware, except the CLI inside a command handler (lazily). Platform-only packages
(picamera2, gpiozero, ray) are imported only inside functions, never at module level.
"""

import ast
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
FORBIDDEN = {"stereo": {"sim", "hardware"}, "planning": {"sim", "hardware"},
             "hardware": {"sim"}, "sim": {"hardware"}}
LAZY_ONLY = {"picamera2", "gpiozero", "ray"}


def _imports(tree: ast.AST):
    """(top-level package, at module level?) for every import in the tree."""
    module_level = {id(n) for n in getattr(tree, "body", [])}
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names = [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            names = [node.module]
        else:
            continue
        for name in names:
            yield name.split(".")[0], id(node) in module_level


@pytest.mark.parametrize("package", sorted(FORBIDDEN))
def test_package_imports_respect_the_layering(package):
    offences = []
    for path in sorted((ROOT / package).rglob("*.py")):
        tree = ast.parse(path.read_text(encoding="utf-8"))
        in_cli = path.is_relative_to(ROOT / "sim" / "cli")
        for top, at_module_level in _imports(tree):
            if top in FORBIDDEN[package] and not (in_cli and not at_module_level):
                offences.append(f"{path.relative_to(ROOT)} imports {top}")
            if top in LAZY_ONLY and at_module_level:
                offences.append(f"{path.relative_to(ROOT)} imports {top} at module level")
    assert not offences, offences


def test_loading_a_pi_config_does_not_import_the_compiled_planner():
    """``stereonav pi stream`` / ``pi calib`` read the live config but never plan: its models
    come from planning.settings, so numba (seconds to import on a Pi) and scipy stay unloaded."""
    code = ("import sys, hardware.camera_config; "
            "print(sorted({'numba', 'scipy.ndimage'} & set(sys.modules)))")
    out = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True,
                         check=True).stdout
    assert out.strip() == "[]"
