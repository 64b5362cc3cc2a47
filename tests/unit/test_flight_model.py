"""The flight model of issue 15 without QGIS: Dubins paths (eq. 19), multirotor stop-to-stop legs (eq. 22),
the leg times of the routing graph, the planner with fixed-wing and multirotor models, the flown-line check
and the model's input checks.

Expected values are derived here by hand: tangent constructions of the Dubins words, the kinematics of a
stop-to-stop segment written out, circumradii of the drawn vertices, lengths summed from the line.
"""
from dataclasses import replace
from itertools import pairwise
from math import atan2, cos, hypot, isclose, pi, sin, sqrt, tan

import numpy as np
import pytest
from helpers import rectangle
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from uavcoverage.plugin.core.errors import InfeasibleMission, PlanningError
from uavcoverage.plugin.core.flight.dubins import Piece, dubins_lengths, dubins_pieces, trace
from uavcoverage.plugin.core.flight.legs import flight_times, stop_to_stop_time, time_into_segment
from uavcoverage.plugin.core.flight.vehicle import (
    PAPER_MODEL,
    FlightModel,
    default_lead_in,
    turn_radius_from_bank,
)
from uavcoverage.plugin.core.geometry.rows import Row
from uavcoverage.plugin.core.mission.fleet import Fleet, Uav
from uavcoverage.plugin.core.mission.flown_check import check_flown_route
from uavcoverage.plugin.core.mission.plan import (
    APPROACH,
    BASE,
    CLIMB,
    LEAD_IN,
    LEAD_OUT,
    ROW_END,
    ROW_START,
    FlownPath,
)
from uavcoverage.plugin.core.mission.validate import validate_plan
from uavcoverage.plugin.core.planner import SolveOptions, plan_mission
from uavcoverage.plugin.core.routing.graph import EuclideanTransit, node_points, travel_times

TWO_PI = 2 * pi
G = 9.80665


def wrap(angle: float) -> float:
    """``angle`` in [−π, π)."""
    return (angle + pi) % TWO_PI - pi


# --- 1. Dubins paths (eq. 19) -------------------------------------------------------------------------------

def csc_lengths(p0, h0, p1, h1, r) -> dict[str, float]:
    """The four turn-straight-turn paths built by hand from the tangent lines of the turning circles."""
    out = {}
    for word, s0, s1 in (("LSL", 1, 1), ("RSR", -1, -1), ("LSR", 1, -1), ("RSL", -1, 1)):
        # Centre of the circle turned on, on the left (s = +1) or right (s = −1) of the heading.
        c0 = (p0[0] - s0 * r * sin(h0), p0[1] + s0 * r * cos(h0))
        c1 = (p1[0] - s1 * r * sin(h1), p1[1] + s1 * r * cos(h1))
        dx, dy = c1[0] - c0[0], c1[1] - c0[1]
        between = hypot(dx, dy)
        phi = atan2(dy, dx)
        if s0 == s1:                                    # outer tangent: parallel to the centre line
            straight, heading = between, phi
        else:                                           # inner tangent: c1 − c0 = p·u + 2r·(side of u)
            if between < 2 * r:
                continue
            straight = sqrt(between ** 2 - 4 * r * r)
            heading = phi + s0 * atan2(2 * r, straight)
        first, last = no_loop((s0 * (heading - h0)) % TWO_PI), no_loop((s1 * (h1 - heading)) % TWO_PI)
        # Keep the candidate only if flying it by hand lands on the goal (rounding can break a tangent
        # that only just exists, e.g. circles exactly 2r apart).
        x, y, h = fly_arc(p0[0], p0[1], h0, s0, first, r)
        x, y = x + straight * cos(h), y + straight * sin(h)
        x, y, h = fly_arc(x, y, h, s1, last, r)
        if hypot(x - p1[0], y - p1[1]) <= 1e-10 and abs(wrap(h - h1)) <= 1e-12:
            out[word] = r * (first + last) + straight
    return out


