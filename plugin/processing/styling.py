"""Styles for the output layers: one colour per UAV everywhere, from the .qml files in resources/styles.

Two ways in, because QGIS offers two: a layer post-processor styles an output the toolbox (or
``runAndLoadResults``) loads into the project, and, for GeoPackage outputs, the same style is saved as
the layer's default style in the file, so ``qgis_process`` results and saved files open styled too.
"""

import os
from typing import ClassVar

from qgis.core import QgsProcessingLayerPostProcessorInterface, QgsProcessingUtils, QgsVectorLayer

from .compat import save_default_style

STYLE_DIR = os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))),
                         "resources", "styles")


def style_path(name: str) -> str:
    return os.path.join(STYLE_DIR, f"{name}.qml")


class StyleLoader(QgsProcessingLayerPostProcessorInterface):
    """Applies one .qml to a loaded output layer (runs in the main thread)."""

    _alive: ClassVar[list] = []
    """The Python binding does not keep post-processors alive; without a reference styling is skipped."""

    def __init__(self, qml: str):
        super().__init__()
        self.qml = qml

    @classmethod
    def create(cls, qml: str) -> "StyleLoader":
        loader = cls(qml)
        cls._alive.append(loader)
        return loader

    def postProcessLayer(self, layer, context, feedback):
        if isinstance(layer, QgsVectorLayer):
            layer.loadNamedStyle(self.qml)
            layer.triggerRepaint()


def attach_post_processors(context, styled: dict[str, str]) -> None:
    """``styled`` maps an output's destination id to its style name."""
    for dest_id, name in styled.items():
        if context.willLoadLayerOnCompletion(dest_id):
            context.layerToLoadOnCompletionDetails(dest_id).setPostProcessor(StyleLoader.create(style_path(name)))


def embed_default_styles(context, styled: dict[str, str], feedback=None) -> None:
    """Save each style as the default style inside GeoPackage outputs (called after the sinks closed)."""
    for dest_id, name in styled.items():
        if ".gpkg" not in dest_id.lower():
            continue
        layer = QgsProcessingUtils.mapLayerFromString(dest_id, context)
        if not isinstance(layer, QgsVectorLayer) or not layer.isValid():
            continue
        message, ok = layer.loadNamedStyle(style_path(name))
        error = save_default_style(layer, name, "UAV Coverage Planner") if ok else message
        if error and feedback is not None:
            feedback.pushWarning(f"{name}: {error}")
