"""Write resources/sample/field.gpkg: a farm field of about 900 m × 1600 m and a launch point.

The field lies among the crop fields near Sete Lagoas, Minas Gerais (Brazil), the state where the
paper's authors flew their field test; its size is the paper's (§5). Built in UTM 23S and stored
in EPSG:4326, as a GPS-drawn boundary would be. Run with the QGIS Python: ``python3 scripts/make_sample.py``.
"""

import math
import os
import sys

from osgeo import ogr, osr
from pyproj import Transformer

OUT = os.path.join(os.path.dirname(__file__), os.pardir, "resources", "sample", "field.gpkg")
CENTRE_LON, CENTRE_LAT = -44.2035, -19.4712
HEADING_DEG = 23.0  # the long side of the field, clockwise from north

# Corners in field axes (metres): x across (900 m), y along (1600 m); one corner cut by a farm road.
FIELD = [(-450, -800), (450, -800), (450, 640), (330, 800), (-450, 800)]
BASE = (-200.0, -950.0)  # beside the southern headland, 150 m from the edge


def rotate(x, y, heading_deg):
    a = math.radians(heading_deg)
    return x * math.cos(a) + y * math.sin(a), -x * math.sin(a) + y * math.cos(a)


def main() -> int:
    to_utm = Transformer.from_crs("EPSG:4326", "EPSG:32723", always_xy=True)
    to_geo = Transformer.from_crs("EPSG:32723", "EPSG:4326", always_xy=True)
    cx, cy = to_utm.transform(CENTRE_LON, CENTRE_LAT)

    def geo(p):
        dx, dy = rotate(p[0], p[1], HEADING_DEG)
        return to_geo.transform(cx + dx, cy + dy)

    if os.path.exists(OUT):
        os.remove(OUT)
    ds = ogr.GetDriverByName("GPKG").CreateDataSource(OUT)
    srs = osr.SpatialReference()
    srs.ImportFromEPSG(4326)
    srs.SetAxisMappingStrategy(osr.OAMS_TRADITIONAL_GIS_ORDER)

    field = ds.CreateLayer("field", srs, ogr.wkbPolygon)
    field.CreateField(ogr.FieldDefn("name", ogr.OFTString))
    ring = ogr.Geometry(ogr.wkbLinearRing)
    for p in FIELD + FIELD[:1]:
        ring.AddPoint_2D(*geo(p))
    poly = ogr.Geometry(ogr.wkbPolygon)
    poly.AddGeometry(ring)
    feature = ogr.Feature(field.GetLayerDefn())
    feature.SetField("name", "Talhão 7 (Sete Lagoas, MG)")
    feature.SetGeometry(poly)
    field.CreateFeature(feature)

    base = ds.CreateLayer("base", srs, ogr.wkbPoint)
    base.CreateField(ogr.FieldDefn("name", ogr.OFTString))
    point = ogr.Geometry(ogr.wkbPoint)
    point.AddPoint_2D(*geo(BASE))
    feature = ogr.Feature(base.GetLayerDefn())
    feature.SetField("name", "Launch site")
    feature.SetGeometry(point)
    base.CreateFeature(feature)
    ds = None
    print(os.path.normpath(OUT))
    return 0


if __name__ == "__main__":
    sys.exit(main())
