"""Solver set-up, status words, bounds, warm starts, cancelling, the HiGHS banner, and PuLP's public API."""
from __future__ import annotations

import ast
import os
import pkgutil
import re
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

import highspy
import numpy as np
import pulp
import pytest
import uavcoverage
from helpers import REPO, never
from uavcoverage.plugin import dependencies
from uavcoverage.plugin.core.errors import PlanningError, SolveCancelled
from uavcoverage.plugin.core.routing import backends as solvers

SOLVER_NAMES = ["highs", "cbc"]


def variable(problem, name, low=None, up=None, category=pulp.LpContinuous):
    """A variable of ``problem``: PuLP 3.3 and 4 make it with ``add_variable``, PuLP 2.8 has none."""
    if hasattr(problem, "add_variable"):
        return problem.add_variable(name, low, up, category)
    return pulp.LpVariable(name, low, up, category)


def small_problem(sense=pulp.LpMinimize):
    """min x + 2y s.t. x + y ≥ 3.5, x ≤ 2, integers: optimum x = 2, y = 2, objective 6."""
    problem = pulp.LpProblem("small", sense)
    x = variable(problem, "x", 0, 2, pulp.LpInteger)
    y = variable(problem, "y", 0, None, pulp.LpInteger)
    problem += x + 2 * y
    problem += x + y >= 3.5
    return problem, x, y


def hard_problem(items: int = 300):
    """A multi-dimensional knapsack (minimise the negated value) too big to prove in a second."""
    rng = np.random.default_rng(7)
    values, weights = rng.integers(10, 100, items), rng.integers(10, 100, (5, items))
    problem = pulp.LpProblem("knapsack", pulp.LpMinimize)
    x = [variable(problem, f"x{i}", 0, 1, pulp.LpBinary) for i in range(items)]
    problem += pulp.lpSum(-int(v) * xi for v, xi in zip(values, x))
    for row in weights:
        problem += pulp.lpSum(int(w) * xi for w, xi in zip(row, x)) <= int(row.sum()) // 3
    return problem


def test_both_solvers_are_available_here():
    assert solvers.available_solvers() == SOLVER_NAMES


@pytest.mark.parametrize("name", SOLVER_NAMES)
def test_an_optimum_is_optimal_with_its_bound(name):
    problem, x, y = small_problem()
    outcome = solvers.solve(problem, solvers.make_solver(name.upper(), 10.0, 0.0, never))
    assert outcome.status == "optimal"
    assert (x.varValue, y.varValue) == (2, 2)
    assert outcome.bound == pytest.approx(6.0)


def test_highs_never_restarts_its_search():
    # HiGHS 1.16 hung for good, callbacks silent, after a restart (see plugin/core/solvers.py)
    problem, _, _ = small_problem()
    solvers.solve(problem, solvers.make_solver("highs", 10.0, 0.0, never))
    assert problem.solverModel.getOptionValue("mip_allow_restart") == (highspy.HighsStatus.kOk, False)


@pytest.mark.parametrize("name", SOLVER_NAMES)
def test_an_infeasible_problem_is_infeasible(name):
    problem, x, y = small_problem()
    problem += x + y <= 3
    outcome = solvers.solve(problem, solvers.make_solver(name, 10.0, 0.0, never))
    assert (outcome.status, outcome.bound) == ("infeasible", None)


@pytest.mark.parametrize("name", SOLVER_NAMES)
def test_a_time_limit_gives_the_incumbent_never_optimal(name):
    problem = hard_problem()
    outcome = solvers.solve(problem, solvers.make_solver(name, 0.5, 0.0, never))
    assert outcome.status == "time limit"
    objective = pulp.value(problem.objective)
    assert objective < 0
    if outcome.bound is not None:
        assert outcome.bound < objective              # a minimisation: the bound is below the incumbent


@pytest.mark.parametrize("name", SOLVER_NAMES)
def test_a_start_solution_is_kept_when_the_solver_has_no_time(name):
    problem = hard_problem()
    for xi in problem.variables():
        xi.setInitialValue(0)                         # taking nothing is feasible: objective 0
    outcome = solvers.solve(problem, solvers.make_solver(name, 0.01, 0.0, never))
    assert outcome.status in ("time limit", "optimal")
    assert pulp.value(problem.objective) <= 0


HIGHS = highspy.HighsModelStatus