def no_loop(sweep):
    """A sweep within rounding of a full turn is no turn (−1e-15 taken mod 2π)."""
    return 0.0 if sweep > TWO_PI - 1e-12 else sweep


def fly_arc(x, y, h, side, sweep, r):
    """The pose after turning ``sweep`` radians to the left (side +1) or right (−1) on radius r."""
    cx, cy = x - side * r * sin(h), y + side * r * cos(h)
    h += side * sweep
    return cx + side * r * sin(h), cy - side * r * cos(h), h


coordinate = st.floats(-800, 800, allow_nan=False)
heading = st.floats(0, TWO_PI, allow_nan=False, exclude_max=True)
radius = st.floats(1, 250, allow_nan=False)


@settings(max_examples=200, deadline=None)
@given(coordinate, coordinate, heading, coordinate, coordinate, heading, radius)
def test_dubins_pieces_fly_to_the_goal_and_are_never_longer_than_hand_built_paths(x0, y0, h0, x1, y1, h1, r):
    assume(hypot(x1 - x0, y1 - y0) == 0 or hypot(x1 - x0, y1 - y0) > 1e-3)   # not a micrometre apart
    pieces = dubins_pieces((x0, y0), h0, (x1, y1), h1, r)
    assert len(pieces) <= 3
    points, end_heading = trace((x0, y0), h0, pieces, r)
    end = points[-1] if points else (x0, y0)                # no piece: the goal is the start pose
    assert hypot(end[0] - x1, end[1] - y1) <= 1e-6
    assert abs(wrap(end_heading - h1)) <= 1e-9
    total = sum(piece.length for piece in pieces)
    length = float(dubins_lengths(np.array([x0, y0]), h0, np.array([x1, y1]), h1, r))
    assert isclose(length, total, rel_tol=1e-12, abs_tol=1e-9)
    # (a few 1e-9 m of rounding in the closed forms when the poses are a micrometre apart)
    assert length >= hypot(x1 - x0, y1 - y0) - 1e-7
    if (x0, y0) == (x1, y1):
        return                          # one point: a loop, or nothing when the headings agree exactly
    by_hand = csc_lengths((x0, y0), h0, (x1, y1), h1, r)
    assert by_hand, "LSL and RSR always exist"
    assert length <= min(by_hand.values()) * (1 + 1e-9) + 1e-7
    if hypot(x1 - x0, y1 - y0) > 4 * r:                 # far apart, no CCC word is optimal: the best CSC
        assert isclose(length, min(by_hand.values()), rel_tol=1e-9, abs_tol=1e-7)


def test_hand_built_csc_paths_really_reach_the_goal():
    """The construction above is a feasible path: the pieces it implies, traced, land on the goal."""
    rng = np.random.default_rng(3)
    for _ in range(20):
        p0, p1 = rng.uniform(-500, 500, 2), rng.uniform(-500, 500, 2)
        h0, h1, r = rng.uniform(0, TWO_PI), rng.uniform(0, TWO_PI), rng.uniform(10, 100)
        for s0, s1 in ((1, 1), (-1, -1)):
            c0 = (p0[0] - s0 * r * sin(h0), p0[1] + s0 * r * cos(h0))
            c1 = (p1[0] - s1 * r * sin(h1), p1[1] + s1 * r * cos(h1))
            phi = atan2(c1[1] - c0[1], c1[0] - c0[0])
            pieces = (Piece(s0, r * ((s0 * (phi - h0)) % TWO_PI)),
                      Piece(0, hypot(c1[0] - c0[0], c1[1] - c0[1])),
                      Piece(s1, r * ((s1 * (h1 - phi)) % TWO_PI)))
            points, end = trace(p0, h0, [p for p in pieces if p.length > 0], r)
            assert hypot(points[-1][0] - p1[0], points[-1][1] - p1[1]) < 1e-6
            assert abs(wrap(end - h1)) < 1e-9


