"""Which shapely set-up may install beside this QGIS, and whether the one importable matches it.

``python3 scripts/shapely_requirement.py spec GEOS`` prints the pip requirement of the shapely wheels
that bundle GEOS's major.minor (exit 3 when no wheel series does); ``... check GEOS`` prints why the
importable shapely is missing, too old or must not run beside QGIS's GEOS and exits 1, or exits 0
when it may. GEOS is the version text QGIS reports (``Qgis.geosVersion()``). The table lives in
``plugin/dependencies.py``.
"""

import sys

from qgis_session import stage_package


def main(command: str, qgis_geos: str) -> int:
    stage_package()
    from uavcoverage.plugin.dependencies import GEOMETRY, WHEEL_SERIES_FOR_GEOS, geos_series, refusal_message

    if command == "spec":
        spec = WHEEL_SERIES_FOR_GEOS.get(geos_series(qgis_geos))
        if spec is None:
            return 3
        print(spec)
        return 0
    message = refusal_message(GEOMETRY, qgis_geos)
    if message:
        print(message)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:3]))
