"""The branch-and-price of plugin/core/routing/branch_price.py: its plans are feasible and never below the
optimum, its bound never above it, a closed tree means the plan is the optimum, and its nodes keep exactly
the walks they say they keep.

The optima come from test_route_bound's exhaustive partition of the rows among the slots (each part flown
by its least tour from held_karp.tour_table): no code shared with the pricing or the branching.
"""
from __future__ import annotations

from itertools import product

import numpy as np
import pytest
from helpers import field_fleet, geometric, never, ragged, row_times
from hypothesis import given, settings
from test_route_bound import _large_path, asymmetric_instances, partition_optimum
from uavcoverage.plugin.core.errors import SolveCancelled
from uavcoverage.plugin.core.routing import pipeline
from uavcoverage.plugin.core.routing.bounds import mission_lower_bound
from uavcoverage.plugin.core.routing.branch_price import BASE, HOME, Branching, branch_and_price, row_arcs
from uavcoverage.plugin.core.routing.graph import end_node, start_node
from uavcoverage.plugin.core.routing.heuristic import heuristic_tours
from uavcoverage.plugin.core.routing.instance import OPTIMAL, RoutingInstance
from uavcoverage.plugin.core.routing.pipeline import PipelineSettings, _feasible, solve_by_pipeline
from uavcoverage.plugin.core.routing.route_bound import Passes, route_lower_bound

SLACK = 1e-9


@settings(max_examples=40, deadline=None)
@given(asymmetric_instances())
def test_its_plan_is_feasible_and_its_proof_is_the_optimum(instance):
    start = heuristic_tours(instance, 0.0, never, seed=0)
    optimum = partition_optimum(instance)
    if start is None:
        return                                            # nothing to start from (the bound tests cover it)
    proof = branch_and_price(instance, start, mission_lower_bound(instance), 0.0)
    mission = instance.mission_time(proof.tours)
    assert _feasible(instance, proof.tours)
    assert mission <= instance.mission_time(start)
    assert mission >= optimum * (1 - SLACK)
    assert proof.bound <= optimum * (1 + SLACK)
    assert proof.closed                                   # these small trees always close
    assert mission == pytest.approx(optimum, rel=2e-6)


def test_it_finds_the_optimum_from_a_plan_that_flies_everything_on_one_uav():
    # six rows of 100 s, legs of 10 s, two UAVs, no setup: one UAV flying all rows takes 670 s; the optimum
    # splits them three and three (340 s)
    instance = RoutingInstance(row_times([100.0] * 6, 2), np.zeros(2), np.full(2, 1e4))
    one = (0, *[node for r in range(1, 7) for node in (start_node(r), end_node(r))], 0)
    better = []
    proof = branch_and_price(instance, (one, ()), mission_lower_bound(instance), 0.0, on_plan=better.append)
    assert better and proof.closed
    assert instance.mission_time(proof.tours) == pytest.approx(partition_optimum(instance))
    assert instance.mission_time(proof.tours) < instance.mission_time((one, ())) / 1.5


def test_it_stops_when_told_and_keeps_the_plan_it_was_given():
    _, instance = geometric(ragged(12, 5), (-200.0, -100.0), field_fleet(3))
    start = heuristic_tours(instance, 0.0, never, seed=0)
    lower = mission_lower_bound(instance)
    proof = branch_and_price(instance, start, lower, 0.0, should_stop=lambda: True)
    assert not proof.closed and proof.tours == start and proof.bound == lower


def _walk_cost(passes: Passes, walk: tuple[int, ...]) -> float:
    return float(passes.start[walk[0]] + sum(passes.step[a, b] for a, b in zip(walk, walk[1:]))
                 + passes.home[walk[-1]])


@pytest.mark.parametrize("seed", range(6))
def test_a_node_prices_exactly_the_walks_it_allows(seed):
    # every walk over up to three passes of four rows: finite under the node's costs if and only if the node
    # allows it (the walks of its plans), for random forced and forbidden arcs
    rng = np.random.default_rng(seed)
    rows = 4
    passes = Passes(rng.uniform(1, 5, 2 * rows), rng.uniform(1, 5, (2 * rows, 2 * rows)),
                    rng.uniform(1, 5, 2 * rows))
    for r in range(rows):                                 # consecutive passes of one row are never a walk
        passes.step[2 * r:2 * r + 2, 2 * r:2 * r + 2] = np.inf
    arcs = [(a, b) for a in [BASE, *range(rows)] for b in [*range(rows), HOME]
            if a != b and (a, b) != (BASE, HOME)]
    picked = rng.choice(len(arcs), size=3, replace=False)
    forced = {arcs[picked[0]]}
    node = Branching(frozenset(forced), frozenset({arcs[i] for i in picked[1:]} - forced))
    edited = node.edit(passes)
    for length in (1, 2, 3):
        for walk in product(range(2 * rows), repeat=length):
            if any(a // 2 == b // 2 for a, b in zip(walk, walk[1:])):
                continue
            assert np.isfinite(_walk_cost(edited, walk)) == node.allows(walk), (walk, node)
            if node.allows(walk):
                assert _walk_cost(edited, walk) == _walk_cost(passes, walk)


def test_row_arcs_run_from_the_base_to_home():
    assert row_arcs((3, 0, 5)) == [(BASE, 1), (1, 0), (0, 2), (2, HOME)]


def test_the_pipeline_ends_optimal_where_the_route_bound_stops_short(monkeypatch):
    _large_path(monkeypatch)
    rng = np.random.default_rng(1)
    instance = RoutingInstance(rng.uniform(5.0, 50.0, (2, 13, 13)), np.array([0.0, 10.0]), np.full(2, 1e4))
    optimum = partition_optimum(instance)
    assert route_lower_bound(instance, 2 * optimum) < optimum * (1 - 1e-4)    # the LP alone cannot prove it
    result = solve_by_pipeline(instance, PipelineSettings("highs", 0.0, never), 20.0)
    assert result.status == OPTIMAL
    assert result.objective_s == pytest.approx(optimum, rel=2e-6)
    assert optimum * (1 - 2e-6) <= result.lower_bound_s <= result.objective_s


def test_a_cancel_during_the_branch_and_price_stops_the_solve(monkeypatch):
    _large_path(monkeypatch)
    rng = np.random.default_rng(1)
    instance = RoutingInstance(rng.uniform(5.0, 50.0, (2, 13, 13)), np.array([0.0, 10.0]), np.full(2, 1e4))
    asked, proofs = [], []
    real = pipeline.branch_and_price

    def cancel_inside(*args, **kwargs):
        asked.append(1)
        proofs.append(real(*args, **kwargs))
        return proofs[-1]

    monkeypatch.setattr(pipeline, "branch_and_price", cancel_inside)
    with pytest.raises(SolveCancelled):
        solve_by_pipeline(instance, PipelineSettings("highs", 0.0, lambda: bool(asked)), 20.0)
    assert [proof.closed for proof in proofs] == [False]  # it stopped (uncancelled, it closes: above)