def test_dubins_known_cases():
    # Aligned poses: straight ahead.
    assert isclose(float(dubins_lengths(np.array([0.0, 0.0]), 0.3, np.array([100 * cos(0.3), 100 * sin(0.3)]),
                                        0.3, 50.0)), 100.0, rel_tol=1e-12)
    # U-turn between parallel opposite poses 2r apart: a half circle, π·r.
    for r in (10.0, 57.5, 200.0):
        for side in (1, -1):
            length = float(dubins_lengths(np.array([0.0, 0.0]), 0.0, np.array([0.0, side * 2 * r]), pi, r))
            assert isclose(length, pi * r, rel_tol=1e-12)
        pieces = dubins_pieces((0.0, 0.0), 0.0, (0.0, 2 * r), pi, r)
        assert [p.turn for p in pieces] == [1]
    # Radius 0: the straight distance whatever the headings.
    assert float(dubins_lengths(np.array([1.0, 2.0]), 0.0, np.array([4.0, 6.0]), 2.0, 0.0)) == 5.0
    assert [(p.turn, p.length) for p in dubins_pieces((1.0, 2.0), 0.0, (4.0, 6.0), 2.0, 0.0)] == [(0, 5.0)]


def test_dubins_lengths_vectorised_equals_element_wise():
    rng = np.random.default_rng(11)
    starts, ends = rng.uniform(-400, 400, (3, 5, 2)), rng.uniform(-400, 400, (3, 5, 2))
    h0, h1 = rng.uniform(0, TWO_PI, (3, 5)), rng.uniform(0, TWO_PI, (3, 5))
    together = dubins_lengths(starts, h0, ends, h1, 80.0)
    assert together.shape == (3, 5)
    for i in range(3):
        for j in range(5):
            alone = float(dubins_lengths(starts[i, j][None], h0[i, j:j + 1], ends[i, j][None], h1[i, j:j + 1],
                                         80.0)[0])
            assert isclose(together[i, j], alone, rel_tol=1e-12)
            assert isclose(alone, sum(p.length for p in dubins_pieces(starts[i, j], h0[i, j], ends[i, j],
                                                                      h1[i, j], 80.0)), rel_tol=1e-12)


# --- 2. The paper's model gives the paper's times ----------------------------------------------------------

@settings(max_examples=40, deadline=None)
@given(st.integers(1, 6), st.integers(0, 10_000), st.floats(3, 30), st.floats(3, 30))
def test_paper_model_gives_todays_times_bit_for_bit(count, seed, v1, v2):
    rng = np.random.default_rng(seed)
    rows = tuple(Row(i + 1, tuple(rng.uniform(-500, 500, 2)), tuple(rng.uniform(-500, 500, 2)), i + 1)
                 for i in range(count))
    base = tuple(rng.uniform(-800, 800, 2))
    fleet = Fleet((Uav("a", v1, 900.0), Uav("b", v2, 1200.0), Uav("c", v1, 600.0, PAPER_MODEL)), 1, 30.0)
    assert np.array_equal(flight_times(base, rows, fleet), travel_times(node_points(base, rows), fleet,
                                                                        EuclideanTransit()))


# --- 3. Multirotor stop-to-stop (eq. 22) -------------------------------------------------------------------

def test_stop_to_stop_long_and_short_segments():
    v, a = 10.0, 2.5                                    # v²/a = 40 m: 20 m up to speed, 20 m to brake
    assert isclose(float(stop_to_stop_time(100.0, v, a)), 4 + 60 / 10 + 4, rel_tol=1e-12)   # 14 s
    assert isclose(float(stop_to_stop_time(10.0, v, a)), 2 * sqrt(2 * 5 / a), rel_tol=1e-12)  # 2·√(2·(D/2)/a)
    assert isclose(float(stop_to_stop_time(40.0, v, a)), 8.0, rel_tol=1e-12)                # both forms meet
    assert float(stop_to_stop_time(100.0, v, None)) == 10.0
    got = stop_to_stop_time(np.array([100.0, 10.0]), v, a)
    assert np.allclose(got, [14.0, 2 * sqrt(4.0)])


