"""Status words that never overstate, and the heuristic's seed as an option of the core.

"optimal" beside a plan means its mission time V is proven: with the default mip_gap its gap on V is
exactly 0, whatever the balancing (the weighted objectives of §3.2 prove V + ρ·m or V + ρ·mean(T_k),
not V). ``SolveOptions.seed`` reaches the heuristic; the same seed gives the same plan."""

import pytest
from helpers import EXAMPLE_BASE, EXAMPLE_FLEET, EXAMPLE_ROWS, SMALL, check_as_plan, example, example_times
from uavcoverage.plugin.core.mission.validate import validate_plan
from uavcoverage.plugin.core.planner import FEASIBLE, SolveOptions, plan_mission
from uavcoverage.plugin.core.routing.heuristic import heuristic_tours
from uavcoverage.plugin.core.routing.instance import RoutingResult

BALANCING = ["iterative", "none", "weighted_count", "weighted_mean"]
# (rows, base, fleet, times): the §3.2 example, and two instances where a weighted optimum leaves a gap on V.
INSTANCES = {
    "§3.2 example": (EXAMPLE_ROWS, EXAMPLE_BASE, EXAMPLE_FLEET, example_times()),
    "square, 2 UAVs": (*SMALL["square, 2 UAVs"], None),
    "field strip, setup": (*SMALL["field strip, setup"], None),
}


def planned(name: str, **options):
    rows, base, fleet, times = INSTANCES[name]
    plan = plan_mission(rows, base, fleet, SolveOptions(time_limit_s=20, **options), times=times)
    if times is None:  # straight lines: the validator's own leg times
        report = validate_plan(plan, rows, fleet)
        assert report.ok, report.problems
    return plan


def tours_of(plan):
    return [(route.uav.name, route.rows) for route in plan.routes]


@pytest.mark.parametrize("name", list(INSTANCES))
@pytest.mark.parametrize("balancing", BALANCING)
def test_optimal_only_with_a_closed_gap_on_the_mission_time(name, balancing):
    plan = planned(name, balancing=balancing)
    assert plan.status in ("optimal", FEASIBLE, "time limit")
    assert plan.status != "optimal" or plan.gap == 0
    assert plan.lower_bound_s is None or plan.lower_bound_s <= plan.mission_time_s
    if balancing in ("iterative", "none") or name == "§3.2 example":
        assert plan.status == "optimal"  # proven before the change, still proven


def test_a_weighted_optimum_with_a_gap_on_the_mission_time_is_feasible_not_optimal():
    plan = planned("field strip, setup", balancing="weighted_mean")
    # V + ρ·mean(T_k) is proven optimal, yet its bound turned into one on V stays below V
    assert plan.gap is not None and plan.gap > 0
    assert plan.status == FEASIBLE


@pytest.mark.parametrize("balancing", ["none", "iterative"])
def test_the_same_seed_gives_the_same_plan(balancing):
    first = planned("square, 2 UAVs", balancing=balancing, seed=7)
    second = planned("square, 2 UAVs", balancing=balancing, seed=7)
    assert first.status == second.status == "optimal"
    assert tours_of(first) == tours_of(second)
    assert first.mission_time_s == second.mission_time_s


@pytest.mark.parametrize("seed", [1, 12345])
@pytest.mark.parametrize("name", list(INSTANCES))
def test_another_seed_still_gives_a_valid_plan(name, seed):
    plan = planned(name, balancing="none", seed=seed)  # plan_mission runs its own check, planned another
    assert plan.status == "optimal" and plan.gap == 0
    assert plan.mission_time_s == pytest.approx(planned(name, balancing="none").mission_time_s, rel=1e-9)


def test_heuristic_seed_is_reproducible_and_valid():
    fleet, instance = example()
    rows, base, _, times = INSTANCES["§3.2 example"]
    for seed in (0, 3):
        tours = heuristic_tours(instance, time_budget_s=0.0, seed=seed)
        assert tours == heuristic_tours(instance, time_budget_s=0.0, seed=seed)
        result = RoutingResult(tours, instance.mission_time(tours), None, "time limit")
        report = check_as_plan(result, rows, base, fleet, times)
        assert report.ok, report.problems


def test_seed_defaults_to_zero():
    assert SolveOptions().seed == 0
    _, instance = example()
    assert heuristic_tours(instance, time_budget_s=0.0) == \
        heuristic_tours(instance, time_budget_s=0.0, seed=0)
