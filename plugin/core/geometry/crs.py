"""The local metric frame the core works in, and the way back to the layer's CRS and to WGS84.

Eqs. 1–4 measure widths and spacings in metres on the ground, so the core needs coordinates
in metres with little scale error. A layer already in a projected CRS in metres is used as it
is (the user's choice; rows then match the layer exactly), unless that projection stretches
distances by more than :data:`MAX_SCALE_ERROR` at the area (Web Mercator away from the
equator, for one). Every other CRS (geographic, feet, …) is replaced by the WGS84 UTM zone,
north or south, of the area's centroid computed in longitude/latitude.

Axis order is always x = easting/longitude, y = northing/latitude (``always_xy``), as QGIS
geometries have it.
"""

from dataclasses import dataclass
from functools import cached_property
from math import floor

import numpy as np
import pyproj
import shapely
from pyproj.exceptions import CRSError

from ..errors import PlanningError
from ..i18n import tr

WGS84 = "EPSG:4326"
MAX_SCALE_ERROR = 0.01
"""Largest relative scale error (1 %) at which a projected metre CRS is still used as the local frame."""


def _parse_crs(text: str) -> pyproj.CRS:
    try:
        return pyproj.CRS.from_user_input(text)
    except CRSError as error:
        raise PlanningError(
            tr("The CRS of the INPUT layer is not understood ({reason}); assign the layer a valid CRS."
               ).format(reason=error),
            "INPUT") from error


def _transform(transformer: pyproj.Transformer, geom):
    """``geom`` with every coordinate passed through ``transformer``; non-finite results are an error."""

    def apply(xy: np.ndarray) -> np.ndarray:
        out = np.column_stack(transformer.transform(xy[:, 0], xy[:, 1]))
        if not np.isfinite(out).all():
            raise PlanningError(
                tr("The INPUT area lies outside what its CRS can transform; check the layer's CRS."), "INPUT")
        return out

    return shapely.transform(geom, apply)


@dataclass(frozen=True)
class LocalFrame:
    """A pair of CRSs: the layer's (``source_crs``) and the metric one the core plans in (``local_crs``)."""

    source_crs: str
    """As given by the caller: WKT, ``"EPSG:xxxx"`` or anything pyproj reads."""
    local_crs: str
    """``"EPSG:326zz"``/``"EPSG:327zz"`` (UTM), or ``source_crs`` itself when it is kept."""

    @cached_property
    def _to_local(self) -> pyproj.Transformer:
        return pyproj.Transformer.from_crs(self.source_crs, self.local_crs, always_xy=True)

    @cached_property
    def _to_source(self) -> pyproj.Transformer:
        return pyproj.Transformer.from_crs(self.local_crs, self.source_crs, always_xy=True)

    @cached_property
    def _to_wgs84(self) -> pyproj.Transformer:
        return pyproj.Transformer.from_crs(self.local_crs, WGS84, always_xy=True)

    def to_local(self, geom):
        """A shapely geometry in the source CRS, transformed vertex by vertex to the local frame."""
        return _transform(self._to_local, geom)

    def to_source(self, geom):
        """A shapely geometry in the local frame, transformed vertex by vertex to the source CRS."""
        return _transform(self._to_source, geom)

    def point_to_local(self, xy: tuple[float, float]) -> tuple[float, float]:
        x, y = self._to_local.transform(xy[0], xy[1])
        return float(x), float(y)

    def point_to_source(self, xy: tuple[float, float]) -> tuple[float, float]:
        x, y = self._to_source.transform(xy[0], xy[1])
        return float(x), float(y)

    def point_to_wgs84(self, xy_local: tuple[float, float]) -> tuple[float, float]:
        """(lon, lat) in degrees of a point of the local frame, for exports."""
        lon, lat = self._to_wgs84.transform(xy_local[0], xy_local[1])
        return float(lon), float(lat)


def utm_crs_for(lon: float, lat: float) -> str:
    """The WGS84 UTM zone of a point, 6° wide from 180° W: ``"EPSG:326zz"`` north, ``"EPSG:327zz"`` south.

    The Norway and Svalbard exceptions of the UTM grid are not applied: the plain zone is as good a frame.
    """
    zone = floor((lon + 180.0) / 6.0) % 60 + 1
    return f"EPSG:{326 if lat >= 0 else 327}{zone:02d}"


def _is_metre_projection(crs: pyproj.CRS) -> bool:
    horizontal = [axis for axis in crs.axis_info if axis.direction not in ("up", "down")]
    return crs.is_projected and bool(horizontal) and all(axis.unit_name == "metre" for axis in horizontal)


def _scale_error(crs: pyproj.CRS, lon: float, lat: float) -> float:
    """Largest relative error of the projection's scale at (lon, lat), along meridian or parallel."""
    factors = pyproj.Proj(crs).get_factors(lon, lat)
    return max(abs(factors.meridional_scale - 1.0), abs(factors.parallel_scale - 1.0))


def local_frame_for(geom_in_source_crs, source_crs: str) -> LocalFrame:
    """Choose the metric frame for an area given in ``source_crs`` (rule in the module docstring)."""
    crs = _parse_crs(source_crs)
    if geom_in_source_crs is None or geom_in_source_crs.is_empty:
        raise PlanningError(tr("The INPUT area is empty: select or draw at least one polygon."), "INPUT")
    to_lonlat = pyproj.Transformer.from_crs(crs, WGS84, always_xy=True)
    centroid = _transform(to_lonlat, geom_in_source_crs).centroid
    lon, lat = centroid.x, centroid.y
    if _is_metre_projection(crs) and _scale_error(crs, lon, lat) <= MAX_SCALE_ERROR:
        return LocalFrame(source_crs, source_crs)
    return LocalFrame(source_crs, utm_crs_for(lon, lat))
