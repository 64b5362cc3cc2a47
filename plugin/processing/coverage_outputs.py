"""What both algorithms say about coverage (issue 18, point 4): the parts of the area no photo strip
covers, as a layer (``OUTPUT_UNCOVERED``) and a percentage (``COVERAGE_PCT``), with a warning above 0.5 %."""

from qgis.core import QgsFeature, QgsGeometry, QgsProcessingOutputNumber, QgsProcessingParameterFeatureSink

from ..core.i18n import tr
from .compat import SOURCE_POLYGON, WKB_MULTIPOLYGON
from .fields import UNCOVERED_FIELDS, make_fields
from .qgis_io import add_feature, set_attributes

WARN_UNCOVERED_PCT = 0.5
"""Above this share of the area left out of every photo strip, the log warns."""


def add_coverage_outputs(alg) -> None:
    alg.add(QgsProcessingParameterFeatureSink("OUTPUT_UNCOVERED", tr("Uncovered parts"), SOURCE_POLYGON,
                                              optional=True),
            tr("Optional: the parts of the area outside every row's photo strip (the footprint width across "
               "each row, from its start to its end), so you can see before the flight what no photo will "
               "show. Empty when the rows cover the whole area."))
    alg.addOutput(QgsProcessingOutputNumber("COVERAGE_PCT", tr("Area covered by the photo strips (%)")))


def report_coverage(feedback, coverage) -> None:
    left = 100.0 - coverage.coverage_pct
    text = tr("The photo strips cover {covered:.2f} % of the area.").format(covered=coverage.coverage_pct)
    if left > WARN_UNCOVERED_PCT:
        feedback.pushWarning(tr("{text} {left:.2f} % is left out (OUTPUT_UNCOVERED shows where): raise "
                                "SIDE_OVERLAP, or choose another SWEEP_ANGLE or AREA_MODE.").format(
            text=text, left=left))
    else:
        feedback.pushInfo(text)


def write_uncovered(alg, parameters, context, area_rows, coverage) -> dict:
    """The uncovered parts, in the layer's CRS, and COVERAGE_PCT."""
    outputs = {"COVERAGE_PCT": coverage.coverage_pct}
    fields = make_fields(UNCOVERED_FIELDS)
    sink, dest_id = alg.parameterAsSink(parameters, "OUTPUT_UNCOVERED", context, fields, WKB_MULTIPOLYGON,
                                        area_rows.source_crs)
    if sink is None:
        return outputs
    for part in getattr(coverage.uncovered, "geoms", [coverage.uncovered]):
        if part.is_empty:
            continue
        feature = QgsFeature(fields)
        geometry = QgsGeometry.fromWkt(area_rows.frame.to_source(part).wkt)
        geometry.convertToMultiType()
        feature.setGeometry(geometry)
        set_attributes(feature, [part.area])
        add_feature(sink, feature)
    outputs["OUTPUT_UNCOVERED"] = dest_id
    return outputs
