"""`make demo`: plan a mission on the bundled sample field and write the layers.

Outputs go to demo-output/ (GeoPackages; KML, mission files and a picture once the export
algorithms exist). Prints the plan in a few lines.
"""

import sys
from pathlib import Path

from qgis_session import REPO, qgis_session

SAMPLE = REPO / "resources" / "sample" / "field.gpkg"
OUT = REPO / "demo-output"


def base_point_text() -> str:
    from qgis.core import QgsVectorLayer

    layer = QgsVectorLayer(f"{SAMPLE}|layername=base", "base", "ogr")
    point = next(layer.getFeatures()).geometry().asPoint()
    return f"{point.x()},{point.y()} [{layer.crs().authid()}]"


def main() -> int:
    OUT.mkdir(exist_ok=True)
    with qgis_session():
        import processing
        from qgis.core import QgsProcessingException, QgsProcessingFeedback

        params = {
            "INPUT": f"{SAMPLE}|layername=field",
            "BASE": base_point_text(),
            "ALTITUDE": 120, "SENSOR_WIDTH": 6.17, "FOCAL_LENGTH": 5.0, "SIDE_OVERLAP": 30,
            "MAX_UAVS": 3, "OPERATORS": 1, "SETUP_TIME": 4, "MAX_FLIGHT_TIME": 20, "SPEED": 15,
            "TIME_LIMIT": 60,
            "OUTPUT_ROUTES": str(OUT / "routes.gpkg"),
            "OUTPUT_WAYPOINTS": str(OUT / "waypoints.gpkg"),
            "OUTPUT_ROWS": str(OUT / "rows.gpkg"),
        }
        print("Planning the sample field (resources/sample/field.gpkg) ...")
        try:
            result = processing.run("uavcoverage:planmission", params, feedback=QgsProcessingFeedback())
        except QgsProcessingException as error:
            print(f"planning failed: {error}", file=sys.stderr)
            return 1
        from qgis.core import QgsVectorLayer

        routes = QgsVectorLayer(result["OUTPUT_ROUTES"], "routes", "ogr")
        print(f"Mission time {result['MISSION_TIME']:.2f} min with {result['UAVS_USED']} UAV(s) "
              f"(solver: {result['SOLVER_STATUS']}, gap {result['GAP']} %)")
        for feature in routes.getFeatures():
            print(f"  UAV {feature['uav']} {feature['name']}: {feature['rows']} rows, take-off "
                  f"{feature['launch_min']:.1f} min, flies {feature['flight_min']:.1f} min, lands "
                  f"{feature['land_min']:.1f} min, battery {feature['battery_pct']:.0f} %")
        for key in ("OUTPUT_ROUTES", "OUTPUT_WAYPOINTS", "OUTPUT_ROWS"):
            print(f"  {key}: {result[key]}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