def test_time_into_a_segment_follows_accelerate_cruise_brake():
    v, a = 10.0, 2.5
    assert isclose(time_into_segment(10.0, 100.0, v, a), sqrt(2 * 10 / a))         # accelerating
    assert isclose(time_into_segment(20.0, 100.0, v, a), 4.0)                      # at speed
    assert isclose(time_into_segment(50.0, 100.0, v, a), 4 + 30 / 10)              # cruising
    assert isclose(time_into_segment(90.0, 100.0, v, a), 14 - sqrt(2 * 10 / a))    # braking
    # Short segment (30 m < 40 m): peaks at √(a·L) = √75 m/s half way.
    assert isclose(time_into_segment(15.0, 30.0, v, a), sqrt(2 * 15 / a))
    # Braking, 5 m left: the whole segment 2·√(L/a) less the √(2·5/a) it still takes to stop.
    assert isclose(time_into_segment(25.0, 30.0, v, a), 2 * sqrt(30 / a) - sqrt(2 * 5 / a))
    for length in (5.0, 30.0, 40.0, 100.0, 1234.5):
        assert isclose(time_into_segment(length, length, v, a), float(stop_to_stop_time(length, v, a)),
                       rel_tol=1e-12)


@settings(max_examples=100, deadline=None)
@given(st.floats(0.1, 2000), st.floats(0, 1), st.floats(0, 1), st.floats(1, 25), st.floats(0.5, 6))
def test_times_grow_with_distance(length, f1, f2, v, a):
    lo, hi = sorted((f1, f2))
    assert time_into_segment(lo * length, length, v, a) <= time_into_segment(hi * length, length, v, a) + 1e-9
    assert float(stop_to_stop_time(lo * length, v, a)) <= float(stop_to_stop_time(hi * length, v, a)) + 1e-9


# --- 4. Leg times with a turn radius -----------------------------------------------------------------------

def two_rows(spacing):
    return (Row(1, (0.0, 0.0), (1000.0, 0.0), 1), Row(2, (0.0, spacing), (1000.0, spacing), 2))


def test_a_u_turn_tighter_than_the_radius_costs_more_than_the_gap():
    v, r, lead = 15.0, 100.0, 30.0
    fleet = Fleet((Uav("fw", v, 3600.0, FlightModel(turn_radius_m=r, lead_in_m=lead)),), 1, 0.0)
    times = flight_times((-300.0, -300.0), two_rows(50.0), fleet)[0]
    # Node 2 = row 1's end, left heading +x from 30 m past it; node 4 = row 2's end, entered heading −x
    # 30 m before it.
    u_turn = times[2, 4]
    assert u_turn > 50.0 / v
    exit_xy, entry_xy = np.array([1000.0 + lead, 0.0]), np.array([1000.0 + lead, 50.0])
    dubins = float(dubins_lengths(exit_xy, 0.0, entry_xy, pi, r))
    assert dubins > 2 * r                      # no half circle fits 50 m: the path must swing out
    assert isclose(u_turn, lead / v + dubins / v + lead / v, rel_tol=1e-12)
    # Entering row 2 at its start instead (heading +x, at x = −30) is another leg altogether.
    onward = float(dubins_lengths(np.array([1000.0 + lead, 0.0]), 0.0, np.array([-lead, 50.0]), 0.0, r))
    assert isclose(times[2, 3], (2 * lead + onward) / v, rel_tol=1e-12)
    # The pass along a row is the row at speed; no lead terms.
    assert isclose(times[1, 2], 1000.0 / v) and isclose(times[2, 1], 1000.0 / v)


