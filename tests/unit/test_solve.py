"""plan_mission end to end: the paper's examples and field test, balancing, infeasible missions in
words, cancelling. Every plan is checked by the independent validator."""

import os
import re
import threading
import time
from math import ceil, hypot

import numpy as np
import pytest
from helpers import (
    EXAMPLE_BASE,
    EXAMPLE_FLEET,
    EXAMPLE_ROWS,
    FIELD_BASE,
    FIELD_ROWS,
    MINUTE,
    RecordingProgress,
    example_times,
    field_fleet,
    ragged,
    rectangle,
    row_times,
    triangle,
)
from uavcoverage.plugin.core import planner as solve_module
from uavcoverage.plugin.core.errors import (
    InfeasibleMission,
    PlanningError,
    SolveCancelled,
)
from uavcoverage.plugin.core.geometry.rows import Row
from uavcoverage.plugin.core.mission.fleet import Fleet, Uav
from uavcoverage.plugin.core.mission.validate import validate_plan
from uavcoverage.plugin.core.planner import SolveOptions, plan_mission
from uavcoverage.plugin.core.routing.instance import RoutingInstance, RoutingResult
from uavcoverage.plugin.core.routing.paper_model import solve_paper_model


def node_of(waypoint, rows) -> int:
    """The waypoint's node in the numbering of §3.1 minus one, found from its coordinates."""
    if waypoint.kind == "base":
        return 0
    position = next(p for p, row in enumerate(rows, start=1) if row.row_id == waypoint.row_id)
    return 2 * position - 1 if waypoint.xy == rows[position - 1].start else 2 * position


def checked(plan, rows, fleet, times=None):
    """Validate ``plan`` (from geometry, or from ``times`` when given) and return the report."""
    leg_time = None
    if times is not None:
        def leg_time(route, a, b):
            return times[fleet.uavs.index(route.uav), node_of(a, rows), node_of(b, rows)]
    report = validate_plan(plan, rows, fleet, leg_time, check_flown=times is None)
    assert report.ok, report.problems
    assert report.flight_times_s == pytest.approx([route.flight_time_s for route in plan.routes], rel=1e-9)
    assert report.mission_time_s == pytest.approx(plan.mission_time_s, rel=1e-9)
    return report


@pytest.mark.parametrize("balancing", ["iterative", "none", "weighted_count", "weighted_mean"])
def test_setup_time_example(balancing):
    times = example_times()
    options = SolveOptions(balancing=balancing, time_limit_s=20)
    plan = plan_mission(EXAMPLE_ROWS, EXAMPLE_BASE, EXAMPLE_FLEET, options, times=times)
    checked(plan, EXAMPLE_ROWS, EXAMPLE_FLEET, times)
    assert plan.status == "optimal"
    assert plan.mission_time_s == pytest.approx(25 * MINUTE)
    assert [len(route.rows) for route in plan.routes] == [6, 2]
    assert [route.setup_delay_s for route in plan.routes] == [10 * MINUTE, 20 * MINUTE]


def test_setup_time_example_forced_to_three_uavs():
    times = example_times()
    plan = plan_mission(EXAMPLE_ROWS, EXAMPLE_BASE, EXAMPLE_FLEET, SolveOptions(uav_count=3, time_limit_s=20),
                        times=times)
    checked(plan, EXAMPLE_ROWS, EXAMPLE_FLEET, times)
    assert plan.uavs_used == 3
    assert plan.mission_time_s == pytest.approx(32.5 * MINUTE)


def test_field_test_with_one_uav():
    plan = plan_mission(FIELD_ROWS, FIELD_BASE, field_fleet(1), SolveOptions(time_limit_s=10))
    checked(plan, FIELD_ROWS, field_fleet(1))
    # back and forth from row 1: base → (0, 50), 9 rows, 8 steps of 100 m, (1600, 850) → base
    metres = hypot(200, 400) + 9 * 1600 + 8 * 100 + hypot(1800, 400)
    assert plan.status == "optimal"
    assert plan.mission_time_s == pytest.approx(8 * MINUTE + metres / 15.0, rel=1e-9)
    route = plan.routes[0]
    assert route.length_m == pytest.approx(metres) and route.flight_time_s <= 30 * MINUTE