@pytest.mark.parametrize(("model_status", "incumbent", "word"), [
    (HIGHS.kOptimal, True, "optimal"),
    (HIGHS.kTimeLimit, True, "time limit"),
    (HIGHS.kInterrupt, True, "time limit"),
    (HIGHS.kSolutionLimit, True, "time limit"),          # PuLP 3 maps no word to it: ours does
    (HIGHS.kTimeLimit, False, "no solution"),           # stopped before the first incumbent
    (HIGHS.kInterrupt, False, "no solution"),
    (HIGHS.kInfeasible, False, "infeasible"),
    (HIGHS.kUnboundedOrInfeasible, False, "infeasible"),
    (HIGHS.kUnbounded, True, "no solution"),
    (HIGHS.kSolveError, False, "no solution"),
])
def test_highs_statuses_become_our_words(model_status, incumbent, word):
    assert solvers.highs_status(model_status, incumbent) == word


@pytest.mark.parametrize(("first_line", "word", "has_solution"), [
    ("Optimal - objective value 6.00000000", "optimal", True),
    ("Optimal (within gap tolerance) - objective value -4101.00000000", "optimal", True),
    ("Stopped on time - objective value -4093.00000000", "time limit", True),
    ("Stopped on iterations - objective value 12.00000000", "time limit", True),
    ("Stopped on time (no integer solution - continuous used) - objective value -4200.1", "no solution",
     False),
    ("Infeasible - objective value 3.50000000", "infeasible", False),
    ("Integer infeasible - objective value 3.50000000", "infeasible", False),
    ("Unbounded - objective value 0", "no solution", False),
    ("", "no solution", False),
])
def test_cbc_solution_files_become_our_words(first_line, word, has_solution):
    assert solvers.cbc_status(first_line) == (word, has_solution)


def test_cbc_refuses_a_maximisation():
    problem, _, _ = small_problem(pulp.LpMaximize)
    with pytest.raises(ValueError, match="minimisations only"):
        solvers.solve(problem, solvers.make_solver("cbc", 10.0, 0.0, never))


class Scripted(pulp.LpSolver):
    """Says a fixed outcome, to check what :func:`solvers.solve` makes of it."""

    name = label = "scripted"

    def __init__(self, word="optimal"):
        super().__init__(msg=False)
        self.word = word

    def available(self):
        return True

    def actualSolve(self, lp, **kwargs):
        return None

    def is_canceled(self):
        return False

    def outcome(self, lp):
        return self.word, -1.0


@pytest.mark.parametrize("word", ["optimal", "time limit", "infeasible", "no solution"])
def test_a_bound_is_kept_only_beside_a_plan(word):
    problem, _, _ = small_problem()
    outcome = solvers.solve(problem, Scripted(word))
    assert outcome == solvers.SolveOutcome(word, -1.0 if word in ("optimal", "time limit") else None)


def test_a_crashing_solver_is_reported_naming_the_solver_parameter():
    class Crashing(Scripted):                          # fails the way PuLP's command-line solvers do
        def actualSolve(self, lp, **kwargs):
            raise pulp.PulpSolverError("Pulp: Error while executing")

    problem, _, _ = small_problem()
    with pytest.raises(PlanningError) as caught:
        solvers.solve(problem, Crashing())
    assert caught.value.parameter == "SOLVER" and "scripted" in str(caught.value)


def our_cbc_folders() -> set[str]:
    root = Path(tempfile.gettempdir())
    return {path.name for path in root.glob("uavcoverage-cbc-*")}


@pytest.mark.parametrize("name", SOLVER_NAMES)
def test_cancel_stops_a_running_solver(name):
    before = our_cbc_folders()
    cancel = threading.Event()
    threading.Timer(0.3, cancel.set).start()
    started = time.monotonic()
    with pytest.raises(SolveCancelled):
        solvers.solve(hard_problem(600), solvers.make_solver(name, 60.0, 0.0, cancel.is_set))
    assert time.monotonic() - started < 10           # well before the 60 s limit
    assert our_cbc_folders() <= before                # CBC's model, solution and log files are gone


def test_a_cancel_before_the_run_starts_nothing():
    problem, x, _ = small_problem()
    with pytest.raises(SolveCancelled):
        solvers.solve(problem, solvers.make_solver("highs", 10.0, 0.0, lambda: True))
    assert x.varValue is None


