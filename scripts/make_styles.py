"""Write the layer styles in resources/styles/ from the UAV palette (run after changing it).

One .qml per output: routes (a dark casing under the UAV colour, with direction arrows), waypoints
(numbered in flight order, the base as a large star), planned rows (thin, tinted by UAV), coverage rows
(no UAV yet), and the survey area (a light fill, white outline). Categories cover launch orders
1..CATEGORIES; the palette repeats as `uav_color` does.
Run with the QGIS Python: ``.venv/bin/python scripts/make_styles.py``.
"""

import os
import sys

os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
from qgis.core import (
    QgsApplication,
    QgsCategorizedSymbolRenderer,
    QgsFillSymbol,
    QgsLineSymbol,
    QgsMarkerLineSymbolLayer,
    QgsMarkerSymbol,
    QgsPalLayerSettings,
    QgsRendererCategory,
    QgsRuleBasedRenderer,
    QgsSimpleLineSymbolLayer,
    QgsSimpleMarkerSymbolLayer,
    QgsSingleSymbolRenderer,
    QgsTextBufferSettings,
    QgsTextFormat,
    QgsUnitTypes,
    QgsVectorLayer,
    QgsVectorLayerSimpleLabeling,
)
from qgis.PyQt.QtGui import QColor
from qgis_session import REPO, stage_package

stage_package()
from uavcoverage.plugin.core.export.palette import uav_color

STYLES = REPO / "resources" / "styles"
CATEGORIES = 12
MM = QgsUnitTypes.RenderMillimeters


def line_symbol(*layers) -> QgsLineSymbol:
    """A line symbol of ``layers``, bottom first (appended one by one: the list constructor crashes
    on 3.22)."""
    symbol = QgsLineSymbol()
    symbol.deleteSymbolLayer(0)
    for layer in layers:
        symbol.appendSymbolLayer(layer)
    return symbol


def route_symbol(color: str) -> QgsLineSymbol:
    arrow = QgsMarkerSymbol.createSimple({"name": "filled_arrowhead", "color": color, "size": "3.2",
                                          "outline_color": "20,20,20,255", "outline_width": "0.2"})
    arrows = QgsMarkerLineSymbolLayer(True, 25)
    arrows.setIntervalUnit(MM)
    arrows.setSubSymbol(arrow)
    return line_symbol(QgsSimpleLineSymbolLayer(QColor(20, 20, 20, 170), 1.5),
                       QgsSimpleLineSymbolLayer(QColor(color), 0.8), arrows)


def row_symbol(color: str) -> QgsLineSymbol:
    symbol = line_symbol(QgsSimpleLineSymbolLayer(QColor(color), 0.45))
    symbol.setOpacity(0.75)
    return symbol


def marker_symbol(layer) -> QgsMarkerSymbol:
    symbol = QgsMarkerSymbol()
    symbol.changeSymbolLayer(0, layer)
    return symbol


def categorized(symbol_for) -> QgsCategorizedSymbolRenderer:
    categories = [QgsRendererCategory(k, symbol_for(uav_color(k)), f"UAV {k}")
                  for k in range(1, CATEGORIES + 1)]
    return QgsCategorizedSymbolRenderer("uav", categories)


def waypoint_renderer() -> QgsRuleBasedRenderer:
    root = QgsRuleBasedRenderer.Rule(None)
    star = QgsSimpleMarkerSymbolLayer(QgsSimpleMarkerSymbolLayer.Star, 7.0)
    star.setColor(QColor("#ffd400"))
    star.setStrokeColor(QColor(20, 20, 20))
    star.setStrokeWidth(0.4)
    root.appendChild(QgsRuleBasedRenderer.Rule(marker_symbol(star), 0, 0, "\"kind\" = 'base'", "Base"))
    for k in range(1, CATEGORIES + 1):
        dot = QgsSimpleMarkerSymbolLayer(QgsSimpleMarkerSymbolLayer.Circle, 2.6)
        dot.setColor(QColor(uav_color(k)))
        dot.setStrokeColor(QColor(20, 20, 20))
        dot.setStrokeWidth(0.3)
        root.appendChild(QgsRuleBasedRenderer.Rule(marker_symbol(dot), 0, 0,
                                                   f"\"kind\" <> 'base' AND \"uav\" = {k}", f"UAV {k}"))
    return QgsRuleBasedRenderer(root)


def sequence_labels() -> QgsVectorLayerSimpleLabeling:
    settings = QgsPalLayerSettings()
    # Each route starts and ends at the base: label it once, not twice per UAV.
    settings.fieldName = ("CASE WHEN \"kind\" <> 'base' THEN to_string(\"uav\") || '.' || to_string(\"seq\") "
                          "WHEN \"uav\" = 1 AND \"seq\" = 1 THEN 'Base' END")
    settings.isExpression = True
    text = QgsTextFormat()
    text.setSize(8)
    text.setColor(QColor(20, 20, 20))
    buffer = QgsTextBufferSettings()
    buffer.setEnabled(True)
    buffer.setSize(1.0)
    buffer.setColor(QColor(255, 255, 255))
    text.setBuffer(buffer)
    settings.setFormat(text)
    settings.dist = 1.5
    return QgsVectorLayerSimpleLabeling(settings)


def save(layer: QgsVectorLayer, name: str) -> None:
    message, ok = layer.saveNamedStyle(str(STYLES / f"{name}.qml"))
    if not ok:
        raise RuntimeError(f"{name}: {message}")


def main() -> int:
    app = QgsApplication([], False)
    app.initQgis()
    STYLES.mkdir(parents=True, exist_ok=True)
    routes = QgsVectorLayer("LineStringZ?field=uav:integer", "routes", "memory")
    routes.setRenderer(categorized(route_symbol))
    save(routes, "routes")
    rows = QgsVectorLayer("LineString?field=uav:integer", "rows", "memory")
    rows.setRenderer(categorized(row_symbol))
    save(rows, "planned_rows")
    plain = QgsVectorLayer("LineString?field=row_id:integer", "rows", "memory")
    plain.setRenderer(QgsSingleSymbolRenderer(line_symbol(QgsSimpleLineSymbolLayer(QColor("#ffffff"), 0.5))))
    save(plain, "coverage_rows")
    waypoints = QgsVectorLayer("PointZ?field=uav:integer&field=seq:integer&field=kind:string", "wp", "memory")
    waypoints.setRenderer(waypoint_renderer())
    waypoints.setLabeling(sequence_labels())
    waypoints.setLabelsEnabled(True)
    save(waypoints, "waypoints")
    area = QgsVectorLayer("Polygon", "area", "memory")
    area.setRenderer(QgsSingleSymbolRenderer(QgsFillSymbol.createSimple(
        {"color": "120,200,120,60", "outline_color": "255,255,255,230", "outline_width": "0.6"})))
    save(area, "area")
    app.exitQgis()
    print(f"styles written to {STYLES}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
