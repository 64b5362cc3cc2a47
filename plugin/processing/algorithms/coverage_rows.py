"""``uavcoverage:coveragerows``: sweep rows for an area from camera, altitude and overlap (eqs. 1–4)."""

from typing import ClassVar

from qgis.core import (
    QgsFeature,
    QgsProcessingOutputNumber,
    QgsProcessingParameterFeatureSink,
    QgsProcessingParameterPoint,
)

from ...core.i18n import tr, tr_noop
from ..base import UavAlgorithm
from ..compat import SOURCE_LINE, WKB_LINESTRING
from ..coverage_outputs import add_coverage_outputs, write_uncovered
from ..fields import ROW_FIELDS, make_fields
from ..qgis_io import add_feature, set_attributes, to_qgis_line
from ..row_parameters import (
    add_photo_outputs,
    add_row_parameters,
    compute_rows,
    photo_outputs,
    row_attributes,
)
from ..terrain_parameters import add_terrain_parameters


class CoverageRowsAlgorithm(UavAlgorithm):
    algorithm_id = "coveragerows"
    title = tr_noop("Compute coverage rows")
    styles: ClassVar[dict[str, str]] = {"OUTPUT": "coverage_rows"}
    summary = tr_noop("Lays out the parallel rows a camera UAV flies to photograph a whole area with the "
                      "side overlap asked for, without planning the flights: how many rows, how far apart, "
                      "how wide a strip each photo covers and, with the image width, the ground size of a "
                      "pixel. Try altitudes, cameras and overlaps here before planning the mission.")
    method = tr_noop("Avellar et al. 2015, §3.1. The footprint across track is L = H·l/f (eq. 1): altitude "
                     "H, sensor width l, focal length f. The area's width h_min across the rows (its minimum "
                     "width, by rotating calipers, unless a row direction is given) takes "
                     "N_l = ceil(h_min / (L·(1 − s))) rows (eq. 2), s the side overlap, spaced "
                     "d_l = h_min / N_l (eq. 3), row i on the line y_i = i·d_l − d_l/2 (eq. 4). In exact "
                     "mode each line is clipped to the area, so one line may carry several rows; convex "
                     "hull mode covers the hull, as the paper does. Row i joins the graph nodes "
                     "node_a = 2i and node_b = 2i + 1 (the base is node 1). With the sensor height h_s the "
                     "photos along a row are H·h_s/f·(1 − front overlap) apart; the GSD is "
                     "100·H·l/(f·image width) cm, so a target GSD is flown at H = GSD·f·image width/l "
                     "(eq. 25). Camera presets give l, f, h_s, the image size and the camera's minimum "
                     "trigger interval.")
    keywords: ClassVar[tuple[str, ...]] = (tr_noop("coverage"), tr_noop("rows"), tr_noop("sweep"),
                                           tr_noop("overlap"), tr_noop("footprint"), "GSD", tr_noop("camera"),
                                           tr_noop("agriculture"))

    def initAlgorithm(self, config=None):
        add_row_parameters(self)
        add_terrain_parameters(self)
        self.add(QgsProcessingParameterPoint("BASE", tr("Launch point (base)"), optional=True),
                 tr("Optional, with a DEM in TERRAIN_MODE flat: where the UAVs take off, since ALTITUDE is "
                    "then measured from the ground there, and the rows are spaced for the highest ground "
                    "under them. Not needed otherwise (the plan's own base is set in 'Plan multi-UAV "
                    "coverage mission')."), advanced=True)
        self.add(QgsProcessingParameterFeatureSink("OUTPUT", tr("Coverage rows"), SOURCE_LINE),
                 tr("Where to save the rows: one line per row, in the layer's CRS, with its number, its two "
                    "ends (node_a, node_b), the sweep line it lies on, its length in metres, the row spacing "
                    "and the photo count. Load it over imagery to check the coverage before you fly."))
        for name, label in (("ROW_COUNT", tr("Number of rows")), ("ROW_SPACING", tr("Row spacing (m)")),
                            ("SWEEP_ANGLE", tr("Row direction (degrees clockwise from north)")),
                            ("MIN_WIDTH", tr("Area width across the rows (m)"))):
            self.addOutput(QgsProcessingOutputNumber(name, label))
        add_photo_outputs(self, speed_known=False)
        add_coverage_outputs(self)

    def execute(self, parameters, context, feedback):
        settings, area_rows = compute_rows(self, parameters, context, feedback)
        decomposition = area_rows.decomposition
        fields = make_fields(ROW_FIELDS)
        sink, dest_id = self.parameterAsSink(parameters, "OUTPUT", context, fields, WKB_LINESTRING,
                                             area_rows.source_crs)
        for row in decomposition.rows:
            if feedback.isCanceled():
                break
            feature = QgsFeature(fields)
            feature.setGeometry(to_qgis_line(area_rows.frame, (row.start, row.end)))
            set_attributes(feature, row_attributes(row, area_rows))
            add_feature(sink, feature)
        photos = photo_outputs(settings, area_rows)
        feedback.pushInfo(tr("{count} rows spaced {spacing:.2f} m, footprint {footprint:.2f} m, "
                             "rows heading {heading:.1f}°.").format(
            count=len(decomposition.rows), spacing=decomposition.row_spacing,
            footprint=decomposition.footprint_width, heading=decomposition.row_heading_deg))
        return {
            "OUTPUT": dest_id,
            "ROW_COUNT": len(decomposition.rows),
            "ROW_SPACING": decomposition.row_spacing,
            "SWEEP_ANGLE": decomposition.row_heading_deg,
            "MIN_WIDTH": decomposition.min_width,
            **photos,
            **write_uncovered(self, parameters, context, area_rows, area_rows.coverage),
        }
