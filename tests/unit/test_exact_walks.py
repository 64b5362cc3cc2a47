"""The search in seconds of plugin/core/routing/exact_walks.py (eq. 59) against every elementary walk
listed by brute force (every ordered choice of rows, every direction of each), their flights summed here
from the legs, and the route bound that prices with it when the search gives up."""
from __future__ import annotations

from itertools import permutations, product
from math import floor

import numpy as np
import pytest
from helpers import never
from hypothesis import given, settings
from hypothesis import strategies as st
from test_route_bound import partition_optimum
from uavcoverage.plugin.core.routing import exact_walks
from uavcoverage.plugin.core.routing.exact_walks import prized_walks
from uavcoverage.plugin.core.routing.instance import RoutingInstance
from uavcoverage.plugin.core.routing.route_bound import PairPricer, Passes, route_bound_details

KEEP = 4


def flight_of(passes: Passes, route: tuple[int, ...]) -> float:
    """The legs of ``route`` summed: base into its first pass, pass to pass, its last pass home."""
    legs = [passes.start[route[0]], *(passes.step[a, b] for a, b in zip(route, route[1:])),
            passes.home[route[-1]]]
    return float(sum(legs))


def every_walk(passes: Passes, rows: int):
    """(passes, flight) of every elementary walk: base, rows in some order each one way, home."""
    for count in range(1, rows + 1):
        for order in permutations(range(rows), count):
            for ways in product((0, 1), repeat=count):
                route = tuple(2 * r + o for r, o in zip(order, ways))
                yield route, flight_of(passes, route)


@st.composite
def pricings(draw):
    rows = draw(st.integers(1, 5))
    rng = np.random.default_rng(draw(st.integers(0, 2**32 - 1)))
    size = 2 * rows + 1
    passes = Passes.of(rng.uniform(1.0, 60.0, (size, size)), rows, draw(st.booleans()))
    prize = np.repeat(rng.uniform(-1.0, 1.0, rows), 2)
    longest = max(flight for _, flight in every_walk(passes, rows) if np.isfinite(flight))
    cap = longest * draw(st.floats(0.05, 1.1))
    delta = min(cap / draw(st.integers(5, 60)), passes.shortest()) * (1 - 1e-6)
    return rows, passes, prize, cap, delta


def search(passes, prize, cap, delta, wanted=0.0, stop=never):
    pricer = PairPricer(passes, delta, floor(cap / delta * (1 + 1e-9)))
    within = pricer.within(pricer.table(prize, never))
    return prized_walks(passes, within, delta, prize, cap, wanted, KEEP, stop)


@settings(max_examples=80, deadline=None)
@given(pricings())
def test_the_search_finds_the_best_elementary_walks_within_the_cap(pricing):
    rows, passes, prize, cap, delta = pricing
    found = search(passes, prize, cap, delta)
    listed = sorted((float(prize[list(route)].sum()) for route, flight in every_walk(passes, rows)
                     if flight <= cap), reverse=True)
    above = [value for value in listed if value > 0.0]
    assert found.complete
    assert found.best == pytest.approx(max(above, default=0.0), abs=1e-9)
    assert [value for value, _, _ in found.walks] == pytest.approx(above[:KEEP], abs=1e-9)
    for value, route, flight in found.walks:
        flown = [p // 2 for p in route]
        assert len(set(flown)) == len(flown)
        assert flight == pytest.approx(flight_of(passes, route)) and flight <= cap
        assert value == pytest.approx(float(prize[list(route)].sum()))


def five_rows() -> tuple[Passes, np.ndarray, float, float]:
    rng = np.random.default_rng(3)
    passes = Passes.of(rng.uniform(1.0, 60.0, (11, 11)), 5, True)
    return passes, np.full(10, 0.5), 400.0, passes.shortest() / 2


def test_past_its_node_limit_the_search_says_it_did_not_end(monkeypatch):
    passes, prize, cap, delta = five_rows()
    assert search(passes, prize, cap, delta).complete
    monkeypatch.setattr(exact_walks, "NODE_LIMIT", 3)
    stopped = search(passes, prize, cap, delta)
    assert not stopped.complete and stopped.suffixes == 4


def test_told_to_stop_the_search_says_it_did_not_end(monkeypatch):
    monkeypatch.setattr(exact_walks, "STOP_EVERY", 2)
    passes, prize, cap, delta = five_rows()
    asked = []

    def stop() -> bool:
        asked.append(1)
        return True

    stopped = search(passes, prize, cap, delta, stop=stop)
    assert asked and not stopped.complete and stopped.suffixes == 2


def test_a_route_bound_whose_searches_give_up_prices_on_the_grid_and_stays_below_the_optimum(monkeypatch):
    # every search in seconds stops after one suffix: each slot is then priced on the grid, which bounds the
    # walks in seconds as well, so the bound is still no higher than the optimum, and no lower than the grid's
    rng = np.random.default_rng(0)
    instance = RoutingInstance(rng.uniform(5.0, 50.0, (2, 11, 11)), np.array([0.0, 10.0]), np.full(2, 1e4))
    optimum, grid = partition_optimum(instance), route_bound_details(instance, 1000.0)
    monkeypatch.setattr(exact_walks, "NODE_LIMIT", 1)
    given_up = route_bound_details(instance, 1000.0, refine=True)
    assert given_up.in_seconds
    assert grid.bound <= given_up.bound <= optimum * (1 + 1e-9)
