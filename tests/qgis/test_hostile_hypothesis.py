"""Hostile input found by hypothesis (issue 19, point 6): ``planmission`` and ``coveragerows`` given broken
numbers, polygons, BASE texts, FLEET tables and enum values, one hostile parameter per run.

The property, for every example: the run either gives a plan that passes a basic consistency check
(every route lands by MISSION_TIME, MISSION_TIME > 0, every row flown exactly once) or raises a
``QgsProcessingException`` whose message names the hostile parameter (its UPPER_SNAKE name or its label),
with no traceback in it, and leaves nothing at the output paths it was given. Never another exception,
never a hang: a watchdog cancels a run that outlives its budget, and the test fails on the time.

The inputs that broke the property when this suite was first run (issue 19) are in the strategies again,
fixed: a polygon GEOS calls invalid (bowtie, spike, collinear, a ring of one repeated point, a hole
touching the border or filling the area, overlapping parts), which QGIS's own check refused without
naming INPUT and which once crashed the process; NaN in MAX_ROWS; an area whose parts fit in a 0.5 m
square (its row's two ends were one point to a relative tolerance); a sensor height of 2.2e-308 mm; a
fleet of 1107 UAVs. The unclosed ring and the one-point polygon, exact inputs, are tests of their own.
"""

import math
import tempfile
import threading
import time
from pathlib import Path

import processing
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from plan_check import PAPER_CAMERA, fleet_table
from qgis.core import (
    QgsApplication,
    QgsFeature,
    QgsGeometry,
    QgsProcessingException,
    QgsProcessingFeedback,
    QgsVectorLayer,
)

PLAN = "uavcoverage:planmission"
ROWS = "uavcoverage:coveragerows"
X0, Y0 = 600000.0, 7845000.0
"""UTM 23S (EPSG:32723) near the sample field in Minas Gerais: every area is built around this corner."""
GOOD_BASE = f"{X0 - 50},{Y0 - 50} [EPSG:32723]"
FLEET = {"MAX_UAVS": 2, "OPERATORS": 1, "SETUP_TIME": 2, "MAX_FLIGHT_TIME": 30, "SPEED": 15, "TIME_LIMIT": 2}
BUDGET_S = 25.0
"""No run may take longer (TIME_LIMIT is 2 s, or at most 5 s when a test sets it): the watchdog cancels
the run then, and the test fails on its time."""
TRACEBACK_WORDS = ("Traceback", 'File "')
EXAMPLES = settings(max_examples=12, deadline=None, print_blob=True, derandomize=True,
                    suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])
"""Derandomised: the same examples on every run, so a CI run is repeatable; each run takes a fraction of a
second."""
MANY = settings(EXAMPLES, max_examples=60)
"""For the polygon kinds (about 20 of them): enough examples that every kind is drawn."""

PLAN_NUMBERS = ("SENSOR_WIDTH", "FOCAL_LENGTH", "ALTITUDE", "TARGET_GSD", "SIDE_OVERLAP", "SWEEP_ANGLE",
                "SENSOR_HEIGHT", "IMAGE_WIDTH", "IMAGE_HEIGHT", "FRONT_OVERLAP", "MAX_ROWS", "MAX_UAVS",
                "OPERATORS", "SETUP_TIME", "MAX_FLIGHT_TIME", "SPEED", "TIME_LIMIT", "MIP_GAP", "MAX_BANK",
                "TURN_RADIUS", "LEAD_IN", "CLIMB_RATE", "DESCENT_RATE", "ACCELERATION", "BATTERY_RESERVE",
                "LANDING_HEADING", "SEPARATION", "ALTITUDE_STEP", "LAUNCH_INTERVAL", "LANDING_INTERVAL",
                "TERRAIN_SPACING", "MIN_CLEARANCE", "BATTERIES", "SWAP_TIME", "CHARGERS", "CHARGE_TIME")