@pytest.mark.parametrize(("arguments", "parameter"), [
    (("gurobi", 10.0, 0.0), "SOLVER"),
    (("highs", 0.0, 0.0), "TIME_LIMIT"),
    (("cbc", float("inf"), 0.0), "TIME_LIMIT"),
    (("highs", 10.0, -0.1), "MIP_GAP"),
    (("cbc", 10.0, 1.0), "MIP_GAP"),
])
def test_bad_solver_settings_name_the_parameter(arguments, parameter):
    with pytest.raises(PlanningError) as caught:
        solvers.make_solver(*arguments, never)
    assert caught.value.parameter == parameter


def test_missing_highspy_says_what_to_install(monkeypatch):
    monkeypatch.setattr(solvers, "highspy", None)
    assert solvers.available_solvers() == ["cbc"]
    with pytest.raises(PlanningError) as caught:
        solvers.make_solver("highs", 10.0, 0.0, never)
    assert caught.value.parameter == "SOLVER" and "pip install highspy" in str(caught.value)


def test_missing_cbc_says_what_to_install(monkeypatch):
    monkeypatch.setattr(solvers, "_cbc_path", lambda: None)
    assert solvers.available_solvers() == ["highs"]
    with pytest.raises(PlanningError) as caught:
        solvers.make_solver("cbc", 10.0, 0.0, never)
    assert caught.value.parameter == "SOLVER" and "coinor-cbc" in str(caught.value)
    assert "pip install \"pulp[cbc]\"" in str(caught.value)


def test_the_highs_banner_is_silenced():
    # a fresh process: the banner comes with its first Highs() only
    package_root = Path(uavcoverage.__path__[0]).parent
    script = ("from uavcoverage.plugin.core.routing import backends as solvers\n"
              "solvers.silence_highs_banner(); solvers.silence_highs_banner()\n"
              "import highspy; highspy.Highs()\n"
              "print('done')\n")
    env = {**os.environ, "PYTHONPATH": str(package_root)}
    result = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, env=env,
                            timeout=60, check=False)
    assert result.returncode == 0, result.stderr
    assert result.stdout == "done\n"


# PuLP's public API is the ``pulp`` namespace and ``pulp.apis`` (its solver classes); its modules
# (pulp.apis.coin_api, pulp.pulp, pulp.constants …) and underscored names are its own business and move
# between releases: PuLP 4 renamed every pulp.apis.*_api module, which broke a plugin importing one.
PUBLIC_MODULES = {"pulp", "pulp.apis"}


def private_pulp_uses(source: str) -> list[str]:
    """Each import, attribute path or keyword of ``source`` reaching past PuLP's public API, as text."""
    tree = ast.parse(source)
    aliases = set()                                   # the names PuLP's public modules go by here
    found = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for alias in node.names:
                if alias.name.split(".")[0] == "pulp":
                    if alias.name not in PUBLIC_MODULES:
                        found.append(f"import {alias.name}")
                    aliases.add(alias.asname or "pulp")
        elif (isinstance(node, ast.ImportFrom) and node.level == 0
              and (node.module or "").split(".")[0] == "pulp"):
            if node.module not in PUBLIC_MODULES:
                found.append(f"from {node.module} import …")
                continue
            found += [f"from {node.module} import {alias.name}" for alias in node.names
                      if not _public_name(node.module, alias.name)]
    for node in ast.walk(tree):
        path = _attribute_path(node)
        if path and path[0] in aliases and not _public_path(path[1:]):
            found.append(".".join(["pulp", *path[1:]]))
        if isinstance(node, ast.Call):
            found += _private_in_call(node, aliases)
    return sorted(set(found))


def _private_in_call(node: ast.Call, aliases: set[str]) -> list[str]:
    """``pulp.X(…, _hidden=…)`` keywords, and ``getattr(pulp…, "_name")`` and the like."""
    found = []
    called = _attribute_path(node.func)
    if called and called[0] in aliases:               # pulp.LpVariable(…, _skip_v4_deprecation=True)
        found += [f"{'.'.join(['pulp', *called[1:]])}({k.arg}=…)" for k in node.keywords
                  if k.arg and _private(k.arg)]
    if (isinstance(node.func, ast.Name) and node.func.id in ("getattr", "hasattr", "setattr")
            and len(node.args) >= 2 and isinstance(node.args[1], ast.Constant)
            and isinstance(node.args[1].value, str)):
        target = _attribute_path(node.args[0]) or ([node.args[0].id] if isinstance(node.args[0], ast.Name)
                                                   else None)
        if target and target[0] in aliases and not _public_path([*target[1:], node.args[1].value]):
            found.append(".".join(["pulp", *target[1:], node.args[1].value]))
    return found