def test_rows_two_radii_apart_turn_on_a_half_circle():
    v, r, lead = 12.0, 100.0, 40.0
    fleet = Fleet((Uav("fw", v, 3600.0, FlightModel(turn_radius_m=r, lead_in_m=lead)),), 1, 0.0)
    times = flight_times((-300.0, -300.0), two_rows(2 * r), fleet)[0]
    assert isclose(times[2, 4], (lead + pi * r + lead) / v, rel_tol=1e-12)
    assert isclose(times[3, 1], (lead + pi * r + lead) / v, rel_tol=1e-12)   # row 2 back, row 1 forward


# --- 5. and 7. A fixed-wing plan --------------------------------------------------------------------------

FW_MODEL = FlightModel(turn_radius_m=115.0, lead_in_m=40.0, climb_rate_ms=3.0, descent_rate_ms=2.0,
                       altitude_m=120.0)
FW_ROWS = rectangle(8, 1200.0, 105.0)
FW_BASE = (-300.0, -200.0)
FW_SPEED = 15.0
FW_BATTERY = 900.0
FW_FLEET = Fleet.uniform(3, FW_SPEED, FW_BATTERY, 1, 60.0, FW_MODEL, reserve_fraction=0.2)


@pytest.fixture(scope="module")
def fixed_wing_plan():
    return plan_mission(FW_ROWS, FW_BASE, FW_FLEET, SolveOptions(time_limit_s=15.0))


def circumradii(points):
    flat = [(p[0], p[1]) for p in points]
    distinct = [p for p, q in zip(flat, [None, *flat]) if q is None or hypot(p[0] - q[0], p[1] - q[1]) > 1e-6]
    radii = []
    for a, b, c in zip(distinct, distinct[1:], distinct[2:]):
        ab, bc, ca = hypot(b[0] - a[0], b[1] - a[1]), hypot(c[0] - b[0], c[1] - b[1]), hypot(a[0] - c[0],
                                                                                             a[1] - c[1])
        area2 = abs((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]))
        if area2 <= 1e-9 * max(ab, bc, ca) ** 2:       # collinear: no turn
            continue
        radii.append(ab * bc * ca / (2 * area2))       # R = abc / (4·area)
    return radii


def planar_length(points):
    return sum(hypot(b[0] - a[0], b[1] - a[1]) for a, b in pairwise(points))


def test_fixed_wing_plan_never_turns_tighter_than_its_radius(fixed_wing_plan):
    for route in fixed_wing_plan.routes:
        radii = circumradii(route.flown.points)
        assert radii, "a fixed-wing route turns somewhere"
        assert min(radii) >= 115.0 * (1 - 1e-6)


def test_fixed_wing_flight_time_is_its_line_at_speed(fixed_wing_plan):
    for route in fixed_wing_plan.routes:
        length = planar_length(route.flown.points)
        assert isclose(route.flight_time_s, length / FW_SPEED, rel_tol=1e-4)
        assert route.flight_time_s >= length / FW_SPEED * (1 - 1e-12)    # chords never exceed the arcs
        assert isclose(route.length_m, length, rel_tol=1e-4)


def test_fixed_wing_climbs_from_the_ground_and_lands_on_it(fixed_wing_plan):
    for route in fixed_wing_plan.routes:
        points = route.flown.points
        assert points[0] == (FW_BASE[0], FW_BASE[1], 0.0)
        assert points[-1] == (FW_BASE[0], FW_BASE[1], 0.0)
        assert max(p[2] for p in points) == 120.0
        assert points[1][2] == 120.0
        # The climb is straight: v·H / w_c = 15·120/3 = 600 m of ground.
        assert isclose(hypot(points[1][0] - FW_BASE[0], points[1][1] - FW_BASE[1]), 600.0, rel_tol=1e-12)
        # The approach: v·H / w_d = 15·120/2 = 900 m.
        assert isclose(hypot(points[-2][0] - FW_BASE[0], points[-2][1] - FW_BASE[1]), 900.0, rel_tol=1e-12)
        assert all(p[2] == 120.0 for p in points[1:-1])


