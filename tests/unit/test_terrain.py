"""Terrain in the core (issue 18, eqs. 40–45): the DEM grid, the heights flown over a row, the climbs the
flight model counts, the lay-out for the least height above the ground, the clearance check, and the
altitudes above sea level in the export records — each checked against a recomputation from its rule."""
import json
import math
import xml.etree.ElementTree as ET  # nosec B405  # parses KML this test wrote
from dataclasses import replace

import numpy as np
import pytest
from pymavlink import mavwp
from uavcoverage.plugin.core.errors import PlanningError
from uavcoverage.plugin.core.export import ExportMission, ExportRoute, ExportWaypoint, write_kml
from uavcoverage.plugin.core.export.mavlink import write_mavlink_waypoints
from uavcoverage.plugin.core.export.qgc_plan import write_qgc_plan
from uavcoverage.plugin.core.flight.legs import LegModel, stop_to_stop_time
from uavcoverage.plugin.core.flight.vehicle import MULTIROTOR, FlightModel
from uavcoverage.plugin.core.geometry.rows import Decomposition, Row
from uavcoverage.plugin.core.mission.fleet import Fleet, Uav
from uavcoverage.plugin.core.planner import SolveOptions, plan_mission
from uavcoverage.plugin.core.terrain.clearance import check_clearance
from uavcoverage.plugin.core.terrain.dem import GridDem, Terrain
from uavcoverage.plugin.core.terrain.layout import lay_out_over_terrain
from uavcoverage.plugin.core.terrain.modes import FLAT, FOLLOW, ROW
from uavcoverage.plugin.core.terrain.profile import climb_envelope, row_heights

KML = "{http://www.opengis.net/kml/2.2}"


# --- the grid -------------------------------------------------------------------------------------------

def test_the_grid_is_exact_on_a_plane_and_unknown_off_it_or_next_to_no_data():
    xs, ys = np.meshgrid(np.arange(10) * 5.0 + 2.5, 100.0 - (np.arange(8) * 5.0 + 2.5))
    values = 3.0 + 0.2 * xs - 0.1 * ys
    dem = GridDem(values, 0.0, 100.0, 5.0, 5.0)
    x, y = np.array([3.0, 17.3, 44.9, 12.5]), np.array([97.0, 80.1, 63.0, 75.0])
    assert dem(x, y) == pytest.approx(3.0 + 0.2 * x - 0.1 * y)
    # within half a cell of the edge: the edge cells' value (y 61 is beyond the last centre, 62.5)
    assert dem(np.array([44.9]), np.array([61.0])) == pytest.approx(3.0 + 0.2 * 44.9 - 0.1 * 62.5)
    assert np.isnan(dem(np.array([-1.0, 51.0]), np.array([90.0, 90.0]))).all()
    holed = values.copy()
    holed[2, 3] = np.nan
    assert np.isnan(GridDem(holed, 0.0, 100.0, 5.0, 5.0)(np.array([18.0]), np.array([88.0])))[0]


# --- eqs. 40, 42: the heights over a row -------------------------------------------------------------------

def test_the_climb_envelope_is_the_lowest_profile_above_the_ground_within_the_slope():
    rng = np.random.default_rng(4)
    s = np.cumsum(rng.uniform(5, 20, 60))
    z = 60 + np.cumsum(rng.normal(0, 4, 60))
    out = climb_envelope(s, z, 0.13)
    brute = np.array([max(z[j] - 0.13 * abs(s[i] - s[j]) for j in range(len(s))) for i in range(len(s))])
    assert out == pytest.approx(brute)
    assert (out >= z - 1e-12).all()
    assert (np.abs(np.diff(out)) / np.diff(s) <= 0.13 + 1e-9).all()


def test_a_row_is_flown_altitude_above_its_profile():
    row = Row(1, (0.0, 0.0), (100.0, 0.0), 1, profile=((0.0, 5.0), (50.0, 12.0), (100.0, -3.0)))
    s, z = row_heights(row, 80.0)
    assert s.tolist() == [0.0, 50.0, 100.0] and z.tolist() == [85.0, 92.0, 77.0]
    flat = row_heights(replace(row, profile=()), 80.0)
    assert flat[1].tolist() == [80.0, 80.0]


# --- eqs. 41, 43: what heights cost ------------------------------------------------------------------------