def test_field_test_with_two_uavs():
    fleet = field_fleet(2)
    plan = plan_mission(FIELD_ROWS, FIELD_BASE, fleet, SolveOptions(time_limit_s=6))
    checked(plan, FIELD_ROWS, fleet)
    assert plan.status in ("optimal", "time limit")
    if plan.status == "optimal":
        assert plan.gap == pytest.approx(0.0, abs=1e-6)
    elif plan.gap is not None:
        assert plan.gap > 0
    # UAV 1 flying rows 1–7 back and forth and UAV 2 rows 8–9 is one feasible plan: 8 min + 14058.3 m / 15
    one_split = 8 * MINUTE + (hypot(200, 400) + 7 * 1600 + 6 * 100 + hypot(1800, 200)) / 15.0
    # the mean landing time bounds the mission from below: (9 rows of 1600 m + 8 + 16 min) / 2
    assert (9 * 1600 / 15.0 + 24 * MINUTE) / 2 <= plan.mission_time_s <= one_split + 1e-6
    assert sorted(len(route.rows) for route in plan.routes) == [2, 7]       # as in the paper's flight
    assert [route.setup_delay_s for route in plan.routes] == [8 * MINUTE, 16 * MINUTE]


def alone(route, rows, base, fleet) -> float:
    """The best landing time of ``route``'s UAV flying only ``route``'s rows (a one-UAV model)."""
    mine = [row for row in rows if row.row_id in {visit.row_id for visit in route.rows}]
    points = np.array([base] + [xy for row in mine for xy in (row.start, row.end)])
    distances = np.hypot(*(points[:, None, :] - points[None, :, :]).transpose(2, 0, 1))
    delay = fleet.setup_time_s * ceil(route.launch_order / fleet.operators)
    instance = RoutingInstance((distances / route.uav.speed_ms)[None], np.array([delay]),
                               np.array([route.uav.max_flight_s]))
    result = solve_paper_model(instance, "highs", 10.0, 0.0, lambda: False)
    assert result.status == "optimal"
    return result.objective_s


def test_iterative_balancing_leaves_no_route_longer_than_it_needs():
    rows, base, fleet = triangle(6), (-50.0, -50.0), Fleet.uniform(3, 10.0, 60 * MINUTE, 1, 30.0)
    plan = plan_mission(rows, base, fleet, SolveOptions(time_limit_s=20))
    checked(plan, rows, fleet)
    critical = max(plan.routes, key=lambda route: route.land_s)
    others = [route for route in plan.routes if route is not critical]
    assert others
    for route in others:
        assert route.land_s <= alone(route, rows, base, fleet) + 1e-6


def test_lowering_the_battery_launches_more_uavs():
    # Fig. 9b: the field with four UAVs and one operator; a short battery forces a third UAV
    fleets = {battery: Fleet.uniform(4, 15.0, battery * MINUTE, 1, 4 * MINUTE) for battery in (30.0, 10.0)}
    used = {}
    for battery, fleet in fleets.items():
        plan = plan_mission(FIELD_ROWS, FIELD_BASE, fleet, SolveOptions(time_limit_s=3))
        report = checked(plan, FIELD_ROWS, fleet)
        assert max(report.flight_times_s) <= battery * MINUTE
        used[battery] = plan.uavs_used
    # 9 rows of 106.7 s plus transits exceed 2 × 10 min of battery: at least 3 UAVs
    assert used[10.0] >= 3 > 9 * 1600 / 15.0 / (10 * MINUTE)
    assert used[10.0] > used[30.0]


@pytest.mark.parametrize("base", [(800.0, 450.0), (6000.0, -4000.0)], ids=["inside", "far"])
def test_base_inside_or_far_from_the_area(base):
    rows, fleet = rectangle(4, 1600.0, 100.0), Fleet.uniform(2, 15.0, 60 * MINUTE, 2, 2 * MINUTE)
    plan = plan_mission(rows, base, fleet, SolveOptions(time_limit_s=10))
    checked(plan, rows, fleet)
    assert all(route.waypoints[0].xy == base == route.waypoints[-1].xy for route in plan.routes)


def test_a_mixed_fleet_launches_in_table_order():
    rows = rectangle(4, 800.0, 100.0)
    fleet = Fleet((Uav("Fast", 20.0, 40 * MINUTE), Uav("Slow", 10.0, 40 * MINUTE)), 1, 2 * MINUTE)
    plan = plan_mission(rows, (-100.0, 0.0), fleet, SolveOptions(time_limit_s=10))
    checked(plan, rows, fleet)                  # flight times recomputed with each UAV's own speed
    assert plan.routes[0].uav.name == "Fast"


