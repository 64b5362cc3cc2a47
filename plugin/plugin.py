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


def translation_file(locale: str, folder: str = os.path.join(PLUGIN_DIR, "i18n")) -> str | None:
    """The compiled translation shipped in ``folder`` for ``locale``, if any.

    ``locale`` is what QGIS reports: ``pt_BR`` when the user chose it in QGIS's settings, but only the
    language (``pt``) when QGIS follows a system locale such as ``pt_BR.UTF-8``; encodings and
    modifiers (``.UTF-8``, ``@euro``) are dropped. The exact locale first, then its language alone
    (``pt_BR`` → ``pt``), then any region of that language (``pt`` → ``pt_BR``).
    """
    wanted = locale.split(".")[0].split("@")[0].replace("-", "_")
    language = wanted.split("_")[0]
    if not language:
        return None
    prefix, suffix = "uavcoverage_", ".qm"
    shipped = sorted(name[len(prefix):-len(suffix)]
                     for name in (os.listdir(folder) if os.path.isdir(folder) else [])
                     if name.startswith(prefix) and name.endswith(suffix))
    same_language = [name for name in shipped if name.split("_")[0] == language]
    for name in (wanted, language, *same_language):
        if name in shipped:
            return os.path.join(folder, f"{prefix}{name}{suffix}")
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