def test_a_multirotor_row_takes_its_climbs_and_descents_at_its_rates_each_way():
    profile = tuple((s, g) for s, g in zip(np.linspace(0, 300, 16), [0, 0, 3, 9, 18, 25, 25, 25, 20, 12,
                                                                   6, 2, 0, 0, 0, 0]))
    row = Row(1, (0.0, 0.0), (300.0, 0.0), 1, profile=profile)
    model = FlightModel(vehicle_type=MULTIROTOR, lead_in_m=5.0, climb_rate_ms=2.5, descent_rate_ms=1.5,
                        acceleration_ms2=2.5, altitude_m=60.0)
    legs = LegModel((-100.0, 0.0), [row], Uav("M", 10.0, 1800.0, model))
    times = legs.times()
    base_pass = float(stop_to_stop_time(310.0, 10.0, 2.5)) - 2 * legs.lead_time()[0]
    ground = np.array([g for _, g in profile])
    rise, run = np.diff(ground), 20.0

    def extra(rises, up, down):
        return sum(max(0.0, (r / up if r > 0 else -r / down) - run / 10.0) for r in rises)
    assert times[1, 2] == pytest.approx(base_pass + extra(rise, 2.5, 1.5), rel=1e-12)
    assert times[2, 1] == pytest.approx(base_pass + extra(-rise[::-1], 2.5, 1.5), rel=1e-12)
    assert times[1, 2] != pytest.approx(times[2, 1])  # descents are slower here: the row is asymmetric


def test_a_fixed_wing_circles_whole_turns_where_the_way_between_two_heights_is_too_short():
    rows = [Row(1, (0.0, 0.0), (0.0, 100.0), 1, profile=((0.0, 0.0), (100.0, 0.0))),
            Row(2, (0.0, 400.0), (0.0, 500.0), 1, profile=((0.0, 50.0), (100.0, 50.0)))]
    model = FlightModel(turn_radius_m=40.0, lead_in_m=45.0, climb_rate_ms=3.0, descent_rate_ms=2.0,
                        altitude_m=60.0)
    legs = LegModel((0.0, -600.0), rows, Uav("F", 15.0, 1800.0, model))
    times = legs.times()
    way = 400.0 - 100.0 - 2 * 45.0  # lead-out end to lead-in start, straight north: the Dubins path itself
    need = 15.0 * 50.0 / 3.0  # 50 m up at 3 m/s: 250 m of ground (eq. 41)
    circle = 2 * math.pi * 40.0
    turns = math.ceil((need - way) / circle)
    assert turns == 1
    assert times[2, 3] == pytest.approx((45.0 + way + turns * circle + 45.0) / 15.0, rel=1e-9)


ROWS = tuple(Row(i + 1, (0.0, 60.0 * i), (600.0, 60.0 * i), i + 1,
                 profile=tuple((s, 8.0 * math.sin(s / 90.0) + 2.0 * i) for s in np.linspace(0, 600, 31)))
             for i in range(5))


@pytest.mark.parametrize("model", [
    FlightModel(vehicle_type=MULTIROTOR, lead_in_m=5.0, climb_rate_ms=1.0, descent_rate_ms=0.8,
                acceleration_ms2=2.5, altitude_m=60.0),
    FlightModel(turn_radius_m=40.0, lead_in_m=45.0, climb_rate_ms=3.0, descent_rate_ms=2.0, altitude_m=60.0,
                transit_altitude_m=80.0)], ids=["multirotor", "fixed wing"])
def test_a_plan_over_terrain_passes_its_own_check_and_follows_every_profile(model):
    uav = Uav("UAV 1", 12.0, 40 * 60.0, model)
    plan = plan_mission(ROWS, (-200.0, -100.0), Fleet((uav, replace(uav, name="UAV 2")), 2, 60.0),
                        SolveOptions(time_limit_s=5))  # the validator re-times every line (eq. 43)
    slope = min(model.climb_rate_ms, model.descent_rate_ms) / 12.0
    for route in plan.routes:
        marks = route.flown.marks
        for index, mark in enumerate(marks):
            if mark.kind != "row_start":
                continue
            row = ROWS[mark.row_id - 1]
            end = next(j for j in range(index, len(marks)) if marks[j].kind == "row_end")
            along = marks[index:end + 1]
            assert [m.kind for m in along[1:-1]] == ["terrain"] * 29
            for m in along:
                s = math.dist(m.xy, row.start)
                ground = float(np.interp(s, *zip(*row.profile)))
                if model.vehicle_type == MULTIROTOR:
                    assert m.alt_m == pytest.approx(60.0 + ground, abs=1e-9)
                else:  # 8 m waves over 90 m: within the fixed wing's slope, so followed exactly too
                    assert m.alt_m >= 60.0 + ground - 1e-9
            steps = np.diff([m.alt_m for m in along]) / 20.0
            if model.vehicle_type != MULTIROTOR:
                assert np.abs(steps).max() <= slope + 1e-9