ROWS_NUMBERS = ("SENSOR_WIDTH", "FOCAL_LENGTH", "ALTITUDE", "TARGET_GSD", "SIDE_OVERLAP", "SWEEP_ANGLE",
                "SENSOR_HEIGHT", "IMAGE_WIDTH", "IMAGE_HEIGHT", "FRONT_OVERLAP", "MAX_ROWS",
                "TERRAIN_SPACING", "MIN_CLEARANCE")
PLAN_ENUMS = ("CAMERA", "AREA_MODE", "BALANCING", "FORMULATION", "SOLVER", "FLIGHT_MODEL", "VEHICLE_TYPE",
              "SEPARATION_MODE", "TERRAIN_MODE")
ROWS_ENUMS = ("CAMERA", "AREA_MODE", "TERRAIN_MODE")
ROW_LAYOUT = {"INPUT", "CAMERA", "SENSOR_WIDTH", "FOCAL_LENGTH", "ALTITUDE", "TARGET_GSD", "SIDE_OVERLAP",
              "SWEEP_ANGLE", "AREA_MODE", "SENSOR_HEIGHT", "IMAGE_WIDTH", "IMAGE_HEIGHT", "FRONT_OVERLAP",
              "MAX_ROWS"}
"""Parameters that together set the rows: a refusal of the row count may name any of them."""
FLIGHT_TIME = {"INPUT", "BASE", "FLEET", "SWEEP_ANGLE", "MAX_FLIGHT_TIME", "SPEED", "BATTERY_RESERVE",
               "VEHICLE_TYPE", "FLIGHT_MODEL", "MAX_BANK", "TURN_RADIUS", "LEAD_IN", "CLIMB_RATE",
               "DESCENT_RATE", "ACCELERATION", "LANDING_HEADING", "ALTITUDE", "SEPARATION_MODE",
               "ALTITUDE_STEP", "LANDING_INTERVAL", "MAX_UAVS", "SETUP_TIME", "OPERATORS", "LAUNCH_INTERVAL",
               "BATTERIES", "SWAP_TIME", "CHARGERS", "CHARGE_TIME"}
"""Parameters that together set a flight's time: a refusal on the battery may name any of them."""


def related(name):
    """The parameters a refusal caused by ``name`` may name instead: those it acts together with."""
    return ({name} | (ROW_LAYOUT if name in ROW_LAYOUT else set())
            | (FLIGHT_TIME if name in FLIGHT_TIME else set()))


# ---------------------------------------------------------------------------------------------- strategies

HOSTILE_NUMBERS = st.one_of(
    st.sampled_from([0, -1, -1e-9, 1e-12, math.nan, math.inf, -math.inf, 1e308, -1e308, 1e12, 2.5, 99.95,
                     361, -361, None, "", " ", "abc", "nan", "inf", "-inf", "1e999", "12 m", "1,5", "0x10",
                     "None", "NULL", True]),
    st.floats(allow_nan=True, allow_infinity=True),
    st.integers(min_value=-10**6, max_value=10**6),
    st.text(max_size=8),
)


def rectangle(x, y, w, h):
    return f"({x} {y}, {x + w} {y}, {x + w} {y + h}, {x} {y + h}, {x} {y})"


SIZES = st.one_of(st.sampled_from([0.0, 1e-9, 1e-3, 0.5, 5.0, 40.0, 150.0, 300.0, 1e5, 1e7, 1e12]),
                  st.floats(min_value=1e-6, max_value=400.0))


