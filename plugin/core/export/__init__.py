"""Mission files from a plan (§3.2): KML/KMZ for Google Earth, and per UAV a QGroundControl ``.plan`` and
a MAVLink ``.waypoints``.

The writers read plain WGS84 records (:mod:`.records`), never QGIS layers, and write every file atomically.
"""

from .kml import write_kml
from .mavlink import write_mavlink_waypoints
from .qgc_plan import write_qgc_plan
from .records import ExportMission, ExportRoute, ExportWaypoint, mission_file_name

__all__ = [
    "ExportMission",
    "ExportRoute",
    "ExportWaypoint",
    "mission_file_name",
    "write_kml",
    "write_mavlink_waypoints",
    "write_qgc_plan",
]