# --- eq. 44: the clearance -------------------------------------------------------------------------------

def flat_terrain(height=0.0, spike=None, clearance=30.0):
    def elevation(x, y):
        x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
        ground = np.full(np.broadcast(x, y).shape, 500.0 + height)
        if spike is not None:
            (sx, sy), top = spike
            ground = ground + np.where(np.hypot(x - sx, y - sy) < 15.0, top, 0.0)
        return ground
    return Terrain(elevation, 500.0, FOLLOW, 10.0, clearance)


def test_clearance_passes_on_flat_ground_and_names_min_clearance_over_a_spike_on_the_way():
    uav = Uav("UAV 1", 12.0, 40 * 60.0, FlightModel(turn_radius_m=40.0, lead_in_m=45.0, climb_rate_ms=3.0,
                                                     descent_rate_ms=2.0, altitude_m=60.0))
    rows = tuple(replace(row, profile=()) for row in ROWS)
    plan = plan_mission(rows, (-200.0, -100.0), Fleet((uav,), 1, 60.0), SolveOptions(time_limit_s=5))
    assert check_clearance(plan.routes, flat_terrain()) == pytest.approx(60.0)
    points = plan.routes[0].flown.points
    middle = points[len(points) // 2]
    with pytest.raises(PlanningError, match="MIN_CLEARANCE") as error:
        check_clearance(plan.routes, flat_terrain(spike=(middle[:2], 40.0)))
    assert error.value.parameter == "MIN_CLEARANCE" and "ALTITUDE" in str(error.value)
    with pytest.raises(PlanningError) as error:
        check_clearance(plan.routes, flat_terrain(clearance=61.0))
    assert error.value.parameter == "MIN_CLEARANCE"
    nowhere = Terrain(lambda x, y: np.full(np.shape(x), np.nan), 500.0, FOLLOW, 10.0, 30.0)
    with pytest.raises(PlanningError) as error:
        check_clearance(plan.routes, nowhere)
    assert error.value.parameter == "DEM"


# --- eq. 45: the lay-out -----------------------------------------------------------------------------------

def decompose_for(height, lines=8):
    """Rows 600 m long across a 480 m wide area, as many as eq. 2 gives for a 1.234·H footprint."""
    width = 1.234 * height
    count = max(lines, math.ceil(480.0 / (width * 0.7)))
    spacing = 480.0 / count
    rows = tuple(Row(i + 1, (0.0, spacing * (i + 0.5)), (600.0, spacing * (i + 0.5)), i + 1)
                 for i in range(count))
    return Decomposition(rows, width, count, spacing, 480.0, 90.0, "exact")


def tilted(mode, clearance=20.0):
    """Ground rising 0.1 m per m northwards from the base's level at y = 0."""
    return Terrain(lambda x, y: 500.0 + 0.1 * np.asarray(y, dtype=float) + 0.0 * np.asarray(x), 500.0, mode,
                   10.0, clearance)


def test_flat_mode_lays_out_for_the_highest_ground_under_any_footprint():
    laid = lay_out_over_terrain(decompose_for, tilted(FLAT), 100.0, lambda h: 1.234 * h)
    rows = laid.decomposition.rows
    top = rows[-1].start[1] + laid.decomposition.footprint_width / 2  # the top row's footprint edge
    assert laid.least_height_m == pytest.approx(100.0 - 0.1 * top, abs=1e-6)
    assert laid.layout_height_m <= laid.least_height_m
    assert laid.decomposition.footprint_width == pytest.approx(1.234 * laid.layout_height_m)
    assert all(row.profile == () for row in rows)
    low, high = laid.height_range_m
    assert low == pytest.approx(100.0 - 0.1 * rows[-1].start[1]) and high == pytest.approx(
        100.0 - 0.1 * rows[0].start[1])


def test_row_mode_flies_each_row_altitude_above_the_highest_ground_under_its_footprint():
    laid = lay_out_over_terrain(decompose_for, tilted(ROW), 100.0, lambda h: 1.234 * h)
    assert laid.layout_height_m == 100.0 and laid.least_height_m == pytest.approx(100.0)
    half = laid.decomposition.footprint_width / 2
    for row in laid.decomposition.rows:
        top = 0.1 * (row.start[1] + half)
        assert [value for point in row.profile for value in point] == pytest.approx([0.0, top, 600.0, top])


def test_follow_mode_lays_out_for_the_ground_rising_across_the_footprint():
    laid = lay_out_over_terrain(decompose_for, tilted(FOLLOW), 100.0, lambda h: 1.234 * h)
    half = laid.decomposition.footprint_width / 2
    assert laid.least_height_m == pytest.approx(100.0 - 0.1 * half, abs=1e-6)
    assert laid.layout_height_m <= laid.least_height_m  # the rows spaced for it: overlap holds uphill
    assert laid.height_range_m == pytest.approx((100.0, 100.0))
    row = laid.decomposition.rows[2]
    assert [g for _, g in row.profile] == pytest.approx([0.1 * row.start[1]] * 61)
    assert max(np.diff([s for s, _ in row.profile])) <= 10.0 + 1e-9


def test_too_low_over_the_ground_is_refused_naming_min_clearance_and_what_would_fix_it():
    with pytest.raises(PlanningError) as error:
        lay_out_over_terrain(decompose_for, tilted(FLAT, clearance=60.0), 100.0, lambda h: 1.234 * h)
    assert error.value.parameter == "MIN_CLEARANCE"
    assert "ALTITUDE" in str(error.value) and "TERRAIN_MODE" in str(error.value)


# --- the records: altitudes above sea level ----------------------------------------------------------------

def amsl_mission(home=812.5):
    base = (-47.93, -15.78)
    kinds = [("base", None, 0.0), ("row_start", 1, 60.0), ("terrain", 1, 65.0), ("terrain", 1, 72.0),
             ("row_end", 1, 70.0), ("base", None, 0.0)]
    waypoints = tuple(ExportWaypoint(seq, base[0] + 0.001 * seq * (kind != "base"), base[1], alt, kind, row,
                                     1.0 + seq) for seq, (kind, row, alt) in enumerate(kinds, start=1))
    route = ExportRoute(1, "UAV 1", "#e41a1c", waypoints, 1.0, 9.0, 8.0, 40.0, 900.0,
                        vehicle_type="multirotor", speed_ms=8.0,
                        path=tuple((w.lon, w.lat, w.alt_m) for w in waypoints))
    return ExportMission("Terrain", base, (route,), trigger_distance_m=20.0, home_amsl_m=home), route


def test_terrain_marks_ride_between_a_rows_ends_and_the_kml_goes_absolute(tmp_path):
    mission, route = amsl_mission()
    write_kml(mission, tmp_path / "t.kml")
    root = ET.parse(tmp_path / "t.kml").getroot()  # nosec B314
    points = [p for p in root.iter(f"{KML}Placemark") if p.find(f"{KML}Point") is not None
              and p.find(f"{KML}styleUrl").text.startswith("#uav")]
    assert {p.find(f"{KML}Point/{KML}altitudeMode").text for p in points} == {"absolute"}
    heights = [float(p.find(f"{KML}Point/{KML}coordinates").text.split(",")[2]) for p in points]
    assert heights == pytest.approx([812.5 + w.alt_m for w in route.waypoints])
    relative = replace(mission, home_amsl_m=None)
    write_kml(relative, tmp_path / "r.kml")
    assert "relativeToGround" in (tmp_path / "r.kml").read_text() and "absolute" not in (
        tmp_path / "r.kml").read_text()


def test_mission_files_with_a_dem_are_above_sea_level_for_both_readers(tmp_path):
    mission, route = amsl_mission()
    write_mavlink_waypoints(mission, route, tmp_path / "m.waypoints")
    loader = mavwp.MAVWPLoader()
    loader.load(str(tmp_path / "m.waypoints"))
    home = loader.wp(0)
    assert home.z == pytest.approx(812.5)
    positioned = [loader.wp(i) for i in range(1, loader.count()) if loader.wp(i).command in (16, 21, 22)]
    assert {wp.frame for wp in positioned} == {0}  # MAV_FRAME_GLOBAL
    flown = [wp.z for wp in positioned if wp.command == 16]
    assert flown == pytest.approx([812.5 + w.alt_m for w in route.waypoints[1:-1]])
    assert positioned[0].command == 22 and positioned[0].z == pytest.approx(812.5 + 72.0)
    assert positioned[-1].command == 21 and positioned[-1].z == pytest.approx(812.5)
    write_qgc_plan(mission, route, tmp_path / "m.plan")
    plan = json.loads((tmp_path / "m.plan").read_text())["mission"]
    assert plan["globalPlanAltitudeMode"] == 2 and plan["plannedHomePosition"][2] == pytest.approx(812.5)
    items = [item for item in plan["items"] if item["command"] in (16, 21, 22)]
    assert {(item["frame"], item["AltitudeMode"]) for item in items} == {(0, 2)}
    assert [item["params"][6] for item in items if item["command"] == 16] == pytest.approx(flown)


def test_the_line_the_mission_commands_is_checked_where_the_autopilot_would_dip_below_the_plan():
    """A multirotor flies level over a 10 m ridge and drops on the spot to a row 50 m lower; an autopilot
    given only the two waypoints descends along the whole leg, 25 m over the ridge: refused."""
    rows = (Row(1, (0.0, 0.0), (0.0, 300.0), 1, profile=((0.0, 0.0), (300.0, 0.0))),
            Row(2, (600.0, 0.0), (600.0, 300.0), 2, profile=((0.0, -50.0), (300.0, -50.0))))

    def elevation(x, y):
        x = np.asarray(x, dtype=float)
        return 500.0 + np.where(x > 450.0, -50.0, 0.0) + np.where((x > 280.0) & (x < 320.0), 10.0, 0.0) \
            + 0.0 * np.asarray(y)
    terrain = Terrain(elevation, 500.0, FOLLOW, 5.0, 30.0)
    model = FlightModel(vehicle_type=MULTIROTOR, lead_in_m=5.0, climb_rate_ms=2.5, descent_rate_ms=1.5,
                        acceleration_ms2=2.5, altitude_m=60.0)
    plan = plan_mission(rows, (-200.0, 150.0), Fleet((Uav("UAV 1", 10.0, 40 * 60.0, model),), 1, 60.0),
                        SolveOptions(time_limit_s=5))
    points = np.array(plan.routes[0].flown.points)
    steps = np.linspace(0, 1, 200)[:, None]
    inner = points[1:-1]  # without the vertical take-off and landing over the base
    dense = np.concatenate([a + steps * (b - a) for a, b in zip(inner, inner[1:])])
    clear = dense[:, 2] - (elevation(dense[:, 0], dense[:, 1]) - 500.0)
    assert clear.min() >= 30.0 - 1e-6  # the line planned keeps MIN_CLEARANCE
    with pytest.raises(PlanningError, match="between two waypoints of its mission") as error:
        check_clearance(plan.routes, terrain)
    assert error.value.parameter == "MIN_CLEARANCE"


def test_a_sampling_too_fine_for_the_area_is_refused_naming_terrain_spacing():
    def big(height):
        rows = tuple(Row(i + 1, (0.0, 70.0 * i), (20000.0, 70.0 * i), i + 1) for i in range(200))
        return Decomposition(rows, 100.0, 200, 70.0, 14000.0, 90.0, "exact")
    fine = replace(tilted(FOLLOW), spacing_m=1.0)
    with pytest.raises(PlanningError) as error:
        lay_out_over_terrain(big, fine, 100.0, lambda h: 100.0)
    assert error.value.parameter == "TERRAIN_SPACING"
    least = int(str(error.value).split("TERRAIN_SPACING to ")[1].split(" m")[0])
    rows = big(100.0).rows  # the spacing it names does fit (the lay-out's own count of samples)
    assert sum((r.length / least + 2) * (100.0 / least + 3) for r in rows) <= 20_000_000