def shapes(x, y, w, h):
    """Every kind of area: the layer type and the WKT of each feature (None: a feature without geometry)."""
    r = rectangle
    return {
        "rect": ("Polygon", [f"POLYGON({r(x, y, w, h)})"]),
        "collinear": ("Polygon", [f"POLYGON(({x} {y}, {x + w} {y}, {x + 2 * w} {y}, {x} {y}))"]),
        "point": ("Polygon", [f"POLYGON(({x} {y}, {x} {y}, {x} {y}, {x} {y}))"]),
        "two_points": ("Polygon", [f"POLYGON(({x} {y}, {x + w} {y + h}, {x} {y}))"]),
        "bowtie": ("Polygon", [f"POLYGON(({x} {y}, {x + w} {y + h}, {x + w} {y}, {x} {y + h}, {x} {y}))"]),
        "spike": ("Polygon", [f"POLYGON(({x} {y}, {x + w} {y}, {x + w} {y + h / 2}, "
                              f"{x + w + 1e4} {y + h / 2}, {x + w} {y + h / 2}, {x + w} {y + h}, "
                              f"{x} {y + h}, {x} {y}))"]),
        "duplicates": ("Polygon", [f"POLYGON(({x} {y}, {x} {y}, {x + w} {y}, {x + w} {y}, {x + w} {y + h}, "
                                   f"{x} {y + h}, {x} {y + h}, {x} {y}))"]),
        "hole": ("Polygon", [f"POLYGON({r(x, y, w, h)}, {r(x + w / 4, y + h / 4, w / 2, h / 2)})"]),
        "hole_touching": ("Polygon", [f"POLYGON({r(x, y, w, h)}, {r(x, y + h / 4, w / 2, h / 2)})"]),
        "hole_is_all": ("Polygon", [f"POLYGON({r(x, y, w, h)}, {r(x, y, w, h)})"]),
        "multipart": ("MultiPolygon", [f"MULTIPOLYGON(({r(x, y, w, h)}), ({r(x + 2 * w + 50, y, w, h)}))"]),
        "overlapping_parts": ("MultiPolygon",
                              [f"MULTIPOLYGON(({r(x, y, w, h)}), ({r(x + w / 2, y, w, h)}))"]),
        "curved": ("CurvePolygon", [f"CURVEPOLYGON(CIRCULARSTRING({x} {y}, {x + w} {y + w}, {x} {y}))"]),
        "z": ("PolygonZ", [f"POLYGON Z(({x} {y} 10, {x + w} {y} 1e9, {x + w} {y + h} nan, {x} {y + h} 0, "
                           f"{x} {y} 10))"]),
        "zm": ("PolygonZM", [f"POLYGON ZM(({x} {y} 1 2, {x + w} {y} 3 4, {x + w} {y + h} 5 6, "
                             f"{x} {y + h} 7 8, {x} {y} 1 2))"]),
        "empty_layer": ("Polygon", []),
        "empty_geometry": ("Polygon", ["POLYGON EMPTY"]),
        "null_geometry": ("Polygon", [None, f"POLYGON({r(x, y, 100, 100)})"]),
        "far_away": ("Polygon", [f"POLYGON({r(x + 4e6, y, w, h)})"]),
    }


@st.composite
def polygons(draw):
    """(layer type, list of WKT or None for a feature without geometry): the area's features."""
    w, h = draw(SIZES), draw(SIZES)
    table = shapes(X0, Y0, w, h)
    return table[draw(st.sampled_from(sorted(table)))]


def area_layer(spec, crs="EPSG:32723"):
    kind, wkts = spec
    layer = QgsVectorLayer(f"{kind}?crs={crs}", "area", "memory")
    features = []
    for wkt in wkts:
        feature = QgsFeature()
        if wkt is not None:
            feature.setGeometry(QgsGeometry.fromWkt(wkt))
        features.append(feature)
    layer.dataProvider().addFeatures(features)
    return layer


def coordinate_text(value):
    return value if isinstance(value, str) else repr(value)


