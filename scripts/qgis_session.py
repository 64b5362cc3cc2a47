"""A headless QGIS with the plugin loaded as QGIS loads it, for scripts (demo, bench renders).

``with qgis_session() as app:`` starts QgsApplication offscreen, initialises Processing, stages
the repository as the package ``uavcoverage`` and calls ``classFactory(None).initProcessing()``.
"""

import contextlib
import os
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
STAGE = REPO / ".build" / "pkgroot"


def stage_package() -> None:
    STAGE.mkdir(parents=True, exist_ok=True)
    link = STAGE / "uavcoverage"
    if not link.is_symlink():
        os.symlink(REPO, link, target_is_directory=True)
    if str(STAGE) not in sys.path:
        sys.path.insert(0, str(STAGE))


@contextlib.contextmanager
def qgis_session():
    os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
    from qgis.core import QgsApplication

    app = QgsApplication([], False)
    app.initQgis()
    sys.path.append(os.path.join(QgsApplication.pkgDataPath(), "python", "plugins"))
    from processing.core.Processing import Processing

    Processing.initialize()
    stage_package()
    import uavcoverage

    plugin = uavcoverage.classFactory(None)
    plugin.initProcessing()
    try:
        yield app
    finally:
        plugin.unload()
        app.exitQgis()