def _private(name: str) -> bool:
    return name.startswith("_") and not (name.startswith("__") and name.endswith("__"))


def _attribute_path(node) -> list[str] | None:
    """``a.b.c`` as ["a", "b", "c"], else None."""
    parts = []
    while isinstance(node, ast.Attribute):
        parts.append(node.attr)
        node = node.value
    if not isinstance(node, ast.Name) or not parts:
        return None
    return [node.id, *reversed(parts)]


def _public_name(module: str, name: str) -> bool:
    """``from module import name`` is public: no underscore, an attribute of the installed PuLP's
    ``module`` (a name that a supported release lacks breaks there), and none of PuLP's modules."""
    return (not _private(name) and hasattr(sys.modules[module], name)
            and f"{module}.{name}" not in pulp_modules())


def _public_path(parts: list[str]) -> bool:
    """``pulp.<parts>`` stays public: no underscore, and through no module but pulp and pulp.apis."""
    dotted = ["pulp", *parts]
    modules = {".".join(dotted[:n]) for n in range(2, len(dotted) + 1)} & pulp_modules()
    return not any(_private(part) for part in parts) and modules <= PUBLIC_MODULES


def pulp_modules() -> set[str]:
    """Every module and package of the installed PuLP by dotted name, found without importing them."""
    names, packages = set(), [("pulp", list(pulp.__path__))]
    while packages:
        prefix, paths = packages.pop()
        for info in pkgutil.iter_modules(paths, prefix + "."):
            names.add(info.name)
            if info.ispkg:
                leaf = info.name.rsplit(".", 1)[1]
                packages.append((info.name, [os.path.join(path, leaf) for path in paths]))
    return names


def plugin_sources():
    return sorted((REPO / "plugin").rglob("*.py"))


@pytest.mark.parametrize("snippet", [
    "from pulp.apis import coin_api",                 # PuLP 3's CBC wrapper module (gone in PuLP 4)
    "from pulp.apis import no_such_name",             # not on this release: breaks here
    "from pulp.apis.core import LpSolver_CMD",
    "import pulp.apis.core",
    "from pulp import _rustcore",
    "import pulp\npulp.apis.core.subprocess = None",   # replacing a module inside PuLP
    "import pulp as lp\nlp.constants.LpStatus",
    "import pulp\npulp._rustcore.Model",
    "import pulp\nx = pulp.LpVariable('x', _skip_v4_deprecation=True)",   # PuLP 3.3's hidden keyword
    "import pulp\ngetattr(pulp.PULP_CBC_CMD, '_permissions_ok', True)",
    "import pulp\nhasattr(pulp, '_rustcore')",
])
def test_the_private_pulp_check_catches_private_uses(snippet):
    assert private_pulp_uses(snippet)


def test_the_private_pulp_check_lets_the_public_api_through():
    assert private_pulp_uses(
        "import pulp\nfrom pulp import LpProblem, PulpSolverError\nfrom pulp.apis import HiGHS\n"
        "pulp.HiGHS.buildSolverModel\ngetattr(pulp, 'PULP_CBC_CMD', None)\npulp.__version__\n") == []


def test_no_plugin_module_uses_private_pulp_api():
    found = {str(path.relative_to(REPO)): uses for path in plugin_sources()
             if (uses := private_pulp_uses(path.read_text(encoding="utf-8")))}
    assert not found, f"private PuLP API (works on one release only): {found}"


def requirement_lines(name: str) -> list[str]:
    lines = (REPO / name).read_text(encoding="utf-8").splitlines()
    return [line.split("#")[0].strip() for line in lines if re.match(r"\s*pulp\b", line)]


def test_the_tested_pulp_is_inside_the_range_the_plugin_asks_for():
    (spec,) = requirement_lines("requirements.txt")
    assert dependencies.SOLVERS[0].pip_spec == spec  # what the missing-package message tells the user
    release = tuple(int(part) for part in re.findall(r"\d+", pulp.__version__)[:2])
    for operator, version in re.findall(r"(>=|<)\s*([\d.]+)", spec):
        bound = tuple(int(part) for part in version.split(".")[:2])
        assert (release >= bound) if operator == ">=" else (release < bound), (pulp.__version__, spec)