def test_fixed_wing_marks_follow_the_mission_order(fixed_wing_plan):
    for route in fixed_wing_plan.routes:
        kinds = [mark.kind for mark in route.flown.marks]
        rows = len(route.rows)
        assert kinds == [BASE, CLIMB] + [LEAD_IN, ROW_START, ROW_END, LEAD_OUT] * rows + [APPROACH, BASE]
        ids = [mark.row_id for mark in route.flown.marks[2:-2]]
        assert ids == [visit.row_id for visit in route.rows for _ in range(4)]
        etas = [mark.eta_s for mark in route.flown.marks]
        assert etas == sorted(etas)
        assert isclose(etas[1] - etas[0], 600.0 / FW_SPEED)
        assert isclose(etas[-1] - etas[-2], 900.0 / FW_SPEED)


def test_fixed_wing_plan_does_not_turn_into_the_next_row_every_time(fixed_wing_plan):
    # 2R = 230 m > 105 m: a neighbour row is a long loop away; the plan skips rows at least somewhere.
    steps = [abs(b.row_id - a.row_id) for route in fixed_wing_plan.routes for a, b in pairwise(route.rows)]
    assert steps
    assert any(step > 1 for step in steps)
    flown = sorted(visit.row_id for route in fixed_wing_plan.routes for visit in route.rows)
    assert flown == list(range(1, 9))


def test_fixed_wing_plan_keeps_the_battery_reserve(fixed_wing_plan):
    # One UAV alone cannot: the rows (8·1200/15 = 640 s), climb (40 s) and approach (60 s) already
    # exceed 0.8·900 = 720 s.
    assert 8 * 1200 / FW_SPEED + 600 / FW_SPEED + 900 / FW_SPEED > 0.8 * FW_BATTERY
    assert fixed_wing_plan.uavs_used >= 2
    for route in fixed_wing_plan.routes:
        assert route.flight_time_s <= 0.8 * FW_BATTERY * (1 + 1e-9)


def test_the_reserve_is_never_planned():
    # One UAV of 1200 s flies everything in one tour longer than 0.8·1200 s: with 20 % kept it cannot.
    alone = Fleet.uniform(1, FW_SPEED, 1200.0, 1, 60.0, FW_MODEL)
    plan = plan_mission(FW_ROWS, FW_BASE, alone, SolveOptions(time_limit_s=10.0))
    assert 0.8 * 1200.0 < plan.routes[0].flight_time_s <= 1200.0
    with pytest.raises(InfeasibleMission):
        plan_mission(FW_ROWS, FW_BASE, replace(alone, uavs=(replace(alone.uavs[0], reserve_fraction=0.2),)),
                     SolveOptions(time_limit_s=10.0))


def fw_leg_time():
    """Leg times between the plan's waypoints from the flight model's matrix (the planner's own times)."""
    times = flight_times(FW_BASE, FW_ROWS, FW_FLEET)
    points = node_points(FW_BASE, FW_ROWS)

    def node(waypoint):
        if waypoint.kind == BASE:
            return 0
        position = waypoint.row_id
        return 2 * position - 1 if waypoint.xy == tuple(points[2 * position - 1]) else 2 * position

    def leg_time(route, a, b):
        return float(times[route.launch_order - 1, node(a), node(b)])

    return leg_time


def with_points(plan, index, points):
    routes = list(plan.routes)
    routes[index] = replace(routes[index], flown=FlownPath(tuple(points), routes[index].flown.marks))
    return replace(plan, routes=tuple(routes))


def test_the_validator_accepts_the_fixed_wing_plan(fixed_wing_plan):
    report = validate_plan(fixed_wing_plan, FW_ROWS, FW_FLEET, fw_leg_time())
    assert report.ok, report.problems


