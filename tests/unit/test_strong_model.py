"""The strong formulation: the solver pipeline (plugin/core/routing/pipeline.py) and its MILP
(plugin/core/routing/strong_model.py), and the FORMULATION option of plan_mission.

Optima are checked against brute force (helpers.brute_force_optimum) and against the paper's own model
(eqs. 5–16 without added inequalities) wherever that one proves optimality; every plan is validated.
"""

from itertools import pairwise
from math import inf

import numpy as np
import pytest
from helpers import (
    SMALL,
    SQUARE,
    SQUARE_BASE,
    TWO_FREE_UAVS,
    RecordingProgress,
    as_result,
    brute_force_optimum,
    check_as_plan,
    geometric,
    never,
    ragged,
    rectangle,
)
from uavcoverage.plugin.core import planner as solve_module
from uavcoverage.plugin.core.errors import PlanningError
from uavcoverage.plugin.core.mission.fleet import Fleet
from uavcoverage.plugin.core.mission.validate import validate_plan
from uavcoverage.plugin.core.planner import SolveOptions, plan_mission
from uavcoverage.plugin.core.routing import pipeline, strong_model
from uavcoverage.plugin.core.routing.backends import SolveOutcome
from uavcoverage.plugin.core.routing.bounds import count_bounds, mission_lower_bound
from uavcoverage.plugin.core.routing.heuristic import heuristic_tours
from uavcoverage.plugin.core.routing.instance import NO_SOLUTION
from uavcoverage.plugin.core.routing.paper_model import solve_paper_model
from uavcoverage.plugin.core.routing.pipeline import PipelineSettings, solve_by_pipeline
from uavcoverage.plugin.core.routing.strong_model import canonical_tours


def strong(instance, time_limit_s=20.0, **kwargs):
    return solve_by_pipeline(instance, PipelineSettings("highs", 0.0, never, **kwargs), time_limit_s)


def milp_finds_nothing(*args, **kwargs):
    """In place of :func:`.strong_model.solve_strong_milp`: the solver stops without a plan."""
    return None, SolveOutcome(NO_SOLUTION, None)


@pytest.fixture
def milp_only(monkeypatch):
    """The strong model without its set-partitioning and branch-and-price steps (the path of instances too
    large for them: the branch-and-price proves the small ones of these tests, see test_branch_price)."""
    monkeypatch.setattr(pipeline, "solve_by_partition", lambda *args, **kwargs: None)
    monkeypatch.setattr(pipeline, "BRANCH_PRICE_MAX_ROWS", 0)


@pytest.fixture(params=["partition", "milp"])
def either_path(request):
    """Each test twice: the whole pipeline, then without its set-partitioning step (:func:`milp_only`)."""
    if request.param == "milp":
        request.getfixturevalue("milp_only")
    return request.param


@pytest.mark.parametrize("avoid_diagonals", [True, False])
@pytest.mark.parametrize("case", list(SMALL), ids=list(SMALL))
def test_the_optimum_is_the_brute_force_one(case, avoid_diagonals, either_path):
    rows, base, fleet = SMALL[case]
    times, instance = geometric(rows, base, fleet, avoid_diagonals)
    result = strong(instance)
    assert result.status == "optimal"
    assert result.objective_s == pytest.approx(brute_force_optimum(instance), rel=1e-7)
    assert result.lower_bound_s == pytest.approx(result.objective_s, rel=1e-6)
    report = check_as_plan(result, rows, base, fleet, times)
    assert report.ok, report.problems


PAPER_CASES = {
    "square, 2 UAVs, no diagonals": (SQUARE, SQUARE_BASE, TWO_FREE_UAVS, True),
    "square, 2 UAVs, diagonals": (SQUARE, SQUARE_BASE, TWO_FREE_UAVS, False),
    "strip, one operator": (rectangle(4, 1600.0), (-200.0, 200.0),
                            Fleet.uniform(3, 15.0, 1800.0, 1, 120.0), True),
    "ragged, two operators": (ragged(4, 9), (600.0, -100.0), Fleet.uniform(3, 12.0, 1200.0, 2, 60.0), True),
}


@pytest.mark.parametrize("case", list(PAPER_CASES), ids=list(PAPER_CASES))
def test_the_same_optimum_as_the_papers_own_model(case, either_path):
    rows, base, fleet, avoid = PAPER_CASES[case]
    times, instance = geometric(rows, base, fleet, avoid)
    paper = solve_paper_model(instance, "highs", 30.0, 0.0, never, valid_inequalities=False)
    ours = strong(instance)
    assert paper.status == ours.status == "optimal"
    assert ours.objective_s == pytest.approx(paper.objective_s, rel=1e-7)
    assert check_as_plan(ours, rows, base, fleet, times).ok


def unproven_instance():
    """Six uneven rows, three UAVs, one operator: the heuristic plan does not meet the bound."""
    rows, base, fleet = ragged(6, 4), (-150.0, 200.0), Fleet.uniform(3, 12.0, 1800.0, 1, 90.0)
    times, instance = geometric(rows, base, fleet)
    start = heuristic_tours(instance)
    assert as_result(instance, start).objective_s > mission_lower_bound(instance) * (1 + 1e-6)
    return rows, base, fleet, times, instance