BASES = st.one_of(
    st.sampled_from(["", " ", "abc", "1,2,3", "1;2", "1,", ",", ",5", "x,y [EPSG:4326]", "1,2 [EPSG:99999]",
                     "1,2 [foo]", "1,2 [", "nan,nan", "inf,0", "-inf,-inf [EPSG:32723]", "1e308,1e308",
                     "1e999,0 [EPSG:4326]", "-44,100 [EPSG:4326]", "200,-20 [EPSG:4326]",
                     "-44,-90 [EPSG:4326]",
                     "-44.2,-19.48 [EPSG:4326]", "-44.2,-19.48 [EPSG:3857]", "10,50 [EPSG:4326]",
                     "-4920000,-2210000 [EPSG:3857]", f"{X0 - 50},{Y0 - 50} [EPSG:4326]",
                     f"{X0 - 50},{Y0 - 50}", f"{X0 - 50} {Y0 - 50} [EPSG:32723]", None]),
    st.builds(lambda x, y, crs: f"{coordinate_text(x)},{coordinate_text(y)} [{crs}]",
              st.one_of(st.floats(allow_nan=True, allow_infinity=True), st.sampled_from(["", "a", "1e400"])),
              st.floats(allow_nan=True, allow_infinity=True),
              st.sampled_from(["EPSG:4326", "EPSG:32723", "EPSG:3857", "EPSG:31983", "EPSG:2154"])),
    st.builds(lambda x, y: f"{x},{y} [EPSG:4326]", st.floats(-200, 200), st.floats(-100, 100)),
)

FLEET_KINDS = ("string", "double", "integer")
FLEET_VALUES = st.one_of(st.none(), st.sampled_from(["", "fast", "nan", "-1", "0", "15", "fixed_wing",
                                                     "multirotor", "helicopter", " ", "1e999"]),
                         st.floats(allow_nan=True, allow_infinity=True), st.integers(-10**4, 10**4))


@st.composite
def fleet_tables(draw):
    """(columns [(name, type)], rows [values]): a FLEET table with missing, extra or mistyped columns."""
    names = draw(st.lists(st.sampled_from(["name", "speed_ms", "max_flight_min", "vehicle_type", "uav",
                                           "Speed_MS", "speed"]), unique=True, max_size=5))
    if draw(st.booleans()):
        names = sorted(set(names) | {"name", "speed_ms", "max_flight_min"})
    columns = [(name, draw(st.sampled_from(FLEET_KINDS))) for name in names]
    good = {"name": "A", "speed_ms": 15.0, "max_flight_min": 30.0, "vehicle_type": "fixed_wing"}
    rows = []
    for _ in range(draw(st.integers(0, 3))):
        rows.append([draw(st.one_of(st.just(good.get(name, 1)), FLEET_VALUES)) for name, _ in columns])
    return columns, rows


def fleet_layer(spec):
    return fleet_table(*spec)


def enum_values(count):
    return st.one_of(
        st.sampled_from(["east", "PAPER", "Paper", "paper ", "cbc", "strong", "hull", "iterative", "none",
                         "multirotor", "off", "", " ", "-1", "1.5", "0x1", "99", "nan", None, 2.5, -1, True]),
        st.integers(-5, -1), st.integers(count, count + 5), st.text(max_size=6))


# ---------------------------------------------------------------------------------------------- the property

class Watched(QgsProcessingFeedback):
    """Feedback that keeps every text the run reported, and is cancelled when the run outlives BUDGET_S."""

    def __init__(self):
        super().__init__()
        self.texts = []

    def reportError(self, error, fatalError=False):
        self.texts.append(error)

    def pushInfo(self, info):
        self.texts.append(info)

    def pushWarning(self, warning):
        self.texts.append(warning)


def labels(algorithm):
    alg = QgsApplication.processingRegistry().algorithmById(algorithm)
    return {d.name(): d.description() for d in alg.parameterDefinitions()}


def file_outputs(algorithm, folder: Path):
    if algorithm == ROWS:
        return {"OUTPUT": str(folder / "rows.gpkg")}
    return {"OUTPUT_ROUTES": str(folder / "routes.gpkg"), "OUTPUT_WAYPOINTS": str(folder / "waypoints.gpkg"),
            "OUTPUT_ROWS": str(folder / "rows.gpkg"), "OUTPUT_KML": str(folder / "plan.kml")}