def test_the_validator_catches_a_tighter_turn(fixed_wing_plan):
    points = list(fixed_wing_plan.routes[0].flown.points)
    # A vertex on an arc (its neighbours on the same 115 m circle); push it 3 m outwards, off the chord.
    for i in range(1, len(points) - 1):
        radii = circumradii(points[i - 1:i + 2])
        if radii and isclose(radii[0], 115.0, rel_tol=1e-6):
            break
    else:
        pytest.fail("no arc vertex")
    a, b, c = points[i - 1], points[i], points[i + 1]
    mid = ((a[0] + c[0]) / 2, (a[1] + c[1]) / 2)
    out = hypot(b[0] - mid[0], b[1] - mid[1])
    scale = (out + 3.0) / out
    points[i] = (mid[0] + (b[0] - mid[0]) * scale, mid[1] + (b[1] - mid[1]) * scale, b[2])
    assert min(circumradii(points[i - 1:i + 2])) < 115.0
    report = validate_plan(with_points(fixed_wing_plan, 0, points), FW_ROWS, FW_FLEET, fw_leg_time())
    assert any("UAV 1 turns on a radius of" in p and "tighter than its 115.0 m" in p
               for p in report.problems), report.problems


def test_the_validator_catches_a_bent_row(fixed_wing_plan):
    route = fixed_wing_plan.routes[0]
    points = list(route.flown.points)
    start = next(m for m in route.flown.marks if m.kind == ROW_START)
    i = next(j for j, p in enumerate(points) if hypot(p[0] - start.xy[0], p[1] - start.xy[1]) < 1e-6)
    a, b = points[i], points[i + 1]
    kink = ((a[0] + b[0]) / 2, (a[1] + b[1]) / 2 + 0.5, a[2])
    points.insert(i + 1, kink)
    report = validate_plan(with_points(fixed_wing_plan, 0, points), FW_ROWS, FW_FLEET, fw_leg_time())
    assert any(f"row {start.row_id} is not flown straight" in p for p in report.problems), report.problems


def test_the_validator_catches_a_flight_time_one_percent_off(fixed_wing_plan):
    routes = list(fixed_wing_plan.routes)
    routes[0] = replace(routes[0], flight_time_s=routes[0].flight_time_s * 1.01)
    report = validate_plan(replace(fixed_wing_plan, routes=tuple(routes)), FW_ROWS, FW_FLEET, fw_leg_time())
    assert any(p.startswith("UAV 1: flight time is") and "its line takes" in p for p in report.problems), \
        report.problems


# --- 6. A multirotor plan ----------------------------------------------------------------------------------

MR_MODEL = FlightModel("multirotor", lead_in_m=20.0, climb_rate_ms=2.5, descent_rate_ms=1.5,
                       acceleration_ms2=2.5, altitude_m=100.0)


def straight_runs(points):
    """Horizontal runs between corners (direction changes) and vertical moves."""
    runs, current, direction = [], 0.0, None
    for a, b in pairwise(points):
        step = hypot(b[0] - a[0], b[1] - a[1])
        if step < 1e-9:
            if current:
                runs.append(current)
            current, direction = 0.0, None
            continue
        unit = ((b[0] - a[0]) / step, (b[1] - a[1]) / step)
        if direction is not None and abs(unit[0] * direction[1] - unit[1] * direction[0]) > 1e-9:
            runs.append(current)
            current = 0.0
        current += step
        direction = unit
    if current:
        runs.append(current)
    return runs


