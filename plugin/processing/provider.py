"""The Processing provider ``uavcoverage``: one entry in the toolbox, the modeler and qgis_process."""

import os

from qgis.core import QgsProcessingProvider
from qgis.PyQt.QtGui import QIcon

from ..core.i18n import tr
from ..metadata import plugin_version
from .base import ICON_PATH


class UavCoverageProvider(QgsProcessingProvider):
    def id(self):
        return "uavcoverage"

    def name(self):
        return tr("UAV Coverage Planner")

    def longName(self):
        return tr("UAV Coverage Planner {version}").format(version=self.versionInfo())

    def versionInfo(self):
        return plugin_version()

    def icon(self):
        return QIcon(ICON_PATH)

    def svgIconPath(self):
        return ICON_PATH if os.path.isfile(ICON_PATH) else super().svgIconPath()

    def loadAlgorithms(self):
        from .algorithms import ALGORITHMS

        for algorithm in ALGORITHMS:
            self.addAlgorithm(algorithm())