def test_progress_is_reported_in_order_and_ends_complete():
    recorder = RecordingProgress()
    plan = plan_mission(EXAMPLE_ROWS, EXAMPLE_BASE, EXAMPLE_FLEET, SolveOptions(time_limit_s=20), recorder,
                        times=example_times())
    assert plan.uavs_used == 2
    assert recorder.fractions == sorted(recorder.fractions)
    assert recorder.fractions[0] == 0.0 and recorder.fractions[-1] == 1.0


def test_the_log_shows_the_mission_s_plan_and_bound_and_never_a_sub_problem_s_as_the_mission_s():
    # round 1 fixes the mission time: its best plan only falls, its bound only rises and ends at the one
    # proven; the later rounds re-plan the other UAVs below it and say so (their figures are not the
    # mission's), and the critical UAV's own route, re-solved alone, says nothing
    recorder = RecordingProgress()
    plan = plan_mission(ragged(12, 3), (-200.0, -100.0), field_fleet(3), SolveOptions(time_limit_s=10),
                        recorder)
    messages = [message for _, message in recorder.seen if message]
    first, second = (messages.index(f"Solving the routing problem, round {n}") for n in (1, 2))
    shown = [tuple(map(float, re.fullmatch(r"Best plan ([\d.]+) min, proven bound ([\d.]+) min", message)
                       .groups())) for message in messages[first + 1:second]]
    assert shown and all(b <= a for (a, _), (b, _) in zip(shown, shown[1:]))
    assert all(b >= a for (_, a), (_, b) in zip(shown, shown[1:]))
    assert shown[-1][1] == pytest.approx(plan.lower_bound_s / 60, abs=0.005)
    later = [message for message in messages[second + 1:] if not message.startswith("Solving the routing")]
    assert later[-1] == "Building the plan"
    balancing = later[:-1]
    assert balancing and all(message.startswith("Balancing the other UAVs' routes") for message in balancing)


def test_a_row_longer_than_any_battery_is_named_with_both_figures():
    rows = (*rectangle(2, 1600.0, 100.0), Row(7, (0.0, 250.0), (9000.0, 250.0), 3))
    fleet = Fleet.uniform(2, 15.0, 10 * MINUTE, 1, 0.0)
    base = (-200.0, 0.0)
    with pytest.raises(InfeasibleMission) as caught:
        plan_mission(rows, base, fleet)
    need = (hypot(200.0, 250.0) + 9000.0 + hypot(9200.0, 250.0)) / 15.0 / MINUTE
    message = str(caught.value)
    assert caught.value.parameter == "MAX_FLIGHT_TIME"
    assert "Row 7" in message and f"{need:.1f} min" in message and "10.0 min" in message


def test_too_little_battery_in_total_says_how_many_uavs_are_needed():
    times = row_times([400.0] * 10)
    fleet = Fleet.uniform(2, 1.0, 900.0, 1, 0.0)
    with pytest.raises(InfeasibleMission) as caught:
        plan_mission(rectangle(10, 100.0, 10.0), (0.0, 0.0), fleet, times=times)
    # 10 rows × 400 s = 4000 s of flight, 900 s per battery: ceil(4000 / 900) = 5 UAVs
    assert caught.value.parameter == "MAX_UAVS"
    assert "at least 5 UAVs" in str(caught.value) and "MAX_UAVS is 2" in str(caught.value)


def packing(row_seconds):
    return rectangle(len(row_seconds), 100.0, 10.0), row_times(row_seconds)


def test_batteries_that_cannot_share_the_rows_are_proven_infeasible():
    # each row fits a battery and the total fits both, but 3 rows of 500 s do not pack into 2 × 900 s
    rows, times = packing([500.0, 500.0, 500.0])
    with pytest.raises(InfeasibleMission) as caught:
        plan_mission(rows, (0.0, 0.0), Fleet.uniform(2, 1.0, 900.0, 1, 0.0), times=times)
    assert caught.value.parameter == "MAX_FLIGHT_TIME"


def test_rows_that_pack_only_out_of_order_still_get_a_plan():
    # no split into consecutive blocks fits 900 s, but {500, 400} and {500, 400} does
    rows, times = packing([500.0, 500.0, 400.0, 400.0])
    fleet = Fleet.uniform(2, 1.0, 900.0, 2, 0.0)
    plan = plan_mission(rows, (0.0, 0.0), fleet, SolveOptions(time_limit_s=10), times=times)
    checked(plan, rows, fleet, times)
    assert plan.mission_time_s == pytest.approx(900.0)


