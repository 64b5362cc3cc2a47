"""The camera's ground footprint (eq. 1) and the photo figures derived from it.

A levelled camera with a sensor ``l`` mm wide behind a lens of focal length ``f`` mm, flown
``H`` m above the ground, sees a strip ``L = H·l/f`` m wide across the track (eq. 1, Figure 3).
The same similar triangles give the footprint length along the track, the ground sample
distance and the along-track spacing of photos for a given front overlap.
"""
from __future__ import annotations

from dataclasses import dataclass
from math import isfinite
from numbers import Real

from ..errors import PlanningError
from ..i18n import tr


def _is_positive(value) -> bool:
    # `not value <= 0` for `value > 0`: typeshed's numbers.Real declares < and <= but not >.
    return isinstance(value, Real) and isfinite(value) and not value <= 0


@dataclass(frozen=True)
class Camera:
    """A downward-looking camera; lengths in millimetres, as data sheets give them."""

    sensor_width_mm: float
    """l: sensor width across the track."""
    focal_length_mm: float
    """f: focal length of the lens."""
    sensor_height_mm: float | None = None
    """Sensor size along the track; needed only for the photo spacing."""
    image_width_px: int | None = None
    """Image width in pixels across the track; needed only for the ground sample distance."""

    def __post_init__(self):
        if not _is_positive(self.sensor_width_mm):
            raise PlanningError(tr("SENSOR_WIDTH must be more than 0 mm (the camera sensor's width)."),
                                "SENSOR_WIDTH")
        if not _is_positive(self.focal_length_mm):
            raise PlanningError(tr("FOCAL_LENGTH must be more than 0 mm (the lens focal length)."),
                                "FOCAL_LENGTH")
        if self.sensor_height_mm is not None and not _is_positive(self.sensor_height_mm):
            raise PlanningError(tr("SENSOR_HEIGHT must be more than 0 mm, or left empty."), "SENSOR_HEIGHT")
        if self.image_width_px is not None and not _is_positive(self.image_width_px):
            raise PlanningError(tr("IMAGE_WIDTH must be more than 0 pixels, or left empty."), "IMAGE_WIDTH")


def _check_altitude(altitude_m: float) -> None:
    if not _is_positive(altitude_m):
        raise PlanningError(tr("ALTITUDE must be more than 0 m above the ground."), "ALTITUDE")


def footprint_width(camera: Camera, altitude_m: float) -> float:
    """L = H·l/f (eq. 1): width of the photographed strip across the track, metres."""
    _check_altitude(altitude_m)
    return altitude_m * camera.sensor_width_mm / camera.focal_length_mm


def footprint_length(camera: Camera, altitude_m: float) -> float | None:
    """Length of one photo's footprint along the track, H·(sensor height)/f, metres; None if unknown."""
    _check_altitude(altitude_m)
    if camera.sensor_height_mm is None:
        return None
    return altitude_m * camera.sensor_height_mm / camera.focal_length_mm


def ground_sample_distance_cm(camera: Camera, altitude_m: float) -> float | None:
    """Ground size of one pixel, 100·H·l/(f·image width), centimetres; None if the image width is unknown."""
    _check_altitude(altitude_m)
    if camera.image_width_px is None:
        return None
    return 100.0 * altitude_m * camera.sensor_width_mm / (camera.focal_length_mm * camera.image_width_px)


def trigger_spacing(camera: Camera, altitude_m: float, front_overlap: float) -> float | None:
    """Distance between photos along a row, footprint length·(1 − front overlap), metres; None if unknown."""
    overlap = check_overlap(front_overlap, "FRONT_OVERLAP")
    length = footprint_length(camera, altitude_m)
    if length is None:
        return None
    return length * (1.0 - overlap)


def check_overlap(fraction: float, parameter: str) -> float:
    """``fraction`` if it is a valid overlap 0 ≤ s < 1 (the s of eq. 2); else raise naming ``parameter``."""
    if isinstance(fraction, Real) and 0.0 <= fraction < 1.0:
        return float(fraction)
    shown = f"{100 * fraction:g} %" if isinstance(fraction, Real) else repr(fraction)
    raise PlanningError(
        tr("{parameter} must be from 0 to less than 100 % (it is {value}).").format(parameter=parameter,
                                                                                     value=shown),
        parameter)