def test_the_solver_starts_from_the_heuristic_plan(milp_only):
    *_, instance = unproven_instance()
    heard = []
    result = strong(instance, on_progress=lambda best, bound: heard.append((best, bound)))
    # the construction's plan, then the heuristic's as it improves, then the solver's incumbents
    constructed = as_result(instance, heuristic_tours(instance, 0.0)).objective_s
    assert heard[0][0] == pytest.approx(constructed, rel=1e-9)
    first_best = as_result(instance, heuristic_tours(instance)).objective_s
    searched = next(i for i, (best, _) in enumerate(heard) if best == pytest.approx(first_best, rel=1e-9))
    assert all(later <= earlier for (earlier, _), (later, _) in pairwise(heard[:searched + 1]))
    solver_incumbents = [best for best, _ in heard[searched + 1:] if best < inf]
    assert solver_incumbents, "HiGHS reported no incumbent: the MIP start was not taken"
    assert solver_incumbents[0] <= first_best * (1 + 1e-9)
    assert result.status == "optimal" and result.objective_s <= first_best + 1e-9


def test_without_a_milp_plan_the_heuristic_plan_comes_back_with_its_gap(monkeypatch, milp_only):
    rows, base, fleet, times, instance = unproven_instance()
    monkeypatch.setattr(pipeline, "solve_strong_milp", milp_finds_nothing)
    result = strong(instance)
    start = as_result(instance, heuristic_tours(instance)).objective_s
    lower = result.lower_bound_s
    assert result.status == "time limit"
    assert result.objective_s == pytest.approx(start, rel=1e-9)
    # the combinatorial bound, or the route LP bound above it (issue 20), never above the plan
    assert mission_lower_bound(instance) * (1 - 1e-9) <= lower < start
    assert result.gap == pytest.approx((start - lower) / start)
    assert check_as_plan(result, rows, base, fleet, times).ok


def test_too_large_a_model_is_not_built(monkeypatch, milp_only):
    *_, instance = unproven_instance()

    def refuse(*args, **kwargs):
        raise AssertionError("the MILP was built")

    monkeypatch.setattr(pipeline, "solve_strong_milp", refuse)
    result = strong(instance, time_limit_s=2.0, max_legs=0)
    assert result.status == "time limit" and 0 < result.gap < 1


def _record_searches(monkeypatch) -> list:
    """The pipeline's calls of the heuristic, recorded as (seconds, start tours, its plan, persist)."""
    calls = []

    def recording(*args, **kwargs):
        tours = heuristic_tours(*args, **kwargs)
        calls.append((args[1], kwargs.get("initial_tours"), tours, kwargs.get("persist")))
        return tours

    monkeypatch.setattr(pipeline, "heuristic_tours", recording)
    return calls


def test_a_milp_that_would_not_get_its_least_time_is_not_started_and_the_search_gets_it(monkeypatch,
                                                                                          milp_only):
    *_, instance = unproven_instance()

    def refuse(*args, **kwargs):
        raise AssertionError("the MILP was started")

    monkeypatch.setattr(pipeline, "solve_strong_milp", refuse)
    monkeypatch.setattr(pipeline, "MILP_SECONDS_PER_LEG", 10.0)      # far more than the 3 s of the solve
    calls = _record_searches(monkeypatch)
    result = strong(instance, time_limit_s=3.0)
    budget, _, _, persist = calls[-1]
    assert budget > 1.0 and persist            # all of the time left, not the half before a MILP
    assert result.status == "time limit" and result.gap is not None


def test_without_a_milp_the_local_search_takes_the_time_left(monkeypatch, milp_only):
    *_, instance = unproven_instance()
    calls = _record_searches(monkeypatch)
    result = strong(instance, time_limit_s=3.0, max_legs=0)
    budget, given, searched, persist = calls[-1]
    earlier = min(as_result(instance, tours).objective_s for _, _, tours, _ in calls[:-1])
    # the best plan so far
    assert given is not None and as_result(instance, given).objective_s <= earlier + 1e-9
    assert budget > 1.0 and persist  # all of the 3 s left after the first 15 %
    best = min(as_result(instance, given).objective_s, as_result(instance, searched).objective_s)
    assert result.objective_s == pytest.approx(best, rel=1e-9)