def test_no_plan_within_the_time_limit_says_raise_time_limit(monkeypatch):
    def nothing_found(*args, **kwargs):
        return RoutingResult((), None, None, "no solution")

    monkeypatch.setattr(solve_module, "solve_paper_model", nothing_found)
    with pytest.raises(PlanningError) as caught:
        plan_mission(EXAMPLE_ROWS, EXAMPLE_BASE, EXAMPLE_FLEET,
                     SolveOptions(time_limit_s=7, formulation="paper"), times=example_times())
    assert caught.value.parameter == "TIME_LIMIT"
    assert "7 s" in str(caught.value) and "raise TIME_LIMIT" in str(caught.value)


@pytest.mark.parametrize(("rows", "count"), [(EXAMPLE_ROWS, 4), (EXAMPLE_ROWS[:2], 3), (EXAMPLE_ROWS, 0)])
def test_a_uav_count_beyond_the_uavs_or_the_rows_is_a_callers_error(rows, count):
    """uav_count is a Python-only option (no algorithm offers it): a plain ValueError, no parameter named."""
    with pytest.raises(ValueError, match=f"uav_count must be from 1 to {min(len(rows), EXAMPLE_FLEET.size)}"):
        plan_mission(rows, EXAMPLE_BASE, EXAMPLE_FLEET, SolveOptions(uav_count=count))


@pytest.mark.parametrize(("rows", "options", "parameter"), [
    ((), SolveOptions(), "INPUT"),
    (EXAMPLE_ROWS, SolveOptions(balancing="greedy"), "BALANCING"),
    (EXAMPLE_ROWS, SolveOptions(solver="gurobi"), "SOLVER"),
    (EXAMPLE_ROWS, SolveOptions(time_limit_s=0.0), "TIME_LIMIT"),
    (EXAMPLE_ROWS, SolveOptions(mip_gap=1.0), "MIP_GAP"),
])
def test_bad_requests_name_the_parameter(rows, options, parameter):
    with pytest.raises(PlanningError) as caught:
        plan_mission(rows, EXAMPLE_BASE, EXAMPLE_FLEET, options)
    assert caught.value.parameter == parameter


def child_cbc_processes() -> list[int]:
    """Children of this process whose command line names cbc (from /proc; psutil is not needed)."""
    found = []
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open(f"/proc/{entry}/stat") as stat, open(f"/proc/{entry}/cmdline", "rb") as cmdline:
                parent = int(stat.read().rsplit(")", 1)[1].split()[1])
                command = cmdline.read()
        except (OSError, ValueError, IndexError):
            continue
        if parent == os.getpid() and b"cbc" in command:
            found.append(int(entry))
    return found


class CancelLater:
    """A progress object cancelled from another thread after ``seconds``."""

    def __init__(self, seconds: float):
        self.event = threading.Event()
        self.timer = threading.Timer(seconds, self.event.set)

    def is_canceled(self) -> bool:
        return self.event.is_set()

    def report(self, fraction, message=""):
        pass


@pytest.mark.parametrize("solver", ["highs", "cbc"])
def test_cancel_from_another_thread_stops_the_solver(solver):
    # 30 rows and 6 UAVs: neither the set partitioning nor the MILP proves it in 0.5 s
    rows = tuple(Row(i + 1, (0.0, 100.0 * i), (1600.0 - 90.0 * (i % 4), 100.0 * i), i + 1) for i in range(30))
    fleet = Fleet.uniform(6, 15.0, 30 * MINUTE, 2, 5 * MINUTE)
    progress = CancelLater(0.5)
    progress.timer.start()
    started = time.monotonic()
    with pytest.raises(SolveCancelled):
        plan_mission(rows, (-200.0, 800.0), fleet, SolveOptions(solver=solver, time_limit_s=120), progress)
    assert time.monotonic() - started < 5           # cancelled at 0.5 s, limit 120 s: stopped within seconds
    assert child_cbc_processes() == []


def test_a_cancel_before_the_start_solves_nothing():
    progress = CancelLater(0.0)
    progress.event.set()
    with pytest.raises(SolveCancelled):
        plan_mission(EXAMPLE_ROWS, EXAMPLE_BASE, EXAMPLE_FLEET, progress=progress, times=example_times())