def base_params(algorithm, area=None):
    if area is None:
        area = area_layer(("Polygon", [f"POLYGON({rectangle(X0, Y0, 300, 200)})"]))
    params = {"INPUT": area, **PAPER_CAMERA}
    if algorithm == PLAN:
        params.update(FLEET, BASE=GOOD_BASE)
    return params


def run_hostile(algorithm, params, hostile):
    """Run ``algorithm`` on ``params`` (outputs added, to a fresh folder) and check the property; ``hostile``
    are the parameters this example broke, one of which a refusal must name."""
    with tempfile.TemporaryDirectory() as name:
        folder = Path(name)
        params = {**params, **file_outputs(algorithm, folder)}
        feedback = Watched()
        watchdog = threading.Timer(BUDGET_S, feedback.cancel)
        started = time.monotonic()
        watchdog.start()
        try:
            result = processing.run(algorithm, params, feedback=feedback)
        except QgsProcessingException as refusal:
            result, message = None, str(refusal)
        except Exception as other:
            pytest.fail(f"{type(other).__name__} instead of QgsProcessingException for "
                        f"{ {k: params.get(k) for k in hostile} }: {other!r}")
        finally:
            watchdog.cancel()
        elapsed = time.monotonic() - started
        assert elapsed < BUDGET_S, f"{elapsed:.1f} s for { {k: params.get(k) for k in hostile} }"
        for text in feedback.texts:
            assert "Traceback" not in str(text), text
        if result is None:
            assert not any(word in message for word in TRACEBACK_WORDS), message
            names = labels(algorithm)
            allowed = set().union(*(related(key) for key in hostile)) & set(names)
            assert any(key in message or names[key] in message for key in allowed), (
                f"the refusal of { {k: params.get(k) for k in hostile} } names none of {sorted(allowed)}: "
                f"{message}")
            assert "2147483648" not in message, f"an integer overflowed into the message: {message}"
            assert sorted(p.name for p in folder.iterdir()) == [], message
            return None
        if algorithm == PLAN:
            check_plan(result)
        else:
            check_rows(result)
        return result


def layer_at(path, name):
    layer = QgsVectorLayer(path, name, "ogr")
    assert layer.isValid(), path
    return layer


def check_plan(result):
    mission = result["MISSION_TIME"]
    assert mission is not None and math.isfinite(mission) and mission > 0, result
    routes = layer_at(result["OUTPUT_ROUTES"], "routes")
    waypoints = layer_at(result["OUTPUT_WAYPOINTS"], "waypoints")
    rows = layer_at(result["OUTPUT_ROWS"], "rows")
    lands = [f["land_min"] for f in routes.getFeatures()]
    assert len(lands) == result["UAVS_USED"] >= 1
    assert all(math.isfinite(t) and t <= mission + 1e-6 * max(1.0, mission) for t in lands), (lands, mission)
    assert max(lands) == pytest.approx(mission, rel=1e-6, abs=1e-6)
    flown = sorted(f["row_id"] for f in waypoints.getFeatures() if f["kind"] == "row_start")
    planned = sorted(f["row_id"] for f in rows.getFeatures())
    assert planned and flown == planned, "every row flown exactly once"
    for feature in waypoints.getFeatures():
        point = feature.geometry().constGet()
        assert math.isfinite(point.x()) and math.isfinite(point.y()), feature.attributes()
    assert Path(result["OUTPUT_KML"]).stat().st_size > 0


def check_rows(result):
    rows = layer_at(result["OUTPUT"], "rows")
    assert result["ROW_COUNT"] == rows.featureCount() >= 1
    for feature in rows.getFeatures():
        line = feature.geometry()
        assert not line.isEmpty() and line.length() > 0 and math.isfinite(line.length())


# ---------------------------------------------------------------------------------------------- the tests

