"""`make demo`: plan a mission on the bundled sample field and write the layers, files and a picture.

Outputs go to demo-output/: GeoPackages of routes, waypoints, rows and the launch schedule (styled
per UAV), plan.kml for Google Earth, one QGroundControl .plan and MAVLink .waypoints per UAV, and
plan.png, the picture in the README. Prints the plan in a few lines.
"""

import sys

from qgis_session import REPO, qgis_session

SAMPLE = REPO / "resources" / "sample" / "field.gpkg"
OUT = REPO / "demo-output"
PARAMETERS = {
    "INPUT": f"{SAMPLE}|layername=field",
    "ALTITUDE": 120, "SENSOR_WIDTH": 6.17, "FOCAL_LENGTH": 5.0, "SIDE_OVERLAP": 30,
    "SENSOR_HEIGHT": 4.55, "FRONT_OVERLAP": 70,
    "MAX_UAVS": 3, "OPERATORS": 1, "SETUP_TIME": 4, "MAX_FLIGHT_TIME": 20, "SPEED": 15, "TIME_LIMIT": 60,
    "OUTPUT_ROUTES": str(OUT / "routes.gpkg"),
    "OUTPUT_WAYPOINTS": str(OUT / "waypoints.gpkg"),
    "OUTPUT_ROWS": str(OUT / "rows.gpkg"),
    "OUTPUT_SCHEDULE": str(OUT / "schedule.gpkg"),
    "OUTPUT_KML": str(OUT / "plan.kml"),
}


def base_point_text() -> str:
    from qgis.core import QgsVectorLayer

    layer = QgsVectorLayer(f"{SAMPLE}|layername=base", "base", "ogr")
    point = next(layer.getFeatures()).geometry().asPoint()
    return f"{point.x()},{point.y()} [{layer.crs().authid()}]"


def render_picture(result) -> None:
    from qgis.core import QgsVectorLayer
    from uavcoverage.plugin.processing.render import render_layers
    from uavcoverage.plugin.processing.styling import style_path

    area = QgsVectorLayer(f"{SAMPLE}|layername=field", "field", "ogr")
    area.loadNamedStyle(style_path("area"))
    plan = [QgsVectorLayer(result[key], key, "ogr")
            for key in ("OUTPUT_WAYPOINTS", "OUTPUT_ROUTES", "OUTPUT_ROWS")]
    render_layers([*plan, area], str(OUT / "plan.png"))


def print_plan(result) -> None:
    from qgis.core import QgsVectorLayer

    gap = "" if result["GAP"] is None else f", gap {result['GAP']:.2f} %"
    print(f"Mission time {result['MISSION_TIME']:.2f} min with {result['UAVS_USED']} UAV(s) "
          f"(solver: {result['SOLVER_STATUS']}{gap})")
    for feature in QgsVectorLayer(result["OUTPUT_ROUTES"], "routes", "ogr").getFeatures():
        print(f"  {feature['name']} (launched {feature['uav']}.): {feature['rows']} rows, take-off "
              f"{feature['launch_min']:.1f} min, flies {feature['flight_min']:.1f} min, lands "
              f"{feature['land_min']:.1f} min, battery {feature['battery_pct']:.0f} %")


def plan_sample() -> int:
    """Everything QGIS lives in here, so no QGIS object outlives QgsApplication (that crashes at exit)."""
    import processing
    from qgis.core import QgsProcessingException, QgsProcessingFeedback

    print("Planning the sample field (resources/sample/field.gpkg) ...")
    try:
        result = processing.run("uavcoverage:planmission", {**PARAMETERS, "BASE": base_point_text()},
                                feedback=QgsProcessingFeedback())
        processing.run("uavcoverage:exportmission", {"ROUTES": result["OUTPUT_ROUTES"],
                                                     "WAYPOINTS": result["OUTPUT_WAYPOINTS"], "FORMAT": 2,
                                                     "OUTPUT_FOLDER": str(OUT / "missions")})
    except QgsProcessingException as error:
        print(f"planning failed: {error}", file=sys.stderr)
        return 1
    print_plan(result)
    render_picture(result)
    for key in ("OUTPUT_ROUTES", "OUTPUT_WAYPOINTS", "OUTPUT_ROWS", "OUTPUT_SCHEDULE", "OUTPUT_KML"):
        print(f"  {key}: {result[key]}")
    print(f"  mission files: {OUT / 'missions'}")
    print(f"  picture: {OUT / 'plan.png'}")
    return 0


def main() -> int:
    OUT.mkdir(exist_ok=True)
    with qgis_session():
        return plan_sample()


if __name__ == "__main__":
    sys.exit(main())
