"""Solver set-up, status words, bounds, warm starts, cancelling and the HiGHS banner."""

import os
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
from helpers import never
from uavcoverage.plugin.core.errors import PlanningError, SolveCancelled
from uavcoverage.plugin.core.routing import backends as solvers

SOLVER_NAMES = ["highs", "cbc"]


def variable(problem, name, low=None, up=None, category=pulp.LpContinuous):
    return problem.add_variable(name, low, up, category)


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


class ScriptedSolver(pulp.LpSolver):
    """Reports a fixed pulp status, to check how :func:`solvers.solve` words it."""

    name = label = "scripted"

    def __init__(self, status, sol_status, incumbent):
        super().__init__(msg=False)
        self.status, self.sol_status, self.incumbent = status, sol_status, incumbent

    def available(self):
        return True

    def actualSolve(self, lp, **kwargs):
        lp.assignStatus(self.status, self.sol_status)
        return self.status

    def is_canceled(self):
        return False

    def has_incumbent(self, lp):
        return self.incumbent

    def best_bound(self, lp):
        return -1.0


@pytest.mark.parametrize(("status", "sol_status", "incumbent", "word"), [
    (pulp.LpStatusOptimal, pulp.LpSolutionOptimal, True, "optimal"),
    (pulp.LpStatusOptimal, pulp.LpSolutionIntegerFeasible, True, "time limit"),
    (pulp.LpStatusOptimal, pulp.LpSolutionIntegerFeasible, False, "no solution"),  # interrupted, no plan
    (pulp.LpStatusNotSolved, pulp.LpSolutionNoSolutionFound, False, "no solution"),
    (pulp.LpStatusInfeasible, pulp.LpSolutionInfeasible, False, "infeasible"),
])
def test_pulp_statuses_become_our_words(status, sol_status, incumbent, word):
    problem, _, _ = small_problem()
    outcome = solvers.solve(problem, ScriptedSolver(status, sol_status, incumbent))
    assert outcome.status == word
    assert outcome.bound == (-1.0 if word in ("optimal", "time limit") else None)


def test_a_crashing_solver_is_reported_naming_the_solver_parameter():
    class Crashing(ScriptedSolver):
        def actualSolve(self, lp, **kwargs):
            raise pulp.PulpSolverError("Pulp: Error while executing")

    problem, _, _ = small_problem()
    with pytest.raises(PlanningError) as caught:
        solvers.solve(problem, Crashing(pulp.LpStatusNotSolved, pulp.LpSolutionNoSolutionFound, False))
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
    assert caught.value.parameter == "SOLVER" and "pip install pulp" in str(caught.value)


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
