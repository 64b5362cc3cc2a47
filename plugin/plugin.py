"""The object QGIS creates for the plugin: registers the Processing provider and the translation."""
from __future__ import annotations

import os
import sys

from qgis.core import QgsApplication
from qgis.PyQt.QtCore import QCoreApplication, QTranslator

from .core.i18n import set_translator

PLUGIN_DIR = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
TRANSLATION_CONTEXT = "uavcoverage"


def add_qpip_dependency_folder() -> None:
    """Let qgis_process find what qpip installed: qpip itself is never loaded there.

    The folder is appended, never prepended, so its numpy cannot shadow the one the system GDAL
    was built against.
    """
    folder = os.path.join(QgsApplication.qgisSettingsDirPath(), "python", "dependencies")
    if os.path.isdir(folder) and folder not in sys.path:
        sys.path.append(folder)


def translation_file(locale: str) -> str | None:
    """The compiled translation for ``locale`` (``pt_BR``, falling back to ``pt``), if shipped."""
    for name in (locale, locale.split("_")[0]):
        path = os.path.join(PLUGIN_DIR, "i18n", f"uavcoverage_{name}.qm")
        if name and os.path.isfile(path):
            return path
    return None


class UavCoveragePlugin:
    def __init__(self, iface):
        self.iface = iface
        self.provider = None
        self.translator = None
        add_qpip_dependency_folder()
        self._install_translation()

    def _install_translation(self) -> None:
        path = translation_file(QgsApplication.locale())
        if path:
            self.translator = QTranslator()
            if self.translator.load(path):
                QCoreApplication.installTranslator(self.translator)
        set_translator(lambda text: QCoreApplication.translate(TRANSLATION_CONTEXT, text))

    def initProcessing(self):
        if self.provider is None:
            from .processing.provider import UavCoverageProvider

            self.provider = UavCoverageProvider()
            QgsApplication.processingRegistry().addProvider(self.provider)

    def initGui(self):
        self.initProcessing()

    def unload(self):
        if self.provider is not None:
            QgsApplication.processingRegistry().removeProvider(self.provider)
            self.provider = None
        if self.translator is not None:
            QCoreApplication.removeTranslator(self.translator)
            self.translator = None
