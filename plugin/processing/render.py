"""A picture of a plan (area, rows, routes in UAV colours, base) drawn with QGIS's own map renderer.

Used by ``make demo`` for the README's picture; works offscreen. The layers keep the styles they
carry (the plan outputs' embedded .qml styles), so the picture shows what the user sees in QGIS.
"""

from qgis.core import (
    QgsMapRendererParallelJob,
    QgsMapSettings,
    QgsRectangle,
)
from qgis.PyQt.QtCore import QSize
from qgis.PyQt.QtGui import QColor


def render_layers(layers, path: str, width: int = 1200, height: int = 900, margin: float = 0.08,
                  background: str = "#3b4a3f") -> None:
    """Render ``layers`` (top first) to a PNG at ``path``, framed on their joint extent."""
    extent = QgsRectangle(layers[0].extent())
    for layer in layers[1:]:
        extent.combineExtentWith(layer.extent())
    extent.scale(1.0 + 2 * margin)
    settings = QgsMapSettings()
    settings.setLayers(list(layers))
    settings.setDestinationCrs(layers[0].crs())
    settings.setOutputSize(QSize(width, height))
    settings.setExtent(extent)
    settings.setBackgroundColor(QColor(background))
    job = QgsMapRendererParallelJob(settings)
    job.start()
    job.waitForFinished()
    if not job.renderedImage().save(path, "PNG"):
        raise OSError(f"could not write {path}")
