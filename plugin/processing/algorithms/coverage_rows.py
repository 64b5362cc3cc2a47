"""``uavcoverage:coveragerows``: sweep rows for an area from camera, altitude and overlap (eqs. 1–4)."""

from typing import ClassVar

from qgis.core import (
    QgsFeature,
    QgsProcessingOutputNumber,
    QgsProcessingParameterFeatureSink,
)

from ...core.geometry.camera import ground_sample_distance_cm
from ...core.i18n import tr, tr_noop
from ..base import UavAlgorithm
from ..compat import FAST_INSERT, SOURCE_LINE, WKB_LINESTRING
from ..fields import ROW_FIELDS, make_fields
from ..qgis_io import to_qgis_line
from ..row_parameters import add_row_parameters, compute_rows, row_attributes


class CoverageRowsAlgorithm(UavAlgorithm):
    algorithm_id = "coveragerows"
    title = tr_noop("Compute coverage rows")
    styles: ClassVar[dict[str, str]] = {"OUTPUT": "coverage_rows"}
    summary = tr_noop("Lays out the sweep rows a camera UAV flies to cover an area (Avellar et al. 2015, "
               "§3.1): footprint L = H·l/f (eq. 1), N_l = ceil(h_min / (L·(1 − s))) rows (eq. 2) spaced "
               "d_l = h_min / N_l (eq. 3), row i at i·d_l − d_l/2 across the area (eq. 4), perpendicular to "
               "its smallest width unless a row direction is given.")

    def initAlgorithm(self, config=None):
        add_row_parameters(self)
        self.add(QgsProcessingParameterFeatureSink("OUTPUT", tr("Coverage rows"), SOURCE_LINE),
                 tr("One line per row, in the layer's CRS: row_id, its graph nodes node_a = 2i and "
                    "node_b = 2i + 1 (§3.1, the base is node 1), the sweep line it lies on, length, spacing "
                    "and photo count."))
        for name, label in (("ROW_COUNT", tr("Number of rows")), ("ROW_SPACING", tr("Row spacing (m)")),
                            ("FOOTPRINT_WIDTH", tr("Footprint width across track (m)")),
                            ("SWEEP_ANGLE", tr("Row direction (degrees clockwise from north)")),
                            ("MIN_WIDTH", tr("Area width across the rows (m)")),
                            ("GSD_CM", tr("Ground sample distance (cm/px)"))):
            self.addOutput(QgsProcessingOutputNumber(name, label))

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
            feature.setAttributes(row_attributes(row, area_rows))
            sink.addFeature(feature, FAST_INSERT)
        gsd = ground_sample_distance_cm(settings.camera, settings.altitude_m)
        feedback.pushInfo(tr("{count} rows spaced {spacing:.2f} m, footprint {footprint:.2f} m, "
                             "rows heading {heading:.1f}°.").format(
            count=len(decomposition.rows), spacing=decomposition.row_spacing,
            footprint=decomposition.footprint_width, heading=decomposition.row_heading_deg))
        return {
            "OUTPUT": dest_id,
            "ROW_COUNT": len(decomposition.rows),
            "ROW_SPACING": decomposition.row_spacing,
            "FOOTPRINT_WIDTH": decomposition.footprint_width,
            "SWEEP_ANGLE": decomposition.row_heading_deg,
            "MIN_WIDTH": decomposition.min_width,
            "GSD_CM": gsd,
        }
