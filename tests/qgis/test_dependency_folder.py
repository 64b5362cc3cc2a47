"""Under qgis_process qpip is never loaded: the plugin appends qpip's folder to sys.path itself."""

import os
import sys

from qgis.core import QgsApplication
from uavcoverage.plugin.plugin import add_qpip_dependency_folder


def test_qpip_folder_is_appended_never_prepended(monkeypatch):
    folder = os.path.join(QgsApplication.qgisSettingsDirPath(), "python", "dependencies")
    os.makedirs(folder, exist_ok=True)
    monkeypatch.setattr(sys, "path", [p for p in sys.path if p != folder])
    first = sys.path[0]
    add_qpip_dependency_folder()
    add_qpip_dependency_folder()
    assert sys.path[-1] == folder and sys.path.count(folder) == 1
    assert sys.path[0] == first