def test_canonical_order_is_never_slower_and_is_what_the_symmetry_cuts_want():
    # four identical UAVs, two operators (delays t, t, 2t, 2t): reshuffle a plan's routes and put them back
    rows, base, fleet = rectangle(10, 1000.0), (-100.0, 500.0), Fleet.uniform(4, 10.0, 3600.0, 2, 100.0)
    _, instance = geometric(rows, base, fleet)
    tours = heuristic_tours(instance)
    shuffled = tuple(tours[k] for k in (3, 2, 1, 0))
    ordered = canonical_tours(instance, shuffled)
    assert sorted(ordered) == sorted(tours)
    assert as_result(instance, ordered).objective_s <= as_result(instance, shuffled).objective_s + 1e-9
    mission = as_result(instance, ordered).objective_s
    flights = [mission and instance.land_time(k, t) - instance.setup_delays[k] if t else 0.0
               for k, t in enumerate(ordered)]
    assert min(flights[:2]) >= max(flights[2:]) - 1e-9               # longer flights launch first

    def first_row(tour):
        return min((node + 1) // 2 for node in tour[1:-1]) if tour else 99

    assert first_row(ordered[0]) < first_row(ordered[1]) or not ordered[1]


def _constraints(problem):
    """The constraints of a PuLP problem: a method returning a list in PuLP 4, a dict by name before."""
    constraints = problem.constraints
    return constraints() if callable(constraints) else list(constraints.values())


def _strong_model(rows_count):
    """The strong model of ``rows_count`` rows for four identical UAVs (symmetry cuts on), with a plan."""
    rows, base, fleet = rectangle(rows_count, 100.0 * rows_count), (-100.0, 50.0), \
        Fleet.uniform(4, 10.0, 3600.0, 2, 100.0)
    _, instance = geometric(rows, base, fleet)
    tours = canonical_tours(instance, heuristic_tours(instance))
    model = strong_model._StrongModel(instance, "minmax", 0.0, count_bounds(instance),
                                      instance.mission_time(tours))
    return model, tours


@pytest.mark.parametrize("rows_count", [8, 24])
def test_the_model_holds_a_few_nonzeros_per_leg_whatever_the_rows(rows_count):
    # each constraint on "UAV k flies row r" once held the 2R legs into r: nonzeros grew as R per leg
    model, _ = _strong_model(rows_count)
    nonzeros = sum(len(constraint) for constraint in _constraints(model.problem))
    assert nonzeros <= 14 * strong_model.leg_count(model.instance)


@pytest.mark.parametrize("rows_count", [8, 24])
def test_the_mip_start_gives_every_column_a_value_that_meets_every_constraint(rows_count):
    model, tours = _strong_model(rows_count)
    model.set_start(tours)
    unset = [var.name for var in model.problem.variables() if var.varValue is None]
    broken = [constraint.name for constraint in _constraints(model.problem) if not constraint.valid(1e-6)]
    assert unset == [] and broken == []


def spy(monkeypatch, name):
    calls = []
    real = getattr(solve_module, name)

    def recording(*args, **kwargs):
        calls.append(kwargs)
        return real(*args, **kwargs)

    monkeypatch.setattr(solve_module, name, recording)
    return calls


@pytest.mark.parametrize("formulation", ["strong", "paper"])
def test_plan_mission_honours_the_formulation(monkeypatch, formulation):
    strong_calls, paper_calls = spy(monkeypatch, "solve_by_pipeline"), spy(monkeypatch, "solve_paper_model")
    rows, base, fleet = SMALL["field strip, setup"]
    plan = plan_mission(rows, base, fleet, SolveOptions(formulation=formulation, balancing="none",
                                                        time_limit_s=20))
    assert validate_plan(plan, rows, fleet).ok
    assert plan.status == "optimal"
    if formulation == "strong":
        assert strong_calls and not paper_calls
    else:
        assert paper_calls and not strong_calls
        assert all(call["valid_inequalities"] is False for call in paper_calls)   # the paper's own model


def test_strong_is_the_default_and_unknown_formulations_are_refused():
    assert SolveOptions().formulation == "strong"
    rows, base, fleet = SMALL["square, 2 UAVs"]
    with pytest.raises(PlanningError) as caught:
        plan_mission(rows, base, fleet, SolveOptions(formulation="clever"))
    assert caught.value.parameter == "FORMULATION"


def test_plan_mission_returns_the_heuristic_plan_when_the_milp_finds_nothing(monkeypatch, milp_only):
    rows, base, fleet, *_ = unproven_instance()
    monkeypatch.setattr(pipeline, "solve_strong_milp", milp_finds_nothing)
    plan = plan_mission(rows, base, fleet, SolveOptions(balancing="none", time_limit_s=10))
    assert validate_plan(plan, rows, fleet).ok
    assert plan.status == "time limit" and plan.gap > 0
    lower = mission_lower_bound(unproven_instance()[-1])
    assert lower * (1 - 1e-9) <= plan.lower_bound_s < plan.mission_time_s


def test_progress_follows_the_bound_and_the_best_plan():
    rows, base, fleet, *_ = unproven_instance()

    recorder = RecordingProgress()
    plan = plan_mission(rows, base, fleet, SolveOptions(balancing="none", time_limit_s=20), recorder)
    fractions = recorder.fractions
    assert fractions == sorted(fractions) and fractions[-1] == 1.0
    assert any(message.startswith("Best plan") for _, message in recorder.seen)
    assert plan.status == "optimal" and np.isclose(plan.gap, 0.0, atol=1e-6)