def test_multirotor_flight_time_is_its_straight_runs_stop_to_stop_plus_climb_and_descent():
    v, a = 10.0, 2.5
    rows = rectangle(4, 400.0, 50.0)
    base = (-150.0, -120.0)
    fleet = Fleet.uniform(2, v, 1800.0, 1, 30.0, MR_MODEL)
    plan = plan_mission(rows, base, fleet, SolveOptions(time_limit_s=10.0))
    for route in plan.routes:
        points = route.flown.points
        assert points[0] == (base[0], base[1], 0.0) and points[1] == (base[0], base[1], 100.0)
        assert points[-1] == (base[0], base[1], 0.0) and points[-2][2] == 100.0
        runs = straight_runs(points)
        # Each row with its 20 m lead-in and lead-out is one run of 440 m.
        assert sum(isclose(run, 440.0) for run in runs) == len(route.rows)
        seconds = sum(run / v + v / a if run >= v * v / a else 2 * sqrt(run / a) for run in runs)
        seconds += 100 / 2.5 + 100 / 1.5
        assert isclose(route.flight_time_s, seconds, rel_tol=1e-9)
        kinds = [m.kind for m in route.flown.marks]
        assert kinds == [BASE] + [LEAD_IN, ROW_START, ROW_END, LEAD_OUT] * len(route.rows) + [BASE]


# --- 8. The model's inputs ---------------------------------------------------------------------------------

@pytest.mark.parametrize("arguments, parameter", [
    ({"turn_radius_m": -1.0}, "TURN_RADIUS"),
    ({"vehicle_type": "helicopter"}, "VEHICLE_TYPE"),
    ({"climb_rate_ms": 0.0}, "CLIMB_RATE"),
    ({"descent_rate_ms": -2.0}, "DESCENT_RATE"),
    ({"lead_in_m": float("nan")}, "LEAD_IN"),
    ({"vehicle_type": "multirotor", "acceleration_ms2": 0.0}, "ACCELERATION"),
])
def test_bad_flight_models_name_the_parameter(arguments, parameter):
    with pytest.raises(PlanningError) as caught:
        FlightModel(**arguments)
    assert caught.value.parameter == parameter
    assert parameter in str(caught.value)


def test_turn_radius_from_bank_and_default_lead_ins():
    assert isclose(turn_radius_from_bank(15.0, 30.0), 15.0 ** 2 / (G * tan(pi / 6)), rel_tol=1e-12)
    assert isclose(turn_radius_from_bank(20.0, 45.0), 400.0 / G, rel_tol=1e-12)
    with pytest.raises(PlanningError) as caught:
        turn_radius_from_bank(15.0, 90.0)
    assert caught.value.parameter == "MAX_BANK"
    assert default_lead_in("fixed_wing", 5.0, None) == 30.0          # 3 s = 15 m < 30 m
    assert default_lead_in("fixed_wing", 15.0, None) == 45.0         # 3 s = 45 m
    assert isclose(default_lead_in("multirotor", 10.0, 2.5), 100 / 5.0)
    assert default_lead_in("multirotor", 10.0, None) == 0.0


def test_a_base_on_a_rows_line_keeps_the_multirotors_stops():
    """A row whose line runs through the base: the ways out and home run straight along it, yet the
    multirotor stops at the lead-in start and the lead-out end, as its plan times it; the independent check
    counts those stops (it used to merge the runs and find the plan 4 s too long: an internal error)."""
    rows = rectangle(1, 600.0, 40.0)
    model = FlightModel(vehicle_type="multirotor", lead_in_m=20.0, climb_rate_ms=2.5, descent_rate_ms=1.5,
                        acceleration_ms2=2.5, altitude_m=60.0)
    fleet = Fleet.uniform(1, 10.0, 30 * 60.0, 1, 60.0, flight=model)
    base = (1000.0, rows[0].start[1])                        # on the row's line, beyond its end
    plan = plan_mission(rows, base, fleet, SolveOptions(time_limit_s=5))   # its own check passes
    route = plan.routes[0]
    said: list[str] = []
    check_flown_route(route, said.append)
    assert said == []
    assert all(abs(y - base[1]) < 1e-9 for _, y, _ in route.flown.points), "the whole flight on one line"
    # out, lead-in + row + lead-out, home: three stop-to-stop runs, each v/a longer than at cruise
    length = route.length_m
    assert route.flight_time_s == pytest.approx(length / 10.0 + 3 * 10.0 / 2.5 + 60 / 2.5 + 60 / 1.5)