def test_the_lists_here_are_every_parameter(plugin):
    """A parameter added to an algorithm must join these strategies."""
    plan, rows = labels(PLAN), labels(ROWS)
    others = {"INPUT", "BASE", "FLEET", "AVOID_DIAGONALS", "POSITION_STEP", "MISSION_START", "DEM"}
    assert set(plan) - others - {
        k for k in plan if k.startswith("OUTPUT_")} == set(PLAN_NUMBERS) | set(PLAN_ENUMS)
    assert set(rows) - {"INPUT", "DEM", "BASE"} - {k for k in rows if k.startswith("OUTPUT")} == \
        set(ROWS_NUMBERS) | set(ROWS_ENUMS)


def test_the_unbroken_run_passes_the_check(plugin):
    assert run_hostile(PLAN, base_params(PLAN), ["INPUT"]) is not None
    assert run_hostile(ROWS, base_params(ROWS), ["INPUT"]) is not None


@EXAMPLES
@given(name=st.sampled_from(PLAN_NUMBERS), value=HOSTILE_NUMBERS)
def test_plan_mission_with_a_hostile_number(plugin, name, value):
    params = base_params(PLAN)
    params[name] = value
    run_hostile(PLAN, params, [name])


@EXAMPLES
@given(name=st.sampled_from(ROWS_NUMBERS), value=HOSTILE_NUMBERS)
def test_coverage_rows_with_a_hostile_number(plugin, name, value):
    params = base_params(ROWS)
    params[name] = value
    run_hostile(ROWS, params, [name])


@MANY
@given(spec=polygons())
def test_plan_mission_on_a_hostile_polygon(plugin, spec):
    run_hostile(PLAN, base_params(PLAN, area_layer(spec)), ["INPUT"])


@MANY
@given(spec=polygons())
def test_coverage_rows_on_a_hostile_polygon(plugin, spec):
    run_hostile(ROWS, base_params(ROWS, area_layer(spec)), ["INPUT"])


@EXAMPLES
@given(base=BASES)
def test_plan_mission_with_a_hostile_base(plugin, base):
    params = base_params(PLAN)
    params["BASE"] = base
    run_hostile(PLAN, params, ["BASE"])


@EXAMPLES
@given(spec=fleet_tables())
def test_plan_mission_with_a_hostile_fleet_table(plugin, spec):
    params = base_params(PLAN)
    params["FLEET"] = fleet_layer(spec)
    run_hostile(PLAN, params, ["FLEET"])


@EXAMPLES
@given(data=st.data(), name=st.sampled_from(PLAN_ENUMS))
def test_plan_mission_with_a_hostile_enum(plugin, data, name):
    count = len(QgsApplication.processingRegistry().algorithmById(PLAN).parameterDefinition(name).options())
    params = base_params(PLAN)
    params[name] = data.draw(enum_values(count), label=name)
    run_hostile(PLAN, params, [name])


@EXAMPLES
@given(data=st.data(), name=st.sampled_from(ROWS_ENUMS))
def test_coverage_rows_with_a_hostile_enum(plugin, data, name):
    count = len(QgsApplication.processingRegistry().algorithmById(ROWS).parameterDefinition(name).options())
    params = base_params(ROWS)
    params[name] = data.draw(enum_values(count), label=name)
    run_hostile(ROWS, params, [name])


@pytest.mark.parametrize("wkt", [
    # four corners, the last not the first: QGIS reads it, shapely calls the ring open
    f"POLYGON(({X0} {Y0}, {X0 + 300} {Y0}, {X0 + 300} {Y0 + 300}, {X0} {Y0 + 300}))",
    # every vertex one point: once a segfault inside QGIS's own validity check
    f"POLYGON(({X0} {Y0}, {X0} {Y0}, {X0} {Y0}, {X0} {Y0}, {X0} {Y0}))",
])
@pytest.mark.parametrize("algorithm", [PLAN, ROWS])
def test_the_polygons_that_broke_the_suite_are_refused_naming_input(plugin, wkt, algorithm):
    run_hostile(algorithm, base_params(algorithm, area_layer(("Polygon", [wkt]))), ["INPUT"])
