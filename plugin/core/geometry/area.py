"""Turn the polygons a user gives into one clean area to cover.

Each part is repaired when invalid (``make_valid``, the reason kept for the user), reduced to its
polygonal pieces, and all parts are merged, so overlapping features are flown once.
"""

import shapely
from shapely.geometry import MultiPolygon, Polygon
from shapely.geometry.base import BaseGeometry

from ..errors import PlanningError
from ..i18n import tr


def from_wkb(data: bytes) -> BaseGeometry:
    """A 2-D shapely geometry from WKB (Z and M dropped: the plan sets its own flight height)."""
    return shapely.force_2d(shapely.from_wkb(data))


def polygonal_part(geom: BaseGeometry) -> BaseGeometry:
    """The polygons in ``geom`` (dropping points and lines a repair may leave), possibly empty."""
    if isinstance(geom, (Polygon, MultiPolygon)):
        return geom
    parts = [g for g in getattr(geom, "geoms", []) if isinstance(g, (Polygon, MultiPolygon))]
    return shapely.union_all(parts) if parts else Polygon()


def combine_areas(geometries) -> tuple[BaseGeometry, tuple[str, ...]]:
    """Union of the polygonal parts of ``geometries`` (shapely, one CRS), with notes on repairs."""
    notes = []
    parts = []
    for index, geom in enumerate(geometries, start=1):
        if geom is None or geom.is_empty:
            continue
        geom = shapely.force_2d(geom)
        if not geom.is_valid:
            reason = shapely.is_valid_reason(geom)
            geom = shapely.make_valid(geom)
            notes.append(tr("Feature {index} had an invalid geometry ({reason}); it was repaired.").format(
                index=index, reason=reason))
        geom = polygonal_part(geom)
        if not geom.is_empty and geom.area > 0:
            parts.append(geom)
    if not parts:
        raise PlanningError(
            tr("INPUT has no polygon with an area: every geometry is empty, null or of zero area. "
               "Choose a polygon layer (or select at least one polygon)."), "INPUT")
    return polygonal_part(shapely.union_all(parts)), tuple(notes)
