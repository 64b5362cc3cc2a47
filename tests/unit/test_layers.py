"""The layering the README's "Architecture" section draws, and the size limits, checked on the sources."""
import ast
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
CORE = REPO / "plugin" / "core"
MAX_FUNCTION_LINES = 80
MAX_CLASS_LINES = 300
PURE_MODULES = (
    "units", "choices", "errors", "i18n", "progress",
    "geometry.area", "geometry.crs", "geometry.camera", "geometry.rows", "geometry.decomposition",
    "mission.fleet", "mission.plan", "mission.validate",
    "iterate", "routing.instance", "routing.budget", "routing.graph", "routing.bounds", "routing.held_karp",
    "routing.heuristic",
    "export", "export.from_plan", "export.palette",
)
"""Core modules that neither build nor solve a PuLP model, so must import without pulp."""


def _imported_modules(path: Path) -> set[str]:
    names = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            names.update(alias.name.split(".")[0] for alias in node.names)
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            names.add(node.module.split(".")[0])
    return names


def test_the_core_never_imports_qgis():
    offenders = [str(path.relative_to(REPO)) for path in CORE.rglob("*.py")
                 if "qgis" in _imported_modules(path)]
    assert not offenders


def test_the_pure_modules_import_with_pulp_blocked():
    script = ("import sys\nsys.path.insert(0, sys.argv[1])\nsys.modules['pulp'] = None\nimport importlib\n"
              "for name in sys.argv[2:]:\n    importlib.import_module('uavcoverage.plugin.core.' + name)\n"
              "assert sys.modules['pulp'] is None\nprint('ok')\n")
    done = subprocess.run([sys.executable, "-c", script, str(REPO / ".build" / "pkgroot"), *PURE_MODULES],
                          capture_output=True, text=True, check=False)
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == "ok"


def test_the_pulp_block_would_catch_a_module_that_needs_pulp():
    script = ("import sys\nsys.path.insert(0, sys.argv[1])\nsys.modules['pulp'] = None\n"
              "import uavcoverage.plugin.core.routing.paper_model\n")
    done = subprocess.run([sys.executable, "-c", script, str(REPO / ".build" / "pkgroot")],
                          capture_output=True, text=True, check=False)
    assert done.returncode != 0 and "pulp" in done.stderr


def _units(kind):
    for path in sorted((REPO / "plugin").rglob("*.py")):
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(node, kind):
                yield f"{path.relative_to(REPO)}:{node.lineno} {node.name}", node.end_lineno - node.lineno + 1


@pytest.mark.parametrize(("kind", "limit"), [((ast.FunctionDef, ast.AsyncFunctionDef), MAX_FUNCTION_LINES),
                                             (ast.ClassDef, MAX_CLASS_LINES)])
def test_no_unit_is_too_long_to_hold_in_ones_head(kind, limit):
    too_long = {name: lines for name, lines in _units(kind) if lines > limit}
    assert not too_long, f"over {limit} lines: {too_long}"
